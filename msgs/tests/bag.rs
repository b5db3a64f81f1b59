//! Bags: byte-identical on re-run, readable back, with summary and statistics.

use std::collections::BTreeMap;
use std::io::Cursor;

use crate::common::*;
use msgs::bag::{
    BagError, BagMetadata, BagOptions, BagReader, BagWriter, SOFTWARE_METADATA, TopicQos,
};
use msgs::foraging_msgs::FootBotSensors;
use msgs::geometry_msgs::PoseArray;
use msgs::rosgraph_msgs::Clock;
use msgs::visualization_msgs::MarkerArray;

const TICK_NS: u64 = 100_000_000;

/// A 3-tick recording of two robots, with metadata and a latched topic.
fn record(options: BagOptions) -> Vec<u8> {
    let mut bag = BagWriter::new(Cursor::new(Vec::new()), options).unwrap();
    bag.add_metadata("experiment", BTreeMap::from([("seed".into(), "7".into())]))
        .unwrap();
    bag.declare_topic::<MarkerArray>("/arena/markers", TopicQos::LATCHED)
        .unwrap();
    bag.write("/arena/markers", 0, &marker_array_sample())
        .unwrap();
    for tick in 0..3u64 {
        let t = tick * TICK_NS;
        bag.write(
            "/clock",
            t,
            &Clock {
                clock: msgs::builtin_interfaces::Time::from_nanos(t),
            },
        )
        .unwrap();
        for robot in 0..2 {
            let mut s = sensors_sample();
            s.light[0] = (tick * 2 + robot) as f64;
            bag.write(&format!("/footbot_{robot}/sensors"), t, &s)
                .unwrap();
        }
        bag.write("/objects", t, &pose_array_sample()).unwrap();
    }
    bag.finish().unwrap().into_inner()
}

#[test]
fn same_messages_give_same_bytes() {
    for options in [
        BagOptions::default(),
        BagOptions {
            compression: msgs::bag::BagCompression::None,
            ..BagOptions::default()
        },
        BagOptions {
            compression: msgs::bag::BagCompression::Lz4,
            chunk_size: 512,
        },
    ] {
        assert_eq!(record(options), record(options), "{options:?}");
    }
}

#[test]
fn bag_reads_back_in_order() {
    let bag = BagReader::from_bytes(record(BagOptions::default()));
    let sensors = bag
        .read_topic::<FootBotSensors>("/footbot_1/sensors")
        .unwrap();
    // Robot 1 at tick t has light[0] = 2t + 1.
    let light: Vec<(u64, f64)> = sensors.iter().map(|(t, s)| (*t, s.light[0])).collect();
    assert_eq!(light, [(0, 1.0), (TICK_NS, 3.0), (2 * TICK_NS, 5.0)]);
    let markers = bag.read_topic::<MarkerArray>("/arena/markers").unwrap();
    assert_eq!(markers, [(0, marker_array_sample())]);

    let first = bag.messages().unwrap().next().unwrap().unwrap();
    assert_eq!(first.schema_name(), "visualization_msgs/msg/MarkerArray");
    assert_eq!(&first.cdr()[..4], &[0, 1, 0, 0]);
    assert!(matches!(
        first.decode::<PoseArray>(),
        Err(BagError::SchemaMismatch { .. })
    ));
}

#[test]
fn summary_lists_topics_qos_and_statistics() {
    let bag = BagReader::from_bytes(record(BagOptions::default()));
    let stats = bag.statistics().unwrap().expect("statistics record");
    // 1 marker array + 3 ticks × (clock + 2 sensors + objects) = 13 messages.
    assert_eq!(stats.message_count, 13);
    assert_eq!(
        (
            stats.schema_count,
            stats.channel_count,
            stats.metadata_count
        ),
        (4, 5, 2)
    );
    assert_eq!(
        (stats.message_start_time, stats.message_end_time),
        (0, 2 * TICK_NS)
    );

    let topics = bag.topics().unwrap();
    let names: Vec<&str> = topics.iter().map(|t| t.topic.as_str()).collect();
    assert_eq!(
        names,
        [
            "/arena/markers",
            "/clock",
            "/footbot_0/sensors",
            "/footbot_1/sensors",
            "/objects"
        ]
    );
    for t in &topics {
        assert_eq!(
            (t.schema_encoding.as_str(), t.message_encoding.as_str()),
            ("ros2msg", "cdr")
        );
        let qos = t.offered_qos_profiles.as_deref().unwrap();
        let latched = t.topic == "/arena/markers";
        assert_eq!(qos.contains("durability: 1\n"), latched, "{}", t.topic);
    }
    // Each channel carries its type's RIHS01 hash, as rosbag2 Jazzy writes it.
    assert_eq!(
        topics[1].topic_type_hash.as_deref(),
        Some(msgs::type_hash::type_hash::<Clock>().as_str())
    );
    assert_eq!(topics[2].type_name, "foraging_msgs/msg/FootBotSensors");
    assert_eq!(topics[2].message_count, 3);

    let metadata = bag.metadata().unwrap();
    let software = BagMetadata {
        name: SOFTWARE_METADATA.into(),
        entries: msgs::bag::software_metadata(),
    };
    let expected = BagMetadata {
        name: "experiment".into(),
        entries: BTreeMap::from([("seed".into(), "7".into())]),
    };
    assert_eq!(metadata, [software, expected]);
}

#[test]
fn every_bag_names_the_software_that_wrote_it() {
    let bytes = record(BagOptions::default());
    // The header's library field, as any MCAP reader shows it.
    let header = mcap::read::LinearReader::new(&bytes)
        .unwrap()
        .next()
        .unwrap()
        .unwrap();
    let mcap::records::Record::Header(header) = header else {
        panic!("the first record is not the header: {header:?}");
    };
    assert_eq!(header.profile, "ros2");
    assert_eq!(
        header.library,
        format!(
            "foraging {}; {}",
            msgs::SOFTWARE_VERSION,
            mcap::LIBRARY_IDENTIFIER
        )
    );
    // The metadata record, first of all.
    let metadata = BagReader::from_bytes(bytes).metadata().unwrap();
    assert_eq!(metadata[0].name, SOFTWARE_METADATA);
    assert_eq!(metadata[0].entries["name"], "foraging");
    assert_eq!(metadata[0].entries["version"], msgs::SOFTWARE_VERSION);
    assert_eq!(metadata[0].entries["commit"], msgs::version::GIT_COMMIT);
}

/// [`record`]'s bag, written through the topics' handles (`write_on`) instead of by name.
fn record_on_handles(options: BagOptions) -> Vec<u8> {
    let mut bag = BagWriter::new(Cursor::new(Vec::new()), options).unwrap();
    bag.add_metadata("experiment", BTreeMap::from([("seed".into(), "7".into())]))
        .unwrap();
    let markers = bag
        .declare_topic::<MarkerArray>("/arena/markers", TopicQos::LATCHED)
        .unwrap();
    bag.write_on(markers, 0, &marker_array_sample()).unwrap();
    let mut clock = None;
    let mut sensors = Vec::new();
    let mut objects = None;
    for tick in 0..3u64 {
        let t = tick * TICK_NS;
        // Declared where `record` first writes them, so the channels come in the same order.
        let clock = *clock.get_or_insert_with(|| {
            bag.declare_topic::<Clock>("/clock", TopicQos::RELIABLE)
                .unwrap()
        });
        let stamp = msgs::builtin_interfaces::Time::from_nanos(t);
        bag.write_on(clock, t, &Clock { clock: stamp }).unwrap();
        for robot in 0..2 {
            if sensors.len() == robot {
                let name = format!("/footbot_{robot}/sensors");
                sensors.push(bag.declare_topic(&name, TopicQos::RELIABLE).unwrap());
            }
            let mut s = sensors_sample();
            s.light[0] = (tick * 2 + robot as u64) as f64;
            bag.write_on::<FootBotSensors>(sensors[robot], t, &s)
                .unwrap();
        }
        let objects = *objects.get_or_insert_with(|| {
            bag.declare_topic::<PoseArray>("/objects", TopicQos::RELIABLE)
                .unwrap()
        });
        bag.write_on(objects, t, &pose_array_sample()).unwrap();
    }
    bag.finish().unwrap().into_inner()
}

#[test]
fn writing_through_a_handle_gives_the_bytes_of_writing_by_name() {
    for options in [
        BagOptions::default(),
        BagOptions {
            compression: msgs::bag::BagCompression::Lz4,
            chunk_size: 512,
        },
    ] {
        assert_eq!(record_on_handles(options), record(options), "{options:?}");
    }
}

#[test]
fn a_topic_declared_again_gives_the_same_handle() {
    let mut bag = BagWriter::new(Cursor::new(Vec::new()), BagOptions::default()).unwrap();
    let first = bag
        .declare_topic::<Clock>("/clock", TopicQos::RELIABLE)
        .unwrap();
    bag.write("/other", 0, &clock_sample()).unwrap();
    let again = bag
        .declare_topic::<Clock>("/clock", TopicQos::RELIABLE)
        .unwrap();
    bag.write_on(again, 1, &clock_sample()).unwrap();
    bag.write_on(first, 2, &clock_sample()).unwrap();
    let reader = BagReader::from_bytes(bag.finish().unwrap().into_inner());
    let times: Vec<u64> = reader
        .read_topic::<Clock>("/clock")
        .unwrap()
        .into_iter()
        .map(|(t, _)| t)
        .collect();
    assert_eq!(times, [1, 2]);
}

#[test]
fn a_topic_keeps_its_type_and_qos() {
    let mut bag = BagWriter::new(Cursor::new(Vec::new()), BagOptions::default()).unwrap();
    bag.write("/clock", 0, &clock_sample()).unwrap();
    assert!(matches!(
        bag.write("/clock", 1, &header_sample()),
        Err(BagError::TopicTypeMismatch { .. })
    ));
    assert!(
        bag.declare_topic::<Clock>("/clock", TopicQos::RELIABLE)
            .is_ok()
    );
    assert!(matches!(
        bag.declare_topic::<Clock>("/clock", TopicQos::LATCHED),
        Err(BagError::TopicQosMismatch(_))
    ));
}

#[test]
fn file_bag_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run.mcap");
    let mut bag = BagWriter::create(&path, BagOptions::default()).unwrap();
    bag.write("/footbot_0/cmd_wheels", 5, &wheels_sample())
        .unwrap();
    bag.finish().unwrap();
    let read = BagReader::open(&path)
        .unwrap()
        .read_topic("/footbot_0/cmd_wheels")
        .unwrap();
    assert_eq!(read, [(5, wheels_sample())]);
}

/// Set in the child process [`fuzzed_bags_give_errors_not_aborts`] reads the
/// inputs in.
const FUZZED_BAGS_CHILD: &str = "FORAGING_FUZZED_BAGS_CHILD";

/// The child's address-space limit, KiB (`ulimit -v`): far above what reading a
/// 100 kB bag needs, far below the 3 GB one string of the second finding claims.
const FUZZED_BAGS_ADDRESS_SPACE_KIB: u64 = 1 << 20;

/// Inputs the `bag_reader` fuzz target (fuzz/) crashed on, and one built like the
/// second of them, each read with every reader entry point: each must give a value
/// or an error, never abort.
///
/// The reading runs in a child process (this test binary again) under `ulimit -v`,
/// as libFuzzer's memory limit did: an allocation of 3 GB that is never touched
/// succeeds on an overcommitting Linux, so without a limit the second finding
/// would pass unfixed.
#[test]
fn fuzzed_bags_give_errors_not_aborts() {
    if std::env::var_os(FUZZED_BAGS_CHILD).is_some() {
        read_fuzzed_bags();
        return;
    }
    let test_binary = std::env::current_exe().unwrap();
    // This test's name in the binary: its module path without the crate's name.
    let module = module_path!().split_once("::").map_or("", |(_, path)| path);
    let name = format!("{module}::fuzzed_bags_give_errors_not_aborts");
    let output = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v {FUZZED_BAGS_ADDRESS_SPACE_KIB} && exec \"$0\" \"$@\""
        ))
        .arg(test_binary)
        .args([&name, "--exact", "--test-threads=1"])
        .env(FUZZED_BAGS_CHILD, "1")
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success() && stdout.contains("1 passed"),
        "reading the fuzzed bags under ulimit -v {FUZZED_BAGS_ADDRESS_SPACE_KIB}: {}\n{stdout}\n{}",
        output.status,
        String::from_utf8_lossy(&output.stderr)
    );
}

/// An MCAP record: opcode, u64 length, body.
fn mcap_record(opcode: u8, body: &[u8]) -> Vec<u8> {
    let mut record = vec![opcode];
    record.extend_from_slice(&(body.len() as u64).to_le_bytes());
    record.extend_from_slice(body);
    record
}

/// An MCAP string: u32 length, bytes.
fn mcap_string(text: &str) -> Vec<u8> {
    let mut string = (text.len() as u32).to_le_bytes().to_vec();
    string.extend_from_slice(text.as_bytes());
    string
}

/// The magic, a header, and a schema record in the data section whose name
/// claims 3 220 439 047 bytes (the second finding's length) with 20 bytes left.
fn bag_with_a_schema_name_claiming_3_gb() -> Vec<u8> {
    let mut bytes = mcap::MAGIC.to_vec();
    let header = [mcap_string("ros2"), mcap_string("hand-built")].concat();
    bytes.extend(mcap_record(0x01, &header));
    let mut schema = 1u16.to_le_bytes().to_vec();
    schema.extend_from_slice(&3_220_439_047u32.to_le_bytes());
    schema.extend_from_slice(b"foraging_msgs/msg/Fo");
    bytes.extend(mcap_record(0x03, &schema));
    bytes
}

/// `bytes` with the footer's summary CRC set to 0 ("not computed"): a crafted
/// file is not stopped by a CRC, so the length bounds must hold without one.
fn without_summary_crc(bytes: &[u8]) -> Vec<u8> {
    let mut bytes = bytes.to_vec();
    let crc = bytes.len() - mcap::MAGIC.len() - 4;
    bytes[crc..crc + 4].fill(0);
    bytes
}

fn read_fuzzed_bags() {
    let summary_string = &without_summary_crc(include_bytes!(
        "data/bag_reader-mcap-summary-string-length.mcap"
    ));
    let inputs: [(&str, Vec<u8>); 4] = [
        (
            "a summary schema's string claiming 3 GB, its CRC as fuzzed",
            include_bytes!("data/bag_reader-mcap-summary-string-length.mcap").to_vec(),
        ),
        (
            "an inner record claiming 33 TB",
            include_bytes!("data/bag_reader-mcap-inner-record-length.mcap").to_vec(),
        ),
        (
            "a summary schema's string claiming 3 GB",
            summary_string.to_vec(),
        ),
        (
            "a data section schema's name claiming 3 GB",
            bag_with_a_schema_name_claiming_3_gb(),
        ),
    ];
    for (what, bytes) in inputs {
        let bag = BagReader::from_bytes(bytes);
        let _ = bag.topics();
        let _ = bag.statistics();
        let _ = bag.metadata();
        let _ = bag.scan();
        let read: Result<Vec<_>, _> = bag.messages().and_then(|m| m.collect());
        assert!(read.is_err(), "{what}: read as a good bag");
        let (_, problem) = bag.recover_messages().expect("starts like an MCAP file");
        assert!(problem.is_some(), "{what}: recovered as a whole bag");
    }
    // The summary readers name the field that does not fit.
    let bag = BagReader::from_bytes(summary_string.to_vec());
    for error in [
        bag.topics().map(drop),
        bag.statistics().map(drop),
        bag.metadata().map(drop),
    ] {
        assert!(
            matches!(
                error,
                Err(BagError::FieldLength {
                    opcode: 0x03,
                    declared: 3_220_439_047,
                    ..
                })
            ),
            "{error:?}"
        );
    }
}
