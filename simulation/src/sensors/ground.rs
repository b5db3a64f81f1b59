//! Motor ground sensors (MODEL.md §4): four points under the body reading the floor's grey
//! level.

use super::GROUND_SENSORS;
use super::geometry::{BodyFrame, Vec2};
use crate::arena::floor_grey_at;

/// Where the motor ground sensors sit in the body frame (x forward, y left), metres
/// (ARGoS foot-bot `motor_ground`): front-left, back-left, back-right, front-right.
pub const GROUND_SENSOR_POSITIONS: [[f64; 2]; GROUND_SENSORS] = [
    [0.063, 0.0116],
    [-0.063, 0.0116],
    [-0.063, -0.0116],
    [0.063, -0.0116],
];

/// Writes the floor grey level under each motor ground sensor.
#[cfg_attr(feature = "stage-profile", inline(never))]
pub(super) fn sense(frame: &BodyFrame, out: &mut [f64; GROUND_SENSORS]) {
    for (value, [x, y]) in out.iter_mut().zip(GROUND_SENSOR_POSITIONS) {
        *value = floor_grey_at(frame.point_to_world(Vec2::new(x, y)).y);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arena::Area;
    use crate::body::Pose;
    use std::f64::consts::FRAC_PI_2;

    fn ground_at(x: f64, y: f64, heading: f64) -> [f64; GROUND_SENSORS] {
        let mut out = [f64::NAN; GROUND_SENSORS];
        sense(&BodyFrame::new(Pose { x, y, heading }), &mut out);
        out
    }

    #[test]
    fn all_four_sensors_read_the_area_under_the_robot() {
        // Centres in the middle of each area; the sensors are at most 0.064 m away.
        for (y, area) in [
            (0.5, Area::Target),
            (1.5, Area::Cache),
            (3.5, Area::Slope),
            (5.5, Area::Source),
        ] {
            let g = area.floor_grey();
            assert_eq!(ground_at(1.0, y, 0.3), [g; GROUND_SENSORS], "{area:?}");
        }
    }

    #[test]
    fn a_robot_facing_uphill_across_the_target_cache_boundary() {
        // Facing +y with its centre on y = 1: the front sensors are at y = 1 + 0.063
        // (cache, 1/3), the back ones at y = 1 − 0.063 (target, 0).
        assert_eq!(
            ground_at(1.0, 1.0, FRAC_PI_2),
            [1.0 / 3.0, 0.0, 0.0, 1.0 / 3.0]
        );
    }

    #[test]
    fn a_robot_facing_along_x_across_the_slope_source_boundary() {
        // Facing +x with its centre on y = 5: the left sensors are at y = 5 + 0.0116
        // (source, 1), the right ones at y = 5 − 0.0116 (slope, 2/3).
        assert_eq!(ground_at(1.0, 5.0, 0.0), [1.0, 1.0, 2.0 / 3.0, 2.0 / 3.0]);
    }
}
