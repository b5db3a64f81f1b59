//! The wire contract of distributed evolution: its topics (in the registry,
//! [`msgs::topics`]) and the timing both sides agree on.
//!
//! * workers publish [`WorkerStatus`](msgs::foraging_msgs::WorkerStatus) on
//!   [`WORKERS`](msgs::topics::WORKERS) every [`HEARTBEAT_PERIOD`];
//! * the evolution node publishes each
//!   [`EvaluationBatch`](msgs::foraging_msgs::EvaluationBatch) on
//!   [`BATCHES`](msgs::topics::BATCHES), addressed by worker name (several
//!   workers on one service would all answer);
//! * a worker publishes its
//!   [`EvaluationResults`](msgs::foraging_msgs::EvaluationResults) on
//!   [`RESULTS`](msgs::topics::RESULTS).
//!
//! Batches and results are reliable and transient-local
//! ([`Qos::WORK`](msgs::qos::Qos::WORK)), so a reader matched a little after a
//! sample was written still receives it.

use std::time::Duration;

/// How often a worker announces itself.
pub const HEARTBEAT_PERIOD: Duration = Duration::from_millis(200);
