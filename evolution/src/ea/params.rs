//! The EA's parameters (MODEL.md §8), with the paper's values as defaults.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Individuals per generation (MODEL.md §8).
pub const POPULATION: u32 = 96;
/// Aspirants per tournament, drawn with replacement (MODEL.md §8; DEAP's `selTournament`).
pub const TOURNAMENT_SIZE: u32 = 5;
/// Probability that a pair of offspring is crossed over (MODEL.md §8; DEAP's `cxpb`).
pub const CROSSOVER_PROBABILITY: f64 = 0.4;
/// Probability that one gene is mutated (MODEL.md §8; DEAP's `mutGaussian` `indpb`).
pub const MUTATION_PROBABILITY: f64 = 0.2;
/// Probability that an offspring is mutated at all (DEAP's `varAnd` `mutpb`): 1, every
/// offspring, is this implementation's reading (MODEL.md §8); the paper gives only the
/// per-gene 20 %.
pub const INDIVIDUAL_MUTATION_PROBABILITY: f64 = 1.0;
/// Standard deviation of the Gaussian added to a mutated gene (MODEL.md §8).
pub const MUTATION_SIGMA: f64 = 0.2;
/// Lower bound of the uniform initial gene distribution (MODEL.md §8).
pub const INIT_LOW: f64 = -1.0;
/// Upper bound of the uniform initial gene distribution (MODEL.md §8).
pub const INIT_HIGH: f64 = 1.0;
/// Genes per genome: the 60-8-2 network's weights and biases, 60·8 + 8 + 8·2 + 2 (MODEL.md §6).
pub const GENOME_LENGTH: u32 = controller::genome::GENOME_LENGTH as u32;

/// Operators' parameters of the evolutionary algorithm (DEAP's `eaSimple`, MODEL.md §8).
///
/// Deserialises from a table in which every field is optional (missing fields take
/// the paper's value) and no unknown field is accepted.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EaParams {
    /// Individuals per generation.
    pub population: u32,
    /// Aspirants per tournament (drawn with replacement).
    pub tournament_size: u32,
    /// Probability that a pair of offspring is crossed over at one point.
    pub crossover_probability: f64,
    /// Probability, per gene, of a Gaussian mutation.
    pub mutation_probability: f64,
    /// Probability that an offspring is mutated at all (DEAP's `mutpb`); each gene of
    /// a mutated one then with `mutation_probability`. Written out only when not the
    /// default 1, so the configs and checkpoints of earlier runs keep their bytes.
    #[serde(skip_serializing_if = "is_every_individual")]
    pub individual_mutation_probability: f64,
    /// Standard deviation of the Gaussian mutation.
    pub mutation_sigma: f64,
    /// Lower bound of the initial genes (inclusive).
    pub init_low: f64,
    /// Upper bound of the initial genes (exclusive).
    pub init_high: f64,
    /// Genes per genome.
    pub genome_length: u32,
}

fn is_every_individual(probability: &f64) -> bool {
    *probability == INDIVIDUAL_MUTATION_PROBABILITY
}

impl Default for EaParams {
    fn default() -> Self {
        Self {
            population: POPULATION,
            tournament_size: TOURNAMENT_SIZE,
            crossover_probability: CROSSOVER_PROBABILITY,
            mutation_probability: MUTATION_PROBABILITY,
            individual_mutation_probability: INDIVIDUAL_MUTATION_PROBABILITY,
            mutation_sigma: MUTATION_SIGMA,
            init_low: INIT_LOW,
            init_high: INIT_HIGH,
            genome_length: GENOME_LENGTH,
        }
    }
}

/// A parameter outside the range in which the algorithm is defined.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("{field}: {reason}")]
pub struct InvalidParameter {
    /// The offending field of [`EaParams`].
    pub field: &'static str,
    /// What the field must satisfy.
    pub reason: &'static str,
}

impl EaParams {
    /// Checks that every parameter lies where the operators are defined.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        let fail = |field, reason| Err(InvalidParameter { field, reason });
        let probability = |p: f64| (0.0..=1.0).contains(&p);
        if self.population < 1 {
            return fail("population", "must be at least 1");
        }
        if self.tournament_size < 1 {
            return fail("tournament_size", "must be at least 1");
        }
        if !probability(self.crossover_probability) {
            return fail("crossover_probability", "must lie in [0, 1]");
        }
        if !probability(self.mutation_probability) {
            return fail("mutation_probability", "must lie in [0, 1]");
        }
        if !probability(self.individual_mutation_probability) {
            return fail("individual_mutation_probability", "must lie in [0, 1]");
        }
        if !(self.mutation_sigma.is_finite() && self.mutation_sigma >= 0.0) {
            return fail("mutation_sigma", "must be finite and non-negative");
        }
        if !self.init_low.is_finite() {
            return fail("init_low", "must be finite");
        }
        if !(self.init_high.is_finite() && self.init_high > self.init_low) {
            return fail("init_high", "must be finite and greater than init_low");
        }
        if self.genome_length < 2 {
            return fail(
                "genome_length",
                "must be at least 2 (one-point crossover cuts inside the genome)",
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers_values() {
        let p = EaParams::default();
        assert_eq!(p.population, 96);
        assert_eq!(p.tournament_size, 5);
        assert_eq!(p.crossover_probability, 0.4);
        assert_eq!(p.mutation_probability, 0.2);
        assert_eq!(p.individual_mutation_probability, 1.0);
        assert_eq!(p.mutation_sigma, 0.2);
        assert_eq!((p.init_low, p.init_high), (-1.0, 1.0));
        // 60 inputs × 8 hidden + 8 hidden biases + 8 × 2 outputs + 2 output biases.
        assert_eq!(p.genome_length, 60 * 8 + 8 + 8 * 2 + 2);
        assert_eq!(p.validate(), Ok(()));
    }

    #[test]
    fn each_invalid_parameter_is_named() {
        type Spoil = fn(&mut EaParams);
        let cases: [(&str, Spoil); 10] = [
            ("population", |p| p.population = 0),
            ("tournament_size", |p| p.tournament_size = 0),
            ("crossover_probability", |p| p.crossover_probability = 1.5),
            ("mutation_probability", |p| p.mutation_probability = -0.1),
            ("individual_mutation_probability", |p| {
                p.individual_mutation_probability = 1.01
            }),
            ("individual_mutation_probability", |p| {
                p.individual_mutation_probability = f64::NAN
            }),
            ("mutation_sigma", |p| p.mutation_sigma = f64::NAN),
            ("init_low", |p| p.init_low = f64::NEG_INFINITY),
            ("init_high", |p| p.init_high = p.init_low),
            ("genome_length", |p| p.genome_length = 1),
        ];
        for (field, spoil) in cases {
            let mut p = EaParams::default();
            spoil(&mut p);
            assert_eq!(p.validate().unwrap_err().field, field);
        }
    }
}
