//! MCAP recordings of the `ros2` profile: schemas `ros2msg`, messages `cdr`,
//! channel metadata `offered_qos_profiles` and `topic_type_hash`, chunked, with a summary and statistics.
//!
//! Such a file opens in Foxglove, in `ros2 bag play`/`ros2 bag info` (with
//! `foraging_msgs` built for our custom types), and in Python's
//! `mcap-ros2-support` and `rosbags`. Log time is whatever the caller passes
//! (simulation time in this project); the writer reads no clock, so the same
//! messages give the same bytes.
//!
//! Every bag names the software that wrote it, twice: the MCAP header's `library`
//! field is `foraging <version>; mcap-rust/<version>`, and the first record after
//! the header is the metadata record [`SOFTWARE_METADATA`] with the entries
//! `name` (`foraging`), `version` ([`crate::SOFTWARE_VERSION`]) and `commit`
//! ([`crate::version::GIT_COMMIT`]). Both depend on the commit only.

mod bounded;
mod error;
mod qos;
mod reader;
mod scan;
mod writer;

pub use crate::qos::{Durability, Reliability, TopicQos};
pub use error::BagError;
pub use reader::{BagMessage, BagMetadata, BagReader, BagStatistics, TopicInfo};
pub use scan::BagScan;
pub use writer::{BagCompression, BagOptions, BagWriter, ChannelHandle};

use std::collections::BTreeMap;

/// The entries of the [`SOFTWARE_METADATA`] record every bag of this build holds.
pub fn software_metadata() -> BTreeMap<String, String> {
    BTreeMap::from([
        ("name".to_owned(), crate::version::SOFTWARE_NAME.to_owned()),
        ("version".to_owned(), crate::SOFTWARE_VERSION.to_owned()),
        ("commit".to_owned(), crate::version::GIT_COMMIT.to_owned()),
    ])
}

/// MCAP profile of ROS 2 bags.
pub const PROFILE: &str = "ros2";
/// MCAP schema encoding of ROS 2 `.msg` definitions.
pub const SCHEMA_ENCODING: &str = "ros2msg";
/// MCAP message encoding of ROS 2 serialized messages.
pub const MESSAGE_ENCODING: &str = "cdr";
/// Name of the metadata record saying which software wrote the bag.
pub const SOFTWARE_METADATA: &str = "software";
/// Channel metadata key under which rosbag2 stores the publishers' QoS (YAML).
pub const QOS_METADATA_KEY: &str = "offered_qos_profiles";
/// Channel metadata key under which rosbag2 (Jazzy) stores the topic type's
/// RIHS01 hash (see [`crate::type_hash`]).
pub const TYPE_HASH_METADATA_KEY: &str = "topic_type_hash";
