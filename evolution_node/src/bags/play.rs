//! `bag play`: publishes a bag's messages onto DDS with their recorded timing and
//! QoS, `/clock` included, so that a subscriber on simulated time sees the trial
//! as it happened.

use std::path::{Path, PathBuf};
use std::time::Duration;

use msgs::bag::TopicQos;
use msgs::qos::Qos;
use msgs::ros::qos::profile;
use msgs::ros::ros2_client::{Publisher, QosProfile};
use msgs::ros::{Ended, RosNode};
use tokio::time::Instant;

use bag_tools::AnyMessage;
use bag_tools::BagToolError;

use super::BagDdsError;
use super::subscriber_wait::{SETTLE, SubscriberWait, WaitEnd};
use bag_tools::{open, scan_intact};

/// How to play.
#[derive(Debug, Clone)]
pub struct PlayOptions {
    /// The bag.
    pub bag: PathBuf,
    /// Speed: 2.0 plays twice as fast as recorded.
    pub rate: f64,
    /// Plays again from the start at the end, until interrupted.
    pub repeat: bool,
    /// Only these topics (all if empty).
    pub topics: Vec<String>,
    /// Before the first message, waits (at most this long) until every played
    /// topic has a subscriber, or until some have and no other was matched for
    /// a second (a subscriber that reads only some topics).
    pub wait_for_subscribers: Duration,
    /// DDS domain (default: `ROS_DOMAIN_ID`).
    pub domain: Option<u16>,
}

macro_rules! publishers {
    ($($variant:ident($ty:ty)),* $(,)?) => {
        /// A publisher of one recorded type.
        enum AnyPublisher {
            $($variant(Publisher<$ty>),)*
        }

        impl AnyPublisher {
            fn new(node: &mut RosNode, topic: &str, message: &AnyMessage, qos: &QosProfile) -> Result<AnyPublisher, BagDdsError> {
                Ok(match message {
                    $(AnyMessage::$variant(_) => AnyPublisher::$variant(node.publisher::<$ty>(topic, qos)?),)*
                })
            }

            fn publish(&self, topic: &str, message: AnyMessage) -> Result<(), BagDdsError> {
                match (self, message) {
                    $((AnyPublisher::$variant(p), AnyMessage::$variant(m)) => p
                        .publish(m)
                        .map_err(|e| msgs::ros::RosError::write(topic, e).into()),)*
                    _ => Err(BagToolError::TopicChangedType { topic: topic.to_owned() }.into()),
                }
            }

            fn matched(&self, node: &RosNode) -> bool {
                match self {
                    $(AnyPublisher::$variant(p) => node.subscription_count(p) > 0,)*
                }
            }
        }
    };
}

bag_tools::for_each_recorded_type!(publishers);

/// How long a played reliable publisher waits for room in its send window.
const PLAY_MAX_BLOCKING: Duration = Duration::from_secs(1);

/// The DDS profile a recorded QoS is played with.
fn played_qos(recorded: TopicQos) -> QosProfile {
    profile(Qos {
        policies: TopicQos {
            depth: recorded.depth.max(1),
            ..recorded
        },
        max_blocking: PLAY_MAX_BLOCKING,
    })
}

/// Plays the bag; returns the number of messages published.
pub fn play(options: &PlayOptions) -> Result<u64, BagDdsError> {
    msgs::seconds::factor("--rate", options.rate)
        .map_err(|error| BagToolError::Usage(error.to_string()))?;
    let path: &Path = &options.bag;
    let reader = open(path)?;
    let not_a_bag = |source| BagToolError::NotABag {
        path: path.to_owned(),
        source,
    };
    scan_intact(path, &reader)?;
    let (recorded, _) = reader.recover_messages().map_err(not_a_bag)?;
    let mut messages: Vec<(String, u64, AnyMessage)> = Vec::with_capacity(recorded.len());
    let mut qos_of = std::collections::BTreeMap::new();
    for message in &recorded {
        let topic = message.topic();
        if !options.topics.is_empty() && !options.topics.iter().any(|t| t == topic) {
            continue;
        }
        qos_of
            .entry(topic.to_owned())
            .or_insert_with(|| message.offered_qos());
        let decoded = AnyMessage::decode(message.schema_name(), message.cdr())?;
        messages.push((topic.to_owned(), message.log_time(), decoded));
    }
    for wanted in &options.topics {
        if !qos_of.contains_key(wanted) {
            return Err(
                BagToolError::Usage(format!("{} has no topic {wanted}", path.display())).into(),
            );
        }
    }
    let mut running = super::start_node("bag_play", options.domain)?;
    let mut publishers = std::collections::BTreeMap::new();
    for (topic, _, message) in &messages {
        if !publishers.contains_key(topic) {
            let qos = qos_of
                .get(topic)
                .copied()
                .flatten()
                .unwrap_or(TopicQos::RELIABLE);
            publishers.insert(
                topic.clone(),
                AnyPublisher::new(running.node_mut(), topic, message, &played_qos(qos))?,
            );
        }
    }
    let ended =
        running.until_shutdown(async |node| run(node, &publishers, &messages, options).await);
    drop(publishers);
    drop(running);
    match ended? {
        Ended::Done(played) => played,
        Ended::Signalled(_) => Ok(0),
    }
}

/// Waits as [`SubscriberWait`] says, then names the played topics that no
/// subscriber reads.
async fn wait_for_subscribers(
    node: &RosNode,
    publishers: &std::collections::BTreeMap<String, AnyPublisher>,
    limit: Duration,
) {
    let mut wait = SubscriberWait::new(Instant::now(), limit);
    let end = loop {
        let matched = publishers.values().filter(|p| p.matched(node)).count();
        if let Some(end) = wait.poll(Instant::now(), matched, publishers.len()) {
            break end;
        }
        tokio::time::sleep(Duration::from_millis(20)).await;
    };
    let unread: Vec<&str> = publishers
        .iter()
        .filter(|(_, p)| !p.matched(node))
        .map(|(topic, _)| topic.as_str())
        .collect();
    if !unread.is_empty() {
        let why = match end {
            WaitEnd::Settled => format!(
                "{} s after the last topic matched, no other was",
                SETTLE.as_secs_f64()
            ),
            _ => format!("after the {} s limit", limit.as_secs_f64()),
        };
        eprintln!(
            "bag play: {why}; playing {} of {} topics to subscribers (no subscriber on {})",
            publishers.len() - unread.len(),
            publishers.len(),
            unread.join(", ")
        );
    }
}

async fn run(
    node: &RosNode,
    publishers: &std::collections::BTreeMap<String, AnyPublisher>,
    messages: &[(String, u64, AnyMessage)],
    options: &PlayOptions,
) -> Result<u64, BagDdsError> {
    if !options.wait_for_subscribers.is_zero() {
        wait_for_subscribers(node, publishers, options.wait_for_subscribers).await;
    }
    let mut published = 0;
    loop {
        let Some(first) = messages.first().map(|m| m.1) else {
            return Ok(0);
        };
        let start = Instant::now();
        for (topic, time, message) in messages {
            let offset = Duration::from_secs_f64((time - first) as f64 * 1e-9 / options.rate);
            tokio::time::sleep_until(start + offset).await;
            publishers[topic].publish(topic, message.clone())?;
            published += 1;
        }
        if !options.repeat {
            msgs::ros::let_last_samples_arrive().await;
            return Ok(published);
        }
    }
}
