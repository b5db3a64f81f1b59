//! Why a simulator run ended without finishing its episode.

use std::time::Duration;

use msgs::bag::BagError;
use msgs::ros::RosError;

use super::commands::{GateError, SecondWriter};
use super::config::ConfigError;
use simulation::episode::EpisodeError;

/// What stops a simulator run.
#[derive(Debug, thiserror::Error)]
pub enum SimNodeError {
    /// Invalid settings.
    #[error(transparent)]
    Config(#[from] ConfigError),
    /// Some robots' controllers never appeared on their topics.
    #[error(
        "no controller for {} after {:.1} s (nothing subscribed to their sensors or publishing their commands)",
        robot_list(robots), waited.as_secs_f64()
    )]
    ControllersMissing {
        /// The robots without a controller.
        robots: Vec<usize>,
        /// How long the simulator waited.
        waited: Duration,
    },
    /// Lockstep: some robots sent no command for a tick within the timeout.
    #[error(
        "controller of {} silent at tick {tick}: no command within {:.1} s",
        robot_list(robots), timeout.as_secs_f64()
    )]
    ControllersSilent {
        /// The silent robots.
        robots: Vec<usize>,
        /// The tick whose commands are missing.
        tick: u32,
        /// The command timeout.
        timeout: Duration,
    },
    /// Lockstep: two controllers answer one robot in this trial.
    #[error(transparent)]
    SecondWriter(#[from] SecondWriter),
    /// The episode itself failed.
    #[error(transparent)]
    Episode(#[from] EpisodeError),
    /// DDS failed.
    #[error(transparent)]
    Ros(#[from] RosError),
    /// A message for a robot the episode does not have.
    #[error("no robot {robot}: the episode has {robots}")]
    NoSuchRobot {
        /// The robot named.
        robot: usize,
        /// Robots of the episode.
        robots: usize,
    },
    /// The bag could not be written.
    #[error(transparent)]
    Bag(#[from] BagError),
    /// The trace could not be written.
    #[error("cannot write the trace")]
    Trace(#[from] std::io::Error),
}

impl From<GateError> for SimNodeError {
    fn from(error: GateError) -> SimNodeError {
        match error {
            GateError::Read(e) => SimNodeError::Ros(RosError::read("commands", e)),
            GateError::SecondWriter(e) => SimNodeError::SecondWriter(e),
        }
    }
}

fn robot_list(robots: &[usize]) -> String {
    let names: Vec<String> = robots.iter().map(|&i| format!("footbot_{i}")).collect();
    names.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_silent_controller_is_named() {
        let error = SimNodeError::ControllersSilent {
            robots: vec![1, 3],
            tick: 42,
            timeout: Duration::from_secs(2),
        };
        assert_eq!(
            error.to_string(),
            "controller of footbot_1, footbot_3 silent at tick 42: no command within 2.0 s"
        );
    }

    #[test]
    fn each_cause_is_said_once_in_the_chain() {
        let full = || std::io::Error::from_raw_os_error(28);
        let chains = [
            msgs::ros::error_chain(&SimNodeError::Trace(full())),
            msgs::ros::error_chain(&SimNodeError::Bag(BagError::Io(full()))),
            msgs::ros::error_chain(&SimNodeError::Episode(EpisodeError::Scenario(
                simulation::episode::ScenarioError::NoRobots,
            ))),
        ];
        assert_eq!(
            chains[0],
            "cannot write the trace: No space left on device (os error 28)"
        );
        for chain in &chains[1..] {
            let first = chain.split(": ").last().unwrap();
            assert_eq!(chain.matches(first).count(), 1, "{chain}");
        }
    }
}
