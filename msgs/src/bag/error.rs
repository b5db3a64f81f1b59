//! Errors of bag writing and reading.

use crate::CdrError;

/// Why a bag could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    /// The file could not be created, read, written or flushed (e.g. the disk is
    /// full): the system's error, also when it came up through the MCAP layer. Its
    /// message is this error's own, not a cause behind it, so that it is said once.
    #[error("bag I/O: {0}")]
    Io(std::io::Error),
    /// The MCAP layer failed (malformed file, a CRC that does not match, writer
    /// already failed, …). Its message is this error's own, not a cause behind it,
    /// so that it is said once.
    #[error("MCAP: {0}")]
    Mcap(mcap::McapError),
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
    /// A chunk whose bytes are all in the file does not check out: its CRC, its
    /// LZ4 frame's content checksum or its compressed stream is wrong, or its
    /// records do not fit in it. The file is damaged (a flipped bit, a bad disk),
    /// not cut short by its writer (that is [`BagError::is_cut_short`]).
    #[error("chunk {index} (at byte {offset} of the file) is corrupt")]
    CorruptChunk {
        /// The chunk's position among the file's chunks, from 0.
        index: u64,
        /// The file offset of the chunk record (its opcode byte).
        offset: u64,
        /// What does not check out.
        #[source]
        source: Box<BagError>,
    },
    /// An LZ4 frame does not decode to its chunk's uncompressed size, or its
    /// content checksum does not match what it decodes to.
    #[error("its LZ4 frame {0}")]
    Lz4Frame(String),
    /// A record declares a length that runs past the end of the file, and yet the
    /// file ends with the closing magic: a length (or an opcode) is damaged (a
    /// writer that stopped mid-record leaves no closing magic).
    #[error(
        "the record at byte {offset} runs past the end of the file, which yet ends with the closing magic: a length or opcode is damaged"
    )]
    DamagedLength {
        /// The file offset of the record (its opcode byte).
        offset: u64,
    },
    /// A message could not be encoded or decoded.
    #[error(transparent)]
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

impl BagError {
    /// Whether the error says only that the file ends inside a record: what a
    /// writer that was stopped (killed, out of disk) leaves, read up to its last
    /// complete chunk. Every other error of a read says the bytes that are there
    /// are wrong (a CRC, a checksum, a length, a record that does not parse).
    pub fn is_cut_short(&self) -> bool {
        matches!(self, BagError::Mcap(mcap::McapError::UnexpectedEof))
    }
}

impl From<std::io::Error> for BagError {
    fn from(error: std::io::Error) -> Self {
        Self::Io(error)
    }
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
        // Said once: the system's reason is the message, not also a cause.
        assert_eq!(
            error.to_string(),
            "bag I/O: No space left on device (os error 28)"
        );
        assert!(std::error::Error::source(&error).is_none(), "{error:?}");
        let other = BagError::from(mcap::McapError::BadMagic);
        assert!(matches!(other, BagError::Mcap(_)), "{other:?}");
    }
}
