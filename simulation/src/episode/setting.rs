//! [`SimulationSetting`]: how every episode of an experiment is simulated — tick rate,
//! episode length, physics stepping and the model's open choices — and the paper's
//! tick rate and episode length, defined once here (its sub-steps per tick are the
//! physics' [`SUBSTEPS_PER_TICK`]).

use thiserror::Error;

use super::choices::ModelChoices;
use crate::physics::{PhysicsError, PhysicsParams, SUBSTEPS_PER_TICK};
use crate::slope::{SlideRest, SlopeSpeedRule};

/// Control ticks per simulated second (MODEL.md §5: the controllers run at 10 Hz).
pub const TICKS_PER_SECOND: u32 = 10;
/// Length of an episode in simulated seconds (paper: T_eval = T_p-eval = 60 s).
pub const EPISODE_SECONDS: u32 = 60;

/// How an episode is simulated, whatever its task and team: the one setting the
/// in-process evaluator, the `sim_node` workers and nodes, post-evaluation and the
/// command-line tools build their [`Scenario`](super::Scenario)s from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSetting {
    /// Control ticks per simulated second; a tick lasts its inverse
    /// ([`SimulationSetting::tick_seconds`]): the one form of the tick length.
    pub ticks_per_second: u32,
    /// Control ticks per episode (600 for the paper's 60 s at 10 Hz).
    pub ticks: u32,
    /// How the physics is stepped: sub-steps per tick, solver passes, engine, and the
    /// slide speed and contact frictions the model leaves open.
    pub physics: PhysicsParams,
    /// Where an object that slid off the slope comes to rest.
    pub slide_rest: SlideRest,
    /// How the slope's speed rule reads a robot's heading.
    pub slope_speed_rule: SlopeSpeedRule,
}

/// A setting that cannot be simulated.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SettingError {
    /// Zero control ticks per second.
    #[error("control ticks per second must be at least 1")]
    NoTickRate,
    /// Zero physics sub-steps per tick.
    #[error("physics sub-steps per tick must be at least 1")]
    NoSubsteps,
    /// The physics parameters cannot be simulated.
    #[error(transparent)]
    Physics(#[from] PhysicsError),
}

impl Default for SimulationSetting {
    fn default() -> Self {
        SimulationSetting::PAPER
    }
}

impl SimulationSetting {
    /// The paper's setting: 60 s episodes of 10 Hz ticks, each of 10 physics
    /// sub-steps of ARGoS's dynamics2d, with today's reading of every open choice.
    pub const PAPER: SimulationSetting = SimulationSetting::new(
        TICKS_PER_SECOND,
        EPISODE_SECONDS * TICKS_PER_SECOND,
        SUBSTEPS_PER_TICK,
    );

    /// Episodes of `ticks` ticks at `ticks_per_second`, each of `substeps` physics
    /// sub-steps, with the default physics and reading of every open choice.
    pub const fn new(ticks_per_second: u32, ticks: u32, substeps: u32) -> SimulationSetting {
        SimulationSetting {
            ticks_per_second,
            ticks,
            physics: PhysicsParams {
                substeps,
                ..PhysicsParams::DEFAULT
            },
            slide_rest: ModelChoices::DEFAULT.slide_rest,
            slope_speed_rule: ModelChoices::DEFAULT.slope_speed_rule,
        }
    }

    /// The same setting with `substeps` physics sub-steps per tick.
    pub fn with_substeps(mut self, substeps: u32) -> SimulationSetting {
        self.physics.substeps = substeps;
        self
    }

    /// The same setting with the model's open choices `choices`.
    pub fn with_choices(mut self, choices: ModelChoices) -> SimulationSetting {
        self.slide_rest = choices.slide_rest;
        self.slope_speed_rule = choices.slope_speed_rule;
        self.physics.slide_speed = choices.slide_speed;
        self.physics.body_friction = choices.body_friction;
        self.physics.wall_friction = choices.wall_friction;
        self
    }

    /// The model's open choices this setting makes.
    pub fn choices(&self) -> ModelChoices {
        ModelChoices {
            slide_rest: self.slide_rest,
            slope_speed_rule: self.slope_speed_rule,
            slide_speed: self.physics.slide_speed,
            body_friction: self.physics.body_friction,
            wall_friction: self.physics.wall_friction,
        }
    }

    /// Length of one control tick, seconds: 1 / `ticks_per_second` (0.1 s in the
    /// paper; 0 for a tick rate of 0, which [`validate`](Self::validate) refuses).
    pub fn tick_seconds(&self) -> f64 {
        if self.ticks_per_second == 0 {
            0.0
        } else {
            1.0 / f64::from(self.ticks_per_second)
        }
    }

    /// Checks that the setting can be simulated.
    pub fn validate(&self) -> Result<(), SettingError> {
        if self.ticks_per_second == 0 {
            return Err(SettingError::NoTickRate);
        }
        if self.physics.substeps == 0 {
            return Err(SettingError::NoSubsteps);
        }
        self.physics.validate()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_setting_is_a_minute_of_ten_hertz_ticks_of_ten_substeps() {
        let paper = SimulationSetting::PAPER;
        assert_eq!(paper.ticks, 600);
        assert_eq!(paper.physics.substeps, 10);
        assert_eq!(paper.tick_seconds(), 0.1);
        assert_eq!(paper.choices(), ModelChoices::default());
        assert_eq!(paper.physics, PhysicsParams::default());
        assert_eq!(SimulationSetting::new(8, 20, 3).tick_seconds(), 0.125);
    }

    #[test]
    fn choices_read_back() {
        let choices = ModelChoices {
            slide_rest: SlideRest::Cache,
            slope_speed_rule: SlopeSpeedRule::Continuous,
            slide_speed: 0.3,
            body_friction: 0.2,
            wall_friction: 0.0,
        };
        let setting = SimulationSetting::PAPER.with_choices(choices);
        assert_eq!(setting.choices(), choices);
        assert_eq!(setting.physics.substeps, SUBSTEPS_PER_TICK);
    }

    #[test]
    fn bad_settings_are_refused() {
        assert_eq!(
            SimulationSetting::new(0, 10, 1).validate(),
            Err(SettingError::NoTickRate)
        );
        assert_eq!(
            SimulationSetting::new(10, 10, 0).validate(),
            Err(SettingError::NoSubsteps)
        );
        assert_eq!(SimulationSetting::new(10, 0, 1).validate(), Ok(()));
    }
}
