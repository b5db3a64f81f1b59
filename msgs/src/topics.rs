//! The stack's topics, each defined once: its name, its message type and its
//! [`Qos`]. Nodes create their publishers and subscriptions from these
//! (`msgs::ros`, feature `ros2`), bags declare their channels with them (so a
//! bag records the QoS offered live), and tools look topics up by name
//! ([`find`]).
//!
//! Names are ROS names: relative ones resolve in a namespace (the simulator's,
//! `/` by default), absolute ones (`/evolution/...`) do not. A robot's topics
//! ([`RobotTopic`]) live in its own namespace `/footbot_<i>` (see
//! [`robot_name`]): the controller there names them `sensors`, `cmd_wheels`;
//! the simulator `footbot_<i>/sensors`, `footbot_<i>/cmd_wheels`.

use std::borrow::Cow;
use std::marker::PhantomData;

use crate::RosMessage;
use crate::foraging_msgs::{
    EpisodeStatus, EvaluationBatch, EvaluationResults, FootBotSensors, GenerationStats,
    WheelVelocities, WorkerStatus,
};
use crate::geometry_msgs::{PoseArray, Twist};
pub use crate::qos::Qos;
use crate::rosgraph_msgs::Clock;
use crate::sensor_msgs::LaserScan;
use crate::tf2_msgs::TFMessage;
use crate::visualization_msgs::MarkerArray;

/// A topic carrying messages of type `T`, with the QoS its publishers offer.
#[derive(Debug, PartialEq, Eq)]
pub struct Topic<T> {
    name: Cow<'static, str>,
    qos: Qos,
    message: PhantomData<fn() -> T>,
}

impl<T> Clone for Topic<T> {
    fn clone(&self) -> Self {
        Topic {
            name: self.name.clone(),
            qos: self.qos,
            message: PhantomData,
        }
    }
}

impl<T: RosMessage> Topic<T> {
    const fn new(name: &'static str, qos: Qos) -> Self {
        Topic {
            name: Cow::Borrowed(name),
            qos,
            message: PhantomData,
        }
    }

    /// The topic's name as nodes give it (relative or absolute).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The QoS its publishers offer.
    pub const fn qos(&self) -> Qos {
        self.qos
    }

    /// The full name of the topic seen from `namespace` (an absolute name stays
    /// itself): `/clock` in `/`, `/lab/clock` in `/lab`.
    pub fn resolve(&self, namespace: &str) -> String {
        resolve(namespace, &self.name)
    }

    /// What is known of the topic without its type.
    pub fn info(&self) -> TopicInfo {
        TopicInfo {
            name: self.name.to_string(),
            type_name: T::TYPE_NAME,
            qos: self.qos,
        }
    }
}

/// One of every robot's topics, named relative to the robot's namespace.
#[derive(Debug, PartialEq, Eq)]
pub struct RobotTopic<T>(Topic<T>);

impl<T: RosMessage> RobotTopic<T> {
    const fn new(name: &'static str, qos: Qos) -> Self {
        RobotTopic(Topic::new(name, qos))
    }

    /// The topic as the robot's own node names it, in its namespace
    /// `/footbot_<i>` (`sensors`).
    pub fn own(&self) -> Topic<T> {
        self.0.clone()
    }

    /// Robot `robot`'s topic, named relative to the simulator's namespace
    /// (`footbot_<i>/sensors`).
    pub fn of(&self, robot: usize) -> Topic<T> {
        Topic {
            name: Cow::Owned(format!("{}/{}", robot_name(robot), self.0.name)),
            ..self.0.clone()
        }
    }
}

/// The name of robot `i` (`footbot_<i>`): its controller's namespace, the
/// prefix of its topics and of its frames.
pub fn robot_name(robot: usize) -> String {
    format!("footbot_{robot}")
}

/// `name` seen from `namespace`, as a full topic name (an absolute `name`
/// stays itself).
fn resolve(namespace: &str, name: &str) -> String {
    match (name.starts_with('/'), namespace) {
        (true, _) => name.to_owned(),
        (false, "/" | "") => format!("/{name}"),
        (false, ns) => format!("{ns}/{name}"),
    }
}

/// A topic without its type: for tools that take topic names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TopicInfo {
    /// The name as [`Topic::name`] gives it (a robot topic's relative to the
    /// robot's namespace).
    pub name: String,
    /// ROS type name of its messages (`foraging_msgs/msg/FootBotSensors`).
    pub type_name: &'static str,
    /// The QoS its publishers offer.
    pub qos: Qos,
}

/// `clock`: simulation time, one message a control tick.
pub const CLOCK: Topic<Clock> = Topic::new("clock", Qos::TELEMETRY);
/// `tf`: every robot's pose in the arena, each tick.
pub const TF: Topic<TFMessage> = Topic::new("tf", Qos::TELEMETRY);
/// `objects`: the objects' poses, each tick.
pub const OBJECTS: Topic<PoseArray> = Topic::new("objects", Qos::TELEMETRY);
/// `arena/markers`: the arena's areas as RViz markers, latched.
pub const MARKERS: Topic<MarkerArray> = Topic::new("arena/markers", Qos::LATCHED);
/// `episode/status`: the episode's progress, each tick.
pub const EPISODE_STATUS: Topic<EpisodeStatus> = Topic::new("episode/status", Qos::TELEMETRY);

/// `footbot_<i>/sensors`: a robot's readings, what its controller answers.
pub const SENSORS: RobotTopic<FootBotSensors> = RobotTopic::new("sensors", Qos::CONTROL);
/// `footbot_<i>/scan`: a robot's LiDAR as a laser scan.
pub const SCAN: RobotTopic<LaserScan> = RobotTopic::new("scan", Qos::TELEMETRY);
/// `footbot_<i>/cmd_wheels`: a controller's wheel velocities, answering a reading.
pub const CMD_WHEELS: RobotTopic<WheelVelocities> = RobotTopic::new("cmd_wheels", Qos::CONTROL);
/// `footbot_<i>/cmd_vel`: velocity commands (what robot drivers and teleop
/// tools take).
pub const CMD_VEL: RobotTopic<Twist> = RobotTopic::new("cmd_vel", Qos::CONTROL);

/// `/evolution/generation`: one message per generation of a run, in the run's
/// log (recorded only, never published live).
pub const GENERATION: Topic<GenerationStats> = Topic::new("/evolution/generation", Qos::RECORDED);
/// `/evolution/workers`: the workers' heartbeats.
pub const WORKERS: Topic<WorkerStatus> = Topic::new("/evolution/workers", Qos::HEARTBEAT);
/// `/evolution/batches`: batches of episodes, each naming the worker it is for.
pub const BATCHES: Topic<EvaluationBatch> = Topic::new("/evolution/batches", Qos::WORK);
/// `/evolution/results`: the fitness a worker measured for a batch.
pub const RESULTS: Topic<EvaluationResults> = Topic::new("/evolution/results", Qos::WORK);

/// Every topic of the stack (robot topics by their own names).
pub fn all() -> Vec<TopicInfo> {
    vec![
        CLOCK.info(),
        TF.info(),
        OBJECTS.info(),
        MARKERS.info(),
        EPISODE_STATUS.info(),
        SENSORS.0.info(),
        SCAN.0.info(),
        CMD_WHEELS.0.info(),
        CMD_VEL.0.info(),
        GENERATION.info(),
        WORKERS.info(),
        BATCHES.info(),
        RESULTS.info(),
    ]
}

/// The stack's topic that the full name `topic` is, in whatever namespace (a
/// robot topic in whatever robot's): the topic whose name `topic` ends with.
pub fn find(topic: &str) -> Option<TopicInfo> {
    all().into_iter().find(|info| {
        let name = info.name.trim_start_matches('/');
        topic
            .strip_suffix(name)
            .is_some_and(|rest| rest.ends_with('/'))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_resolve_in_the_root_and_in_a_namespace() {
        assert_eq!(CLOCK.resolve("/"), "/clock");
        assert_eq!(CLOCK.resolve(""), "/clock");
        assert_eq!(MARKERS.resolve("/lab"), "/lab/arena/markers");
        assert_eq!(CMD_WHEELS.of(1).resolve("/"), "/footbot_1/cmd_wheels");
        assert_eq!(SENSORS.own().resolve("/footbot_3"), "/footbot_3/sensors");
        assert_eq!(WORKERS.resolve("/lab"), "/evolution/workers");
    }

    #[test]
    fn topics_are_found_by_their_full_names() {
        let found = |name: &str| find(name).map(|info| info.type_name);
        assert_eq!(found("/clock"), Some(Clock::TYPE_NAME));
        assert_eq!(found("/lab/arena/markers"), Some(MarkerArray::TYPE_NAME));
        assert_eq!(found("/footbot_7/scan"), Some(LaserScan::TYPE_NAME));
        assert_eq!(
            found("/evolution/generation"),
            Some(GenerationStats::TYPE_NAME)
        );
        assert_eq!(found("/markers"), None);
        assert_eq!(found("/myclock"), None);
        assert_eq!(found("/footbot_0/lidar"), None);
    }

    #[test]
    fn every_name_is_one_topic() {
        let names: Vec<String> = all().into_iter().map(|info| info.name).collect();
        for name in &names {
            assert_eq!(names.iter().filter(|n| *n == name).count(), 1, "{name}");
        }
    }

    #[test]
    fn recorded_qos_is_the_live_qos() {
        // What trial bags have always recorded: sensors and commands keep 16,
        // telemetry 1, the markers latched; the run log rclcpp's default.
        assert_eq!(SENSORS.of(0).qos().policies.depth, 16);
        assert_eq!(CMD_WHEELS.of(0).qos().policies.depth, 16);
        assert_eq!(CLOCK.qos().policies.depth, 1);
        assert_eq!(SCAN.of(0).qos().policies.depth, 1);
        assert_eq!(MARKERS.qos().policies, crate::qos::TopicQos::LATCHED);
        assert_eq!(GENERATION.qos().policies, crate::qos::TopicQos::RELIABLE);
    }
}
