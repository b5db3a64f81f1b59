//! The trials of a post-evaluation, in the one order every table lists them.

use serde::{Deserialize, Serialize};

use evolution::ea::trial_seed;
use evolution::experiment::{Experiment, Strategy};

/// One trial to run: which team, which budget, which run, which trial, which seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Trial {
    /// S, robots in the team (`S` in `trials.csv`).
    #[serde(rename = "S")]
    pub team_size: u32,
    /// Generalists or specialists.
    pub strategy: Strategy,
    /// The evaluation budget Ẽ.
    pub budget: u32,
    /// The evolutionary run the team's genomes come from, 0-based.
    pub run: u32,
    /// The trial's number among the team's trials, 0-based.
    pub trial: u32,
    /// The episode's seed, [`trial_seed`] of (experiment seed, S, run, trial).
    pub seed: u64,
}

/// Which team a trial runs: S robots of one strategy, with the genomes of budget Ẽ
/// from one evolutionary run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TeamKey {
    /// S, robots in the team.
    pub team_size: u32,
    /// Generalists or specialists.
    pub strategy: Strategy,
    /// The evaluation budget Ẽ.
    pub budget: u32,
    /// The evolutionary run the team's genomes come from, 0-based.
    pub run: u32,
}

impl Trial {
    /// The team the trial runs.
    pub fn team(&self) -> TeamKey {
        TeamKey {
            team_size: self.team_size,
            strategy: self.strategy,
            budget: self.budget,
            run: self.run,
        }
    }
}

/// Every trial of the experiment's post-evaluation (empty without one), ordered by
/// team size (as the experiment lists them), strategy (generalist first), budget
/// (ascending), run, trial.
pub fn trial_plan(experiment: &Experiment) -> Vec<Trial> {
    let Some(post) = experiment.post_evaluation() else {
        return Vec::new();
    };
    let mut plan = Vec::new();
    for &team_size in post.team_sizes() {
        for strategy in Strategy::ALL {
            for &budget in post.budgets() {
                for run in 0..experiment.runs() {
                    for trial in 0..post.trials() {
                        plan.push(Trial {
                            team_size,
                            strategy,
                            budget,
                            run,
                            trial,
                            seed: trial_seed(experiment.seed(), team_size, run, trial),
                        });
                    }
                }
            }
        }
    }
    plan
}
