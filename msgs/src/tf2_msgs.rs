//! `tf2_msgs`: the transform tree message.

use serde::{Deserialize, Serialize};

use crate::geometry_msgs::TransformStamped;

/// `tf2_msgs/msg/TFMessage`: transforms published on `/tf`.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct TFMessage {
    /// The transforms.
    pub transforms: Vec<TransformStamped>,
}

impl_ros_message!(TFMessage => tf2_msgs/TFMessage, deps: [
    geometry_msgs/TransformStamped, std_msgs/Header, builtin_interfaces/Time,
    geometry_msgs/Transform, geometry_msgs/Vector3, geometry_msgs/Quaternion,
]);
