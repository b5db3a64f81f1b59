//! [`BagWriter`]: records typed messages into an MCAP file of the `ros2` profile.

use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::marker::PhantomData;
use std::path::Path;

use mcap::records::{MessageHeader, Metadata};

use super::{
    BagError, MESSAGE_ENCODING, PROFILE, QOS_METADATA_KEY, SCHEMA_ENCODING, SOFTWARE_METADATA,
    TYPE_HASH_METADATA_KEY, TopicQos, software_metadata,
};
use crate::topics::Topic;
use crate::{RosMessage, encode_cdr_into};

/// Chunk compression of a bag.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BagCompression {
    /// Uncompressed chunks.
    None,
    /// Zstandard (rosbag2's and Foxglove's usual choice).
    Zstd,
    /// LZ4 (faster, larger).
    Lz4,
}

/// How a bag is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BagOptions {
    /// Chunk compression.
    pub compression: BagCompression,
    /// Target uncompressed size of a chunk, bytes.
    pub chunk_size: u64,
}

impl Default for BagOptions {
    /// Zstd chunks of 1 MiB.
    fn default() -> Self {
        Self {
            compression: BagCompression::Zstd,
            chunk_size: mcap::WriteOptions::DEFAULT_CHUNK_SIZE,
        }
    }
}

impl BagOptions {
    fn to_mcap(self) -> mcap::WriteOptions {
        let compression = match self.compression {
            BagCompression::None => None,
            BagCompression::Zstd => Some(mcap::Compression::Zstd),
            BagCompression::Lz4 => Some(mcap::Compression::Lz4),
        };
        mcap::WriteOptions::new()
            .profile(PROFILE)
            .library(format!(
                "{}; {}",
                crate::software(),
                mcap::LIBRARY_IDENTIFIER
            ))
            .compression(compression)
            .chunk_size(Some(self.chunk_size))
            // Multi-threaded zstd frames differ from single-threaded ones; one
            // thread keeps the bytes independent of the machine.
            .compression_threads(0)
    }
}

/// A topic registered in the bag.
struct Channel {
    id: u16,
    type_name: &'static str,
    qos: TopicQos,
    next_sequence: u32,
}

/// A topic declared in a [`BagWriter`], carrying messages of type `T`: written to
/// with [`BagWriter::write_on`], which looks no name up (a recorder writing every
/// topic at every tick keeps one per topic).
#[derive(Debug)]
pub struct ChannelHandle<T> {
    index: usize,
    message: PhantomData<fn(&T)>,
}

impl<T> Clone for ChannelHandle<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for ChannelHandle<T> {}

/// Writes typed messages to an MCAP file of the `ros2` profile.
///
/// Schemas and channels are added on first use, in the order of first use, so
/// the same sequence of calls always gives the same bytes. Call [`finish`]
/// (`BagWriter::finish`) to write the summary; a bag dropped unfinished is
/// finished on a best-effort basis with errors ignored.
///
/// [`finish`]: BagWriter::finish
pub struct BagWriter<W: Write + Seek = BufWriter<File>> {
    mcap: mcap::Writer<W>,
    /// Each message type's schema id and RIHS01 type hash, by type name.
    schemas: HashMap<&'static str, (u16, String)>,
    /// The channels in the order they were added; a [`ChannelHandle`] is an index.
    channels: Vec<Channel>,
    /// Each channel's index by topic name.
    channel_index: HashMap<String, usize>,
    scratch: Vec<u8>,
}

impl BagWriter<BufWriter<File>> {
    /// Creates (or truncates) the bag file at `path`.
    ///
    /// # Errors
    /// [`BagError::Io`] if the file cannot be created, [`BagError::Mcap`] if the
    /// MCAP header cannot be written.
    pub fn create(path: impl AsRef<Path>, options: BagOptions) -> Result<Self, BagError> {
        let file = File::create(path)?;
        Self::new(BufWriter::new(file), options)
    }
}

impl<W: Write + Seek> BagWriter<W> {
    /// Starts a bag on any seekable writer (a file, a `Cursor<Vec<u8>>`): the
    /// header, then the [`SOFTWARE_METADATA`] record naming this build.
    ///
    /// # Errors
    /// [`BagError::Mcap`] if the MCAP header cannot be written.
    pub fn new(writer: W, options: BagOptions) -> Result<Self, BagError> {
        let mut bag = Self {
            mcap: options.to_mcap().create(writer)?,
            schemas: HashMap::new(),
            channels: Vec::new(),
            channel_index: HashMap::new(),
            scratch: Vec::with_capacity(1024),
        };
        bag.add_metadata(SOFTWARE_METADATA, software_metadata())?;
        Ok(bag)
    }

    /// Registers `topic` with message type `T` and the QoS its publisher offers.
    /// Topics written without a declaration get [`TopicQos::RELIABLE`];
    /// declare latched topics (e.g. `/arena/markers`) with [`TopicQos::LATCHED`]
    /// before their first message.
    ///
    /// Declaring a topic again with the same type and QoS does nothing. Returns
    /// the topic's handle for [`BagWriter::write_on`].
    ///
    /// # Errors
    /// [`BagError::TopicTypeMismatch`] or [`BagError::TopicQosMismatch`] if the
    /// topic exists with another type or QoS; [`BagError::Mcap`] on write errors.
    pub fn declare_topic<T: RosMessage>(
        &mut self,
        topic: &str,
        qos: TopicQos,
    ) -> Result<ChannelHandle<T>, BagError> {
        let index = match self.channel_index.get(topic) {
            Some(&index) => {
                let channel = &self.channels[index];
                check_type::<T>(topic, channel)?;
                if channel.qos != qos {
                    return Err(BagError::TopicQosMismatch(topic.to_owned()));
                }
                index
            }
            None => self.add_channel::<T>(topic, qos)?,
        };
        Ok(ChannelHandle {
            index,
            message: PhantomData,
        })
    }

    /// Registers `name` (the full name `topic` resolves to) as the registered
    /// `topic`: its message type and the QoS it is offered with live (see
    /// [`BagWriter::declare_topic`]).
    ///
    /// # Errors
    /// As [`BagWriter::declare_topic`].
    pub fn declare<T: RosMessage>(
        &mut self,
        name: &str,
        topic: &Topic<T>,
    ) -> Result<ChannelHandle<T>, BagError> {
        self.declare_topic::<T>(name, topic.qos().policies)
    }

    /// Writes a metadata record (e.g. an experiment's configuration).
    ///
    /// # Errors
    /// [`BagError::Mcap`] on write errors.
    pub fn add_metadata(
        &mut self,
        name: &str,
        metadata: BTreeMap<String, String>,
    ) -> Result<(), BagError> {
        self.mcap.write_metadata(&Metadata {
            name: name.to_owned(),
            metadata,
        })?;
        Ok(())
    }

    /// Records `msg` on `topic` at `log_time_ns` (nanoseconds of simulation
    /// time), which is also its publish time.
    ///
    /// # Errors
    /// [`BagError::TopicTypeMismatch`] if `topic` carries another type,
    /// [`BagError::Cdr`] if the message cannot be encoded (never for this
    /// crate's types), [`BagError::Mcap`] on write errors.
    pub fn write<T: RosMessage>(
        &mut self,
        topic: &str,
        log_time_ns: u64,
        msg: &T,
    ) -> Result<(), BagError> {
        let index = match self.channel_index.get(topic) {
            Some(&index) => {
                check_type::<T>(topic, &self.channels[index])?;
                index
            }
            None => self.add_channel::<T>(topic, TopicQos::RELIABLE)?,
        };
        self.write_at(index, log_time_ns, msg)
    }

    /// Records `msg` on the topic `channel` was declared as, at `log_time_ns`
    /// (as [`BagWriter::write`], the same bytes).
    ///
    /// # Errors
    /// [`BagError::Cdr`] if the message cannot be encoded (never for this crate's
    /// types), [`BagError::Mcap`] on write errors.
    ///
    /// # Panics
    /// If `channel` is another writer's (one with fewer topics).
    pub fn write_on<T: RosMessage>(
        &mut self,
        channel: ChannelHandle<T>,
        log_time_ns: u64,
        msg: &T,
    ) -> Result<(), BagError> {
        self.write_at(channel.index, log_time_ns, msg)
    }

    fn write_at<T: RosMessage>(
        &mut self,
        index: usize,
        log_time_ns: u64,
        msg: &T,
    ) -> Result<(), BagError> {
        let channel = &mut self.channels[index];
        let header = MessageHeader {
            channel_id: channel.id,
            sequence: channel.next_sequence,
            log_time: log_time_ns,
            publish_time: log_time_ns,
        };
        channel.next_sequence = channel.next_sequence.wrapping_add(1);
        self.scratch.clear();
        encode_cdr_into(msg, &mut self.scratch)?;
        self.mcap.write_to_known_channel(&header, &self.scratch)?;
        Ok(())
    }

    /// Closes the chunk being written and flushes the file: whatever was recorded
    /// so far survives a crash of the writer (a reader recovers the file up to its
    /// last complete chunk). Calling it at points fixed by the data (e.g. every
    /// N ticks) keeps the bytes a pure function of the messages.
    ///
    /// # Errors
    /// [`BagError::Mcap`] or [`BagError::Io`] if the chunk cannot be written.
    pub fn flush(&mut self) -> Result<(), BagError> {
        self.mcap.flush()?;
        Ok(())
    }

    /// Writes the last chunk, the summary (schemas, channels, statistics,
    /// indexes) and the footer, flushes, and returns the underlying writer.
    ///
    /// # Errors
    /// [`BagError::Mcap`] or [`BagError::Io`] if the end of the file cannot be
    /// written.
    pub fn finish(mut self) -> Result<W, BagError> {
        self.mcap.finish()?;
        let mut inner = self.mcap.into_inner();
        inner.flush()?;
        Ok(inner)
    }

    /// Adds `topic` as a channel of `T`; returns its index.
    fn add_channel<T: RosMessage>(
        &mut self,
        topic: &str,
        qos: TopicQos,
    ) -> Result<usize, BagError> {
        let (schema_id, type_hash) = match self.schemas.get(T::TYPE_NAME) {
            Some((id, hash)) => (*id, hash.clone()),
            None => {
                let id =
                    self.mcap
                        .add_schema(T::TYPE_NAME, SCHEMA_ENCODING, T::SCHEMA.as_bytes())?;
                let hash = crate::type_hash::type_hash::<T>();
                self.schemas.insert(T::TYPE_NAME, (id, hash.clone()));
                (id, hash)
            }
        };
        let metadata = BTreeMap::from([
            (QOS_METADATA_KEY.to_owned(), qos.offered_qos_profiles_yaml()),
            (TYPE_HASH_METADATA_KEY.to_owned(), type_hash),
        ]);
        let id = self
            .mcap
            .add_channel(schema_id, topic, MESSAGE_ENCODING, &metadata)?;
        let channel = Channel {
            id,
            type_name: T::TYPE_NAME,
            qos,
            next_sequence: 0,
        };
        self.channels.push(channel);
        self.channel_index
            .insert(topic.to_owned(), self.channels.len() - 1);
        Ok(self.channels.len() - 1)
    }
}

fn check_type<T: RosMessage>(topic: &str, channel: &Channel) -> Result<(), BagError> {
    if channel.type_name == T::TYPE_NAME {
        Ok(())
    } else {
        Err(BagError::TopicTypeMismatch {
            topic: topic.to_owned(),
            existing: channel.type_name.to_owned(),
            requested: T::TYPE_NAME.to_owned(),
        })
    }
}
