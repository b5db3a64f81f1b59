//! CDR decoding of every message type the nodes subscribe to or read from bags, on
//! arbitrary bytes: the first byte picks the type, the rest is the serialized
//! message. Decoding must give a message or an error, never panic or allocate
//! without bound; a message that decodes must encode to bytes that decode to the
//! same encoding again.
#![no_main]

use libfuzzer_sys::fuzz_target;
use msgs::foraging_msgs::{
    EpisodeStatus, EvaluationBatch, EvaluationResults, FootBotSensors, GenerationStats,
    WheelVelocities, WorkerStatus,
};
use msgs::geometry_msgs::{PoseArray, Twist};
use msgs::rosgraph_msgs::Clock;
use msgs::sensor_msgs::LaserScan;
use msgs::tf2_msgs::TFMessage;
use msgs::visualization_msgs::MarkerArray;
use msgs::{decode_cdr, encode_cdr};
use serde::Serialize;
use serde::de::DeserializeOwned;

fn check<T: Serialize + DeserializeOwned>(cdr: &[u8]) {
    if let Ok(message) = decode_cdr::<T>(cdr) {
        let once = encode_cdr(&message);
        let back: T = decode_cdr(&once).expect("an encoded message decodes");
        assert_eq!(encode_cdr(&back), once, "encoding is stable");
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&which, cdr)) = data.split_first() else {
        return;
    };
    match which % 13 {
        0 => check::<FootBotSensors>(cdr),
        1 => check::<WheelVelocities>(cdr),
        2 => check::<EvaluationBatch>(cdr),
        3 => check::<EvaluationResults>(cdr),
        4 => check::<WorkerStatus>(cdr),
        5 => check::<EpisodeStatus>(cdr),
        6 => check::<GenerationStats>(cdr),
        7 => check::<Clock>(cdr),
        8 => check::<LaserScan>(cdr),
        9 => check::<TFMessage>(cdr),
        10 => check::<PoseArray>(cdr),
        11 => check::<MarkerArray>(cdr),
        _ => check::<Twist>(cdr),
    }
});
