//! Why a `bag` command failed.

use std::path::PathBuf;

use msgs::bag::BagError;
use simulation::trial::{MetadataError, TrialError};

/// Why a `bag` command could not do its work.
#[derive(Debug, thiserror::Error)]
pub enum BagToolError {
    /// The file could not be read.
    #[error("cannot read {}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// What the system said.
        source: std::io::Error,
    },
    /// The file is not an MCAP file (or not even its start is readable).
    #[error("{} is not an MCAP bag", path.display())]
    NotABag {
        /// The file.
        path: PathBuf,
        /// What the reader said.
        source: BagError,
    },
    /// The bag's bytes are damaged where they are there (a chunk's CRC or LZ4
    /// checksum, a section's CRC, a record that does not parse): nothing is taken
    /// from it. (A bag merely cut short by its writer is read up to its last
    /// complete chunk instead.)
    #[error("{} is corrupt: {problem}", path.display())]
    Corrupt {
        /// The file.
        path: PathBuf,
        /// Where and what (e.g. the chunk and its offset).
        problem: String,
    },
    /// Not one message of the bag could be read: there is nothing to compare.
    #[error("{}: no message could be read ({problem}): nothing to compare with", path.display())]
    NoMessages {
        /// The file.
        path: PathBuf,
        /// Why (where reading stopped), or that the bag holds none.
        problem: String,
    },
    /// The bag ends before its trial metadata record could be read (its writer
    /// stopped first).
    #[error("{}: no trial metadata record could be read ({problem}): nothing to re-simulate", path.display())]
    TrialMetadataCut {
        /// The file.
        path: PathBuf,
        /// Where reading stopped.
        problem: String,
    },
    /// The bag has no trial metadata (it is not a recording of one trial).
    #[error("{} holds no trial metadata record: it is not a trial recording (an evolution log?)", path.display())]
    NotATrial {
        /// The file.
        path: PathBuf,
    },
    /// The trial metadata is unusable.
    #[error("{}: unusable trial metadata", path.display())]
    Metadata {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        source: MetadataError,
    },
    /// The bag records a constructed scene, whose initial poses its metadata does not
    /// hold.
    #[error(
        "{} records the scene {scene}, whose bodies start where the scene puts them: re-run it with `foraging-episode --scene {scene} --bag …` and compare those bags",
        path.display()
    )]
    SceneBag {
        /// The file.
        path: PathBuf,
        /// The scene file it was recorded from.
        scene: String,
    },
    /// The bag's messages of a type of ours follow another definition than this
    /// version's (written by another version of the software).
    #[error(
        "{}: its {type_name} follows another definition than this version's (type hash {recorded}, this version's {ours}): it was written by {software}, which re-simulates it",
        path.display()
    )]
    OtherDefinition {
        /// The file.
        path: PathBuf,
        /// The message type.
        type_name: String,
        /// The type hash the bag records.
        recorded: String,
        /// This version's.
        ours: String,
        /// The software that wrote the bag.
        software: String,
    },
    /// The bag does not carry the genomes needed to re-run the trial.
    #[error(
        "{} does not carry its team's genomes (recorded over DDS?): pass --genome FILE (one for the whole team, or one per robot)",
        path.display()
    )]
    NoGenomes {
        /// The file.
        path: PathBuf,
    },
    /// A genome given on the command line does not fit.
    #[error("{0}")]
    Genomes(String),
    /// A message could not be decoded, or has a type this tool does not know.
    #[error("{0}")]
    Message(String),
    /// The trial could not be simulated.
    #[error("re-simulating")]
    Trial(#[from] TrialError),
    /// A bag could not be written.
    #[error("cannot write {}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        source: BagError,
    },
    /// An image could not be drawn or written.
    #[error("rendering: {0}")]
    Render(String),
    /// A message's type differs from the one its topic was created with.
    #[error("{topic}: the topic changed type")]
    TopicChangedType {
        /// The topic.
        topic: String,
    },
    /// Bad options.
    #[error("{0}")]
    Usage(String),
}
