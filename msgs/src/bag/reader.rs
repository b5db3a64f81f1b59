//! [`BagReader`]: reads back MCAP files of the `ros2` profile.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use super::bounded;
use super::{BagError, QOS_METADATA_KEY, TYPE_HASH_METADATA_KEY};
use crate::{RosMessage, decode_cdr};

/// An MCAP file starts with the magic bytes. A file cut off within them (empty,
/// say: its writer met a full disk before its first bytes reached it) is an MCAP
/// file cut off before its first record, holding nothing.
pub(super) fn check_magic(bytes: &[u8]) -> Result<(), BagError> {
    if bytes.starts_with(mcap::MAGIC) || mcap::MAGIC.starts_with(bytes) {
        Ok(())
    } else {
        Err(BagError::Mcap(mcap::McapError::BadMagic))
    }
}

/// An MCAP file, mapped from disk ([`BagReader::open`]) or held in memory
/// ([`BagReader::from_bytes`]).
pub struct BagReader {
    bytes: Contents,
}

/// The bytes of a bag.
enum Contents {
    Owned(Vec<u8>),
    /// Mapped read-only: only the pages a read touches come into memory, so a
    /// sparse 4 GiB file with a few kB of data costs a few kB.
    Mapped(memmap2::Mmap),
}

impl std::ops::Deref for Contents {
    type Target = [u8];

    fn deref(&self) -> &[u8] {
        match self {
            Contents::Owned(bytes) => bytes,
            Contents::Mapped(map) => map,
        }
    }
}

/// One recorded message.
pub struct BagMessage<'a> {
    message: mcap::Message<'a>,
}

/// A topic of a bag, from its summary.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TopicInfo {
    /// Topic name.
    pub topic: String,
    /// Schema name, e.g. `"foraging_msgs/msg/FootBotSensors"`.
    pub type_name: String,
    /// Schema encoding (`ros2msg` in our bags).
    pub schema_encoding: String,
    /// Message encoding (`cdr` in our bags).
    pub message_encoding: String,
    /// The `offered_qos_profiles` YAML, if the channel has it.
    pub offered_qos_profiles: Option<String>,
    /// The `topic_type_hash` (RIHS01), if the channel has it.
    pub topic_type_hash: Option<String>,
    /// Messages on the topic, from the statistics (0 if the bag has none).
    pub message_count: u64,
}

/// A metadata record of a bag.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BagMetadata {
    /// Name of the record, e.g. `"experiment"`.
    pub name: String,
    /// Its key-value entries.
    pub entries: BTreeMap<String, String>,
}

/// The statistics record of a bag.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BagStatistics {
    /// Messages in the bag.
    pub message_count: u64,
    /// Schemas.
    pub schema_count: u16,
    /// Channels.
    pub channel_count: u32,
    /// Metadata records.
    pub metadata_count: u32,
    /// Chunks.
    pub chunk_count: u32,
    /// Earliest log time, ns.
    pub message_start_time: u64,
    /// Latest log time, ns.
    pub message_end_time: u64,
}

impl BagReader {
    /// Maps the bag file at `path` (read-only; nothing is read until a read needs
    /// it).
    ///
    /// A finished bag is never changed in place (the stack's writers write a
    /// temporary file and rename it; `bag record` only appends), so the mapping
    /// stays valid. A file that another program cuts shorter while it is read would
    /// end the reading process (SIGBUS), as for any reader that maps files.
    ///
    /// # Errors
    /// [`BagError::Io`] if the file cannot be opened or mapped.
    pub fn open(path: impl AsRef<Path>) -> Result<Self, BagError> {
        let file = std::fs::File::open(path)?;
        if file.metadata()?.len() == 0 {
            return Ok(Self::from_bytes(Vec::new()));
        }
        // SAFETY: the map is read-only and only read through shared slices; see
        // above for a file changed underneath it.
        let map = unsafe { memmap2::Mmap::map(&file)? };
        Ok(Self {
            bytes: Contents::Mapped(map),
        })
    }

    /// Wraps the bytes of an MCAP file.
    pub fn from_bytes(bytes: Vec<u8>) -> Self {
        Self {
            bytes: Contents::Owned(bytes),
        }
    }

    /// The file's bytes.
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// The messages, in file order (log-time order for bags written in it), read to
    /// the end of the file with every check the format offers (each chunk's CRC
    /// before its first message, LZ4 frames' content checksums, the data and
    /// summary sections' CRCs; `bounded`'s module documentation).
    ///
    /// # Errors
    /// [`BagError::Mcap`] if the file does not start like an MCAP file; each item
    /// is an error if the data is malformed or damaged there
    /// ([`BagError::CorruptChunk`] naming the chunk and its offset, a section's
    /// CRC), or if the file ends early ([`BagError::is_cut_short`]).
    pub fn messages(
        &self,
    ) -> Result<impl Iterator<Item = Result<BagMessage<'_>, BagError>>, BagError> {
        check_magic(&self.bytes)?;
        let stream = bounded::Messages::new(&self.bytes, false);
        Ok(stream.map(|m| Ok(BagMessage { message: m? })))
    }

    /// The messages on `topic`, decoded as `T`, with their log times.
    ///
    /// # Errors
    /// As [`BagReader::messages`] and [`BagMessage::decode`].
    pub fn read_topic<T: RosMessage>(&self, topic: &str) -> Result<Vec<(u64, T)>, BagError> {
        let mut out = Vec::new();
        for message in self.messages()? {
            let message = message?;
            if message.topic() == topic {
                out.push((message.log_time(), message.decode()?));
            }
        }
        Ok(out)
    }

    /// The topics listed in the summary, sorted by name.
    ///
    /// # Errors
    /// [`BagError::Mcap`] if the summary is malformed or its CRC does not match; an
    /// empty list if there is none.
    pub fn topics(&self) -> Result<Vec<TopicInfo>, BagError> {
        let Some(summary) = bounded::summary(&self.bytes)? else {
            return Ok(Vec::new());
        };
        let counts = summary
            .stats
            .as_ref()
            .map(|s| s.channel_message_counts.clone())
            .unwrap_or_default();
        let mut topics: Vec<TopicInfo> = summary
            .channels
            .iter()
            .map(|channel| {
                let schema = channel.schema.as_deref();
                TopicInfo {
                    topic: channel.topic.clone(),
                    type_name: schema.map(|s| s.name.clone()).unwrap_or_default(),
                    schema_encoding: schema.map(|s| s.encoding.clone()).unwrap_or_default(),
                    message_encoding: channel.message_encoding.clone(),
                    offered_qos_profiles: channel.metadata.get(QOS_METADATA_KEY).cloned(),
                    topic_type_hash: channel.metadata.get(TYPE_HASH_METADATA_KEY).cloned(),
                    message_count: counts.get(&channel.id).copied().unwrap_or(0),
                }
            })
            .collect();
        topics.sort_by(|a, b| a.topic.cmp(&b.topic));
        Ok(topics)
    }

    /// The statistics record, if the bag has one.
    ///
    /// # Errors
    /// [`BagError::Mcap`] if the summary is malformed.
    pub fn statistics(&self) -> Result<Option<BagStatistics>, BagError> {
        let stats = bounded::summary(&self.bytes)?.and_then(|s| s.stats);
        Ok(stats.map(|s| BagStatistics {
            message_count: s.message_count,
            schema_count: s.schema_count,
            channel_count: s.channel_count,
            metadata_count: s.metadata_count,
            chunk_count: s.chunk_count,
            message_start_time: s.message_start_time,
            message_end_time: s.message_end_time,
        }))
    }

    /// The metadata records, in file order, found by the summary's index (with
    /// the summary's and the data section's CRCs checked).
    ///
    /// # Errors
    /// [`BagError::Mcap`] if the summary or a metadata record is malformed, or a
    /// section's CRC does not match.
    pub fn metadata(&self) -> Result<Vec<BagMetadata>, BagError> {
        let Some(summary) = bounded::summary(&self.bytes)? else {
            return Ok(Vec::new());
        };
        bounded::check_data_section(&self.bytes)?;
        let mut indexes = summary.metadata_indexes;
        indexes.sort_by_key(|i| i.offset);
        indexes
            .iter()
            .map(|index| {
                let record = bounded::metadata(&self.bytes, index)?;
                Ok(BagMetadata {
                    name: record.name,
                    entries: record.metadata,
                })
            })
            .collect()
    }
}

impl<'a> BagMessage<'a> {
    pub(super) fn new(message: mcap::Message<'a>) -> Self {
        Self { message }
    }

    pub(super) fn message(&self) -> &mcap::Message<'a> {
        &self.message
    }

    /// Topic of the message.
    pub fn topic(&self) -> &str {
        &self.message.channel.topic
    }

    /// Log time, ns.
    pub fn log_time(&self) -> u64 {
        self.message.log_time
    }

    /// Publish time, ns.
    pub fn publish_time(&self) -> u64 {
        self.message.publish_time
    }

    /// Sequence number within its channel.
    pub fn sequence(&self) -> u32 {
        self.message.sequence
    }

    /// The QoS its channel's `offered_qos_profiles` names, if it has a readable one.
    pub fn offered_qos(&self) -> Option<super::TopicQos> {
        self.message
            .channel
            .metadata
            .get(QOS_METADATA_KEY)
            .and_then(|yaml| super::TopicQos::from_offered_qos_profiles_yaml(yaml))
    }

    /// Schema name of the message's channel ("" if schemaless).
    pub fn schema_name(&self) -> &str {
        schema(&self.message.channel).map_or("", |s| s.name.as_str())
    }

    /// The serialized message: CDR with its encapsulation header.
    pub fn cdr(&self) -> &[u8] {
        &self.message.data
    }

    /// Decodes the message as `T`.
    ///
    /// # Errors
    /// [`BagError::SchemaMismatch`] if the channel's schema is not `T`'s,
    /// [`BagError::Cdr`] if the bytes do not decode.
    pub fn decode<T: RosMessage>(&self) -> Result<T, BagError> {
        if self.schema_name() != T::TYPE_NAME {
            return Err(BagError::SchemaMismatch {
                topic: self.topic().to_owned(),
                expected: T::TYPE_NAME.to_owned(),
                found: self.schema_name().to_owned(),
            });
        }
        Ok(decode_cdr(self.cdr())?)
    }
}

fn schema<'c, 'a>(channel: &'c Arc<mcap::Channel<'a>>) -> Option<&'c mcap::Schema<'a>> {
    channel.schema.as_deref()
}
