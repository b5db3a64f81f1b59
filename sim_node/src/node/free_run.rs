//! Free-run: ticks at a real-time factor with each robot's latest command, as a
//! robot's hardware would (zero before its first command).

use std::time::Duration;

use msgs::foraging_msgs::WheelVelocities;
use msgs::ros::RosError;
use tokio::time::{Instant, MissedTickBehavior};

use super::error::SimNodeError;
use super::simulation::Simulation;
use crate::episode::TICK_SECONDS;

/// Runs the episode to its end, one tick every `TICK_SECONDS / real_time_factor`.
pub async fn run(sim: &mut Simulation, real_time_factor: f64) -> Result<(), SimNodeError> {
    let robots = sim.episode.scenario().robots;
    let mut latest = vec![WheelVelocities::default(); robots];
    let period = Duration::from_secs_f64(TICK_SECONDS / real_time_factor);
    let mut ticker = tokio::time::interval_at(Instant::now(), period);
    ticker.set_missed_tick_behavior(MissedTickBehavior::Delay);
    sim.publish_state(true)?;
    ticker.tick().await; // The first tick of an interval completes at once.
    while !sim.episode.is_finished() {
        ticker.tick().await;
        for (robot, command) in sim.topics.robots.iter().zip(latest.iter_mut()) {
            while let Some((received, _)) = robot
                .commands
                .take()
                .map_err(|e| SimNodeError::Ros(RosError::Dds(format!("{e:?}"))))?
            {
                *command = received;
            }
        }
        sim.step(&latest)?;
        if !sim.episode.is_finished() {
            sim.publish_state(true)?;
        }
    }
    Ok(())
}
