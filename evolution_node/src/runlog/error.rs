//! Why a run directory's recordings could not be written or read.

use std::path::PathBuf;

use thiserror::Error;

/// A failure to write or read the recordings of a run directory. Every variant
/// names the file or the generation at fault.
#[derive(Debug, Error)]
pub enum RunLogError {
    /// A file could not be written.
    #[error("cannot write {}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// The MCAP log could not be written.
    #[error("MCAP log {}", path.display())]
    Bag {
        /// The log.
        path: PathBuf,
        /// What the bag layer said.
        #[source]
        source: msgs::bag::BagError,
    },
    /// The MCAP log could not be read, or its generations are not 1, 2, 3, ….
    #[error(transparent)]
    Read(#[from] controller_node::evolution_log::EvolutionLogError),
    /// The log does not reach the generation asked for.
    #[error("{}: no generation {generation} (the log holds generations 1 to {last})", path.display())]
    NoSuchGeneration {
        /// The log.
        path: PathBuf,
        /// The generation asked for.
        generation: u32,
        /// The last generation it holds (0: none).
        last: u32,
    },
    /// A message names a behaviour that does not exist.
    #[error("{}: generation {generation}", path.display())]
    Behaviour {
        /// The log.
        path: PathBuf,
        /// The generation whose message is wrong.
        generation: u32,
        /// The parse error.
        #[source]
        source: controller_node::ParseBehaviourError,
    },
    /// A best genome is not a controller's genome.
    #[error("{}: best genome of generation {generation}", path.display())]
    Genome {
        /// The log.
        path: PathBuf,
        /// The generation whose genome is wrong.
        generation: u32,
        /// What is wrong with the genes.
        #[source]
        source: controller_node::GenomeError,
    },
}
