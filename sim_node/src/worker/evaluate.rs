//! A batch in, its results out: every episode on the current rayon pool.

use controller::GenomeError;
use msgs::foraging_msgs::EvaluationBatch;
use msgs::foraging_msgs::EvaluationResults;
use msgs::ros::error_chain;
use rayon::prelude::*;
use thiserror::Error;

use super::admission::{BatchRejection, admit};
use simulation::episode::batch_genomes;
use simulation::episode::{EpisodeError, FitnessError};

/// Why a batch gave no fitness: what its results carry back.
#[derive(Debug, Error)]
pub enum BatchFailure {
    /// The batch was refused before any episode ran.
    #[error("refused")]
    Refused(#[from] BatchRejection),
    /// An individual's genome is not a network's.
    #[error("episode of individual {index}: bad genome")]
    BadGenome {
        /// The individual.
        index: u32,
        /// What is wrong with its genome.
        #[source]
        source: GenomeError,
    },
    /// An episode could not be simulated.
    #[error("episode of individual {index}: episode failed")]
    EpisodeFailed {
        /// The individual.
        index: u32,
        /// Why the simulation failed.
        #[source]
        source: EpisodeError,
    },
}

impl BatchFailure {
    /// The results' `error_kind` of this failure (an `EvaluationResults::ERROR_*`).
    pub fn kind(&self) -> u8 {
        match self {
            BatchFailure::Refused(_) => EvaluationResults::ERROR_BAD_REQUEST,
            BatchFailure::BadGenome { .. } => EvaluationResults::ERROR_BAD_GENOME,
            BatchFailure::EpisodeFailed { .. } => EvaluationResults::ERROR_EPISODE_FAILED,
        }
    }
}

/// Evaluates every episode of `batch` in parallel on the current rayon pool and
/// signs the results with `worker`. A batch that cannot be evaluated (refused by
/// [`admit`], a bad genome, a failed episode) gives results with an `error` and
/// no fitness, so the evolution node learns why instead of waiting.
pub fn evaluate_batch(batch: &EvaluationBatch, worker: &str) -> EvaluationResults {
    match try_evaluate(batch) {
        Ok(fitness) => EvaluationResults {
            worker: worker.to_owned(),
            batch_id: batch.batch_id,
            indices: batch.tasks.iter().map(|t| t.index).collect(),
            fitness,
            ..EvaluationResults::default()
        },
        Err(failure) => failed(batch.batch_id, worker, &failure),
    }
}

/// The results that say batch `batch_id` failed with `failure`.
pub fn failed(batch_id: u64, worker: &str, failure: &BatchFailure) -> EvaluationResults {
    EvaluationResults {
        worker: worker.to_owned(),
        batch_id,
        error: error_chain(failure),
        error_kind: failure.kind(),
        ..EvaluationResults::default()
    }
}

fn try_evaluate(batch: &EvaluationBatch) -> Result<Vec<f64>, BatchFailure> {
    let setting = admit(batch)?;
    let genomes = batch_genomes(batch).map_err(BatchRejection::from)?;
    batch
        .tasks
        .par_iter()
        .zip(genomes)
        .map(|(task, genome)| {
            setting
                .fitness(task.seed, genome)
                .map_err(|error| match error {
                    FitnessError::Genome(source) => BatchFailure::BadGenome {
                        index: task.index,
                        source,
                    },
                    FitnessError::Episode(source) => BatchFailure::EpisodeFailed {
                        index: task.index,
                        source,
                    },
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::Behaviour;
    use controller::genome::GENOME_LENGTH;
    use msgs::foraging_msgs::EpisodeTask;
    use simulation::episode::EvolutionSetting;

    fn batch() -> EvaluationBatch {
        let setting = EvolutionSetting {
            behaviour: Behaviour::Dropper,
            team_size: 1,
            simulation: simulation::episode::SimulationSetting::new(10, 30, 2),
        };
        let mut batch = EvaluationBatch {
            worker: "w".into(),
            batch_id: 5,
            genomes: [vec![0.3; GENOME_LENGTH], vec![-0.2; GENOME_LENGTH]].concat(),
            tasks: vec![
                EpisodeTask { index: 4, seed: 9 },
                EpisodeTask { index: 7, seed: 10 },
            ],
            ..EvaluationBatch::default()
        };
        setting.write_into(&mut batch);
        batch
    }

    #[test]
    fn each_task_gets_its_own_genomes_fitness() {
        let batch = batch();
        let results = evaluate_batch(&batch, "w");
        let setting = EvolutionSetting::of_batch(&batch).unwrap();
        assert_eq!(results.error, "");
        assert_eq!(results.error_kind, EvaluationResults::ERROR_NONE);
        assert_eq!(results.batch_id, 5);
        assert_eq!(results.indices, vec![4, 7]);
        assert_eq!(
            results.fitness,
            vec![
                setting.fitness(9, &[0.3; GENOME_LENGTH]).unwrap(),
                setting.fitness(10, &[-0.2; GENOME_LENGTH]).unwrap()
            ]
        );
    }

    #[test]
    fn a_bad_batch_reports_why() {
        let mut bad = batch();
        bad.genomes[GENOME_LENGTH + 3] = f64::NAN;
        let results = evaluate_batch(&bad, "w");
        assert!(results.fitness.is_empty());
        assert_eq!(results.error_kind, EvaluationResults::ERROR_BAD_GENOME);
        assert!(
            results
                .error
                .starts_with("episode of individual 7: bad genome"),
            "{}",
            results.error
        );
        assert!(results.error.contains("gene 3 is NaN"), "{}", results.error);
        bad.behaviour = "juggler".into();
        let refused = evaluate_batch(&bad, "w");
        assert!(refused.error.starts_with("refused: "), "{}", refused.error);
        assert_eq!(refused.error_kind, EvaluationResults::ERROR_BAD_REQUEST);
        assert!(refused.error.contains("juggler"), "{}", refused.error);
        // Each cause said once in the chain (before: "refused: batch 1: X: X").
        assert_eq!(
            refused.error.matches("juggler").count(),
            1,
            "{}",
            refused.error
        );
        // A genome one value short is refused before any episode runs.
        let mut short = batch();
        short.genomes.pop();
        let refused = evaluate_batch(&short, "w");
        assert!(refused.error.contains("genome values"), "{}", refused.error);
        assert!(refused.fitness.is_empty() && refused.indices.is_empty());
    }
}
