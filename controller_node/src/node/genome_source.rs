//! Where the controller's genome comes from: a genome file, or the best genome
//! of one generation in an evolution run's log.

use std::path::{Path, PathBuf};

use controller::evolution_log::{EvolutionLogError, read_generations};
use controller::genome::{Genome, GenomeError, GenomeFile, GenomeFileError};
use controller::network::Network;

/// Why no network could be built.
#[derive(Debug, thiserror::Error)]
pub enum ControllerNodeError {
    /// The genome file is unreadable or invalid.
    #[error(transparent)]
    GenomeFile(#[from] GenomeFileError),
    /// The log could not be read.
    #[error(transparent)]
    Log(#[from] EvolutionLogError),
    /// The log has no statistics of that generation.
    #[error("evolution log {} has no generation {generation}", path.display())]
    NoSuchGeneration {
        /// The log.
        path: PathBuf,
        /// The generation asked for.
        generation: u32,
    },
    /// The logged best genome is not a valid genome.
    #[error("best genome of generation {generation}: {error}")]
    BadGenome {
        /// The generation.
        generation: u32,
        /// Why (in the message, so not also a source).
        error: GenomeError,
    },
}

/// A genome's origin.
#[derive(Debug, Clone, PartialEq)]
pub enum GenomeSource {
    /// A genome file (see [`GenomeFile`]).
    File(PathBuf),
    /// The best genome of `generation` in an evolution run's `log.mcap`.
    Log {
        /// The log.
        path: PathBuf,
        /// The generation (1 is the initial population).
        generation: u32,
    },
}

impl GenomeSource {
    /// Loads the genome and builds its network.
    pub fn network(&self) -> Result<Network, ControllerNodeError> {
        match self {
            GenomeSource::File(path) => Ok(Network::new(&GenomeFile::load(path)?.genome)),
            GenomeSource::Log { path, generation } => {
                Ok(Network::new(&best_genome_of_generation(path, *generation)?))
            }
        }
    }
}

/// The best genome of `generation` in the evolution log at `path` (read by
/// [`read_generations`]).
pub fn best_genome_of_generation(
    path: &Path,
    generation: u32,
) -> Result<Genome, ControllerNodeError> {
    let generations = read_generations(path)?;
    let stats = generation
        .checked_sub(1)
        .and_then(|index| generations.get(index as usize))
        .ok_or_else(|| ControllerNodeError::NoSuchGeneration {
            path: path.to_owned(),
            generation,
        })?;
    Genome::from_genes(&stats.best_genome)
        .map_err(|error| ControllerNodeError::BadGenome { generation, error })
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::genome::GENOME_LENGTH;
    use msgs::bag::{BagOptions, BagWriter};
    use msgs::foraging_msgs::GenerationStats;
    use msgs::topics;

    fn log_with_generations(dir: &Path) -> PathBuf {
        let path = dir.join("log.mcap");
        let mut bag = BagWriter::create(&path, BagOptions::default()).unwrap();
        for generation in 1..=3u32 {
            let stats = GenerationStats {
                generation,
                best_genome: vec![f64::from(generation); GENOME_LENGTH],
                ..GenerationStats::default()
            };
            bag.write(topics::GENERATION.name(), u64::from(generation), &stats)
                .unwrap();
        }
        bag.finish().unwrap();
        path
    }

    #[test]
    fn the_best_genome_of_the_asked_generation_is_read() {
        let dir = tempfile::tempdir().unwrap();
        let path = log_with_generations(dir.path());
        let genome = best_genome_of_generation(&path, 2).unwrap();
        assert!(genome.genes().iter().all(|&g| g == 2.0));
    }

    #[test]
    fn a_missing_generation_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = log_with_generations(dir.path());
        assert!(matches!(
            best_genome_of_generation(&path, 4),
            Err(ControllerNodeError::NoSuchGeneration { generation: 4, .. })
        ));
    }
}
