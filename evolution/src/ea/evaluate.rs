//! How a generation is evaluated: the EA hands over every individual's episode at
//! once and gets back their fitness, whoever runs the episodes (threads in this
//! process, `sim_node` workers over DDS).

use std::error::Error;

use rayon::prelude::*;
use thiserror::Error;

/// One episode to run: individual `index`'s genome, evaluated with `seed`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvaluationRequest<'a> {
    /// The individual's index in the population.
    pub index: u32,
    /// The episode's seed (see [`episode_seed`](super::episode_seed)).
    pub seed: u64,
    /// The genome shared by every robot of the team.
    pub genome: &'a [f64],
}

/// Why a generation could not be evaluated.
#[derive(Debug, Error)]
pub enum EvaluationError {
    /// One episode failed (e.g. the simulation diverged or a controller timed out).
    #[error("episode of individual {index} failed")]
    Episode {
        /// The individual whose episode failed.
        index: u32,
        /// What went wrong.
        #[source]
        source: Box<dyn Error + Send + Sync>,
    },
    /// The evaluation service itself failed (e.g. no worker left).
    #[error("evaluation backend failed")]
    Backend(#[source] Box<dyn Error + Send + Sync>),
}

/// Runs the episodes of a generation.
pub trait Evaluator {
    /// The fitness of each request, in the requests' order. Each result must depend
    /// only on its request, never on how or where the episodes were scheduled.
    fn evaluate(&self, requests: &[EvaluationRequest<'_>]) -> Result<Vec<f64>, EvaluationError>;
}

/// Evaluates a generation by running `episode` on each request in parallel on the
/// current rayon thread pool (install a pool to choose the thread count).
#[derive(Debug, Clone)]
pub struct ParallelEvaluator<F> {
    episode: F,
}

impl<F, E> ParallelEvaluator<F>
where
    F: Fn(&EvaluationRequest<'_>) -> Result<f64, E> + Sync,
    E: Error + Send + Sync + 'static,
{
    /// An evaluator that computes each fitness as `episode(request)`.
    pub fn new(episode: F) -> Self {
        Self { episode }
    }
}

impl<F, E> Evaluator for ParallelEvaluator<F>
where
    F: Fn(&EvaluationRequest<'_>) -> Result<f64, E> + Sync,
    E: Error + Send + Sync + 'static,
{
    fn evaluate(&self, requests: &[EvaluationRequest<'_>]) -> Result<Vec<f64>, EvaluationError> {
        requests
            .par_iter()
            .map(|request| {
                (self.episode)(request).map_err(|error| EvaluationError::Episode {
                    index: request.index,
                    source: Box::new(error),
                })
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Error)]
    #[error("odd seed")]
    struct OddSeed;

    #[test]
    fn results_come_back_in_request_order() {
        let genomes: Vec<Vec<f64>> = (0..50).map(|i| vec![f64::from(i)]).collect();
        let requests: Vec<EvaluationRequest> = genomes
            .iter()
            .enumerate()
            .map(|(i, g)| EvaluationRequest {
                index: i as u32,
                seed: 0,
                genome: g,
            })
            .collect();
        let evaluator =
            ParallelEvaluator::new(|r: &EvaluationRequest| Ok::<_, OddSeed>(r.genome[0] * 2.0));
        let fitness = evaluator.evaluate(&requests).unwrap();
        assert_eq!(
            fitness,
            (0..50).map(|i| f64::from(i) * 2.0).collect::<Vec<_>>()
        );
    }

    #[test]
    fn an_episode_error_names_the_individual() {
        let genome = [0.0];
        let requests = [
            EvaluationRequest {
                index: 0,
                seed: 2,
                genome: &genome,
            },
            EvaluationRequest {
                index: 1,
                seed: 3,
                genome: &genome,
            },
        ];
        let evaluator = ParallelEvaluator::new(|r: &EvaluationRequest| {
            if r.seed % 2 == 1 {
                Err(OddSeed)
            } else {
                Ok(1.0)
            }
        });
        match evaluator.evaluate(&requests) {
            Err(EvaluationError::Episode { index, .. }) => assert_eq!(index, 1),
            other => panic!("expected an episode error, got {other:?}"),
        }
    }
}
