//! From an experiment's run to an evaluator on its workers.

use super::error::DistributedError;
use super::evaluator::{DdsEvaluator, WorkerPool, WorkerPoolOptions};
use crate::ea::RunIdentity;
use crate::evaluation::evolution_setting;
use crate::experiment::Experiment;

/// An evaluator of the run `identity` of `experiment` on the `sim_node` workers of
/// the `ROS_DOMAIN_ID` domain, through a participant of its own.
pub fn dds_evaluator(
    experiment: &Experiment,
    identity: &RunIdentity,
) -> Result<DdsEvaluator, DistributedError> {
    let pool = WorkerPool::connect(WorkerPoolOptions::default())?;
    Ok(pool.evaluator(evolution_setting(experiment.simulation(), identity)))
}
