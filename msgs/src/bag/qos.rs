//! A recorded topic's QoS as its `offered_qos_profiles` YAML.

use crate::qos::{Durability, Reliability, TopicQos};

/// rosbag2's spelling of an infinite duration (`RMW_DURATION_INFINITE`,
/// i64::MAX nanoseconds, split into seconds and nanoseconds).
const INFINITE_DURATION: &str = "\n    sec: 9223372036\n    nsec: 854775807";

impl TopicQos {
    /// The `offered_qos_profiles` value: a YAML list with one profile, its
    /// policies as rmw's enum numbers, the form rosbag2 Humble writes.
    ///
    /// Both distributions read this form, and only this one is read by both:
    /// Humble's `rosbag2_transport` decodes `history`, `reliability`,
    /// `durability` and `liveliness` with `as<int>()` (text such as
    /// `reliable` is a "bad conversion"), while Jazzy's `rosbag2_storage`
    /// first tries `history` as an integer and, if it is one, reads the
    /// other policies as integers too (metadata version 8), else as text
    /// (version 9). Durations are `sec`/`nsec` pairs in both.
    pub fn offered_qos_profiles_yaml(&self) -> String {
        format!(
            "- history: {history}\n  depth: {depth}\n  reliability: {reliability}\n  \
             durability: {durability}\n  deadline:{inf}\n  lifespan:{inf}\n  \
             liveliness: {liveliness}\n  liveliness_lease_duration:{inf}\n  \
             avoid_ros_namespace_conventions: false",
            history = rmw::HISTORY_KEEP_LAST,
            depth = self.depth,
            reliability = match self.reliability {
                Reliability::Reliable => rmw::RELIABILITY_RELIABLE,
                Reliability::BestEffort => rmw::RELIABILITY_BEST_EFFORT,
            },
            durability = match self.durability {
                Durability::Volatile => rmw::DURABILITY_VOLATILE,
                Durability::TransientLocal => rmw::DURABILITY_TRANSIENT_LOCAL,
            },
            liveliness = rmw::LIVELINESS_AUTOMATIC,
            inf = INFINITE_DURATION,
        )
    }
}

impl TopicQos {
    /// Reads back the first profile of an `offered_qos_profiles` value: rosbag2's
    /// YAML with the policies as rmw's numbers (as
    /// [`TopicQos::offered_qos_profiles_yaml`] writes them) or as words (Jazzy's
    /// metadata version 9); `None` if it names no reliability, durability or
    /// depth this type knows.
    pub fn from_offered_qos_profiles_yaml(yaml: &str) -> Option<TopicQos> {
        let value = |key: &str| {
            yaml.lines()
                .map(|l| l.trim_start_matches(['-', ' ']))
                .find_map(|l| l.strip_prefix(key)?.strip_prefix(':').map(str::trim))
        };
        let reliability = match value("reliability")? {
            "reliable" => Reliability::Reliable,
            "best_effort" => Reliability::BestEffort,
            n if n.parse() == Ok(rmw::RELIABILITY_RELIABLE) => Reliability::Reliable,
            n if n.parse() == Ok(rmw::RELIABILITY_BEST_EFFORT) => Reliability::BestEffort,
            _ => return None,
        };
        let durability = match value("durability")? {
            "volatile" => Durability::Volatile,
            "transient_local" => Durability::TransientLocal,
            n if n.parse() == Ok(rmw::DURABILITY_VOLATILE) => Durability::Volatile,
            n if n.parse() == Ok(rmw::DURABILITY_TRANSIENT_LOCAL) => Durability::TransientLocal,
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

/// The numbers of rmw's QoS policy enums (`rmw/types.h`, the same in Humble and
/// Jazzy).
mod rmw {
    /// `RMW_QOS_POLICY_HISTORY_KEEP_LAST`.
    pub const HISTORY_KEEP_LAST: u8 = 1;
    /// `RMW_QOS_POLICY_RELIABILITY_RELIABLE`.
    pub const RELIABILITY_RELIABLE: u8 = 1;
    /// `RMW_QOS_POLICY_RELIABILITY_BEST_EFFORT`.
    pub const RELIABILITY_BEST_EFFORT: u8 = 2;
    /// `RMW_QOS_POLICY_DURABILITY_TRANSIENT_LOCAL`.
    pub const DURABILITY_TRANSIENT_LOCAL: u8 = 1;
    /// `RMW_QOS_POLICY_DURABILITY_VOLATILE`.
    pub const DURABILITY_VOLATILE: u8 = 2;
    /// `RMW_QOS_POLICY_LIVELINESS_AUTOMATIC`.
    pub const LIVELINESS_AUTOMATIC: u8 = 1;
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
        let words = "- history: keep_last\n  depth: 3\n  reliability: best_effort\n  durability: transient_local";
        assert_eq!(
            TopicQos::from_offered_qos_profiles_yaml(words),
            Some(TopicQos {
                reliability: Reliability::BestEffort,
                durability: Durability::TransientLocal,
                depth: 3,
            })
        );
        assert_eq!(TopicQos::from_offered_qos_profiles_yaml("- depth: x"), None);
    }

    #[test]
    fn latched_yaml_is_rosbag2_humbles() {
        // Written out by hand from rosbag2 Humble's YAML encoding of rclcpp::QoS
        // (rosbag2_transport/src/rosbag2_transport/qos.cpp, `encode`).
        let expected = "\
- history: 1
  depth: 1
  reliability: 1
  durability: 1
  deadline:
    sec: 9223372036
    nsec: 854775807
  lifespan:
    sec: 9223372036
    nsec: 854775807
  liveliness: 1
  liveliness_lease_duration:
    sec: 9223372036
    nsec: 854775807
  avoid_ros_namespace_conventions: false";
        assert_eq!(TopicQos::LATCHED.offered_qos_profiles_yaml(), expected);
    }

    #[test]
    fn best_effort_volatile_numbers() {
        let yaml = TopicQos {
            reliability: Reliability::BestEffort,
            durability: Durability::Volatile,
            depth: 5,
        }
        .offered_qos_profiles_yaml();
        assert!(yaml.contains("  depth: 5\n  reliability: 2\n  durability: 2\n"));
    }
}
