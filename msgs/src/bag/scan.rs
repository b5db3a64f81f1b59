//! [`BagScan`]: what a bag holds, read record by record from the start, so that a
//! file whose writer died (no summary, no footer, a chunk cut short) is still
//! read up to its last complete chunk.

use std::collections::BTreeMap;

use mcap::records::Record;
use mcap::sans_io::LinearReaderOptions;

use super::bounded::{self, Records};
use super::reader::{BagMessage, BagMetadata, BagReader, TopicInfo, check_magic};
use super::{BagError, QOS_METADATA_KEY, TYPE_HASH_METADATA_KEY};

/// A bag read from its first byte to its last readable record.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BagScan {
    /// Whether the file is whole: every record readable, the summary, footer
    /// and closing magic present (a writer that finished it).
    pub complete: bool,
    /// Why the file is not complete (where reading stopped), if it is not.
    pub problem: Option<String>,
    /// Metadata records, in file order.
    pub metadata: Vec<BagMetadata>,
    /// Topics seen in the readable part, sorted by name, with the messages read
    /// on each (not the summary's count, which an incomplete file lacks).
    pub topics: Vec<TopicInfo>,
    /// Messages read (for an incomplete file: recovered).
    pub message_count: u64,
    /// Earliest and latest log time of the messages read, ns.
    pub time_range: Option<(u64, u64)>,
    /// Chunks read.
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

impl BagReader {
    /// Reads the whole file record by record (see [`BagScan`]).
    ///
    /// # Errors
    /// [`BagError::Mcap`] only if the file is not an MCAP file at all (no
    /// leading magic); damage further on is reported in [`BagScan::problem`].
    pub fn scan(&self) -> Result<BagScan, BagError> {
        let bytes = self.bytes();
        check_magic(bytes)?;
        let mut metadata = Vec::new();
        let mut chunk_count = 0;
        let mut problem = None;
        let mut data_end = false;
        let options = LinearReaderOptions::default()
            .with_skip_end_magic(true)
            .with_emit_chunks(true);
        for record in Records::new(bytes, bytes.len(), options) {
            match record {
                Ok(Record::Metadata(m)) => metadata.push(BagMetadata {
                    name: m.name,
                    entries: m.metadata,
                }),
                Ok(Record::Chunk { .. }) => chunk_count += 1,
                Ok(Record::DataEnd(_)) => data_end = true,
                Ok(_) => {}
                Err(e) => {
                    problem = Some(cut_short(&e));
                    break;
                }
            }
        }
        let (messages, error) = self.recover_messages()?;
        if problem.is_none() {
            problem = error.map(|e| cut_short(&e));
        }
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
        if bytes.len() < mcap::MAGIC.len() {
            problem = Some(format!(
                "the file ends within its leading magic ({} of {} bytes): its writer stopped before the first record",
                bytes.len(),
                mcap::MAGIC.len()
            ));
        }
        let whole = problem.is_none()
            && data_end
            && bytes.ends_with(mcap::MAGIC)
            && matches!(bounded::summary(bytes), Ok(Some(_)));
        if !whole && problem.is_none() {
            problem = Some("the file ends before its summary and footer".to_owned());
        }
        Ok(BagScan {
            complete: whole,
            problem,
            metadata,
            topics: topics.into_values().collect(),
            message_count: messages.len() as u64,
            time_range,
            chunk_count,
        })
    }

    /// Every message up to the first damaged record, in file order, and what
    /// stopped the reading (`None` if the file was read to its end).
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

fn cut_short(error: &BagError) -> String {
    match error {
        BagError::Mcap(mcap::McapError::UnexpectedEof | mcap::McapError::UnexpectedEoc) => {
            "the file ends inside a record (its writer stopped mid-chunk)".to_owned()
        }
        other => format!("damaged record: {other}"),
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
