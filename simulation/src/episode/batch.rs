//! A batch message's header as an [`EvolutionSetting`] and its genomes, both ways:
//! what travels between the evolution node and a `sim_node` worker, and nothing else.

use controller::ParseBehaviourError;
use msgs::foraging_msgs::EvaluationBatch;
use thiserror::Error;

use super::{EvolutionSetting, SimulationSetting};

/// Why a batch does not describe episodes this worker can run.
#[derive(Debug, Error, PartialEq)]
pub enum BatchError {
    /// The behaviour's name is not one of the paper's.
    #[error("batch {batch_id}: {error}")]
    Behaviour {
        /// The batch.
        batch_id: u64,
        /// The parse error (in the message, so not also a source).
        error: ParseBehaviourError,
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
    /// Writes the setting into a batch's header fields (the model's open choices are
    /// not carried: see [`EvolutionSetting::simulation`]).
    pub fn write_into(&self, batch: &mut EvaluationBatch) {
        batch.behaviour = self.behaviour.name().to_owned();
        batch.team_size = self.team_size;
        batch.substeps = self.simulation.physics.substeps;
        batch.ticks = self.simulation.ticks;
        batch.ticks_per_second = self.simulation.ticks_per_second;
    }

    /// The setting a batch's header fields describe, with the default reading of
    /// every open choice.
    pub fn of_batch(batch: &EvaluationBatch) -> Result<EvolutionSetting, BatchError> {
        let behaviour = batch
            .behaviour
            .parse()
            .map_err(|error| BatchError::Behaviour {
                batch_id: batch.batch_id,
                error,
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
    use controller::Behaviour;
    use msgs::foraging_msgs::EpisodeTask;

    fn setting() -> EvolutionSetting {
        EvolutionSetting {
            behaviour: Behaviour::Collector,
            team_size: 2,
            simulation: SimulationSetting::new(8, 20, 3),
        }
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
}
