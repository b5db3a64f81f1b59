//! One robot's controller as a ROS 2 node.
//!
//! Subscribes to `sensors` (foraging_msgs/FootBotSensors) in its namespace
//! (`/footbot_<i>`), answers each reading with `cmd_wheels`
//! (foraging_msgs/WheelVelocities) stamped with the reading's stamp, and/or
//! with `cmd_vel` (geometry_msgs/Twist); it can take its LiDAR inputs from a
//! real `scan` (sensor_msgs/LaserScan). It answers one trial's readings only
//! ([`TrialFilter`]), so that trials sharing a DDS domain stay apart. It knows nothing of a simulator: a
//! hardware driver publishing the same sensors and obeying the same commands
//! runs it unchanged (docs/HARDWARE.md).
//!
//! What a reading is answered with (`controller::answer`) is pure, and the in-process
//! trial answers with it too; [`run`] is the node over DDS.

mod control;
mod genome_source;

pub use control::{ControlOptions, TrialFilter, TrialVerdict, run};
pub use genome_source::{ControllerNodeError, GenomeSource, best_genome_of_generation};

/// Default name of the controller node.
pub const NODE_NAME: &str = "controller_node";
