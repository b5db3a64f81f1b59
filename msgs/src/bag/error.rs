//! Errors of bag writing and reading.

use crate::CdrError;

/// Why a bag could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    /// The file could not be created, read or flushed.
    #[error("bag I/O: {0}")]
    Io(#[from] std::io::Error),
    /// The MCAP layer failed (malformed file, writer already failed, …).
    #[error("MCAP: {0}")]
    Mcap(#[from] mcap::McapError),
    /// A message could not be encoded or decoded.
    #[error("CDR: {0}")]
    Cdr(#[from] CdrError),
    /// A topic was used with two different message types.
    #[error("topic {topic} carries {existing}, not {requested}")]
    TopicTypeMismatch {
        /// The topic.
        topic: String,
        /// Type the topic was first registered with.
        existing: String,
        /// Type now asked for.
        requested: String,
    },
    /// A topic was declared twice with different QoS.
    #[error("topic {0} was already declared with another QoS")]
    TopicQosMismatch(String),
    /// A message was decoded as a type other than its channel's schema.
    #[error("message on {topic} has schema {found}, not {expected}")]
    SchemaMismatch {
        /// The topic.
        topic: String,
        /// Type asked for.
        expected: String,
        /// Schema name stored in the bag.
        found: String,
    },
}
