//! Why a post-evaluation could not be done.

use std::path::PathBuf;

use simulation::episode::EpisodeError;
use thiserror::Error;

use super::archive::ArchiveError;
use super::part::PartError;
use super::plan::Trial;
use evolution::experiment::Strategy;

/// Why a post-evaluation could not be done or its table not be read or written.
#[derive(Debug, Error)]
pub enum PostEvaluationError {
    /// The experiment has no `[post_evaluation]` table.
    #[error("experiment {0:?} has no [post_evaluation] table")]
    NotConfigured(String),
    /// A genome the post-evaluation needs is not in the runs on disk, or cannot be
    /// read there (its run's log is missing or corrupt).
    #[error(
        "the {strategy} team of S = {team_size} for budget {budget} needs a genome that cannot be read"
    )]
    Genome {
        /// The team's strategy.
        strategy: Strategy,
        /// The team's size S.
        team_size: u32,
        /// The budget Ẽ.
        budget: u32,
        /// Which run or generation is missing.
        #[source]
        source: ArchiveError,
    },
    /// A trial's episode failed.
    #[error(
        "trial {trial} of the {strategy} team S = {team_size}, budget {budget}, run {run} failed"
    )]
    Episode {
        /// The team's strategy.
        strategy: Strategy,
        /// The team's size S.
        team_size: u32,
        /// The budget Ẽ.
        budget: u32,
        /// The run.
        run: u32,
        /// The trial.
        trial: u32,
        /// The simulator's error.
        #[source]
        source: EpisodeError,
    },
    /// A trial table does not match its checksum (or cannot be read).
    #[error(transparent)]
    Damaged(#[from] msgs::checksum_file::ChecksumError),
    /// The trial table could not be written or read.
    #[error("trial table {}", path.display())]
    Table {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        #[source]
        source: csv::Error,
    },
    /// The temporary files a killed writer left in a directory could not be
    /// listed or removed.
    #[error("cannot remove the temporary files left in {}", path.display())]
    Sweep {
        /// The directory.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// A directory could not be created.
    #[error("cannot create {}", path.display())]
    Directory {
        /// The directory.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// Another process holds a lock on what this one would write.
    #[error(
        "{} is held by another process ({holder}): two processes writing the same trial tables, bags or report would overwrite each other's; wait for it to end, or choose another output_dir",
        lock.display()
    )]
    Locked {
        /// The lock file.
        lock: PathBuf,
        /// What the holder is doing.
        holder: String,
    },
    /// A lock file could not be created or locked.
    #[error("cannot lock {}", path.display())]
    Lock {
        /// The lock file.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// A trial's bag could not be written.
    #[error("cannot record trial bag {}", path.display())]
    Bag {
        /// The bag.
        path: PathBuf,
        /// What went wrong.
        #[source]
        source: simulation::trial::TrialError,
    },
    /// A part of a split post-evaluation is missing or wrong.
    #[error(transparent)]
    Part(#[from] PartError),
}

impl PostEvaluationError {
    /// [`PostEvaluationError::Episode`]: `trial`'s episode failed with `source`.
    pub(super) fn episode(trial: &Trial, source: EpisodeError) -> Self {
        Self::Episode {
            strategy: trial.strategy,
            team_size: trial.team_size,
            budget: trial.budget,
            run: trial.run,
            trial: trial.trial,
            source,
        }
    }
}
