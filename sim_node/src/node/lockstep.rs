//! Lockstep: each tick waits for every robot's command stamped with that tick's
//! time, so the episode is the in-process one, bit for bit. Commands of other
//! ticks or frames are counted and dropped (see [`super::commands`]).

use std::time::Duration;

use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::WheelVelocities;
use tokio::time::Instant;

use super::commands::TAKES_PER_WAKE;
use super::error::SimNodeError;
use super::simulation::Simulation;

/// How often a tick's sensors are sent again to robots that have not answered:
/// covers a controller whose reader matched after tick 0 was sent. A controller
/// answers every copy; the copies after the first are stale and ignored.
pub const RESEND_INTERVAL: Duration = Duration::from_millis(200);

/// Runs the episode to its end in lockstep; a tick without every command after
/// `timeout` ends it with [`SimNodeError::ControllersSilent`].
pub async fn run(sim: &mut Simulation, timeout: Duration) -> Result<(), SimNodeError> {
    let robots = sim.episode.scenario().robots;
    let mut commands: Vec<Option<WheelVelocities>> = vec![None; robots];
    let mut ready = Vec::with_capacity(robots);
    while !sim.episode.is_finished() {
        sim.publish_state(true)?;
        let stamp = sim.stamp();
        let deadline = Instant::now() + timeout;
        commands.iter_mut().for_each(|c| *c = None);
        let mut next_resend = Instant::now() + RESEND_INTERVAL;
        for i in 0..robots {
            while commands[i].is_none() {
                if let Some(command) = take_for(sim, i, stamp)? {
                    commands[i] = Some(command);
                    break;
                }
                let now = Instant::now();
                if now >= deadline {
                    break;
                }
                let wake = deadline.min(next_resend);
                let subscription = &sim.topics.robots[i].commands;
                match tokio::time::timeout_at(wake, subscription.async_take()).await {
                    Ok(received) => {
                        commands[i] = sim.commands.receive(received, i, stamp, true)?;
                    }
                    Err(_elapsed) if Instant::now() >= next_resend => {
                        for (j, command) in commands.iter().enumerate() {
                            if command.is_none() {
                                sim.resend_sensors(j)?;
                            }
                        }
                        next_resend = Instant::now() + RESEND_INTERVAL;
                    }
                    Err(_elapsed) => {}
                }
            }
        }
        let silent: Vec<usize> = (0..robots).filter(|&i| commands[i].is_none()).collect();
        if !silent.is_empty() {
            return Err(SimNodeError::ControllersSilent {
                robots: silent,
                tick: sim.episode.tick(),
                timeout,
            });
        }
        ready.clear();
        ready.extend(commands.iter().flatten().cloned());
        sim.step(&ready)?;
    }
    Ok(())
}

/// The first waiting command of robot `robot` admitted for the tick stamped
/// `stamp`, counting the others; at most [`TAKES_PER_WAKE`] are read.
fn take_for(
    sim: &mut Simulation,
    robot: usize,
    stamp: Time,
) -> Result<Option<WheelVelocities>, SimNodeError> {
    for _ in 0..TAKES_PER_WAKE {
        let Some(received) = sim.topics.robots[robot].commands.take().transpose() else {
            return Ok(None);
        };
        if let Some(command) = sim.commands.receive(received, robot, stamp, true)? {
            return Ok(Some(command));
        }
    }
    Ok(None)
}
