//! One evolutionary run as a state machine: evaluate the current generation,
//! log it, breed the next (DEAP's `eaSimple`, MODEL.md §8).

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::evaluate::{EvaluationError, EvaluationRequest, Evaluator};
use super::generation_record::GenerationRecord;
use super::operators::breed;
use super::params::{EaParams, InvalidParameter};
use super::random::Stream;
use super::seed::RunIdentity;

/// Why the run could not go on.
#[derive(Debug, Error)]
pub enum EvolutionError {
    /// The EA's parameters are out of range.
    #[error("invalid EA parameter")]
    Parameter(#[from] InvalidParameter),
    /// The evaluator failed.
    #[error("evaluation of generation {generation} failed")]
    Evaluation {
        /// The generation being evaluated.
        generation: u32,
        /// The evaluator's error.
        #[source]
        source: EvaluationError,
    },
    /// The evaluator returned a different number of fitness values than requested.
    #[error("expected {expected} fitness values, got {got}")]
    FitnessCount {
        /// The population size.
        expected: usize,
        /// What came back.
        got: usize,
    },
    /// A fitness value was NaN or infinite.
    #[error("fitness of individual {index} is not finite: {value}")]
    NonFiniteFitness {
        /// The individual.
        index: usize,
        /// Its fitness.
        value: f64,
    },
    /// A checkpoint whose population does not fit its parameters.
    #[error(
        "checkpoint population has {individuals} individuals of lengths {lengths:?}, parameters want {population} of {genome_length}"
    )]
    CheckpointShape {
        /// Individuals in the checkpoint.
        individuals: usize,
        /// The distinct genome lengths found in the checkpoint.
        lengths: Vec<usize>,
        /// The parameters' population size.
        population: u32,
        /// The parameters' genome length.
        genome_length: u32,
    },
    /// A checkpoint's generation is 0 (generations count from 1).
    #[error("checkpoint generation must be at least 1")]
    CheckpointGeneration,
}

/// Everything a run needs to continue, bit for bit, where it stopped: nothing else
/// is random state, as each generation's breeding stream is derived from the
/// identity and the generation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    /// The EA's parameters.
    pub params: EaParams,
    /// Whose run this is.
    pub identity: RunIdentity,
    /// The generation the population belongs to, not yet evaluated (1-based).
    pub generation: u32,
    /// The population of that generation.
    pub population: Vec<Vec<f64>>,
}

/// An evolutionary run: the current, not yet evaluated, generation.
#[derive(Debug, Clone, PartialEq)]
pub struct Evolution {
    params: EaParams,
    identity: RunIdentity,
    generation: u32,
    population: Vec<Vec<f64>>,
}

impl Evolution {
    /// Generation 1: `params.population` genomes with genes uniform in
    /// [`init_low`, `init_high`), drawn from the identity's initial-population stream.
    pub fn new(params: EaParams, identity: RunIdentity) -> Result<Self, EvolutionError> {
        params.validate()?;
        let mut stream = Stream::new(identity.initial_population_seed());
        let population = (0..params.population)
            .map(|_| {
                (0..params.genome_length)
                    .map(|_| stream.uniform(params.init_low, params.init_high))
                    .collect()
            })
            .collect();
        Ok(Self {
            params,
            identity,
            generation: 1,
            population,
        })
    }

    /// The EA's parameters.
    pub fn params(&self) -> &EaParams {
        &self.params
    }

    /// Whose run this is.
    pub fn identity(&self) -> &RunIdentity {
        &self.identity
    }

    /// The current generation (1-based), the one the next [`step`](Self::step) evaluates.
    pub fn generation(&self) -> u32 {
        self.generation
    }

    /// The current generation's genomes, by index.
    pub fn population(&self) -> &[Vec<f64>] {
        &self.population
    }

    /// The current generation's episodes, one per individual, each with its seed.
    pub fn requests(&self) -> Vec<EvaluationRequest<'_>> {
        self.population
            .iter()
            .enumerate()
            .map(|(index, genome)| {
                let index = index as u32;
                EvaluationRequest {
                    index,
                    seed: self.identity.episode_seed(self.generation, index),
                    genome,
                }
            })
            .collect()
    }

    /// Evaluates the current generation with `evaluator`, then [`advance`](Self::advance)s.
    /// On error the run is unchanged.
    pub fn step(
        &mut self,
        evaluator: &(impl Evaluator + ?Sized),
    ) -> Result<GenerationRecord, EvolutionError> {
        let fitness =
            evaluator
                .evaluate(&self.requests())
                .map_err(|source| EvolutionError::Evaluation {
                    generation: self.generation,
                    source,
                })?;
        self.advance(fitness)
    }

    /// Records the current generation's fitness (by index, as [`requests`](Self::requests)
    /// ordered them), then breeds the next generation, which becomes current. Returns
    /// the evaluated generation's statistics. On error the run is unchanged.
    pub fn advance(&mut self, fitness: Vec<f64>) -> Result<GenerationRecord, EvolutionError> {
        if fitness.len() != self.population.len() {
            return Err(EvolutionError::FitnessCount {
                expected: self.population.len(),
                got: fitness.len(),
            });
        }
        if let Some((index, &value)) = fitness.iter().enumerate().find(|(_, f)| !f.is_finite()) {
            return Err(EvolutionError::NonFiniteFitness { index, value });
        }
        let mut stream = Stream::new(self.identity.variation_seed(self.generation));
        let offspring = breed(&self.population, &fitness, &self.params, &mut stream);
        let stats = GenerationRecord::new(self.generation, fitness, &self.population);
        self.population = offspring;
        self.generation += 1;
        Ok(stats)
    }

    /// The run's state, to be saved and later [`restore`](Self::restore)d.
    pub fn checkpoint(&self) -> Checkpoint {
        Checkpoint {
            params: self.params,
            identity: self.identity,
            generation: self.generation,
            population: self.population.clone(),
        }
    }

    /// The run a [`checkpoint`](Self::checkpoint) was taken of, checked for consistency.
    pub fn restore(checkpoint: Checkpoint) -> Result<Self, EvolutionError> {
        let Checkpoint {
            params,
            identity,
            generation,
            population,
        } = checkpoint;
        params.validate()?;
        if generation == 0 {
            return Err(EvolutionError::CheckpointGeneration);
        }
        let length = params.genome_length as usize;
        if population.len() != params.population as usize
            || population.iter().any(|g| g.len() != length)
        {
            let mut lengths: Vec<usize> = population.iter().map(Vec::len).collect();
            lengths.sort_unstable();
            lengths.dedup();
            return Err(EvolutionError::CheckpointShape {
                individuals: population.len(),
                lengths,
                population: params.population,
                genome_length: params.genome_length,
            });
        }
        Ok(Self {
            params,
            identity,
            generation,
            population,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::super::evaluate::ParallelEvaluator;
    use super::*;
    use crate::ea::RunKey;
    use controller::Behaviour;
    use std::convert::Infallible;

    fn identity() -> RunIdentity {
        RunIdentity {
            experiment_seed: 2026,
            key: RunKey {
                behaviour: Behaviour::Collector,
                team_size: 2,
                run: 3,
            },
        }
    }

    /// Synthetic fitness: the number of genes above 0.5.
    fn genes_above_half(request: &EvaluationRequest) -> Result<f64, Infallible> {
        Ok(request.genome.iter().filter(|&&g| g > 0.5).count() as f64)
    }

    /// Synthetic fitness: −Σ(g − 0.3)², maximal (0) at every gene 0.3.
    fn near_point_three(request: &EvaluationRequest) -> Result<f64, Infallible> {
        Ok(-request
            .genome
            .iter()
            .map(|g| (g - 0.3) * (g - 0.3))
            .sum::<f64>())
    }

    /// A run's log as bytes: every generation's statistics and the final checkpoint.
    fn log(evolution: &mut Evolution, generations: u32, threads: usize) -> Vec<u8> {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let evaluator = ParallelEvaluator::new(genes_above_half);
        let mut bytes = Vec::new();
        for _ in 0..generations {
            let stats = pool.install(|| evolution.step(&evaluator)).unwrap();
            bytes.extend(serde_json::to_vec(&stats).unwrap());
        }
        bytes.extend(serde_json::to_vec(&evolution.checkpoint()).unwrap());
        bytes
    }

    #[test]
    fn initial_population_is_uniform_in_the_init_range() {
        // 96 × 506 genes uniform on [−1, 1): mean 0 with sd √(1/3)/√48576 ≈ 2.6e-3.
        let evolution = Evolution::new(EaParams::default(), identity()).unwrap();
        assert_eq!(evolution.generation(), 1);
        let genes: Vec<f64> = evolution.population().iter().flatten().copied().collect();
        assert_eq!(genes.len(), 96 * 506);
        assert!(genes.iter().all(|g| (-1.0..1.0).contains(g)));
        let mean = genes.iter().sum::<f64>() / genes.len() as f64;
        assert!(mean.abs() < 0.013, "{mean}");
    }

    #[test]
    fn requests_carry_each_individuals_episode_seed() {
        let evolution = Evolution::new(EaParams::default(), identity()).unwrap();
        let requests = evolution.requests();
        assert_eq!(requests.len(), 96);
        for (i, r) in requests.iter().enumerate() {
            assert_eq!(r.index, i as u32);
            assert_eq!(r.seed, identity().episode_seed(1, i as u32));
            assert_eq!(r.genome, evolution.population()[i].as_slice());
        }
    }

    #[test]
    fn one_and_two_threads_give_byte_identical_logs() {
        let mut one = Evolution::new(EaParams::default(), identity()).unwrap();
        let mut two = one.clone();
        assert_eq!(log(&mut one, 8, 1), log(&mut two, 8, 2));
    }

    #[test]
    fn resumed_run_equals_uninterrupted_run() {
        let mut uninterrupted = Evolution::new(EaParams::default(), identity()).unwrap();
        let full = log(&mut uninterrupted, 10, 2);

        let mut first_half = Evolution::new(EaParams::default(), identity()).unwrap();
        let mut resumed_log = log(&mut first_half, 5, 2);
        // `log` appended the checkpoint after generation 5; drop it, keep the stats.
        let checkpoint_json = serde_json::to_vec(&first_half.checkpoint()).unwrap();
        resumed_log.truncate(resumed_log.len() - checkpoint_json.len());
        let restored: Checkpoint = serde_json::from_slice(&checkpoint_json).unwrap();
        let mut resumed = Evolution::restore(restored).unwrap();
        assert_eq!(resumed, first_half);
        resumed_log.extend(log(&mut resumed, 5, 1));
        assert_eq!(resumed_log, full);
    }

    #[test]
    fn best_fitness_rises_on_a_smooth_landscape() {
        let mut evolution = Evolution::new(EaParams::default(), identity()).unwrap();
        let evaluator = ParallelEvaluator::new(near_point_three);
        let best: Vec<f64> = (0..30)
            .map(|_| evolution.step(&evaluator).unwrap().best)
            .collect();
        // Initially Σ(g − 0.3)² over 506 genes uniform on [−1, 1) is ≈ 506 × 0.4233 ≈ 214
        // (E[(g − 0.3)²] = 1/3 + 0.09); selection must improve it clearly in 30 generations.
        assert!(best[0] < -150.0, "{}", best[0]);
        assert!(best[29] > best[0] + 20.0, "{} → {}", best[0], best[29]);
        let early = best[..5].iter().sum::<f64>() / 5.0;
        let late = best[25..].iter().sum::<f64>() / 5.0;
        assert!(late > early, "{early} → {late}");
    }

    #[test]
    fn stats_describe_the_evaluated_generation() {
        let mut evolution = Evolution::new(EaParams::default(), identity()).unwrap();
        let parents = evolution.population().to_vec();
        let stats = evolution
            .step(&ParallelEvaluator::new(genes_above_half))
            .unwrap();
        assert_eq!(stats.generation, 1);
        assert_eq!(evolution.generation(), 2);
        assert_eq!(stats.best_genome, parents[stats.best_index as usize]);
        let expected: Vec<f64> = parents
            .iter()
            .map(|g| g.iter().filter(|&&x| x > 0.5).count() as f64)
            .collect();
        assert_eq!(stats.fitness, expected);
        assert_ne!(evolution.population(), parents.as_slice());
    }

    #[test]
    fn bad_fitness_leaves_the_run_unchanged() {
        let mut evolution = Evolution::new(EaParams::default(), identity()).unwrap();
        let before = evolution.clone();
        let mut fitness = vec![1.0; 96];
        fitness[7] = f64::NAN;
        assert!(matches!(
            evolution.advance(fitness),
            Err(EvolutionError::NonFiniteFitness { index: 7, .. })
        ));
        assert!(matches!(
            evolution.advance(vec![1.0; 95]),
            Err(EvolutionError::FitnessCount {
                expected: 96,
                got: 95
            })
        ));
        assert_eq!(evolution, before);
    }

    #[test]
    fn restore_rejects_a_checkpoint_of_the_wrong_shape() {
        let mut checkpoint = Evolution::new(EaParams::default(), identity())
            .unwrap()
            .checkpoint();
        checkpoint.population[3].pop();
        assert!(matches!(
            Evolution::restore(checkpoint.clone()),
            Err(EvolutionError::CheckpointShape { .. })
        ));
        checkpoint.population.pop();
        checkpoint.population.truncate(10);
        assert!(matches!(
            Evolution::restore(checkpoint),
            Err(EvolutionError::CheckpointShape {
                individuals: 10,
                ..
            })
        ));
    }

    #[test]
    fn invalid_parameters_are_refused() {
        let params = EaParams {
            population: 0,
            ..EaParams::default()
        };
        match Evolution::new(params, identity()) {
            Err(EvolutionError::Parameter(p)) => assert_eq!(p.field, "population"),
            other => panic!("expected a parameter error, got {other:?}"),
        }
    }
}
