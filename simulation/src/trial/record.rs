//! [`record_trial`]: an in-process trial recorded with the node's message stream.

use controller::Network;
use controller::answer;
use msgs::bag::BagError;
use msgs::foraging_msgs::{EpisodeStatus, FootBotSensors, WheelVelocities};
use thiserror::Error;

use super::message::{TrialMessage, TrialSink};
use super::stream;
use crate::episode::{Episode, EpisodeError, EpisodeResult, Scenario};

/// Why a recorded trial failed.
#[derive(Debug, Error)]
pub enum TrialError {
    /// The simulation failed.
    #[error(transparent)]
    Episode(#[from] EpisodeError),
    /// The message sink (a bag, a comparison) refused a message.
    #[error("recording: {0}")]
    Sink(String),
    /// A bag could not be written.
    #[error(transparent)]
    Bag(#[from] BagError),
}

/// The sink of an in-process trial: every message to `inner`, each robot's
/// sensors also kept for its controller.
struct Capture<'a, S> {
    inner: &'a mut S,
    sensors: Vec<FootBotSensors>,
}

impl<S: TrialSink> TrialSink for Capture<'_, S> {
    type Error = S::Error;

    fn send(&mut self, time_ns: u64, message: TrialMessage) -> Result<(), S::Error> {
        if let TrialMessage::Sensors(i, sensors) = &message
            && let Some(slot) = self.sensors.get_mut(*i)
        {
            slot.clone_from(sensors);
        }
        self.inner.send(time_ns, message)
    }
}

/// Runs the trial of `scenario` and `seed`, trial id `trial` (the seed, unless the
/// lockstep trial it stands for had another), in process, robot `i` driven by
/// `controllers[i]`, and sends its every message to `sink` exactly as the
/// lockstep simulator node publishes and records them: each controller answers
/// the sensors message (as `controller_node` does), the simulator acts on the
/// answers. Returns what the episode achieved, the same as
/// [`run_episode`](crate::episode::run_episode)'s.
pub fn record_trial<S>(
    scenario: &Scenario,
    seed: u64,
    trial: u64,
    controllers: &[&Network],
    sink: &mut S,
) -> Result<EpisodeResult, TrialError>
where
    S: TrialSink,
    S::Error: std::fmt::Display,
{
    if controllers.len() != scenario.robots {
        return Err(EpisodeError::CommandCount {
            got: controllers.len(),
            robots: scenario.robots,
        }
        .into());
    }
    let episode = Episode::new(scenario, seed)?.with_trial(trial);
    record_episode(episode, sink, |sensors, commands| {
        commands.extend(
            controllers
                .iter()
                .zip(sensors)
                .map(|(network, sensors)| answer(network, sensors)),
        );
    })
}

/// Runs the started `episode` to its end and sends its every message to `sink` as the
/// lockstep simulator node would: at each tick `decide` appends one command per robot,
/// in robot order, answering the robots' sensors messages of that tick.
pub(crate) fn record_episode<S>(
    episode: Episode,
    sink: &mut S,
    mut decide: impl FnMut(&[FootBotSensors], &mut Vec<WheelVelocities>),
) -> Result<EpisodeResult, TrialError>
where
    S: TrialSink,
    S::Error: std::fmt::Display,
{
    // Every tick's scans are sent: cast them once, with the readings.
    let mut episode = episode.with_scans();
    let robots = episode.scenario().robots;
    let sink_error = |e: S::Error| TrialError::Sink(e.to_string());
    let mut capture = Capture {
        inner: sink,
        sensors: vec![FootBotSensors::default(); robots],
    };
    stream::start(&mut capture).map_err(sink_error)?;
    let mut commands: Vec<WheelVelocities> = Vec::with_capacity(robots);
    let mut speeds = Vec::with_capacity(robots);
    while !episode.is_finished() {
        stream::state(&episode, true, &mut capture).map_err(sink_error)?;
        commands.clear();
        decide(&capture.sensors, &mut commands);
        stream::commands(&episode, &commands, &mut capture).map_err(sink_error)?;
        speeds.clear();
        speeds.extend(commands.iter().map(|c| controller::WheelSpeeds {
            left: c.left,
            right: c.right,
        }));
        episode.step(&speeds)?;
    }
    stream::state(&episode, false, &mut capture).map_err(sink_error)?;
    stream::end(
        &episode,
        EpisodeStatus::STATE_FINISHED,
        String::new(),
        &mut capture,
    )
    .map_err(sink_error)?;
    Ok(EpisodeResult {
        deliveries: episode.deliveries(),
        ticks: episode.tick(),
    })
}

/// Records into nothing: what `record_trial` costs without a bag, and a sink
/// for tests.
impl TrialSink for Vec<(u64, TrialMessage)> {
    type Error = std::convert::Infallible;

    fn send(&mut self, time_ns: u64, message: TrialMessage) -> Result<(), Self::Error> {
        self.push((time_ns, message));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::episode::run_episode;
    use controller::Genome;
    use controller::network::GENOME_LENGTH;

    fn network(seed: u32) -> Network {
        let genes: Vec<f64> = (0..GENOME_LENGTH)
            .map(|k| (k as f64 * 0.618 + f64::from(seed) * 1.7).sin())
            .collect();
        Network::new(&Genome::from_genes(&genes).unwrap())
    }

    #[test]
    fn a_recorded_trial_is_the_episode_and_its_stream_has_the_lockstep_shape() {
        let setting = crate::episode::SimulationSetting {
            ticks: 30,
            ..crate::episode::SimulationSetting::PAPER
        };
        let scenario = Scenario::new(controller::Behaviour::Generalist, 2, &setting);
        let (a, b) = (network(1), network(2));
        let mut messages = Vec::new();
        let recorded = record_trial(&scenario, 5, 5, &[&a, &b], &mut messages).unwrap();
        assert_eq!(recorded, run_episode(&scenario, 5, &[&a, &b]).unwrap());
        // markers; per tick 2 sensors + clock + tf + objects + 2 scans + status +
        // 2 commands; the final state without sensors; FINISHED.
        assert_eq!(messages.len(), 1 + 30 * 10 + 6 + 1);
        assert!(matches!(messages[0], (0, TrialMessage::Markers(_))));
        let (time, TrialMessage::Status(last)) = messages.last().unwrap() else {
            panic!("the last message is a status");
        };
        assert_eq!(*time, 3_000_000_000);
        assert_eq!(last.state, EpisodeStatus::STATE_FINISHED);
        assert_eq!(last.deliveries, recorded.deliveries);
    }
}
