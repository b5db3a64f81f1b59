//! Differential drive: wheel speeds ↔ a body velocity (`geometry_msgs/Twist`).
//!
//! A robot with wheels `wheel_distance` apart moving its right and left wheels
//! at v_r and v_l goes forward at v = (v_r + v_l) / 2 and turns at
//! ω = (v_r − v_l) / wheel_distance (counter-clockwise positive); conversely
//! v_r = v + ω·wheel_distance/2 and v_l = v − ω·wheel_distance/2. The foot-bot's
//! wheels are [`FOOT_BOT_WHEEL_DISTANCE`] apart.

use msgs::geometry_msgs::{Twist, Vector3};

use crate::WheelSpeeds;

/// Distance between the foot-bot's wheels, metres (ARGoS: 0.14).
pub const FOOT_BOT_WHEEL_DISTANCE: f64 = 0.14;

/// A wheel distance that is not a positive finite number of metres.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the wheel distance must be a positive number of metres, got {0}")]
pub struct WheelDistanceError(pub f64);

/// A differential drive of a given wheel distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DifferentialDrive {
    wheel_distance: f64,
}

impl DifferentialDrive {
    /// The foot-bot's drive.
    pub const FOOT_BOT: Self = Self {
        wheel_distance: FOOT_BOT_WHEEL_DISTANCE,
    };

    /// A drive whose wheels are `wheel_distance` metres apart.
    pub fn new(wheel_distance: f64) -> Result<Self, WheelDistanceError> {
        if wheel_distance.is_finite() && wheel_distance > 0.0 {
            Ok(Self { wheel_distance })
        } else {
            Err(WheelDistanceError(wheel_distance))
        }
    }

    /// Distance between the wheels, metres.
    pub fn wheel_distance(&self) -> f64 {
        self.wheel_distance
    }

    /// The body velocity of `speeds`: `linear.x` = v, `angular.z` = ω, the rest 0.
    pub fn twist(&self, speeds: WheelSpeeds) -> Twist {
        Twist {
            linear: Vector3 {
                x: (speeds.right + speeds.left) / 2.0,
                y: 0.0,
                z: 0.0,
            },
            angular: Vector3 {
                x: 0.0,
                y: 0.0,
                z: (speeds.right - speeds.left) / self.wheel_distance,
            },
        }
    }

    /// The wheel speeds that give `twist`'s forward speed (`linear.x`) and turn
    /// rate (`angular.z`); a differential drive cannot follow the other
    /// components, which are ignored.
    pub fn wheel_speeds(&self, twist: &Twist) -> WheelSpeeds {
        let (v, omega) = (twist.linear.x, twist.angular.z);
        let half = omega * self.wheel_distance / 2.0;
        WheelSpeeds {
            right: v + half,
            left: v - half,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn the_foot_bots_twist_is_the_papers() {
        // v_r = 0.3, v_l = 0.1: v = 0.2 m/s, ω = 0.2 / 0.14 rad/s counter-clockwise.
        let twist = DifferentialDrive::FOOT_BOT.twist(WheelSpeeds {
            right: 0.3,
            left: 0.1,
        });
        assert!((twist.linear.x - 0.2).abs() < 1e-15);
        assert!((twist.angular.z - 0.2 / 0.14).abs() < 1e-12);
        assert_eq!((twist.linear.y, twist.angular.x), (0.0, 0.0));
    }

    #[test]
    fn another_robots_wheel_distance() {
        let drive = DifferentialDrive::new(0.5).unwrap();
        // Turning on the spot at 1 rad/s: wheels at ±0.25 m/s.
        let twist = Twist {
            angular: Vector3 {
                x: 0.0,
                y: 0.0,
                z: 1.0,
            },
            ..Twist::default()
        };
        assert_eq!(
            drive.wheel_speeds(&twist),
            WheelSpeeds {
                right: 0.25,
                left: -0.25
            }
        );
        for bad in [0.0, -0.14, f64::NAN, f64::INFINITY] {
            assert!(DifferentialDrive::new(bad).is_err());
        }
    }

    proptest! {
        #[test]
        fn wheels_to_twist_and_back(right in -1.0..1.0f64, left in -1.0..1.0f64, d in 0.05..1.0f64) {
            let drive = DifferentialDrive::new(d).unwrap();
            let back = drive.wheel_speeds(&drive.twist(WheelSpeeds { right, left }));
            prop_assert!((back.right - right).abs() < 1e-12 && (back.left - left).abs() < 1e-12);
        }
    }
}
