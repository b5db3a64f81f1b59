//! The episode as the node sees it: the stepper plus its topics, recording and
//! trace. Lockstep and free-run differ only in where each tick's commands come
//! from.

use std::time::{Duration, Instant};

use controller::WheelSpeeds;
use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::{EpisodeStatus, WheelVelocities};
use msgs::ros::{LogLevel, RosNode};

use super::commands::{COMMAND_CHECKS_METADATA, CommandCounts, CommandGate};
use super::config::SimConfig;
use super::error::SimNodeError;
use super::recording::{Recorder, TRIAL_END_METADATA};
use super::topics::SimTopics;
use simulation::episode::{Episode, TickRecord, Trace};
use simulation::trial::{TrialMessage, TrialMetadata, TrialSink, messages, stream};

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SimOutcome {
    /// Objects delivered to the goal area.
    pub deliveries: u32,
    /// Ticks simulated.
    pub ticks: u32,
    /// Seed of the episode.
    pub seed: u64,
    /// Robots simulated.
    pub robots: usize,
    /// Wall time from start to every controller being connected.
    pub discovery: Duration,
    /// Wall time of the tick loop.
    pub tick_loop: Duration,
    /// The commands clamped or rejected.
    pub commands: CommandCounts,
}

/// One episode being served over DDS.
pub struct Simulation {
    /// The stepper.
    pub episode: Episode,
    /// The topics.
    pub topics: SimTopics,
    /// What is admitted of the robots' commands, and the counts of the rest.
    pub commands: CommandGate,
    recorder: Recorder,
    trace: Option<Trace>,
}

impl Simulation {
    /// Resets the episode and creates its topics (publishing the latched arena
    /// markers).
    pub fn new(node: &mut RosNode, config: &SimConfig) -> Result<Simulation, SimNodeError> {
        // Every tick's scans are published: cast them once, with the readings.
        let episode = Episode::new(&config.scenario, config.seed)?
            .with_trial(config.trial)
            .with_scans();
        let velocity_commands = config.mode == super::config::Mode::FreeRun;
        let topics = SimTopics::create(node, config.scenario.robots, velocity_commands)?;
        let metadata = TrialMetadata::new(&config.scenario, config.seed)
            .with_trial(config.trial)
            .label(
                "recorded_by",
                "sim_node (over DDS; the controllers' genomes are not known to it)",
            );
        let mut recorder = Recorder::create(config.bag.as_deref(), topics.names(node), &metadata)?;
        stream::start(&mut Outgoing {
            topics: &topics,
            recorder: &mut recorder,
        })?;
        let trace = config.trace.as_ref().map(|_| Trace {
            ticks: Vec::with_capacity(config.scenario.setting.ticks as usize + 1),
        });
        Ok(Simulation {
            episode,
            topics,
            commands: CommandGate::new(
                config.trial,
                config.scenario.robots,
                config.mode == super::config::Mode::Lockstep,
            ),
            recorder,
            trace,
        })
    }

    /// Stamp of the current tick.
    pub fn stamp(&self) -> Time {
        stream::stamp(&self.episode)
    }

    fn outgoing(&mut self) -> (&Episode, Outgoing<'_>) {
        (
            &self.episode,
            Outgoing {
                topics: &self.topics,
                recorder: &mut self.recorder,
            },
        )
    }

    /// Waits until every robot's controller is connected, at most `timeout`.
    /// With `observed_every` (free-run), it publishes meanwhile, unrecorded and
    /// that often, what observers (RViz, Foxglove, a logger, `use_sim_time`
    /// nodes) need of the initial state ([`Simulation::publish_observed_state`]):
    /// a free-running simulator is live before its controllers come, as a
    /// robot is before its driver's clients. The arena markers are latched from
    /// the start in either mode.
    pub async fn wait_for_controllers(
        &self,
        node: &RosNode,
        timeout: Duration,
        observed_every: Option<Duration>,
    ) -> Result<Duration, SimNodeError> {
        let start = Instant::now();
        let mut observed = None::<Instant>;
        let mut announced = false;
        loop {
            let missing = self.topics.unconnected(node);
            if missing.is_empty() {
                return Ok(start.elapsed());
            }
            if !announced {
                announced = true;
                node.log(
                    LogLevel::Info,
                    &waiting_message(&missing, timeout, observed_every.is_some()),
                );
            }
            if start.elapsed() >= timeout {
                return Err(SimNodeError::ControllersMissing {
                    robots: missing,
                    waited: timeout,
                });
            }
            if let Some(every) = observed_every
                && observed.is_none_or(|at| at.elapsed() >= every)
            {
                self.publish_observed_state()?;
                observed = Some(Instant::now());
            }
            tokio::time::sleep(Duration::from_millis(5)).await;
        }
    }

    /// Publishes, unrecorded, what an observer sees of the current tick: `/clock`,
    /// `/tf`, `/objects` and the scans (not the sensors, which are the
    /// controllers', nor the status, which would say `RUNNING`).
    pub fn publish_observed_state(&self) -> Result<(), SimNodeError> {
        stream::state(
            &self.episode,
            false,
            &mut Observed {
                topics: &self.topics,
            },
        )
    }

    /// Publishes (and records) the current tick's state ([`stream::state`]).
    pub fn publish_state(&mut self, with_sensors: bool) -> Result<(), SimNodeError> {
        let (episode, mut out) = self.outgoing();
        stream::state(episode, with_sensors, &mut out)
    }

    /// Publishes robot `i`'s current sensors again (unrecorded).
    pub fn resend_sensors(&self, i: usize) -> Result<(), SimNodeError> {
        let msg = messages::sensors(
            i,
            self.episode.trial(),
            self.stamp(),
            self.episode.sensors(i),
        );
        self.topics.robots[i].sensors.resend(msg)
    }

    /// Records the commands acted on, traces the tick and steps the episode.
    pub fn step(&mut self, commands: &[WheelVelocities]) -> Result<(), SimNodeError> {
        let (episode, mut out) = self.outgoing();
        stream::commands(episode, commands, &mut out)?;
        let speeds: Vec<WheelSpeeds> = commands
            .iter()
            .map(|command| WheelSpeeds {
                right: command.right,
                left: command.left,
            })
            .collect();
        self.observe(&speeds);
        self.episode.step(&speeds)?;
        Ok(())
    }

    /// Publishes the final state and status, writes the bag (with the
    /// [`CommandCounts`] if a command was clamped or rejected for a reason no
    /// well-behaved controller gives) and trace. Returns the topics: their
    /// writers must outlive the last samples' delivery (dropping a writer drops
    /// what it has not yet repaired), see [`msgs::ros::LAST_SAMPLES_GRACE`].
    pub fn finish(
        mut self,
        config: &SimConfig,
        error: Option<&SimNodeError>,
    ) -> Result<SimTopics, SimNodeError> {
        let (state, message) = match error {
            None => {
                self.publish_state(false)?;
                let idle = vec![
                    WheelSpeeds {
                        left: 0.0,
                        right: 0.0
                    };
                    self.episode.scenario().robots
                ];
                self.observe(&idle);
                (EpisodeStatus::STATE_FINISHED, String::new())
            }
            Some(error) => (EpisodeStatus::STATE_ABORTED, msgs::ros::error_chain(error)),
        };
        let (episode, mut out) = self.outgoing();
        stream::end(episode, state, message.clone(), &mut out)?;
        if error.is_some() {
            let entries = [
                ("state", "aborted".to_owned()),
                ("tick", self.episode.tick().to_string()),
                ("reason", message),
            ];
            self.recorder.add_metadata(
                TRIAL_END_METADATA,
                entries.map(|(k, v)| (k.to_owned(), v)).into(),
            )?;
        }
        if self.commands.counts.any_bad() {
            self.recorder
                .add_metadata(COMMAND_CHECKS_METADATA, self.commands.counts.entries())?;
        }
        self.recorder.finish()?;
        if let (Some(trace), Some(path)) = (&self.trace, &config.trace) {
            let file = std::io::BufWriter::new(std::fs::File::create(path)?);
            trace.write_csv(self.episode.scenario().tick_seconds(), file)?;
        }
        Ok(self.topics)
    }

    /// The state and the commands computed from it, as the in-process runner
    /// traces them.
    fn observe(&mut self, commands: &[WheelSpeeds]) {
        let Some(trace) = &mut self.trace else {
            return;
        };
        trace.ticks.push(TickRecord::of(&self.episode, commands));
    }
}

/// The node's sink: every message recorded, then published.
struct Outgoing<'a> {
    topics: &'a SimTopics,
    recorder: &'a mut Recorder,
}

impl TrialSink for Outgoing<'_> {
    type Error = SimNodeError;

    fn send(&mut self, time_ns: u64, message: TrialMessage) -> Result<(), SimNodeError> {
        self.recorder.record(time_ns, &message)?;
        self.topics.publish(message)
    }
}

/// What the simulator says while it waits for the controllers of `missing`.
fn waiting_message(missing: &[usize], timeout: Duration, observed: bool) -> String {
    let robots: Vec<String> = missing.iter().map(|&i| messages::robot_name(i)).collect();
    let meanwhile = if observed {
        "meanwhile publishing the initial state on /clock, /tf, /objects and the scans \
         (simulated time stays 0 until the episode starts)"
    } else {
        "lockstep publishes /clock, /tf, /objects and the scans from tick 0 once every \
         controller is there (free-run, --mode free-run, publishes them while waiting)"
    };
    format!(
        "waiting up to {:.1} s (--discovery-timeout) for a controller of {}: one subscribed \
         to footbot_<i>/sensors and publishing footbot_<i>/cmd_wheels, or (free-run) \
         publishing footbot_<i>/cmd_vel; {meanwhile}; /arena/markers is latched",
        timeout.as_secs_f64(),
        robots.join(", ")
    )
}

/// The observers' sink while the simulator waits: publishes the observed
/// topics, records nothing.
struct Observed<'a> {
    topics: &'a SimTopics,
}

impl TrialSink for Observed<'_> {
    type Error = SimNodeError;

    fn send(&mut self, _time_ns: u64, message: TrialMessage) -> Result<(), SimNodeError> {
        match message {
            TrialMessage::Clock(_)
            | TrialMessage::Tf(_)
            | TrialMessage::Objects(_)
            | TrialMessage::Scan(..) => self.topics.publish(message),
            _ => Ok(()),
        }
    }
}
