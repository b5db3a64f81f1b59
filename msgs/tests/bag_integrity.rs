//! Flipped bits (docs/RELIABILITY.md, "Integrity"): every read of a bag checks what the MCAP format
//! offers (chunk CRCs, LZ4 frames' content checksums, the data and summary
//! sections' CRCs), and a damaged bag is told apart from one whose writer stopped.
//!
//! The damaged bags are made here, by flipping bytes of a freshly written bag at
//! offsets computed from its records, not committed.

use std::collections::BTreeMap;
use std::io::Cursor;

use msgs::bag::{BagCompression, BagError, BagOptions, BagReader, BagWriter};
use msgs::rosgraph_msgs::Clock;

const COMPRESSIONS: [BagCompression; 3] = [
    BagCompression::None,
    BagCompression::Zstd,
    BagCompression::Lz4,
];

/// Messages per chunk of [`bag`].
const PER_CHUNK: u64 = 20;

/// A bag of a metadata record and 3 chunks of [`PER_CHUNK`] clock messages each.
fn bag(compression: BagCompression) -> Vec<u8> {
    let options = BagOptions {
        compression,
        chunk_size: 1 << 20,
    };
    let mut bag = BagWriter::new(Cursor::new(Vec::new()), options).unwrap();
    bag.add_metadata("trial", BTreeMap::from([("seed".into(), "7".into())]))
        .unwrap();
    for chunk in 0..3 {
        for k in 0..PER_CHUNK {
            let ns = (chunk * PER_CHUNK + k) * 100_000_000;
            let clock = Clock {
                clock: msgs::builtin_interfaces::Time::from_nanos(ns),
            };
            bag.write("/clock", ns, &clock).unwrap();
        }
        bag.flush().unwrap();
    }
    bag.finish().unwrap().into_inner()
}

/// A record of the file itself: where it starts, its opcode, where its body is.
#[derive(Clone, Copy, Debug)]
struct RecordAt {
    offset: usize,
    opcode: u8,
    body: usize,
    end: usize,
}

/// The records of `bytes` from the leading magic to the footer, walked by their
/// lengths (independently of the reader under test).
fn records(bytes: &[u8]) -> Vec<RecordAt> {
    let mut out = Vec::new();
    let mut offset = 8;
    while offset + 9 <= bytes.len() {
        let opcode = bytes[offset];
        let length = u64::from_le_bytes(bytes[offset + 1..offset + 9].try_into().unwrap());
        let end = (offset + 9).saturating_add(usize::try_from(length).unwrap_or(usize::MAX));
        out.push(RecordAt {
            offset,
            opcode,
            body: offset + 9,
            end,
        });
        if opcode == 0x02 || end >= bytes.len() {
            break;
        }
        offset = end;
    }
    out
}

fn chunks(bytes: &[u8]) -> Vec<RecordAt> {
    records(bytes)
        .into_iter()
        .filter(|r| r.opcode == 0x06)
        .collect()
}

/// Where a chunk's compressed bytes start: after its times, uncompressed size,
/// CRC, compression name and compressed size.
fn chunk_data_start(bytes: &[u8], chunk: RecordAt) -> usize {
    let name = u32::from_le_bytes(bytes[chunk.body + 28..chunk.body + 32].try_into().unwrap());
    chunk.body + 32 + name as usize + 8
}

/// The offset of a chunk's uncompressed CRC field.
fn chunk_crc(chunk: RecordAt) -> usize {
    chunk.body + 8 + 8 + 8
}

fn read_all(bytes: &[u8]) -> Result<Vec<Vec<u8>>, BagError> {
    let reader = BagReader::from_bytes(bytes.to_vec());
    reader
        .messages()?
        .map(|m| m.map(|m| m.cdr().to_vec()))
        .collect()
}

/// `bytes` with the byte at `at` xor-ed with `mask`.
fn flipped(bytes: &[u8], at: usize, mask: u8) -> Vec<u8> {
    let mut bytes = bytes.to_vec();
    bytes[at] ^= mask;
    bytes
}

/// Chunk 1 is damaged in `bad`: every reader says so, naming chunk 1 and its
/// offset, and none yields a message of it.
fn assert_chunk_1_corrupt(bad: &[u8], chunk: RecordAt, what: &str) {
    let error = read_all(bad).unwrap_err();
    assert!(
        matches!(error, BagError::CorruptChunk { index: 1, offset, .. } if offset == chunk.offset as u64),
        "{what}: {error:?}"
    );
    let reader = BagReader::from_bytes(bad.to_vec());
    let (recovered, error) = reader.recover_messages().unwrap();
    assert_eq!(recovered.len() as u64, PER_CHUNK, "{what}: chunk 0 only");
    let error = error.expect("an error");
    assert!(!error.is_cut_short(), "{what}: {error}");
    let scan = reader.scan().unwrap();
    assert!(!scan.complete && scan.corrupt, "{what}: {scan:?}");
    let problem = scan.problem.unwrap();
    assert!(
        problem.contains(&format!("chunk 1 (at byte {} of the file)", chunk.offset)),
        "{what}: {problem}"
    );
    assert_eq!(scan.message_count, PER_CHUNK, "{what}");
    assert_eq!(scan.chunk_count, 1, "{what}");
}

#[test]
fn a_flipped_bit_inside_a_chunk_is_a_corrupt_chunk_named_by_its_offset() {
    for compression in COMPRESSIONS {
        let good = bag(compression);
        assert_eq!(read_all(&good).unwrap().len() as u64, 3 * PER_CHUNK);
        let chunk = chunks(&good)[1];
        let data = chunk_data_start(&good, chunk);
        for (at, mask) in [((data + chunk.end) / 2, 0x10), (data, 0x01)] {
            let bad = flipped(&good, at, mask);
            assert_chunk_1_corrupt(&bad, chunk, &format!("{compression:?}, byte {at}"));
            let error = read_all(&bad).unwrap_err().to_string();
            assert!(error.contains("is corrupt"), "{error}");
        }
    }
}

#[test]
fn a_chunk_crc_of_deadbeef_is_a_corrupt_chunk() {
    for compression in COMPRESSIONS {
        let good = bag(compression);
        let chunk = chunks(&good)[1];
        let mut bad = good.clone();
        let crc = chunk_crc(chunk);
        bad[crc..crc + 4].copy_from_slice(&0xdead_beef_u32.to_le_bytes());
        assert_chunk_1_corrupt(&bad, chunk, &format!("{compression:?}"));
        let BagError::CorruptChunk { source, .. } = read_all(&bad).unwrap_err() else {
            unreachable!("checked above")
        };
        assert!(source.to_string().contains("DEADBEEF"), "{source}");
        // Said once: the MCAP layer's message is not repeated as a cause.
        let problem = BagReader::from_bytes(bad).scan().unwrap().problem.unwrap();
        assert_eq!(problem.matches("DEADBEEF").count(), 1, "{problem}");
    }
}

/// The last 4 bytes of an LZ4 chunk's data are its frame's content checksum, which
/// the mcap crate reads past: checked by hand, also in a bag cut off after the
/// chunk (no data end record, so no data section CRC to catch it).
#[test]
fn a_flipped_bit_in_an_lz4_frame_s_content_checksum_is_a_corrupt_chunk() {
    let good = bag(BagCompression::Lz4);
    let chunk = chunks(&good)[1];
    for mask in [0x01, 0x80] {
        let bad = flipped(&good, chunk.end - 1, mask);
        assert_chunk_1_corrupt(&bad, chunk, "the checksum's last byte");
        let BagError::CorruptChunk { source, .. } = read_all(&bad).unwrap_err() else {
            unreachable!("checked above")
        };
        assert!(matches!(*source, BagError::Lz4Frame(_)), "{source:?}");
        // Cut off after the damaged chunk: a stopped writer's file, whose
        // readable part is damaged.
        let cut = &bad[..records(&bad)
            .iter()
            .find(|r| r.offset > chunk.offset && r.opcode == 0x06)
            .unwrap()
            .offset
            + 5];
        let scan = BagReader::from_bytes(cut.to_vec()).scan().unwrap();
        assert!(scan.corrupt, "{scan:?}");
        assert_eq!(scan.message_count, PER_CHUNK);
    }
}

#[test]
fn a_flipped_bit_outside_the_chunks_fails_the_data_or_summary_crc() {
    for compression in COMPRESSIONS {
        let good = bag(compression);
        let all = records(&good);
        // The trial metadata record (the second; the first is `software`), in the
        // data section.
        let metadata = all.iter().filter(|r| r.opcode == 0x0C).nth(1).unwrap();
        let bad = flipped(&good, metadata.end - 1, 0x01);
        let error = read_all(&bad).unwrap_err();
        assert!(
            matches!(error, BagError::Mcap(mcap::McapError::BadDataCrc { .. })),
            "{compression:?}: {error:?}"
        );
        let reader = BagReader::from_bytes(bad.clone());
        assert!(reader.metadata().is_err(), "{compression:?}");
        let scan = reader.scan().unwrap();
        assert!(scan.corrupt && !scan.complete, "{scan:?}");
        assert!(scan.problem.unwrap().contains("Data section CRC"));

        // The statistics record, in the summary section.
        let stats = all.iter().find(|r| r.opcode == 0x0B).unwrap();
        let bad = flipped(&good, stats.body + 2, 0x01);
        let error = read_all(&bad).unwrap_err();
        assert!(
            matches!(error, BagError::Mcap(mcap::McapError::BadSummaryCrc { .. })),
            "{compression:?}: {error:?}"
        );
        let reader = BagReader::from_bytes(bad.clone());
        for summary_read in [
            reader.topics().map(drop),
            reader.statistics().map(drop),
            reader.metadata().map(drop),
        ] {
            assert!(
                matches!(
                    summary_read,
                    Err(BagError::Mcap(mcap::McapError::BadSummaryCrc { .. }))
                ),
                "{summary_read:?}"
            );
        }
        let scan = reader.scan().unwrap();
        assert!(scan.corrupt && !scan.complete, "{scan:?}");
        let problem = scan.problem.unwrap();
        assert!(problem.contains("Summary section CRC"), "{problem}");
    }
}

/// A chunk's length made longer than the file: the file ends with its closing
/// magic, so it is a damaged length, not a writer that stopped mid-chunk.
#[test]
fn a_record_running_past_the_end_of_a_file_with_a_footer_is_damaged_not_torn() {
    let good = bag(BagCompression::Lz4);
    let chunk = chunks(&good)[2];
    let mut bad = good.clone();
    let past = (good.len() - chunk.offset) as u64;
    bad[chunk.offset + 1..chunk.offset + 9].copy_from_slice(&past.to_le_bytes());
    let error = read_all(&bad).unwrap_err();
    assert!(
        matches!(error, BagError::DamagedLength { offset } if offset == chunk.offset as u64),
        "{error:?}"
    );
    let scan = BagReader::from_bytes(bad).scan().unwrap();
    assert!(scan.corrupt, "{scan:?}");
    assert_eq!(scan.message_count, 2 * PER_CHUNK);
}

/// A bag cut anywhere (its writer killed) is incomplete and never corrupt.
#[test]
fn a_bag_cut_anywhere_is_incomplete_never_corrupt() {
    for compression in COMPRESSIONS {
        let good = bag(compression);
        for len in 0..good.len() {
            let scan = BagReader::from_bytes(good[..len].to_vec()).scan().unwrap();
            assert!(!scan.complete, "{compression:?} cut at {len}");
            assert!(
                !scan.corrupt,
                "{compression:?} cut at {len}: {:?}",
                scan.problem
            );
            assert_eq!(scan.message_count % PER_CHUNK, 0);
        }
    }
}

/// A `Vec` that a writer and the test share, to look at a bag while it is written.
#[derive(Clone, Default)]
struct Shared(std::rc::Rc<std::cell::RefCell<Cursor<Vec<u8>>>>);

impl std::io::Write for Shared {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.0.borrow_mut().write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

impl std::io::Seek for Shared {
    fn seek(&mut self, to: std::io::SeekFrom) -> std::io::Result<u64> {
        self.0.borrow_mut().seek(to)
    }
}

/// The file a writer killed in the middle of a chunk leaves: the chunk's record
/// length still the writer's placeholder. Incomplete, not corrupt, read up to the
/// chunk before.
#[test]
fn a_bag_whose_writer_stopped_mid_chunk_is_incomplete_not_corrupt() {
    for compression in COMPRESSIONS {
        let shared = Shared::default();
        let options = BagOptions {
            compression,
            chunk_size: 1 << 20,
        };
        let mut bag = BagWriter::new(shared.clone(), options).unwrap();
        for k in 0..2 * PER_CHUNK {
            let clock = Clock {
                clock: msgs::builtin_interfaces::Time::from_nanos(k),
            };
            bag.write("/clock", k, &clock).unwrap();
            if k == PER_CHUNK - 1 {
                bag.flush().unwrap();
            }
        }
        let bytes = shared.0.borrow().get_ref().clone();
        let open = chunks(&bytes).last().copied().unwrap();
        assert_eq!(bytes[open.offset + 1..open.offset + 9], [0xff; 8]);
        let scan = BagReader::from_bytes(bytes).scan().unwrap();
        assert!(!scan.complete && !scan.corrupt, "{compression:?}: {scan:?}");
        assert_eq!(scan.message_count, PER_CHUNK);
        assert!(scan.problem.unwrap().contains("stopped mid-chunk"));
        drop(bag);
    }
}

#[test]
fn a_bag_cut_inside_its_metadata_record_says_so() {
    let good = bag(BagCompression::Zstd);
    let metadata = records(&good)
        .into_iter()
        .find(|r| r.opcode == 0x0C)
        .unwrap();
    for cut in [metadata.offset + 3, (metadata.body + metadata.end) / 2] {
        let scan = BagReader::from_bytes(good[..cut].to_vec()).scan().unwrap();
        assert!(!scan.complete && !scan.corrupt, "{scan:?}");
        assert!(scan.metadata.is_empty(), "{scan:?}");
        assert_eq!(
            scan.problem.as_deref(),
            Some("the file ends inside a metadata record (its writer stopped writing it)")
        );
    }
}

/// One flipped bit anywhere in a bag, at each byte with two masks: a whole read
/// of its messages is an error, and its scan says corrupt, never complete.
#[test]
fn a_flipped_bit_anywhere_is_an_error_never_the_same_bag() {
    for compression in COMPRESSIONS {
        let good = bag(compression);
        for at in 0..good.len() {
            for mask in [0x01, 0x80] {
                let bad = flipped(&good, at, mask);
                let what = format!("{compression:?}: byte {at} of {} ^ {mask:#04x}", good.len());
                assert!(read_all(&bad).is_err(), "{what}: read whole");
                let reader = BagReader::from_bytes(bad);
                match reader.scan() {
                    // The leading magic: not an MCAP file at all.
                    Err(_) => assert!(at < 8, "{what}"),
                    Ok(scan) => {
                        assert!(!scan.complete, "{what}: complete");
                        assert!(scan.corrupt, "{what}: {:?}", scan.problem);
                    }
                }
            }
        }
    }
}

/// The peak resident memory of this process so far (VmHWM), in bytes.
fn peak_resident_bytes() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let line = status.lines().find(|l| l.starts_with("VmHWM:")).unwrap();
    let kb: u64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
    kb * 1024
}

#[test]
fn a_sparse_4_gib_bag_costs_no_more_memory_than_its_data() {
    // A bag then a 4 GiB hole; and a bag whose first chunk claims the hole. Before,
    // the reader took the whole file into memory (4 GiB) and allowed records as
    // long as the file: `bag info` of such a file reached 10.6 GB and aborted.
    const HOLE: u64 = 4 << 30;
    let dir = tempfile::tempdir().unwrap();
    let good = bag(BagCompression::Zstd);
    let chunk = chunks(&good)[0];
    let mut claiming = good.clone();
    let claim = HOLE - chunk.body as u64;
    claiming[chunk.offset + 1..chunk.offset + 9].copy_from_slice(&claim.to_le_bytes());
    for (name, bytes) in [("trailing-hole", &good), ("claiming-the-hole", &claiming)] {
        let path = dir.path().join(name);
        std::fs::write(&path, bytes).unwrap();
        std::fs::OpenOptions::new()
            .write(true)
            .open(&path)
            .unwrap()
            .set_len(HOLE)
            .unwrap();
        let reader = BagReader::open(&path).unwrap();
        let read: Result<Vec<_>, _> = reader.messages().unwrap().map(|m| m.map(|_| ())).collect();
        let scan = reader.scan().unwrap();
        assert!(!scan.complete, "{name}: {scan:?}");
        if name == "trailing-hole" {
            assert_eq!(read.unwrap().len() as u64, 3 * PER_CHUNK, "{name}");
        } else {
            assert!(
                matches!(
                    read,
                    Err(BagError::Mcap(mcap::McapError::RecordTooLarge { .. }))
                ),
                "{name}"
            );
            assert!(scan.corrupt, "{name}: {scan:?}");
        }
    }
    let peak = peak_resident_bytes();
    assert!(peak < 1 << 30, "peak resident memory {peak} bytes");
}
