//! CDR bytes of every message type against an independent encoder: the golden
//! files were written by Python's `rosbags` (see `golden/make_golden.py`) from
//! the same sample values as `common/mod.rs`.

use crate::common::*;
use msgs::{RosMessage, decode_cdr, encode_cdr};

/// Encodes `msg`, compares with the golden file, and decodes the golden bytes
/// back into `msg`.
fn check<T: RosMessage + PartialEq + std::fmt::Debug>(msg: T) {
    let file = format!(
        "{}/tests/golden/{}__{}.cdr",
        env!("CARGO_MANIFEST_DIR"),
        T::PACKAGE,
        T::NAME
    );
    let golden = std::fs::read(&file).unwrap_or_else(|e| panic!("{file}: {e}"));
    let ours = encode_cdr(&msg);
    assert_eq!(
        ours,
        golden,
        "{} differs from rosbags' encoding",
        T::TYPE_NAME
    );
    assert_eq!(decode_cdr::<T>(&golden).unwrap(), msg);
}

#[test]
fn header() {
    check(header_sample());
}

#[test]
fn clock() {
    check(clock_sample());
}

#[test]
fn laser_scan() {
    check(laser_scan_sample());
}

#[test]
fn pose_array() {
    check(pose_array_sample());
}

#[test]
fn tf_message() {
    check(tf_sample());
}

#[test]
fn marker_array_of_jazzy() {
    check(marker_array_sample());
}

#[test]
fn foot_bot_sensors() {
    check(sensors_sample());
}

#[test]
fn wheel_velocities() {
    check(wheels_sample());
}

#[test]
fn episode_status() {
    check(episode_status_sample());
}

#[test]
fn generation_stats() {
    check(generation_stats_sample());
}

#[test]
fn worker_protocol() {
    check(batch_sample());
    check(results_sample());
    check(worker_status_sample());
}

#[test]
fn sensors_layout_by_hand() {
    // Header: 8 (Time) + 4 (length 20) + 20 ("footbot_3/base_link" + NUL) = 32
    // bytes, already 8-aligned; then the trial (uint64, 8 bytes), then
    // 24 + 24 + 4 + 8 = 60 float64 without length prefixes: 4 + 32 + 8 + 480 = 524 bytes.
    let bytes = encode_cdr(&sensors_sample());
    assert_eq!(bytes.len(), 524);
    assert_eq!(
        &bytes[4 + 32..4 + 32 + 8],
        &0x0123_4567_89AB_CDEF_u64.to_le_bytes()
    );
    assert_eq!(
        &bytes[4 + 40 + 8..4 + 40 + 16],
        &(1.0f64 / 24.0).to_le_bytes()
    );
}
