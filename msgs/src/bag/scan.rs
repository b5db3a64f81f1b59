//! [`BagScan`]: what a bag holds, read record by record from the start, so that a
//! file whose writer died (no summary, no footer, a chunk cut short) is still
//! read up to its last complete chunk, and a file whose bytes are damaged is told
//! apart from it.

use std::collections::BTreeMap;

use mcap::records::op;

use super::bounded;
use super::reader::{BagMessage, BagMetadata, BagReader, TopicInfo, check_magic};
use super::{BagError, QOS_METADATA_KEY, TYPE_HASH_METADATA_KEY};

/// A bag read from its first byte to its last readable record.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BagScan {
    /// Whether the file is whole: every record readable and every CRC and
    /// checksum matching, the summary, footer and closing magic present (a writer
    /// that finished it).
    pub complete: bool,
    /// Whether reading stopped at bytes that are there but wrong (a chunk's CRC or
    /// checksum, a section's CRC, a record that does not parse, a length past the
    /// end of a file that ends with its closing magic): the file is damaged. `false` for a file that
    /// merely ends early (its writer stopped), which is read up to its last
    /// complete chunk.
    pub corrupt: bool,
    /// Why the file is not complete (where reading stopped, which chunk at which
    /// offset is corrupt), if it is not.
    pub problem: Option<String>,
    /// Metadata records, in file order (up to where reading stopped).
    pub metadata: Vec<BagMetadata>,
    /// Topics seen in the readable part, sorted by name, with the messages read
    /// on each (not the summary's count, which an incomplete file lacks).
    pub topics: Vec<TopicInfo>,
    /// Messages read (for an incomplete file: recovered; for a corrupt one: those
    /// before the damage).
    pub message_count: u64,
    /// Earliest and latest log time of the messages read, ns.
    pub time_range: Option<(u64, u64)>,
    /// Chunks read whole and checked.
    pub chunk_count: u64,
}

impl BagScan {
    /// The metadata record called `name`, if the bag has one.
    pub fn metadata_named(&self, name: &str) -> Option<&BTreeMap<String, String>> {
        self.metadata
            .iter()
            .find(|m| m.name == name)
            .map(|m| &m.entries)
    }
}

/// An error and its causes, one after the other: the text of a scan's problem.
fn describe(error: &BagError) -> String {
    let mut text = error.to_string();
    let mut cause = std::error::Error::source(error);
    while let Some(error) = cause {
        text.push_str(": ");
        text.push_str(&error.to_string());
        cause = error.source();
    }
    text
}

impl BagReader {
    /// Reads the whole file record by record (see [`BagScan`]).
    ///
    /// # Errors
    /// [`BagError::Mcap`] only if the file is not an MCAP file at all (no
    /// leading magic); damage further on is reported in [`BagScan::problem`].
    pub fn scan(&self) -> Result<BagScan, BagError> {
        let bytes = self.bytes();
        check_magic(bytes)?;
        // To the closing magic: the summary's CRC and every record's length up to
        // the footer are checked too (a damaged data end record's length reads as
        // a good data section).
        let mut stream = bounded::Messages::new(bytes, false);
        let mut messages = Vec::new();
        let mut error = None;
        for message in stream.by_ref() {
            match message {
                Ok(m) => messages.push(BagMessage::new(m)),
                Err(e) => {
                    error = Some(e);
                    break;
                }
            }
        }
        let seen = stream.seen();
        let metadata = seen
            .metadata
            .iter()
            .map(|m| BagMetadata {
                name: m.name.clone(),
                entries: m.metadata.clone(),
            })
            .collect();
        let chunk_count = match &error {
            Some(BagError::CorruptChunk { .. }) => seen.chunks - 1,
            _ => seen.chunks,
        };
        let ends_early = |what: &str| Some(format!("the file ends {what}"));
        let (problem, corrupt) = match error {
            Some(error) if error.is_cut_short() && seen.data_end => (
                ends_early("inside its summary (its writer stopped finishing it)"),
                false,
            ),
            Some(error) if error.is_cut_short() => (
                ends_early(match bounded::record_cut_short(bytes) {
                    Some(op::METADATA) => {
                        "inside a metadata record (its writer stopped writing it)"
                    }
                    Some(op::CHUNK) => "inside a chunk (its writer stopped mid-chunk)",
                    _ => "inside a record (its writer stopped writing it)",
                }),
                false,
            ),
            Some(error) => (Some(describe(&error)), true),
            None => match bounded::summary_start(bytes) {
                Err(_) => (ends_early("before its summary and footer"), false),
                Ok(None) => (Some("the file has no summary".to_owned()), false),
                Ok(Some(_)) => match bounded::summary(bytes) {
                    Ok(_) => (None, false),
                    Err(error) => (Some(format!("summary: {}", describe(&error))), true),
                },
            },
        };
        let mut topics: BTreeMap<String, TopicInfo> = BTreeMap::new();
        let mut time_range: Option<(u64, u64)> = None;
        for message in &messages {
            let channel = &message.message().channel;
            let entry = topics
                .entry(channel.topic.clone())
                .or_insert_with(|| TopicInfo {
                    topic: channel.topic.clone(),
                    type_name: message.schema_name().to_owned(),
                    schema_encoding: channel
                        .schema
                        .as_ref()
                        .map(|s| s.encoding.clone())
                        .unwrap_or_default(),
                    message_encoding: channel.message_encoding.clone(),
                    offered_qos_profiles: channel.metadata.get(QOS_METADATA_KEY).cloned(),
                    topic_type_hash: channel.metadata.get(TYPE_HASH_METADATA_KEY).cloned(),
                    message_count: 0,
                });
            entry.message_count += 1;
            let t = message.log_time();
            time_range = Some(time_range.map_or((t, t), |(a, b)| (a.min(t), b.max(t))));
        }
        let problem = if bytes.len() < mcap::MAGIC.len() {
            Some(format!(
                "the file ends within its leading magic ({} of {} bytes): its writer stopped before the first record",
                bytes.len(),
                mcap::MAGIC.len()
            ))
        } else {
            problem
        };
        Ok(BagScan {
            complete: problem.is_none(),
            corrupt,
            problem,
            metadata,
            topics: topics.into_values().collect(),
            message_count: messages.len() as u64,
            time_range,
            chunk_count,
        })
    }

    /// Every message up to the first damaged record, in file order, and what
    /// stopped the reading (`None` if the file was read to its data end record).
    /// Every chunk is checked before its messages are taken
    /// ([`BagReader::messages`]), so a damaged chunk gives none of its messages;
    /// [`BagError::is_cut_short`] tells a file that merely ends early from one
    /// whose bytes are damaged.
    ///
    /// # Errors
    /// [`BagError::Mcap`] if the file is not an MCAP file at all.
    pub fn recover_messages(&self) -> Result<(Vec<BagMessage<'_>>, Option<BagError>), BagError> {
        check_magic(self.bytes())?;
        let stream = bounded::Messages::new(self.bytes(), true);
        let mut messages = Vec::new();
        for message in stream {
            match message {
                Ok(m) => messages.push(BagMessage::new(m)),
                Err(e) => return Ok((messages, Some(e))),
            }
        }
        Ok((messages, None))
    }
}

#[cfg(test)]
mod tests {
    use std::io::Cursor;

    use super::*;
    use crate::bag::{BagOptions, BagWriter};
    use crate::rosgraph_msgs::Clock;

    /// A bag of 3 chunks of 4 clock messages each, a metadata record first.
    fn three_chunks() -> Vec<u8> {
        let mut bag = BagWriter::new(Cursor::new(Vec::new()), BagOptions::default()).unwrap();
        bag.add_metadata("trial", BTreeMap::from([("seed".into(), "7".into())]))
            .unwrap();
        for chunk in 0..3u64 {
            for k in 0..4u64 {
                let ns = (chunk * 4 + k) * 100_000_000;
                let clock = Clock {
                    clock: crate::builtin_interfaces::Time {
                        sec: (ns / 1_000_000_000) as i32,
                        nanosec: (ns % 1_000_000_000) as u32,
                    },
                };
                bag.write("/clock", ns, &clock).unwrap();
            }
            bag.flush().unwrap();
        }
        bag.finish().unwrap().into_inner()
    }

    #[test]
    fn a_whole_bag_is_complete() {
        let bytes = three_chunks();
        let scan = BagReader::from_bytes(bytes).scan().unwrap();
        assert!(scan.complete, "{:?}", scan.problem);
        assert_eq!(scan.message_count, 12);
        assert_eq!(scan.chunk_count, 3);
        assert_eq!(scan.time_range, Some((0, 1_100_000_000)));
        assert_eq!(scan.metadata_named("trial").unwrap()["seed"], "7");
    }

    #[test]
    fn a_bag_cut_anywhere_is_read_up_to_its_last_complete_chunk() {
        let bytes = three_chunks();
        let mut seen = Vec::new();
        for len in 0..bytes.len() {
            let scan = BagReader::from_bytes(bytes[..len].to_vec()).scan().unwrap();
            assert!(
                !scan.complete,
                "cut at {len} of {} taken for whole",
                bytes.len()
            );
            assert!(scan.problem.is_some());
            // Whole chunks only: 0, 4, 8 or 12 messages, never a part of one.
            assert_eq!(scan.message_count % 4, 0, "cut at {len}");
            if let Some(&last) = seen.last() {
                assert!(scan.message_count >= last, "fewer messages with more bytes");
            }
            seen.push(scan.message_count);
            // The metadata record, flushed first, is there once written.
            if scan.message_count > 0 {
                assert!(scan.metadata_named("trial").is_some());
            }
        }
        // Every chunk is recovered once the file holds it, before the summary.
        assert_eq!(seen.last(), Some(&12));
        assert!(seen.contains(&4) && seen.contains(&8));
    }

    #[test]
    fn a_file_cut_off_within_its_magic_is_an_empty_incomplete_bag() {
        for len in 0..mcap::MAGIC.len() {
            let reader = BagReader::from_bytes(mcap::MAGIC[..len].to_vec());
            let scan = reader.scan().unwrap();
            assert!(!scan.complete);
            assert_eq!(scan.message_count, 0);
            assert!(
                scan.problem
                    .as_ref()
                    .unwrap()
                    .contains("within its leading magic"),
                "{:?}",
                scan.problem
            );
            assert!(reader.recover_messages().unwrap().0.is_empty());
        }
    }

    #[test]
    fn a_file_that_is_not_mcap_is_refused() {
        let reader = BagReader::from_bytes(b"not a bag".to_vec());
        assert!(matches!(
            reader.scan(),
            Err(BagError::Mcap(mcap::McapError::BadMagic))
        ));
    }
}
