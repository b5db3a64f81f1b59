//! `rosgraph_msgs`: the simulation clock.

use serde::{Deserialize, Serialize};

use crate::builtin_interfaces::Time;

/// `rosgraph_msgs/msg/Clock`: the current simulation time, published on `/clock`.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Clock {
    /// Current time.
    pub clock: Time,
}

impl_ros_message!(Clock => rosgraph_msgs/Clock, deps: [builtin_interfaces/Time]);
