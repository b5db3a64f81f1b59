//! The topics of a trial, resolved in a namespace.

/// `name` (relative) in `namespace`, as a full topic name: `/clock` in the root
/// namespace, `/lab/clock` in `/lab`.
pub fn topic_name(namespace: &str, name: &str) -> String {
    match namespace {
        "/" | "" => format!("/{name}"),
        ns => format!("{ns}/{name}"),
    }
}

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
        let name = |n: &str| topic_name(namespace, n);
        TopicNames {
            clock: name("clock"),
            tf: name("tf"),
            objects: name("objects"),
            markers: name("arena/markers"),
            status: name("episode/status"),
            robots: (0..robots)
                .map(|i| {
                    let robot = crate::node::robot_name(i);
                    RobotTopicNames {
                        sensors: name(&format!("{robot}/sensors")),
                        scan: name(&format!("{robot}/scan")),
                        commands: name(&format!("{robot}/cmd_wheels")),
                    }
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
