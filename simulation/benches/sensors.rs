//! Cost of sensing: `sense` for one foot-bot, and for a whole team, in a scene of
//! 8 robots and 10 objects (the largest team of the paper, all objects in play).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use simulation::body::{Point, Pose};
use simulation::sensors::{LIDAR_RAYS, Scene, SensorReadings, gripper_centres, sense};

/// 8 robots spread over the arena, a few close together (near the lights, in contact),
/// so that every prefilter has something to let through.
fn robots() -> Vec<Pose> {
    [
        (0.4, 0.4, 0.3),
        (0.62, 0.45, 2.0),
        (1.5, 0.8, -1.0),
        (1.0, 1.6, 1.57),
        (0.5, 2.8, 0.0),
        (1.4, 3.5, 3.0),
        (0.8, 4.6, -2.2),
        (1.3, 5.5, 0.9),
    ]
    .into_iter()
    .map(|(x, y, heading)| Pose { x, y, heading })
    .collect()
}

/// 10 objects: some in the source, some on the slope and in the cache, one next to a robot.
fn objects() -> Vec<Point> {
    [
        (0.3, 5.7),
        (0.7, 5.4),
        (1.1, 5.8),
        (1.6, 5.3),
        (1.9, 5.9),
        (1.2, 4.0),
        (0.9, 3.1),
        (0.5, 1.5),
        (1.15, 1.55),
        (0.5, 0.57),
    ]
    .into_iter()
    .map(|(x, y)| Point { x, y })
    .collect()
}

fn bench_sense(c: &mut Criterion) {
    let robots = robots();
    let objects = objects();
    let grippers = gripper_centres(&robots);
    let scene = Scene {
        robots: &robots,
        grippers: &grippers,
        objects: &objects,
    };
    let mut out = SensorReadings::default();
    let mut scan = [0.0; LIDAR_RAYS];

    c.bench_function("sense one robot (8 robots, 10 objects)", |b| {
        b.iter(|| sense(black_box(&scene), black_box(1), &mut out, None))
    });
    c.bench_function("sense one robot with its scan", |b| {
        b.iter(|| sense(black_box(&scene), black_box(1), &mut out, Some(&mut scan)))
    });
    c.bench_function("sense all 8 robots", |b| {
        b.iter(|| {
            for me in 0..robots.len() {
                sense(black_box(&scene), me, &mut out, None);
                black_box(&out);
            }
        })
    });
}

criterion_group!(benches, bench_sense);
criterion_main!(benches);
