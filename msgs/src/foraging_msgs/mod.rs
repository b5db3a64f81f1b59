//! `foraging_msgs`: our own interface package.
//!
//! The `.msg` files in `msgs/msg` are the single
//! source of truth: the schemas embed them verbatim, and colcon builds them for ROS
//! users. Values are `float64` on purpose: the in-process episode computes in
//! `f64` and the DDS path must give bit-identical trajectories.

mod episode;
mod robot;
mod worker;

pub use episode::{EpisodeStatus, GenerationStats};
pub use robot::{FootBotSensors, WheelVelocities};
pub use worker::{EpisodeTask, EvaluationBatch, EvaluationResults, WorkerStatus};
