//! Worker mode: `sim_node` as a simulation worker of distributed evolution.
//!
//! A worker announces itself on [`WORKERS`](msgs::topics::WORKERS), takes
//! the batches addressed to it by name, evaluates each batch's episodes on its
//! threads (the same [`EvolutionSetting::fitness`] the in-process evaluator
//! calls) and publishes their fitness. The evolution node's side is
//! `evolution_node::distributed`. This module is transport only: what an episode
//! scores is the episode module's ([`crate::episode::EvolutionSetting`]).
//!
//! The wire side of a batch (what [`batch_genomes`] reads back, what a worker
//! [`admit`]s) is shared with the evolution node and needs no DDS; the worker
//! itself (`run_worker`, `evaluate_batch`) needs the feature `ros2`.
//!
//! [`EvolutionSetting::fitness`]: crate::episode::EvolutionSetting::fitness

mod admission;
#[cfg(feature = "ros2")]
mod args;
mod batch;
#[cfg(feature = "ros2")]
mod error;
#[cfg(feature = "ros2")]
mod evaluate;
#[cfg(feature = "ros2")]
pub mod fault;
#[cfg(feature = "ros2")]
mod node;
pub mod protocol;
#[cfg(feature = "ros2")]
mod queue;

pub use admission::{
    BatchRejection, MAX_EPISODES, MAX_SUBSTEPS, MAX_TEAM_SIZE, MAX_TICKS, MAX_TICKS_PER_SECOND,
    admit,
};
#[cfg(feature = "ros2")]
pub use args::WorkerArgs;
pub use batch::{BatchError, batch_genomes};
#[cfg(feature = "ros2")]
pub use error::WorkerError;
#[cfg(feature = "ros2")]
pub use evaluate::{BatchFailure, evaluate_batch};
#[cfg(feature = "ros2")]
pub use node::{WorkerOptions, default_worker_name, run_worker};
#[cfg(feature = "ros2")]
pub use queue::{Arrival, BatchQueue, MAX_WAITING};
