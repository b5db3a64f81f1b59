//! Worker mode: `sim_node` as a simulation worker of distributed evolution.
//!
//! A worker announces itself on [`WORKERS`](msgs::topics::WORKERS), takes
//! the batches addressed to it by name, evaluates each batch's episodes on its
//! threads (the same [`EvolutionSetting::fitness`] the in-process evaluator
//! calls) and publishes their fitness. The evolution node's side is
//! `evolution::distributed`. This module is transport only: what an episode
//! scores is the simulation library's ([`simulation::episode::EvolutionSetting`]),
//! and so is a batch message's header as a setting, which the evolution node writes
//! ([`simulation::episode::batch_genomes`]); what a worker [`admit`]s is here.
//!
//! [`EvolutionSetting::fitness`]: simulation::episode::EvolutionSetting::fitness

mod admission;
mod args;
mod error;
mod evaluate;
pub mod fault;
mod node;
pub mod protocol;
mod queue;

pub use admission::{
    BatchRejection, MAX_EPISODES, MAX_SUBSTEPS, MAX_TEAM_SIZE, MAX_TICKS, MAX_TICKS_PER_SECOND,
    admit,
};
pub use args::WorkerArgs;
pub use error::WorkerError;
pub use evaluate::{BatchFailure, evaluate_batch};
pub use node::{WorkerOptions, default_worker_name, run_worker};
pub use queue::{Arrival, BatchQueue, MAX_WAITING};
