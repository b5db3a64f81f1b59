//! Our RIHS01 type hashes equal those of Python's `rosbags` (an independent
//! implementation of REP 2011), for every type of `msgs`: the standard ones
//! against rosbags' own ROS 2 Jazzy definitions, ours from the package files.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

use integration_tests::test_python;
use msgs::type_hash::type_hash;
use msgs::*;

/// `TYPE_NAME HASH` for each listed type.
macro_rules! hash_lines {
    ($($ty:ty),* $(,)?) => {
        vec![$(format!("{} {}", <$ty as RosMessage>::TYPE_NAME, type_hash::<$ty>())),*]
    };
}

#[test]
fn every_type_hash_equals_rosbags() {
    let lines = hash_lines![
        builtin_interfaces::Duration,
        builtin_interfaces::Time,
        std_msgs::Header,
        std_msgs::ColorRGBA,
        rosgraph_msgs::Clock,
        geometry_msgs::Point,
        geometry_msgs::Vector3,
        geometry_msgs::Quaternion,
        geometry_msgs::Pose,
        geometry_msgs::PoseArray,
        geometry_msgs::Transform,
        geometry_msgs::TransformStamped,
        geometry_msgs::Twist,
        sensor_msgs::LaserScan,
        sensor_msgs::CompressedImage,
        tf2_msgs::TFMessage,
        visualization_msgs::Marker,
        visualization_msgs::MarkerArray,
        visualization_msgs::MeshFile,
        visualization_msgs::UVCoordinate,
        foraging_msgs::EpisodeStatus,
        foraging_msgs::EpisodeTask,
        foraging_msgs::EvaluationBatch,
        foraging_msgs::EvaluationResults,
        foraging_msgs::FootBotSensors,
        foraging_msgs::GenerationStats,
        foraging_msgs::WheelVelocities,
        foraging_msgs::WorkerStatus,
    ];
    let python = test_python("rosbags");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut child = Command::new(python)
        .arg(root.join("tests/tests/type_hashes.py"))
        .arg(root.join("msgs"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("running type_hashes.py");
    child
        .stdin
        .take()
        .unwrap()
        .write_all(lines.join("\n").as_bytes())
        .unwrap();
    let output = child.wait_with_output().unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stdout}{stderr}");
    assert!(
        stdout.contains(&format!("ok: {} hashes", lines.len())),
        "{stdout}"
    );
}
