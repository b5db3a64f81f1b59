//! One generation as read back from a log.

use msgs::foraging_msgs::GenerationStats;

/// One generation of a run as the log holds it (MODEL.md §8).
#[derive(Debug, Clone, PartialEq)]
pub struct GenerationRecord {
    /// The generation, 1-based.
    pub generation: u32,
    /// Highest fitness.
    pub best: f64,
    /// Mean fitness.
    pub mean: f64,
    /// Median fitness.
    pub median: f64,
    /// Population standard deviation of the fitness.
    pub std: f64,
    /// Every individual's fitness, by index.
    pub fitness: Vec<f64>,
    /// The generation's best genome (ties: lowest index).
    pub best_genome: Vec<f64>,
}

impl From<GenerationStats> for GenerationRecord {
    fn from(message: GenerationStats) -> Self {
        Self {
            generation: message.generation,
            best: message.best,
            mean: message.mean,
            median: message.median,
            std: message.std,
            fitness: message.fitness,
            best_genome: message.best_genome,
        }
    }
}
