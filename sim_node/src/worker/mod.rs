//! Worker mode: `sim_node` as a simulation worker of distributed evolution.
//!
//! A worker announces itself on [`WORKERS_TOPIC`](protocol::WORKERS_TOPIC), takes
//! the batches addressed to it by name, evaluates each batch's episodes on its
//! threads (the same [`EvolutionSetting::fitness`] the in-process evaluator
//! calls) and publishes their fitness. The evolution node's side is
//! `evolution_node::distributed`.

mod args;
mod evaluate;
mod node;
pub mod protocol;
mod queue;
mod setting;

pub use args::WorkerArgs;
pub use evaluate::evaluate_batch;
pub use node::{WorkerOptions, default_worker_name, run_worker};
pub use queue::{Arrival, BatchQueue};
pub use setting::{BatchError, EvolutionSetting, FitnessError, batch_genomes};
