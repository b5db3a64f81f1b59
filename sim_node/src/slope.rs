//! The slope's rules (SPEC §2–3): robots are slowed uphill and sped up downhill;
//! objects slide down by themselves (see [`crate::physics::OBJECT_SLIDE_VELOCITY`]).

use crate::arena::Area;
use crate::body::Pose;

/// Where an object that slides off the slope into the cache comes to rest: a reading
/// the paper leaves open (issue 10 measures it).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum SlideRest {
    /// Where the floor friction stops it, within ~1 cm of the slope's foot, at the
    /// cache's top edge **[SPEC §2 decision: the slide ends where the slope does]**.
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

/// Wheel-speed factor on the slope when heading uphill (+y), paper: 0.2.
pub const UPHILL_SPEED_FACTOR: f64 = 0.2;
/// Wheel-speed factor on the slope when heading downhill (−y), paper: 1.5.
pub const DOWNHILL_SPEED_FACTOR: f64 = 1.5;

/// The factor both wheel speeds are multiplied by for a robot at `pose`: 0.2 on the
/// slope heading uphill, 1.5 heading downhill, 1 when the heading has no y component
/// or the robot's centre is off the slope.
pub fn wheel_speed_factor(pose: Pose) -> f64 {
    if Area::at(pose.y) != Area::Slope {
        return 1.0;
    }
    let uphill = libm::sin(pose.heading);
    if uphill > 0.0 {
        UPHILL_SPEED_FACTOR
    } else if uphill < 0.0 {
        DOWNHILL_SPEED_FACTOR
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn factor_depends_on_area_and_heading() {
        let on_slope = |heading| Pose {
            x: 1.0,
            y: 3.0,
            heading,
        };
        assert_eq!(wheel_speed_factor(on_slope(FRAC_PI_2)), 0.2);
        assert_eq!(wheel_speed_factor(on_slope(-FRAC_PI_2)), 1.5);
        assert_eq!(
            wheel_speed_factor(on_slope(0.3)),
            0.2,
            "any uphill component counts"
        );
        assert_eq!(wheel_speed_factor(on_slope(0.0)), 1.0);
        assert_eq!(
            wheel_speed_factor(Pose {
                x: 1.0,
                y: 5.5,
                heading: FRAC_PI_2
            }),
            1.0,
            "source is flat"
        );
        assert_eq!(
            wheel_speed_factor(Pose {
                x: 1.0,
                y: 1.5,
                heading: -FRAC_PI_2
            }),
            1.0,
            "cache is flat"
        );
    }
}
