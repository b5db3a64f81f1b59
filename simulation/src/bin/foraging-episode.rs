//! `foraging-episode`: run one episode from genome files and print what it achieved.
//!
//! ```text
//! foraging-episode --genome best.json --robots 4 --episode-seed 7 --trace trace.csv
//! foraging-episode --dropper d.json --collector c.json --robots 4
//! foraging-episode --genome best.json --robots 2 --seconds 3 --bag trial.mcap
//! foraging-episode --scene wall45.toml --trace wall45.csv --trace-format argos
//! foraging-episode --scene pressed.toml --bag pressed.mcap
//! ```

use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clap::{Parser, ValueEnum};
use controller::{Behaviour, GenomeFile, Network};
use msgs::bag::{BagCompression, BagOptions};
use simulation::episode::{
    EPISODE_SECONDS, SUBSTEPS_PER_TICK, Scenario, SimulationSetting, TICKS_PER_SECOND, Task, Trace,
    run_episode, run_episode_traced,
};
use simulation::physics::PhysicsParams;
use simulation::scene::Scene;
use simulation::slope::{SlideRest, SlopeSpeedRule};
use simulation::trial::{
    SCENE_LABEL, TRIAL_BAG_OPTIONS, TopicNames, TrialMetadata, TrialRecorder, record_trial,
};

/// Where an object that slid off the slope comes to rest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum SlideRestArg {
    /// Where floor friction stops it, at the cache's top edge (the default reading).
    Edge,
    /// At a uniformly random free spot of the cache.
    Cache,
}

/// How the slope's speed rule reads a robot's heading.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum SlopeSpeedRuleArg {
    /// The sign of the heading's uphill component picks 0.2 or 1.5 (the default).
    Sign,
    /// The factor scales with the uphill component sin θ, from 1 across the slope to
    /// 0.2 straight up and 1.5 straight down (docs/MODEL.md §3).
    Continuous,
}

/// Trace file layout.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum TraceFormat {
    /// tick,time,entity,x,y,heading,left,right,deliveries (full precision).
    Ours,
    /// tick,entity,x,y,heading with entities fb0, fb1, … and cyl0, cyl1, …, as ARGoS's reference recordings.
    Argos,
}

/// Run one foraging episode in process from genome files, print the deliveries, and
/// optionally write every tick's poses, wheel speeds and object positions as CSV.
/// With --scene, run a constructed scene instead: bodies at given poses with constant
/// wheel commands and no controllers (docs/SCENES.md).
#[derive(Debug, Parser)]
#[command(name = "foraging-episode", version = msgs::SOFTWARE_VERSION)]
struct Args {
    /// Genome file driving every robot (a homogeneous team).
    #[arg(long, conflicts_with_all = ["dropper", "collector", "scene", "team"], required_unless_present_any = ["dropper", "collector", "scene", "team"])]
    genome: Option<PathBuf>,
    /// A team directory of `robot_<i>.genome` files, i = 0..S-1, as `evolution_node
    /// extract-team` writes it: robot i runs `robot_<i>.genome` (the full task by default).
    #[arg(long, value_name = "DIR", conflicts_with_all = ["dropper", "collector", "scene", "robots"])]
    team: Option<PathBuf>,
    /// Run this constructed scene file (TOML; docs/SCENES.md) instead of an episode:
    /// no controllers, constant wheel commands; its ticks and sub-steps apply. With
    /// --bag its trial is recorded (every robot's sensors at every tick, from tick 0).
    #[arg(long, value_name = "FILE", conflicts_with_all = ["dropper", "collector", "task", "robots", "seconds", "team", "slide_rest", "slope_speed_rule"])]
    scene: Option<PathBuf>,
    /// Dropper genome of a specialist team: robots 0 .. S/2 (needs --collector).
    #[arg(long, requires = "collector")]
    dropper: Option<PathBuf>,
    /// Collector genome of a specialist team: robots S/2 .. S (needs --dropper).
    #[arg(long, requires = "dropper")]
    collector: Option<PathBuf>,
    /// Scenario; by default the task the genome was evolved for (full for a team).
    #[arg(long, value_enum)]
    task: Option<Task>,
    /// Number of robots S; by default the genome file's team size (twice it for a team).
    #[arg(long)]
    robots: Option<usize>,
    /// Episode seed: fixes initial poses, object positions and respawns (not the
    /// experiment seed of experiment and genome files; --seed is an alias).
    #[arg(long = "episode-seed", visible_alias = "seed", default_value_t = simulation::episode::DEFAULT_EPISODE_SEED)]
    seed: u64,
    /// Trial id of the bag's messages (`FootBotSensors.trial`), by default the episode
    /// seed: give the `--trial-id` of the `sim_node` trial this one stands for.
    #[arg(long, requires = "bag", conflicts_with = "scene")]
    trial_id: Option<u64>,
    /// Physics sub-steps per control tick (a scene file's own value wins).
    #[arg(long, default_value_t = SUBSTEPS_PER_TICK)]
    substeps: u32,
    /// Solver passes per sub-step.
    #[arg(long, default_value_t = PhysicsParams::default().solver_iterations)]
    iterations: usize,
    /// Where an object that slid off the slope comes to rest.
    #[arg(long, value_enum, default_value_t = SlideRestArg::Edge)]
    slide_rest: SlideRestArg,
    /// How the slope's speed rule reads a robot's heading.
    #[arg(long, value_enum, default_value_t = SlopeSpeedRuleArg::Sign)]
    slope_speed_rule: SlopeSpeedRuleArg,
    /// Speed objects slide down the slope at by themselves, m/s.
    #[arg(long, value_name = "M_PER_S", default_value_t = PhysicsParams::default().slide_speed)]
    slide_speed: f64,
    /// Contact friction between two bodies (robot–robot, robot–object,
    /// object–object); the default is ARGoS's 0.7 × 0.7 (dynamics2d only).
    #[arg(long, value_name = "MU", default_value_t = PhysicsParams::default().body_friction)]
    body_friction: f64,
    /// Contact friction between a body and a wall; the default is ARGoS's 0.7 × 0.1
    /// (dynamics2d only).
    #[arg(long, value_name = "MU", default_value_t = PhysicsParams::default().wall_friction)]
    wall_friction: f64,
    /// Episode length in seconds (of 10 control ticks each).
    #[arg(long, default_value_t = EPISODE_SECONDS)]
    seconds: u32,
    /// Write the per-tick trace as CSV to this file
    /// (tick,time,entity,x,y,heading,left,right,deliveries).
    #[arg(long, value_name = "FILE")]
    trace: Option<PathBuf>,
    /// Record the trial to this MCAP bag: every topic the simulator node publishes
    /// in lockstep, at the same log times, with the scenario, seed and genomes as
    /// metadata (for `evolution_node bag info|play|resim|render`).
    #[arg(long, value_name = "FILE")]
    bag: Option<PathBuf>,
    /// Chunk compression of the bag.
    #[arg(long, value_enum, default_value = "lz4", requires = "bag")]
    compression: Compression,
    /// Layout of the trace file.
    #[arg(long, value_enum, default_value_t = TraceFormat::Ours, requires = "trace")]
    trace_format: TraceFormat,
}

/// Chunk compression of a bag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
enum Compression {
    /// LZ4: fast (the default of trial bags).
    Lz4,
    /// Zstandard: about a third smaller, several times the CPU.
    Zstd,
    /// Uncompressed.
    None,
}

impl Args {
    fn physics(&self) -> PhysicsParams {
        PhysicsParams {
            substeps: self.substeps,
            solver_iterations: self.iterations,
            slide_speed: self.slide_speed,
            body_friction: self.body_friction,
            wall_friction: self.wall_friction,
        }
    }

    /// The setting of the episode: `seconds` of the paper's 10 Hz ticks, simulated
    /// with the physics and readings of the flags.
    fn setting(&self) -> SimulationSetting {
        SimulationSetting {
            ticks_per_second: TICKS_PER_SECOND,
            ticks: self.seconds * TICKS_PER_SECOND,
            physics: self.physics(),
            slide_rest: match self.slide_rest {
                SlideRestArg::Edge => SlideRest::Edge,
                SlideRestArg::Cache => SlideRest::Cache,
            },
            slope_speed_rule: match self.slope_speed_rule {
                SlopeSpeedRuleArg::Sign => SlopeSpeedRule::Sign,
                SlopeSpeedRuleArg::Continuous => SlopeSpeedRule::Continuous,
            },
        }
    }

    /// A trial bag at `path` for `robots` robots, with `metadata` and --compression.
    fn recorder(
        &self,
        path: &Path,
        robots: usize,
        metadata: &TrialMetadata,
    ) -> Result<TrialRecorder> {
        let options = BagOptions {
            compression: match self.compression {
                Compression::Lz4 => BagCompression::Lz4,
                Compression::Zstd => BagCompression::Zstd,
                Compression::None => BagCompression::None,
            },
            ..TRIAL_BAG_OPTIONS
        };
        let names = TopicNames::new("/", robots);
        TrialRecorder::create_with(path, names, Some(metadata), options)
            .with_context(|| format!("cannot create bag {}", path.display()))
    }

    fn write_trace(&self, trace: &Trace, tick_seconds: f64) -> Result<()> {
        let Some(path) = &self.trace else {
            return Ok(());
        };
        let file = File::create(path)
            .with_context(|| format!("cannot create trace file {}", path.display()))?;
        let out = BufWriter::new(file);
        match self.trace_format {
            TraceFormat::Ours => trace.write_csv(tick_seconds, out),
            TraceFormat::Argos => trace.write_argos_csv(out),
        }
        .with_context(|| format!("cannot write {}", path.display()))
    }
}

fn run_scene(args: &Args, path: &std::path::Path) -> Result<()> {
    let scene = Scene::read(path)?;
    let cannot = || format!("scene {} cannot be simulated", path.display());
    let trace = scene.run(args.physics(), args.seed).with_context(cannot)?;
    let scenario = scene.scenario(args.physics());
    args.write_trace(&trace, scenario.tick_seconds())?;
    if let Some(bag) = &args.bag {
        let metadata = TrialMetadata::new(&scenario, args.seed)
            .label("recorded_by", "foraging-episode")
            .label(SCENE_LABEL, path.display());
        let mut recorder = args.recorder(bag, scenario.robots, &metadata)?;
        scene
            .record(args.physics(), args.seed, &mut recorder)
            .with_context(cannot)?;
        recorder
            .finish()
            .with_context(|| format!("cannot write bag {}", bag.display()))?;
    }
    let last = trace.ticks.last().expect("a trace holds tick 0");
    println!(
        "scene {}: {} robots, {} objects, {} ticks",
        path.display(),
        last.robots.len(),
        last.objects.len(),
        last.tick
    );
    for (i, r) in last.robots.iter().enumerate() {
        println!(
            "  footbot_{i}: ({:.4}, {:.4}) heading {:.4}",
            r.pose.x, r.pose.y, r.pose.heading
        );
    }
    for (j, o) in last.objects.iter().enumerate() {
        if let Some(p) = o {
            println!("  object_{j}: ({:.4}, {:.4})", p.x, p.y);
        }
    }
    Ok(())
}

fn load(path: &Path) -> Result<GenomeFile> {
    Ok(GenomeFile::load(path)?)
}

fn main() -> ExitCode {
    match run(Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::FAILURE
        }
    }
}

/// The genomes an episode runs, from `--genome`, `--dropper`/`--collector` or `--team`.
struct LoadedTeam {
    /// The networks: one for a homogeneous team, dropper then collector for
    /// specialists, one per robot for a team directory.
    networks: Vec<Network>,
    /// The behaviour each network was evolved for.
    roles: Vec<Behaviour>,
    /// Whether robots take the dropper and collector networks by the specialist rule.
    specialists: bool,
    /// S when `--robots` is not given.
    default_robots: usize,
    /// The scenario when `--task` is not given.
    task: Task,
}

fn load_team(args: &Args) -> Result<LoadedTeam> {
    match (&args.genome, &args.dropper, &args.collector, &args.team) {
        (Some(path), _, _, _) => {
            let file = load(path)?;
            Ok(LoadedTeam {
                networks: vec![Network::new(&file.genome)],
                roles: vec![file.behaviour],
                specialists: false,
                default_robots: file.team_size as usize,
                task: Task::of(file.behaviour),
            })
        }
        (None, Some(d), Some(c), _) => {
            let (dropper, collector) = (load(d)?, load(c)?);
            Ok(LoadedTeam {
                networks: vec![
                    Network::new(&dropper.genome),
                    Network::new(&collector.genome),
                ],
                roles: vec![Behaviour::Dropper, Behaviour::Collector],
                specialists: true,
                default_robots: 2 * dropper.team_size as usize,
                task: Task::Full,
            })
        }
        (None, None, None, Some(dir)) => {
            let files = controller::genome::team_dir::genome_files(dir)?;
            let loaded = files.iter().map(|f| load(f)).collect::<Result<Vec<_>>>()?;
            Ok(LoadedTeam {
                networks: loaded.iter().map(|f| Network::new(&f.genome)).collect(),
                roles: loaded.iter().map(|f| f.behaviour).collect(),
                specialists: false,
                default_robots: loaded.len(),
                task: Task::Full,
            })
        }
        _ => bail!("give --genome, --dropper and --collector, or --team"),
    }
}

fn run(args: Args) -> Result<()> {
    if let Some(path) = &args.scene {
        return run_scene(&args, path);
    }
    let team = load_team(&args)?;
    let robots = args.robots.unwrap_or(team.default_robots);
    if team.specialists && !robots.is_multiple_of(2) {
        bail!(
            "a specialist team needs an even number of robots (S/2 droppers + S/2 collectors), got {robots}"
        );
    }
    let (networks, roles) = (team.networks, team.roles);
    let task = args.task.unwrap_or(team.task);
    let behaviour = task.behaviour();
    let scenario = Scenario::new(behaviour, robots, &args.setting());
    // Each robot's network: one per role of a specialist team, else one per robot
    // (a team directory) or one for all.
    let members: Vec<usize> = if team.specialists {
        Behaviour::specialist_team(robots)
            .map(|role| usize::from(role == Behaviour::Collector))
            .collect()
    } else if networks.len() == 1 {
        vec![0; robots]
    } else {
        // A team directory: its size is the robot count (clap refuses --robots).
        (0..robots).collect()
    };
    let controllers: Vec<&Network> = members.iter().map(|&m| &networks[m]).collect();
    let recorded = if let Some(path) = &args.bag {
        let team: Vec<_> = members
            .iter()
            .map(|&m| (networks[m].genes(), roles[m]))
            .collect();
        let trial = args.trial_id.unwrap_or(args.seed);
        let metadata = TrialMetadata::new(&scenario, args.seed)
            .with_trial(trial)
            .with_team(&team)
            .label("recorded_by", "foraging-episode");
        let mut recorder = args.recorder(path, robots, &metadata)?;
        let result = record_trial(&scenario, args.seed, trial, &controllers, &mut recorder)?;
        recorder
            .finish()
            .with_context(|| format!("cannot write bag {}", path.display()))?;
        Some(result)
    } else {
        None
    };
    let result = match (&args.trace, recorded) {
        (None, Some(result)) => result,
        (None, None) => run_episode(&scenario, args.seed, &controllers)?,
        (Some(_), _) => {
            let (result, trace) = run_episode_traced(&scenario, args.seed, &controllers)?;
            args.write_trace(&trace, scenario.tick_seconds())?;
            result
        }
    };
    println!(
        "{} robots{}, {} task, seed {}, {} s: {} deliveries to the {}",
        robots,
        if team.specialists {
            " (droppers and collectors)"
        } else {
            ""
        },
        task.name(),
        args.seed,
        args.seconds,
        result.deliveries,
        scenario.goal_area.name()
    );
    Ok(())
}
