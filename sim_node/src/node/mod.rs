//! The simulator as a ROS 2 node: serves one episode over DDS.
//!
//! Publishes, relative to the node's namespace: `clock` (rosgraph_msgs/Clock),
//! `footbot_<i>/sensors` (foraging_msgs/FootBotSensors, stamped with the tick's
//! simulation time, frame `footbot_<i>/base_link`), `footbot_<i>/scan`
//! (sensor_msgs/LaserScan), `tf` (arena → `footbot_<i>/base_link`), `objects`
//! (geometry_msgs/PoseArray), `arena/markers` (visualization_msgs/MarkerArray,
//! transient local) and `episode/status` (foraging_msgs/EpisodeStatus).
//! Takes `footbot_<i>/cmd_wheels` (foraging_msgs/WheelVelocities) and, in
//! free-run, `footbot_<i>/cmd_vel` (geometry_msgs/Twist, e.g. from teleop).
//!
//! Before tick 0 it waits (bounded) for every robot's controller, saying so; a
//! free-running one publishes the initial `clock`, `tf`, `objects` and scans
//! meanwhile, for observers. Then, in
//! [`Mode::Lockstep`], each tick waits for every robot's command stamped with
//! the tick's time; in [`Mode::FreeRun`] it ticks at a real-time factor with
//! the latest commands. The episode is stepped by the same
//! [`Episode`](::simulation::episode::Episode) as the in-process runner, so lockstep gives the
//! same trajectory bit for bit.

mod commands;
mod config;
mod error;
mod free_run;
mod lockstep;
mod recording;
mod simulation;
mod topics;

use std::time::Instant;

use msgs::ros::{LogLevel, RosNode};

pub use ::simulation::trial::messages::{ARENA_FRAME, base_link, robot_name};
pub use commands::{
    COMMAND_CHECKS_METADATA, CommandCounts, CommandGate, GateError, Rejection, SecondWriter,
    TAKES_PER_WAKE, check as check_command,
};
pub use config::{ConfigError, Mode, SimArgs, SimConfig};
pub use error::SimNodeError;
pub use lockstep::RESEND_INTERVAL;
pub use recording::TRIAL_END_METADATA;
pub use simulation::SimOutcome;

/// Default name of the simulator node.
pub const NODE_NAME: &str = "sim_node";

/// How often a free-running simulator publishes the initial state for observers
/// while it waits for its controllers: once a tick (at the real-time factor).
/// Lockstep publishes nothing but the latched markers before tick 0.
fn observed_every(config: &SimConfig) -> Option<std::time::Duration> {
    (config.mode == Mode::FreeRun).then(|| {
        std::time::Duration::from_secs_f64(config.scenario.tick_seconds() / config.real_time_factor)
    })
}

/// Serves one episode of `config` on `node` (whose spinner must be running) and
/// returns its outcome. A failed episode is still closed properly: status
/// `ABORTED` with the reason is published and recorded, the bag finished. The
/// node then stays for [`msgs::ros::LAST_SAMPLES_GRACE`], so that observers
/// (`bag record --until-finished`, RViz) get the episode's last samples.
pub async fn run(node: &mut RosNode, config: &SimConfig) -> Result<SimOutcome, SimNodeError> {
    let start = Instant::now();
    let mut sim = simulation::Simulation::new(node, config)?;
    let robots = config.scenario.robots;
    let result = async {
        let discovery = sim
            .wait_for_controllers(node, config.discovery_timeout, observed_every(config))
            .await?;
        node.log(
            LogLevel::Info,
            &format!(
                "{robots} controllers connected after {:.3} s",
                discovery.as_secs_f64()
            ),
        );
        let loop_start = Instant::now();
        match config.mode {
            Mode::Lockstep => lockstep::run(&mut sim, config.command_timeout).await?,
            Mode::FreeRun => free_run::run(&mut sim, config.real_time_factor).await?,
        }
        Ok::<_, SimNodeError>((start.elapsed() - loop_start.elapsed(), loop_start.elapsed()))
    }
    .await;
    let outcome = |discovery, tick_loop| SimOutcome {
        deliveries: sim.episode.deliveries(),
        ticks: sim.episode.tick(),
        seed: config.seed,
        robots,
        discovery,
        tick_loop,
        commands: sim.commands.counts,
    };
    let counts = sim.commands.counts;
    let level = if counts.any_bad() || counts.foreign_trial > 0 {
        LogLevel::Warn
    } else {
        LogLevel::Info
    };
    node.log(level, &counts.to_string());
    let result = match result {
        Ok((discovery, tick_loop)) => {
            let outcome = outcome(discovery, tick_loop);
            node.log(
                LogLevel::Info,
                &format!(
                    "{} ticks in {:.3} s ({:.0} ticks/s), {} deliveries",
                    outcome.ticks,
                    tick_loop.as_secs_f64(),
                    f64::from(outcome.ticks) / tick_loop.as_secs_f64(),
                    outcome.deliveries
                ),
            );
            Ok(outcome)
        }
        Err(error) => {
            node.log(LogLevel::Error, &msgs::ros::error_chain(&error));
            Err(error)
        }
    };
    let topics = sim.finish(config, result.as_ref().err())?;
    msgs::ros::let_last_samples_arrive().await;
    drop(topics);
    result
}
