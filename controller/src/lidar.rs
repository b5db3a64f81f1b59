//! The network's 8 LiDAR inputs from a real `sensor_msgs/LaserScan`, of any
//! angle range and ray count, normalised as the simulator's (MODEL.md §4).
//!
//! The simulator's foot-bot has 72 rays, one every 5° counter-clockwise from the
//! front, each measuring from the body's surface up to [`LIDAR_RANGE`] (4 m);
//! sector k (k = 0..8, axis at 45°·k) holds the 9 rays within ±20° of its axis,
//! and reads 1 − d/4 for the nearest distance d among them (0 when nothing is
//! within range). Its `scan` topic gives ranges from the body's centre, the
//! surface distance plus [`FOOT_BOT_RADIUS`].
//!
//! [`LidarFolding::sectors`] does the same with any scan: each ray's angle (in
//! the robot's frame: `angle_min + i·angle_increment + angle_offset`) falls into
//! the sector whose axis is nearest, `[45°·k − 22.5°, 45°·k + 22.5°)` — for the
//! simulator's 72 rays exactly its 9 rays per sector — and its range less the
//! `surface_offset` (the distance from the laser to the robot's surface) is the
//! distance d. Per REP 117, a range that is NaN, `+inf`, or outside
//! `[range_min, range_max]` sees nothing, and `-inf` (too close to measure) is
//! an obstacle at the surface. A sector no ray falls into (a laser with a
//! narrower field of view) reads 0: nothing seen.

use std::f64::consts::{PI, TAU};

use msgs::sensor_msgs::LaserScan;

/// LiDAR sectors of the network.
pub const LIDAR_SECTORS: usize = 8;
/// The LiDAR's range from the body surface, metres (the simulator's).
pub const LIDAR_RANGE: f64 = 4.0;
/// The foot-bot's radius, metres (ARGoS: 0.085036758): what the simulator's
/// `scan` ranges add to the distance from the surface.
pub const FOOT_BOT_RADIUS: f64 = 0.085036758;

/// A settings value that is not a finite number (or, for the surface offset,
/// negative).
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum LidarFoldingError {
    /// The surface offset is negative or not finite.
    #[error("the LiDAR surface offset must be a non-negative number of metres, got {0}")]
    SurfaceOffset(f64),
    /// The angle offset is not finite.
    #[error("the LiDAR angle offset must be a finite number of radians, got {0}")]
    AngleOffset(f64),
}

/// How a scan's rays map onto the robot's 8 sectors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LidarFolding {
    surface_offset: f64,
    angle_offset: f64,
}

impl Default for LidarFolding {
    /// The simulated foot-bot's `scan`: ranges from the centre, ray 0 ahead.
    fn default() -> Self {
        Self {
            surface_offset: FOOT_BOT_RADIUS,
            angle_offset: 0.0,
        }
    }
}

impl LidarFolding {
    /// Rays `surface_offset` metres from the laser to the robot's surface,
    /// turned by `angle_offset` radians (counter-clockwise) from the laser's
    /// frame to the robot's (0 = ahead).
    pub fn new(surface_offset: f64, angle_offset: f64) -> Result<Self, LidarFoldingError> {
        if !(surface_offset.is_finite() && surface_offset >= 0.0) {
            return Err(LidarFoldingError::SurfaceOffset(surface_offset));
        }
        if !angle_offset.is_finite() {
            return Err(LidarFoldingError::AngleOffset(angle_offset));
        }
        Ok(Self {
            surface_offset,
            angle_offset,
        })
    }

    /// The 8 sector inputs of `scan`, each in [0, 1].
    pub fn sectors(&self, scan: &LaserScan) -> [f64; LIDAR_SECTORS] {
        let mut nearest = [LIDAR_RANGE; LIDAR_SECTORS];
        let (min, max) = (f64::from(scan.range_min), f64::from(scan.range_max));
        let start = f64::from(scan.angle_min) + self.angle_offset;
        let step = f64::from(scan.angle_increment);
        for (i, &range) in scan.ranges.iter().enumerate() {
            let range = f64::from(range);
            let distance = if range == f64::NEG_INFINITY {
                0.0
            } else if range.is_finite() && (min..=max).contains(&range) {
                (range - self.surface_offset).max(0.0)
            } else {
                continue;
            };
            let angle = start + step * i as f64;
            if !angle.is_finite() {
                continue;
            }
            let k = sector_of(angle);
            nearest[k] = nearest[k].min(distance);
        }
        nearest.map(|d| 1.0 - d / LIDAR_RANGE)
    }
}

/// The sector whose axis is nearest to `angle` (radians, any turn):
/// `[45°·k − 22.5°, 45°·k + 22.5°)`.
fn sector_of(angle: f64) -> usize {
    let width = TAU / LIDAR_SECTORS as f64;
    let turns = (angle + PI / LIDAR_SECTORS as f64).rem_euclid(TAU);
    ((turns / width) as usize).min(LIDAR_SECTORS - 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scan of `rays` rays from `angle_min` every `increment`, all `range`.
    fn scan(angle_min: f32, increment: f32, rays: usize, range: f32) -> LaserScan {
        LaserScan {
            angle_min,
            angle_max: angle_min + increment * (rays - 1) as f32,
            angle_increment: increment,
            range_min: 0.05,
            range_max: 30.0,
            ranges: vec![range; rays],
            ..LaserScan::default()
        }
    }

    #[test]
    fn the_simulators_72_rays_fall_9_to_a_sector() {
        let step = (PI / 36.0) as f32;
        let folding = LidarFolding::new(0.0, 0.0).unwrap();
        for m in 0..72 {
            let mut one = scan(0.0, step, 72, f32::INFINITY);
            one.ranges[m] = 1.0;
            let sectors = folding.sectors(&one);
            // Ray m belongs to sector round(m / 9), ray 68..71 to sector 0.
            let k = ((m + 4) / 9) % 8;
            for (j, value) in sectors.iter().enumerate() {
                let expected = if j == k { 0.75 } else { 0.0 };
                assert_eq!(*value, expected, "ray {m}, sector {j}");
            }
        }
    }

    #[test]
    fn a_360_ray_laser_from_minus_pi_sees_an_obstacle_on_the_left() {
        // A 1°-resolution laser whose ray 0 points backwards, mounted at the
        // centre of a robot of radius 0.25 m; an obstacle 1.25 m from the laser at
        // +90°, 1 m from the surface.
        let mut s = scan(-PI as f32, (PI / 180.0) as f32, 360, f32::INFINITY);
        s.ranges[270] = 1.25;
        let sectors = LidarFolding::new(0.25, 0.0).unwrap().sectors(&s);
        assert_eq!(sectors, [0.0, 0.0, 0.75, 0.0, 0.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn a_270_degree_laser_leaves_the_back_sector_empty() {
        // Hokuyo-like: 1081 rays over ±135°, everything 2 m away (less the
        // foot-bot's radius).
        let s = scan(
            -135f32.to_radians(),
            (270.0 / 1080.0f32).to_radians(),
            1081,
            2.0,
        );
        let sectors = LidarFolding::default().sectors(&s);
        let seen = 1.0 - (2.0 - FOOT_BOT_RADIUS) / 4.0;
        for (k, value) in sectors.iter().enumerate() {
            let expected = if k == 4 { 0.0 } else { seen };
            assert!((value - expected).abs() < 1e-7, "sector {k}: {value}");
        }
    }

    #[test]
    fn a_laser_mounted_backwards_and_reversed() {
        // Upside-down: angles decrease; turned by π: ray 0 points backwards.
        let mut s = scan(0.0, (-PI / 2.0) as f32, 4, f32::INFINITY);
        s.ranges[1] = 0.5; // at −90° in the laser's frame, +90° in the robot's
        let sectors = LidarFolding::new(0.0, PI).unwrap().sectors(&s);
        assert_eq!(sectors[2], 1.0 - 0.5 / 4.0);
        assert_eq!(sectors.iter().filter(|&&v| v > 0.0).count(), 1);
    }

    #[test]
    fn invalid_ranges_see_nothing_and_minus_infinity_is_touching() {
        let mut s = scan(0.0, (PI / 2.0) as f32, 4, f32::NAN);
        s.ranges[1] = 0.01; // below range_min
        s.ranges[2] = 31.0; // beyond range_max
        s.ranges[3] = f32::NEG_INFINITY;
        let sectors = LidarFolding::new(0.0, 0.0).unwrap().sectors(&s);
        assert_eq!(sectors, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
        // Beyond the 4 m range: nothing either; an empty scan too.
        assert_eq!(
            LidarFolding::default().sectors(&scan(0.0, 0.1, 10, 9.0)),
            [0.0; 8]
        );
        assert_eq!(
            LidarFolding::default().sectors(&LaserScan::default()),
            [0.0; 8]
        );
    }

    #[test]
    fn bad_settings_are_refused() {
        assert!(LidarFolding::new(-0.1, 0.0).is_err());
        assert!(LidarFolding::new(f64::NAN, 0.0).is_err());
        assert!(LidarFolding::new(0.1, f64::INFINITY).is_err());
    }
}
