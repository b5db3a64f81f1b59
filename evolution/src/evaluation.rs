//! Who runs a generation's episodes: [`Workers`], the one place that sets up the
//! evaluator of a run, and [`InProcess`], the real simulator on the current rayon
//! pool. (Over DDS: `evolution_node`'s worker pool.)

use simulation::episode::{EvolutionSetting, FitnessError, ScenarioError};
use thiserror::Error;

use crate::distributed::DistributedError;
use crate::ea::{EvaluationError, EvaluationRequest, Evaluator, ParallelEvaluator, RunIdentity};
use crate::experiment::{Experiment, Simulation};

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

/// Where the episodes of an experiment's runs are simulated: the evaluator of each
/// run. The runner asks it once per run, from the run's thread.
pub trait Workers: Sync {
    /// The evaluator of the run `identity` of `experiment`.
    ///
    /// # Errors
    /// Why no evaluator can be set up: the scenario cannot be simulated, or the
    /// workers cannot be reached or cannot simulate this experiment.
    fn evaluator(
        &self,
        experiment: &Experiment,
        identity: &RunIdentity,
    ) -> Result<Box<dyn Evaluator + Send + Sync>, EvaluatorSetupError>;
}

/// Threads of this process: an [`InProcessEvaluator`] per run (the default of
/// `evolution_node evolve --workers`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct InProcess;

impl Workers for InProcess {
    fn evaluator(
        &self,
        experiment: &Experiment,
        identity: &RunIdentity,
    ) -> Result<Box<dyn Evaluator + Send + Sync>, EvaluatorSetupError> {
        Ok(Box::new(InProcessEvaluator::new(evolution_setting(
            experiment.simulation(),
            identity,
        ))?))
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
}

/// Whether `sim_node` workers can simulate `experiment`'s episodes: the batch message
/// carries the default reading of the model only, so a non-default choice under
/// `[simulation]` is refused, before any DDS participant starts.
///
/// # Errors
/// [`EvaluatorSetupError::NotOverDds`] with the first such choice.
pub fn check_over_dds(experiment: &Experiment) -> Result<(), EvaluatorSetupError> {
    match experiment
        .simulation()
        .choices()
        .non_default()
        .into_iter()
        .next()
    {
        Some((setting, value)) => Err(EvaluatorSetupError::NotOverDds(setting, value)),
        None => Ok(()),
    }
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
    fn in_process_workers_set_up_a_run() {
        let experiment = Experiment::from_toml_str(
            "name = \"t\"\nseed = 1\noutput_dir = \"o\"\nruns = 1\n[behaviours.dropper]\nteam_sizes = [1]\ngenerations = 2\n",
            &[],
        )
        .unwrap();
        assert!(
            InProcess
                .evaluator(&experiment, &identity(Behaviour::Dropper, 1))
                .is_ok()
        );
        assert!(check_over_dds(&experiment).is_ok());
    }

    #[test]
    fn dds_workers_are_refused_for_a_reading_the_batch_cannot_carry() {
        let experiment = Experiment::from_toml_str(
            "name = \"x\"\nseed = 1\noutput_dir = \"/tmp/x\"\nruns = 1\n[simulation]\nslide_rest = \"cache\"\n\
             [behaviours.dropper]\nteam_sizes = [1]\ngenerations = 2\n",
            &[],
        )
        .unwrap();
        let error =
            check_over_dds(&experiment).expect_err("refused before any DDS participant starts");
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
            let error =
                check_over_dds(&experiment).expect_err("refused before any DDS participant starts");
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
            InProcess
                .evaluator(&experiment, &identity(Behaviour::Dropper, 1))
                .is_ok()
        );
    }
}
