//! The wire contract of distributed evolution: topics, their QoS, and the timing
//! both sides agree on.
//!
//! * workers publish [`WorkerStatus`](msgs::foraging_msgs::WorkerStatus) on
//!   [`WORKERS_TOPIC`] every [`HEARTBEAT_PERIOD`];
//! * the evolution node publishes each
//!   [`EvaluationBatch`](msgs::foraging_msgs::EvaluationBatch) on [`BATCHES_TOPIC`],
//!   addressed by worker name (several workers on one service would all answer);
//! * a worker publishes its
//!   [`EvaluationResults`](msgs::foraging_msgs::EvaluationResults) on [`RESULTS_TOPIC`].
//!
//! Batches and results are reliable and transient-local, so a reader matched
//! a little after a sample was written still receives it.

use std::time::Duration;

use msgs::ros::ros2_client::QosProfile;
use msgs::ros::ros2_client::qos::{Durability, History, WhenFull};

/// Topic of the workers' heartbeats.
pub const WORKERS_TOPIC: &str = "/evolution/workers";
/// Topic of the batches, each naming the worker it is for.
pub const BATCHES_TOPIC: &str = "/evolution/batches";
/// Topic of the results.
pub const RESULTS_TOPIC: &str = "/evolution/results";

/// How often a worker announces itself.
pub const HEARTBEAT_PERIOD: Duration = Duration::from_millis(200);

/// Samples of batches and results a writer keeps for late-matched readers.
const HISTORY_DEPTH: usize = 64;

/// QoS of the heartbeats: reliable, the latest few.
pub fn heartbeat_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Wait(Duration::from_millis(100)))
        .history(History::KeepLast { depth: 8 })
}

/// QoS of batches and results: reliable and transient-local.
pub fn work_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Wait(Duration::from_secs(1)))
        .durability(Durability::TransientLocal)
        .history(History::KeepLast {
            depth: HISTORY_DEPTH,
        })
}
