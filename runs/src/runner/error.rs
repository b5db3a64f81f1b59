//! Why an evolutionary run could not be carried out.

use std::path::PathBuf;

use thiserror::Error;

use crate::run_dir::RunDirError;
use evolution::ea::EvolutionError;
use evolution::evaluation::EvaluatorSetupError;

/// A failure of one evolutionary run. Every variant names the file or run at fault.
#[derive(Debug, Error)]
pub enum RunError {
    /// The run directory holds a run started, not finished, and `--resume` was not given.
    #[error("{} holds an unfinished run; pass --resume to continue it", dir.display())]
    NotResumed {
        /// The run directory.
        dir: PathBuf,
    },
    /// The run is finished but files it wrote from its journal are missing, and
    /// `--resume` (which writes them again) was not given.
    #[error(
        "{} holds a finished run whose {missing} is missing; pass --resume to write it again from the run's journal",
        dir.display()
    )]
    ResultsMissing {
        /// The run directory.
        dir: PathBuf,
        /// The missing files, e.g. `log.mcap and stats.csv`.
        missing: String,
    },
    /// The run is finished, files it wrote from its journal are missing, and the
    /// journal does not hold every generation to write them again from.
    #[error(
        "{} holds a finished run whose {missing} is missing, and its journal holds {journalled} of its {generations} generations: it cannot be written again; evolve the run anew (move the directory away)",
        dir.display()
    )]
    CannotRebuild {
        /// The run directory.
        dir: PathBuf,
        /// The missing files.
        missing: String,
        /// Generations in the journal.
        journalled: usize,
        /// Generations of the run.
        generations: u32,
    },
    /// A result file does not match its checksum.
    #[error(transparent)]
    Damaged(#[from] msgs::checksum_file::ChecksumError),
    /// The experiment could not be written as TOML.
    #[error("cannot write the experiment as TOML")]
    Config(#[from] toml::ser::Error),
    /// No evaluator could be set up.
    #[error(transparent)]
    Evaluator(#[from] EvaluatorSetupError),
    /// The EA failed (an episode failed, or the checkpoint does not fit).
    #[error(transparent)]
    Evolution(#[from] EvolutionError),
    /// A file of the run directory could not be read, written or locked.
    #[error(transparent)]
    RunDir(#[from] RunDirError),
    /// The run directory holds an archived run that cannot be read.
    #[error(transparent)]
    Archive(#[from] crate::archive::ArchivedRunError),
    /// One run of an experiment failed.
    #[error("run {name} failed")]
    Run {
        /// The run directory's name.
        name: String,
        /// Why.
        #[source]
        source: Box<RunError>,
    },
}
