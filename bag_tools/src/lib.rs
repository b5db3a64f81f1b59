//! The `bag` command line's work without DDS: look into a recording (`info`), re-run
//! the trial it holds and compare (`resim`), draw it (`render`). Publishing a bag
//! onto DDS (`play`) and recording DDS topics into one (`record`) are
//! `evolution_node`'s, on top of this crate's decoder.
//!
//! Every trial bag carries a [`TrialMetadata`](simulation::trial::TrialMetadata)
//! record; post-evaluation bags are laid out as [`trial_bag_path`] says (see
//! `docs/BAGS.md`).

/// Calls the macro `$each` with every message type the stack records, as
/// `Variant(path::Type), …`: the one list that the decoder ([`AnyMessage`]), `bag play`'s
/// publishers and `bag record`'s subscriptions are generated from.
#[macro_export]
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
mod render;
mod resim;

pub use decode::{AnyMessage, KNOWN_TYPES};
pub use error::BagToolError;
pub use info::{BagInfo, info, open, scan_intact};
pub use postevaluation::{BAGS_DIR, RecordPolicy, trial_bag_path};
pub use render::{RenderOptions, RenderOutput, render};
pub use resim::{Difference, ResimOptions, ResimOutcome, resim};
