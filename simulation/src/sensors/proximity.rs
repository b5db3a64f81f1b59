//! Proximity sensors (MODEL.md §4): 24 short rays on a ring, leaving the body surface and
//! hitting walls, other robots' bodies and gripper discs, and objects, with ARGoS's
//! `footbot_proximity_default` reading. A body the ray starts inside is not hit.

use std::sync::LazyLock;

use super::geometry::{BodyFrame, Vec2, nearer, ray_disc, ray_walls};
use super::{RING_SIZE, Scene, ring_angle};
use crate::arena::{ARENA_LENGTH, ARENA_WIDTH};
use crate::body::{GRIPPER_RADIUS, OBJECT_RADIUS, ROBOT_RADIUS};

/// Length of a proximity ray from the body surface, metres (ARGoS foot-bot: 0.1).
pub const PROXIMITY_RANGE: f64 = 0.1;
/// Below this distance a proximity sensor saturates at 1, metres (ARGoS
/// `footbot_proximity_default`: 0.009889556, where the formula below reaches 1).
pub const PROXIMITY_SATURATION_DISTANCE: f64 = 0.009889556;
/// Numerator of the reading 0.0100527 / (d + 0.000163144) (ARGoS).
const READING_NUMERATOR: f64 = 0.0100527;
/// Offset of the distance in the reading's denominator, metres (ARGoS).
const READING_OFFSET: f64 = 0.000163144;

/// The reading for a first hit at `distance` metres from the body surface (`None`:
/// nothing within [`PROXIMITY_RANGE`]): 1 below the saturation distance, else
/// 0.0100527 / (d + 0.000163144); 0 if nothing is hit.
pub fn proximity_value(distance: Option<f64>) -> f64 {
    match distance {
        Some(d) if d <= PROXIMITY_RANGE => {
            if d < PROXIMITY_SATURATION_DISTANCE {
                1.0
            } else {
                READING_NUMERATOR / (d + READING_OFFSET)
            }
        }
        _ => 0.0,
    }
}

/// Ring ray directions in the body frame.
static RING_DIRECTIONS: LazyLock<[Vec2; RING_SIZE]> =
    LazyLock::new(|| std::array::from_fn(|i| Vec2::unit(ring_angle(i))));

/// Writes the 24 proximity readings of robot `me`.
pub(super) fn sense(scene: &Scene, me: usize, frame: &BodyFrame, out: &mut [f64; RING_SIZE]) {
    let c = frame.centre;
    let reach = ROBOT_RADIUS + PROXIMITY_RANGE;
    let near_wall =
        c.x < reach || c.x > ARENA_WIDTH - reach || c.y < reach || c.y > ARENA_LENGTH - reach;
    // Whether a disc lies within a ray's reach of the body surface.
    let within = |centre: Vec2, radius: f64| {
        let near = reach + radius;
        centre.sub(c).norm_squared() <= near * near
    };
    let others = || {
        scene
            .robots
            .iter()
            .zip(scene.grippers)
            .enumerate()
            .filter(move |&(j, _)| j != me)
            .map(|(_, (p, &gripper))| (Vec2::new(p.x, p.y), Vec2::from(gripper)))
    };

    // Most of the time nothing is within reach: then no ray needs casting.
    let anything = near_wall
        || others()
            .any(|(body, gripper)| within(body, ROBOT_RADIUS) || within(gripper, GRIPPER_RADIUS))
        || scene
            .objects
            .iter()
            .any(|&p| within(Vec2::from(p), OBJECT_RADIUS));
    if !anything {
        out.fill(0.0);
        return;
    }
    let table = &*RING_DIRECTIONS;
    let dirs: [Vec2; RING_SIZE] = std::array::from_fn(|i| frame.dir_to_world(table[i]));
    let mut nearest = [f64::INFINITY; RING_SIZE];
    if near_wall {
        for (d, dir) in nearest.iter_mut().zip(&dirs) {
            *d = ray_walls(c, *dir, ROBOT_RADIUS, ARENA_WIDTH, ARENA_LENGTH);
        }
    }
    let mut cast = |centre: Vec2, radius: f64| {
        if !within(centre, radius) {
            return;
        }
        let rel = centre.sub(c);
        for (d, dir) in nearest.iter_mut().zip(&dirs) {
            if let Some(hit) = ray_disc(rel, *dir, radius, ROBOT_RADIUS) {
                *d = nearer(*d, hit);
            }
        }
    };
    // The same order as ever: each other robot's body, then its gripper disc, in robot
    // order; then the objects.
    for (body, gripper) in others() {
        cast(body, ROBOT_RADIUS);
        cast(gripper, GRIPPER_RADIUS);
    }
    for &p in scene.objects {
        cast(Vec2::from(p), OBJECT_RADIUS);
    }
    for (value, &d) in out.iter_mut().zip(&nearest) {
        *value = proximity_value(Some(d));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::{GRIPPER_OFFSET, Point, Pose};
    use std::f64::consts::PI;

    /// Heading −7.5° turns sensor 0 (at 7.5°) straight ahead along +x.
    const SENSOR0_AHEAD: f64 = -7.5 * PI / 180.0;

    fn proximity_of(robots: &[Pose], objects: &[Point]) -> [f64; RING_SIZE] {
        let grippers = super::super::gripper_centres(robots);
        let scene = Scene {
            robots,
            grippers: &grippers,
            objects,
        };
        let mut out = [f64::NAN; RING_SIZE];
        sense(&scene, 0, &BodyFrame::new(robots[0]), &mut out);
        out
    }

    #[test]
    fn the_reading_formula_matches_argos() {
        // 0.0100527 / (0.05 + 0.000163144) = 0.200400...
        assert!((proximity_value(Some(0.05)) - 0.200_400_8).abs() < 1e-6);
        assert_eq!(proximity_value(Some(0.005)), 1.0);
        assert_eq!(proximity_value(Some(0.100_001)), 0.0);
        assert_eq!(proximity_value(None), 0.0);
        // At the saturation distance the formula itself gives 1 (to 1e-6): continuous.
        assert!((proximity_value(Some(PROXIMITY_SATURATION_DISTANCE)) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn a_wall_5_cm_ahead_of_a_sensor() {
        // Body surface 0.05 m from the wall x = 2: centre at x = 2 − 0.05 − R.
        let me = Pose {
            x: 2.0 - 0.05 - ROBOT_RADIUS,
            y: 3.0,
            heading: SENSOR0_AHEAD,
        };
        let out = proximity_of(&[me], &[]);
        let expected = 0.0100527 / (0.05 + 0.000163144);
        assert!((out[0] - expected).abs() < 1e-9, "{} vs {expected}", out[0]);
        // Sensor 12 points at −x, 1.83 m from the wall x = 0: nothing within 0.1 m.
        assert_eq!(out[12], 0.0);
        // Sensor 1 points 15° off the wall's normal: it reaches the wall after
        // (0.05 + R) / cos 15° − R = 0.05476 m, farther than sensor 0.
        let d1 = (0.05 + ROBOT_RADIUS) / (15.0 * PI / 180.0).cos() - ROBOT_RADIUS;
        assert!((out[1] - 0.0100527 / (d1 + 0.000163144)).abs() < 1e-9);
        // Sensors 6 (97.5°, i.e. 90° in the world) and beyond never reach x = 2.
        assert!(out[6..=18].iter().all(|&v| v == 0.0), "{out:?}");
    }

    #[test]
    fn an_object_5_cm_ahead_of_a_sensor() {
        // Object centre 0.05 m + both radii ahead of the robot's centre along sensor 0.
        let me = Pose {
            x: 1.0,
            y: 3.0,
            heading: SENSOR0_AHEAD,
        };
        let object = Point {
            x: 1.0 + ROBOT_RADIUS + 0.05 + OBJECT_RADIUS,
            y: 3.0,
        };
        let out = proximity_of(&[me], &[object]);
        assert!((out[0] - 0.0100527 / (0.05 + 0.000163144)).abs() < 1e-9);
        // The back half of the ring sees nothing.
        assert!(out[6..=18].iter().all(|&v| v == 0.0), "{out:?}");
    }

    #[test]
    fn a_robot_just_short_of_contact_saturates_the_sensor() {
        // Another robot 5 mm from the body straight along sensor 0: under the saturation
        // distance.
        let me = Pose {
            x: 1.0,
            y: 3.0,
            heading: SENSOR0_AHEAD,
        };
        let other = Pose {
            x: 1.0 + 2.0 * ROBOT_RADIUS + 0.005,
            y: 3.0,
            heading: PI / 2.0,
        };
        assert_eq!(proximity_of(&[me, other], &[])[0], 1.0);
    }

    #[test]
    fn a_robot_pressed_into_a_wall_reads_nothing_from_it() {
        // Pressed 5 mm into the wall x = 2 with sensor 0 facing it: the ray starts inside
        // the wall, which Chipmunk's query does not report, so the sensor reads 0 (ARGoS;
        // MODEL.md §4). Sensor 1, 15° off the normal, starts 5 − R·(1 − cos 15°) = 2.1 mm
        // inside it too, as does sensor 23 (−15°); sensors 2 and 22, 30° off, start
        // outside and read the wall 7.4 mm away: saturated.
        let me = Pose {
            x: 2.0 - ROBOT_RADIUS + 0.005,
            y: 3.0,
            heading: SENSOR0_AHEAD,
        };
        let out = proximity_of(&[me], &[]);
        assert_eq!((out[0], out[1], out[23]), (0.0, 0.0, 0.0));
        let cos30 = (30.0 * PI / 180.0).cos();
        let d2 = (ROBOT_RADIUS - 0.005) / cos30 - ROBOT_RADIUS;
        assert!(d2 > 0.0);
        assert_eq!((out[2], out[22]), (1.0, 1.0));
        assert_eq!(out[2], proximity_value(Some(d2)));
    }

    #[test]
    fn a_ray_starting_inside_a_robot_reads_what_lies_beyond() {
        // Pressed 8 mm into another robot along sensor 0, with an object 3 cm beyond the
        // other robot's far side: the ray passes the robot it starts inside and reads the
        // object (ARGoS). The other robot faces away, so its gripper disc is out of the way
        // (it lies on the far side, 0.085 − 0.01 m short of the object).
        let me = Pose {
            x: 1.0,
            y: 3.0,
            heading: SENSOR0_AHEAD,
        };
        let other_x = 1.0 + 2.0 * ROBOT_RADIUS - 0.008;
        let other = Pose {
            x: other_x,
            y: 3.0,
            heading: PI / 2.0,
        };
        let object = Point {
            x: other_x + ROBOT_RADIUS + 0.03 + OBJECT_RADIUS,
            y: 3.0,
        };
        let out = proximity_of(&[me, other], &[object]);
        let d = object.x - OBJECT_RADIUS - (me.x + ROBOT_RADIUS);
        assert!(
            (out[0] - proximity_value(Some(d))).abs() < 1e-9,
            "{} vs d {d}",
            out[0]
        );
        // Without the object, nothing: the robot it starts inside is not seen.
        assert_eq!(proximity_of(&[me, other], &[])[0], 0.0);
    }

    #[test]
    fn another_robots_gripper_disc_is_seen_before_its_body() {
        // Another robot 5 cm beyond sensor 0's surface point, facing back at us: its
        // gripper disc (r 0.01 at R ahead of its centre) sticks out 0.01 m towards us, so
        // the ray meets it at 0.05 − 0.01 = 0.04 m, not the body at 0.05 m.
        let me = Pose {
            x: 1.0,
            y: 3.0,
            heading: SENSOR0_AHEAD,
        };
        let other = Pose {
            x: 1.0 + 2.0 * ROBOT_RADIUS + 0.05,
            y: 3.0,
            heading: PI,
        };
        let out = proximity_of(&[me, other], &[]);
        let d = other.x - GRIPPER_OFFSET - GRIPPER_RADIUS - (me.x + ROBOT_RADIUS);
        assert!((d - (0.05 - 0.01)).abs() < 1e-8);
        assert!(
            (out[0] - proximity_value(Some(d))).abs() < 1e-9,
            "{}",
            out[0]
        );
        // Facing away, its gripper is hidden: the body at 0.05 m.
        let away = Pose {
            heading: 0.0,
            ..other
        };
        let out = proximity_of(&[me, away], &[]);
        assert!((out[0] - proximity_value(Some(0.05))).abs() < 1e-9);
    }

    #[test]
    fn an_entity_out_of_reach_is_not_seen() {
        // Object surface 0.11 m from the body surface straight ahead: beyond 0.1 m.
        let me = Pose {
            x: 1.0,
            y: 3.0,
            heading: SENSOR0_AHEAD,
        };
        let object = Point {
            x: 1.0 + ROBOT_RADIUS + 0.11 + OBJECT_RADIUS,
            y: 3.0,
        };
        assert_eq!(proximity_of(&[me], &[object]), [0.0; RING_SIZE]);
    }
}
