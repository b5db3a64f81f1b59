//! [`ModelChoices`]: the readings of the paper that it leaves open, each with today's
//! reading as its default (docs/MODEL.md §3 gives the source of each).

#[cfg(doc)]
use crate::physics::PhysicsParams;
use crate::physics::{BODY_FRICTION, BODY_WALL_FRICTION, OBJECT_SLIDE_VELOCITY};
use crate::slope::{SlideRest, SlopeSpeedRule};

/// The model's open choices, together: where a slid object rests, how the slope's speed
/// rule reads the heading, the slide speed and the two contact frictions. The default
/// is the reading every earlier result was simulated with. A
/// [`SimulationSetting`](crate::episode::SimulationSetting) holds them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelChoices {
    /// Where an object that slid off the slope comes to rest.
    pub slide_rest: SlideRest,
    /// How the slope's speed rule reads a robot's heading.
    pub slope_speed_rule: SlopeSpeedRule,
    /// Speed objects slide down the slope at, m/s ([`PhysicsParams::slide_speed`]).
    pub slide_speed: f64,
    /// Contact friction between two bodies ([`PhysicsParams::body_friction`]).
    pub body_friction: f64,
    /// Contact friction between a body and a wall ([`PhysicsParams::wall_friction`]).
    pub wall_friction: f64,
}

impl Default for ModelChoices {
    fn default() -> Self {
        ModelChoices::DEFAULT
    }
}

impl ModelChoices {
    /// Today's readings: what [`PhysicsParams::default`] and the paper's
    /// [`SimulationSetting`](crate::episode::SimulationSetting) simulate.
    pub const DEFAULT: ModelChoices = ModelChoices {
        slide_rest: SlideRest::Edge,
        slope_speed_rule: SlopeSpeedRule::Sign,
        slide_speed: -OBJECT_SLIDE_VELOCITY,
        body_friction: BODY_FRICTION,
        wall_friction: BODY_WALL_FRICTION,
    };

    /// The choices that differ from the default, each as (experiment-file setting,
    /// value), in the order of the fields; floats bit for bit.
    pub fn non_default(&self) -> Vec<(&'static str, String)> {
        let default = ModelChoices::default();
        let mut differing = Vec::new();
        if self.slide_rest != default.slide_rest {
            differing.push(("slide_rest", "\"cache\"".to_owned()));
        }
        if self.slope_speed_rule != default.slope_speed_rule {
            differing.push((
                "slope_speed_rule",
                format!("\"{}\"", self.slope_speed_rule.name()),
            ));
        }
        let floats = [
            ("slide_speed", self.slide_speed, default.slide_speed),
            ("body_friction", self.body_friction, default.body_friction),
            ("wall_friction", self.wall_friction, default.wall_friction),
        ];
        for (name, value, default) in floats {
            if value.to_bits() != default.to_bits() {
                differing.push((name, format!("{value:?}")));
            }
        }
        differing
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_is_physics_default_and_differences_are_named() {
        let physics = crate::physics::PhysicsParams::default();
        assert_eq!(
            (
                physics.slide_speed,
                physics.body_friction,
                physics.wall_friction
            ),
            (0.5, 0.7 * 0.7, 0.7 * 0.1)
        );
        assert!(ModelChoices::default().non_default().is_empty());
        let choices = ModelChoices {
            slide_rest: SlideRest::Cache,
            slope_speed_rule: SlopeSpeedRule::Continuous,
            slide_speed: 0.3,
            body_friction: 0.2,
            wall_friction: 0.0,
        };
        assert_eq!(
            choices.non_default(),
            [
                ("slide_rest", "\"cache\"".to_owned()),
                ("slope_speed_rule", "\"continuous\"".to_owned()),
                ("slide_speed", "0.3".to_owned()),
                ("body_friction", "0.2".to_owned()),
                ("wall_friction", "0.0".to_owned()),
            ]
        );
        // An explicit 0.49 is not ARGoS's 0.7 × 0.7 (one ulp apart): not the default.
        let explicit = ModelChoices {
            body_friction: 0.49,
            ..ModelChoices::default()
        };
        assert_eq!(explicit.non_default().len(), 1);
    }
}
