//! What fewer physics sub-steps per tick change in behaviour (issues 2 and 9): the rule
//! scenes of `tests/rules.rs`, ARGoS's reference scenes and random episodes, at 1, 2, 5
//! and 10 sub-steps, side by side (engine dynamics2d, 10 solver passes).
//!
//! `cargo bench -p simulation --bench substeps`

use std::f64::consts::FRAC_PI_2;

#[path = "../tests/support/argos.rs"]
mod argos;
#[path = "../tests/support/genomes.rs"]
mod genomes;
use genomes::pseudo_random_network as network;

use controller::{Behaviour, WheelSpeeds};
use simulation::body::{OBJECT_RADIUS, Point, Pose, ROBOT_RADIUS};
use simulation::episode::{
    Episode, Layout, Scenario, SimulationSetting, run_episode, run_episode_traced,
};
use simulation::physics::PhysicsParams;

const STILL: WheelSpeeds = WheelSpeeds {
    left: 0.0,
    right: 0.0,
};
const FULL: WheelSpeeds = WheelSpeeds {
    left: 1.0,
    right: 1.0,
};

fn scene(substeps: u32, robots: Vec<Pose>, objects: Vec<Point>) -> Episode {
    let setting = SimulationSetting::PAPER.with_substeps(substeps);
    let mut scenario = Scenario::new(Behaviour::Generalist, robots.len(), &setting);
    scenario.objects = objects.len();
    Episode::with_layout(&scenario, 1, &Layout { robots, objects }).unwrap()
}

fn run(e: &mut Episode, ticks: u32, commands: &[WheelSpeeds]) {
    for _ in 0..ticks {
        e.step(commands).unwrap();
    }
}

fn worst_overlap_mm(substeps: u32) -> (f64, u32) {
    let mut worst: f64 = 0.0;
    let mut deliveries = 0;
    for seed in 0..12u64 {
        let net = network(seed, 4.0);
        let setting = SimulationSetting::PAPER.with_substeps(substeps);
        let scenario = Scenario::new(Behaviour::ALL[seed as usize % 3], 8, &setting);
        let (result, trace) = run_episode_traced(&scenario, seed, &[&net; 8]).unwrap();
        deliveries += result.deliveries;
        for t in &trace.ticks {
            let mut discs: Vec<(f64, f64, f64)> = t
                .robots
                .iter()
                .map(|r| (r.pose.x, r.pose.y, ROBOT_RADIUS))
                .collect();
            discs.extend(
                t.objects
                    .iter()
                    .flatten()
                    .map(|p| (p.x, p.y, OBJECT_RADIUS)),
            );
            for (i, a) in discs.iter().enumerate() {
                for b in &discs[i + 1..] {
                    worst = worst.max(a.2 + b.2 - (a.0 - b.0).hypot(a.1 - b.1));
                }
                worst = worst
                    .max(a.2 - a.0)
                    .max(a.0 + a.2 - 2.0)
                    .max(a.2 - a.1)
                    .max(a.1 + a.2 - 6.0);
            }
        }
    }
    (worst * 1e3, deliveries)
}

fn main() {
    println!("| measure | expected | 1 | 2 | 5 | 10 |");
    println!("|---|---|---|---|---|---|");
    let mut rows: Vec<(&str, &str, Vec<String>)> = vec![
        ("uphill climb in 1 s (m)", "0.200", vec![]),
        ("downhill descent in 0.5 s (m)", "0.750", vec![]),
        ("object slide on slope in 1 s (m)", "0.48894", vec![]),
        (
            "object rest y after sliding from y = 4",
            "just below 2",
            vec![],
        ),
        ("object pushed in 1 s at 0.5 m/s (m)", "≈ 0.5", vec![]),
        (
            "robot shoved by a robot at 1 m/s in 1 s (m)",
            "≈ 0.41",
            vec![],
        ),
        (
            "ARGoS reference scenes: worst distance from ARGoS at any tick (mm)",
            "0",
            vec![],
        ),
        (
            "worst overlap, 12 random 8-robot episodes (mm)",
            "small",
            vec![],
        ),
        ("deliveries, same 12 episodes", "—", vec![]),
        (
            "mean C_target, 8 generalists, 20 seeds, 1 genome",
            "—",
            vec![],
        ),
    ];
    for substeps in [1u32, 2, 5, 10] {
        let mut e = scene(
            substeps,
            vec![Pose {
                x: 1.0,
                y: 3.0,
                heading: FRAC_PI_2,
            }],
            vec![],
        );
        run(&mut e, 1, &[FULL]);
        let y0 = e.robot_poses()[0].y;
        run(&mut e, 10, &[FULL]);
        rows[0].2.push(format!("{:.4}", e.robot_poses()[0].y - y0));

        let mut e = scene(
            substeps,
            vec![Pose {
                x: 1.0,
                y: 4.8,
                heading: -FRAC_PI_2,
            }],
            vec![],
        );
        run(&mut e, 2, &[FULL]);
        let y0 = e.robot_poses()[0].y;
        run(&mut e, 5, &[FULL]);
        rows[1].2.push(format!("{:.4}", y0 - e.robot_poses()[0].y));

        let mut e = scene(
            substeps,
            vec![Pose {
                x: 1.8,
                y: 5.8,
                heading: 0.0,
            }],
            vec![Point { x: 1.0, y: 4.0 }],
        );
        run(&mut e, 10, &[STILL]);
        rows[2]
            .2
            .push(format!("{:.4}", 4.0 - e.object(0).unwrap().y));
        run(&mut e, 60, &[STILL]);
        rows[3].2.push(format!("{:.4}", e.object(0).unwrap().y));

        let a = Pose {
            x: 0.3,
            y: 5.75,
            heading: 0.0,
        };
        let object = Point {
            x: 0.3 + ROBOT_RADIUS + OBJECT_RADIUS + 0.001,
            y: 5.75,
        };
        let c = Pose {
            x: 0.3,
            y: 5.25,
            heading: 0.0,
        };
        let b = Pose {
            x: 0.3 + 2.0 * ROBOT_RADIUS + 0.13,
            y: 5.25,
            heading: 0.0,
        };
        let mut e = scene(substeps, vec![a, c, b], vec![object]);
        run(
            &mut e,
            10,
            &[
                WheelSpeeds {
                    left: 0.5,
                    right: 0.5,
                },
                FULL,
                STILL,
            ],
        );
        rows[4]
            .2
            .push(format!("{:.4}", e.object(0).unwrap().x - object.x));
        rows[5].2.push(format!("{:.4}", e.robot_poses()[2].x - b.x));

        let physics = PhysicsParams {
            substeps,
            ..PhysicsParams::default()
        };
        let worst = argos::SCENES
            .iter()
            .flat_map(|name| argos::deviations(name, physics).into_values())
            .map(|d| d.max_error)
            .fold(0.0, f64::max);
        rows[6].2.push(format!("{:.1}", worst * 1e3));

        let (overlap, deliveries) = worst_overlap_mm(substeps);
        rows[7].2.push(format!("{overlap:.1}"));
        rows[8].2.push(deliveries.to_string());

        let net = network(99, 1.0);
        let setting = SimulationSetting::PAPER.with_substeps(substeps);
        let scenario = Scenario::new(Behaviour::Generalist, 8, &setting);
        let total: u32 = (0..20)
            .map(|seed| run_episode(&scenario, seed, &[&net; 8]).unwrap().deliveries)
            .sum();
        rows[9].2.push(format!("{:.2}", f64::from(total) / 20.0));
    }
    for (name, expected, values) in rows {
        println!("| {name} | {expected} | {} |", values.join(" | "));
    }
}
