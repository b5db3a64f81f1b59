//! The topics of a trial, resolved in a namespace.

use msgs::topics;

/// One robot's topics.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RobotTopicNames {
    /// `footbot_<i>/sensors`.
    pub sensors: String,
    /// `footbot_<i>/scan`.
    pub scan: String,
    /// `footbot_<i>/cmd_wheels`.
    pub commands: String,
}

/// Every topic of a trial with its robots.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicNames {
    /// `clock`.
    pub clock: String,
    /// `tf`.
    pub tf: String,
    /// `objects`.
    pub objects: String,
    /// `arena/markers`.
    pub markers: String,
    /// `episode/status`.
    pub status: String,
    /// Robot `i`'s at index `i`.
    pub robots: Vec<RobotTopicNames>,
}

impl TopicNames {
    /// The topics of `robots` foot-bots in `namespace`.
    pub fn new(namespace: &str, robots: usize) -> TopicNames {
        TopicNames {
            clock: topics::CLOCK.resolve(namespace),
            tf: topics::TF.resolve(namespace),
            objects: topics::OBJECTS.resolve(namespace),
            markers: topics::MARKERS.resolve(namespace),
            status: topics::EPISODE_STATUS.resolve(namespace),
            robots: (0..robots)
                .map(|i| RobotTopicNames {
                    sensors: topics::SENSORS.of(i).resolve(namespace),
                    scan: topics::SCAN.of(i).resolve(namespace),
                    commands: topics::CMD_WHEELS.of(i).resolve(namespace),
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_resolve_in_the_root_and_in_a_namespace() {
        let root = TopicNames::new("/", 2);
        assert_eq!(root.clock, "/clock");
        assert_eq!(root.robots[1].commands, "/footbot_1/cmd_wheels");
        assert_eq!(TopicNames::new("/lab", 1).markers, "/lab/arena/markers");
    }
}
