//! The controller ROS 2 node: one foot-bot's network (the `controller` library) run
//! over DDS, answering the readings in its namespace (docs/ROS2.md).
//!
//! [`node::run`] is the node; [`node::GenomeSource`] says where its genome comes
//! from (a genome file, or the best of a generation of an evolution run's log).

pub mod node;
