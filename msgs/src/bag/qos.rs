//! The QoS of a recorded topic, and its `offered_qos_profiles` YAML.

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

/// The QoS a topic's publisher offers, as recorded in a bag.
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

/// rosbag2's spelling of an infinite duration (`RMW_DURATION_INFINITE`,
/// i64::MAX nanoseconds, split into seconds and nanoseconds).
const INFINITE_DURATION: &str = "\n    sec: 9223372036\n    nsec: 854775807";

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

    /// The `offered_qos_profiles` value: a YAML list with one profile, in the
    /// form rosbag2 (Jazzy) writes.
    pub fn offered_qos_profiles_yaml(&self) -> String {
        let reliability = match self.reliability {
            Reliability::Reliable => "reliable",
            Reliability::BestEffort => "best_effort",
        };
        let durability = match self.durability {
            Durability::Volatile => "volatile",
            Durability::TransientLocal => "transient_local",
        };
        format!(
            "- history: keep_last\n  depth: {depth}\n  reliability: {reliability}\n  \
             durability: {durability}\n  deadline:{inf}\n  lifespan:{inf}\n  \
             liveliness: automatic\n  liveliness_lease_duration:{inf}\n  \
             avoid_ros_namespace_conventions: false",
            depth = self.depth,
            inf = INFINITE_DURATION,
        )
    }
}

impl TopicQos {
    /// Reads back the first profile of an `offered_qos_profiles` value (rosbag2's
    /// YAML, as [`TopicQos::offered_qos_profiles_yaml`] writes it); `None` if it
    /// names no reliability, durability or depth this type knows.
    pub fn from_offered_qos_profiles_yaml(yaml: &str) -> Option<TopicQos> {
        let value = |key: &str| {
            yaml.lines()
                .map(|l| l.trim_start_matches(['-', ' ']))
                .find_map(|l| l.strip_prefix(key)?.strip_prefix(':').map(str::trim))
        };
        let reliability = match value("reliability")? {
            "reliable" => Reliability::Reliable,
            "best_effort" => Reliability::BestEffort,
            _ => return None,
        };
        let durability = match value("durability")? {
            "volatile" => Durability::Volatile,
            "transient_local" => Durability::TransientLocal,
            _ => return None,
        };
        let depth = value("depth")?.parse().ok()?;
        Some(TopicQos {
            reliability,
            durability,
            depth,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaml_reads_back() {
        for qos in [
            TopicQos::RELIABLE,
            TopicQos::LATCHED,
            TopicQos {
                reliability: Reliability::BestEffort,
                durability: Durability::Volatile,
                depth: 16,
            },
        ] {
            let yaml = qos.offered_qos_profiles_yaml();
            assert_eq!(TopicQos::from_offered_qos_profiles_yaml(&yaml), Some(qos));
        }
        assert_eq!(TopicQos::from_offered_qos_profiles_yaml("- depth: x"), None);
    }

    #[test]
    fn latched_yaml_is_rosbag2s() {
        // Written out by hand from rosbag2's YAML encoding of rclcpp::QoS.
        let expected = "\
- history: keep_last
  depth: 1
  reliability: reliable
  durability: transient_local
  deadline:
    sec: 9223372036
    nsec: 854775807
  lifespan:
    sec: 9223372036
    nsec: 854775807
  liveliness: automatic
  liveliness_lease_duration:
    sec: 9223372036
    nsec: 854775807
  avoid_ros_namespace_conventions: false";
        assert_eq!(TopicQos::LATCHED.offered_qos_profiles_yaml(), expected);
    }

    #[test]
    fn best_effort_volatile_spelling() {
        let yaml = TopicQos {
            reliability: Reliability::BestEffort,
            durability: Durability::Volatile,
            depth: 5,
        }
        .offered_qos_profiles_yaml();
        assert!(yaml.contains("  depth: 5\n  reliability: best_effort\n  durability: volatile\n"));
    }
}
