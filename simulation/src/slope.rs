//! The slope's rules (MODEL.md §2–3): robots are slowed uphill and sped up downhill;
//! objects slide down by themselves (see [`crate::physics::OBJECT_SLIDE_VELOCITY`]).

use crate::arena::Area;
use crate::body::Pose;

/// Where an object that slides off the slope into the cache comes to rest: a reading
/// the paper leaves open (docs/MODEL.md, "The model's open choices", measures it).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum SlideRest {
    /// Where the floor friction stops it, within ~1 cm of the slope's foot, at the
    /// cache's top edge **[MODEL.md §2 decision: the slide ends where the slope does]**.
    #[default]
    Edge,
    /// At a uniformly random free spot of the cache, as the collectors' objects start
    /// in their own task (it stays where it slid if no spot is free).
    Cache,
}

impl SlideRest {
    /// Whether this is the default reading ([`SlideRest::Edge`]).
    pub fn is_edge(&self) -> bool {
        *self == SlideRest::Edge
    }
}

/// How the slope's speed rule reads the heading: the paper says robots are slowed to
/// 0.2 "when moving uphill" and sped up to 1.5 "when moving downhill", which leaves
/// open what a heading across the slope at an angle gets (docs/MODEL.md, "The model's open
/// choices", measures it).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum SlopeSpeedRule {
    /// The sign of the heading's uphill component u = sin θ picks the factor: 0.2 if
    /// u > 0, 1.5 if u < 0, 1 if u = 0 **[MODEL.md §3 decision]**.
    #[default]
    Sign,
    /// The factor scales with u = sin θ: u·0.2 + (1 − u)·1 if u ≥ 0, and
    /// |u|·1.5 + (1 − |u|)·1 if u < 0 — linear between 1 across the slope and the
    /// paper's factors straight up (u = 1: exactly 0.2) and down (u = −1: exactly 1.5),
    /// where it agrees with [`SlopeSpeedRule::Sign`].
    Continuous,
}

impl SlopeSpeedRule {
    /// Whether this is the default reading ([`SlopeSpeedRule::Sign`]).
    pub fn is_sign(&self) -> bool {
        *self == SlopeSpeedRule::Sign
    }

    /// The name used in experiment files and on the command line.
    pub const fn name(self) -> &'static str {
        match self {
            SlopeSpeedRule::Sign => "sign",
            SlopeSpeedRule::Continuous => "continuous",
        }
    }
}

/// Wheel-speed factor on the slope when heading uphill (+y), paper: 0.2.
pub const UPHILL_SPEED_FACTOR: f64 = 0.2;
/// Wheel-speed factor on the slope when heading downhill (−y), paper: 1.5.
pub const DOWNHILL_SPEED_FACTOR: f64 = 1.5;

/// The factor both wheel speeds are multiplied by for a robot at `pose` under `rule`:
/// with [`SlopeSpeedRule::Sign`] 0.2 on the slope heading uphill, 1.5 heading downhill,
/// 1 when the heading has no y component; with [`SlopeSpeedRule::Continuous`] scaled
/// with the heading's uphill component between those. 1 off the slope.
pub fn wheel_speed_factor(pose: Pose, rule: SlopeSpeedRule) -> f64 {
    if Area::at(pose.y) != Area::Slope {
        return 1.0;
    }
    let uphill = libm::sin(pose.heading);
    match rule {
        SlopeSpeedRule::Sign => {
            if uphill > 0.0 {
                UPHILL_SPEED_FACTOR
            } else if uphill < 0.0 {
                DOWNHILL_SPEED_FACTOR
            } else {
                1.0
            }
        }
        SlopeSpeedRule::Continuous => {
            let (share, factor) = if uphill >= 0.0 {
                (uphill, UPHILL_SPEED_FACTOR)
            } else {
                (-uphill, DOWNHILL_SPEED_FACTOR)
            };
            share * factor + (1.0 - share)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    const SIGN: SlopeSpeedRule = SlopeSpeedRule::Sign;

    #[test]
    fn factor_depends_on_area_and_heading() {
        let on_slope = |heading| Pose {
            x: 1.0,
            y: 3.0,
            heading,
        };
        assert_eq!(wheel_speed_factor(on_slope(FRAC_PI_2), SIGN), 0.2);
        assert_eq!(wheel_speed_factor(on_slope(-FRAC_PI_2), SIGN), 1.5);
        assert_eq!(
            wheel_speed_factor(on_slope(0.3), SIGN),
            0.2,
            "any uphill component counts"
        );
        assert_eq!(wheel_speed_factor(on_slope(0.0), SIGN), 1.0);
        assert_eq!(
            wheel_speed_factor(
                Pose {
                    x: 1.0,
                    y: 5.5,
                    heading: FRAC_PI_2
                },
                SIGN
            ),
            1.0,
            "source is flat"
        );
        assert_eq!(
            wheel_speed_factor(
                Pose {
                    x: 1.0,
                    y: 1.5,
                    heading: -FRAC_PI_2
                },
                SIGN
            ),
            1.0,
            "cache is flat"
        );
    }

    #[test]
    fn the_continuous_rule_scales_with_the_uphill_component_and_agrees_straight_up_and_down() {
        let on_slope = |heading| Pose {
            x: 1.0,
            y: 3.0,
            heading,
        };
        let continuous =
            |heading| wheel_speed_factor(on_slope(heading), SlopeSpeedRule::Continuous);
        // Straight up and down: exactly the sign rule's factors.
        for heading in [FRAC_PI_2, -FRAC_PI_2] {
            assert_eq!(
                continuous(heading),
                wheel_speed_factor(on_slope(heading), SIGN)
            );
        }
        assert_eq!(continuous(FRAC_PI_2), 0.2);
        assert_eq!(continuous(-FRAC_PI_2), 1.5);
        // Across the slope: 1, as the sign rule.
        assert_eq!(continuous(0.0), 1.0);
        // 30° uphill: u = 1/2, halfway between 1 and 0.2; 30° downhill: halfway to 1.5.
        let thirty = std::f64::consts::FRAC_PI_6;
        assert!(
            (continuous(thirty) - 0.6).abs() < 1e-12,
            "{}",
            continuous(thirty)
        );
        assert!(
            (continuous(-thirty) - 1.25).abs() < 1e-12,
            "{}",
            continuous(-thirty)
        );
        // The sign rule gives the full factor at any angle.
        assert_eq!(wheel_speed_factor(on_slope(thirty), SIGN), 0.2);
        // Off the slope the rule does not matter.
        let cache = Pose {
            x: 1.0,
            y: 1.5,
            heading: thirty,
        };
        assert_eq!(wheel_speed_factor(cache, SlopeSpeedRule::Continuous), 1.0);
    }
}
