//! Every schema is complete: each non-primitive field type has its `MSG:`
//! section, each section appears once, and constants match the Rust ones.

use std::collections::BTreeSet;

use msgs::foraging_msgs::*;
use msgs::{RosMessage, SCHEMA_SEPARATOR};

const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "int8", "uint8", "int16", "uint16", "int32", "uint32", "int64",
    "uint64", "float32", "float64", "string", "wstring",
];

/// Checks that every type a section refers to has a section of its own.
fn check_complete<T: RosMessage>() {
    let separator = format!("{SCHEMA_SEPARATOR}\n");
    let mut sections = T::SCHEMA.split(&separator);
    let own = sections.next().unwrap();
    let mut defined = BTreeSet::new();
    let mut texts = vec![(T::PACKAGE.to_owned(), own)];
    for section in sections {
        let (first, text) = section.split_once('\n').unwrap();
        let name = first.strip_prefix("MSG: ").expect("MSG: line");
        assert!(
            defined.insert(name.to_owned()),
            "{}: {name} twice",
            T::TYPE_NAME
        );
        texts.push((name.split('/').next().unwrap().to_owned(), text));
    }
    for (package, text) in texts {
        for line in text.lines().map(|l| l.split('#').next().unwrap().trim()) {
            let Some(field_type) = line.split_whitespace().next() else {
                continue;
            };
            if line.contains('=') {
                continue; // constant
            }
            let base = field_type
                .split('[')
                .next()
                .unwrap()
                .split("<=")
                .next()
                .unwrap();
            if PRIMITIVES.contains(&base) {
                continue;
            }
            let full = if base.contains('/') {
                base.to_owned()
            } else {
                format!("{package}/{base}")
            };
            assert!(
                defined.contains(&full),
                "{}: no section for {full}",
                T::TYPE_NAME
            );
        }
    }
}

macro_rules! all_types {
    ($check:ident) => {
        $check::<msgs::builtin_interfaces::Time>();
        $check::<msgs::builtin_interfaces::Duration>();
        $check::<msgs::std_msgs::Header>();
        $check::<msgs::std_msgs::ColorRGBA>();
        $check::<msgs::rosgraph_msgs::Clock>();
        $check::<msgs::geometry_msgs::Point>();
        $check::<msgs::geometry_msgs::Vector3>();
        $check::<msgs::geometry_msgs::Quaternion>();
        $check::<msgs::geometry_msgs::Pose>();
        $check::<msgs::geometry_msgs::PoseArray>();
        $check::<msgs::geometry_msgs::Transform>();
        $check::<msgs::geometry_msgs::TransformStamped>();
        $check::<msgs::sensor_msgs::LaserScan>();
        $check::<msgs::sensor_msgs::CompressedImage>();
        $check::<msgs::tf2_msgs::TFMessage>();
        $check::<msgs::visualization_msgs::UVCoordinate>();
        $check::<msgs::visualization_msgs::MeshFile>();
        $check::<msgs::visualization_msgs::Marker>();
        $check::<msgs::visualization_msgs::MarkerArray>();
        $check::<FootBotSensors>();
        $check::<WheelVelocities>();
        $check::<EpisodeStatus>();
        $check::<GenerationStats>();
        $check::<EpisodeTask>();
        $check::<EvaluationBatch>();
        $check::<EvaluationResults>();
        $check::<WorkerStatus>();
    };
}

#[test]
fn every_schema_is_complete() {
    all_types!(check_complete);
}

fn check_names<T: RosMessage>() {
    assert_eq!(
        T::TYPE_NAME,
        format!("{}/{}/{}", T::PACKAGE, T::KIND, T::NAME)
    );
    assert!(T::SCHEMA.ends_with('\n'), "{}", T::TYPE_NAME);
}

#[test]
fn names_are_consistent() {
    all_types!(check_names);
}

/// The value of constant `name` in a `.msg` text (`uint8 NAME=value`).
fn constant(text: &str, name: &str) -> u8 {
    text.lines()
        .find_map(|l| l.strip_prefix(&format!("uint8 {name}=")))
        .unwrap_or_else(|| panic!("no constant {name}"))
        .trim()
        .parse()
        .unwrap()
}

#[test]
fn state_constants_match_the_msg_files() {
    let s = EpisodeStatus::SCHEMA;
    assert_eq!(constant(s, "STATE_RUNNING"), EpisodeStatus::STATE_RUNNING);
    assert_eq!(constant(s, "STATE_FINISHED"), EpisodeStatus::STATE_FINISHED);
    assert_eq!(constant(s, "STATE_ABORTED"), EpisodeStatus::STATE_ABORTED);
    let w = WorkerStatus::SCHEMA;
    assert_eq!(constant(w, "STATE_IDLE"), WorkerStatus::STATE_IDLE);
    assert_eq!(constant(w, "STATE_BUSY"), WorkerStatus::STATE_BUSY);
    assert_eq!(constant(w, "STATE_LEAVING"), WorkerStatus::STATE_LEAVING);
}
