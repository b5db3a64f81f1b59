//! Episode speed: whole episodes against the bare physics floor, the time
//! split between physics, sensors, ANN and bookkeeping, and how time grows with the
//! team size S and the physics sub-steps per tick.
//!
//! `cargo bench -p simulation --bench episode` (single thread; medians of 5 repetitions).
//! Times are the thread's CPU time (`CLOCK_THREAD_CPUTIME_ID`), not wall time, so that
//! other processes on a shared machine do not count; caches still feel them.
//! `-- --quick` runs fewer episodes. Figures go into BENCHMARKS.md by hand.

use std::hint::black_box;

#[path = "../tests/support/genomes.rs"]
mod genomes;

fn random_network(salt: u64) -> Network {
    genomes::pseudo_random_network(salt, 1.0)
}

use controller::Network;
use simulation::arena::Floor;
use simulation::body::{Point, Pose};
use simulation::episode::{Scenario, SimulationSetting, Trace, run_episode, run_episode_traced};
use simulation::locomotion::drive_target;
use simulation::physics::{ArenaPhysics, PhysicsParams};
use simulation::sensors::{Scene, SensorReadings, gripper_centres, sense};
use simulation::slope::SlopeSpeedRule;

const REPETITIONS: usize = 5;

#[path = "../tests/support/cpu_time.rs"]
mod cpu_time;
use cpu_time::{median, thread_cpu_seconds};

/// Median over repetitions of the mean milliseconds per call of `f` over `n` calls.
fn time_ms(n: usize, mut f: impl FnMut(usize)) -> f64 {
    median(
        (0..REPETITIONS)
            .map(|_| {
                let start = thread_cpu_seconds();
                for i in 0..n {
                    f(i);
                }
                (thread_cpu_seconds() - start) * 1e3 / n as f64
            })
            .collect(),
    )
}

fn episode_ms(robots: usize, substeps: u32, episodes: usize, nets: &[Network]) -> f64 {
    let setting = SimulationSetting::PAPER.with_substeps(substeps);
    let scenario = Scenario::new(controller::Behaviour::Generalist, robots, &setting);
    time_ms(episodes, |i| {
        let net = &nets[i % nets.len()];
        black_box(run_episode(&scenario, i as u64, &vec![net; robots]).unwrap());
    })
}

/// The same bodies, the same drive targets, stepped with nothing else: no sensors, no
/// ANN, no deliveries — the physics floor of one episode.
fn physics_floor_ms(trace: &Trace, substeps: u32, repetitions: usize) -> f64 {
    let start = &trace.ticks[0];
    let drives: Vec<Vec<_>> = trace.ticks[..trace.ticks.len() - 1]
        .iter()
        .map(|t| {
            t.robots
                .iter()
                .map(|r| drive_target(r.pose, r.command, Floor::Areas, SlopeSpeedRule::Sign))
                .collect()
        })
        .collect();
    time_ms(repetitions, |_| {
        let mut physics = ArenaPhysics::new(
            PhysicsParams {
                substeps,
                ..PhysicsParams::default()
            },
            SimulationSetting::PAPER.tick_seconds(),
            Floor::Areas,
        );
        for object in start.objects.iter().flatten() {
            physics.add_object(*object);
        }
        for robot in &start.robots {
            physics.add_robot(robot.pose);
        }
        for tick in &drives {
            for (i, target) in tick.iter().enumerate() {
                physics.set_drive(i, *target);
            }
            physics.step_tick();
        }
        black_box(physics.robot_pose(0));
    })
}

/// Sensing every robot at every recorded tick.
fn sensors_ms(trace: &Trace, repetitions: usize) -> f64 {
    let scenes: Vec<(Vec<Point>, Vec<Pose>, Vec<Point>)> = trace
        .ticks
        .iter()
        .map(|t| {
            let robots: Vec<Pose> = t.robots.iter().map(|r| r.pose).collect();
            (
                gripper_centres(&robots),
                robots,
                t.objects.iter().flatten().copied().collect(),
            )
        })
        .collect();
    let mut out = SensorReadings::default();
    time_ms(repetitions, |_| {
        for (grippers, robots, objects) in &scenes {
            let scene = Scene {
                robots,
                grippers,
                objects,
            };
            for me in 0..robots.len() {
                sense(&scene, me, &mut out, None);
                black_box(&out);
            }
        }
    })
}

/// The ANN on every robot at every tick (inputs as the sensors give them).
fn ann_ms(trace: &Trace, net: &Network, repetitions: usize) -> f64 {
    let mut inputs = Vec::new();
    let mut out = SensorReadings::default();
    for t in &trace.ticks {
        let robots: Vec<_> = t.robots.iter().map(|r| r.pose).collect();
        let objects: Vec<Point> = t.objects.iter().flatten().copied().collect();
        let grippers = gripper_centres(&robots);
        for me in 0..robots.len() {
            sense(
                &Scene {
                    robots: &robots,
                    grippers: &grippers,
                    objects: &objects,
                },
                me,
                &mut out,
                None,
            );
            inputs.push(out.to_inputs());
        }
    }
    time_ms(repetitions, |_| {
        for x in &inputs {
            black_box(net.activate(x));
        }
    })
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let episodes = if quick { 4 } else { 10 };
    let nets: Vec<Network> = (0..episodes as u64).map(random_network).collect();

    println!(
        "## Episode time, full task, random genomes, single thread (median of {REPETITIONS} × {episodes} episodes)\n"
    );
    println!("| S | sub-steps | ms / episode | episodes / s | robot-ticks / s |");
    println!("|---|---|---|---|---|");
    for robots in [2, 4, 6, 8] {
        for substeps in [1, 2, 5, 10] {
            let ms = episode_ms(robots, substeps, episodes, &nets);
            println!(
                "| {robots} | {substeps} | {ms:.2} | {:.1} | {:.0} |",
                1e3 / ms,
                600.0 * robots as f64 * 1e3 / ms
            );
        }
    }

    println!("\n## Time split at 10 sub-steps (one episode, median of {REPETITIONS})\n");
    println!(
        "| S | episode ms | physics floor ms | sensors ms | ANN ms | bookkeeping ms | episode / floor | ARGoS ms | speed-up vs ARGoS |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (robots, argos) in [(2usize, 41.0), (8, 111.0)] {
        let scenario = Scenario::full_task(robots);
        let net = &nets[0];
        let (_, trace) = run_episode_traced(&scenario, 0, &vec![net; robots]).unwrap();
        let reps = if quick { 3 } else { 8 };
        let episode = time_ms(reps, |_| {
            black_box(run_episode(&scenario, 0, &vec![net; robots]).unwrap());
        });
        let floor = physics_floor_ms(&trace, 10, reps);
        let sensors = sensors_ms(&trace, reps);
        let ann = ann_ms(&trace, net, reps);
        let rest = episode - floor - sensors - ann;
        println!(
            "| {robots} | {episode:.2} | {floor:.2} | {sensors:.2} | {ann:.2} | {rest:.2} | {:.3} | {argos:.0} | {:.2} × |",
            episode / floor,
            argos / episode
        );
    }
}
