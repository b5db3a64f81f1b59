//! A trial as ROS 2 messages: the one message stream that the simulator node
//! publishes over DDS (and records with `--bag`) and that an in-process trial
//! records, so that both bags hold the same messages at the same log times.
//!
//! - [`TrialMessage`] and [`TrialSink`]: one message of the stream, and where it goes;
//! - [`messages`]: the episode's state as ROS 2 messages, one conversion per topic;
//! - [`stream`]: the messages of a trial's start, of each tick's state, of the
//!   commands acted on and of its end, in the order the node sends them;
//! - [`TopicNames`]: the topics they go on, in a namespace;
//! - [`TrialRecorder`]: an MCAP bag of the stream, chunk-flushed every few seconds of
//!   simulated time so that a killed writer loses at most the last ones;
//! - [`TrialMetadata`]: what a bag carries to re-run its trial;
//! - [`record_trial`]: an in-process trial, recorded.

mod message;
pub mod messages;
mod metadata;
mod names;
mod record;
mod recorder;
pub mod stream;

pub use message::{TrialMessage, TrialSink};
pub use metadata::{
    ENGINE, MetadataError, SCENE_LABEL, TRIAL_METADATA, TrialMetadata, software_version,
};
pub use names::{RobotTopicNames, TopicNames};
pub(crate) use record::record_episode;
pub use record::{TrialError, record_trial};
pub use recorder::{FLUSH_EVERY_TICKS, TRIAL_BAG_OPTIONS, TrialRecorder};
