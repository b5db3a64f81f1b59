//! The command line: raw flags (clap) → one validated experiment → the library.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use controller_node::Behaviour;
use evolution_node::evaluation::Workers;
use evolution_node::experiment::{EvolutionRun, Experiment, Override};
use evolution_node::runlog::{best_genome, best_of_run};
use evolution_node::runner::evolve;

use crate::progress::Bars;

/// Evolves foraging controllers as in "The Evaluation Cost of Task Specialization in
/// Evolutionary Multi-Robot Systems": generalists against dropper/collector specialists.
#[derive(Debug, Parser)]
#[command(name = "evolution_node", version = msgs::SOFTWARE_VERSION, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Runs every evolutionary run of an experiment, side by side on the available
    /// cores, each recorded in <output_dir>/evolution/<behaviour>-s<S*>-run<r>/.
    Evolve(EvolveArgs),
    /// Evolves (as `evolve`), then post-evaluates and reports.
    Run(EvolveArgs),
    /// Writes the best genome of one generation of a run as a genome file for
    /// controller_node.
    ExtractGenome(ExtractArgs),
    /// Post-evaluates the evolved runs on disk, then writes statistics, figures and
    /// report (what `run` does after evolving).
    PostEvaluate(ExperimentArgs),
    /// Writes statistics, figures and report again from the trial table on disk,
    /// without re-running the trials.
    Report(ExperimentArgs),
}

#[derive(Debug, Args)]
struct ExperimentArgs {
    /// The experiment file (TOML) whose runs to read, e.g. experiments/small.toml.
    experiment: PathBuf,
    /// Overrides a field of the experiment, as for `evolve`; repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<Override>,
}

#[derive(Debug, Args)]
struct EvolveArgs {
    /// The experiment file (TOML), e.g. experiments/small.toml.
    experiment: PathBuf,
    /// Overrides a field of the experiment, e.g. `--set ea.population=48` or
    /// `--set behaviours.generalist.generations=100`; repeatable, applied in order.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    set: Vec<Override>,
    /// Continues runs that were interrupted (killed at any moment) from their last
    /// recorded generation; the finished logs equal those of uninterrupted runs.
    /// Finished runs are always skipped.
    #[arg(long)]
    resume: bool,
    /// Worker threads for all runs and episodes together (default: RAYON_NUM_THREADS,
    /// else one per core). The results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    threads: Option<u32>,
    /// Evolves only the runs of this behaviour (generalist, dropper, collector),
    /// optionally of one team size S* (e.g. `generalist:4`); repeatable.
    #[arg(long, value_name = "BEHAVIOUR[:S*]")]
    only: Vec<Selection>,
    /// Where the episodes are simulated: `in-process` (threads of this process) or
    /// `dds` (sim_node workers over DDS).
    #[arg(long, value_name = "WORKERS", default_value = "in-process")]
    workers: Workers,
}

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("which").required(true).args(["generation", "best_of_run"])))]
struct ExtractArgs {
    /// The run directory, e.g. bags/small/evolution/generalist-s2-run0.
    run_dir: PathBuf,
    /// The generation whose best genome to write (1 = the initial population).
    #[arg(long, value_name = "G")]
    generation: Option<u32>,
    /// Writes the best genome of the whole run instead: the highest best fitness of
    /// any generation (ties: the earliest).
    #[arg(long)]
    best_of_run: bool,
    /// The genome file to write.
    #[arg(short, long, value_name = "FILE")]
    output: PathBuf,
}

/// `--only behaviour[:S*]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Selection {
    behaviour: Behaviour,
    team_size: Option<u32>,
}

impl std::str::FromStr for Selection {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let (name, size) = match text.split_once(':') {
            Some((name, size)) => (name, Some(size)),
            None => (text, None),
        };
        let behaviour = name.parse::<Behaviour>().map_err(|e| e.to_string())?;
        let team_size = size
            .map(|s| {
                s.parse::<u32>()
                    .map_err(|_| format!("S* {s:?} in {text:?} is not a whole number"))
            })
            .transpose()?;
        Ok(Self {
            behaviour,
            team_size,
        })
    }
}

impl Selection {
    fn matches(&self, run: &EvolutionRun) -> bool {
        self.behaviour == run.identity.behaviour
            && self.team_size.is_none_or(|s| s == run.identity.team_size)
    }
}

/// Carries out the command.
pub fn execute(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Evolve(args) => {
            evolve_experiment(&args)?;
            Ok(())
        }
        Command::Run(args) => {
            let experiment = evolve_experiment(&args)?;
            evolution_node::pipeline::after_evolution(&experiment, &mut std::io::stdout().lock())
                .context("after evolution")
        }
        Command::ExtractGenome(args) => extract_genome(&args),
        Command::PostEvaluate(args) => {
            let experiment = load_experiment(&args)?;
            evolution_node::pipeline::after_evolution(&experiment, &mut std::io::stdout().lock())
                .context("post-evaluation")
        }
        Command::Report(args) => {
            let experiment = load_experiment(&args)?;
            evolution_node::pipeline::report_again(&experiment, &mut std::io::stdout().lock())
                .context("report")
        }
    }
}

fn load_experiment(args: &ExperimentArgs) -> Result<Experiment> {
    Experiment::load(&args.experiment, &args.set)
        .with_context(|| format!("experiment {}", args.experiment.display()))
}

/// The runs of `experiment` that `only` selects (all if empty); every selection must
/// match a run.
fn selected_runs(experiment: &Experiment, only: &[Selection]) -> Result<Vec<EvolutionRun>> {
    let runs: Vec<EvolutionRun> = experiment.evolution_runs().collect();
    for selection in only {
        if !runs.iter().any(|run| selection.matches(run)) {
            bail!(
                "--only {}{}: the experiment evolves no such runs",
                selection.behaviour,
                selection
                    .team_size
                    .map(|s| format!(":{s}"))
                    .unwrap_or_default()
            );
        }
    }
    Ok(runs
        .into_iter()
        .filter(|run| only.is_empty() || only.iter().any(|s| s.matches(run)))
        .collect())
}

fn evolve_experiment(args: &EvolveArgs) -> Result<Experiment> {
    let experiment = Experiment::load(&args.experiment, &args.set)
        .with_context(|| format!("experiment {}", args.experiment.display()))?;
    let runs = selected_runs(&experiment, &args.only)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.threads.map_or(0, |n| n as usize))
        .build()
        .context("cannot start the worker threads")?;
    let bars = Bars::new(&runs, experiment.ea().population);
    bars.note(&format!(
        "{}: {} runs on {} threads, output in {}",
        experiment.name(),
        runs.len(),
        pool.current_num_threads(),
        experiment.output_dir().join("evolution").display()
    ));
    pool.install(|| evolve(&experiment, &runs, args.workers, args.resume, &bars))
        .with_context(|| format!("evolving {}", experiment.name()))?;
    Ok(experiment)
}

fn extract_genome(args: &ExtractArgs) -> Result<()> {
    let file = match args.generation {
        Some(generation) => best_genome(&args.run_dir, generation),
        None => best_of_run(&args.run_dir),
    }
    .with_context(|| format!("reading run {}", args.run_dir.display()))?;
    file.save(&args.output)?;
    println!(
        "{}: {} S*={} run {} generation {} (fitness {})",
        display(&args.output),
        file.behaviour,
        file.team_size,
        file.run,
        file.generation,
        file.fitness
    );
    Ok(())
}

fn display(path: &Path) -> String {
    path.display().to_string()
}
