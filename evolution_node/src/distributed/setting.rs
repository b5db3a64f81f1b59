//! From an experiment's run to what its workers need.

use sim_node::worker::EvolutionSetting;

use super::error::DistributedError;
use super::evaluator::{DdsEvaluator, WorkerPool, WorkerPoolOptions};
use crate::ea::RunIdentity;
use crate::experiment::{Experiment, Simulation};

/// The setting of every episode of the run `identity`: its behaviour and S*, the
/// experiment's sub-steps, episode length and tick rate.
pub fn evolution_setting(simulation: &Simulation, identity: &RunIdentity) -> EvolutionSetting {
    EvolutionSetting {
        behaviour: identity.behaviour,
        team_size: identity.team_size,
        substeps: simulation.substeps_per_tick,
        ticks: simulation.episode_ticks(),
        ticks_per_second: simulation.ticks_per_second,
    }
}

/// An evaluator of the run `identity` of `experiment` on the `sim_node` workers of
/// the `ROS_DOMAIN_ID` domain, through a participant of its own.
pub fn dds_evaluator(
    experiment: &Experiment,
    identity: &RunIdentity,
) -> Result<DdsEvaluator, DistributedError> {
    let pool = WorkerPool::connect(WorkerPoolOptions::default())?;
    Ok(pool.evaluator(evolution_setting(experiment.simulation(), identity)))
}
