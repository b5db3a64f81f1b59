//! The physics' stepping side by side: for each number of sub-steps and solver passes,
//! the episode's CPU time at S = 2 and 8, how far ARGoS's reference scenes end up from
//! ARGoS's trajectories, and the freeze metric with random and with the committed
//! evolved genomes — so that the default is chosen on evidence.
//!
//! `cargo bench -p simulation --bench stepping` (single thread; thread CPU time, medians
//! of alternating rounds). `-- --quick` runs fewer episodes.

use std::hint::black_box;
use std::path::Path;

#[path = "../tests/support/argos.rs"]
mod argos;
#[path = "../tests/support/genomes.rs"]
mod genomes;

use controller::{GenomeFile, Network};
use simulation::arena::Floor;
use simulation::episode::{FreezeTime, Scenario, freeze_time, run_episode, run_episode_traced};
use simulation::physics::PhysicsParams;

#[path = "../tests/support/cpu_time.rs"]
mod cpu_time;
use cpu_time::{median, thread_cpu_seconds};

/// A team: one network per robot.
struct Team {
    label: &'static str,
    scenario: Scenario,
    networks: Vec<Network>,
}

impl Team {
    fn controllers(&self) -> Vec<&Network> {
        let n = self.scenario.robots;
        (0..n)
            .map(|i| &self.networks[i * self.networks.len() / n])
            .collect()
    }
}

/// A committed genome: `pass` is `first-pass` (evolved on the first pass's rapier
/// physics) or `.` (the second pass, on dynamics2d).
fn genome(pass: &str, name: &str) -> Network {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../docs/reproduction")
        .join(pass)
        .join("genomes")
        .join(name);
    let file = GenomeFile::load(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    Network::new(&file.genome)
}

fn teams(physics: PhysicsParams) -> Vec<Team> {
    let with = |mut s: Scenario| {
        s.setting.physics = physics;
        s
    };
    vec![
        Team {
            label: "random, S = 2",
            scenario: with(Scenario::full_task(2)),
            networks: vec![genomes::pseudo_random_network(0, 1.0)],
        },
        Team {
            label: "random, S = 8",
            scenario: with(Scenario::full_task(8)),
            networks: vec![genomes::pseudo_random_network(0, 1.0)],
        },
        Team {
            label: "first pass's generalist S = 8",
            scenario: with(Scenario::full_task(8)),
            networks: vec![genome("first-pass", "generalist-s8-run0-g140.json")],
        },
        Team {
            label: "first pass's specialists S = 8",
            scenario: with(Scenario::full_task(8)),
            networks: vec![
                genome("first-pass", "dropper-s4-run0-g70.json"),
                genome("first-pass", "collector-s4-run0-g70.json"),
            ],
        },
        Team {
            label: "second pass's generalist S = 8",
            scenario: with(Scenario::full_task(8)),
            networks: vec![genome(".", "generalist-s8-run0-g140.json")],
        },
        Team {
            label: "second pass's specialists S = 8",
            scenario: with(Scenario::full_task(8)),
            networks: vec![
                genome(".", "dropper-s4-run0-g70.json"),
                genome(".", "collector-s4-run0-g70.json"),
            ],
        },
    ]
}

/// Median over `rounds` of the mean CPU milliseconds per episode over `episodes` seeds.
fn episode_ms(team: &Team, episodes: u64, rounds: usize) -> f64 {
    let controllers = team.controllers();
    median(
        (0..rounds)
            .map(|_| {
                let start = thread_cpu_seconds();
                for seed in 0..episodes {
                    black_box(run_episode(&team.scenario, seed, &controllers).unwrap());
                }
                (thread_cpu_seconds() - start) * 1e3 / episodes as f64
            })
            .collect(),
    )
}

fn freeze(team: &Team, episodes: u64) -> (FreezeTime, u32) {
    let controllers = team.controllers();
    let mut time = FreezeTime::default();
    let mut deliveries = 0;
    for seed in 0..episodes {
        let (result, trace) = run_episode_traced(&team.scenario, seed, &controllers).unwrap();
        time.add(freeze_time(&trace, Floor::Areas));
        deliveries += result.deliveries;
    }
    (time, deliveries)
}

fn worst_argos_error(physics: PhysicsParams) -> (f64, &'static str) {
    let mut worst = (0.0, "");
    for name in argos::SCENES {
        for d in argos::deviations(name, physics).values() {
            if d.max_error > worst.0 {
                worst = (d.max_error, name);
            }
        }
    }
    worst
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let (episodes, rounds, freeze_episodes) = if quick { (3, 3, 5) } else { (10, 7, 20) };
    let settings = [
        ("dynamics2d", PhysicsParams::default()),
        (
            "dynamics2d",
            PhysicsParams {
                substeps: 5,
                ..PhysicsParams::default()
            },
        ),
        (
            "dynamics2d",
            PhysicsParams {
                substeps: 2,
                ..PhysicsParams::default()
            },
        ),
        (
            "dynamics2d",
            PhysicsParams {
                solver_iterations: 4,
                ..PhysicsParams::default()
            },
        ),
    ];

    println!("## ARGoS reference scenes: largest distance from ARGoS's trajectory at any tick\n");
    println!("| engine | sub-steps | iterations | worst error (m) | in scene |");
    println!("|---|---|---|---|---|");
    for (label, p) in settings {
        let (error, scene) = worst_argos_error(p);
        println!(
            "| {label} | {} | {} | {error:.2e} | {scene} |",
            p.substeps, p.solver_iterations
        );
    }

    println!(
        "\n## CPU ms per 60 s episode, full task, one thread (median of {rounds} alternating rounds × {episodes} seeds)\n"
    );
    let labels: Vec<&str> = teams(PhysicsParams::default())
        .iter()
        .map(|t| t.label)
        .collect();
    println!(
        "| engine | sub-steps | iterations | {} |",
        labels.join(" | ")
    );
    println!("|---|---|---|{}", "---|".repeat(labels.len()));
    // Alternate the settings inside every round so that machine load hits all alike.
    let all: Vec<Vec<Team>> = settings.iter().map(|(_, p)| teams(*p)).collect();
    let mut samples = vec![vec![Vec::new(); labels.len()]; settings.len()];
    for _ in 0..rounds {
        for (s, teams) in all.iter().enumerate() {
            for (t, team) in teams.iter().enumerate() {
                samples[s][t].push(episode_ms(team, episodes, 1));
            }
        }
    }
    for ((label, p), row) in settings.iter().zip(samples) {
        let cells: Vec<String> = row
            .into_iter()
            .map(|xs| format!("{:.2}", median(xs)))
            .collect();
        println!(
            "| {label} | {} | {} | {} |",
            p.substeps,
            p.solver_iterations,
            cells.join(" | ")
        );
    }

    println!(
        "\n## Freeze metric ({freeze_episodes} episodes each): share of robot-time told to move ≥ 0.1 m/s but moving < 1 cm per tick for ≥ 2 s / of it, the share not explained by being boxed in (mean deliveries per episode)\n"
    );
    println!("| engine | sub-steps | {} |", labels.join(" | "));
    println!("|---|---|{}", "---|".repeat(labels.len()));
    for ((label, p), teams) in settings.iter().zip(&all) {
        let cells: Vec<String> = teams
            .iter()
            .map(|team| {
                let (time, deliveries) = freeze(team, freeze_episodes);
                format!(
                    "{:.1} % / {:.1} % ({:.2})",
                    100.0 * time.share(),
                    100.0 * time.unexplained_share(),
                    deliveries as f64 / freeze_episodes as f64
                )
            })
            .collect();
        println!("| {label} | {} | {} |", p.substeps, cells.join(" | "));
    }
}
