//! Evolution over DDS: a generation's episodes handed in batches to any number of
//! `sim_node` workers (`sim_node --worker`, see `sim_node::worker`), which may
//! join, leave or die at any time; the fitness, and so the run's log, equals the
//! in-process evaluator's, as each episode's seed is fixed by its identity.
//!
//! [`Dispatcher`] holds the protocol's rules and is tested without DDS;
//! `evolution_node`'s worker pool runs it on one DDS participant, and gives each run
//! an [`Evaluator`](crate::ea::Evaluator) on top of it.

mod dispatcher;
mod error;

pub use dispatcher::{
    DEFAULT_BATCH_TIMEOUT, DEFAULT_EPISODE_ATTEMPTS, DispatchConfig, DispatchEvent, Dispatcher,
    JobId, Malformation, RejectedResults, ResultsRejection, check_results,
};
pub use error::{DistributedError, FailureKind};
