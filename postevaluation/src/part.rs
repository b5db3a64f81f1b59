//! [`Part`]: the post-evaluation split by (S, Ẽ), one part per process, and why a
//! part is refused ([`PartError`]).

use std::fmt;
use std::path::PathBuf;
use std::str::FromStr;

use thiserror::Error;

use super::plan::{Trial, trial_plan};
use evolution::experiment::Experiment;
use evolution::output_dir::OutputDir;

/// The trials of one team size S and one budget Ẽ: both strategies, every run, every
/// trial.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Part {
    /// S, robots in the team.
    pub team_size: u32,
    /// The evaluation budget Ẽ.
    pub budget: u32,
}

/// Why a part's table cannot be merged.
#[derive(Debug, Error)]
pub enum PartError {
    /// The part's table is not there (its job has not run or failed).
    #[error("part {part} of the post-evaluation is missing: {} does not exist", path.display())]
    Missing {
        /// The part.
        part: Part,
        /// Where its table should be.
        path: PathBuf,
    },
    /// The part's table does not hold exactly the part's trials of this experiment.
    #[error(
        "{} does not hold the trials of part {part} of this experiment ({reason}); delete it and post-evaluate the part again",
        path.display()
    )]
    Mismatch {
        /// The part.
        part: Part,
        /// Its table.
        path: PathBuf,
        /// What differs.
        reason: String,
    },
    /// `--part` names a part the experiment does not have.
    #[error("the post-evaluation has no part {part} (its parts: {known})")]
    Unknown {
        /// The part asked for.
        part: Part,
        /// The experiment's parts.
        known: String,
    },
}

impl fmt::Display for Part {
    /// `s<S>-b<Ẽ>`, e.g. `s2-b10`: the name `--part` takes and status prints.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "s{}-b{}", self.team_size, self.budget)
    }
}

impl FromStr for Part {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let bad = || format!("part {text:?} is not of the form s<S>-b<budget>, e.g. s2-b10");
        let (size, budget) = text
            .strip_prefix('s')
            .and_then(|rest| rest.split_once("-b"))
            .ok_or_else(bad)?;
        Ok(Self {
            team_size: size.parse().map_err(|_| bad())?,
            budget: budget.parse().map_err(|_| bad())?,
        })
    }
}

impl Part {
    /// Whether `trial` belongs to this part.
    pub fn contains(&self, trial: &Trial) -> bool {
        trial.team_size == self.team_size && trial.budget == self.budget
    }

    /// The part's trials, in the order of [`trial_plan`].
    pub fn trials(&self, experiment: &Experiment) -> Vec<Trial> {
        trial_plan(experiment)
            .into_iter()
            .filter(|trial| self.contains(trial))
            .collect()
    }

    /// The part's table: `<output_dir>/post_evaluation/parts/trials-<part>.csv`.
    pub fn table(&self, experiment: &Experiment) -> PathBuf {
        OutputDir::of(experiment)
            .parts()
            .join(format!("trials-{self}.csv"))
    }

    /// `self` if `experiment` has it, else [`PartError::Unknown`].
    pub fn check(self, experiment: &Experiment) -> Result<Self, PartError> {
        let all = parts(experiment);
        if all.contains(&self) {
            return Ok(self);
        }
        Err(PartError::Unknown {
            part: self,
            known: if all.is_empty() {
                "none: no [post_evaluation]".to_owned()
            } else {
                all.iter()
                    .map(Part::to_string)
                    .collect::<Vec<_>>()
                    .join(", ")
            },
        })
    }
}

/// Every part of the experiment's post-evaluation (none without one): by team size
/// (as the experiment lists them), then budget (ascending).
pub fn parts(experiment: &Experiment) -> Vec<Part> {
    let Some(post) = experiment.post_evaluation() else {
        return Vec::new();
    };
    post.team_sizes()
        .iter()
        .flat_map(|&team_size| {
            post.budgets()
                .iter()
                .map(move |&budget| Part { team_size, budget })
        })
        .collect()
}
