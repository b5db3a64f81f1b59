//! Light sensors (MODEL.md §4): 24 on a ring, fed by the three lights above the target
//! unless another robot or an object stands in the way.
//!
//! As ARGoS's `footbot_light_rotzonly` sensor: a light at scaled distance d (3-D
//! distance over intensity) gives r = exp(−2d); the sensor nearest to the light's
//! bearing and its 6 neighbours on either side gain r·(1 − 2α/π), α their angular
//! offset from the bearing.

use std::f64::consts::{FRAC_2_PI, FRAC_PI_2, TAU};

use super::geometry::{BodyFrame, Segment, Vec2};
use super::{RING_SIZE, RING_SPACING, Scene, ring_angle};
use crate::arena::Light;
use crate::body::{
    GRIPPER_OFFSET, GRIPPER_RADIUS, OBJECT_HEIGHT, OBJECT_RADIUS, ROBOT_HEIGHT, ROBOT_RADIUS,
};

/// Scaled distance (3-D distance / intensity) beyond which a light is not seen
/// (ARGoS `footbot_light_rotzonly`: 2.5).
pub const LIGHT_RANGE: f64 = 2.5;
/// Sensors on either side of the nearest one that a light also reaches (ARGoS: 6).
pub const LIGHT_NEIGHBOURS: usize = 6;

/// Writes the 24 light readings of robot `me` for these `lights`.
pub(super) fn sense(
    scene: &Scene,
    me: usize,
    frame: &BodyFrame,
    lights: &[Light],
    out: &mut [f64; RING_SIZE],
) {
    out.fill(0.0);
    for light in lights {
        let to_light = Vec2::new(light.x, light.y).sub(frame.centre);
        let distance = (to_light.norm_squared() + light.height * light.height).sqrt();
        let scaled = distance / light.intensity;
        if scaled > LIGHT_RANGE || occluded(scene, me, frame.centre, light) {
            continue;
        }
        add_light(out, frame, to_light, libm::exp(-2.0 * scaled));
    }
    for value in out.iter_mut() {
        *value = value.clamp(0.0, 1.0);
    }
}

/// Spreads reading `r` of a light seen along the world vector `to_light` over the
/// nearest sensor and its neighbours.
fn add_light(out: &mut [f64; RING_SIZE], frame: &BodyFrame, to_light: Vec2, r: f64) {
    let local = frame.dir_to_body(to_light);
    let signed = libm::atan2(local.y, local.x);
    let bearing = if signed < 0.0 { signed + TAU } else { signed };
    // Sensor i spans [15°·i, 15°·(i + 1)) around its angle 7.5° + 15°·i (a bearing that
    // rounds up to 360° belongs to the last one).
    let nearest = ((bearing / RING_SPACING) as usize).min(RING_SIZE - 1);
    let off_nearest = bearing - ring_angle(nearest);
    // Sensor (nearest + step − 6) mod 24, walked with one wrap instead of a remainder.
    let mut i = (nearest + RING_SIZE - LIGHT_NEIGHBOURS) % RING_SIZE;
    for step in 0..=2 * LIGHT_NEIGHBOURS {
        let offset = step as f64 - LIGHT_NEIGHBOURS as f64;
        let alpha = (off_nearest - offset * RING_SPACING).abs();
        if alpha < FRAC_PI_2 {
            out[i] += r * (1.0 - FRAC_2_PI * alpha);
        }
        i = if i + 1 == RING_SIZE { 0 } else { i + 1 };
    }
}

/// Whether the line from the robot's centre on the floor to the light enters another
/// robot's body or gripper disc, or an object, while still below that entity's height
/// (ARGoS keeps a hit only where the line's height lies within the entity's). The line
/// rises linearly from height 0 to the light's height, so an entity of height h can
/// only block its first h / light height part. The robot's own body and gripper never
/// block it (ARGoS skips the sensing entity).
#[cfg_attr(feature = "stage-profile", inline(never))]
fn occluded(scene: &Scene, me: usize, from: Vec2, light: &Light) -> bool {
    let to_light = Vec2::new(light.x, light.y).sub(from);
    let low_part = |height: f64| {
        Segment::new(
            from,
            from.add_scaled(to_light, (height / light.height).min(1.0)),
        )
    };
    // Each entity is first culled by the segment's bounding box (`may_enter`, which
    // never drops one the exact test would find), then tested exactly.
    let below_robots = low_part(ROBOT_HEIGHT);
    for (j, (other, &gripper)) in scene.robots.iter().zip(scene.grippers).enumerate() {
        let centre = Vec2::new(other.x, other.y);
        if j != me
            && below_robots.may_enter(centre, ROBOT_REACH)
            && (below_robots.enters_disc(centre, ROBOT_RADIUS)
                || below_robots.enters_disc(gripper.into(), GRIPPER_RADIUS))
        {
            return true;
        }
    }
    let below_objects = low_part(OBJECT_HEIGHT);
    scene.objects.iter().any(|&object| {
        let centre = Vec2::from(object);
        below_objects.may_enter(centre, OBJECT_RADIUS)
            && below_objects.enters_disc(centre, OBJECT_RADIUS)
    })
}

/// How far from a robot's centre its body or gripper disc reaches, metres (the gripper
/// disc's far rim: [`GRIPPER_OFFSET`] + [`GRIPPER_RADIUS`], beyond the body's radius).
const ROBOT_REACH: f64 = GRIPPER_OFFSET + GRIPPER_RADIUS;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arena::{LIGHT_HEIGHT, LIGHT_INTENSITY};
    use crate::body::{Point, Pose};
    use std::f64::consts::PI;

    /// One light at (1, 0.5), 0.5 m high, intensity 3 (the middle light of the arena).
    const MIDDLE: Light = Light {
        x: 1.0,
        y: 0.5,
        height: LIGHT_HEIGHT,
        intensity: LIGHT_INTENSITY,
    };

    /// A robot at (1, 1.7) facing −97.5°: the middle light lies 1.2 m straight down −y,
    /// at bearing −90° + 97.5° = 7.5° in the body frame, right on sensor 0.
    const VIEWER: Pose = Pose {
        x: 1.0,
        y: 1.7,
        heading: -97.5 * PI / 180.0,
    };

    /// 3-D distance √(1.2² + 0.5²) = √1.69 = 1.3; scaled 1.3 / 3; r = exp(−2.6 / 3).
    fn viewer_r() -> f64 {
        (-2.6f64 / 3.0).exp()
    }

    fn light_of(robots: &[Pose], objects: &[Point], lights: &[Light]) -> [f64; RING_SIZE] {
        let grippers = super::super::gripper_centres(robots);
        let scene = Scene {
            robots,
            grippers: &grippers,
            objects,
        };
        let mut out = [f64::NAN; RING_SIZE];
        sense(&scene, 0, &BodyFrame::new(robots[0]), lights, &mut out);
        out
    }

    /// Sensor k positions away from sensor 0 is 15°·k off the bearing, so it reads
    /// r·(1 − k/6); k = 6 is 90° off and reads 0, as does every sensor farther away.
    fn unobstructed_profile() -> [f64; RING_SIZE] {
        let r = viewer_r();
        let mut expected = [0.0; RING_SIZE];
        for k in 0..6 {
            expected[k] = r * (1.0 - k as f64 / 6.0);
            expected[(RING_SIZE - k) % RING_SIZE] = r * (1.0 - k as f64 / 6.0);
        }
        expected
    }

    fn assert_close(actual: &[f64; RING_SIZE], expected: &[f64; RING_SIZE]) {
        for i in 0..RING_SIZE {
            assert!(
                (actual[i] - expected[i]).abs() < 1e-12,
                "sensor {i}: {} vs {}",
                actual[i],
                expected[i]
            );
        }
    }

    #[test]
    fn a_visible_light_peaks_on_the_nearest_sensor_and_fades_over_six_neighbours() {
        let out = light_of(&[VIEWER], &[], &[MIDDLE]);
        // r = exp(−0.8667) = 0.42035 on sensor 0; 5r/6 = 0.35029 on sensors 1 and 23.
        assert!((out[0] - 0.420_35).abs() < 1e-5);
        assert_close(&out, &unobstructed_profile());
    }

    #[test]
    fn a_light_dead_ahead_is_shared_by_the_two_front_sensors() {
        // Facing −90°, the middle light is straight ahead (bearing 0, or 360° after
        // rounding): sensors 0 and 23 are each 7.5° off and read r·(1 − 15/180) = 11r/12.
        let me = Pose {
            heading: -PI / 2.0,
            ..VIEWER
        };
        let out = light_of(&[me], &[], &[MIDDLE]);
        let expected = viewer_r() * 11.0 / 12.0;
        assert!((out[0] - expected).abs() < 1e-12 && (out[23] - expected).abs() < 1e-12);
        // Sensors 6 and 17 are 97.5° off: nothing.
        assert_eq!((out[6], out[17]), (0.0, 0.0));
    }

    #[test]
    fn an_object_close_in_front_blocks_the_light() {
        // Object centred 0.15 m towards the light: its footprint spans 0.10..0.20 m of the
        // line, where the line is 0.5 · 0.10 / 1.2 = 0.042 m high, below its 0.08 m.
        let object = Point {
            x: 1.0,
            y: 1.7 - 0.15,
        };
        assert_eq!(light_of(&[VIEWER], &[object], &[MIDDLE]), [0.0; RING_SIZE]);
    }

    #[test]
    fn an_object_farther_along_the_line_is_below_it_and_does_not_block() {
        // Centred 0.30 m towards the light, its footprint starts at 0.25 m, where the line
        // is already 0.5 · 0.25 / 1.2 = 0.104 m high, above its 0.08 m.
        let object = Point {
            x: 1.0,
            y: 1.7 - 0.30,
        };
        assert_close(
            &light_of(&[VIEWER], &[object], &[MIDDLE]),
            &unobstructed_profile(),
        );
    }

    #[test]
    fn a_robot_blocks_where_an_object_would_not() {
        // A robot centred 0.30 m towards the light: its footprint starts at
        // 0.30 − 0.085 = 0.215 m, where the line is 0.5 · 0.215 / 1.2 = 0.090 m high,
        // below the robot's 0.147 m.
        let other = Pose {
            x: 1.0,
            y: 1.7 - 0.30,
            heading: 0.0,
        };
        assert_eq!(light_of(&[VIEWER, other], &[], &[MIDDLE]), [0.0; RING_SIZE]);
    }

    #[test]
    fn another_robots_gripper_disc_blocks_a_line_that_misses_its_body() {
        // A robot 0.20 m towards the light and 0.09 m to the side of the line, facing
        // the line: its body (r 0.085) misses the line by 5 mm, but its gripper disc,
        // centred R ahead of it on the line's side (0.09 − 0.085 = 5 mm off the line,
        // r 0.01), is entered where the line is 0.5 · 0.2 / 1.2 = 0.083 m high, below
        // the robot's height: blocked (ARGoS's foot-bot gripper shape).
        let facing = Pose {
            x: 1.09,
            y: 1.7 - 0.20,
            heading: PI,
        };
        assert_eq!(
            light_of(&[VIEWER, facing], &[], &[MIDDLE]),
            [0.0; RING_SIZE]
        );
        // Facing away, its gripper disc is 0.175 m off the line: the light is seen.
        let away = Pose {
            heading: 0.0,
            ..facing
        };
        assert_close(
            &light_of(&[VIEWER, away], &[], &[MIDDLE]),
            &unobstructed_profile(),
        );
        // The sensing robot's own gripper disc never blocks its light.
        let facing_the_light = Pose {
            heading: -PI / 2.0,
            ..VIEWER
        };
        assert!(light_of(&[facing_the_light], &[], &[MIDDLE])[0] > 0.0);
    }

    #[test]
    fn an_object_beside_the_line_does_not_block() {
        // 0.06 m to the side of the line: farther than its 0.05 m radius.
        let object = Point {
            x: 1.06,
            y: 1.7 - 0.15,
        };
        assert_close(
            &light_of(&[VIEWER], &[object], &[MIDDLE]),
            &unobstructed_profile(),
        );
    }

    #[test]
    fn a_light_beyond_range_is_not_seen() {
        // Intensity 1: the 3-D distance 1.3 is under 2.5 → seen; intensity 0.5 makes it
        // 2.6 > 2.5 → unseen.
        let near = Light {
            intensity: 1.0,
            ..MIDDLE
        };
        let far = Light {
            intensity: 0.5,
            ..MIDDLE
        };
        assert!((light_of(&[VIEWER], &[], &[near])[0] - (-2.6f64).exp()).abs() < 1e-12);
        assert_eq!(light_of(&[VIEWER], &[], &[far]), [0.0; RING_SIZE]);
    }

    #[test]
    fn readings_of_several_lights_add_up_and_clamp_at_one() {
        // Under-the-light intensity: a robot 0.3 m from a light of intensity 100 sees
        // r = exp(−2 · 0.583 / 100) ≈ 0.988 on sensor 0; three such lights sum past 1.
        let strong = Light {
            x: 1.0,
            y: 1.4,
            height: 0.5,
            intensity: 100.0,
        };
        let out = light_of(&[VIEWER], &[], &[strong, strong, strong]);
        assert_eq!(out[0], 1.0);
        // Sensor 3 is 45° off: 3 × 0.988 × 0.5 = 1.48 → clamped to 1 too; sensor 5 is 75°
        // off: 3 × 0.988 / 6 = 0.494.
        assert_eq!(out[3], 1.0);
        let r = (-2.0 * (0.09f64 + 0.25).sqrt() / 100.0).exp();
        assert!((out[5] - 3.0 * r / 6.0).abs() < 1e-12);
    }

    #[test]
    fn the_three_arena_lights_add_their_spread_readings() {
        // Robot at (1, 5.5) in the source, facing −97.5° (as VIEWER). Middle light: 3-D
        // distance √(5² + 0.5²) = √25.25, bearing 7.5° (sensor 0). Side lights at
        // (0.5, 0.5) and (1.5, 0.5): distance √(0.5² + 5² + 0.5²) = √25.5, world bearings
        // −90° ∓ atan(0.1), i.e. 7.5° ∓ 5.7106° in the body frame. Sensor 0 (7.5°):
        // r_m + 2·r_s·(1 − 2·atan(0.1)/π).
        let me = Pose { y: 5.5, ..VIEWER };
        let out = light_of(&[me], &[], &crate::arena::LIGHTS);
        let r_m = (-2.0 * 25.25f64.sqrt() / 3.0).exp();
        let r_s = (-2.0 * 25.5f64.sqrt() / 3.0).exp();
        let side_offset = 0.1f64.atan();
        let expected0 = r_m + 2.0 * r_s * (1.0 - 2.0 * side_offset / PI);
        assert!(
            (out[0] - expected0).abs() < 1e-12,
            "{} vs {expected0}",
            out[0]
        );
        // ≈ 0.03508 + 2 · 0.03451 · 0.93655 = 0.09973.
        assert!((out[0] - 0.0997).abs() < 1e-3);
    }
}
