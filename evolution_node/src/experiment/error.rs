//! Why an experiment could not be read.

use std::path::PathBuf;

use thiserror::Error;

use super::overrides::OverrideError;

/// A bad experiment file or override. Every variant past reading names the field.
#[derive(Debug, Error)]
pub enum ExperimentError {
    /// The file could not be read.
    #[error("cannot read experiment file {}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// Not TOML (the message gives line and column).
    #[error("{0}")]
    Syntax(#[source] toml::de::Error),
    /// An override could not be applied.
    #[error(transparent)]
    Override(#[from] OverrideError),
    /// A field that is unknown, missing or of the wrong type.
    #[error("{field}: {message}")]
    Schema {
        /// Dotted path of the field (for an unknown field, the field itself).
        field: String,
        /// What is wrong with it.
        message: String,
    },
    /// A field whose value is out of range or inconsistent with another field.
    #[error("{field}: {reason}")]
    Invalid {
        /// Dotted path of the field.
        field: String,
        /// What it must satisfy.
        reason: String,
    },
}
