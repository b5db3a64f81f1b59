//! QoS profiles of the stack's topics.

use std::time::Duration;

use ros2_client::QosProfile;
use ros2_client::qos::{Durability, History, WhenFull};

/// Sensors and commands: reliable, volatile, the last few samples. Lockstep
/// needs every sample, and a reader keeps only the latest ones because a stale
/// sample is of no use to a controller.
pub fn control() -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Wait(Duration::from_secs(1)))
        .history(History::KeepLast { depth: 16 })
}

/// Telemetry (`/clock`, `/tf`, scans, objects, status): reliable, volatile,
/// keep the last sample: what `ros2 topic echo` and RViz expect by default.
pub fn telemetry() -> QosProfile {
    QosProfile::publisher_default().history(History::KeepLast { depth: 1 })
}

/// Latched topics (`/arena/markers`): transient local, so late joiners (RViz
/// started after the simulator) still get them.
pub fn latched() -> QosProfile {
    QosProfile::publisher_default()
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
}

/// Readings from real sensors (a robot driver's `scan`): best effort, keep the
/// last sample. A best-effort reader matches both best-effort writers (what
/// laser drivers use, rclcpp's `SensorDataQoS`) and reliable ones (the
/// simulator's telemetry).
pub fn sensor_data() -> QosProfile {
    QosProfile::publisher_default()
        .reliability_best_effort()
        .history(History::KeepLast { depth: 1 })
}
