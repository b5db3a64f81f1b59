//! The foot-bot controller: the paper's 60-8-2 neural network (MODEL.md §6), the
//! genome files that carry its weights, and its answer to a reading. A plain
//! library, with no DDS: `controller_node` runs it as a ROS 2 node, the simulator
//! and the EA in process.
//!
//! [`network`] turns one tick's 60 sensor readings into wheel speeds; [`genome`]
//! holds the genes, the [`Behaviour`] they were evolved for, and the versioned
//! genome file format (documented there and in `docs/GENOME_FORMAT.md`);
//! [`evolution_log`] reads the generations (and best genomes) of an evolution
//! run's log; [`drive`] converts wheel speeds to and from `geometry_msgs/Twist`, and
//! [`lidar`] folds a real `sensor_msgs/LaserScan` into the 8 LiDAR inputs, so
//! the controller runs on real robots (`docs/HARDWARE.md`).
//! [`answer()`] turns one `foraging_msgs/FootBotSensors` into the wheel command.

pub mod answer;
pub mod drive;
pub mod evolution_log;
pub mod genome;
pub mod lidar;
pub mod network;

pub use answer::{answer, inputs, with_lidar};
pub use genome::{
    Behaviour, Genome, GenomeError, GenomeFile, GenomeFileError, ParseBehaviourError,
};
pub use network::{Network, WheelSpeeds};
