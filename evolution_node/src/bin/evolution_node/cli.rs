//! The command line: raw flags (clap) → one validated experiment → the library.

use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use cluster::{
    EXIT_STOPPED, ExperimentStatus, SlurmOptions, ensure_not_queued, job_names, submit,
    write_batch_scripts,
};
use controller::Behaviour;
use evolution::distributed::{DEFAULT_BATCH_TIMEOUT, DispatchConfig};
use evolution::evaluation::{InProcess, Workers};
use evolution::experiment::{EvolutionRun, Experiment, Override};
use evolution_node::pool::DdsWorkers;
use postevaluation::{BestGenome, DiskArchive, Part, RecordPolicy, Strategy, Team, TeamKey};
use runs::reevaluation::{Sampling, reevaluate_run, write as write_reevaluation};
use runs::run_dir::{self, best_genome, best_of_run};
use runs::runner::{RunOutcome, evolve_until};

use crate::interrupt::{self, Interrupts};
use crate::progress::{Bars, TrialBar};
use evolution::output_dir::OutputDir;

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
    Run(RunArgs),
    /// Writes the best genome of one generation of a run as a genome file for
    /// controller_node.
    ExtractGenome(ExtractArgs),
    /// Writes the genome file of every robot of one post-evaluation team (S robots
    /// of a strategy, at a budget, from a run) as `<DIR>/robot_<i>.genome`, for
    /// launch_scripts/trial.sh, trial.launch.py or real robots.
    ExtractTeam(ExtractTeamArgs),
    /// Post-evaluates the evolved runs on disk, then writes statistics, figures and
    /// report (what `run` does after evolving); with `--part`, only one (S, budget)
    /// part, into its own table.
    PostEvaluate(PostEvaluateArgs),
    /// Writes statistics, figures and report again from the trial table on disk,
    /// without re-running the trials; with `--merge-parts`, first merges the parts'
    /// tables into the trial table.
    Report(ReportArgs),
    /// Re-evaluates each finished run's best genome of every --every-th generation on
    /// --episodes fresh episodes and writes <run_dir>/reevaluation.csv; `report` then
    /// draws it as a dashed second line in the fitness figure and tabulates how much
    /// the logged best overstates.
    Reevaluate(ReevaluateArgs),
    /// Writes every finished run of an experiment as a compact archive to commit, in
    /// DIR/<behaviour>-s<S*>-run<r>/.
    ///
    /// An archive holds the run's config.toml, stats.csv, reevaluation.csv if any, the
    /// best genomes the post-evaluation's budgets need (genome files best-g<g>.json),
    /// archive.json and SHA256SUMS: a few hundred kB. Runs not finished are skipped, saying so. An archive already there with the same
    /// bytes is left as it is; one that differs is an error, never overwritten.
    /// `restore` puts the archives back into a fresh output directory (on any
    /// machine), where `post-evaluate` and `report` read them and give the same bytes
    /// as over the original runs. The best genomes of other generations are not
    /// archived: run `reevaluate` before `archive`.
    #[command(long_about)]
    Archive(ArchiveArgs),
    /// Restores the archived runs of an experiment (`archive`) into its output
    /// directory, each archive checked first.
    ///
    /// Each goes to <output_dir>/evolution/<behaviour>-s<S*>-run<r>/, once checked
    /// against its SHA256SUMS, its run and the experiment's configuration. A restored run is finished: `evolve --resume` and `run --resume` skip it and
    /// evolve the runs not archived; `post-evaluate` and `report` read its genomes and
    /// fitness from the archive, bit for bit those of the original run; `status` says
    /// "archived". A run directory that already holds the same archive, or the same
    /// run finished, is left as it is; one holding an unfinished run of its own is an
    /// error (remove it, or `evolve --resume` it). `reevaluate` skips restored runs
    /// (their re-evaluation, if any, came with the archive).
    #[command(long_about)]
    Restore(RestoreArgs),
    /// Says, from the output directory alone, which runs are finished (and which of
    /// them are restored archives), partial (to which generation) or not started, which post-evaluation parts are done, and
    /// what is missing.
    Status(ExperimentArgs),
    /// Writes Slurm batch scripts for what of the experiment is missing (a job array of
    /// the runs, one of the post-evaluation parts, the report job) under
    /// <output_dir>/slurm/, and with --submit submits them, chained.
    Slurm(SlurmArgs),
    /// Looks into, replays, re-simulates and draws MCAP bags (trial recordings,
    /// evolution logs): `bag info|play|record|resim|render`.
    #[command(subcommand)]
    Bag(crate::bag_cli::BagCommand),
}

/// The exit code of `evolve`/`run` stopped by SIGUSR1 or SIGTERM at a generation
/// boundary (the runs are resumable).
#[derive(Debug, thiserror::Error)]
#[error(
    "stopped by a signal after the current generations; the runs are checkpointed, `--resume` continues them"
)]
pub struct Stopped;

impl Stopped {
    /// The process exit code for it.
    pub const EXIT_CODE: u8 = EXIT_STOPPED;
}

/// Which post-evaluation trials are recorded to MCAP bags.
#[derive(Debug, Args)]
struct RecordArgs {
    /// Records the post-evaluation trials to MCAP bags in
    /// <output_dir>/post_evaluation/bags/S<S>/<strategy>/E<budget>/run<r>-trial<k>.mcap:
    /// `first` (trial 0 of every team: one recording of each evolved team), `all`,
    /// `failures` (only trials with C_target = 0) or `none`.
    #[arg(long, value_name = "WHICH", default_value = "first", value_parser = one_of(&RecordPolicy::ALL, RecordPolicy::name))]
    record: RecordPolicy,
}

/// A parser of one of `values`, each spelt as `name` spells it (clap lists the
/// names in `--help` and in its error).
fn one_of<T: Copy + Send + Sync + 'static>(
    values: &'static [T],
    name: fn(T) -> &'static str,
) -> impl clap::builder::TypedValueParser<Value = T> {
    use clap::builder::TypedValueParser;
    clap::builder::PossibleValuesParser::new(values.iter().map(|&value| name(value))).try_map(
        move |text| {
            values
                .iter()
                .copied()
                .find(|&value| name(value) == text)
                .ok_or_else(|| format!("{text:?} is not one of the names"))
        },
    )
}

/// Where the episodes of the runs are simulated (`--workers`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
enum WorkersArg {
    /// Threads of this process (the default).
    #[default]
    InProcess,
    /// `sim_node` workers over DDS.
    Dds,
}

#[derive(Debug, Args)]
struct RunArgs {
    #[command(flatten)]
    evolve: EvolveArgs,
    #[command(flatten)]
    record: RecordArgs,
}

#[derive(Debug, Args)]
struct PostEvaluateArgs {
    #[command(flatten)]
    experiment: ExperimentArgs,
    #[command(flatten)]
    record: RecordArgs,
    /// Post-evaluates only the trials of one team size S and budget, `s<S>-b<budget>`
    /// (e.g. `s2-b10`), into <output_dir>/post_evaluation/parts/trials-<part>.csv,
    /// and writes no report (`report --merge-parts` does, once every part is done).
    #[arg(long, value_name = "PART")]
    part: Option<Part>,
    /// Worker threads (default: RAYON_NUM_THREADS, else one per core; at most 4 per
    /// core, a larger N is lowered with a warning). The results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    threads: Option<u32>,
}

#[derive(Debug, Args)]
struct ReevaluateArgs {
    #[command(flatten)]
    experiment: ExperimentArgs,
    /// Re-evaluates generations 1, 1 + N, 1 + 2N, … and the last.
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..))]
    every: u32,
    /// Fresh episodes per genome.
    #[arg(long, value_name = "K", default_value_t = runs::reevaluation::DEFAULT_EPISODES, value_parser = clap::value_parser!(u32).range(1..))]
    episodes: u32,
    /// Re-evaluates only the runs of this behaviour, optionally of one S* and run (as
    /// `evolve --only`); repeatable.
    #[arg(long, value_name = "BEHAVIOUR[:S*[:RUN]]")]
    only: Vec<Selection>,
    /// Re-evaluates only the runs that have no reevaluation.csv yet (for a campaign
    /// continued across sessions; it does not check that a table was made with the
    /// same --every and --episodes).
    #[arg(long)]
    missing: bool,
    /// Worker threads (default: RAYON_NUM_THREADS, else one per core; at most 4 per
    /// core, a larger N is lowered with a warning). The results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    threads: Option<u32>,
}

#[derive(Debug, Args)]
struct ArchiveArgs {
    #[command(flatten)]
    experiment: ExperimentArgs,
    /// The archive directory (default: docs/reproduction/archives/<experiment name>/,
    /// relative to the current directory, as output_dir is).
    #[arg(long, value_name = "DIR")]
    into: Option<PathBuf>,
}

#[derive(Debug, Args)]
struct RestoreArgs {
    #[command(flatten)]
    experiment: ExperimentArgs,
    /// The archive directory `archive` wrote (default:
    /// docs/reproduction/archives/<experiment name>/).
    #[arg(long, value_name = "DIR")]
    from: Option<PathBuf>,
}

#[derive(Debug, Args)]
struct ReportArgs {
    #[command(flatten)]
    experiment: ExperimentArgs,
    /// Merges the tables of every post-evaluation part (`post-evaluate --part`) into
    /// <output_dir>/post_evaluation/trials.csv first: the same bytes as an in-process
    /// post-evaluation. Fails, naming it, if a part is missing.
    #[arg(long)]
    merge_parts: bool,
}

#[derive(Debug, Args)]
struct SlurmArgs {
    #[command(flatten)]
    experiment: ExperimentArgs,
    /// The partition to run in (sbatch --partition).
    #[arg(long, value_name = "P")]
    partition: Option<String>,
    /// The account to charge (sbatch --account).
    #[arg(long, value_name = "A")]
    account: Option<String>,
    /// Time limit of each evolution task (default: estimated from the episode costs
    /// in BENCHMARKS.md, twice the estimate plus 10 minutes). Before it, Slurm sends
    /// SIGUSR1; the run checkpoints and its task is requeued.
    #[arg(long, value_name = "HH:MM:SS")]
    time: Option<String>,
    /// Time limit of each post-evaluation task and of the report job (default:
    /// estimated as for --time).
    #[arg(long, value_name = "HH:MM:SS")]
    post_evaluation_time: Option<String>,
    /// CPUs of each task, which are also its threads.
    #[arg(long, value_name = "N", default_value_t = 4, value_parser = clap::value_parser!(u32).range(1..))]
    cpus_per_task: u32,
    /// Memory of each task (sbatch --mem; default 1G).
    #[arg(long, value_name = "M")]
    mem: Option<String>,
    /// Further sbatch options for every job, written as `#SBATCH <option>` lines,
    /// e.g. `--extra-sbatch --qos=long`; repeatable.
    #[arg(long, value_name = "OPTION", allow_hyphen_values = true)]
    extra_sbatch: Vec<String>,
    /// Submits the scripts with sbatch (else only writes them and says how).
    #[arg(long)]
    submit: bool,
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
    /// else one per core; at most 4 per core, a larger N is lowered with a warning).
    /// The results do not depend on it.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    threads: Option<u32>,
    /// Evolves only the runs of this behaviour (generalist, dropper, collector),
    /// optionally of one team size S* (e.g. `generalist:4`) and one run (0-based,
    /// e.g. `generalist:4:1`); repeatable.
    #[arg(long, value_name = "BEHAVIOUR[:S*[:RUN]]")]
    only: Vec<Selection>,
    /// Where the episodes are simulated: `in-process` (threads of this process) or
    /// `dds` (sim_node workers over DDS).
    #[arg(long, value_name = "WORKERS", value_enum, default_value = "in-process")]
    workers: WorkersArg,
    /// With `--workers dds`: seconds a worker may hold a batch without answering
    /// (it is heard, but hung) before the batch goes to another worker. The
    /// results do not depend on it.
    #[arg(long, value_name = "SECONDS", default_value_t = DEFAULT_BATCH_TIMEOUT.as_secs_f64(), value_parser = |s: &str| positive_seconds("--batch-timeout", s))]
    batch_timeout: f64,
    /// With `--workers dds`: seconds the evolution may go with no live sim_node
    /// worker (at its start, until the first is heard, or after the last is lost)
    /// before it fails, saying so; longer where workers take a while to start, e.g.
    /// as jobs of a cluster. The results do not depend on it.
    #[arg(long, value_name = "SECONDS", default_value_t = DispatchConfig::default().discovery_timeout.as_secs_f64(), value_parser = |s: &str| positive_seconds("--discovery-timeout", s))]
    discovery_timeout: f64,
}

/// A number of seconds > 0 for `flag`, at most [`msgs::seconds::MAX_SECONDS`].
fn positive_seconds(flag: &'static str, text: &str) -> Result<f64, String> {
    let seconds = text
        .parse::<f64>()
        .map_err(|_| format!("{text:?} is not a number of seconds"))?;
    msgs::seconds::positive(flag, seconds).map_err(|error| error.to_string())?;
    Ok(seconds)
}

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("which").required(true).args(["generation", "best_of_run"])))]
struct ExtractArgs {
    /// The run directory, e.g. bags/small/evolution/generalist-s8-run0.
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

#[derive(Debug, Args)]
struct ExtractTeamArgs {
    #[command(flatten)]
    experiment: ExperimentArgs,
    /// S, the robots of the team.
    #[arg(long, value_name = "S", value_parser = clap::value_parser!(u32).range(1..))]
    team_size: u32,
    /// Generalists (S copies of the generalist evolved with S* = S) or specialists
    /// (S/2 droppers, then S/2 collectors, evolved with S* = S/2).
    #[arg(long, value_parser = one_of(&Strategy::ALL, Strategy::name))]
    strategy: Strategy,
    /// The evaluation budget Ẽ: the genomes are the best of generation Ẽ/n (or, with
    /// the experiment's `best_genome = "so_far"`, the best up to it).
    #[arg(long, value_name = "BUDGET", value_parser = clap::value_parser!(u32).range(1..))]
    budget: u32,
    /// The evolutionary run the genomes come from, 0-based.
    #[arg(long, value_name = "R", default_value_t = 0)]
    run: u32,
    /// The directory to write `robot_0.genome` … `robot_<S-1>.genome` into (created).
    #[arg(short, long, value_name = "DIR")]
    output: PathBuf,
}

/// `--only behaviour[:S*[:run]]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Selection {
    behaviour: Behaviour,
    team_size: Option<u32>,
    run: Option<u32>,
}

impl std::str::FromStr for Selection {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let mut fields = text.split(':');
        let name = fields.next().unwrap_or_default();
        let behaviour = name.parse::<Behaviour>().map_err(|e| e.to_string())?;
        let mut number = |what: &str| {
            fields
                .next()
                .map(|s| {
                    s.parse::<u32>()
                        .map_err(|_| format!("{what} {s:?} in {text:?} is not a whole number"))
                })
                .transpose()
        };
        let team_size = number("S*")?;
        let run = number("run")?;
        if fields.next().is_some() {
            return Err(format!(
                "{text:?} has too many fields: BEHAVIOUR[:S*[:RUN]]"
            ));
        }
        Ok(Self {
            behaviour,
            team_size,
            run,
        })
    }
}

impl Selection {
    fn matches(&self, run: &EvolutionRun) -> bool {
        self.behaviour == run.identity.key.behaviour
            && self
                .team_size
                .is_none_or(|s| s == run.identity.key.team_size)
            && self.run.is_none_or(|r| r == run.identity.key.run)
    }

    fn describe(&self) -> String {
        let mut text = self.behaviour.to_string();
        if let Some(size) = self.team_size {
            text.push_str(&format!(":{size}"));
        }
        if let Some(run) = self.run {
            text.push_str(&format!(":{run}"));
        }
        text
    }
}

/// Carries out the command.
pub fn execute(cli: Cli) -> Result<()> {
    if let Command::Bag(command) = cli.command {
        return crate::bag_cli::execute(command);
    }
    let interrupts = Interrupts::install(format!(
        "Nothing it wrote is left torn (each file is replaced whole); run it again: {}",
        interrupt::again(None)
    ))?;
    match cli.command {
        Command::Evolve(args) => {
            evolve_experiment(&args, &worker_pool(args.threads)?, &interrupts)?;
            Ok(())
        }
        Command::Run(args) => {
            let pool = worker_pool(args.evolve.threads)?;
            let experiment = evolve_experiment(&args.evolve, &pool, &interrupts)?;
            interrupts.phase(post_evaluation_kept(
                &experiment,
                &args.evolve.experiment,
                &args.evolve.set,
            ));
            pool.install(|| {
                report::pipeline::after_evolution(
                    &experiment,
                    args.record.record,
                    &TrialBar::new(),
                    &mut std::io::stdout().lock(),
                )
            })
            .context("after evolution")
        }
        Command::ExtractGenome(args) => extract_genome(&args),
        Command::ExtractTeam(args) => extract_team(&args),
        Command::PostEvaluate(args) => {
            let experiment = load_experiment(&args.experiment)?;
            interrupts.phase(post_evaluation_kept(
                &experiment,
                &args.experiment.experiment,
                &args.experiment.set,
            ));
            post_evaluate(&args, &experiment)
        }
        Command::Report(args) => {
            let experiment = load_experiment(&args.experiment)?;
            interrupts.phase(format!(
                "The report's files are as they were (each is replaced whole); run it again: {}",
                interrupt::again(None)
            ));
            let out = &mut std::io::stdout().lock();
            if args.merge_parts {
                report::pipeline::merge_and_report(&experiment, out)
            } else {
                report::pipeline::report_again(&experiment, out)
            }
            .context("report")
        }
        Command::Reevaluate(args) => {
            interrupts.phase(format!(
                "Each run re-evaluated so far has its reevaluation.csv; to go on: {}",
                interrupt::again(Some("--missing"))
            ));
            reevaluate(&args)
        }
        Command::Archive(args) => archive(&args),
        Command::Restore(args) => restore(&args),
        Command::Status(args) => {
            let experiment = load_experiment(&args)?;
            let status = ExperimentStatus::read(&experiment)
                .with_context(|| format!("status of {}", experiment.name()))?;
            out!("{status}");
            Ok(())
        }
        Command::Slurm(args) => slurm(&args),
        Command::Bag(_) => unreachable!("handled above"),
    }
}

/// What an interrupted post-evaluation of `experiment` (the file `file` with the
/// overrides `set`) keeps, and how to go on.
fn post_evaluation_kept(experiment: &Experiment, file: &Path, set: &[Override]) -> String {
    let mut again = vec![
        std::env::args()
            .next()
            .unwrap_or_else(|| "evolution_node".into()),
        "post-evaluate".into(),
        file.display().to_string(),
    ];
    for value in set {
        again.extend(["--set".into(), value.to_string()]);
    }
    format!(
        "The evolved runs are kept; the post-evaluation wrote no trial table (an earlier {} is unchanged) and every trial bag on disk is whole; to post-evaluate again: {}",
        OutputDir::of(experiment).trial_table().display(),
        again
            .iter()
            .map(|a| interrupt::quoted(a))
            .collect::<Vec<_>>()
            .join(" ")
    )
}

fn post_evaluate(args: &PostEvaluateArgs, experiment: &Experiment) -> Result<()> {
    let pool = worker_pool(args.threads)?;
    pool.install(|| {
        let out = &mut std::io::stdout();
        match args.part {
            Some(part) => report::pipeline::post_evaluate_part(
                experiment,
                part,
                args.record.record,
                &TrialBar::new(),
                out,
            ),
            None => report::pipeline::after_evolution(
                experiment,
                args.record.record,
                &TrialBar::new(),
                out,
            ),
        }
    })
    .context("post-evaluation")
}

fn archive(args: &ArchiveArgs) -> Result<()> {
    let experiment = load_experiment(&args.experiment)?;
    let into = args
        .into
        .clone()
        .unwrap_or_else(|| runs::archive::default_archive_dir(&experiment));
    let lines = runs::archive::archive_experiment(&experiment, &into)
        .with_context(|| format!("archiving {} into {}", experiment.name(), display(&into)))?;
    outln!("{}: archives in {}", experiment.name(), display(&into));
    for line in &lines {
        outln!("{line}");
    }
    Ok(())
}

fn restore(args: &RestoreArgs) -> Result<()> {
    let experiment = load_experiment(&args.experiment)?;
    let from = args
        .from
        .clone()
        .unwrap_or_else(|| runs::archive::default_archive_dir(&experiment));
    if !from.is_dir() {
        bail!("no archive directory {}", display(&from));
    }
    let lines = runs::archive::restore_experiment(&experiment, &from)
        .with_context(|| format!("restoring {} from {}", experiment.name(), display(&from)))?;
    outln!(
        "{}: runs restored from {} into {}",
        experiment.name(),
        display(&from),
        display(&OutputDir::of(&experiment).evolution())
    );
    for line in &lines {
        outln!("{line}");
    }
    Ok(())
}

fn reevaluate(args: &ReevaluateArgs) -> Result<()> {
    let experiment = load_experiment(&args.experiment)?;
    let mut runs = selected_runs(&experiment, &args.only)?;
    // Restored archives hold no log to re-evaluate from; their re-evaluation, if
    // any, came with them.
    let (archived, selected): (Vec<EvolutionRun>, Vec<EvolutionRun>) = runs
        .into_iter()
        .partition(|run| run_dir::is_archived(&OutputDir::of(&experiment).run(run.identity.key)));
    for run in &archived {
        outln!(
            "{}: archived, not re-evaluated (its reevaluation.csv, if any, is the archive's)",
            run.identity.key.dir_name()
        );
    }
    runs = selected;
    if args.missing {
        runs.retain(|run| {
            !OutputDir::of(&experiment)
                .run(run.identity.key)
                .join(runs::reevaluation::REEVALUATION_FILE)
                .is_file()
        });
    }
    // Held until every run's re-evaluation is written: a second `reevaluate`, or an
    // `evolve`, on one of these runs refuses to start.
    let _locks = run_dir::lock_all(
        runs.iter()
            .map(|run| OutputDir::of(&experiment).run(run.identity.key)),
    )
    .with_context(|| format!("re-evaluating {}", experiment.name()))?;
    let pool = worker_pool(args.threads)?;
    let sampling = Sampling {
        every: args.every,
        episodes: args.episodes,
    };
    let episodes: u64 = runs
        .iter()
        .map(|run| sampling.generations(run.generations).len() as u64 * u64::from(args.episodes))
        .sum();
    let bar = indicatif::ProgressBar::new(episodes).with_style(
        indicatif::ProgressStyle::with_template(
            "re-evaluating {bar:40} {pos}/{len} episodes, {elapsed} (eta {eta}) {msg}",
        )
        .expect("a valid progress template"),
    );
    for run in &runs {
        let identity = &run.identity;
        let name = identity.key.dir_name();
        bar.set_message(name.clone());
        let rows = pool
            .install(|| reevaluate_run(&experiment, run, sampling))
            .with_context(|| format!("re-evaluating {name}"))?;
        let dir = OutputDir::of(&experiment).run(identity.key);
        write_reevaluation(&dir, &rows)?;
        bar.inc(rows.len() as u64 * u64::from(args.episodes));
    }
    bar.finish_and_clear();
    outln!(
        "{}: {} runs re-evaluated ({episodes} episodes); `evolution_node report {}` draws them",
        experiment.name(),
        runs.len(),
        args.experiment.experiment.display()
    );
    Ok(())
}

fn slurm(args: &SlurmArgs) -> Result<()> {
    let experiment = load_experiment(&args.experiment)?;
    let options = SlurmOptions {
        partition: args.partition.clone(),
        account: args.account.clone(),
        time: args.time.clone(),
        post_evaluation_time: args.post_evaluation_time.clone(),
        cpus_per_task: args.cpus_per_task,
        mem: args.mem.clone(),
        extra_sbatch: args.extra_sbatch.clone(),
        binary: std::env::current_exe().context("cannot find this program's own path")?,
        workdir: std::env::current_dir().context("cannot read the current directory")?,
    };
    let status = ExperimentStatus::read(&experiment)
        .with_context(|| format!("status of {}", experiment.name()))?;
    if status.complete() {
        outln!(
            "{}: nothing to do, every run, the trial table and the report are there",
            experiment.name()
        );
        return Ok(());
    }
    if args.submit {
        // Before the scripts and the experiment copy are rewritten under their feet.
        ensure_not_queued(&job_names(&experiment), &options.workdir)
            .context("submitting to Slurm")?;
    }
    let scripts =
        write_batch_scripts(&experiment, &options).context("writing the batch scripts")?;
    let cpus = options.cpus_per_task;
    outln!(
        "{}: batch scripts in {} (≈ {:.1} core-hours, estimated from BENCHMARKS.md)",
        experiment.name(),
        scripts.dir.display(),
        scripts.core_hours
    );
    if let Some(evolve) = &scripts.evolve {
        outln!(
            "  evolution:       {} array tasks ({} CPUs, --time {} each): {}",
            evolve.tasks.len(),
            cpus,
            evolve.time,
            evolve.path.display()
        );
    }
    if let Some(post) = &scripts.post_evaluate {
        outln!(
            "  post-evaluation: {} array tasks ({} CPUs, --time {} each): {}",
            post.tasks.len(),
            cpus,
            post.time,
            post.path.display()
        );
    }
    outln!("  report:          {}", scripts.report.path.display());
    if !args.submit {
        outln!(
            "submit them (chained) with `{}`, or pass --submit",
            scripts.submit.display()
        );
        return Ok(());
    }
    let jobs = submit(&scripts).context("submitting to Slurm")?;
    if let Some(id) = &jobs.evolve {
        outln!("submitted evolution job array {id}");
    }
    if let Some(id) = &jobs.post_evaluate {
        outln!("submitted post-evaluation job array {id} (after the evolution)");
    }
    outln!("submitted report job {}", jobs.report);
    outln!(
        "watch: squeue -j {} ; {} status {}   (in {})",
        jobs.ids().join(","),
        options.binary.display(),
        args.experiment.experiment.display(),
        options.workdir.display()
    );
    outln!("logs:  {}", scripts.dir.join("logs").display());
    Ok(())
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
                "--only {}: the experiment evolves no such runs",
                selection.describe()
            );
        }
    }
    Ok(runs
        .into_iter()
        .filter(|run| only.is_empty() || only.iter().any(|s| s.matches(run)))
        .collect())
}

/// The threads `--threads` asks for (`None`: RAYON_NUM_THREADS, else one per core);
/// a command's parallel work runs in them, never in rayon's global pool.
fn worker_pool(threads: Option<u32>) -> Result<rayon::ThreadPool> {
    // 0: rayon's default, one thread per core.
    let threads = threads.map_or(0, |n| {
        let count = msgs::threads::ThreadCount::for_this_machine(n as usize);
        if let Some(warning) = count.warning() {
            eprintln!("warning: {warning}");
        }
        count.threads
    });
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("cannot start the worker threads")
}

/// Evolves the runs `args` selects on `pool`'s threads.
fn evolve_experiment(
    args: &EvolveArgs,
    pool: &rayon::ThreadPool,
    interrupts: &Interrupts,
) -> Result<Experiment> {
    let experiment = Experiment::load(&args.experiment, &args.set)
        .with_context(|| format!("experiment {}", args.experiment.display()))?;
    let runs = selected_runs(&experiment, &args.only)?;
    let dds = DdsWorkers {
        dispatch: DispatchConfig {
            batch_timeout: std::time::Duration::from_secs_f64(args.batch_timeout),
            discovery_timeout: std::time::Duration::from_secs_f64(args.discovery_timeout),
            ..DispatchConfig::default()
        },
    };
    let workers: &dyn Workers = match args.workers {
        WorkersArg::InProcess => &InProcess,
        WorkersArg::Dds => &dds,
    };
    let bars = Bars::new(&runs, experiment.ea().population);
    bars.note(&format!(
        "{}: {} runs on {} threads, output in {}",
        experiment.name(),
        runs.len(),
        pool.current_num_threads(),
        OutputDir::of(&experiment).evolution().display()
    ));
    interrupts.phase(format!(
        "Every run is kept at its last checkpointed generation; to go on: {}",
        interrupt::again(Some("--resume"))
    ));
    interrupts.evolving();
    let stop = interrupts.stop_flag();
    let outcomes = pool
        .install(|| evolve_until(&experiment, &runs, workers, args.resume, &bars, stop))
        .with_context(|| format!("evolving {}", experiment.name()));
    interrupts.evolved();
    let outcomes = outcomes?;
    if stop.load(Ordering::SeqCst) && outcomes.contains(&RunOutcome::Stopped) {
        return Err(Stopped.into());
    }
    Ok(experiment)
}

fn extract_genome(args: &ExtractArgs) -> Result<()> {
    let file = match args.generation {
        Some(generation) => best_genome(&args.run_dir, generation),
        None => best_of_run(&args.run_dir),
    }
    .with_context(|| format!("reading run {}", args.run_dir.display()))?;
    file.save(&args.output)?;
    outln!("{}", written(&args.output, &file));
    Ok(())
}

fn extract_team(args: &ExtractTeamArgs) -> Result<()> {
    let experiment = load_experiment(&args.experiment)?;
    let team = TeamKey {
        team_size: args.team_size,
        strategy: args.strategy,
        budget: args.budget,
        run: args.run,
    };
    let n = team.strategy.subtasks();
    if !team.team_size.is_multiple_of(n) || !team.budget.is_multiple_of(n) {
        bail!(
            "a {} team needs S and the budget divisible by {n}, got S = {} and budget {}",
            team.strategy,
            team.team_size,
            team.budget
        );
    }
    let best = experiment
        .post_evaluation()
        .map_or(BestGenome::Generation, |p| p.best_genome());
    let members = Team::members(&DiskArchive::new(&experiment), team, best)
        .with_context(|| format!("the {} team of S = {}", team.strategy, team.team_size))?;
    std::fs::create_dir_all(&args.output)
        .with_context(|| format!("creating {}", display(&args.output)))?;
    for (robot, member) in members.iter().enumerate() {
        let run = OutputDir::of(&experiment).run(member.run);
        let file = member_genome(&experiment, &run, *member)
            .with_context(|| format!("reading run {}", display(&run)))?;
        let path = args
            .output
            .join(controller::genome::team_dir::file_name(robot));
        file.save(&path)?;
        outln!("{}", written(&path, &file));
    }
    Ok(())
}

/// The genome file of team member `member` from its run directory `dir`: from the
/// log, or from the archive a restored run holds.
fn member_genome(
    experiment: &Experiment,
    dir: &Path,
    member: postevaluation::GenomeRef,
) -> Result<controller::GenomeFile> {
    if !run_dir::is_archived(dir) {
        return Ok(best_genome(dir, member.generation)?);
    }
    let run = experiment
        .evolution_runs()
        .find(|run| run.identity.key == member.run)
        .with_context(|| format!("the experiment has no run {}", member.run))?;
    let archived = runs::archive::ArchivedRun::open(dir, experiment, &run)?;
    Ok(archived.best_genome(member.generation)?.clone())
}

/// What `extract-genome` and `extract-team` print for a genome file they wrote.
fn written(path: &Path, file: &controller::GenomeFile) -> String {
    format!(
        "{}: {} S*={} run {} generation {} (fitness {})",
        display(path),
        file.behaviour,
        file.team_size,
        file.run,
        file.generation,
        file.fitness
    )
}

fn display(path: &Path) -> String {
    path.display().to_string()
}
