//! A batch in, its results out: every episode on the current rayon pool.

use msgs::foraging_msgs::EvaluationBatch;
use msgs::foraging_msgs::EvaluationResults;
use rayon::prelude::*;

use super::batch::batch_genomes;
use crate::episode::EvolutionSetting;

/// Evaluates every episode of `batch` in parallel on the current rayon pool and
/// signs the results with `worker`. A batch that cannot be evaluated (bad
/// behaviour, bad genome, failed episode) gives results with an `error` and no
/// fitness, so the evolution node fails with that reason instead of waiting.
pub fn evaluate_batch(batch: &EvaluationBatch, worker: &str) -> EvaluationResults {
    let mut results = EvaluationResults {
        worker: worker.to_owned(),
        batch_id: batch.batch_id,
        ..EvaluationResults::default()
    };
    match try_evaluate(batch) {
        Ok(fitness) => {
            results.indices = batch.tasks.iter().map(|t| t.index).collect();
            results.fitness = fitness;
        }
        Err(error) => results.error = error,
    }
    results
}

fn try_evaluate(batch: &EvaluationBatch) -> Result<Vec<f64>, String> {
    let setting = EvolutionSetting::of_batch(batch).map_err(|e| e.to_string())?;
    let genomes = batch_genomes(batch).map_err(|e| e.to_string())?;
    batch
        .tasks
        .par_iter()
        .zip(genomes)
        .map(|(task, genome)| {
            setting.fitness(task.seed, genome).map_err(|error| {
                let cause = std::error::Error::source(&error)
                    .map(|s| format!(": {s}"))
                    .unwrap_or_default();
                format!("episode of individual {}: {error}{cause}", task.index)
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller_node::Behaviour;
    use controller_node::network::GENOME_LENGTH;
    use msgs::foraging_msgs::EpisodeTask;

    fn batch() -> EvaluationBatch {
        let setting = EvolutionSetting {
            behaviour: Behaviour::Dropper,
            team_size: 1,
            simulation: crate::episode::SimulationSetting::new(10, 30, 2),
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
        assert!(
            results
                .error
                .starts_with("episode of individual 7: bad genome"),
            "{}",
            results.error
        );
        bad.behaviour = "juggler".into();
        assert!(evaluate_batch(&bad, "w").error.contains("juggler"));
    }
}
