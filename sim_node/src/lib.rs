//! The simulator ROS 2 node: the `simulation` library served over DDS, as one
//! episode to one controller per robot ([`node`]) or as a simulation worker of
//! distributed evolution ([`worker`]); [`command_line`] is the binary's.

pub mod command_line;
pub mod node;
pub mod worker;
