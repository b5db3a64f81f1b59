//! [`Simulation`]: the experiment file's `[simulation]` table, how each episode is
//! simulated, and the [`SimulationSetting`] it stands for.

use serde::{Deserialize, Serialize};
use simulation::episode::{
    EPISODE_SECONDS, ModelChoices, SUBSTEPS_PER_TICK, SimulationSetting, TICKS_PER_SECOND,
};
use simulation::slope::{SlideRest, SlopeSpeedRule};

/// How each episode is simulated (MODEL.md §5), and the model's open choices
/// (docs/MODEL.md §3), each written to a run's config only when not the default, so the
/// configs of earlier runs stay byte-identical: the experiment file's form of a
/// [`SimulationSetting`] ([`Simulation::setting`]), the paper's by default.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Simulation {
    /// Physics sub-steps per control tick.
    pub substeps_per_tick: u32,
    /// Length of an episode in seconds.
    pub episode_seconds: u32,
    /// Control ticks per second.
    pub ticks_per_second: u32,
    /// Where an object that slid off the slope comes to rest: "edge" (the default, where
    /// floor friction stops it) or "cache" (a random free spot of the cache;
    /// docs/MODEL.md §3). Written to a run's config only when not the default, so the
    /// configs of earlier runs stay byte-identical.
    #[serde(skip_serializing_if = "SlideRest::is_edge")]
    pub slide_rest: SlideRest,
    /// How the slope's speed rule reads a robot's heading: "sign" (the default: the
    /// sign of the heading's uphill component picks 0.2 or 1.5) or "continuous" (the
    /// factor scales with the uphill component; docs/MODEL.md §3).
    #[serde(skip_serializing_if = "SlopeSpeedRule::is_sign")]
    pub slope_speed_rule: SlopeSpeedRule,
    /// Speed objects slide down the slope at by themselves, m/s (default 0.5).
    #[serde(skip_serializing_if = "is_default_slide_speed")]
    pub slide_speed: f64,
    /// Contact friction between two bodies: robot–robot, robot–object, object–object
    /// (default ARGoS's 0.7 × 0.7, which f64 makes 0.48999999999999994; an explicit
    /// 0.49 is one ulp above it).
    #[serde(skip_serializing_if = "is_default_body_friction")]
    pub body_friction: f64,
    /// Contact friction between a body and a wall (default ARGoS's 0.7 × 0.1, which
    /// f64 makes 0.06999999999999999).
    #[serde(skip_serializing_if = "is_default_wall_friction")]
    pub wall_friction: f64,
}

fn is_default_slide_speed(value: &f64) -> bool {
    value.to_bits() == ModelChoices::default().slide_speed.to_bits()
}

fn is_default_body_friction(value: &f64) -> bool {
    value.to_bits() == ModelChoices::default().body_friction.to_bits()
}

fn is_default_wall_friction(value: &f64) -> bool {
    value.to_bits() == ModelChoices::default().wall_friction.to_bits()
}

impl Default for Simulation {
    fn default() -> Self {
        Self {
            substeps_per_tick: SUBSTEPS_PER_TICK,
            episode_seconds: EPISODE_SECONDS,
            ticks_per_second: TICKS_PER_SECOND,
            slide_rest: SlideRest::Edge,
            slope_speed_rule: SlopeSpeedRule::Sign,
            slide_speed: ModelChoices::default().slide_speed,
            body_friction: ModelChoices::default().body_friction,
            wall_friction: ModelChoices::default().wall_friction,
        }
    }
}

impl Simulation {
    /// The model's open choices this simulation makes.
    pub fn choices(&self) -> ModelChoices {
        ModelChoices {
            slide_rest: self.slide_rest,
            slope_speed_rule: self.slope_speed_rule,
            slide_speed: self.slide_speed,
            body_friction: self.body_friction,
            wall_friction: self.wall_friction,
        }
    }

    /// Control ticks in one episode (600 for the paper's 60 s at 10 ticks/s).
    pub fn episode_ticks(&self) -> u32 {
        self.episode_seconds * self.ticks_per_second
    }

    /// The setting every episode of the experiment is simulated in: evolution's,
    /// post-evaluation's and re-evaluation's alike.
    pub fn setting(&self) -> SimulationSetting {
        SimulationSetting::new(
            self.ticks_per_second,
            self.episode_ticks(),
            self.substeps_per_tick,
        )
        .with_choices(self.choices())
    }
}
