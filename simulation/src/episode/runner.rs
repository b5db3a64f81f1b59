//! The in-process runner: the stepper driven by networks called directly.

use controller::{Network, WheelSpeeds};

use super::scenario::Scenario;
use super::stepper::{Episode, EpisodeError};
use super::trace::{TickRecord, Trace};

/// What an episode achieved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EpisodeResult {
    /// Objects delivered to the scenario's goal area (the fitness: C_target or F_D).
    pub deliveries: u32,
    /// Ticks simulated.
    pub ticks: u32,
}

/// Runs one episode of `scenario` with `seed`, robot `i` controlled by `controllers[i]`
/// (all the same network for a homogeneous team; droppers then collectors for a
/// specialist team). A pure function of its inputs: the same inputs give the same
/// result on any thread, in any order of episodes.
pub fn run_episode(
    scenario: &Scenario,
    seed: u64,
    controllers: &[&Network],
) -> Result<EpisodeResult, EpisodeError> {
    drive(scenario, seed, controllers, |_, _| {})
}

/// [`run_episode`], also recording every tick's poses, commands and object positions.
pub fn run_episode_traced(
    scenario: &Scenario,
    seed: u64,
    controllers: &[&Network],
) -> Result<(EpisodeResult, Trace), EpisodeError> {
    let mut trace = Trace {
        ticks: Vec::with_capacity(scenario.setting.ticks as usize + 1),
    };
    let result = drive(scenario, seed, controllers, |episode, commands| {
        trace.ticks.push(TickRecord::of(episode, commands));
    })?;
    Ok((result, trace))
}

/// The episode loop: sense → controllers → step, until the last tick; `observe` sees
/// each state with the commands computed from it (for the final state: no commands).
fn drive(
    scenario: &Scenario,
    seed: u64,
    controllers: &[&Network],
    mut observe: impl FnMut(&Episode, &[WheelSpeeds]),
) -> Result<EpisodeResult, EpisodeError> {
    if controllers.len() != scenario.robots {
        return Err(EpisodeError::CommandCount {
            got: controllers.len(),
            robots: scenario.robots,
        });
    }
    let mut episode = Episode::new(scenario, seed)?;
    let mut commands = vec![
        WheelSpeeds {
            left: 0.0,
            right: 0.0
        };
        scenario.robots
    ];
    while !episode.is_finished() {
        for ((command, network), readings) in commands
            .iter_mut()
            .zip(controllers)
            .zip(episode.all_sensors())
        {
            *command = network.activate(&readings.to_inputs());
        }
        observe(&episode, &commands);
        episode.step(&commands)?;
    }
    let idle = vec![
        WheelSpeeds {
            left: 0.0,
            right: 0.0
        };
        scenario.robots
    ];
    observe(&episode, &idle);
    Ok(EpisodeResult {
        deliveries: episode.deliveries(),
        ticks: episode.tick(),
    })
}
