//! The four sensor kinds of a foot-bot (MODEL.md §4), as pure geometry on a [`Scene`]:
//! light (24), proximity (24), motor ground (4) and LiDAR (8 sectors). Every value is
//! normalised to [0, 1]; there is no noise.
//!
//! Angles are counter-clockwise from the robot's front. [`sense`] is called for every
//! robot at every tick, so it allocates nothing and prefilters entities by distance
//! before any ray test.

mod geometry;
mod ground;
mod lidar;
mod light;
mod proximity;

use crate::arena::LIGHTS;
use crate::body::{Point, Pose};
use geometry::BodyFrame;

pub use ground::GROUND_SENSOR_POSITIONS;
pub use lidar::{LIDAR_RANGE, LIDAR_RAY_SPACING, lidar_ray_angle};
pub use light::{LIGHT_NEIGHBOURS, LIGHT_RANGE};
pub use proximity::{PROXIMITY_RANGE, PROXIMITY_SATURATION_DISTANCE, proximity_value};

/// Sensors on each of the two rings, light and proximity (ARGoS foot-bot: 24 each).
pub const RING_SIZE: usize = 24;
/// Motor ground sensors under the body (ARGoS foot-bot: 4).
pub const GROUND_SENSORS: usize = 4;
/// LiDAR sectors fed to the controller **[SPEC decision]**: 8 of 45°.
pub const LIDAR_SECTORS: usize = 8;
/// LiDAR rays, one every 5° **[SPEC decision]**.
pub const LIDAR_RAYS: usize = 72;
/// Length of the controller's input vector (MODEL.md §6): light, proximity, ground, LiDAR.
pub const INPUT_COUNT: usize = 2 * RING_SIZE + GROUND_SENSORS + LIDAR_SECTORS;

/// Angle between neighbouring ring sensors, radians (ARGoS foot-bot: 15°).
pub const RING_SPACING: f64 = std::f64::consts::PI / 12.0;
/// Angle of ring sensor 0, radians (ARGoS foot-bot: 7.5°, half a spacing off the front).
pub const RING_FIRST_ANGLE: f64 = std::f64::consts::PI / 24.0;

/// Angle of ring sensor `i` (light or proximity), radians counter-clockwise from the
/// front: 7.5° + 15°·i.
pub fn ring_angle(i: usize) -> f64 {
    RING_FIRST_ANGLE + RING_SPACING * i as f64
}

/// What one foot-bot senses at one tick; all values in [0, 1].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct SensorReadings {
    /// Light ring, sensor i at [`ring_angle`]`(i)`.
    pub light: [f64; RING_SIZE],
    /// Proximity ring, sensor i at [`ring_angle`]`(i)`.
    pub proximity: [f64; RING_SIZE],
    /// Floor grey level under the points [`GROUND_SENSOR_POSITIONS`].
    pub ground: [f64; GROUND_SENSORS],
    /// LiDAR sector k looks at 45°·k (sector 0 ahead, sector 2 to the left).
    pub lidar: [f64; LIDAR_SECTORS],
}

impl SensorReadings {
    /// The controller's inputs in MODEL.md §6 order
    /// ([`controller::network::input_vector`]).
    pub fn to_inputs(&self) -> [f64; INPUT_COUNT] {
        controller::network::input_vector(&self.light, &self.proximity, &self.ground, &self.lidar)
    }
}

/// The scene as the sensors see it: every robot's pose and gripper disc, and the centres
/// of the objects currently in the arena.
#[derive(Clone, Copy, Debug)]
pub struct Scene<'a> {
    /// Every robot's pose, the sensing one included.
    pub robots: &'a [Pose],
    /// Every robot's gripper-disc centre ([`Pose::gripper_centre`]), in robot order: the
    /// rays of the other robots see it (MODEL.md §4).
    pub grippers: &'a [Point],
    /// Centres of the objects in the arena.
    pub objects: &'a [Point],
}

/// The gripper-disc centres of `robots`, in order, for [`Scene::grippers`].
pub fn gripper_centres(robots: &[Pose]) -> Vec<Point> {
    robots.iter().map(Pose::gripper_centre).collect()
}

/// Sense for robot `me` (an index into `scene.robots`); writes every value of `out`.
/// If `scan` is given, also writes the 72 LiDAR ray ranges for a
/// `sensor_msgs/LaserScan`: ray m at 5°·m, in metres from the body surface,
/// `f64::INFINITY` when nothing is within [`LIDAR_RANGE`].
///
/// # Panics
/// If `me` is not an index of `scene.robots`, or `scene.grippers` is shorter.
pub fn sense(
    scene: &Scene,
    me: usize,
    out: &mut SensorReadings,
    scan: Option<&mut [f64; LIDAR_RAYS]>,
) {
    let frame = BodyFrame::new(scene.robots[me]);
    light::sense(scene, me, &frame, &LIGHTS, &mut out.light);
    proximity::sense(scene, me, &frame, &mut out.proximity);
    ground::sense(&frame, &mut out.ground);
    lidar::sense(scene, me, &frame, &mut out.lidar, scan);
}

/// The 72 LiDAR ray ranges of robot `me` alone, as [`sense`] writes them into its
/// `scan` (the other sensors are not computed).
///
/// # Panics
/// If `me` is not an index of `scene.robots`, or `scene.grippers` is shorter.
pub fn lidar_scan(scene: &Scene, me: usize) -> [f64; LIDAR_RAYS] {
    let frame = BodyFrame::new(scene.robots[me]);
    let mut sectors = [0.0; LIDAR_SECTORS];
    let mut scan = [f64::INFINITY; LIDAR_RAYS];
    lidar::sense(scene, me, &frame, &mut sectors, Some(&mut scan));
    scan
}

#[cfg(test)]
mod tests;
