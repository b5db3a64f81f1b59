//! Why a worker stopped (a batch that fails is not one: its results say why,
//! see [`BatchFailure`](super::BatchFailure)).

use msgs::ros::RosError;
use thiserror::Error;

/// What ends a worker before a shutdown signal does.
#[derive(Debug, Error)]
pub enum WorkerError {
    /// The rayon pool of episode threads could not be built.
    #[error("cannot start the episode threads")]
    Threads(#[source] rayon::ThreadPoolBuildError),
    /// The batch thread could not be started.
    #[error("cannot start {what}")]
    Start {
        /// What was being started.
        what: &'static str,
        /// The system's reason.
        #[source]
        source: std::io::Error,
    },
    /// The node could not be started (its runtime, its signal handlers, DDS),
    /// or DDS failed.
    #[error(transparent)]
    Ros(#[from] RosError),
    /// The test hook names a fault it does not know.
    #[error("{variable}={0:?} is not a fault ({names})", variable = super::fault::WORKER_FAULT_VARIABLE, names = super::fault::Fault::names())]
    UnknownFault(String),
    /// The thread that evaluates batches is gone (it panicked).
    #[error("the batch thread has stopped")]
    ComputeStopped,
}
