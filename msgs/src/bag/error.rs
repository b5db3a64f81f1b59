//! Errors of bag writing and reading.

use crate::CdrError;

/// Why a bag could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    /// The file could not be created, read, written or flushed (e.g. the disk is
    /// full): the system's error, also when it came up through the MCAP layer.
    #[error("bag I/O: {0}")]
    Io(#[from] std::io::Error),
    /// The MCAP layer failed (malformed file, writer already failed, …).
    #[error("MCAP: {0}")]
    Mcap(#[source] mcap::McapError),
    /// A record declares a field (a string, a map, an attachment's data) longer
    /// than the bytes left in the record: the file is malformed, and reading the
    /// field would have allocated what it declares.
    #[error(
        "MCAP record 0x{opcode:02x} declares a field of {declared} bytes with {available} left in the record"
    )]
    FieldLength {
        /// The record's opcode.
        opcode: u8,
        /// The length the field declares.
        declared: u64,
        /// The bytes left in the record where the field starts.
        available: usize,
    },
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

impl From<mcap::McapError> for BagError {
    /// The MCAP layer's I/O errors become [`BagError::Io`], so that the system's
    /// reason (`No space left on device`) is the error's own message, not a cause
    /// behind "I/O error from writing".
    fn from(error: mcap::McapError) -> Self {
        match error {
            mcap::McapError::Io(error) => Self::Io(error),
            other => Self::Mcap(other),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_io_error_from_the_mcap_layer_keeps_the_system_s_reason() {
        let full = std::io::Error::from_raw_os_error(28);
        let error = BagError::from(mcap::McapError::Io(full));
        assert!(
            matches!(&error, BagError::Io(e) if e.raw_os_error() == Some(28)),
            "{error:?}"
        );
        assert!(
            error.to_string().contains("No space left on device"),
            "{error}"
        );
        let other = BagError::from(mcap::McapError::BadMagic);
        assert!(matches!(other, BagError::Mcap(_)), "{other:?}");
    }
}
