//! Why a distributed evaluation failed.

use std::time::Duration;

use thiserror::Error;

/// What can go wrong evaluating over DDS.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DistributedError {
    /// No worker was heard of (or none was left) for the discovery timeout.
    #[error(
        "no sim_node worker heard on {topic} for {waited:?}: start workers (`sim_node --worker`) on the same ROS_DOMAIN_ID",
        topic = sim_node::worker::protocol::WORKERS_TOPIC
    )]
    NoWorkers {
        /// How long the evaluator waited.
        waited: Duration,
    },
    /// A worker could not evaluate a batch.
    #[error("worker {worker} could not evaluate batch {batch_id}: {message}")]
    WorkerFailed {
        /// The worker.
        worker: String,
        /// The batch.
        batch_id: u64,
        /// The worker's reason.
        message: String,
    },
    /// Genomes of one generation have different lengths.
    #[error("genome of individual {index} has {got} genes, the first one {expected}")]
    GenomeLength {
        /// The individual.
        index: u32,
        /// Genes of the first genome.
        expected: usize,
        /// Genes of this one.
        got: usize,
    },
    /// The DDS node could not be set up or failed.
    #[error("DDS: {0}")]
    Dds(String),
    /// The evaluator's DDS thread is gone.
    #[error("the DDS evaluation thread has stopped")]
    Stopped,
}
