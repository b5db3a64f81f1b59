//! The simulator's publishers and subscriptions, and its recording of them.

use msgs::RosMessage;
use msgs::foraging_msgs::{EpisodeStatus, FootBotSensors, WheelVelocities};
use msgs::geometry_msgs::{PoseArray, Twist};
use msgs::ros::ros2_client::{Publisher, Subscription};
use msgs::ros::{RosError, RosNode};
use msgs::rosgraph_msgs::Clock;
use msgs::sensor_msgs::LaserScan;
use msgs::tf2_msgs::TFMessage;
use msgs::topics::{self, Topic};
use msgs::visualization_msgs::MarkerArray;
use serde::Serialize;

use super::error::SimNodeError;
use simulation::trial::{TopicNames, TrialMessage};

/// A publisher and the topic's resolved name (the name it is recorded under).
pub struct Outlet<T: Serialize> {
    publisher: Publisher<T>,
    name: String,
}

impl<T: RosMessage + Serialize + Clone + std::fmt::Debug> Outlet<T> {
    fn new(node: &mut RosNode, topic: &Topic<T>) -> Result<Self, RosError> {
        Ok(Outlet {
            publisher: topic.publisher(node)?,
            name: topic.resolve(node.node().namespace()),
        })
    }

    /// Publishes `msg` (unrecorded: the caller records).
    pub fn resend(&self, msg: T) -> Result<(), SimNodeError> {
        self.publisher
            .publish(msg)
            .map_err(|e| SimNodeError::Ros(RosError::write(self.name.as_str(), e)))
    }

    /// Whether some subscription has matched this publisher.
    pub fn is_matched(&self, node: &RosNode) -> bool {
        node.subscription_count(&self.publisher) > 0
    }
}

/// One robot's topics: what the simulator tells it and what it answers.
pub struct RobotTopics {
    /// `footbot_<i>/sensors`.
    pub sensors: Outlet<FootBotSensors>,
    /// `footbot_<i>/scan`.
    pub scan: Outlet<LaserScan>,
    /// `footbot_<i>/cmd_wheels`.
    pub commands: Subscription<WheelVelocities>,
    /// `footbot_<i>/cmd_vel` (free-run only): velocity commands of teleop
    /// tools or of a controller publishing Twist.
    pub velocity: Option<Subscription<Twist>>,
}

impl RobotTopics {
    /// Whether the robot's controller is there: subscribed to its sensors and
    /// publishing its commands, or (free-run) publishing on `cmd_vel`.
    pub fn is_connected(&self, node: &RosNode) -> bool {
        let wheels = self.sensors.is_matched(node) && node.publisher_count(&self.commands) > 0;
        let velocity = self
            .velocity
            .as_ref()
            .is_some_and(|v| node.publisher_count(v) > 0);
        wheels || velocity
    }
}

/// Every topic of the simulator.
pub struct SimTopics {
    /// `clock`.
    pub clock: Outlet<Clock>,
    /// `tf`.
    pub tf: Outlet<TFMessage>,
    /// `objects`.
    pub objects: Outlet<PoseArray>,
    /// `arena/markers` (latched).
    pub markers: Outlet<MarkerArray>,
    /// `episode/status`.
    pub status: Outlet<EpisodeStatus>,
    /// Robot `i`'s topics at index `i`.
    pub robots: Vec<RobotTopics>,
}

impl SimTopics {
    /// Creates the topics of `robots` foot-bots in the node's namespace (with
    /// `cmd_vel` subscriptions if `velocity_commands`).
    pub fn create(
        node: &mut RosNode,
        robots: usize,
        velocity_commands: bool,
    ) -> Result<SimTopics, SimNodeError> {
        let markers = Outlet::new(node, &topics::MARKERS)?;
        let mut robot_topics = Vec::with_capacity(robots);
        for i in 0..robots {
            robot_topics.push(RobotTopics {
                sensors: Outlet::new(node, &topics::SENSORS.of(i))?,
                scan: Outlet::new(node, &topics::SCAN.of(i))?,
                commands: topics::CMD_WHEELS.of(i).subscription(node)?,
                velocity: match velocity_commands {
                    true => Some(topics::CMD_VEL.of(i).subscription(node)?),
                    false => None,
                },
            });
        }
        Ok(SimTopics {
            clock: Outlet::new(node, &topics::CLOCK)?,
            tf: Outlet::new(node, &topics::TF)?,
            objects: Outlet::new(node, &topics::OBJECTS)?,
            markers,
            status: Outlet::new(node, &topics::EPISODE_STATUS)?,
            robots: robot_topics,
        })
    }

    /// The resolved names of every topic, as they are recorded.
    pub fn names(&self, node: &RosNode) -> TopicNames {
        TopicNames::new(node.node().namespace(), self.robots.len())
    }

    /// Publishes one message of the trial's stream on its topic (commands are
    /// received, not published: nothing to do for them).
    pub fn publish(&self, message: TrialMessage) -> Result<(), SimNodeError> {
        match message {
            TrialMessage::Markers(m) => self.markers.resend(m),
            TrialMessage::Clock(m) => self.clock.resend(m),
            TrialMessage::Tf(m) => self.tf.resend(m),
            TrialMessage::Objects(m) => self.objects.resend(m),
            TrialMessage::Status(m) => self.status.resend(m),
            TrialMessage::Sensors(i, m) => self.robot(i)?.sensors.resend(m),
            TrialMessage::Scan(i, m) => self.robot(i)?.scan.resend(m),
            TrialMessage::Command(..) => Ok(()),
        }
    }

    fn robot(&self, i: usize) -> Result<&RobotTopics, SimNodeError> {
        self.robots.get(i).ok_or(SimNodeError::NoSuchRobot {
            robot: i,
            robots: self.robots.len(),
        })
    }

    /// The robots whose controller has not appeared yet.
    pub fn unconnected(&self, node: &RosNode) -> Vec<usize> {
        (0..self.robots.len())
            .filter(|&i| !self.robots[i].is_connected(node))
            .collect()
    }
}
