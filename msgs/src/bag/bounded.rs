//! Reading an MCAP file's records with a bound on every length the file declares.
//!
//! The `mcap` crate trusts two kinds of length from the file and allocates them
//! before it knows the bytes are there: a record's length (a 33 TB request from a
//! 100 kB file, the `bag_reader` fuzz target's first finding) and, inside a record,
//! a string's u32 length prefix (its parser reserves up to 4 GiB for one string: the
//! second finding, a schema record in the summary). One rule bounds both here:
//!
//! - a record is at most [`record_length_limit`] long (the file's length, at least
//!   [`RECORD_LENGTH_FLOOR`], since a record in a compressed chunk may be longer than
//!   the file, and at most [`RECORD_LENGTH_MAX`], however long the file);
//! - every length-prefixed field of a record (strings, string maps, integer maps,
//!   the room for an attachment's data) fits in the bytes of the record after it,
//!   checked by [`check_lengths`] before the record is handed to
//!   [`mcap::parse_record`].
//!
//! Every reader of bags in the workspace goes through [`Records`] (messages, the
//! summary, metadata records, the scan of a damaged file), so none calls the
//! crate's own readers (`MessageStream`, `Summary::read`, `read::metadata`,
//! `read::LinearReader`), which apply neither bound.
//!
//! Every read also checks what the format offers against flipped bits (docs/RELIABILITY.md;
//! Python's `mcap` with `validate_crcs=True` is the reference):
//!
//! - each chunk's uncompressed CRC, before any record of the chunk is yielded (the
//!   crate's `prevalidate_chunk_crcs`: checked only after the chunk, a damaged
//!   chunk would yield wrong records first), each chunk read on its own so that an
//!   error names the chunk and its offset ([`BagError::CorruptChunk`]);
//! - the data section's CRC at the data end record and the summary section's CRC
//!   at the footer (the crate's `validate_data_section_crc` and
//!   `validate_summary_section_crc`), in a read from the file's start;
//! - by hand, what the crate does not check: an LZ4 chunk's frame through its end
//!   mark and content checksum ([`check_lz4_frame`]), and the summary's CRC when the
//!   summary is read on its own from the footer ([`summary`]).
//!
//! Zstandard frames carry no checksum (the crate's writer leaves zstd's checksum
//! flag off), so the chunk CRC is all there is to check of them.

use std::collections::BTreeSet;
use std::io::Read;
use std::sync::Arc;

use mcap::read::ChannelAccumulator;
use mcap::records::{MetadataIndex, Record, Statistics, op};
use mcap::sans_io::{LinearReadEvent, LinearReader, LinearReaderOptions};

use super::BagError;

/// The longest record accepted when the file is shorter: a record in a compressed
/// chunk may be longer than the file, and none of ours comes near this.
pub(super) const RECORD_LENGTH_FLOOR: usize = 64 << 20;

/// The longest record accepted in any file: 256 MiB (our chunks are about 1 MiB,
/// other writers' default to at most a few MiB). A record is copied and a chunk
/// decompressed into memory whole, so this bounds what one damaged or hostile
/// length can cost, however long the file (a sparse one included).
pub(super) const RECORD_LENGTH_MAX: usize = 256 << 20;

/// The longest record accepted in a file of `file_length` bytes.
pub(super) fn record_length_limit(file_length: usize) -> usize {
    file_length.clamp(RECORD_LENGTH_FLOOR, RECORD_LENGTH_MAX)
}

/// The opcode of the record inside which `bytes` end, found by walking the file's
/// records by their lengths from the leading magic; `None` if the file ends
/// between records or after its footer.
pub(super) fn record_cut_short(bytes: &[u8]) -> Option<u8> {
    let mut offset = mcap::MAGIC.len();
    while offset < bytes.len() {
        let opcode = bytes[offset];
        let Some(length) = bytes.get(offset + 1..offset + 9) else {
            return Some(opcode);
        };
        let length = u64::from_le_bytes(length.try_into().expect("8 bytes"));
        let end = usize::try_from(length)
            .ok()
            .and_then(|length| (offset + 9).checked_add(length));
        match end {
            Some(end) if end <= bytes.len() => {
                if opcode == op::FOOTER {
                    return None;
                }
                offset = end;
            }
            _ => return Some(opcode),
        }
    }
    None
}

/// Footer record and closing magic: opcode, record length, 20 bytes of body, magic.
const FOOTER_AND_MAGIC: usize = 1 + 8 + 20 + 8;

/// Checks that every length-prefixed field of a record body fits in the bytes
/// after it, walking the fields in the order `mcap::parse_record` reads them.
///
/// # Errors
/// [`BagError::FieldLength`] for the first field that does not fit (a truncated
/// fixed-size field counts as one that does not fit).
pub(super) fn check_lengths(opcode: u8, body: &[u8]) -> Result<(), BagError> {
    let mut fields = Fields {
        opcode,
        body,
        pos: 0,
    };
    match opcode {
        op::HEADER => {
            fields.string()?;
            fields.string()?;
        }
        op::SCHEMA => {
            fields.skip(2)?;
            fields.string()?;
            fields.string()?;
        }
        op::CHANNEL => {
            fields.skip(2 + 2)?;
            fields.string()?;
            fields.string()?;
            fields.string_map()?;
        }
        op::CHUNK => {
            fields.skip(8 + 8 + 8 + 4)?;
            fields.string()?;
        }
        op::CHUNK_INDEX => {
            fields.skip(8 * 4)?;
            fields.int_map(2 + 8)?;
            fields.skip(8)?;
            fields.string()?;
        }
        op::ATTACHMENT => {
            fields.skip(8 + 8)?;
            fields.string()?;
            fields.string()?;
            // The data's length and the CRC after the data.
            fields.skip(8 + 4)?;
        }
        op::ATTACHMENT_INDEX => {
            fields.skip(8 * 5)?;
            fields.string()?;
            fields.string()?;
        }
        op::METADATA => {
            fields.string()?;
            fields.string_map()?;
        }
        op::METADATA_INDEX => {
            fields.skip(8 + 8)?;
            fields.string()?;
        }
        _ => {}
    }
    Ok(())
}

/// Parses a record body after [`check_lengths`], into an owned record.
///
/// # Errors
/// As [`check_lengths`], and [`BagError::Mcap`] if the record is malformed.
pub(super) fn parse(opcode: u8, body: &[u8]) -> Result<Record<'static>, BagError> {
    check_lengths(opcode, body)?;
    Ok(mcap::parse_record(opcode, body)?.into_owned())
}

/// A cursor over a record body's fields.
struct Fields<'a> {
    opcode: u8,
    body: &'a [u8],
    pos: usize,
}

impl Fields<'_> {
    fn remaining(&self) -> usize {
        self.body.len() - self.pos
    }

    /// Moves past `n` bytes, which must be there.
    fn skip(&mut self, n: u64) -> Result<(), BagError> {
        let available = self.remaining();
        match usize::try_from(n) {
            Ok(n) if n <= available => {
                self.pos += n;
                Ok(())
            }
            _ => Err(BagError::FieldLength {
                opcode: self.opcode,
                declared: n,
                available,
            }),
        }
    }

    fn u32(&mut self) -> Result<u32, BagError> {
        let start = self.pos;
        self.skip(4)?;
        let bytes: [u8; 4] = self.body[start..self.pos]
            .try_into()
            .expect("skip(4) moved 4 bytes");
        Ok(u32::from_le_bytes(bytes))
    }

    /// A string: a u32 length, then that many bytes.
    fn string(&mut self) -> Result<(), BagError> {
        let length = self.u32()?;
        self.skip(u64::from(length))
    }

    /// A map of strings to strings: a u32 length in bytes, then key-value pairs
    /// read while fewer than that many bytes have been read (as mcap reads it).
    fn string_map(&mut self) -> Result<(), BagError> {
        let length = self.u32()?;
        if length as usize > self.remaining() {
            return self.skip(u64::from(length));
        }
        let start = self.pos;
        while self.pos - start < length as usize {
            self.string()?;
            self.string()?;
        }
        Ok(())
    }

    /// A map of fixed-size integer pairs of `entry` bytes: a u32 length in bytes,
    /// then whole entries while fewer than that many bytes have been read.
    fn int_map(&mut self, entry: u64) -> Result<(), BagError> {
        let length = u64::from(self.u32()?);
        self.skip(length.div_ceil(entry) * entry)
    }
}

/// The records of an MCAP file (or of a section of one) in file order, parsed
/// after [`check_lengths`], with records longer than [`record_length_limit`]
/// refused. Nothing is yielded after the first error.
///
/// With chunks emitted whole (`emit_chunks`), every record is a record of the
/// section itself, and [`Records::next_offset`] is where the next one starts in the
/// file.
pub(super) struct Records<'a> {
    bytes: &'a [u8],
    pos: usize,
    reader: LinearReader,
    done: bool,
    next_offset: u64,
}

impl<'a> Records<'a> {
    /// Reads `bytes` with `options` (whose record length limit is replaced by the
    /// rule's, for a file of `file_length` bytes).
    pub(super) fn new(bytes: &'a [u8], file_length: usize, options: LinearReaderOptions) -> Self {
        Self::at(bytes, 0, file_length, options)
    }

    /// As [`Records::new`], for `bytes` that start at byte `start` of the file.
    pub(super) fn at(
        bytes: &'a [u8],
        start: u64,
        file_length: usize,
        options: LinearReaderOptions,
    ) -> Self {
        let magic = if options.skip_start_magic {
            0
        } else {
            mcap::MAGIC.len() as u64
        };
        let options = options.with_record_length_limit(record_length_limit(file_length));
        Self {
            bytes,
            pos: 0,
            reader: LinearReader::new_with_options(options),
            done: false,
            next_offset: start + magic,
        }
    }

    /// The file offset at which the next record starts (after an error: the record
    /// that failed). Meaningful with chunks emitted whole only.
    pub(super) fn next_offset(&self) -> u64 {
        self.next_offset
    }
}

impl Iterator for Records<'_> {
    type Item = Result<Record<'static>, BagError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let item = loop {
            match self.reader.next_event() {
                None => break None,
                Some(Err(error)) => break Some(Err(error.into())),
                Some(Ok(LinearReadEvent::ReadRequest(need))) => {
                    let rest = &self.bytes[self.pos..];
                    let n = need.min(rest.len());
                    self.reader.insert(n).copy_from_slice(&rest[..n]);
                    self.reader.notify_read(n);
                    self.pos += n;
                }
                Some(Ok(LinearReadEvent::Record { opcode, data })) => {
                    // Opcode, length, body.
                    self.next_offset += 1 + 8 + data.len() as u64;
                    break Some(parse(opcode, data));
                }
            }
        };
        if !matches!(item, Some(Ok(_))) {
            self.done = true;
        }
        item
    }
}

/// Checks an LZ4 chunk's frame (`data`, the chunk's compressed bytes) through its
/// end: it decodes to `uncompressed_size` bytes, and its content checksum (which
/// the `lz4` crate's encoder, and so mcap's writer, turns on) matches them.
///
/// By hand because the mcap crate does not: it decodes an LZ4 chunk only up to its
/// last uncompressed byte and skips what is left of the frame (the end mark and
/// the content checksum) as padding, so a flipped bit there reads as a good chunk
/// (its chunk CRC covers the decoded bytes only). Python's `mcap` decodes the
/// whole frame with `lz4.frame`, which checks the checksum. The frame is decoded
/// a second time here, into nothing: a few milliseconds for a trial bag.
///
/// A chunk longer than `limit` uncompressed ([`record_length_limit`]) is refused
/// before it is decoded, as the crate refuses it.
///
/// # Errors
/// [`BagError::Lz4Frame`] saying what does not check out; `ChunkTooLarge`.
pub(super) fn check_lz4_frame(
    data: &[u8],
    uncompressed_size: u64,
    limit: usize,
) -> Result<(), BagError> {
    if usize::try_from(uncompressed_size).map_or(true, |size| size > limit) {
        return Err(mcap::McapError::ChunkTooLarge(uncompressed_size).into());
    }
    let frame_error = |e: std::io::Error| BagError::Lz4Frame(format!("does not decode: {e}"));
    let mut decoder = lz4::Decoder::new(data).map_err(frame_error)?;
    // One byte more than the chunk holds: reading for it takes the decoder through
    // the end mark and the checksum, and shows a frame longer than the chunk says.
    let decoded = std::io::copy(
        &mut (&mut decoder).take(uncompressed_size.saturating_add(1)),
        &mut std::io::sink(),
    )
    .map_err(frame_error)?;
    if decoded != uncompressed_size {
        return Err(BagError::Lz4Frame(format!(
            "decodes to {decoded}{} bytes, not the chunk's {uncompressed_size}",
            if decoded > uncompressed_size { "+" } else { "" }
        )));
    }
    let (_, finished) = decoder.finish();
    finished.map_err(|_| BagError::Lz4Frame("ends before its end mark".to_owned()))
}

/// What a read of the data section saw besides messages.
#[derive(Default)]
pub(super) struct Seen {
    /// The metadata records, in file order.
    pub(super) metadata: Vec<mcap::records::Metadata>,
    /// Chunks read (each checked).
    pub(super) chunks: u64,
    /// Whether the data end record was read (and the data section's CRC checked).
    pub(super) data_end: bool,
}

/// The chunk being read: its place in the file and its records.
struct OpenChunk<'a> {
    index: u64,
    offset: u64,
    records: Records<'a>,
}

/// The messages of an MCAP file in file order, each linked to its channel and
/// schema (checked as mcap checks them), read to the end of the file or, with
/// `skip_end_magic`, to its data end record. Nothing is yielded after the first
/// error. Every CRC and checksum is checked as the module says; an error inside a
/// chunk is a [`BagError::CorruptChunk`].
///
/// A data end record inside a chunk (which a chunk may not hold) ends the data
/// section like one outside.
pub(super) struct Messages<'a> {
    bytes: &'a [u8],
    records: Records<'a>,
    chunk: Option<OpenChunk<'a>>,
    channels: ChannelAccumulator<'static>,
    skip_end_magic: bool,
    past_data_end: bool,
    done: bool,
    seen: Seen,
}

impl<'a> Messages<'a> {
    /// Reads the messages of the MCAP file `bytes`.
    pub(super) fn new(bytes: &'a [u8], skip_end_magic: bool) -> Self {
        let options = LinearReaderOptions::default()
            .with_skip_end_magic(skip_end_magic)
            .with_emit_chunks(true)
            .with_validate_data_section_crc(true)
            .with_validate_summary_section_crc(true);
        Self {
            bytes,
            records: Records::new(bytes, bytes.len(), options),
            chunk: None,
            channels: ChannelAccumulator::default(),
            skip_end_magic,
            past_data_end: false,
            done: false,
            seen: Seen::default(),
        }
    }

    /// What the read saw so far besides messages.
    pub(super) fn seen(&self) -> &Seen {
        &self.seen
    }

    /// The next record: of the open chunk, or of the file (a chunk is checked and
    /// opened, and its first record read).
    fn next_record(&mut self) -> Option<Result<Record<'static>, BagError>> {
        loop {
            if let Some(chunk) = &mut self.chunk {
                match chunk.records.next() {
                    None => self.chunk = None,
                    Some(Ok(record)) => return Some(Ok(record)),
                    Some(Err(error)) => {
                        return Some(Err(BagError::CorruptChunk {
                            index: chunk.index,
                            offset: chunk.offset,
                            source: Box::new(error),
                        }));
                    }
                }
                continue;
            }
            let offset = self.records.next_offset();
            let record = match self.records.next()? {
                Ok(record) => record,
                Err(error) => return Some(Err(self.file_error(offset, error))),
            };
            let Record::Chunk { header, data } = &record else {
                return Some(Ok(record));
            };
            if self.past_data_end {
                continue;
            }
            let index = self.seen.chunks;
            self.seen.chunks += 1;
            let corrupt = |error| BagError::CorruptChunk {
                index,
                offset,
                source: Box::new(error),
            };
            if header.compression == "lz4"
                && let Err(error) = check_lz4_frame(
                    data,
                    header.uncompressed_size,
                    record_length_limit(self.bytes.len()),
                )
            {
                return Some(Err(corrupt(error)));
            }
            // The chunk record's own bytes, read as a file of one chunk: the crate
            // decompresses it and checks its CRC before its first record.
            let end = self.records.next_offset();
            let Some(raw) = usize::try_from(offset)
                .ok()
                .zip(usize::try_from(end).ok())
                .and_then(|(start, end)| self.bytes.get(start..end))
            else {
                return Some(Err(corrupt(mcap::McapError::UnexpectedEoc.into())));
            };
            let options = LinearReaderOptions::default()
                .with_skip_start_magic(true)
                .with_skip_end_magic(true)
                .with_prevalidate_chunk_crcs(true);
            self.chunk = Some(OpenChunk {
                index,
                offset,
                records: Records::at(raw, offset, self.bytes.len(), options),
            });
        }
    }

    /// An error of the file's own records, told apart as torn or damaged: one
    /// that runs past the end of a file that yet ends with its closing magic (after
    /// more than the leading one) has a damaged length, not a stopped writer; a
    /// chunk whose length is still the writer's placeholder (`u64::MAX`, written
    /// when the chunk starts and replaced when it ends) in a file without it is the
    /// chunk its writer was writing when it stopped.
    fn file_error(&self, offset: u64, error: BagError) -> BagError {
        let closed = self.bytes.len() >= 2 * mcap::MAGIC.len() && self.bytes.ends_with(mcap::MAGIC);
        let unfinished_chunk = usize::try_from(offset)
            .ok()
            .and_then(|start| self.bytes.get(start..start.checked_add(9)?))
            .is_some_and(|head| head[0] == op::CHUNK && head[1..] == [0xff; 8]);
        if error.is_cut_short() && closed {
            BagError::DamagedLength { offset }
        } else if unfinished_chunk && !closed {
            mcap::McapError::UnexpectedEof.into()
        } else {
            error
        }
    }

    fn next_message(&mut self) -> Option<Result<mcap::Message<'static>, BagError>> {
        while let Some(record) = self.next_record() {
            let record = match record {
                Ok(record) => record,
                Err(error) => return Some(Err(error)),
            };
            // The summary repeats schemas and channels: read on to the end magic
            // without re-checking them.
            if self.past_data_end {
                continue;
            }
            let linked = match record {
                Record::DataEnd(_) => {
                    self.seen.data_end = true;
                    if self.skip_end_magic {
                        return None;
                    }
                    self.past_data_end = true;
                    Ok(())
                }
                Record::Metadata(metadata) => {
                    self.seen.metadata.push(metadata);
                    Ok(())
                }
                Record::Schema { header, data } => self.channels.add_schema(header, data),
                Record::Channel(channel) => self.channels.add_channel(channel),
                Record::Message { header, data } => {
                    return Some(match self.channels.get(header.channel_id) {
                        Some(channel) => Ok(mcap::Message {
                            channel,
                            sequence: header.sequence,
                            log_time: header.log_time,
                            publish_time: header.publish_time,
                            data,
                        }),
                        None => Err(mcap::McapError::UnknownChannel(
                            header.sequence,
                            header.channel_id,
                        )
                        .into()),
                    });
                }
                _ => Ok(()),
            };
            if let Err(error) = linked {
                return Some(Err(error.into()));
            }
        }
        None
    }
}

impl Iterator for Messages<'_> {
    type Item = Result<mcap::Message<'static>, BagError>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let item = self.next_message();
        if !matches!(item, Some(Ok(_))) {
            self.done = true;
        }
        item
    }
}

/// Checks the data section's CRC (and every record's bounds on the way) with a
/// read of the file's own records from its start to the data end record, chunks
/// not opened: for readers that take a record from the data section by an index
/// ([`metadata`]) rather than by reading the section.
///
/// # Errors
/// [`BagError::Mcap`] (`BadDataCrc`) on a mismatch, or the first record that does
/// not read; `UnexpectedEof` if the file has no data end record.
pub(super) fn check_data_section(bytes: &[u8]) -> Result<(), BagError> {
    let options = LinearReaderOptions::default()
        .with_emit_chunks(true)
        .with_skip_end_magic(true)
        .with_validate_data_section_crc(true);
    for record in Records::new(bytes, bytes.len(), options) {
        if let Record::DataEnd(_) = record? {
            return Ok(());
        }
    }
    Err(mcap::McapError::UnexpectedEof.into())
}

/// What a bag's summary section holds that the readers use.
#[derive(Default)]
pub(super) struct Summary {
    /// The statistics record, if there is one.
    pub(super) stats: Option<Statistics>,
    /// The channels, linked to their schemas, in the order of their ids.
    pub(super) channels: Vec<Arc<mcap::Channel<'static>>>,
    /// The metadata index records.
    pub(super) metadata_indexes: Vec<MetadataIndex>,
}

/// Where the summary section starts, from the footer at the end of the file
/// (`None` if the footer says there is no summary).
///
/// # Errors
/// [`BagError::Mcap`] if the file does not end with a footer and the magic.
pub(super) fn summary_start(bytes: &[u8]) -> Result<Option<u64>, BagError> {
    if bytes.len() < mcap::MAGIC.len() + FOOTER_AND_MAGIC {
        return Err(mcap::McapError::UnexpectedEof.into());
    }
    let footer = &bytes[bytes.len() - FOOTER_AND_MAGIC..];
    if !footer.ends_with(mcap::MAGIC) {
        return Err(mcap::McapError::BadMagic.into());
    }
    if footer[0] != op::FOOTER {
        return Err(mcap::McapError::BadFooter.into());
    }
    let start = u64::from_le_bytes(footer[9..17].try_into().expect("8 bytes"));
    Ok((start != 0).then_some(start))
}

/// The summary section of the MCAP file `bytes`, read from where its footer says
/// it starts to the end of the file (`None` if the file has no summary).
///
/// # Errors
/// [`BagError::Mcap`] if the footer or a summary record is malformed or the
/// footer points outside the file; [`BagError::FieldLength`] as
/// [`check_lengths`].
pub(super) fn summary(bytes: &[u8]) -> Result<Option<Summary>, BagError> {
    let Some(start) = summary_start(bytes)? else {
        return Ok(None);
    };
    let section = usize::try_from(start)
        .ok()
        .and_then(|start| bytes.get(start..))
        .ok_or(mcap::McapError::BadFooter)?;
    check_summary_crc(section)?;
    let options = LinearReaderOptions::default().with_skip_start_magic(true);
    let mut channels = ChannelAccumulator::default();
    let mut channel_ids = BTreeSet::new();
    let mut summary = Summary::default();
    for record in Records::new(section, bytes.len(), options) {
        match record? {
            Record::Schema { header, data } => channels.add_schema(header, data)?,
            Record::Channel(channel) => {
                channel_ids.insert(channel.id);
                channels.add_channel(channel)?;
            }
            Record::Statistics(stats) => summary.stats = Some(stats),
            Record::MetadataIndex(index) => summary.metadata_indexes.push(index),
            _ => {}
        }
    }
    summary.channels = channel_ids
        .into_iter()
        .filter_map(|id| channels.get(id))
        .collect();
    Ok(Some(summary))
}

/// Checks the summary section's CRC: that of every byte from the summary's start
/// up to the footer's CRC field (0 means none was written).
///
/// By hand because the mcap crate checks it only in a linear read from the file's
/// start (it starts the CRC at the data end record), and [`summary`] reads the
/// summary on its own, from where the footer says it starts.
///
/// # Errors
/// [`BagError::Mcap`] (`BadSummaryCrc`) on a mismatch.
fn check_summary_crc(section: &[u8]) -> Result<(), BagError> {
    if section.len() < FOOTER_AND_MAGIC {
        return Err(mcap::McapError::BadFooter.into());
    }
    // The footer's CRC field and the closing magic end the section.
    let covered = section.len() - 4 - mcap::MAGIC.len();
    let saved = u32::from_le_bytes(section[covered..covered + 4].try_into().expect("4 bytes"));
    let calculated = crc32fast::hash(&section[..covered]);
    if saved != 0 && saved != calculated {
        return Err(mcap::McapError::BadSummaryCrc { saved, calculated }.into());
    }
    Ok(())
}

/// The metadata record an index in the summary points to.
///
/// # Errors
/// [`BagError::Mcap`] (`BadIndex`) if the index points outside the file or not at
/// exactly one metadata record; [`BagError::FieldLength`] as [`check_lengths`].
pub(super) fn metadata(
    bytes: &[u8],
    index: &MetadataIndex,
) -> Result<mcap::records::Metadata, BagError> {
    let bad_index = || BagError::from(mcap::McapError::BadIndex);
    let start = usize::try_from(index.offset).map_err(|_| bad_index())?;
    let length = usize::try_from(index.length).map_err(|_| bad_index())?;
    let record = start
        .checked_add(length)
        .and_then(|end| bytes.get(start..end))
        .ok_or_else(bad_index)?;
    let (&opcode, rest) = record.split_first().ok_or_else(bad_index)?;
    let (body_length, body) = rest.split_first_chunk::<8>().ok_or_else(bad_index)?;
    if opcode != op::METADATA || u64::from_le_bytes(*body_length) != body.len() as u64 {
        return Err(bad_index());
    }
    match parse(opcode, body)? {
        Record::Metadata(metadata) => Ok(metadata),
        _ => Err(bad_index()),
    }
}
