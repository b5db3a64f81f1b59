//! Running the trials: every team on the full task, in parallel, in a fixed order.

use std::collections::BTreeMap;
use std::collections::btree_map::Entry;

use controller::Behaviour;
use rayon::prelude::*;
use simulation::episode::{Scenario, Trace, run_episode_traced};

use super::archive::RunArchive;
use super::error::PostEvaluationError;
use super::plan::{TeamKey, Trial, trial_plan};
use super::recording::{TrialBags, remove_temporary_bags, run_trial};
use super::table::TrialRecord;
use super::team::Team;
use evolution::experiment::{BestGenome, Experiment};
use runs::runner::SilentProgress;

/// What a post-evaluation reports as it goes, e.g. to a progress bar: called from
/// the threads that run the trials, in any order.
pub trait TrialProgress: Sync {
    /// `trials` trials are to be run.
    fn planned(&self, trials: u64);
    /// One more trial is done.
    fn trial_done(&self);
    /// Every trial is done.
    fn finished(&self);
}

impl TrialProgress for SilentProgress {
    fn planned(&self, _: u64) {}
    fn trial_done(&self) {}
    fn finished(&self) {}
}

/// The full task (source → target) with `team_size` robots, simulated in the
/// experiment's setting ([`Simulation::setting`](evolution::experiment::Simulation::setting)),
/// as evolution's episodes are.
pub fn full_task_scenario(experiment: &Experiment, team_size: u32) -> Scenario {
    Scenario::new(
        Behaviour::Generalist,
        team_size as usize,
        &experiment.simulation().setting(),
    )
}

/// Runs every trial of [`trial_plan`]`(experiment)` with the teams read from
/// `archive`, in parallel on the current rayon pool, and returns the records in the
/// plan's order: the same records whatever the number of threads. `progress` counts
/// the trials done.
pub fn post_evaluate(
    experiment: &Experiment,
    archive: &dyn RunArchive,
    progress: &dyn TrialProgress,
) -> Result<Vec<TrialRecord>, PostEvaluationError> {
    post_evaluate_recorded(experiment, archive, progress, &TrialBags::none())
}

/// [`post_evaluate`], recording the trials to bags as `bags` says (the records
/// are the same whatever it says).
pub fn post_evaluate_recorded(
    experiment: &Experiment,
    archive: &dyn RunArchive,
    progress: &dyn TrialProgress,
    bags: &TrialBags,
) -> Result<Vec<TrialRecord>, PostEvaluationError> {
    if experiment.post_evaluation().is_none() {
        return Err(PostEvaluationError::NotConfigured(
            experiment.name().to_owned(),
        ));
    }
    evaluate_trials(experiment, archive, &trial_plan(experiment), progress, bags)
}

/// Runs `plan` (trials of [`trial_plan`]`(experiment)`, e.g. one
/// [`Part`](super::Part) of it) as [`post_evaluate`] does and returns the records in
/// `plan`'s order; each record is the same as in a run of the whole plan. Records
/// the trials to bags as `bags` says, each bag written under a temporary name and
/// renamed once whole; first removes the temporary bags a killed post-evaluation
/// left in `plan`'s bag folders (the caller holds the post-evaluation's lock).
pub fn evaluate_trials(
    experiment: &Experiment,
    archive: &dyn RunArchive,
    plan: &[Trial],
    progress: &dyn TrialProgress,
    bags: &TrialBags,
) -> Result<Vec<TrialRecord>, PostEvaluationError> {
    remove_temporary_bags(&bags.dir, plan)?;
    let best = experiment
        .post_evaluation()
        .map_or(BestGenome::default(), |post| post.best_genome());
    let mut teams: BTreeMap<TeamKey, Team> = BTreeMap::new();
    for trial in plan {
        if let Entry::Vacant(slot) = teams.entry(trial.team()) {
            let team = *slot.key();
            slot.insert(Team::load(archive, team, best)?);
        }
    }
    progress.planned(plan.len() as u64);
    let records = plan
        .par_iter()
        .map(|trial| {
            let team = &teams[&trial.team()];
            let scenario = full_task_scenario(experiment, trial.team_size);
            let c_target = run_trial(experiment, &scenario, team, trial, bags)?;
            progress.trial_done();
            Ok(TrialRecord::new(trial, c_target))
        })
        .collect();
    progress.finished();
    records
}

/// Runs one trial again, recording every tick (for the trajectory figure); returns
/// its C_target and trace.
pub fn trace_trial(
    experiment: &Experiment,
    team: &Team,
    trial: &Trial,
) -> Result<(u32, Trace), PostEvaluationError> {
    let scenario = full_task_scenario(experiment, trial.team_size);
    let (result, trace) = run_episode_traced(&scenario, trial.seed, &team.controllers())
        .map_err(|source| PostEvaluationError::episode(trial, source))?;
    Ok((result.deliveries, trace))
}
