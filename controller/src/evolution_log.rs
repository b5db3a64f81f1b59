//! The evolution log (`log.mcap` of an evolution run directory, written by
//! `evolution_node`): the one reader of its generations, shared by the controller
//! node (`--log`) and the evolution node's post-evaluation, re-evaluation and
//! `extract-genome`.
//!
//! The log holds one `foraging_msgs/msg/GenerationStats` per generation on
//! [`topics::GENERATION`]. Its one reading rule: the messages on that topic are
//! generations 1, 2, 3, … in order, or the log is an error naming the file; messages
//! on other topics are not generations and are skipped. (The file is replaced
//! atomically, so it is never torn; an unreadable bag is an error too.)

use std::path::{Path, PathBuf};

use msgs::bag::{BagError, BagReader};
use msgs::foraging_msgs::GenerationStats;
use msgs::topics;
use thiserror::Error;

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
