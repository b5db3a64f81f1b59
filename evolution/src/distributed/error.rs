//! Why a distributed evaluation failed.

use std::fmt;
use std::sync::Arc;
use std::time::Duration;

use msgs::foraging_msgs::EvaluationResults;
use thiserror::Error;

/// What can go wrong evaluating over DDS. Cloned to every job waiting when DDS
/// fails, so the sources are shared.
#[derive(Debug, Error, Clone)]
pub enum DistributedError {
    /// No worker that can take work was heard of (or none was left) for the
    /// discovery timeout.
    #[error(
        "no sim_node worker {} on {topic} for {waited:?}: start workers (`sim_node --worker`) on the same ROS_DOMAIN_ID, or wait longer for them (`--discovery-timeout SECONDS`)",
        able(late),
        topic = msgs::topics::WORKERS.name()
    )]
    NoWorkers {
        /// How long the evaluator waited.
        waited: Duration,
        /// Workers heard, but late with a batch (hung), so given no work.
        late: Vec<String>,
    },
    /// A worker could not evaluate a batch.
    #[error("worker {worker} could not evaluate batch {batch_id} ({kind}): {message}")]
    WorkerFailed {
        /// The worker.
        worker: String,
        /// The batch.
        batch_id: u64,
        /// What kind of failure the worker reported.
        kind: FailureKind,
        /// The worker's reason.
        message: String,
    },
    /// A batch's episodes failed on every attempt allowed.
    #[error(
        "batch {batch_id} failed {failures} times (on {}), the last on worker {worker} ({kind}): {message}",
        workers.join(", ")
    )]
    AttemptsExhausted {
        /// The batch.
        batch_id: u64,
        /// Its failures.
        failures: u32,
        /// The workers it failed on.
        workers: Vec<String>,
        /// The worker of the last failure.
        worker: String,
        /// What kind of failure that worker reported.
        kind: FailureKind,
        /// That worker's reason.
        message: String,
    },
    /// A batch's episodes failed on every worker it was tried on, and no other
    /// worker was live for the discovery timeout.
    #[error(
        "batch {batch_id} failed {failures} times (on {}) and no other worker took it for {waited:?}; the last failure, on worker {worker} ({kind}): {message}",
        workers.join(", ")
    )]
    NoOtherWorker {
        /// The batch.
        batch_id: u64,
        /// Its failures.
        failures: u32,
        /// The workers it failed on.
        workers: Vec<String>,
        /// How long it waited for another worker.
        waited: Duration,
        /// The worker of the last failure.
        worker: String,
        /// What kind of failure that worker reported.
        kind: FailureKind,
        /// That worker's reason.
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
    /// The DDS node could not be set up or failed (the DDS stack's error).
    #[error(transparent)]
    Dds(Arc<dyn std::error::Error + Send + Sync>),
    /// The evaluator's DDS thread could not be started.
    #[error("cannot start {what}")]
    Start {
        /// What was being started.
        what: &'static str,
        /// The system's reason.
        #[source]
        source: Arc<std::io::Error>,
    },
    /// The evaluator's DDS thread is gone.
    #[error("the DDS evaluation thread has stopped")]
    Stopped,
}

/// "heard" or, with late workers, which workers were heard but are late.
fn able(late: &[String]) -> String {
    if late.is_empty() {
        "heard".into()
    } else {
        format!(
            "that can take work heard (heard but late with a batch: {})",
            late.join(", ")
        )
    }
}

impl DistributedError {
    /// The DDS stack's `error`.
    pub fn dds(error: impl std::error::Error + Send + Sync + 'static) -> Self {
        DistributedError::Dds(Arc::new(error))
    }
}

/// The kind of failure a worker reports (its results' `error_kind`): a bad
/// request or genome is the evolution node's, a failed episode the simulation's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FailureKind {
    /// The worker refused the batch.
    BadRequest,
    /// An individual's genome is not a network's.
    BadGenome,
    /// An episode could not be simulated.
    EpisodeFailed,
    /// A kind this evolution node does not know (`ERROR_NONE` with an error
    /// text, or a newer worker's).
    Unknown(u8),
}

impl FailureKind {
    /// The kind of an `EvaluationResults::error_kind`.
    pub fn of(error_kind: u8) -> FailureKind {
        match error_kind {
            EvaluationResults::ERROR_BAD_REQUEST => FailureKind::BadRequest,
            EvaluationResults::ERROR_BAD_GENOME => FailureKind::BadGenome,
            EvaluationResults::ERROR_EPISODE_FAILED => FailureKind::EpisodeFailed,
            other => FailureKind::Unknown(other),
        }
    }
}

impl fmt::Display for FailureKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FailureKind::BadRequest => f.write_str("bad request"),
            FailureKind::BadGenome => f.write_str("bad genome"),
            FailureKind::EpisodeFailed => f.write_str("episode failed"),
            FailureKind::Unknown(kind) => write!(f, "error kind {kind}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_wire_kind_has_its_name() {
        let kinds = [
            (EvaluationResults::ERROR_BAD_REQUEST, "bad request"),
            (EvaluationResults::ERROR_BAD_GENOME, "bad genome"),
            (EvaluationResults::ERROR_EPISODE_FAILED, "episode failed"),
            (EvaluationResults::ERROR_NONE, "error kind 0"),
            (200, "error kind 200"),
        ];
        for (wire, name) in kinds {
            assert_eq!(FailureKind::of(wire).to_string(), name);
        }
    }
}
