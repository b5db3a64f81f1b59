//! The validated experiment: the second parsing stage, the one struct the rest of
//! the program trusts.

use std::path::{Path, PathBuf};

use controller::Behaviour;
use toml::Table;

use super::best_genome::BestGenome;
use super::error::ExperimentError;
use super::overrides::Override;
use super::raw::{RawBehaviours, RawEvolutionPlan, RawExperiment, RawPostEvaluation};
use super::simulation::Simulation;
use super::strategy::Strategy;
use crate::ea::{EaParams, GENOME_LENGTH, RunIdentity, RunKey};

/// Most robots in a team (S* or S): the genome file's bound, for the same reason
/// (random placement fails in some layouts from about 190 robots).
pub use controller::genome::MAX_TEAM_SIZE;

/// Most individuals per generation (`ea.population`): the population and its
/// offspring hold 2 × 65 536 × 506 genes of 8 bytes, 0.5 GB; the paper's is 96.
/// Before this bound, 4 294 967 295 aborted on a 103 GB allocation.
pub const MAX_POPULATION: u32 = 65_536;

/// Most independent runs per behaviour and S* (`runs`): `evolve` holds every run
/// directory's lock file open at once, one file descriptor each, and the usual limit
/// is 1 024 per process; the paper's is 5. Before this bound, 4 294 967 295 aborted.
pub const MAX_RUNS: u32 = 100;

/// Why a team of `size` is refused, or `None`; `what` is `S*` or `S`.
fn team_size_error(what: &str, size: u32) -> Option<String> {
    (size > MAX_TEAM_SIZE).then(|| {
        format!(
            "{what} = {size} is more than {MAX_TEAM_SIZE} robots (robots start at random free spots of the arena, and from about 190 some layouts find none, so an episode of the run would fail after others had started)"
        )
    })
}

/// How one behaviour is evolved: with which team sizes S*, for how many generations E*.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EvolutionPlan {
    behaviour: Behaviour,
    team_sizes: Vec<u32>,
    generations: u32,
}

impl EvolutionPlan {
    /// The behaviour evolved.
    pub fn behaviour(&self) -> Behaviour {
        self.behaviour
    }

    /// The team sizes S*, each evolved in its own runs, in the file's order.
    pub fn team_sizes(&self) -> &[u32] {
        &self.team_sizes
    }

    /// E*: generations of each run, generation 1 being the initial population.
    pub fn generations(&self) -> u32 {
        self.generations
    }
}

/// The post-evaluation of MODEL.md §9: every budget's best genomes on the full task.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PostEvaluation {
    budgets: Vec<u32>,
    trials: u32,
    team_sizes: Vec<u32>,
    best_genome: BestGenome,
}

impl PostEvaluation {
    /// The budgets Ẽ, ascending.
    pub fn budgets(&self) -> &[u32] {
        &self.budgets
    }

    /// Trials per controller or team.
    pub fn trials(&self) -> u32 {
        self.trials
    }

    /// The team sizes S, each even: S generalists against S/2 droppers with S/2 collectors.
    pub fn team_sizes(&self) -> &[u32] {
        &self.team_sizes
    }

    /// Which genome of a run the budget's generation Ẽ/n stands for: its best
    /// (`best_genome = "generation"`, the default) or the best so far (`"so_far"`).
    pub fn best_genome(&self) -> BestGenome {
        self.best_genome
    }
}

/// One evolutionary run of the experiment's grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EvolutionRun {
    /// Who the run is, which fixes all of its randomness.
    pub identity: RunIdentity,
    /// E*: generations to evolve.
    pub generations: u32,
}

/// A validated experiment: the EA, the simulation, the grid of evolutionary runs and
/// the post-evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Experiment {
    name: String,
    seed: u64,
    output_dir: PathBuf,
    runs: u32,
    ea: EaParams,
    simulation: Simulation,
    evolution: Vec<EvolutionPlan>,
    post_evaluation: Option<PostEvaluation>,
}

fn invalid(field: impl Into<String>, reason: impl Into<String>) -> ExperimentError {
    ExperimentError::Invalid {
        field: field.into(),
        reason: reason.into(),
    }
}

impl Experiment {
    /// The largest experiment file read: 1 MiB, hundreds of times a real one (a file
    /// named by mistake is refused after that many bytes).
    pub const MAX_FILE_BYTES: u64 = 1 << 20;

    /// Reads the experiment file at `path`, applies `overrides`, validates.
    pub fn load(path: &Path, overrides: &[Override]) -> Result<Self, ExperimentError> {
        let text =
            msgs::bounded_file::read_to_string(path, Self::MAX_FILE_BYTES, "an experiment file")
                .map_err(|source| ExperimentError::Read {
                    path: path.to_owned(),
                    source,
                })?;
        Self::from_toml_str(&text, overrides)
    }

    /// Parses an experiment from TOML text, applies `overrides` in order, validates.
    pub fn from_toml_str(text: &str, overrides: &[Override]) -> Result<Self, ExperimentError> {
        let mut tree: Table = toml::from_str(text).map_err(ExperimentError::Syntax)?;
        for item in overrides {
            item.apply(&mut tree)?;
        }
        let raw: RawExperiment = serde_path_to_error::deserialize(toml::Value::Table(tree))
            .map_err(|error| ExperimentError::Schema {
                field: match error.path().to_string() {
                    path if path == "." => "(top level)".to_owned(),
                    path => path,
                },
                message: error.inner().message().to_owned(),
            })?;
        Self::validate(raw)
    }

    /// The experiment as a TOML document that [`from_toml_str`](Self::from_toml_str)
    /// reads back into an equal experiment, every default written out.
    pub fn to_toml_string(&self) -> Result<String, toml::ser::Error> {
        toml::to_string(&self.to_raw())
    }

    fn validate(raw: RawExperiment) -> Result<Self, ExperimentError> {
        if raw.name.trim().is_empty() {
            return Err(invalid("name", "must not be empty"));
        }
        if raw.output_dir.as_os_str().is_empty() {
            return Err(invalid("output_dir", "must not be empty"));
        }
        if raw.runs == 0 {
            return Err(invalid("runs", "must be at least 1"));
        }
        if raw.runs > MAX_RUNS {
            return Err(invalid(
                "runs",
                format!(
                    "{} is more than {MAX_RUNS} (evolve holds every run's lock file open at once, one file descriptor each, and the usual limit is 1024 per process)",
                    raw.runs
                ),
            ));
        }
        if raw.ea.population > MAX_POPULATION {
            return Err(invalid(
                "ea.population",
                format!(
                    "{} is more than {MAX_POPULATION} (a generation and its offspring of 506 genes each would need {:.1} GB)",
                    raw.ea.population,
                    2.0 * f64::from(raw.ea.population) * f64::from(GENOME_LENGTH) * 8.0 / 1e9
                ),
            ));
        }
        raw.ea
            .validate()
            .map_err(|e| invalid(format!("ea.{}", e.field), e.reason))?;
        if raw.ea.genome_length != GENOME_LENGTH {
            return Err(invalid(
                "ea.genome_length",
                format!(
                    "must be {GENOME_LENGTH}, the weights and biases of the controller's fixed 60-8-2 network (MODEL.md §6); found {}",
                    raw.ea.genome_length
                ),
            ));
        }
        validate_simulation(&raw.simulation)?;
        let evolution = validate_behaviours(raw.behaviours)?;
        let post_evaluation = raw
            .post_evaluation
            .map(|post| validate_post_evaluation(post, &evolution))
            .transpose()?;
        Ok(Self {
            name: raw.name,
            seed: raw.seed,
            output_dir: raw.output_dir,
            runs: raw.runs,
            ea: raw.ea,
            simulation: raw.simulation,
            evolution,
            post_evaluation,
        })
    }

    fn to_raw(&self) -> RawExperiment {
        let plan = |behaviour| {
            self.plan(behaviour).map(|p| RawEvolutionPlan {
                team_sizes: p.team_sizes.clone(),
                generations: p.generations,
            })
        };
        RawExperiment {
            name: self.name.clone(),
            seed: self.seed,
            output_dir: self.output_dir.clone(),
            runs: self.runs,
            ea: self.ea,
            simulation: self.simulation,
            behaviours: RawBehaviours {
                generalist: plan(Behaviour::Generalist),
                dropper: plan(Behaviour::Dropper),
                collector: plan(Behaviour::Collector),
            },
            post_evaluation: self.post_evaluation.as_ref().map(|p| RawPostEvaluation {
                budgets: p.budgets.clone(),
                trials: p.trials,
                team_sizes: p.team_sizes.clone(),
                best_genome: p.best_genome,
            }),
        }
    }

    /// The experiment's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The experiment's seed, from which every episode's and every run's is derived.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Where the experiment's results go (relative paths: to the current directory).
    pub fn output_dir(&self) -> &Path {
        &self.output_dir
    }

    /// Independent runs per behaviour and S*.
    pub fn runs(&self) -> u32 {
        self.runs
    }

    /// The EA's parameters, the same for every run.
    pub fn ea(&self) -> &EaParams {
        &self.ea
    }

    /// How episodes are simulated.
    pub fn simulation(&self) -> &Simulation {
        &self.simulation
    }

    /// The behaviours evolved, in the order generalist, dropper, collector.
    pub fn evolution(&self) -> &[EvolutionPlan] {
        &self.evolution
    }

    /// The plan of `behaviour`, if it is evolved.
    pub fn plan(&self, behaviour: Behaviour) -> Option<&EvolutionPlan> {
        self.evolution.iter().find(|p| p.behaviour == behaviour)
    }

    /// The post-evaluation, if the file has a `[post_evaluation]` table.
    pub fn post_evaluation(&self) -> Option<&PostEvaluation> {
        self.post_evaluation.as_ref()
    }

    /// Every evolutionary run of the grid: by behaviour (as [`evolution`](Self::evolution)),
    /// then team size (as in the file), then run 0, 1, ….
    pub fn evolution_runs(&self) -> impl Iterator<Item = EvolutionRun> + '_ {
        self.evolution.iter().flat_map(move |plan| {
            plan.team_sizes.iter().flat_map(move |&team_size| {
                (0..self.runs).map(move |run| EvolutionRun {
                    identity: RunIdentity {
                        experiment_seed: self.seed,
                        key: RunKey {
                            behaviour: plan.behaviour,
                            team_size,
                            run,
                        },
                    },
                    generations: plan.generations,
                })
            })
        })
    }
}

fn validate_simulation(simulation: &Simulation) -> Result<(), ExperimentError> {
    let fields = [
        ("simulation.substeps_per_tick", simulation.substeps_per_tick),
        ("simulation.episode_seconds", simulation.episode_seconds),
        ("simulation.ticks_per_second", simulation.ticks_per_second),
    ];
    for (field, value) in fields {
        if value == 0 {
            return Err(invalid(field, "must be at least 1"));
        }
    }
    if simulation
        .episode_seconds
        .checked_mul(simulation.ticks_per_second)
        .is_none()
    {
        return Err(invalid(
            "simulation.episode_seconds",
            "times ticks_per_second overflows the tick count",
        ));
    }
    let readings = [
        ("simulation.slide_speed", simulation.slide_speed),
        ("simulation.body_friction", simulation.body_friction),
        ("simulation.wall_friction", simulation.wall_friction),
    ];
    for (field, value) in readings {
        if !(value.is_finite() && value >= 0.0) {
            return Err(invalid(
                field,
                format!("must be a finite number ≥ 0, got {value}"),
            ));
        }
    }
    Ok(())
}

fn validate_behaviours(raw: RawBehaviours) -> Result<Vec<EvolutionPlan>, ExperimentError> {
    let plans = [
        (Behaviour::Generalist, raw.generalist),
        (Behaviour::Dropper, raw.dropper),
        (Behaviour::Collector, raw.collector),
    ];
    let mut evolution = Vec::new();
    for (behaviour, plan) in plans {
        let Some(plan) = plan else { continue };
        let field = |name: &str| format!("behaviours.{behaviour}.{name}");
        if plan.team_sizes.is_empty() {
            return Err(invalid(field("team_sizes"), "must list at least one S*"));
        }
        for (i, &size) in plan.team_sizes.iter().enumerate() {
            if size == 0 {
                return Err(invalid(
                    field("team_sizes"),
                    "S* must be at least 1, found 0",
                ));
            }
            if plan.team_sizes[..i].contains(&size) {
                return Err(invalid(
                    field("team_sizes"),
                    format!("S* = {size} is listed twice"),
                ));
            }
            if let Some(reason) = team_size_error("S*", size) {
                return Err(invalid(field("team_sizes"), reason));
            }
        }
        if plan.generations == 0 {
            return Err(invalid(field("generations"), "E* must be at least 1"));
        }
        evolution.push(EvolutionPlan {
            behaviour,
            team_sizes: plan.team_sizes,
            generations: plan.generations,
        });
    }
    if evolution.is_empty() {
        return Err(invalid(
            "behaviours",
            "must evolve at least one of generalist, dropper, collector",
        ));
    }
    Ok(evolution)
}

fn validate_post_evaluation(
    raw: RawPostEvaluation,
    evolution: &[EvolutionPlan],
) -> Result<PostEvaluation, ExperimentError> {
    if raw.trials == 0 {
        return Err(invalid("post_evaluation.trials", "must be at least 1"));
    }
    let plan = |behaviour| {
        evolution
            .iter()
            .find(|p: &&EvolutionPlan| p.behaviour == behaviour)
    };
    let needed = |behaviour: Behaviour| {
        plan(behaviour).ok_or_else(|| {
            invalid(
                "post_evaluation",
                format!(
                    "compares generalists with specialists: behaviours.{behaviour} must be evolved"
                ),
            )
        })
    };
    let strategies = [
        needed(Behaviour::Generalist)?,
        needed(Behaviour::Dropper)?,
        needed(Behaviour::Collector)?,
    ];

    let field = "post_evaluation.team_sizes";
    if raw.team_sizes.is_empty() {
        return Err(invalid(field, "must list at least one S"));
    }
    for (i, &size) in raw.team_sizes.iter().enumerate() {
        if size == 0 || size % 2 == 1 {
            return Err(invalid(
                field,
                format!(
                    "S = {size}: a specialist team is S/2 droppers and S/2 collectors, so S must be even and at least 2"
                ),
            ));
        }
        if raw.team_sizes[..i].contains(&size) {
            return Err(invalid(field, format!("S = {size} is listed twice")));
        }
        if let Some(reason) = team_size_error("S", size) {
            return Err(invalid(field, reason));
        }
        for plan in strategies {
            let evolved = Strategy::of(plan.behaviour).evolved_team_size(size);
            if !plan.team_sizes.contains(&evolved) {
                return Err(invalid(
                    field,
                    format!(
                        "S = {size} needs {}s evolved with S* = {evolved}, which behaviours.{}.team_sizes lacks",
                        plan.behaviour, plan.behaviour
                    ),
                ));
            }
        }
    }

    let field = "post_evaluation.budgets";
    if raw.budgets.is_empty() {
        return Err(invalid(field, "must list at least one budget"));
    }
    for (i, &budget) in raw.budgets.iter().enumerate() {
        if budget == 0 {
            return Err(invalid(field, "a budget must be at least 1"));
        }
        if i > 0 && budget <= raw.budgets[i - 1] {
            return Err(invalid(field, "budgets must be strictly increasing"));
        }
        for plan in strategies {
            let n = Strategy::of(plan.behaviour).subtasks();
            if budget % n != 0 {
                return Err(invalid(
                    field,
                    format!(
                        "budget {budget} must be divisible by {n}: a {} gets Ẽ/{n} generations",
                        plan.behaviour
                    ),
                ));
            }
            if budget / n > plan.generations {
                return Err(invalid(
                    field,
                    format!(
                        "budget {budget} needs generation {} of the {}s, but behaviours.{}.generations is {}",
                        budget / n,
                        plan.behaviour,
                        plan.behaviour,
                        plan.generations
                    ),
                ));
            }
        }
    }
    Ok(PostEvaluation {
        budgets: raw.budgets,
        trials: raw.trials,
        team_sizes: raw.team_sizes,
        best_genome: raw.best_genome,
    })
}
