//! Why an evolutionary run could not be carried out.

use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::ea::EvolutionError;
use crate::evaluation::EvaluatorSetupError;
use crate::runlog::RunLogError;

/// A failure of one evolutionary run. Every variant names the file or run at fault.
#[derive(Debug, Error)]
pub enum RunError {
    /// A file of the run directory could not be read or written.
    #[error("{}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// Another process holds the run directory's lock (it is evolving that run).
    #[error(
        "{} is in use by another process (it holds {}): two evolution processes on the same runs would interleave their generations; wait for it to end, or choose another output_dir",
        dir.display(),
        lock.display()
    )]
    Locked {
        /// The run directory.
        dir: PathBuf,
        /// Its lock file.
        lock: PathBuf,
    },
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
    /// `checkpoint.json` is not a checkpoint of this run.
    #[error("checkpoint {}: {reason}", path.display())]
    Checkpoint {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// The journal holds fewer generations than its checkpoint has gone past.
    #[error(
        "journal {} holds {journalled} generations, but the checkpoint is at generation {checkpoint}",
        path.display()
    )]
    JournalBehind {
        /// The journal.
        path: PathBuf,
        /// Complete generations found, from 1.
        journalled: u32,
        /// The checkpoint's next generation.
        checkpoint: u32,
    },
    /// A line of the journal is not the generation it should be.
    #[error("journal {} line {line}: {reason}", path.display())]
    JournalLine {
        /// The journal.
        path: PathBuf,
        /// The line, 1-based.
        line: usize,
        /// What is wrong with it.
        reason: String,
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
    /// The log could not be written.
    #[error(transparent)]
    Log(#[from] RunLogError),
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

impl RunError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_owned(),
            source,
        }
    }
}
