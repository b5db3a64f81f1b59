//! Where the evolved genomes come from: the archive of evolutionary runs.

use std::error::Error;
use std::path::PathBuf;

use controller::Genome;

pub use evolution::ea::RunKey;
use thiserror::Error;

/// The best genome of one generation of one run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct GenomeRef {
    /// The run.
    pub run: RunKey,
    /// The generation, 1-based.
    pub generation: u32,
}

/// Why a run's data could not be had.
#[derive(Debug, Error)]
pub enum ArchiveError {
    /// The run was never evolved (or its directory is gone).
    #[error("{run} is missing: no run directory {}", dir.display())]
    MissingRun {
        /// The run.
        run: RunKey,
        /// Where it should be.
        dir: PathBuf,
    },
    /// The run stopped before the generation needed.
    #[error("{run} has {logged} generations logged, but generation {generation} is needed")]
    MissingGeneration {
        /// The run.
        run: RunKey,
        /// The generation needed.
        generation: u32,
        /// Generations the run has logged.
        logged: u32,
    },
    /// The run's files exist but could not be read.
    #[error("cannot read {run}")]
    Unreadable {
        /// The run.
        run: RunKey,
        /// What went wrong.
        #[source]
        source: Box<dyn Error + Send + Sync>,
    },
}

/// The evolutionary runs of an experiment, as post-evaluation and the report read them.
pub trait RunArchive {
    /// The best genome of generation `genome.generation` of run `genome.run`.
    fn best_genome(&self, genome: &GenomeRef) -> Result<Genome, ArchiveError>;

    /// The best fitness of every generation of `run` logged so far: element i is
    /// generation i + 1's.
    fn best_fitness(&self, run: &RunKey) -> Result<Vec<f64>, ArchiveError>;

    /// The run's re-evaluation of its best genomes on fresh seeds
    /// ([`runs::reevaluation`]), if it was re-evaluated.
    fn reevaluation(
        &self,
        _run: &RunKey,
    ) -> Result<Option<Vec<runs::reevaluation::ReevaluatedGeneration>>, ArchiveError> {
        Ok(None)
    }
}
