//! Genomes: the 506 genes of one behaviour's controller (MODEL.md §6), the behaviour
//! they were evolved for, and the genome file that stores them with what they are.

mod behaviour;
mod file;
mod genes;
pub mod layout;
pub mod team_dir;

pub use behaviour::{Behaviour, ParseBehaviourError};
pub use file::{GenomeFile, GenomeFileError, MAX_TEAM_SIZE};
pub use genes::{Genome, GenomeError};
pub use layout::GENOME_LENGTH;
