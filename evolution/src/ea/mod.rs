//! The evolutionary algorithm of MODEL.md §8: DEAP's `eaSimple` with tournament
//! selection, one-point crossover and Gaussian mutation, no elitism.
//!
//! Every random draw comes from a stream derived from the run's identity and the
//! generation, and every episode's seed from the episode's identity, so a run's log
//! depends on nothing but its configuration: not on threads, workers or resumption.

mod evaluate;
mod evolution;
mod generation_record;
mod operators;
mod params;
mod random;
mod run_key;
mod seed;

pub use evaluate::{EvaluationError, EvaluationRequest, Evaluator, ParallelEvaluator};
pub use evolution::{Checkpoint, Evolution, EvolutionError};
pub use generation_record::{GenerationRecord, best_index};
pub use params::{
    CROSSOVER_PROBABILITY, EaParams, GENOME_LENGTH, INIT_HIGH, INIT_LOW, InvalidParameter,
    MUTATION_PROBABILITY, MUTATION_SIGMA, POPULATION, TOURNAMENT_SIZE,
};
pub use run_key::RunKey;
pub use seed::{RunIdentity, episode_seed, splitmix64, trial_seed};
