//! Dimensions and masses of the two kinds of bodies: foot-bots and objects (MODEL.md §2–3).

/// Foot-bot body radius, metres (ARGoS `plugins/robots/foot-bot`: 0.085036758).
pub const ROBOT_RADIUS: f64 = 0.085036758;
/// Foot-bot body height, metres (ARGoS: 0.146899733). Blocks light lines below it.
pub const ROBOT_HEIGHT: f64 = 0.146899733;
/// Foot-bot mass, kg (ARGoS dynamics2d: 1.6).
pub const ROBOT_MASS: f64 = 1.6;
/// Distance between the two wheels, metres (ARGoS: 0.14).
pub const WHEEL_DISTANCE: f64 = 0.14;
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

/// A point on the floor, metres (an object's centre).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Point {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
}
