//! The few pieces of plane geometry the sensors need: a robot's body frame, rays against
//! discs and against the arena's walls, and a segment against a disc.
//!
//! Every entity is a disc in the floor plane (robots, their gripper discs and objects)
//! and the arena is the box `[0, width] × [0, length]`. All sensor rays of a foot-bot are
//! radial: a ray that leaves the body surface at angle θ lies on the line from the centre
//! at angle θ. So a ray is handled as starting at the centre, and `start` (the body
//! radius) is where it really begins.
//!
//! Every query answers as Chipmunk's segment queries do, through which ARGoS casts every
//! ray (MODEL.md §4, "ray queries"): a shape is hit only where the segment *enters* it at
//! or after its start, so a body that already contains the start is not hit, and the
//! ray goes on to whatever lies beyond.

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
/// enters the disc of `radius` centred at `centre` (relative to the ray's origin);
/// `None` if the ray misses it, if the disc lies behind `start`, or if the point at
/// `start` is already inside the disc (Chipmunk's circle query keeps only an entry at or
/// after the segment's start). A grazing (tangent) ray counts as a hit.
#[inline]
pub(crate) fn ray_disc(centre: Vec2, dir: Vec2, radius: f64, start: f64) -> Option<f64> {
    let along = centre.dot(dir);
    let across = centre.cross(dir);
    let half_chord_sq = radius * radius - across * across;
    if half_chord_sq < 0.0 {
        return None;
    }
    let entry = along - half_chord_sq.sqrt();
    if entry < start {
        return None;
    }
    Some(entry - start)
}

/// Distance from `start` along the ray `t ↦ origin + t·dir` (`dir` a unit vector) to the
/// first inner face of the walls of the box `[0, width] × [0, length]` that it meets;
/// infinite if none. A wall whose face lies before `start` (the ray starts inside that
/// wall, as a robot pressed into it does) is not hit: Chipmunk's box query ignores a face
/// whose outside the segment does not start on.
#[inline]
pub(crate) fn ray_walls(origin: Vec2, dir: Vec2, start: f64, width: f64, length: f64) -> f64 {
    let face = |exit: f64| {
        if exit < start {
            f64::INFINITY
        } else {
            exit - start
        }
    };
    nearer(
        face(axis_exit(origin.x, dir.x, width)),
        face(axis_exit(origin.y, dir.y, length)),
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
    /// Corners of the segment's bounding box (smallest and largest x and y).
    low: Vec2,
    high: Vec2,
}

/// How far beyond a disc's rim [`Segment::may_enter`] still looks, metres: far more
/// than [`Segment::enters_disc`]'s rounding can move an entry point (below 10⁻⁶ m in
/// the arena, where every length is under 7 m), so the cull never drops a disc that
/// the exact test would find entered.
const CULL_MARGIN: f64 = 1e-4;

impl Segment {
    pub fn new(start: Vec2, end: Vec2) -> Self {
        let along = end.sub(start);
        let len_sq = along.norm_squared();
        let inv_len_sq = if len_sq > 0.0 { 1.0 / len_sq } else { 0.0 };
        Segment {
            start,
            along,
            inv_len_sq,
            low: Vec2::new(start.x.min(end.x), start.y.min(end.y)),
            high: Vec2::new(start.x.max(end.x), start.y.max(end.y)),
        }
    }

    /// False if no disc of radius up to `reach` centred at `centre` can be entered by
    /// the segment: the centre lies farther than `reach` (plus [`CULL_MARGIN`]) outside
    /// the segment's bounding box, so no point of the segment is within `reach` of it.
    /// A cheap cull before [`Segment::enters_disc`], which alone decides.
    #[inline]
    pub fn may_enter(&self, centre: Vec2, reach: f64) -> bool {
        let r = reach + CULL_MARGIN;
        centre.x >= self.low.x - r
            && centre.x <= self.high.x + r
            && centre.y >= self.low.y - r
            && centre.y <= self.high.y + r
    }

    /// Whether the segment enters the disc of `radius` centred at `centre`: its line meets
    /// the rim at a parameter t ∈ [0, 1] where it goes in (Chipmunk's circle query). A
    /// segment that starts inside the disc does not enter it; a tangent one does.
    #[inline]
    pub fn enters_disc(&self, centre: Vec2, radius: f64) -> bool {
        if self.inv_len_sq == 0.0 {
            // A point enters nothing (Chipmunk's quadratic has no root then).
            return false;
        }
        let to_centre = centre.sub(self.start);
        // Along the segment (in units of its length) to the point nearest the centre,
        // and the squared distance left between that point and the centre.
        let nearest_t = to_centre.dot(self.along) * self.inv_len_sq;
        let miss_sq = to_centre.norm_squared() - nearest_t * to_centre.dot(self.along);
        let half_chord_sq = (radius * radius - miss_sq) * self.inv_len_sq;
        if half_chord_sq < 0.0 {
            return false;
        }
        let entry = nearest_t - half_chord_sq.sqrt();
        (0.0..=1.0).contains(&entry)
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
    fn a_ray_starting_inside_a_disc_does_not_hit_it() {
        // Disc of radius 1 at 0.5 ahead: the start point 0.2 lies inside it, and Chipmunk
        // keeps only an entry at or after the start.
        assert_eq!(
            ray_disc(Vec2::new(0.5, 0.0), Vec2::new(1.0, 0.0), 1.0, 0.2),
            None
        );
        // A start exactly on the rim enters at once.
        assert_eq!(
            ray_disc(Vec2::new(1.25, 0.0), Vec2::new(1.0, 0.0), 1.0, 0.25),
            Some(0.0)
        );
    }

    #[test]
    fn rays_meet_the_nearest_wall_face_ahead() {
        // From (0.5, 1) in the 2 × 6 box: +x reaches x = 2 after 1.5, −y reaches y = 0
        // after 1, +y reaches y = 6 after 5; measured from a start 0.1 along the ray.
        let o = Vec2::new(0.5, 1.0);
        assert_eq!(ray_walls(o, Vec2::new(1.0, 0.0), 0.0, 2.0, 6.0), 1.5);
        assert_eq!(ray_walls(o, Vec2::new(0.0, -1.0), 0.0, 2.0, 6.0), 1.0);
        assert_eq!(ray_walls(o, Vec2::new(0.0, 1.0), 0.1, 2.0, 6.0), 4.9);
        // Diagonal (0.6, 0.8): x = 2 at 1.5 / 0.6 = 2.5, y = 6 at 5 / 0.8 = 6.25 → 2.5.
        assert!((ray_walls(o, Vec2::new(0.6, 0.8), 0.0, 2.0, 6.0) - 2.5).abs() < 1e-12);
    }

    #[test]
    fn a_ray_starting_inside_a_wall_passes_it_by() {
        // Centre 0.08 from the wall x = 0 and a start 0.085 out along −x: the start is
        // 5 mm inside the wall, which is therefore not hit; nothing else lies that way.
        let o = Vec2::new(0.08, 3.0);
        assert_eq!(
            ray_walls(o, Vec2::new(-1.0, 0.0), 0.085, 2.0, 6.0),
            f64::INFINITY
        );
        // Pointing out and a little down near the corner (0.08, 0.1): the ray starts
        // inside the wall x = 0 (it would meet it after 0.08 / 0.96 < 0.085) but still
        // meets the wall y = 0 ahead, after 0.1 / 0.28 from the centre.
        let dir = Vec2::new(-0.96, -0.28);
        let hit = ray_walls(Vec2::new(0.08, 0.1), dir, 0.085, 2.0, 6.0);
        assert!((hit - (0.1 / 0.28 - 0.085)).abs() < 1e-12, "{hit}");
        // The same ray from a centre clear of x = 0 meets x = 0 first.
        let clear = ray_walls(Vec2::new(0.2, 0.1), dir, 0.085, 2.0, 6.0);
        assert!((clear - (0.2 / 0.96 - 0.085)).abs() < 1e-12, "{clear}");
    }

    #[test]
    fn a_segment_enters_a_disc_only_where_its_line_goes_in() {
        let seg = Segment::new(Vec2::new(0.0, 0.0), Vec2::new(10.0, 0.0));
        // Centre 0.5 off the segment's middle, radius 1: enters.
        assert!(seg.enters_disc(Vec2::new(5.0, 0.5), 1.0));
        // Centre 1.5 off: misses.
        assert!(!seg.enters_disc(Vec2::new(5.0, 1.5), 1.0));
        // A disc beyond the end (10, 0), entered at 10.5 or 10.1: not within the segment.
        assert!(!seg.enters_disc(Vec2::new(11.5, 0.0), 1.0));
        assert!(!seg.enters_disc(Vec2::new(11.5, 0.0), 1.4));
        // Entered at 9.5, before the end: enters, though the segment ends inside it.
        assert!(seg.enters_disc(Vec2::new(10.5, 0.0), 1.0));
        // Exactly tangent (distance 1 = radius): Chipmunk's root is real, so it counts.
        assert!(seg.enters_disc(Vec2::new(5.0, 1.0), 1.0));
        // A segment that starts inside the disc never enters it.
        assert!(!seg.enters_disc(Vec2::new(0.5, 0.0), 1.0));
        // A segment of length 0 enters nothing.
        let point = Segment::new(Vec2::new(1.0, 1.0), Vec2::new(1.0, 1.0));
        assert!(!point.enters_disc(Vec2::new(1.5, 1.0), 0.6));
    }

    proptest! {
        #[test]
        fn the_cull_never_drops_a_disc_the_segment_enters(
            sx in 0.0..2.0f64, sy in 0.0..6.0f64, ex in 0.0..2.0f64, ey in 0.0..6.0f64,
            t in -0.2..1.2f64, off in -0.2..0.2f64, radius in 0.0..0.1f64,
        ) {
            let (start, end) = (Vec2::new(sx, sy), Vec2::new(ex, ey));
            let seg = Segment::new(start, end);
            // A centre near the segment's line, at parameter t and `off` across it.
            let along = end.sub(start);
            let len = along.norm_squared().sqrt().max(1e-12);
            let centre = Vec2::new(
                sx + t * along.x - off * along.y / len,
                sy + t * along.y + off * along.x / len,
            );
            if seg.enters_disc(centre, radius) {
                prop_assert!(seg.may_enter(centre, radius));
            }
        }

        #[test]
        fn the_cull_keeps_grazing_discs(
            sx in 0.0..2.0f64, sy in 0.0..6.0f64, ex in 0.0..2.0f64, ey in 0.0..6.0f64,
            t in 0.0..1.0f64, radius in 0.001..0.1f64, side in prop::bool::ANY,
        ) {
            // A disc whose rim just touches the segment at parameter t.
            let (start, end) = (Vec2::new(sx, sy), Vec2::new(ex, ey));
            let along = end.sub(start);
            let len = along.norm_squared().sqrt();
            prop_assume!(len > 1e-9);
            let off = if side { radius } else { -radius };
            let centre = Vec2::new(
                sx + t * along.x - off * along.y / len,
                sy + t * along.y + off * along.x / len,
            );
            let seg = Segment::new(start, end);
            prop_assert!(seg.may_enter(centre, radius));
        }
    }

    #[test]
    fn the_cull_drops_discs_far_from_the_segment() {
        let seg = Segment::new(Vec2::new(0.0, 0.0), Vec2::new(1.0, 1.0));
        assert!(seg.may_enter(Vec2::new(0.5, 0.5), 0.1));
        assert!(seg.may_enter(Vec2::new(1.05, 0.5), 0.1));
        assert!(!seg.may_enter(Vec2::new(1.2, 0.5), 0.1));
        assert!(!seg.may_enter(Vec2::new(0.5, -0.2), 0.1));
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
