//! The foot-bot controller: the paper's 60-8-2 neural network (MODEL.md §6) and the
//! genome files that carry its weights.
//!
//! [`network`] turns one tick's 60 sensor readings into wheel speeds; [`genome`]
//! holds the genes, the [`Behaviour`] they were evolved for, and the versioned
//! genome file format (documented there and in `docs/GENOME_FORMAT.md`);
//! [`evolution_log`] reads the generations (and best genomes) of an evolution
//! run's log; [`drive`] converts wheel speeds to and from `geometry_msgs/Twist`, and
//! [`lidar`] folds a real `sensor_msgs/LaserScan` into the 8 LiDAR inputs, so
//! the controller runs on real robots (`docs/HARDWARE.md`).
//!
//! With the feature `ros2` (on by default), [`node::run`] runs the controller as a
//! ROS 2 node over DDS; without it the crate has no DDS stack.

pub mod drive;
pub mod evolution_log;
pub mod genome;
pub mod lidar;
pub mod network;
pub mod node;

pub use genome::{
    Behaviour, Genome, GenomeError, GenomeFile, GenomeFileError, ParseBehaviourError,
};
pub use network::{Network, WheelSpeeds};
