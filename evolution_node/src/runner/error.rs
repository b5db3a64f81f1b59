//! Why an evolutionary run could not be carried out.

use std::path::PathBuf;

use thiserror::Error;

use crate::ea::EvolutionError;
use crate::evaluation::EvaluatorSetupError;
use crate::run_dir::RunDirError;

/// A failure of one evolutionary run. Every variant names the file or run at fault.
#[derive(Debug, Error)]
pub enum RunError {
    /// The run directory holds a run started, not finished, and `--resume` was not given.
    #[error("{} holds an unfinished run; pass --resume to continue it", dir.display())]
    NotResumed {
        /// The run directory.
        dir: PathBuf,
    },
    /// The run directory was started with another experiment configuration.
    #[error(
        "{} was started with another configuration (its config.toml differs from this experiment's); choose another output_dir or restore the configuration",
        dir.display()
    )]
    ConfigMismatch {
        /// The run directory.
        dir: PathBuf,
    },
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
