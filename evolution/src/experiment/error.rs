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
    /// Not TOML (the message gives line and column; for an integer TOML cannot
    /// hold, how to write a seed from 2^63 on). The parser's message is this
    /// error's own, not a cause behind it, so that it is said once.
    #[error("{source}{hint}", source = .0, hint = big_integer_hint(.0))]
    Syntax(toml::de::Error),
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

/// For a TOML integer of 2^63 or more (which TOML cannot hold), how a seed that
/// large is written; else nothing.
fn big_integer_hint(error: &toml::de::Error) -> &'static str {
    if error.message().contains("too large") {
        "(TOML integers end at 2^63 - 1: write a seed from 2^63 to 2^64 - 1 as a string of its digits, seed = \"18446744073709551615\")"
    } else {
        ""
    }
}
