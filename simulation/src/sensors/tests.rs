//! Properties of [`sense`] as a whole: ranges, independence of the order of the other
//! entities, and agreement of the prefiltered ray casting with a brute-force one.

use super::geometry::{Vec2, ray_disc};
use super::*;
use crate::arena::{ARENA_LENGTH, ARENA_WIDTH};
use crate::body::{GRIPPER_RADIUS, OBJECT_RADIUS, ROBOT_RADIUS};
use proptest::prelude::*;

fn sensed(robots: &[Pose], objects: &[Point], me: usize) -> (SensorReadings, [f64; LIDAR_RAYS]) {
    let mut out = SensorReadings::default();
    let mut scan = [f64::NAN; LIDAR_RAYS];
    let grippers = gripper_centres(robots);
    let scene = Scene {
        robots,
        grippers: &grippers,
        objects,
    };
    sense(&scene, me, &mut out, Some(&mut scan));
    (out, scan)
}

#[test]
fn the_lidar_alone_casts_the_scan_that_sense_writes() {
    // Pressed into the west wall (every ray cast) and in the open, beside a robot.
    let robots = [
        Pose {
            x: 0.08,
            y: 3.0,
            heading: 2.5,
        },
        Pose {
            x: 0.5,
            y: 3.2,
            heading: -1.0,
        },
        Pose {
            x: 1.0,
            y: 4.0,
            heading: 0.3,
        },
    ];
    let grippers = gripper_centres(&robots);
    let scene = Scene {
        robots: &robots,
        grippers: &grippers,
        objects: &[Point { x: 0.6, y: 3.5 }],
    };
    for me in 0..robots.len() {
        let (_, scan) = sensed(&robots, scene.objects, me);
        assert_eq!(
            lidar_scan(&scene, me).map(f64::to_bits),
            scan.map(f64::to_bits)
        );
    }
}

#[test]
fn inputs_come_in_spec_order() {
    let readings = SensorReadings {
        light: std::array::from_fn(|i| i as f64),
        proximity: std::array::from_fn(|i| 100.0 + i as f64),
        ground: std::array::from_fn(|i| 200.0 + i as f64),
        lidar: std::array::from_fn(|i| 300.0 + i as f64),
    };
    let inputs = readings.to_inputs();
    assert_eq!(INPUT_COUNT, 60);
    assert_eq!((inputs[0], inputs[23]), (0.0, 23.0));
    assert_eq!((inputs[24], inputs[47]), (100.0, 123.0));
    assert_eq!((inputs[48], inputs[51]), (200.0, 203.0));
    assert_eq!((inputs[52], inputs[59]), (300.0, 307.0));
}

#[test]
fn ring_and_ray_angles_follow_the_spec() {
    // 7.5° + 15°·i and 5°·m.
    assert!((ring_angle(0) - 7.5f64.to_radians()).abs() < 1e-15);
    assert!((ring_angle(23) - 352.5f64.to_radians()).abs() < 1e-14);
    assert!((lidar_ray_angle(9) - 45f64.to_radians()).abs() < 1e-15);
}

#[test]
fn sensing_without_a_scan_gives_the_same_readings() {
    let robots = [
        Pose {
            x: 0.4,
            y: 0.3,
            heading: 2.0,
        },
        Pose {
            x: 0.6,
            y: 0.5,
            heading: 0.0,
        },
    ];
    let objects = [Point { x: 0.3, y: 0.5 }];
    let (with_scan, _) = sensed(&robots, &objects, 0);
    let mut without = SensorReadings::default();
    sense(
        &Scene {
            robots: &robots,
            grippers: &gripper_centres(&robots),
            objects: &objects,
        },
        0,
        &mut without,
        None,
    );
    assert_eq!(with_scan, without);
}

#[test]
fn a_robot_in_the_target_corner_senses_everything_at_once() {
    // At (0.2, 0.3) facing +x, with another robot 0.2 m ahead and an object behind:
    // light from every lamp, ground 0 (target), walls and the robot in the LiDAR.
    let robots = [
        Pose {
            x: 0.2,
            y: 0.3,
            heading: 0.0,
        },
        Pose {
            x: 0.4,
            y: 0.3,
            heading: 1.0,
        },
    ];
    let objects = [Point {
        x: 0.2 - ROBOT_RADIUS - 0.02 - OBJECT_RADIUS,
        y: 0.3,
    }];
    let (out, scan) = sensed(&robots, &objects, 0);
    assert_eq!(out.ground, [0.0; GROUND_SENSORS]);
    assert!(out.light.iter().any(|&v| v > 0.0));
    // Ray 0 meets the other robot after 0.2 − 2R; proximity sensors 0 and 23 (±7.5°)
    // see it, sensors 11 and 12 (±7.5° off the back) the object 0.02 m away.
    assert!((scan[0] - (0.2 - 2.0 * ROBOT_RADIUS)).abs() < 1e-12);
    assert!(out.proximity[0] > 0.0 && out.proximity[23] > 0.0);
    // Object centre D = R + 0.07 = 0.155 m behind; rays 7.5° off its bearing enter it at
    // D · cos 7.5° − √(0.05² − (D · sin 7.5°)²) − R = 0.02295 m from the surface:
    // 0.0100527 / (0.02295 + 0.000163144) = 0.4349.
    let (s, c) = 7.5f64.to_radians().sin_cos();
    let d = ROBOT_RADIUS + 0.07;
    let hit = d * c - (OBJECT_RADIUS * OBJECT_RADIUS - (d * s).powi(2)).sqrt() - ROBOT_RADIUS;
    let expected = 0.0100527 / (hit + 0.000163144);
    assert!((expected - 0.4349).abs() < 1e-4);
    assert!(
        (out.proximity[11] - expected).abs() < 1e-9 && (out.proximity[12] - expected).abs() < 1e-9
    );
}

/// Poses anywhere in the arena (overlaps allowed: sensing must stay sane), any heading.
fn pose() -> impl Strategy<Value = Pose> {
    (0.0..=ARENA_WIDTH, 0.0..=ARENA_LENGTH, -20.0..20.0f64).prop_map(|(x, y, heading)| Pose {
        x,
        y,
        heading,
    })
}

fn point() -> impl Strategy<Value = Point> {
    (0.0..=ARENA_WIDTH, 0.0..=ARENA_LENGTH).prop_map(|(x, y)| Point { x, y })
}

/// A scene of 1..=8 robots and 0..=10 objects, and the index of the sensing robot.
fn scene() -> impl Strategy<Value = (Vec<Pose>, Vec<Point>, usize)> {
    (
        prop::collection::vec(pose(), 1..=8),
        prop::collection::vec(point(), 0..=10),
    )
        .prop_flat_map(|(robots, objects)| {
            let n = robots.len();
            (Just(robots), Just(objects), 0..n)
        })
}

/// Nearest hit along a ray from the body surface, by testing every wall, every other
/// robot's body and gripper disc and (if `with_objects`) every object, each by the rule
/// of Chipmunk's segment queries: a shape the ray starts inside is not hit. What the
/// prefiltered code must reproduce.
fn brute_force_hit(
    robots: &[Pose],
    objects: &[Point],
    me: usize,
    angle: f64,
    with_objects: bool,
) -> f64 {
    let p = robots[me];
    let dir = Vec2::unit(p.heading + angle);
    let origin = Vec2::new(p.x, p.y).add_scaled(dir, ROBOT_RADIUS);
    // Each wall as its inner face: the start must lie on the arena's side of it.
    let walls = [
        (origin.x, -dir.x),
        (ARENA_WIDTH - origin.x, dir.x),
        (origin.y, -dir.y),
        (ARENA_LENGTH - origin.y, dir.y),
    ];
    let mut nearest = f64::INFINITY;
    for (room, towards) in walls {
        if room >= 0.0 && towards > 0.0 {
            nearest = nearest.min(room / towards);
        }
    }
    let discs = robots
        .iter()
        .enumerate()
        .filter(|&(j, _)| j != me)
        .flat_map(|(_, q)| {
            [
                (Point { x: q.x, y: q.y }, ROBOT_RADIUS),
                (q.gripper_centre(), GRIPPER_RADIUS),
            ]
        })
        .chain(
            objects
                .iter()
                .filter(|_| with_objects)
                .map(|&o| (o, OBJECT_RADIUS)),
        );
    for (centre, radius) in discs {
        if let Some(hit) = ray_disc(Vec2::from(centre).sub(origin), dir, radius, 0.0) {
            nearest = nearest.min(hit);
        }
    }
    nearest
}

fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() < 1e-9
}

proptest! {
    #[test]
    fn every_value_is_in_the_unit_interval((robots, objects, me) in scene()) {
        let (out, scan) = sensed(&robots, &objects, me);
        for v in out.to_inputs() {
            prop_assert!((0.0..=1.0).contains(&v), "{v} in {out:?}");
        }
        for r in scan {
            prop_assert!(r == f64::INFINITY || (0.0..=LIDAR_RANGE).contains(&r), "{r}");
        }
    }

    #[test]
    fn sensing_ignores_the_order_of_other_robots_and_objects(
        (robots, objects, me, order, object_order) in scene().prop_flat_map(|(r, o, me)| {
            let robot_order = Just((0..r.len()).collect::<Vec<_>>()).prop_shuffle();
            let object_order = Just((0..o.len()).collect::<Vec<_>>()).prop_shuffle();
            (Just(r), Just(o), Just(me), robot_order, object_order)
        })
    ) {
        let reordered: Vec<Pose> = order.iter().map(|&i| robots[i]).collect();
        let reordered_objects: Vec<Point> = object_order.iter().map(|&i| objects[i]).collect();
        let new_me = order.iter().position(|&i| i == me).unwrap();
        let (a, scan_a) = sensed(&robots, &objects, me);
        let (b, scan_b) = sensed(&reordered, &reordered_objects, new_me);
        prop_assert_eq!(a, b);
        prop_assert_eq!(scan_a.map(f64::to_bits), scan_b.map(f64::to_bits));
    }

    #[test]
    fn lidar_rays_agree_with_brute_force((robots, objects, me) in scene()) {
        let (out, scan) = sensed(&robots, &objects, me);
        let mut sector_nearest = [f64::INFINITY; LIDAR_SECTORS];
        for (m, &range) in scan.iter().enumerate() {
            let hit = brute_force_hit(&robots, &objects, me, lidar_ray_angle(m), false);
            let expected = if hit <= LIDAR_RANGE { hit } else { f64::INFINITY };
            prop_assert!(close(range, expected), "ray {m}: {range} vs {expected}");
            let k = ((m + 4) / 9) % LIDAR_SECTORS;
            sector_nearest[k] = sector_nearest[k].min(hit);
        }
        for (k, (&value, nearest)) in out.lidar.iter().zip(sector_nearest).enumerate() {
            let expected = 1.0 - nearest.min(LIDAR_RANGE) / LIDAR_RANGE;
            prop_assert!(close(value, expected), "sector {k}: {value} vs {expected}");
        }
    }

    #[test]
    fn proximity_rays_agree_with_brute_force((robots, objects, me) in scene()) {
        let (out, _) = sensed(&robots, &objects, me);
        for i in 0..RING_SIZE {
            let hit = brute_force_hit(&robots, &objects, me, ring_angle(i), true);
            let expected = proximity_value(Some(hit));
            prop_assert!(close(out.proximity[i], expected), "sensor {i}: {} vs {expected}", out.proximity[i]);
        }
    }
}
