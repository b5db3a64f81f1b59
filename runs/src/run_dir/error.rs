//! Why a run directory's files could not be written or read.

use std::path::{Path, PathBuf};

use thiserror::Error;

/// A failure to write, read or lock the files of a run directory. Every variant
/// names the file or the generation at fault.
#[derive(Debug, Error)]
pub enum RunDirError {
    /// A file of the run directory could not be read or written.
    #[error("{}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// Another process holds the run directory's lock (it is evolving or
    /// re-evaluating that run).
    #[error(
        "{} is in use by another process (it holds {}): two processes evolving or re-evaluating the same runs would interleave their writes; wait for it to end, or choose another output_dir",
        dir.display(),
        lock.display()
    )]
    Locked {
        /// The run directory.
        dir: PathBuf,
        /// Its lock file.
        lock: PathBuf,
    },
    /// The run directory was started with another experiment configuration (its
    /// `config.toml` differs; [`check_config`](super::check_config)).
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
    /// The journal's lines are not those its checkpoint was written after: their
    /// SHA-256 differs from the one the checkpoint carries.
    #[error(
        "journal {}: its first {generations} generations do not match the SHA-256 their checkpoint holds (a damaged file, or one changed by hand): neither a log nor the run's next generation is made from it; restore the run's archive or evolve the run again",
        path.display()
    )]
    JournalSha256 {
        /// The journal.
        path: PathBuf,
        /// The generations checked, from 1.
        generations: usize,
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
    /// A file could not be written.
    #[error("cannot write {}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// The MCAP log could not be written.
    #[error("MCAP log {}", path.display())]
    Bag {
        /// The log.
        path: PathBuf,
        /// What the bag layer said.
        #[source]
        source: msgs::bag::BagError,
    },
    /// The MCAP log could not be read, or its generations are not 1, 2, 3, ….
    #[error(transparent)]
    Read(#[from] controller::evolution_log::EvolutionLogError),
    /// The log does not reach the generation asked for.
    #[error("{}: no generation {generation} (the log holds generations 1 to {last})", path.display())]
    NoSuchGeneration {
        /// The log.
        path: PathBuf,
        /// The generation asked for.
        generation: u32,
        /// The last generation it holds (0: none).
        last: u32,
    },
    /// A message names a behaviour that does not exist.
    #[error("{}: generation {generation}", path.display())]
    Behaviour {
        /// The log.
        path: PathBuf,
        /// The generation whose message is wrong.
        generation: u32,
        /// The parse error.
        #[source]
        source: controller::ParseBehaviourError,
    },
    /// A best genome is not a controller's genome.
    #[error("{}: best genome of generation {generation}", path.display())]
    Genome {
        /// The log.
        path: PathBuf,
        /// The generation whose genome is wrong.
        generation: u32,
        /// What is wrong with the genes.
        #[source]
        source: controller::GenomeError,
    },
}

impl RunDirError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_owned(),
            source,
        }
    }
}
