//! LiDAR (MODEL.md §4, **[decision]**): 72 rays in the plane above the objects, leaving the
//! body surface every 5° and seeing other robots (bodies and gripper discs) and walls, as
//! ARGoS's ray queries see them; folded into 8 sectors of 45°.

use std::f64::consts::PI;
use std::sync::LazyLock;

use super::geometry::{
    BodyFrame, PSEUDO_ATAN2_ERROR, Vec2, nearer, pseudo_atan2, ray_disc, ray_walls,
};
use super::{LIDAR_RAYS, LIDAR_SECTORS, Scene};
use crate::arena::{ARENA_LENGTH, ARENA_WIDTH};
use crate::body::{GRIPPER_OFFSET, GRIPPER_RADIUS, ROBOT_RADIUS};

/// LiDAR range from the body surface, metres **[SPEC decision]**.
pub const LIDAR_RANGE: f64 = 4.0;
/// Angle between neighbouring LiDAR rays, radians **[SPEC decision]**: 5°.
pub const LIDAR_RAY_SPACING: f64 = PI / 36.0;
/// Rays per sector: those within ±20° of the sector's axis **[SPEC decision]**.
const RAYS_PER_SECTOR: usize = LIDAR_RAYS / LIDAR_SECTORS;
/// Rays from a sector's first ray to its axis.
const SECTOR_HALF_WIDTH: usize = RAYS_PER_SECTOR / 2;

/// Angle of LiDAR ray `m`, radians counter-clockwise from the front: 5°·m.
pub fn lidar_ray_angle(m: usize) -> f64 {
    LIDAR_RAY_SPACING * m as f64
}

/// LiDAR ray directions in the body frame.
static RAY_DIRECTIONS: LazyLock<[Vec2; LIDAR_RAYS]> =
    LazyLock::new(|| std::array::from_fn(|m| Vec2::unit(lidar_ray_angle(m))));

/// Writes the 8 sector values of robot `me` and, if asked, the 72 ray ranges (metres
/// from the body surface, infinite when nothing is within range).
pub(super) fn sense(
    scene: &Scene,
    me: usize,
    frame: &BodyFrame,
    sectors: &mut [f64; LIDAR_SECTORS],
    scan: Option<&mut [f64; LIDAR_RAYS]>,
) {
    let rays = &*RAY_DIRECTIONS;
    let robots = robot_hits(scene, me, frame, rays);
    let walls = WallView::new(frame);
    // A robot pressed into a wall has rays that start inside it and pass it by: then the
    // sectors' analytic wall distance does not hold, and every ray is cast.
    let overlapped = walls.overlapped();
    let mut hits = robots;
    if overlapped || scan.is_some() {
        for (hit, &ray) in hits.iter_mut().zip(rays) {
            let dir = frame.dir_to_world(ray);
            let wall = ray_walls(frame.centre, dir, ROBOT_RADIUS, ARENA_WIDTH, ARENA_LENGTH);
            *hit = nearer(*hit, wall);
        }
    }
    for (k, value) in sectors.iter_mut().enumerate() {
        let first = k * RAYS_PER_SECTOR + LIDAR_RAYS - SECTOR_HALF_WIDTH;
        let nearest_in = |per_ray: &[f64; LIDAR_RAYS]| {
            (first..first + RAYS_PER_SECTOR)
                .map(|m| per_ray[m % LIDAR_RAYS])
                .fold(LIDAR_RANGE, nearer)
        };
        let nearest = if overlapped {
            nearest_in(&hits)
        } else {
            nearer(nearest_in(&robots), walls.nearest_in_sector(k, frame, rays))
        };
        *value = 1.0 - nearest / LIDAR_RANGE;
    }
    if let Some(scan) = scan {
        for (out, &d) in scan.iter_mut().zip(&hits) {
            *out = if d <= LIDAR_RANGE { d } else { f64::INFINITY };
        }
    }
}

/// Nearest hit of each ray on another robot's body or gripper disc, metres from the body
/// surface (infinite if none). Only the rays within a robot's angular interval (wide
/// enough for its gripper disc) are tested.
#[cfg_attr(feature = "stage-profile", inline(never))]
fn robot_hits(
    scene: &Scene,
    me: usize,
    frame: &BodyFrame,
    rays: &[Vec2; LIDAR_RAYS],
) -> [f64; LIDAR_RAYS] {
    let mut hits = [f64::INFINITY; LIDAR_RAYS];
    let far = LIDAR_RANGE + ROBOT_RADIUS + ROBOT_REACH;
    for (j, (other, &gripper)) in scene.robots.iter().zip(scene.grippers).enumerate() {
        let rel = Vec2::new(other.x, other.y).sub(frame.centre);
        let dist_sq = rel.norm_squared();
        if j == me || dist_sq > far * far {
            continue;
        }
        let gripper = Vec2::from(gripper).sub(frame.centre);
        let (first, count) = rays_towards(frame.dir_to_body(rel), dist_sq);
        for k in first..first + count {
            // k lies in (−72, 144): one wrap at most (cheaper than `rem_euclid`).
            let m = wrap_ray(k);
            let dir = frame.dir_to_world(rays[m]);
            if let Some(hit) = ray_disc(rel, dir, ROBOT_RADIUS, ROBOT_RADIUS) {
                hits[m] = nearer(hits[m], hit);
            }
            if let Some(hit) = ray_disc(gripper, dir, GRIPPER_RADIUS, ROBOT_RADIUS) {
                hits[m] = nearer(hits[m], hit);
            }
        }
    }
    hits
}

/// Ray index `k` in (−[`LIDAR_RAYS`], 2·[`LIDAR_RAYS`]) brought into [0, [`LIDAR_RAYS`]):
/// `k.rem_euclid(LIDAR_RAYS)` on that range.
#[inline]
fn wrap_ray(k: isize) -> usize {
    let rays = LIDAR_RAYS as isize;
    (if k < 0 {
        k + rays
    } else if k >= rays {
        k - rays
    } else {
        k
    }) as usize
}

/// How far from a robot's centre its body or gripper disc reaches, metres.
const ROBOT_REACH: f64 = GRIPPER_OFFSET + GRIPPER_RADIUS;

/// The four walls seen from a robot's centre, for the sectors: the nearest wall hit of
/// a sector's rays is found analytically, not ray by ray. Along a ray at angle θ to a
/// wall's normal the wall is `distance / cos θ` away, so of a sector's rays the one
/// nearest in angle to the normal meets that wall first; and as the arena is convex, a
/// ray's exit is the nearest of its wall hits.
struct WallView {
    /// Distance from the centre to each wall's line: x = width, y = length, x = 0, y = 0.
    distance: [f64; 4],
    /// Each wall's outward normal, world frame.
    normal: [Vec2; 4],
    /// The (fractional) ray index, in [0, 72), pointing along each wall's normal.
    normal_ray: [f64; 4],
    /// False for a wall surely farther than [`LIDAR_RANGE`] from the body surface
    /// along its normal (by [`WALL_CULL_MARGIN`]): every hit on it is beyond range.
    within_range: [bool; 4],
}

impl WallView {
    /// Whether the robot's body overlaps a wall, so that some rays start inside it.
    fn overlapped(&self) -> bool {
        self.distance.iter().any(|&d| d < ROBOT_RADIUS)
    }

    fn new(frame: &BodyFrame) -> Self {
        let c = frame.centre;
        let rays = LIDAR_RAYS as f64;
        // The +x normal is at −heading in the body frame; the others follow every 90°.
        let base = (-frame.heading / LIDAR_RAY_SPACING).rem_euclid(rays);
        let quarter = rays / 4.0;
        let normal_ray = std::array::from_fn(|w| {
            let r = base + quarter * w as f64;
            if r >= rays { r - rays } else { r }
        });
        let distance = [ARENA_WIDTH - c.x, ARENA_LENGTH - c.y, c.x, c.y];
        WallView {
            distance,
            normal: [
                Vec2::new(1.0, 0.0),
                Vec2::new(0.0, 1.0),
                Vec2::new(-1.0, 0.0),
                Vec2::new(0.0, -1.0),
            ],
            normal_ray,
            within_range: distance.map(|d| d - ROBOT_RADIUS <= LIDAR_RANGE + WALL_CULL_MARGIN),
        }
    }

    /// Distance from the body surface to the nearest wall hit among sector `k`'s rays
    /// (infinite if none of them faces a wall, which cannot happen inside the arena).
    /// Only a wall that [`WallView::may_see`] keeps is computed: the others' hits
    /// lie beyond [`LIDAR_RANGE`], where the sector reads its range anyway.
    fn nearest_in_sector(&self, k: usize, frame: &BodyFrame, rays: &[Vec2; LIDAR_RAYS]) -> f64 {
        let mut nearest = f64::INFINITY;
        for w in 0..4 {
            let offset = self.normal_offset(k, w);
            if self.may_see(w, offset) {
                nearest = nearer(nearest, self.hit(k, w, offset, frame, rays));
            }
        }
        nearest
    }

    /// Offset of wall `w`'s normal from sector `k`'s axis, in rays, wrapped to ±36.
    #[inline]
    fn normal_offset(&self, k: usize, w: usize) -> f64 {
        let turn = LIDAR_RAYS as f64;
        let offset = self.normal_ray[w] - (k * RAYS_PER_SECTOR) as f64;
        if offset >= turn / 2.0 {
            offset - turn
        } else if offset < -turn / 2.0 {
            offset + turn
        } else {
            offset
        }
    }

    /// False only if wall `w`, whose normal is `offset` rays from a sector's axis
    /// ([`WallView::normal_offset`]), surely lies beyond range for that sector:
    /// farther than [`LIDAR_RANGE`] from the body surface along its normal, or facing
    /// away from every ray of the sector (its normal more than 90° beyond the sector's
    /// edge rays). Both hold with margins far above rounding, so [`WallView::hit`]
    /// would give more than [`LIDAR_RANGE`] (or nothing) for such a wall.
    #[inline]
    fn may_see(&self, w: usize, offset: f64) -> bool {
        self.within_range[w] && offset.abs() < FACING_AWAY_RAYS
    }

    /// Distance from the body surface to wall `w` along the ray of sector `k` nearest
    /// in angle to its normal, `offset` rays from the axis (infinite if that ray does
    /// not face the wall).
    #[inline]
    fn hit(
        &self,
        k: usize,
        w: usize,
        offset: f64,
        frame: &BodyFrame,
        rays: &[Vec2; LIDAR_RAYS],
    ) -> f64 {
        let half = SECTOR_HALF_WIDTH as f64;
        // `offset.clamp(-half, half)`, the same two comparisons without its check;
        // rounded half up (truncating a positive number).
        let clamped = if offset < -half {
            -half
        } else if offset > half {
            half
        } else {
            offset
        };
        let step = (clamped + half + 0.5) as usize;
        let m = (k * RAYS_PER_SECTOR + LIDAR_RAYS - SECTOR_HALF_WIDTH + step) % LIDAR_RAYS;
        let cos = frame.dir_to_world(rays[m]).dot(self.normal[w]);
        if cos > 0.0 {
            (self.distance[w] / cos - ROBOT_RADIUS).max(0.0)
        } else {
            f64::INFINITY
        }
    }
}

/// Margin of the range cull, metres: a wall cut must be farther than the range by
/// this, far above the rounding of `distance / cos` (cos ≤ 1 + 2⁻⁵²).
const WALL_CULL_MARGIN: f64 = 1e-9;

/// A wall whose normal is this many rays (or more) from a sector's axis faces away
/// from all its rays: the sector's edge rays are [`SECTOR_HALF_WIDTH`] rays (20°) from
/// the axis, 18 more rays are 90°, and 0.001 ray (0.005°) leaves a cosine below
/// −8·10⁻⁵, where rounding (≈ 10⁻¹⁵) cannot make it positive.
const FACING_AWAY_RAYS: f64 = SECTOR_HALF_WIDTH as f64 + 18.0 + 1e-3;

/// The rays (as a first, possibly negative, index and a count) that may meet a robot
/// whose centre is at `local` in the body frame, `dist_sq` away: those within the
/// angular interval its reach ([`ROBOT_REACH`]) subtends, widened to cover rounding and the error of the
/// bearing. Every ray if the centres are so close that the interval is wide.
fn rays_towards(local: Vec2, dist_sq: f64) -> (isize, isize) {
    let sin_sq = ROBOT_REACH * ROBOT_REACH / dist_sq;
    // The half-width is asin √s; tan(asin √s) = √(s / (1 − s)) bounds it from above.
    // Only bother when the other robot subtends less than ±45° (s < 1/2).
    if sin_sq >= 0.5 {
        return (0, LIDAR_RAYS as isize);
    }
    let half_width = (sin_sq / (1.0 - sin_sq)).sqrt() + INTERVAL_MARGIN;
    let bearing = pseudo_atan2(local.y, local.x);
    // Both ends lie within (−LIDAR_RAYS, LIDAR_RAYS) ray spacings: shifting by a whole
    // turn makes truncation a floor (cheaper than `f64::floor` on baseline x86-64).
    let turn = LIDAR_RAYS as f64;
    let floor = |a: f64| (a + turn) as isize - LIDAR_RAYS as isize;
    // floor + 1 is the ceiling except at an integer, where the ray lies on the widened
    // interval's edge and cannot meet the robot.
    let first = floor((bearing - half_width) / LIDAR_RAY_SPACING) + 1;
    let last = floor((bearing + half_width) / LIDAR_RAY_SPACING);
    (first, last - first + 1)
}

/// Widening of a robot's angular interval, radians: the bearing's error plus a margin
/// for rounding, so that no ray whose exact test would hit is left out.
const INTERVAL_MARGIN: f64 = PSEUDO_ATAN2_ERROR + 1e-9;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::{Point, Pose};

    fn lidar_of(robots: &[Pose], objects: &[Point]) -> ([f64; LIDAR_SECTORS], [f64; LIDAR_RAYS]) {
        let grippers = super::super::gripper_centres(robots);
        let scene = Scene {
            robots,
            grippers: &grippers,
            objects,
        };
        let mut sectors = [f64::NAN; LIDAR_SECTORS];
        let mut scan = [f64::NAN; LIDAR_RAYS];
        sense(
            &scene,
            0,
            &BodyFrame::new(robots[0]),
            &mut sectors,
            Some(&mut scan),
        );
        (sectors, scan)
    }

    /// In the middle of the arena, (1, 3), facing +x.
    const MIDDLE: Pose = Pose {
        x: 1.0,
        y: 3.0,
        heading: 0.0,
    };

    proptest::proptest! {
        #[test]
        fn a_wall_the_cull_drops_is_beyond_range_for_the_sector(
            x in 0.0..2.0f64, y in 0.0..6.0f64, heading in -PI..PI,
        ) {
            let frame = BodyFrame::new(Pose { x, y, heading });
            let walls = WallView::new(&frame);
            for k in 0..LIDAR_SECTORS {
                for w in 0..4 {
                    let offset = walls.normal_offset(k, w);
                    if !walls.may_see(w, offset) {
                        let hit = walls.hit(k, w, offset, &frame, &RAY_DIRECTIONS);
                        proptest::prop_assert!(hit > LIDAR_RANGE, "sector {k}, wall {w}: {hit}");
                    }
                }
            }
        }

        #[test]
        fn a_wall_just_inside_range_is_kept_by_every_sector_that_sees_it(
            along in 0.1..1.9f64, depth in 0.0..1e-3f64, heading in -PI..PI, w in 0..4usize,
        ) {
            // The body surface `depth` short of LIDAR_RANGE from wall y = 6 (w = 1) or
            // y = 0 (w = 3); the side walls (w = 0, 2) are always within range.
            let reach = LIDAR_RANGE + ROBOT_RADIUS - depth;
            let (x, y) = match w {
                1 => (along, 6.0 - reach),
                3 => (along, reach),
                0 => (2.0 - along, 3.0),
                _ => (along, 3.0),
            };
            let frame = BodyFrame::new(Pose { x, y, heading });
            let walls = WallView::new(&frame);
            for k in 0..LIDAR_SECTORS {
                let offset = walls.normal_offset(k, w);
                let hit = walls.hit(k, w, offset, &frame, &RAY_DIRECTIONS);
                if hit <= LIDAR_RANGE {
                    proptest::prop_assert!(walls.may_see(w, offset), "sector {k}: {hit}");
                }
            }
        }
    }

    #[test]
    fn wrapping_a_ray_index_is_rem_euclid_on_its_range() {
        let rays = LIDAR_RAYS as isize;
        for k in -rays + 1..2 * rays {
            assert_eq!(wrap_ray(k), k.rem_euclid(rays) as usize, "{k}");
        }
    }

    #[test]
    fn walls_at_known_distances() {
        let (sectors, scan) = lidar_of(&[MIDDLE], &[]);
        // Ray 0 (+x) and ray 36 (−x) meet x = 2 and x = 0 after 1 m from the centre.
        assert!((scan[0] - (1.0 - ROBOT_RADIUS)).abs() < 1e-12);
        assert!((scan[36] - (1.0 - ROBOT_RADIUS)).abs() < 1e-12);
        // Ray 18 (+y) and ray 54 (−y) meet y = 6 and y = 0 after 3 m.
        assert!((scan[18] - (3.0 - ROBOT_RADIUS)).abs() < 1e-12);
        assert!((scan[54] - (3.0 - ROBOT_RADIUS)).abs() < 1e-12);
        // Sector 0's nearest hit is ray 0's: 1 − (1 − R) / 4 = 0.771259.
        assert!((sectors[0] - (1.0 - (1.0 - ROBOT_RADIUS) / 4.0)).abs() < 1e-12);
        assert!((sectors[4] - sectors[0]).abs() < 1e-12);
        // Sector 2 (rays 70°..110°): its edge rays meet the side walls after
        // 1 / cos 70° = 2.9238 m, sooner than y = 6 (3 m): value 1 − (2.9238 − R) / 4.
        let edge = 1.0 / (70.0f64.to_radians()).cos() - ROBOT_RADIUS;
        assert!(
            (sectors[2] - (1.0 - edge / 4.0)).abs() < 1e-12,
            "{}",
            sectors[2]
        );
        // Ray 9 (45°) meets x = 2 after 1 / cos 45° = √2 m (at y = 4, short of y = 6).
        assert!((scan[9] - (2f64.sqrt() - ROBOT_RADIUS)).abs() < 1e-12);
    }

    #[test]
    fn walls_beyond_range_read_infinite() {
        // At (1, 0.5) facing +y: ray 18 meets y = 6 after 5.5 − R > 4 m.
        let (_, scan) = lidar_of(
            &[Pose {
                x: 1.0,
                y: 0.5,
                heading: PI / 2.0,
            }],
            &[],
        );
        assert_eq!(scan[0], f64::INFINITY);
        // Ray 36 (−y) meets y = 0 after 0.5 − R.
        assert!((scan[36] - (0.5 - ROBOT_RADIUS)).abs() < 1e-12);
    }

    #[test]
    fn a_sector_sees_a_robot_but_not_an_object() {
        let alone = lidar_of(&[MIDDLE], &[]).0;
        // Another robot 0.5 m to the right (sector 6): surfaces 0.5 − 2R apart, value
        // 1 − (0.5 − 2R) / 4 = 0.917518. An object 0.5 m to the left (sector 2) is below
        // the LiDAR: sector 2 still reads the side walls.
        let other = Pose {
            x: 1.0,
            y: 2.5,
            heading: 0.0,
        };
        let object = Point { x: 1.0, y: 3.5 };
        let (sectors, scan) = lidar_of(&[MIDDLE, other], &[object]);
        assert!((sectors[6] - (1.0 - (0.5 - 2.0 * ROBOT_RADIUS) / 4.0)).abs() < 1e-12);
        assert!((scan[54] - (0.5 - 2.0 * ROBOT_RADIUS)).abs() < 1e-12);
        assert_eq!(sectors[2], alone[2]);
        for k in [0, 1, 2, 3, 4] {
            assert_eq!(sectors[k], alone[k], "sector {k}");
        }
    }

    #[test]
    fn a_robot_lights_only_the_rays_that_reach_it() {
        // Other robot 1 m to the right: half-angle asin(R / 1) = 4.878°, so rays at
        // −5° and −10° miss it, ray 54 (−90°) hits at 1 − 2R. Rays 53 and 55 are
        // 5° off: across distance sin 5° = 0.0872 > R → miss, they read the wall y = 0
        // at 3 / cos 5° − R. (The other robot faces away: its gripper disc hides behind
        // its body.)
        let other = Pose {
            x: 1.0,
            y: 2.0,
            heading: -PI / 2.0,
        };
        let (_, scan) = lidar_of(&[MIDDLE, other], &[]);
        assert!((scan[54] - (1.0 - 2.0 * ROBOT_RADIUS)).abs() < 1e-12);
        let wall = 3.0 / (5.0f64.to_radians()).cos() - ROBOT_RADIUS;
        assert!((scan[53] - wall).abs() < 1e-12 && (scan[55] - wall).abs() < 1e-12);
    }

    #[test]
    fn a_robot_across_ray_zero_wraps_around_the_ring() {
        // Other robot 0.3 m straight ahead (bearing 0): interval ±asin(R / 0.3) = ±16.5°
        // covers rays 69..71 and 0..3; ray 0 hits at 0.3 − 2R, ray 71 (−5°) too: across
        // a = 0.3 · sin 5° = 0.026 < R, so it enters at 0.3 · cos 5° − √(R² − a²), i.e.
        // 0.29886 − 0.08091 − R = 0.13291 from the surface; and symmetrically ray 1.
        let other = Pose {
            x: 1.3,
            y: 3.0,
            heading: 0.0,
        };
        let (sectors, scan) = lidar_of(&[MIDDLE, other], &[]);
        assert!((scan[0] - (0.3 - 2.0 * ROBOT_RADIUS)).abs() < 1e-12);
        let (s5, c5) = 5.0f64.to_radians().sin_cos();
        let across = 0.3 * s5;
        let off_axis =
            0.3 * c5 - (ROBOT_RADIUS * ROBOT_RADIUS - across * across).sqrt() - ROBOT_RADIUS;
        assert!((off_axis - 0.13291).abs() < 1e-5);
        assert!((scan[71] - off_axis).abs() < 1e-12 && (scan[1] - off_axis).abs() < 1e-12);
        assert!((sectors[0] - (1.0 - (0.3 - 2.0 * ROBOT_RADIUS) / 4.0)).abs() < 1e-12);
    }
}
