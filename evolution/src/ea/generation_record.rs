//! What is logged of every generation (MODEL.md §8): the one domain type, which
//! the run log writes as (and reads back from) its wire form
//! `foraging_msgs/msg/GenerationStats`.

use serde::{Deserialize, Serialize};

use crate::statistics;

/// One evaluated generation: its fitness statistics and its best genome.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GenerationRecord {
    /// The generation, 1-based (generation 1 is the initial population).
    pub generation: u32,
    /// Highest fitness.
    pub best: f64,
    /// Arithmetic mean, summed in index order.
    pub mean: f64,
    /// Median (mean of the two middle values for an even count, as numpy's).
    pub median: f64,
    /// Population standard deviation (ddof = 0, numpy's `std` default).
    pub std: f64,
    /// Index of the best genome: the fittest, ties going to the lowest index.
    pub best_index: u32,
    /// Every individual's fitness, by index.
    pub fitness: Vec<f64>,
    /// The best genome of the generation, the individual at `best_index`.
    pub best_genome: Vec<f64>,
}

impl GenerationRecord {
    /// The statistics of `generation` from its individuals' fitness (non-empty,
    /// finite) and its population, by index.
    pub(crate) fn new(generation: u32, fitness: Vec<f64>, population: &[Vec<f64>]) -> Self {
        debug_assert!(!fitness.is_empty() && fitness.len() == population.len());
        let n = fitness.len() as f64;
        let best_index = best_index(&fitness);
        let mean = fitness.iter().sum::<f64>() / n;
        let variance = fitness.iter().map(|f| (f - mean) * (f - mean)).sum::<f64>() / n;
        let median = statistics::median(&fitness).unwrap_or(f64::NAN);
        Self {
            generation,
            best: fitness[best_index],
            mean,
            median,
            std: variance.sqrt(),
            best_index: best_index as u32,
            best_genome: population[best_index].clone(),
            fitness,
        }
    }
}

/// Index of the best of `fitness`: the fittest, ties going to the lowest index
/// (0 for none).
pub fn best_index(fitness: &[f64]) -> usize {
    fitness
        .iter()
        .enumerate()
        .fold(0, |best, (i, &f)| if f > fitness[best] { i } else { best })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn population(n: usize) -> Vec<Vec<f64>> {
        (0..n).map(|i| vec![i as f64]).collect()
    }

    #[test]
    fn statistics_of_a_hand_worked_even_case() {
        // fitness 2, 4, 4, 4, 5, 5, 7, 9 (shuffled): mean 40/8 = 5; squared deviations
        // 9+1+1+1+0+0+4+16 = 32, /8 = 4, std 2; median (4 + 5)/2 = 4.5; best 9 at index 3.
        let fitness = vec![4.0, 2.0, 5.0, 9.0, 4.0, 7.0, 5.0, 4.0];
        let stats = GenerationRecord::new(12, fitness.clone(), &population(8));
        assert_eq!(stats.generation, 12);
        assert_eq!((stats.best, stats.best_index), (9.0, 3));
        assert_eq!((stats.mean, stats.median, stats.std), (5.0, 4.5, 2.0));
        assert_eq!(stats.fitness, fitness);
        assert_eq!(stats.best_genome, vec![3.0]);
    }

    #[test]
    fn odd_count_median_is_the_middle_value() {
        // sorted 1, 3, 8: median 3; mean 4; deviations 9+1+16 = 26, std √(26/3).
        let stats = GenerationRecord::new(1, vec![8.0, 1.0, 3.0], &population(3));
        assert_eq!(stats.median, 3.0);
        assert_eq!(stats.mean, 4.0);
        assert_eq!(stats.std, (26.0f64 / 3.0).sqrt());
    }

    #[test]
    fn best_ties_go_to_the_lowest_index() {
        let stats = GenerationRecord::new(1, vec![1.0, 6.0, 2.0, 6.0], &population(4));
        assert_eq!(
            (stats.best_index, stats.best_genome.clone()),
            (1, vec![1.0])
        );
    }
}
