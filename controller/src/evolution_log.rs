//! The evolution log (`log.mcap` of an evolution run directory): its writer
//! ([`log_bytes`], which the EA's run directory writes with) and the one reader of
//! its generations ([`read_generations`]), shared by the controller node (`--log`)
//! and the evolution's post-evaluation, re-evaluation and `extract-genome`.
//!
//! The log holds one `foraging_msgs/msg/GenerationStats` per generation on
//! [`topics::GENERATION`], generation g at log time g seconds, and two metadata
//! records: [`EXPERIMENT_METADATA`] and [`RUN_METADATA`]. Its one reading rule: the
//! messages on that topic are generations 1, 2, 3, … in order, or the log is an error
//! naming the file; messages on other topics are not generations and are skipped.
//! (The file is replaced atomically, so it is never torn; an unreadable bag is an
//! error too.)

use std::collections::BTreeMap;
use std::io::Cursor;
use std::path::{Path, PathBuf};

use msgs::bag::{BagError, BagOptions, BagReader, BagWriter};
use msgs::foraging_msgs::GenerationStats;
use msgs::topics::{self, GENERATION};
use thiserror::Error;

use crate::Behaviour;

/// The MCAP metadata record holding the resolved experiment, under key `config`.
pub const EXPERIMENT_METADATA: &str = "experiment";
/// The MCAP metadata record naming the run: keys `behaviour`, `team_size`, `run`.
pub const RUN_METADATA: &str = "run";

/// Nanoseconds of log time per generation: generation g is logged at g seconds, a
/// value of the run itself, never of the wall clock.
const NANOS_PER_GENERATION: u64 = 1_000_000_000;

/// The run a log is of, as its metadata records say.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LoggedRun<'a> {
    /// The behaviour evolved.
    pub behaviour: Behaviour,
    /// S*, the robots of the evolved team.
    pub team_size: u32,
    /// The run's number.
    pub run: u32,
    /// The resolved experiment, as TOML.
    pub config: &'a str,
}

/// The bytes of the evolution log of `run` whose generations are `generations`
/// (each one's message, 1, 2, 3, … in order). A pure function of its arguments.
///
/// # Errors
/// The bag layer's error.
pub fn log_bytes(
    run: &LoggedRun<'_>,
    generations: impl IntoIterator<Item = GenerationStats>,
) -> Result<Vec<u8>, BagError> {
    let mut bag = BagWriter::new(Cursor::new(Vec::new()), BagOptions::default())?;
    bag.declare(GENERATION.name(), &GENERATION)?;
    bag.add_metadata(
        EXPERIMENT_METADATA,
        BTreeMap::from([("config".to_owned(), run.config.to_owned())]),
    )?;
    bag.add_metadata(
        RUN_METADATA,
        BTreeMap::from([
            ("behaviour".to_owned(), run.behaviour.name().to_owned()),
            ("team_size".to_owned(), run.team_size.to_string()),
            ("run".to_owned(), run.run.to_string()),
        ]),
    )?;
    for message in generations {
        bag.write(
            GENERATION.name(),
            u64::from(message.generation) * NANOS_PER_GENERATION,
            &message,
        )?;
    }
    Ok(bag.finish()?.into_inner())
}

/// Why an evolution log could not be read. Every variant names the file.
#[derive(Debug, Error)]
pub enum EvolutionLogError {
    /// The MCAP bag could not be read.
    #[error("evolution log {}", path.display())]
    Bag {
        /// The log.
        path: PathBuf,
        /// What the bag layer said.
        #[source]
        source: BagError,
    },
    /// The log's generations are not 1, 2, 3, … in order.
    #[error("evolution log {}: message {position} is generation {found}, expected {expected}", path.display())]
    Sequence {
        /// The log.
        path: PathBuf,
        /// Position of the message on the topic, 0-based.
        position: usize,
        /// The generation it holds.
        found: u32,
        /// The generation it should hold.
        expected: u32,
    },
}

/// Every generation of the evolution log at `path`, checked to be 1, 2, 3, ….
pub fn read_generations(path: &Path) -> Result<Vec<GenerationStats>, EvolutionLogError> {
    let bag_error = |source| EvolutionLogError::Bag {
        path: path.to_owned(),
        source,
    };
    let messages = BagReader::open(path)
        .map_err(bag_error)?
        .read_topic::<GenerationStats>(topics::GENERATION.name())
        .map_err(bag_error)?;
    messages
        .into_iter()
        .enumerate()
        .map(|(position, (_, message))| {
            let expected = position as u32 + 1;
            if message.generation == expected {
                Ok(message)
            } else {
                Err(EvolutionLogError::Sequence {
                    path: path.to_owned(),
                    position,
                    found: message.generation,
                    expected,
                })
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use msgs::bag::{BagOptions, BagWriter};

    fn log_of(dir: &Path, topics_and_generations: &[(&str, u32)]) -> PathBuf {
        let path = dir.join("log.mcap");
        let mut bag = BagWriter::create(&path, BagOptions::default()).unwrap();
        for (time, &(topic, generation)) in (1u64..).zip(topics_and_generations) {
            let stats = GenerationStats {
                generation,
                ..GenerationStats::default()
            };
            bag.write(topic, time, &stats).unwrap();
        }
        bag.finish().unwrap();
        path
    }

    #[test]
    fn generations_on_their_topic_are_read_in_order() {
        let dir = tempfile::tempdir().unwrap();
        let path = log_of(
            dir.path(),
            &[
                (topics::GENERATION.name(), 1),
                ("/elsewhere", 7),
                (topics::GENERATION.name(), 2),
            ],
        );
        let read = read_generations(&path).unwrap();
        assert_eq!(
            read.iter().map(|m| m.generation).collect::<Vec<_>>(),
            [1, 2]
        );
    }

    #[test]
    fn a_gap_or_a_repeat_is_an_error_naming_the_log() {
        let dir = tempfile::tempdir().unwrap();
        for generations in [[1, 3], [1, 1]] {
            let path = log_of(
                dir.path(),
                &[
                    (topics::GENERATION.name(), generations[0]),
                    (topics::GENERATION.name(), generations[1]),
                ],
            );
            let error = read_generations(&path).unwrap_err();
            assert!(
                matches!(error, EvolutionLogError::Sequence { position: 1, .. }),
                "{error}"
            );
            assert!(error.to_string().contains("log.mcap"), "{error}");
        }
    }

    #[test]
    fn what_log_bytes_writes_is_read_back_with_its_run_and_config() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("log.mcap");
        let run = LoggedRun {
            behaviour: Behaviour::Dropper,
            team_size: 3,
            run: 1,
            config: "seed = 1\n",
        };
        let generations = (1..=3).map(|generation| GenerationStats {
            generation,
            best: f64::from(generation),
            ..GenerationStats::default()
        });
        std::fs::write(&path, log_bytes(&run, generations).unwrap()).unwrap();
        let read = read_generations(&path).unwrap();
        assert_eq!(
            read.iter()
                .map(|m| (m.generation, m.best))
                .collect::<Vec<_>>(),
            [(1, 1.0), (2, 2.0), (3, 3.0)]
        );
        let reader = BagReader::open(&path).unwrap();
        let metadata = reader.metadata().unwrap();
        let record = |name: &str| {
            metadata
                .iter()
                .find(|m| m.name == name)
                .unwrap_or_else(|| panic!("no {name} record"))
                .entries
                .clone()
        };
        assert_eq!(record(EXPERIMENT_METADATA)["config"], "seed = 1\n");
        let named = record(RUN_METADATA);
        assert_eq!(
            (
                &named["behaviour"][..],
                &named["team_size"][..],
                &named["run"][..]
            ),
            ("dropper", "3", "1")
        );
    }

    #[test]
    fn a_torn_or_missing_log_is_an_error_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let path = log_of(
            dir.path(),
            &[
                (topics::GENERATION.name(), 1),
                (topics::GENERATION.name(), 2),
            ],
        );
        let bytes = std::fs::read(&path).unwrap();
        std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
        let error = read_generations(&path).unwrap_err();
        assert!(matches!(error, EvolutionLogError::Bag { .. }), "{error}");
        let missing = read_generations(&dir.path().join("none.mcap")).unwrap_err();
        assert!(missing.to_string().contains("none.mcap"), "{missing}");
    }
}
