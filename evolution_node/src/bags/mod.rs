//! `bag play` and `bag record`: a bag's messages published onto DDS with their
//! recorded timing and QoS, and DDS topics recorded into a bag. Looking into a bag,
//! re-simulating and drawing it need no DDS: [`bag_tools`].

mod play;
mod record;
mod subscriber_wait;

use bag_tools::BagToolError;
use msgs::ros::{RosArgs, RosError, RunningNode};
use thiserror::Error;

pub use play::{PlayOptions, play};
pub use record::{RecordOptions, record};

/// Why `bag play` or `bag record` failed.
#[derive(Debug, Error)]
pub enum BagDdsError {
    /// The bag, or the options.
    #[error(transparent)]
    Bag(#[from] BagToolError),
    /// The node could not be started (its runtime, its signal handlers, DDS), or DDS
    /// failed.
    #[error(transparent)]
    Dds(#[from] RosError),
}

/// The DDS node of `bag play` and `bag record`, named `name`, on `domain` (default:
/// `ROS_DOMAIN_ID`), with its discovery spinner running.
fn start_node(name: &str, domain: Option<u16>) -> Result<RunningNode, BagDdsError> {
    Ok(RunningNode::start_on(
        domain,
        name,
        "/",
        &RosArgs::default(),
    )?)
}
