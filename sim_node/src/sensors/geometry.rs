//! The few pieces of plane geometry the sensors need: a robot's body frame, rays against
//! discs and against the inside of the arena's box, and a segment against a disc.
//!
//! Every entity is a disc in the floor plane (robots and objects) and the arena is the
//! box `[0, width] × [0, length]`. All sensor rays of a foot-bot are radial: a ray that
//! leaves the body surface at angle θ lies on the line from the centre at angle θ. So a
//! ray is handled as starting at the centre, and `start` (the body radius) is where it
//! really begins.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use crate::body::{Point, Pose};

/// A vector (or point) in the floor plane, metres.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct Vec2 {
    pub x: f64,
    pub y: f64,
}

impl Vec2 {
    pub const fn new(x: f64, y: f64) -> Self {
        Vec2 { x, y }
    }

    /// The unit vector at `angle` radians counter-clockwise from +x.
    pub fn unit(angle: f64) -> Self {
        let (s, c) = libm::sincos(angle);
        Vec2 { x: c, y: s }
    }

    pub fn dot(self, o: Vec2) -> f64 {
        self.x * o.x + self.y * o.y
    }

    /// The z component of the 3-D cross product `self × o`.
    pub fn cross(self, o: Vec2) -> f64 {
        self.x * o.y - self.y * o.x
    }

    pub fn norm_squared(self) -> f64 {
        self.dot(self)
    }

    pub fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.x - o.x, self.y - o.y)
    }

    pub fn add_scaled(self, o: Vec2, k: f64) -> Vec2 {
        Vec2::new(self.x + k * o.x, self.y + k * o.y)
    }
}

impl From<Point> for Vec2 {
    fn from(p: Point) -> Self {
        Vec2::new(p.x, p.y)
    }
}

/// A robot's body frame: its centre, heading, and the cosine and sine of the heading,
/// computed once per robot and tick (x forward, y to the left).
#[derive(Debug, Clone, Copy)]
pub(crate) struct BodyFrame {
    pub centre: Vec2,
    pub heading: f64,
    cos: f64,
    sin: f64,
}

impl BodyFrame {
    pub fn new(pose: Pose) -> Self {
        let (sin, cos) = libm::sincos(pose.heading);
        BodyFrame {
            centre: Vec2::new(pose.x, pose.y),
            heading: pose.heading,
            cos,
            sin,
        }
    }

    /// A direction given in the body frame, expressed in the world frame.
    pub fn dir_to_world(&self, v: Vec2) -> Vec2 {
        Vec2::new(
            self.cos * v.x - self.sin * v.y,
            self.sin * v.x + self.cos * v.y,
        )
    }

    /// A direction given in the world frame, expressed in the body frame.
    pub fn dir_to_body(&self, v: Vec2) -> Vec2 {
        Vec2::new(
            self.cos * v.x + self.sin * v.y,
            -self.sin * v.x + self.cos * v.y,
        )
    }

    /// A point given in the body frame, expressed in the world frame.
    pub fn point_to_world(&self, p: Vec2) -> Vec2 {
        let v = self.dir_to_world(p);
        Vec2::new(self.centre.x + v.x, self.centre.y + v.y)
    }
}

/// Distance from `start` to where the ray `t ↦ t·dir` (t ≥ `start`, `dir` a unit vector)
/// first meets the disc of `radius` centred at `centre` (relative to the ray's origin);
/// 0 if the point at `start` is already inside the disc, `None` if the ray misses it or
/// the disc lies wholly behind `start`. A grazing (tangent) ray counts as a hit.
#[inline]
pub(crate) fn ray_disc(centre: Vec2, dir: Vec2, radius: f64, start: f64) -> Option<f64> {
    let along = centre.dot(dir);
    let across = centre.cross(dir);
    let half_chord_sq = radius * radius - across * across;
    if half_chord_sq < 0.0 {
        return None;
    }
    let half_chord = half_chord_sq.sqrt();
    if along + half_chord < start {
        return None;
    }
    Some((along - half_chord - start).max(0.0))
}

/// Distance from the point `origin` along the unit vector `dir` to the boundary of the
/// box `[0, width] × [0, length]` seen from inside. For an origin outside the box the
/// result may be negative (the wall is already reached).
#[inline]
pub(crate) fn ray_box_exit(origin: Vec2, dir: Vec2, width: f64, length: f64) -> f64 {
    nearer(
        axis_exit(origin.x, dir.x, width),
        axis_exit(origin.y, dir.y, length),
    )
}

/// Ray parameter at which the coordinate `o + t·d` leaves `[0, extent]` (written with
/// selects rather than branches so that loops over many rays vectorise).
#[inline]
fn axis_exit(o: f64, d: f64, extent: f64) -> f64 {
    let room = if d > 0.0 { extent - o } else { o };
    if d == 0.0 {
        f64::INFINITY
    } else {
        room / d.abs()
    }
}

/// The smaller of two distances, neither of which is NaN (cheaper than `f64::min`,
/// which must handle NaN).
#[inline]
pub(crate) fn nearer(a: f64, b: f64) -> f64 {
    if b < a { b } else { a }
}

/// The segment from `start` to `start + along`, ready to be tested against many discs.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Segment {
    start: Vec2,
    along: Vec2,
    inv_len_sq: f64,
}

impl Segment {
    pub fn new(start: Vec2, end: Vec2) -> Self {
        let along = end.sub(start);
        let len_sq = along.norm_squared();
        let inv_len_sq = if len_sq > 0.0 { 1.0 / len_sq } else { 0.0 };
        Segment {
            start,
            along,
            inv_len_sq,
        }
    }

    /// Whether the segment passes through the open disc of `radius` centred at `centre`
    /// (touching its rim does not count).
    #[inline]
    pub fn crosses_disc(&self, centre: Vec2, radius: f64) -> bool {
        let to_centre = centre.sub(self.start);
        let t = (to_centre.dot(self.along) * self.inv_len_sq).clamp(0.0, 1.0);
        let nearest = self.start.add_scaled(self.along, t);
        centre.sub(nearest).norm_squared() < radius * radius
    }
}

/// An angle within [`PSEUDO_ATAN2_ERROR`] of `atan2(y, x)`, in [−π, π], at a fraction
/// of its cost: for choosing which rays to test, never for a reading. (The polynomial
/// π/4·z − z(|z| − 1)(0.2447 + 0.0663|z|) for atan z on [−1, 1], Rajan et al. 2006.)
#[inline]
pub(crate) fn pseudo_atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    if ax == 0.0 && ay == 0.0 {
        return 0.0;
    }
    let z = if ay <= ax { ay / ax } else { ax / ay };
    let atan_z = FRAC_PI_4 * z - z * (z - 1.0) * (0.2447 + 0.0663 * z);
    let first_octant = if ay <= ax { atan_z } else { FRAC_PI_2 - atan_z };
    let half = if x < 0.0 {
        PI - first_octant
    } else {
        first_octant
    };
    if y < 0.0 { -half } else { half }
}

/// Largest error of [`pseudo_atan2`], radians (the polynomial's 0.0015 rounded up).
pub(crate) const PSEUDO_ATAN2_ERROR: f64 = 0.002;

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn a_ray_through_the_middle_of_a_disc_stops_at_its_rim() {
        // Disc of radius 1 centred 5 m ahead: entered at t = 4; measured from start 0.5: 3.5.
        assert_eq!(
            ray_disc(Vec2::new(5.0, 0.0), Vec2::new(1.0, 0.0), 1.0, 0.5),
            Some(3.5)
        );
    }

    #[test]
    fn an_off_centre_ray_meets_the_disc_at_the_chord() {
        // Centre (4, 3), radius 5 → along 4, across 3, half chord √(25 − 9) = 4:
        // entry at t = 4 − 4 = 0 → from start 0 the hit is at 0.
        assert_eq!(
            ray_disc(Vec2::new(4.0, 3.0), Vec2::new(1.0, 0.0), 5.0, 0.0),
            Some(0.0)
        );
        // Centre (8, 3), radius 5: entry at 8 − 4 = 4.
        assert_eq!(
            ray_disc(Vec2::new(8.0, 3.0), Vec2::new(1.0, 0.0), 5.0, 0.0),
            Some(4.0)
        );
    }

    #[test]
    fn a_ray_misses_a_disc_beside_or_behind_it() {
        // Across distance 2 > radius 1: miss.
        assert_eq!(
            ray_disc(Vec2::new(5.0, 2.0), Vec2::new(1.0, 0.0), 1.0, 0.0),
            None
        );
        // Disc centred 5 m behind: its far rim is at t = −4 < start 0.
        assert_eq!(
            ray_disc(Vec2::new(-5.0, 0.0), Vec2::new(1.0, 0.0), 1.0, 0.0),
            None
        );
    }

    #[test]
    fn a_ray_starting_inside_a_disc_hits_at_once() {
        // Disc of radius 1 at 0.5 ahead: the start point 0.2 lies inside it.
        assert_eq!(
            ray_disc(Vec2::new(0.5, 0.0), Vec2::new(1.0, 0.0), 1.0, 0.2),
            Some(0.0)
        );
    }

    #[test]
    fn rays_leave_the_box_through_the_nearest_wall() {
        // From (0.5, 1) in the 2 × 6 box: +x reaches x = 2 after 1.5, −y reaches y = 0
        // after 1, +y reaches y = 6 after 5.
        let o = Vec2::new(0.5, 1.0);
        assert_eq!(ray_box_exit(o, Vec2::new(1.0, 0.0), 2.0, 6.0), 1.5);
        assert_eq!(ray_box_exit(o, Vec2::new(0.0, -1.0), 2.0, 6.0), 1.0);
        assert_eq!(ray_box_exit(o, Vec2::new(0.0, 1.0), 2.0, 6.0), 5.0);
        // Diagonal (0.6, 0.8): x = 2 at 1.5 / 0.6 = 2.5, y = 6 at 5 / 0.8 = 6.25 → 2.5.
        assert!((ray_box_exit(o, Vec2::new(0.6, 0.8), 2.0, 6.0) - 2.5).abs() < 1e-12);
    }

    #[test]
    fn a_segment_crosses_a_disc_only_if_it_comes_closer_than_the_radius() {
        let seg = Segment::new(Vec2::new(0.0, 0.0), Vec2::new(10.0, 0.0));
        // Centre 0.5 off the segment's middle, radius 1: crosses.
        assert!(seg.crosses_disc(Vec2::new(5.0, 0.5), 1.0));
        // Centre 1.5 off: misses.
        assert!(!seg.crosses_disc(Vec2::new(5.0, 1.5), 1.0));
        // Centre beyond the end (10, 0): nearest point is the end, 1.5 away > 1: misses;
        // 0.5 away: crosses.
        assert!(!seg.crosses_disc(Vec2::new(11.5, 0.0), 1.0));
        assert!(seg.crosses_disc(Vec2::new(10.5, 0.0), 1.0));
        // Exactly tangent (distance 1 = radius): does not count.
        assert!(!seg.crosses_disc(Vec2::new(5.0, 1.0), 1.0));
        // A segment of length 0 is a point.
        let point = Segment::new(Vec2::new(1.0, 1.0), Vec2::new(1.0, 1.0));
        assert!(point.crosses_disc(Vec2::new(1.5, 1.0), 0.6));
        assert!(!point.crosses_disc(Vec2::new(1.5, 1.0), 0.4));
    }

    #[test]
    fn pseudo_atan2_finds_the_quadrant() {
        // Exact on the axes and diagonals: z = 0 gives 0, z = 1 gives π/4.
        assert_eq!(pseudo_atan2(0.0, 1.0), 0.0);
        assert_eq!(pseudo_atan2(1.0, 0.0), FRAC_PI_2);
        assert_eq!(pseudo_atan2(0.0, -1.0), PI);
        assert_eq!(pseudo_atan2(-1.0, 0.0), -FRAC_PI_2);
        assert_eq!(pseudo_atan2(1.0, 1.0), FRAC_PI_4);
        assert_eq!(pseudo_atan2(-1.0, -1.0), -3.0 * FRAC_PI_4);
    }

    proptest! {
        #[test]
        fn pseudo_atan2_stays_within_its_error(y in -10.0..10.0f64, x in -10.0..10.0f64) {
            let exact = y.atan2(x);
            let approx = pseudo_atan2(y, x);
            // Near ±π the two may land on opposite sides of the cut: compare wrapped.
            let diff = (approx - exact).rem_euclid(std::f64::consts::TAU);
            let diff = diff.min(std::f64::consts::TAU - diff);
            prop_assert!(diff <= PSEUDO_ATAN2_ERROR, "{approx} vs {exact}");
        }
    }

    #[test]
    fn the_body_frame_turns_forward_into_the_heading() {
        let f = BodyFrame::new(Pose {
            x: 1.0,
            y: 2.0,
            heading: FRAC_PI_2,
        });
        let fwd = f.dir_to_world(Vec2::new(1.0, 0.0));
        assert!(fwd.x.abs() < 1e-15 && (fwd.y - 1.0).abs() < 1e-15);
        // Point 1 m to the left of a robot facing +y at (1, 2) is (0, 2).
        let left = f.point_to_world(Vec2::new(0.0, 1.0));
        assert!((left.x - 0.0).abs() < 1e-15 && (left.y - 2.0).abs() < 1e-15);
        let back = f.dir_to_body(fwd);
        assert!((back.x - 1.0).abs() < 1e-15 && back.y.abs() < 1e-15);
    }
}
