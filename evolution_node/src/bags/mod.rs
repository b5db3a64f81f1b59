//! The `bag` command line's work: look into a recording (`info`), re-run the
//! trial it holds and compare (`resim`), draw it (`render`), publish it onto DDS
//! with its timing and QoS (`play`), and record DDS topics into a bag (`record`).
//!
//! Every trial bag carries a [`TrialMetadata`](sim_node::trial::TrialMetadata)
//! record; post-evaluation bags are laid out as [`trial_bag_path`] says (see
//! `docs/BAGS.md`).

mod decode;
mod error;
mod info;
mod play;
mod record;
mod render;
mod resim;

pub use crate::postevaluation::{BAGS_DIR, RecordPolicy, trial_bag_path};
pub use decode::{AnyMessage, KNOWN_TYPES};
pub use error::BagToolError;
pub use info::{BagInfo, info};
pub use play::{PlayOptions, play};
pub use record::{RecordOptions, record};
pub use render::{RenderOptions, RenderOutput, render};
pub use resim::{Difference, ResimOptions, ResimOutcome, resim};

/// The DDS node of `bag play` and `bag record`, named `name`, on `domain` (default:
/// `ROS_DOMAIN_ID`), with its discovery spinner running on a current-thread runtime.
fn start_node(
    name: &str,
    domain: Option<u16>,
) -> Result<(tokio::runtime::Runtime, msgs::ros::RosNode), BagToolError> {
    use msgs::ros::{RosArgs, RosNode};
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .map_err(BagToolError::Runtime)?;
    let ros = RosArgs::default();
    let mut node = match domain {
        Some(d) => RosNode::on_domain(d, name, "/", &ros),
        None => RosNode::new(name, "/", &ros),
    }?;
    runtime.spawn(node.spinner()?);
    Ok((runtime, node))
}
