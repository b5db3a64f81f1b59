//! Quality of service of the stack's topics: the policies a publisher offers
//! ([`TopicQos`], what a bag records) and, with them, how long a reliable
//! publisher may block ([`Qos`], what a node creates its endpoints with).
//!
//! The profiles are named after what they carry; [`crate::topics`] gives each
//! topic its profile.

use std::time::Duration;

/// Delivery guarantee of a topic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reliability {
    /// Every sample is delivered (retransmitted if needed).
    Reliable,
    /// Samples may be lost.
    BestEffort,
}

/// Whether late subscribers get samples published before they joined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Durability {
    /// Only samples published after the subscription.
    Volatile,
    /// The last `depth` samples too ("latched"), e.g. `/arena/markers`.
    TransientLocal,
}

/// The QoS a topic's publisher offers, as recorded in a bag (rosbag2's
/// `offered_qos_profiles`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TopicQos {
    /// Reliability.
    pub reliability: Reliability,
    /// Durability.
    pub durability: Durability,
    /// History depth (keep last).
    pub depth: u32,
}

impl Default for TopicQos {
    fn default() -> Self {
        Self::RELIABLE
    }
}

impl TopicQos {
    /// Reliable, volatile, keep last 10: rclcpp's default for publishers.
    pub const RELIABLE: Self = Self {
        reliability: Reliability::Reliable,
        durability: Durability::Volatile,
        depth: 10,
    };
    /// Reliable, transient local, keep last 1: a latched topic such as
    /// `/arena/markers`.
    pub const LATCHED: Self = Self {
        reliability: Reliability::Reliable,
        durability: Durability::TransientLocal,
        depth: 1,
    };
}

/// A topic's QoS in full: the policies its publisher offers, and how long a
/// reliable `publish` waits for room in a full send window before it fails
/// (DDS's `max_blocking_time`, which rmw's profiles, and so bags, leave out).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Qos {
    /// The offered policies: what a bag of the topic records.
    pub policies: TopicQos,
    /// A reliable publisher's longest wait for room (unused when best effort).
    pub max_blocking: Duration,
}

/// ros2-client's default wait of a reliable publisher.
const DEFAULT_BLOCKING: Duration = Duration::from_millis(100);

impl Qos {
    /// Sensors and commands: reliable, volatile, the last 16 samples, a publish
    /// waiting up to 1 s. Lockstep needs every sample, and a reader keeps only
    /// the latest ones because a stale sample is of no use to a controller.
    pub const CONTROL: Qos = Qos {
        policies: TopicQos {
            reliability: Reliability::Reliable,
            durability: Durability::Volatile,
            depth: 16,
        },
        max_blocking: Duration::from_secs(1),
    };

    /// Telemetry (`/clock`, `/tf`, scans, objects, status): reliable, volatile,
    /// keep the last sample: what `ros2 topic echo` and RViz expect by default.
    pub const TELEMETRY: Qos = Qos {
        policies: TopicQos {
            reliability: Reliability::Reliable,
            durability: Durability::Volatile,
            depth: 1,
        },
        max_blocking: DEFAULT_BLOCKING,
    };

    /// Latched topics (`/arena/markers`): transient local, keep the last
    /// sample, so late joiners (RViz started after the simulator) still get it.
    pub const LATCHED: Qos = Qos {
        policies: TopicQos::LATCHED,
        max_blocking: DEFAULT_BLOCKING,
    };

    /// Readings from real sensors (a robot driver's `scan`): best effort, keep
    /// the last sample. A best-effort reader matches both best-effort writers
    /// (what laser drivers use, rclcpp's `SensorDataQoS`) and reliable ones (the
    /// simulator's telemetry).
    pub const SENSOR_DATA: Qos = Qos {
        policies: TopicQos {
            reliability: Reliability::BestEffort,
            durability: Durability::Volatile,
            depth: 1,
        },
        max_blocking: DEFAULT_BLOCKING,
    };

    /// The workers' heartbeats: reliable, the latest few.
    pub const HEARTBEAT: Qos = Qos {
        policies: TopicQos {
            reliability: Reliability::Reliable,
            durability: Durability::Volatile,
            depth: 8,
        },
        max_blocking: DEFAULT_BLOCKING,
    };

    /// Batches and results of distributed evolution: reliable and transient
    /// local, keeping 64 samples, so a reader matched a little after a sample
    /// was written still receives it.
    pub const WORK: Qos = Qos {
        policies: TopicQos {
            reliability: Reliability::Reliable,
            durability: Durability::TransientLocal,
            depth: 64,
        },
        max_blocking: Duration::from_secs(1),
    };

    /// A topic that is only ever recorded (a run's log): rclcpp's publisher
    /// default, [`TopicQos::RELIABLE`].
    pub const RECORDED: Qos = Qos {
        policies: TopicQos::RELIABLE,
        max_blocking: DEFAULT_BLOCKING,
    };
}
