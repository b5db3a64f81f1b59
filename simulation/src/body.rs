//! Dimensions and masses of the two kinds of bodies: foot-bots and objects (MODEL.md §2–3).

/// Foot-bot body radius, metres (ARGoS `plugins/robots/foot-bot`: 0.085036758).
pub const ROBOT_RADIUS: f64 = 0.085036758;
/// Foot-bot body height, metres (ARGoS: 0.146899733). Blocks light lines below it.
pub const ROBOT_HEIGHT: f64 = 0.146899733;
/// Foot-bot mass, kg (ARGoS dynamics2d: 1.6).
pub const ROBOT_MASS: f64 = 1.6;
/// Distance between the two wheels, metres (ARGoS: 0.14).
pub const WHEEL_DISTANCE: f64 = 0.14;
/// Radius of the foot-bot's gripper disc, metres (ARGoS dynamics2d foot-bot: a circle of
/// `0.01f` on the gripper body, `dynamics2d_footbot_model.cpp`; the single-precision
/// literal's value, as ARGoS computes with it). It is a sensor shape, so contacts ignore
/// it, but every ray query sees it (MODEL.md §4).
pub const GRIPPER_RADIUS: f64 = 0.01_f32 as f64;
/// Distance of the gripper disc's centre ahead of the robot's centre, metres (ARGoS: the
/// shape's offset `cpv(FOOTBOT_RADIUS, 0)` on the gripper body, `FOOTBOT_RADIUS` being
/// the single-precision `0.085036758f`; the body turns with the turret, which the task
/// never turns, so the disc stays on the heading).
pub const GRIPPER_OFFSET: f64 = ROBOT_RADIUS as f32 as f64;
/// Highest wheel speed a command may ask for, m/s (paper: speed 0..1 m/s).
pub const MAX_WHEEL_SPEED: f64 = 1.0;

/// Object (cylinder) radius, metres (paper: 0.05).
pub const OBJECT_RADIUS: f64 = 0.05;
/// Object height, metres (paper: 0.08). Blocks light lines below it; under the LiDAR plane.
pub const OBJECT_HEIGHT: f64 = 0.08;
/// Object mass, kg (paper: 0.1).
pub const OBJECT_MASS: f64 = 0.1;
/// Number of objects in the arena (paper: M = 10).
pub const OBJECT_COUNT: usize = 10;

/// A robot's pose on the floor: centre (x, y) in metres and heading in radians,
/// counter-clockwise from +x.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// Centre, metres.
    pub x: f64,
    /// Centre, metres.
    pub y: f64,
    /// Heading, radians, counter-clockwise from +x.
    pub heading: f64,
}

impl Pose {
    /// Centre of the robot's gripper disc: [`GRIPPER_OFFSET`] ahead along the heading.
    pub fn gripper_centre(&self) -> Point {
        let (sin, cos) = libm::sincos(self.heading);
        Point {
            x: self.x + GRIPPER_OFFSET * cos,
            y: self.y + GRIPPER_OFFSET * sin,
        }
    }
}

/// A point on the floor, metres (an object's centre).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Point {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
}
