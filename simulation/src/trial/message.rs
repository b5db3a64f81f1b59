//! One message of a trial's stream, and where the stream goes.

use msgs::foraging_msgs::{EpisodeStatus, FootBotSensors, WheelVelocities};
use msgs::geometry_msgs::PoseArray;
use msgs::rosgraph_msgs::Clock;
use msgs::sensor_msgs::LaserScan;
use msgs::tf2_msgs::TFMessage;
use msgs::visualization_msgs::MarkerArray;

/// One message of a trial, with the robot it concerns where it has one.
#[derive(Debug, Clone, PartialEq)]
#[expect(
    clippy::large_enum_variant,
    reason = "a message is built once per tick and moved to its sink: boxing the \
              sensors would allocate on the episode's hot path"
)]
pub enum TrialMessage {
    /// `/arena/markers` (latched), once at the start.
    Markers(MarkerArray),
    /// `/footbot_<i>/sensors`.
    Sensors(usize, FootBotSensors),
    /// `/clock`.
    Clock(Clock),
    /// `/tf`.
    Tf(TFMessage),
    /// `/objects`.
    Objects(PoseArray),
    /// `/footbot_<i>/scan`.
    Scan(usize, LaserScan),
    /// `/episode/status`.
    Status(EpisodeStatus),
    /// `/footbot_<i>/cmd_wheels`: a command the simulator acted on.
    Command(usize, WheelVelocities),
}

/// Where a trial's messages go: DDS and a bag (the node), a bag alone (an
/// in-process recording), a comparison (`bag resim`).
pub trait TrialSink {
    /// Why a message could not be taken.
    type Error;

    /// Takes `message`, sent at `time_ns` nanoseconds of simulated time.
    fn send(&mut self, time_ns: u64, message: TrialMessage) -> Result<(), Self::Error>;
}
