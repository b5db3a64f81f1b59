//! `evolved_cost`: the CPU time of evolution episodes with evolved genomes, for the
//! cluster cost model (`cluster::resources`, BENCHMARKS.md "The cost model, refitted").
//!
//! For every run archive under ARCHIVES (`evolution_node archive`'s folders of
//! `best-g<N>.json`), each archived best genome is evaluated on EPISODES episodes of
//! its own run's setting (behaviour, S*, and the experiment's simulation), one thread,
//! and the thread CPU time per episode is printed as CSV, one line per genome; with
//! `--random N`, N random generation-1 genomes (genes uniform in [−1, 1]) of each
//! (behaviour, S*) are timed too, as generation 0.
//!
//! ```text
//! cargo build --release -p evolution_node --example evolved_cost
//! target/release/examples/evolved_cost EXPERIMENT ARCHIVES [EPISODES] [--random N] [--set K=V]…
//! ```

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use controller::GenomeFile;
use controller::genome::GENOME_LENGTH;
use evolution::experiment::{Experiment, Override};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use simulation::episode::{EvolutionSetting, SimulationSetting};

// The benches' thread CPU clock (sim_node's benches include it the same way).
#[path = "../../simulation/tests/support/cpu_time.rs"]
mod cpu_time;
use cpu_time::thread_cpu_seconds;

const USAGE: &str =
    "usage: evolved_cost EXPERIMENT ARCHIVES [EPISODES] [--random N] [--set KEY=VALUE]…";

/// Milliseconds of thread CPU time per episode of `genes` in `setting`.
fn ms_per_episode(setting: &EvolutionSetting, genes: &[f64], episodes: u64) -> Result<f64> {
    let start = thread_cpu_seconds();
    for seed in 1..=episodes {
        setting.fitness(seed, genes)?;
    }
    Ok((thread_cpu_seconds() - start) * 1e3 / episodes as f64)
}

struct Arguments {
    experiment: PathBuf,
    archives: PathBuf,
    episodes: u64,
    random: u32,
    overrides: Vec<Override>,
}

fn arguments() -> Result<Arguments> {
    let mut positional = Vec::new();
    let (mut random, mut overrides) = (0, Vec::new());
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--random" => random = args.next().context(USAGE)?.parse()?,
            "--set" => overrides.push(args.next().context(USAGE)?.parse()?),
            _ => positional.push(arg),
        }
    }
    let (experiment, archives, episodes) = match positional.as_slice() {
        [e, a] => (e, a, 10),
        [e, a, k] => (e, a, k.parse().context("EPISODES")?),
        _ => bail!(USAGE),
    };
    Ok(Arguments {
        experiment: experiment.into(),
        archives: archives.into(),
        episodes,
        random,
        overrides,
    })
}

fn archived_genomes(archives: &Path) -> Result<Vec<PathBuf>> {
    let mut genomes = Vec::new();
    for run in std::fs::read_dir(archives).with_context(|| archives.display().to_string())? {
        let run = run?.path();
        if !run.is_dir() {
            continue;
        }
        for file in std::fs::read_dir(&run)? {
            let file = file?.path();
            let name = file.file_name().unwrap_or_default().to_string_lossy();
            if name.starts_with("best-g") && name.ends_with(".json") {
                genomes.push(file);
            }
        }
    }
    genomes.sort();
    Ok(genomes)
}

fn run() -> Result<()> {
    let arguments = arguments()?;
    let experiment = Experiment::load(&arguments.experiment, &arguments.overrides)?;
    let simulation: SimulationSetting = experiment.simulation().setting();
    println!("experiment,behaviour,team_size,run,generation,ms_per_episode");
    let mut settings = BTreeSet::new();
    for path in archived_genomes(&arguments.archives)? {
        let file = GenomeFile::load(&path)?;
        let setting = EvolutionSetting {
            behaviour: file.behaviour,
            team_size: file.team_size,
            simulation,
        };
        let ms = ms_per_episode(&setting, file.genome.genes(), arguments.episodes)?;
        println!(
            "{},{},{},{},{},{ms:.3}",
            experiment.name(),
            file.behaviour,
            file.team_size,
            file.run,
            file.generation
        );
        settings.insert((file.behaviour, file.team_size));
    }
    for (behaviour, team_size) in settings {
        let setting = EvolutionSetting {
            behaviour,
            team_size,
            simulation,
        };
        for genome in 0..arguments.random {
            let mut rng = ChaCha8Rng::seed_from_u64(u64::from(genome));
            let genes: Vec<f64> = (0..GENOME_LENGTH)
                .map(|_| rng.random_range(-1.0..=1.0))
                .collect();
            let ms = ms_per_episode(&setting, &genes, arguments.episodes)?;
            println!(
                "{},{behaviour},{team_size},{genome},0,{ms:.3}",
                experiment.name()
            );
        }
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("evolved_cost: {e:#}");
            ExitCode::FAILURE
        }
    }
}
