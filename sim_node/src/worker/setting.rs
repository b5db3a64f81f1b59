//! How each episode of an evolutionary run is simulated: the one definition the
//! evolution node's in-process evaluator and every `sim_node` worker share, so an
//! episode gives the same fitness wherever it runs.

use controller_node::{Behaviour, GenomeError, Network, ParseBehaviourError};
use msgs::foraging_msgs::EvaluationBatch;
use thiserror::Error;

use crate::episode::{EpisodeError, Scenario, SimulationSetting, run_episode};

/// The setting of every episode of one evolutionary run (SPEC §5, §7): the behaviour
/// evolved, the team size S* and how each episode is simulated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvolutionSetting {
    /// The behaviour evolved: it fixes the initial and goal areas.
    pub behaviour: Behaviour,
    /// Robots per team, S*; all share the individual's genome.
    pub team_size: u32,
    /// How each episode is simulated. A batch message carries its tick rate, episode
    /// length and sub-steps, not the model's open choices: a worker always simulates
    /// the default choices, and the evolution node refuses DDS workers for any other
    /// reading.
    pub simulation: SimulationSetting,
}

/// Why an episode's fitness could not be measured.
#[derive(Debug, Error)]
pub enum FitnessError {
    /// The genome is not a network's.
    #[error("bad genome")]
    Genome(#[from] GenomeError),
    /// The simulation failed.
    #[error("episode failed")]
    Episode(#[from] EpisodeError),
}

/// Why a batch does not describe episodes this worker can run.
#[derive(Debug, Error, PartialEq)]
pub enum BatchError {
    /// The behaviour's name is not one of the paper's.
    #[error("batch {batch_id}: {source}")]
    Behaviour {
        /// The batch.
        batch_id: u64,
        /// The parse error.
        #[source]
        source: ParseBehaviourError,
    },
    /// The genomes do not split into one per task.
    #[error("batch {batch_id}: {values} genome values do not split into {tasks} genomes")]
    Genomes {
        /// The batch.
        batch_id: u64,
        /// Values in `genomes`.
        values: usize,
        /// Tasks in the batch.
        tasks: usize,
    },
}

impl EvolutionSetting {
    /// The scenario of every episode: the behaviour's areas (SPEC §7), `team_size`
    /// robots, simulated as `simulation` says.
    pub fn scenario(&self) -> Scenario {
        Scenario::new(self.behaviour, self.team_size as usize, &self.simulation)
    }

    /// The fitness of `genome` in the episode of `seed`: the deliveries of a team of
    /// `team_size` robots all controlled by it.
    pub fn fitness(&self, seed: u64, genome: &[f64]) -> Result<f64, FitnessError> {
        let network = Network::from_genes(genome)?;
        let controllers = vec![&network; self.team_size as usize];
        let result = run_episode(&self.scenario(), seed, &controllers)?;
        Ok(f64::from(result.deliveries))
    }

    /// Writes the setting into a batch's header fields.
    pub fn write_into(&self, batch: &mut EvaluationBatch) {
        batch.behaviour = self.behaviour.name().to_owned();
        batch.team_size = self.team_size;
        batch.substeps = self.simulation.physics.substeps;
        batch.ticks = self.simulation.ticks;
        batch.ticks_per_second = self.simulation.ticks_per_second;
    }

    /// The setting a batch's header fields describe.
    pub fn of_batch(batch: &EvaluationBatch) -> Result<EvolutionSetting, BatchError> {
        let behaviour = batch
            .behaviour
            .parse()
            .map_err(|source| BatchError::Behaviour {
                batch_id: batch.batch_id,
                source,
            })?;
        Ok(EvolutionSetting {
            behaviour,
            team_size: batch.team_size,
            simulation: SimulationSetting::new(batch.ticks_per_second, batch.ticks, batch.substeps),
        })
    }
}

/// The genome of each of `batch`'s tasks, in the tasks' order.
pub fn batch_genomes(batch: &EvaluationBatch) -> Result<Vec<&[f64]>, BatchError> {
    let tasks = batch.tasks.len();
    let values = batch.genomes.len();
    if tasks == 0 {
        return if values == 0 {
            Ok(Vec::new())
        } else {
            Err(BatchError::Genomes {
                batch_id: batch.batch_id,
                values,
                tasks,
            })
        };
    }
    if !values.is_multiple_of(tasks) {
        return Err(BatchError::Genomes {
            batch_id: batch.batch_id,
            values,
            tasks,
        });
    }
    Ok(batch.genomes.chunks(values / tasks).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arena::Area;
    use msgs::foraging_msgs::EpisodeTask;

    fn setting() -> EvolutionSetting {
        EvolutionSetting {
            behaviour: Behaviour::Collector,
            team_size: 2,
            simulation: SimulationSetting::new(8, 20, 3),
        }
    }

    #[test]
    fn scenario_has_the_behaviours_areas_and_the_settings_sizes() {
        let scenario = setting().scenario();
        assert_eq!(scenario.initial_area, Area::Cache);
        assert_eq!(scenario.goal_area, Area::Target);
        assert_eq!(scenario.robots, 2);
        assert_eq!(scenario.setting.ticks, 20);
        assert_eq!(scenario.setting.physics.substeps, 3);
        assert_eq!(scenario.tick_seconds(), 0.125);
    }

    #[test]
    fn a_batch_carries_the_setting_unchanged() {
        let mut batch = EvaluationBatch::default();
        setting().write_into(&mut batch);
        assert_eq!(batch.behaviour, "collector");
        assert_eq!(EvolutionSetting::of_batch(&batch), Ok(setting()));
        batch.behaviour = "juggler".into();
        assert!(matches!(
            EvolutionSetting::of_batch(&batch),
            Err(BatchError::Behaviour { .. })
        ));
    }

    #[test]
    fn genomes_split_one_per_task() {
        let task = EpisodeTask { index: 0, seed: 0 };
        let mut batch = EvaluationBatch {
            genomes: vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0],
            tasks: vec![task; 3],
            ..EvaluationBatch::default()
        };
        // 6 values over 3 tasks: genomes of 2 values each.
        let genomes = batch_genomes(&batch).unwrap();
        assert_eq!(genomes, vec![&[1.0, 2.0][..], &[3.0, 4.0], &[5.0, 6.0]]);
        batch.tasks.pop();
        batch.tasks.pop();
        batch.tasks.push(task);
        batch.genomes.pop();
        // 5 values over 2 tasks do not split.
        assert_eq!(
            batch_genomes(&batch),
            Err(BatchError::Genomes {
                batch_id: 0,
                values: 5,
                tasks: 2
            })
        );
    }

    #[test]
    fn fitness_is_the_deliveries_of_the_homogeneous_team() {
        let genome = vec![0.1; controller_node::network::GENOME_LENGTH];
        let network = Network::from_genes(&genome).unwrap();
        let expected = run_episode(&setting().scenario(), 77, &[&network, &network])
            .unwrap()
            .deliveries;
        assert_eq!(setting().fitness(77, &genome).unwrap(), f64::from(expected));
        assert!(matches!(
            setting().fitness(77, &genome[1..]),
            Err(FitnessError::Genome(_))
        ));
    }
}
