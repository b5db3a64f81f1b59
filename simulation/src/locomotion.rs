//! Differential drive (MODEL.md §3): wheel speeds → the body velocity the drive aims at
//! during one tick.

use controller::WheelSpeeds;

use crate::arena::Floor;
use crate::body::{MAX_WHEEL_SPEED, Pose, WHEEL_DISTANCE};
use crate::physics::DriveTarget;
use crate::slope::{SlopeSpeedRule, wheel_speed_factor};

/// The command clamped to the robot's range [0, 1] m/s (MODEL.md §3); NaN becomes 0, so a
/// command from outside (a node over DDS) can never break the physics.
pub fn clamp_command(command: WheelSpeeds) -> WheelSpeeds {
    let clamp = |v: f64| {
        if v.is_nan() {
            0.0
        } else {
            v.clamp(0.0, MAX_WHEEL_SPEED)
        }
    };
    WheelSpeeds {
        left: clamp(command.left),
        right: clamp(command.right),
    }
}

/// The drive target for a robot at `pose` (as at the tick's start) commanded `command`
/// on `floor`: wheel speeds clamped to [0, 1] and scaled by the slope factor of `rule`
/// (on the paper's areas), then v = (v_r + v_l)/2 along the heading and
/// ω = (v_r − v_l)/0.14.
pub fn drive_target(
    pose: Pose,
    command: WheelSpeeds,
    floor: Floor,
    rule: SlopeSpeedRule,
) -> DriveTarget {
    let command = clamp_command(command);
    let factor = match floor {
        Floor::Areas => wheel_speed_factor(pose, rule),
        Floor::Flat => 1.0,
    };
    let (left, right) = (command.left * factor, command.right * factor);
    let speed = (right + left) / 2.0;
    let (sin, cos) = libm::sincos(pose.heading);
    DriveTarget {
        vx: speed * cos,
        vy: speed * sin,
        omega: (right - left) / WHEEL_DISTANCE,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn wheels(left: f64, right: f64) -> WheelSpeeds {
        WheelSpeeds { left, right }
    }

    #[test]
    fn equal_wheels_drive_straight_and_unequal_wheels_turn() {
        let flat = Pose {
            x: 1.0,
            y: 1.5,
            heading: 0.0,
        };
        assert_eq!(
            drive_target(flat, wheels(0.4, 0.4), Floor::Areas, SlopeSpeedRule::Sign),
            DriveTarget {
                vx: 0.4,
                vy: 0.0,
                omega: 0.0
            }
        );
        // v_r = 0.3, v_l = 0.1: v = 0.2, ω = 0.2 / 0.14 rad/s, counter-clockwise.
        let t = drive_target(flat, wheels(0.1, 0.3), Floor::Areas, SlopeSpeedRule::Sign);
        assert!((t.vx - 0.2).abs() < 1e-15 && (t.omega - 0.2 / 0.14).abs() < 1e-12);
    }

    #[test]
    fn commands_are_clamped_to_the_wheel_range() {
        assert_eq!(clamp_command(wheels(-1.0, 2.0)), wheels(0.0, 1.0));
        assert_eq!(clamp_command(wheels(f64::NAN, 0.5)), wheels(0.0, 0.5));
    }

    #[test]
    fn on_the_slope_uphill_is_a_fifth_and_downhill_one_and_a_half() {
        let up = drive_target(
            Pose {
                x: 1.0,
                y: 3.0,
                heading: FRAC_PI_2,
            },
            wheels(1.0, 1.0),
            Floor::Areas,
            SlopeSpeedRule::Sign,
        );
        assert!((up.vy - 0.2).abs() < 1e-12);
        let down = drive_target(
            Pose {
                x: 1.0,
                y: 3.0,
                heading: -FRAC_PI_2,
            },
            wheels(1.0, 1.0),
            Floor::Areas,
            SlopeSpeedRule::Sign,
        );
        assert!((down.vy + 1.5).abs() < 1e-12);
    }
}
