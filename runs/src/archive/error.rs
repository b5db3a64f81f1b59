//! Why a run could not be archived, or an archive read or restored.

use std::path::{Path, PathBuf};

use thiserror::Error;

use crate::reevaluation::ReevaluationError;
use crate::run_dir::RunDirError;

/// A failure to archive a run, to read an archived run or to restore one. Every
/// variant names the file or directory at fault.
#[derive(Debug, Error)]
pub enum ArchivedRunError {
    /// A file could not be read or written.
    #[error("{}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// A file's bytes are not those its checksum says: the archive is corrupt or was
    /// edited, and is not read.
    #[error(
        "{} does not match its sha256 in {} (the archive is corrupt or was edited; restore it from git)",
        path.display(),
        checksums.display()
    )]
    Checksum {
        /// The file.
        path: PathBuf,
        /// The checksum file.
        checksums: PathBuf,
    },
    /// A file of the run directory to archive does not match the checksum beside it
    /// (`stats.csv.sha256`).
    #[error(transparent)]
    Damaged(#[from] msgs::checksum_file::ChecksumError),
    /// A file of the archive is malformed (the checksum file, the manifest, the
    /// statistics) or does not belong to the run it should.
    #[error("{}: {reason}", path.display())]
    Malformed {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        reason: String,
    },
    /// The archive was made with another experiment configuration than the one given.
    #[error(
        "{} was archived from another configuration (its config.toml differs from this experiment's): it cannot stand for this experiment's run",
        dir.display()
    )]
    ConfigMismatch {
        /// The archived run's directory.
        dir: PathBuf,
    },
    /// An archive of the run exists and holds other bytes; archives are never
    /// overwritten.
    #[error(
        "{} already holds an archive of this run that differs from it ({file} differs); an archive is never overwritten: remove that directory to replace it",
        dir.display()
    )]
    Differs {
        /// The existing archive's directory.
        dir: PathBuf,
        /// The first file that differs (or is only in one of them).
        file: String,
    },
    /// The run directory to restore into holds a run of its own, not finished.
    #[error(
        "{} holds a run of its own ({state}); restoring would replace it: remove it to restore the archived run, or leave it and `evolve --resume`",
        dir.display()
    )]
    Occupied {
        /// The run directory.
        dir: PathBuf,
        /// How far that run is.
        state: String,
    },
    /// The archive lacks a best genome that is asked for.
    #[error(
        "{}: the best genome of generation {generation} is not archived (only the generations the post-evaluation's budgets need are)",
        dir.display()
    )]
    NotArchived {
        /// The archived run's directory.
        dir: PathBuf,
        /// The generation asked for.
        generation: u32,
    },
    /// A genome file of the archive is not a genome file.
    #[error(transparent)]
    Genome(#[from] controller::GenomeFileError),
    /// The run's re-evaluation table is not one.
    #[error(transparent)]
    Reevaluation(#[from] ReevaluationError),
    /// The run directory to archive could not be read or locked.
    #[error(transparent)]
    RunDir(#[from] RunDirError),
    /// The experiment could not be written as TOML.
    #[error("cannot write the experiment as TOML")]
    Config(#[from] toml::ser::Error),
}

impl ArchivedRunError {
    pub(crate) fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_owned(),
            source,
        }
    }

    pub(crate) fn malformed(path: &Path, reason: impl Into<String>) -> Self {
        Self::Malformed {
            path: path.to_owned(),
            reason: reason.into(),
        }
    }
}
