//! The simulator node's settings: flags and `-p` parameters in, one validated
//! [`SimConfig`] out.

use std::path::PathBuf;
use std::time::Duration;

use clap::Args;
use msgs::seconds::{self, SecondsError};

use simulation::episode::{
    EPISODE_SECONDS, SUBSTEPS_PER_TICK, Scenario, ScenarioError, SimulationSetting,
    TICKS_PER_SECOND, Task,
};

/// How the simulator paces the episode (chosen by `--mode`, see
/// [`crate::command_line::NodeMode`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Each tick waits for every robot's command stamped with that tick's time:
    /// the result equals the in-process episode's, bit for bit.
    Lockstep,
    /// Ticks at `real_time_factor` × real time with each robot's latest command
    /// (WheelVelocities on cmd_wheels, or a Twist on cmd_vel from teleop or a
    /// controller), as a robot's hardware would.
    FreeRun,
}

/// Flags of the simulator node serving a trial (`--mode lockstep` or
/// `free-run`), a part of `sim_node`'s command line
/// ([`crate::command_line::SimNodeArgs`]). Every flag can also be given as a ROS
/// parameter: `-p real_time_factor:=2.0` is `--real-time-factor=2.0`.
#[derive(Debug, Clone, Args)]
pub struct SimArgs {
    /// Task (scenario) to simulate.
    #[arg(long, value_enum, default_value = "full")]
    pub behaviour: Task,
    /// Number of robots S (one controller_node each, in /footbot_0, /footbot_1, …).
    #[arg(long, default_value_t = 2)]
    pub robots: usize,
    /// Episode seed: fixes the initial layout and the respawns (not the
    /// experiment seed of experiment and genome files; --seed is an alias).
    #[arg(long = "episode-seed", visible_alias = "seed", default_value_t = simulation::episode::DEFAULT_EPISODE_SEED)]
    pub seed: u64,
    /// Trial id carried by every sensors message and expected back on every
    /// command, so that trials sharing a DDS domain do not answer each other (give
    /// each its own, and the same to its controllers); by default the episode seed.
    #[arg(long)]
    pub trial_id: Option<u64>,
    /// Physics sub-steps per control tick.
    #[arg(long, default_value_t = SUBSTEPS_PER_TICK)]
    pub substeps: u32,
    /// Control ticks of the episode.
    #[arg(long, default_value_t = EPISODE_SECONDS * TICKS_PER_SECOND)]
    pub ticks: u32,
    /// Control ticks per simulated second: the stamps of the sensor readings, the
    /// clock and the commands a tick waits for, the trace's times and the physics'
    /// time step all follow it.
    #[arg(long, default_value_t = TICKS_PER_SECOND)]
    pub ticks_per_second: u32,
    /// Lockstep: seconds to wait for a tick's commands before aborting.
    #[arg(long, default_value_t = 2.0)]
    pub command_timeout: f64,
    /// Seconds to wait for every controller to appear before tick 0.
    #[arg(long, default_value_t = 10.0)]
    pub discovery_timeout: f64,
    /// Free-run: simulated seconds per real second.
    #[arg(long, default_value_t = 1.0)]
    pub real_time_factor: f64,
    /// Record every published topic and every received command to this MCAP file.
    #[arg(long)]
    pub bag: Option<PathBuf>,
    /// Write the trajectory (poses, commands, objects per tick) to this CSV file.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Print the result as one JSON line instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Settings that failed validation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ConfigError {
    /// The scenario is impossible.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A timeout or the real-time factor is out of its range.
    #[error(transparent)]
    Seconds(#[from] SecondsError),
}

/// Validated settings of one simulator run.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig {
    /// Pacing.
    pub mode: Mode,
    /// What is simulated.
    pub scenario: Scenario,
    /// Seed of the episode.
    pub seed: u64,
    /// The trial id on the wire ([`SimArgs::trial_id`], by default the seed).
    pub trial: u64,
    /// Lockstep: longest wait for one tick's commands.
    pub command_timeout: Duration,
    /// Longest wait for every controller before tick 0.
    pub discovery_timeout: Duration,
    /// Free-run: simulated seconds per real second.
    pub real_time_factor: f64,
    /// MCAP output.
    pub bag: Option<PathBuf>,
    /// CSV trace output.
    pub trace: Option<PathBuf>,
    /// JSON result line.
    pub json: bool,
}

impl SimArgs {
    /// Checks the flags and builds the settings of a trial paced by `mode`.
    pub fn validate(&self, mode: Mode) -> Result<SimConfig, ConfigError> {
        let behaviour = self.behaviour.behaviour();
        let setting = SimulationSetting::new(self.ticks_per_second, self.ticks, self.substeps);
        let scenario = Scenario::new(behaviour, self.robots, &setting);
        scenario.validate()?;
        Ok(SimConfig {
            mode,
            scenario,
            seed: self.seed,
            trial: self.trial_id.unwrap_or(self.seed),
            command_timeout: seconds::positive("command_timeout", self.command_timeout)?,
            discovery_timeout: seconds::positive("discovery_timeout", self.discovery_timeout)?,
            real_time_factor: seconds::factor("real_time_factor", self.real_time_factor)?,
            bag: self.bag.clone(),
            trace: self.trace.clone(),
            json: self.json,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::Behaviour;

    /// The trial flags of `line`, as `sim_node` parses them.
    fn args(line: &str) -> SimArgs {
        #[derive(clap::Parser)]
        struct Line {
            #[command(flatten)]
            trial: SimArgs,
        }
        <Line as clap::Parser>::try_parse_from(line.split_whitespace())
            .unwrap()
            .trial
    }

    #[test]
    fn defaults_are_a_full_task_minute() {
        let config = args("sim_node").validate(Mode::Lockstep).unwrap();
        assert_eq!(config.scenario, Scenario::full_task(2));
        assert_eq!(config.scenario.setting.ticks, 600);
        assert_eq!(config.scenario.tick_seconds(), 0.1);
        assert_eq!(config.command_timeout, Duration::from_secs(2));
        assert_eq!(config.trial, config.seed);
        let own = args("sim_node --episode-seed 4 --trial-id 99")
            .validate(Mode::Lockstep)
            .unwrap();
        assert_eq!((own.seed, own.trial), (4, 99));
    }

    #[test]
    fn flags_set_the_scenario() {
        let config = args(
            "sim_node --behaviour dropper --robots 4 --ticks 100 --substeps 5 --ticks-per-second 8",
        )
        .validate(Mode::Lockstep)
        .unwrap();
        let expected = Scenario::new(Behaviour::Dropper, 4, &SimulationSetting::new(8, 100, 5));
        assert_eq!(config.scenario, expected);
        assert_eq!(config.scenario.tick_seconds(), 0.125);
    }

    #[test]
    fn impossible_settings_are_refused() {
        assert!(matches!(
            args("sim_node --robots 0").validate(Mode::Lockstep),
            Err(ConfigError::Scenario(ScenarioError::NoRobots))
        ));
        assert!(matches!(
            args("sim_node --ticks-per-second 0").validate(Mode::Lockstep),
            Err(ConfigError::Scenario(ScenarioError::Setting(
                simulation::episode::SettingError::NoTickRate
            )))
        ));
        assert!(matches!(
            args("sim_node --command-timeout 0").validate(Mode::Lockstep),
            Err(ConfigError::Seconds(SecondsError::Seconds { name, .. })) if name == "command_timeout"
        ));
        assert!(
            args("sim_node --real-time-factor=-1")
                .validate(Mode::FreeRun)
                .is_err()
        );
    }

    #[test]
    fn huge_timeouts_and_tiny_factors_are_refused_not_a_panic() {
        // Each of these used to panic in Duration::from_secs_f64.
        for line in [
            "sim_node --command-timeout 1e300",
            "sim_node --discovery-timeout 1e300",
            "sim_node --real-time-factor 1e-300",
        ] {
            let error = args(line).validate(Mode::FreeRun).unwrap_err();
            assert!(matches!(error, ConfigError::Seconds(_)), "{line}: {error}");
        }
    }
}
