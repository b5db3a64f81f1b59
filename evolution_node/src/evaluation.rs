//! Who runs a generation's episodes: the in-process evaluator (the real simulator on
//! the current rayon pool) and the one place that picks an evaluator for a run.

use std::fmt;

use simulation::episode::{EvolutionSetting, FitnessError, ScenarioError};
use thiserror::Error;

use crate::distributed::{DispatchConfig, DistributedError};
#[cfg(feature = "ros2")]
use crate::distributed::{WorkerPool, WorkerPoolOptions};
use crate::ea::{EvaluationError, EvaluationRequest, Evaluator, ParallelEvaluator, RunIdentity};
use crate::experiment::{Experiment, Simulation};
use crate::features::WithoutRos2;
#[cfg(not(feature = "ros2"))]
use crate::features::without_ros2;

/// The setting of every episode of the run `identity`: its behaviour (which fixes the
/// areas, MODEL.md §7) and S*, in the experiment's simulation setting
/// ([`Simulation::setting`]). `sim_node` workers simulate the batches they receive in
/// the same setting.
pub fn evolution_setting(simulation: &Simulation, identity: &RunIdentity) -> EvolutionSetting {
    EvolutionSetting {
        behaviour: identity.key.behaviour,
        team_size: identity.key.team_size,
        simulation: simulation.setting(),
    }
}

/// Evaluates a generation in this process: every individual's episode with the real
/// simulator, in parallel on the current rayon pool. The fitness is
/// [`EvolutionSetting::fitness`], the one a `sim_node` worker computes too: the
/// episode's deliveries to the scenario's goal area (MODEL.md §7).
#[derive(Debug, Clone)]
pub struct InProcessEvaluator {
    setting: EvolutionSetting,
}

impl InProcessEvaluator {
    /// An evaluator of the episodes of `setting`, whose scenario must be simulable.
    pub fn new(setting: EvolutionSetting) -> Result<Self, ScenarioError> {
        setting.scenario().validate()?;
        Ok(Self { setting })
    }

    fn episode(&self, request: &EvaluationRequest<'_>) -> Result<f64, FitnessError> {
        self.setting.fitness(request.seed, request.genome)
    }
}

impl Evaluator for InProcessEvaluator {
    fn evaluate(&self, requests: &[EvaluationRequest<'_>]) -> Result<Vec<f64>, EvaluationError> {
        ParallelEvaluator::new(|request: &EvaluationRequest<'_>| self.episode(request))
            .evaluate(requests)
    }
}

/// Where the episodes of an evolutionary run are simulated (`--workers`: clap derives
/// the names `in-process` and `dds` and their parsing).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Workers {
    /// Threads of this process (the default).
    #[default]
    InProcess,
    /// `sim_node` workers over DDS.
    Dds,
}

impl Workers {
    /// The name used on the command line.
    pub const fn name(self) -> &'static str {
        match self {
            Self::InProcess => "in-process",
            Self::Dds => "dds",
        }
    }
}

impl fmt::Display for Workers {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Where the episodes are simulated and, over DDS, how batches are dispatched.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct WorkerSetup {
    /// Where the episodes are simulated.
    pub workers: Workers,
    /// Timing and sizes of dispatching (used with [`Workers::Dds`]).
    pub dispatch: DispatchConfig,
}

impl From<Workers> for WorkerSetup {
    /// `workers` with the default dispatching.
    fn from(workers: Workers) -> Self {
        Self {
            workers,
            dispatch: DispatchConfig::default(),
        }
    }
}

/// Why no evaluator could be set up for a run.
#[derive(Debug, Error)]
pub enum EvaluatorSetupError {
    /// The run's scenario cannot be simulated.
    #[error("the run's scenario cannot be simulated")]
    Scenario(#[from] ScenarioError),
    /// The DDS workers could not be reached.
    #[error("cannot evaluate over DDS")]
    Distributed(#[from] DistributedError),
    /// The experiment asks for a reading of the model the DDS batch message cannot
    /// carry: the setting (under `[simulation]`) and its value.
    #[error(
        "simulation.{0} = {1} is not supported with --workers dds (the batch message carries no such field): use --workers in-process"
    )]
    NotOverDds(&'static str, String),
    /// This build cannot evaluate over DDS.
    #[error(transparent)]
    WithoutRos2(#[from] WithoutRos2),
}

/// The evaluator of the run `identity` of `experiment` on `workers`: the one place
/// where the kind of workers is chosen.
pub fn evaluator_for(
    workers: impl Into<WorkerSetup>,
    experiment: &Experiment,
    identity: &RunIdentity,
) -> Result<Box<dyn Evaluator + Send + Sync>, EvaluatorSetupError> {
    let WorkerSetup { workers, dispatch } = workers.into();
    match workers {
        Workers::InProcess => Ok(Box::new(InProcessEvaluator::new(evolution_setting(
            experiment.simulation(),
            identity,
        ))?)),
        Workers::Dds => {
            if let Some((setting, value)) = experiment
                .simulation()
                .choices()
                .non_default()
                .into_iter()
                .next()
            {
                return Err(EvaluatorSetupError::NotOverDds(setting, value));
            }
            dds_evaluator(experiment, identity, dispatch)
        }
    }
}

/// An evaluator of the run `identity` of `experiment` on the `sim_node` workers of
/// the `ROS_DOMAIN_ID` domain, through a participant of its own.
#[cfg(feature = "ros2")]
fn dds_evaluator(
    experiment: &Experiment,
    identity: &RunIdentity,
    dispatch: DispatchConfig,
) -> Result<Box<dyn Evaluator + Send + Sync>, EvaluatorSetupError> {
    let pool = WorkerPool::connect(WorkerPoolOptions {
        dispatch,
        ..WorkerPoolOptions::default()
    })?;
    Ok(Box::new(pool.evaluator(evolution_setting(
        experiment.simulation(),
        identity,
    ))))
}

/// Without the feature `ros2` there are no DDS workers to evaluate on.
#[cfg(not(feature = "ros2"))]
fn dds_evaluator(
    _: &Experiment,
    _: &RunIdentity,
    _: DispatchConfig,
) -> Result<Box<dyn Evaluator + Send + Sync>, EvaluatorSetupError> {
    Err(without_ros2("--workers dds").into())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ea::RunKey;
    use controller::{Behaviour, Network};
    use simulation::arena::Area;
    use simulation::episode::run_episode;

    fn identity(behaviour: Behaviour, team_size: u32) -> RunIdentity {
        RunIdentity {
            experiment_seed: 3,
            key: RunKey {
                behaviour,
                team_size,
                run: 0,
            },
        }
    }

    fn short() -> Simulation {
        Simulation {
            substeps_per_tick: 2,
            episode_seconds: 3,
            ticks_per_second: 10,
            ..Simulation::default()
        }
    }

    #[test]
    fn scenario_follows_the_behaviour_and_the_simulation() {
        // 3 s at 10 ticks/s = 30 ticks of 0.1 s; the collector's objects go cache → target.
        let scenario = evolution_setting(&short(), &identity(Behaviour::Collector, 3)).scenario();
        assert_eq!(scenario.robots, 3);
        assert_eq!(scenario.setting.ticks, 30);
        assert_eq!(scenario.setting.physics.substeps, 2);
        assert_eq!(scenario.tick_seconds(), 0.1);
        assert_eq!(
            (scenario.initial_area, scenario.goal_area),
            (Area::Cache, Area::Target)
        );
    }

    #[test]
    fn fitness_is_the_episodes_deliveries_whatever_the_order() {
        let setting = evolution_setting(&short(), &identity(Behaviour::Dropper, 2));
        let scenario = setting.scenario();
        let evaluator = InProcessEvaluator::new(setting).unwrap();
        let genomes: Vec<Vec<f64>> = (0..4)
            .map(|i| {
                (0..506)
                    .map(|g| ((g * 7 + i * 13) % 17) as f64 / 8.0 - 1.0)
                    .collect()
            })
            .collect();
        let requests: Vec<EvaluationRequest> = genomes
            .iter()
            .enumerate()
            .map(|(i, genome)| EvaluationRequest {
                index: i as u32,
                seed: 100 + i as u64,
                genome,
            })
            .collect();
        let fitness = evaluator.evaluate(&requests).unwrap();
        for (request, value) in requests.iter().zip(&fitness) {
            let network = Network::from_genes(request.genome).unwrap();
            let alone = run_episode(&scenario, request.seed, &[&network, &network]).unwrap();
            assert_eq!(*value, f64::from(alone.deliveries));
        }
        let mut reversed = requests.clone();
        reversed.reverse();
        let mut back = evaluator.evaluate(&reversed).unwrap();
        back.reverse();
        assert_eq!(back, fitness);
    }

    #[test]
    fn a_short_genome_is_an_episode_error_of_that_individual() {
        let evaluator = InProcessEvaluator::new(evolution_setting(
            &short(),
            &identity(Behaviour::Generalist, 1),
        ))
        .unwrap();
        let genome = vec![0.0; 10];
        let requests = [EvaluationRequest {
            index: 4,
            seed: 1,
            genome: &genome,
        }];
        match evaluator.evaluate(&requests) {
            Err(EvaluationError::Episode { index: 4, .. }) => {}
            other => panic!("expected an episode error of individual 4, got {other:?}"),
        }
    }

    #[test]
    fn workers_are_chosen_by_name() {
        let experiment = Experiment::from_toml_str(
            "name = \"t\"\nseed = 1\noutput_dir = \"o\"\nruns = 1\n[behaviours.dropper]\nteam_sizes = [1]\ngenerations = 2\n",
            &[],
        )
        .unwrap();
        let id = identity(Behaviour::Dropper, 1);
        // `Workers::Dds` would open a DDS participant: the cross-process tests in tests/
        // cover it inside the private network namespace.
        assert!(evaluator_for(Workers::InProcess, &experiment, &id).is_ok());
        use clap::ValueEnum;
        for workers in Workers::value_variants() {
            assert_eq!(Workers::from_str(workers.name(), false), Ok(*workers));
        }
        assert!(Workers::from_str("grid", false).is_err());
    }

    #[cfg(not(feature = "ros2"))]
    #[test]
    fn dds_workers_are_refused_by_a_build_without_ros2() {
        let experiment = Experiment::from_toml_str(
            "name = \"x\"\nseed = 1\noutput_dir = \"/tmp/x\"\nruns = 1\n[behaviours.dropper]\nteam_sizes = [1]\ngenerations = 2\n",
            &[],
        )
        .unwrap();
        let error = evaluator_for(Workers::Dds, &experiment, &identity(Behaviour::Dropper, 1))
            .err()
            .expect("no DDS in this build");
        assert!(matches!(
            error,
            EvaluatorSetupError::WithoutRos2(without_ros2("--workers dds"))
        ));
        assert!(
            error.to_string().contains("built without the ros2 feature"),
            "{error}"
        );
    }

    #[test]
    fn dds_workers_are_refused_for_a_reading_the_batch_cannot_carry() {
        let experiment = Experiment::from_toml_str(
            "name = \"x\"\nseed = 1\noutput_dir = \"/tmp/x\"\nruns = 1\n[simulation]\nslide_rest = \"cache\"\n\
             [behaviours.dropper]\nteam_sizes = [1]\ngenerations = 2\n",
            &[],
        )
        .unwrap();
        let error = evaluator_for(Workers::Dds, &experiment, &identity(Behaviour::Dropper, 1))
            .err()
            .expect("refused before any DDS participant starts");
        assert!(matches!(
            error,
            EvaluatorSetupError::NotOverDds("slide_rest", _)
        ));
        assert!(
            error
                .to_string()
                .contains("simulation.slide_rest = \"cache\""),
            "{error}"
        );
        assert!(error.to_string().contains("--workers in-process"));
    }

    #[test]
    fn dds_workers_are_refused_for_every_reading_the_batch_cannot_carry() {
        let cases = [
            ("slope_speed_rule = \"continuous\"", "slope_speed_rule"),
            ("slide_speed = 0.25", "slide_speed"),
            ("body_friction = 0.3", "body_friction"),
            ("wall_friction = 0.0", "wall_friction"),
        ];
        for (line, setting) in cases {
            let experiment = Experiment::from_toml_str(
                &format!(
                    "name = \"x\"\nseed = 1\noutput_dir = \"/tmp/x\"\nruns = 1\n[simulation]\n{line}\n\
                     [behaviours.dropper]\nteam_sizes = [1]\ngenerations = 2\n"
                ),
                &[],
            )
            .unwrap();
            let error = evaluator_for(Workers::Dds, &experiment, &identity(Behaviour::Dropper, 1))
                .err()
                .expect("refused before any DDS participant starts");
            assert!(
                matches!(error, EvaluatorSetupError::NotOverDds(s, _) if s == setting),
                "{error}"
            );
            assert!(
                error
                    .to_string()
                    .contains(&format!("simulation.{setting} = ")),
                "{error}"
            );
        }
        // The in-process evaluator simulates them.
        let experiment = Experiment::from_toml_str(
            "name = \"x\"\nseed = 1\noutput_dir = \"/tmp/x\"\nruns = 1\n[simulation]\nslide_speed = 0.25\n\
             [behaviours.dropper]\nteam_sizes = [1]\ngenerations = 2\n",
            &[],
        )
        .unwrap();
        let setting = evolution_setting(experiment.simulation(), &identity(Behaviour::Dropper, 1));
        assert_eq!(setting.scenario().setting.physics.slide_speed, 0.25);
        assert!(
            evaluator_for(
                Workers::InProcess,
                &experiment,
                &identity(Behaviour::Dropper, 1)
            )
            .is_ok()
        );
    }
}
