//! `bag record`: subscribes to DDS topics and writes what arrives to a bag — what
//! a user runs beside real robots (or beside `sim_node`).

use std::path::PathBuf;
use std::time::Duration;

use msgs::bag::{BagOptions, BagWriter, TopicQos};
use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::EpisodeStatus;
use msgs::qos::Qos;
use msgs::ros::qos::profile;
use msgs::ros::ros2_client::Subscription;
use msgs::ros::{Ended, RosNode};
use msgs::topics::{self, TopicInfo};
use simulation::trial::TopicNames;
use tokio::time::Instant;

use bag_tools::BagToolError;
use bag_tools::{AnyMessage, KNOWN_TYPES};

use super::BagDdsError;

/// How long `--until-finished` waits for a publisher of the episode's status
/// before it says that it is waiting (and what stops it).
pub const UNTIL_FINISHED_NOTICE: Duration = Duration::from_secs(5);

/// What to record.
#[derive(Debug, Clone)]
pub struct RecordOptions {
    /// The bag to write.
    pub output: PathBuf,
    /// Topics to record; empty: every topic of a trial with `robots` robots.
    pub topics: Vec<String>,
    /// Robots whose topics "every topic" means.
    pub robots: usize,
    /// Stops after this long (else at Ctrl-C / SIGTERM, or see `until_finished`).
    pub duration: Option<Duration>,
    /// Stops once an `/episode/status` says the episode finished or aborted, or
    /// once every publisher of the status it had has left without saying so (a
    /// simulator stopped by a signal or killed): nothing more can come.
    pub until_finished: bool,
    /// DDS domain (default: `ROS_DOMAIN_ID`).
    pub domain: Option<u16>,
}

/// The type and QoS of one of the stack's topics that this tool can record,
/// known from its name.
fn recordable(topic: &str) -> Option<TopicInfo> {
    topics::find(topic).filter(|info| KNOWN_TYPES.contains(&info.type_name))
}

/// How many samples of a topic `bag record` keeps unread: more than a
/// publisher's history, so a busy moment loses nothing.
const RECORDER_DEPTH: u32 = 1000;

macro_rules! subscriptions {
    ($($variant:ident($ty:ty)),* $(,)?) => {
        enum AnySubscription {
            $($variant(Subscription<$ty>),)*
        }

        impl AnySubscription {
            fn new(node: &mut RosNode, topic: &str, type_name: &str, qos: Qos) -> Result<AnySubscription, BagDdsError> {
                use msgs::RosMessage;
                let profile = profile(Qos {
                    policies: TopicQos { depth: RECORDER_DEPTH, ..qos.policies },
                    ..qos
                });
                $(
                    if type_name == <$ty>::TYPE_NAME {
                        return Ok(AnySubscription::$variant(node.subscription::<$ty>(topic, &profile)?));
                    }
                )*
                Err(BagToolError::Usage(format!("{topic}: type {type_name} unknown")).into())
            }

            fn publisher_count(&self, node: &RosNode) -> usize {
                match self {
                    $(AnySubscription::$variant(s) => node.publisher_count(s),)*
                }
            }

            fn take(&self, topic: &str) -> Result<Option<AnyMessage>, msgs::ros::RosError> {
                match self {
                    $(AnySubscription::$variant(s) => s
                        .take()
                        .map(|m| m.map(|(m, _)| AnyMessage::$variant(m)))
                        .map_err(|e| msgs::ros::RosError::read(topic, e)),)*
                }
            }
        }

        fn write_any(bag: &mut BagWriter, topic: &str, time: u64, message: &AnyMessage) -> Result<(), msgs::bag::BagError> {
            match message {
                $(AnyMessage::$variant(m) => bag.write(topic, time, m),)*
            }
        }
    };
}

bag_tools::for_each_recorded_type!(subscriptions);

/// The message's own time: its header stamp, `/clock`'s time, the first
/// transform's stamp; `None` for a message without one (the markers).
fn stamp_of(message: &AnyMessage) -> Option<Time> {
    Some(match message {
        AnyMessage::Clock(m) => m.clock,
        AnyMessage::FootBotSensors(m) => m.header.stamp,
        AnyMessage::WheelVelocities(m) => m.header.stamp,
        AnyMessage::LaserScan(m) => m.header.stamp,
        AnyMessage::TFMessage(m) => m.transforms.first()?.header.stamp,
        AnyMessage::PoseArray(m) => m.header.stamp,
        AnyMessage::EpisodeStatus(m) => m.header.stamp,
        AnyMessage::GenerationStats(m) => m.header.stamp,
        AnyMessage::MarkerArray(_) | AnyMessage::Twist(_) => return None,
    })
}

/// Records until stopped; returns the number of messages written.
///
/// Log time is each message's own stamp (simulated time when the publisher runs
/// on it), or the last stamp seen for a message without one, so a recording of
/// `bag play` or of `sim_node` has the original's log times.
pub fn record(options: &RecordOptions) -> Result<u64, BagDdsError> {
    let topics: Vec<String> = if options.topics.is_empty() {
        let names = TopicNames::new("/", options.robots);
        let mut all = vec![
            names.markers,
            names.clock,
            names.tf,
            names.objects,
            names.status,
        ];
        for robot in names.robots {
            all.extend([robot.sensors, robot.scan, robot.commands]);
        }
        all
    } else {
        options.topics.clone()
    };
    let status_topic = topics::EPISODE_STATUS.resolve("/");
    if options.until_finished && !topics.contains(&status_topic) {
        return Err(BagToolError::Usage(format!(
            "--until-finished stops at the episode's end, which {status_topic} says: record it too"
        ))
        .into());
    }
    let mut running = super::start_node("bag_record", options.domain)?;
    let write_error = |source| BagToolError::Write {
        path: options.output.clone(),
        source,
    };
    let mut bag = BagWriter::create(&options.output, BagOptions::default()).map_err(write_error)?;
    let mut subscriptions = Vec::with_capacity(topics.len());
    for topic in &topics {
        let info = recordable(topic).ok_or_else(|| {
            let names: Vec<String> = topics::all()
                .into_iter()
                .filter(|info| KNOWN_TYPES.contains(&info.type_name))
                .map(|info| info.name)
                .collect();
            BagToolError::Usage(format!(
                "{topic}: not one of the stack's recorded topics ({}; a robot's as footbot_<i>/…)",
                names.join(", ")
            ))
        })?;
        declare(&mut bag, topic, info.type_name, info.qos.policies).map_err(write_error)?;
        subscriptions.push((
            topic.clone(),
            AnySubscription::new(running.node_mut(), topic, info.type_name, info.qos)?,
        ));
    }
    let mut written = 0u64;
    let status = subscriptions
        .iter()
        .position(|(topic, _)| *topic == status_topic);
    let ended = running.until_shutdown(async |node| {
        let started = Instant::now();
        let deadline = options.duration.map(|d| started + d);
        let mut waiting_said = false;
        let mut undecodable = 0u64;
        let mut last_time = 0u64;
        let mut finished = false;
        let mut status_publishers = StatusPublishers::default();
        let mut status_received = false;
        loop {
            // Counted before the samples are taken, so that a publisher seen gone
            // has nothing left unread.
            let publishers = status.map(|i| subscriptions[i].1.publisher_count(node));
            let mut idle = true;
            for (topic, subscription) in &subscriptions {
                loop {
                    let message = match subscription.take(topic) {
                        Ok(Some(message)) => message,
                        Ok(None) => break,
                        // A peer's malformed sample: not recorded (there is no
                        // message to write), counted, and the reader goes on.
                        Err(error) if error.is_undecodable() => {
                            undecodable += 1;
                            eprintln!(
                                "bag record: ignored ({undecodable} so far): {}",
                                msgs::ros::error_chain(&error)
                            );
                            continue;
                        }
                        Err(error) => return Err(BagDdsError::from(error)),
                    };
                    idle = false;
                    if let Some(stamp) = stamp_of(&message) {
                        last_time = u64::try_from(stamp.as_nanos()).unwrap_or(0);
                    }
                    if let AnyMessage::EpisodeStatus(s) = &message {
                        finished |= s.state != EpisodeStatus::STATE_RUNNING;
                        status_received = true;
                    }
                    write_any(&mut bag, topic, last_time, &message).map_err(write_error)?;
                    written += 1;
                }
            }
            let left =
                publishers.is_some_and(|count| status_publishers.all_left(count, status_received));
            if options.until_finished
                && !waiting_said
                && publishers == Some(0)
                && !status_received
                && started.elapsed() >= UNTIL_FINISHED_NOTICE
            {
                waiting_said = true;
                eprintln!(
                    "bag record: no publisher of {status_topic} after {} s: --until-finished waits \
                     for an episode to start and end (Ctrl-C or SIGTERM stops and keeps what \
                     was recorded; --duration sets a limit)",
                    UNTIL_FINISHED_NOTICE.as_secs()
                );
            }
            if options.until_finished && left && !finished {
                eprintln!(
                    "bag record: every publisher of {status_topic} left before the episode's \
                     end was received; stopping (the recording ends at {:.3} s)",
                    last_time as f64 * 1e-9
                );
            }
            if (options.until_finished && (finished || left))
                || deadline.is_some_and(|d| Instant::now() >= d)
            {
                return Ok::<u64, BagDdsError>(written);
            }
            if idle {
                tokio::time::sleep(Duration::from_millis(2)).await;
            }
        }
    });
    drop(subscriptions);
    drop(running);
    let written = match ended? {
        Ended::Done(recorded) => recorded?,
        // Stopped by SIGINT / SIGTERM: what was written is the recording.
        Ended::Signalled(_) => written,
    };
    bag.finish().map_err(write_error)?;
    Ok(written)
}

/// Whether the publishers of the episode's status have all left: a status was
/// received while there was at least one, and now there are none. (A stranger
/// that published only undecodable statuses and left does not count.)
#[derive(Debug, Default)]
struct StatusPublishers {
    seen: bool,
}

impl StatusPublishers {
    /// Takes the current count of publishers and whether a status has been
    /// received; true once the count is 0 after a status came while it was
    /// positive.
    fn all_left(&mut self, count: usize, status_received: bool) -> bool {
        self.seen |= count > 0 && status_received;
        self.seen && count == 0
    }
}

fn declare(
    bag: &mut BagWriter,
    topic: &str,
    type_name: &str,
    qos: TopicQos,
) -> Result<(), msgs::bag::BagError> {
    use msgs::RosMessage;
    macro_rules! by_type {
        ($($ty:ty),*) => {
            $(if type_name == <$ty>::TYPE_NAME { return bag.declare_topic::<$ty>(topic, qos).map(drop); })*
        };
    }
    by_type!(
        msgs::rosgraph_msgs::Clock,
        msgs::foraging_msgs::FootBotSensors,
        msgs::foraging_msgs::WheelVelocities,
        msgs::sensor_msgs::LaserScan,
        msgs::tf2_msgs::TFMessage,
        msgs::geometry_msgs::PoseArray,
        msgs::visualization_msgs::MarkerArray,
        EpisodeStatus,
        msgs::foraging_msgs::GenerationStats,
        msgs::geometry_msgs::Twist
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_status_publishers_have_left_only_after_one_was_there() {
        let mut publishers = StatusPublishers::default();
        // A recorder started before the simulator: not yet anyone to wait for.
        assert!(!publishers.all_left(0, false));
        // A publisher that sent nothing readable, and left.
        assert!(!publishers.all_left(1, false));
        assert!(!publishers.all_left(0, false));
        // The simulator: its statuses come, then it leaves.
        assert!(!publishers.all_left(1, true));
        assert!(!publishers.all_left(2, true));
        assert!(!publishers.all_left(1, true));
        assert!(publishers.all_left(0, true));
    }

    #[test]
    fn recordable_topics_are_the_registrys_of_known_types() {
        let qos = |topic: &str| recordable(topic).map(|info| info.qos.policies);
        assert_eq!(qos("/arena/markers"), Some(TopicQos::LATCHED));
        assert_eq!(
            qos("/footbot_3/sensors"),
            Some(topics::SENSORS.own().qos().policies)
        );
        assert_eq!(qos("/evolution/generation"), Some(TopicQos::RELIABLE));
        // A teleop's or a driver's commands (rclpy's Twist, tests/tests/rclpy_peers.rs).
        assert_eq!(
            qos("/footbot_0/cmd_vel"),
            Some(topics::CMD_VEL.own().qos().policies)
        );
        // Registered, but of types this tool does not decode.
        assert_eq!(qos("/evolution/batches"), None);
        // Not the stack's.
        assert_eq!(qos("/markers"), None);
    }
}
