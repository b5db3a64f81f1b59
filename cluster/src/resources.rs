//! Resource hints for cluster jobs, from the CPU times of evolution episodes with
//! evolved genomes in BENCHMARKS.md ("The cost model, refitted": thread CPU time per
//! 60 s episode, one core, an idle machine).
//!
//! The episodes of the paper-regime campaign's archived best genomes (every S* from 1
//! to 8, every behaviour, both readings, each run's mean over its generations), and
//! four whole evolution runs timed from start to end, fit within 12 % a cost linear in
//! the robots S, in the sub-steps per tick k and in their product:
//! `0.92·S + (0.29 + 0.11·S)·k` ms (per robot 0.92 ms of sensors and network; the
//! physics 0.29 ms per sub-step for the objects and walls, plus 0.11 ms per robot), scaled
//! by the episode's length. Evolved genomes cost up to twice what random ones do (they
//! push objects and each other). The hints are upper bounds of a sort: twice the
//! estimate plus 10 minutes, so that a slower node or a loaded one still finishes;
//! `--time` overrides them.

use std::fmt;

use evolution::experiment::{EvolutionRun, Experiment};
use postevaluation::Part;

/// The ticks of an episode in BENCHMARKS.md's measurements (60 s at 10 ticks/s).
const BENCHMARK_TICKS: f64 = 600.0;
/// Parallel efficiency of one run's episodes on several threads (BENCHMARKS.md,
/// "Evolution": 90 % on 2 threads), assumed for any thread count.
const PARALLEL_EFFICIENCY: f64 = 0.9;
/// The time limit is this many times the estimate …
const SAFETY_FACTOR: f64 = 2.0;
/// … plus this margin for start-up, reading and writing logs (seconds).
const MARGIN_SECONDS: f64 = 600.0;
/// Memory per task asked for by default: not measured in BENCHMARKS.md; the largest
/// thing a task holds is a run's journal read back at the end (the paper's 5 000
/// generations × a 506-gene best genome ≈ 25 MB of JSON) or the post-evaluation's 27
/// best genomes per run, far below this.
pub const DEFAULT_MEMORY: &str = "1G";

/// Estimated CPU milliseconds of one episode of `robots` robots at `substeps`
/// sub-steps per tick and `ticks` ticks, on one core.
pub fn episode_cpu_ms(robots: u32, substeps: u32, ticks: u32) -> f64 {
    let (s, k) = (f64::from(robots), f64::from(substeps));
    (0.92 * s + (0.29 + 0.11 * s) * k) * f64::from(ticks) / BENCHMARK_TICKS
}

/// A duration in whole seconds, shown as Slurm's `HH:MM:SS` (hours may exceed 24).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Duration(pub u64);

impl fmt::Display for Duration {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = self.0;
        write!(f, "{:02}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
    }
}

impl Duration {
    /// Core-hours of `self` on `cpus` cores.
    pub fn core_hours(self, cpus: u32) -> f64 {
        self.0 as f64 * f64::from(cpus) / 3600.0
    }
}

/// Estimated CPU seconds of one evolutionary run (every generation, every individual
/// of the population one episode with S* robots).
pub fn run_cpu_seconds(experiment: &Experiment, run: &EvolutionRun) -> f64 {
    let simulation = experiment.simulation();
    f64::from(run.generations)
        * f64::from(experiment.ea().population)
        * episode_cpu_ms(
            run.identity.key.team_size,
            simulation.substeps_per_tick,
            simulation.episode_ticks(),
        )
        / 1000.0
}

/// Estimated CPU seconds of one part of the post-evaluation (its trials on the full
/// task with S robots).
pub fn part_cpu_seconds(experiment: &Experiment, part: Part) -> f64 {
    let simulation = experiment.simulation();
    part.trials(experiment).len() as f64
        * episode_cpu_ms(
            part.team_size,
            simulation.substeps_per_tick,
            simulation.episode_ticks(),
        )
        / 1000.0
}

/// The wall time of `cpu_seconds` on `cpus` threads.
pub fn wall_seconds(cpu_seconds: f64, cpus: u32) -> f64 {
    if cpus <= 1 {
        cpu_seconds
    } else {
        cpu_seconds / (f64::from(cpus) * PARALLEL_EFFICIENCY)
    }
}

/// The time limit to ask for a task of `cpu_seconds` on `cpus` threads: twice the
/// estimated wall time plus 10 minutes, rounded up to whole minutes.
pub fn time_limit(cpu_seconds: f64, cpus: u32) -> Duration {
    let seconds = wall_seconds(cpu_seconds, cpus) * SAFETY_FACTOR + MARGIN_SECONDS;
    Duration((seconds / 60.0).ceil() as u64 * 60)
}

/// Seconds before the time limit at which Slurm warns a task (`--signal`): enough
/// for three generations of the slowest run on `cpus` threads, at least 2 minutes
/// (Slurm delivers the signal up to a minute late).
pub fn warning_seconds(experiment: &Experiment, cpus: u32) -> u64 {
    let slowest = experiment
        .evolution_runs()
        .map(|run| run_cpu_seconds(experiment, &run) / f64::from(run.generations.max(1)))
        .fold(0.0, f64::max);
    (wall_seconds(slowest, cpus) * 3.0).ceil().max(120.0) as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cost_model_matches_the_benchmark_figures_within_twelve_percent() {
        // BENCHMARKS.md, "The cost model, refitted" (S, sub-steps, ms per 60 s episode):
        // the archived best genomes' run means at k = 10, both readings pooled; the
        // S = 2 and S = 8 "edge" runs at k = 1 and 5; four whole evolution runs.
        let measured = [
            (1, 10, 5.39),
            (2, 10, 6.56),
            (3, 10, 9.19),
            (4, 10, 11.07),
            (6, 10, 15.11),
            (8, 10, 18.25),
            (1, 1, 1.25),
            (1, 5, 2.88),
            (2, 1, 2.38),
            (2, 5, 4.76),
            (4, 1, 4.20),
            (4, 5, 7.73),
            (8, 1, 7.63),
            (8, 5, 14.90),
            (2, 10, 7.70),
            (8, 10, 19.76),
            (1, 10, 4.85),
            (2, 10, 7.79),
        ];
        for (robots, substeps, ms) in measured {
            let estimate = episode_cpu_ms(robots, substeps, 600);
            assert!(
                (estimate - ms).abs() / ms < 0.12,
                "S = {robots}, k = {substeps}: {estimate:.1} ms against {ms}"
            );
        }
    }

    #[test]
    fn the_paper_grid_costs_what_benchmarks_says() {
        let experiment = Experiment::load(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../experiments/paper.toml"),
            &[],
        )
        .unwrap();
        let hours: f64 = experiment
            .evolution_runs()
            .map(|run| run_cpu_seconds(&experiment, &run))
            .sum::<f64>()
            / 3600.0;
        // BENCHMARKS.md, "The cost model, refitted": ≈ 56 core-hours for the paper's
        // evolution at the evolved-genome costs.
        assert!((50.0..62.0).contains(&hours), "{hours:.1} core-hours");
    }

    #[test]
    fn limits_are_whole_minutes_in_slurm_notation() {
        assert_eq!(Duration(3 * 3600 + 4 * 60 + 5).to_string(), "03:04:05");
        assert_eq!(Duration(30 * 3600).to_string(), "30:00:00");
        // 1 h of CPU on 1 core: 2 h + 10 min.
        assert_eq!(time_limit(3600.0, 1), Duration(2 * 3600 + 600));
        assert_eq!(time_limit(0.5, 4).0 % 60, 0);
    }
}
