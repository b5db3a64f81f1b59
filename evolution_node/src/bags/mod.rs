//! The `bag` command line's work: look into a recording (`info`), re-run the
//! trial it holds and compare (`resim`), draw it (`render`), publish it onto DDS
//! with its timing and QoS (`play`), and record DDS topics into a bag (`record`);
//! the last two with the feature `ros2`.
//!
//! Every trial bag carries a [`TrialMetadata`](simulation::trial::TrialMetadata)
//! record; post-evaluation bags are laid out as [`trial_bag_path`] says (see
//! `docs/BAGS.md`).

/// Calls the macro `$each` with every message type the stack records, as
/// `Variant(path::Type), …`: the one list that the decoder ([`AnyMessage`]), `bag play`'s
/// publishers and `bag record`'s subscriptions are generated from.
macro_rules! for_each_recorded_type {
    ($each:ident) => {
        $each! {
            Clock(msgs::rosgraph_msgs::Clock),
            FootBotSensors(msgs::foraging_msgs::FootBotSensors),
            WheelVelocities(msgs::foraging_msgs::WheelVelocities),
            LaserScan(msgs::sensor_msgs::LaserScan),
            TFMessage(msgs::tf2_msgs::TFMessage),
            PoseArray(msgs::geometry_msgs::PoseArray),
            MarkerArray(msgs::visualization_msgs::MarkerArray),
            EpisodeStatus(msgs::foraging_msgs::EpisodeStatus),
            GenerationStats(msgs::foraging_msgs::GenerationStats),
            Twist(msgs::geometry_msgs::Twist),
        }
    };
}

mod decode;
mod error;
mod info;
#[cfg(feature = "ros2")]
mod play;
#[cfg(feature = "ros2")]
mod record;
mod render;
mod resim;
#[cfg(feature = "ros2")]
mod subscriber_wait;

pub use crate::postevaluation::{BAGS_DIR, RecordPolicy, trial_bag_path};
pub use decode::{AnyMessage, KNOWN_TYPES};
pub use error::BagToolError;
pub use info::{BagInfo, info};
#[cfg(feature = "ros2")]
pub use play::{PlayOptions, play};
#[cfg(feature = "ros2")]
pub use record::{RecordOptions, record};
pub use render::{RenderOptions, RenderOutput, render};
pub use resim::{Difference, ResimOptions, ResimOutcome, resim};

/// The DDS node of `bag play` and `bag record`, named `name`, on `domain` (default:
/// `ROS_DOMAIN_ID`), with its discovery spinner running.
#[cfg(feature = "ros2")]
fn start_node(name: &str, domain: Option<u16>) -> Result<msgs::ros::RunningNode, BagToolError> {
    use msgs::ros::{RosArgs, RunningNode};
    Ok(RunningNode::start_on(
        domain,
        name,
        "/",
        &RosArgs::default(),
    )?)
}
