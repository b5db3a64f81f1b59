//! `log.mcap` of a run: every generation as a ROS 2 message, written and read by
//! [`controller::evolution_log`], and the EA's view of it (generation records, best
//! genomes).

use std::path::Path;

use controller::evolution_log::{self, LoggedRun, log_bytes};
use controller::{Behaviour, Genome, GenomeFile};
use msgs::atomic_file::write_atomically;
use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::GenerationStats;
use msgs::std_msgs::Header;

use super::error::RunDirError;
use super::layout::{LOG_FILE, STATS_FILE};
use super::stats_csv::stats_csv;
use evolution::ea::{GenerationRecord, RunIdentity, best_index};

/// The message of generation `stats` of the run `identity`, stamped `generation` s.
pub fn generation_message(identity: &RunIdentity, stats: &GenerationRecord) -> GenerationStats {
    GenerationStats {
        header: Header::new(
            Time {
                sec: i32::try_from(stats.generation).unwrap_or(i32::MAX),
                nanosec: 0,
            },
            "",
        ),
        behaviour: identity.key.behaviour.name().to_owned(),
        team_size: identity.key.team_size,
        run: identity.key.run,
        generation: stats.generation,
        best: stats.best,
        mean: stats.mean,
        median: stats.median,
        std: stats.std,
        fitness: stats.fitness.clone(),
        best_genome: stats.best_genome.clone(),
        seed: identity.experiment_seed,
    }
}

/// Writes `log.mcap` and `stats.csv` of `generations` into `run_dir`, each replaced
/// atomically.
pub fn write_log(
    run_dir: &Path,
    identity: &RunIdentity,
    config: &str,
    generations: &[GenerationRecord],
) -> Result<(), RunDirError> {
    let log = run_dir.join(LOG_FILE);
    let run = LoggedRun {
        behaviour: identity.key.behaviour,
        team_size: identity.key.team_size,
        run: identity.key.run,
        config,
    };
    let messages = generations
        .iter()
        .map(|stats| generation_message(identity, stats));
    let bytes = log_bytes(&run, messages).map_err(|source| RunDirError::Bag {
        path: log.clone(),
        source,
    })?;
    write_atomically(&log, &bytes).map_err(|source| RunDirError::Write { path: log, source })?;
    let csv = run_dir.join(STATS_FILE);
    msgs::checksum_file::write(&csv, stats_csv(generations).as_bytes())
        .map_err(|source| RunDirError::Write { path: csv, source })
}

/// Every message of the log in `run_dir`, by the evolution log's one reading rule
/// ([`controller::evolution_log::read_generations`]).
fn read_messages(run_dir: &Path) -> Result<Vec<GenerationStats>, RunDirError> {
    Ok(evolution_log::read_generations(&run_dir.join(LOG_FILE))?)
}

/// The generations logged in `run_dir`'s `log.mcap`, 1, 2, 3, … in order. For a run
/// still going, that is the last snapshot (every `SNAPSHOT_EVERY` generations).
pub fn read_generations(run_dir: &Path) -> Result<Vec<GenerationRecord>, RunDirError> {
    Ok(read_messages(run_dir)?
        .into_iter()
        .map(generation_stats)
        .collect())
}

/// The statistics a generation's message carries (the inverse of
/// [`generation_message`]; the best index, which the message leaves out, is
/// found again from the fitness by the same rule).
fn generation_stats(message: GenerationStats) -> GenerationRecord {
    GenerationRecord {
        generation: message.generation,
        best: message.best,
        mean: message.mean,
        median: message.median,
        std: message.std,
        best_index: best_index(&message.fitness) as u32,
        fitness: message.fitness,
        best_genome: message.best_genome,
    }
}

/// The best genome of `generation` (1-based) as a genome file for `controller_node`.
pub fn best_genome(run_dir: &Path, generation: u32) -> Result<GenomeFile, RunDirError> {
    let messages = read_messages(run_dir)?;
    let last = messages.len() as u32;
    let message = generation
        .checked_sub(1)
        .and_then(|i| messages.into_iter().nth(i as usize))
        .ok_or_else(|| RunDirError::NoSuchGeneration {
            path: run_dir.join(LOG_FILE),
            generation,
            last,
        })?;
    genome_file(run_dir, message)
}

/// The best genome of the whole run: the highest best fitness of any generation,
/// ties going to the earliest generation.
pub fn best_of_run(run_dir: &Path) -> Result<GenomeFile, RunDirError> {
    let best = read_messages(run_dir)?
        .into_iter()
        .reduce(|best, m| if m.best > best.best { m } else { best })
        .ok_or_else(|| RunDirError::NoSuchGeneration {
            path: run_dir.join(LOG_FILE),
            generation: 1,
            last: 0,
        })?;
    genome_file(run_dir, best)
}

fn genome_file(run_dir: &Path, message: GenerationStats) -> Result<GenomeFile, RunDirError> {
    let path = run_dir.join(LOG_FILE);
    let generation = message.generation;
    let behaviour: Behaviour =
        message
            .behaviour
            .parse()
            .map_err(|source| RunDirError::Behaviour {
                path: path.clone(),
                generation,
                source,
            })?;
    let genome =
        Genome::from_genes(&message.best_genome).map_err(|source| RunDirError::Genome {
            path,
            generation,
            source,
        })?;
    Ok(GenomeFile {
        behaviour,
        team_size: message.team_size,
        run: message.run,
        generation,
        fitness: message.best,
        seed: message.seed,
        genome,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use evolution::ea::RunKey;
    use msgs::topics::GENERATION;

    fn identity() -> RunIdentity {
        RunIdentity {
            experiment_seed: 99,
            key: RunKey {
                behaviour: Behaviour::Dropper,
                team_size: 2,
                run: 1,
            },
        }
    }

    /// Generation g: fitness [g, 2g, 0], so best 2g at index 1, mean g, median g,
    /// std √((0 + g² + g²)/3) = g·√(2/3); best genome all genes g/1000.
    fn generation(g: u32) -> GenerationRecord {
        let f = f64::from(g);
        GenerationRecord {
            generation: g,
            best: 2.0 * f,
            mean: f,
            median: f,
            std: f * (2.0f64 / 3.0).sqrt(),
            best_index: 1,
            fitness: vec![f, 2.0 * f, 0.0],
            best_genome: vec![f / 1000.0; 506],
        }
    }

    fn written(generations: u32) -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        let stats: Vec<_> = (1..=generations).map(generation).collect();
        write_log(dir.path(), &identity(), "name = \"x\"\n", &stats).unwrap();
        dir
    }

    #[test]
    fn the_log_reads_back_as_written() {
        let dir = written(3);
        let expected: Vec<GenerationRecord> = (1..=3).map(generation).collect();
        assert_eq!(read_generations(dir.path()).unwrap(), expected);
    }

    #[test]
    fn the_bag_is_ros2_with_the_config_as_metadata_and_simulated_log_times() {
        let dir = written(2);
        let bag = msgs::bag::BagReader::open(dir.path().join(LOG_FILE)).unwrap();
        let topics = bag.topics().unwrap();
        assert_eq!(topics.len(), 1);
        assert_eq!(topics[0].topic, GENERATION.name());
        assert_eq!(topics[0].type_name, "foraging_msgs/msg/GenerationStats");
        assert_eq!(
            (
                topics[0].schema_encoding.as_str(),
                topics[0].message_encoding.as_str()
            ),
            ("ros2msg", "cdr")
        );
        let metadata = bag.metadata().unwrap();
        assert_eq!(metadata[0].name, msgs::bag::SOFTWARE_METADATA);
        assert_eq!(metadata[0].entries["version"], msgs::SOFTWARE_VERSION);
        assert_eq!(metadata[1].name, evolution_log::EXPERIMENT_METADATA);
        assert_eq!(metadata[1].entries["config"], "name = \"x\"\n");
        assert_eq!(metadata[2].entries["behaviour"], "dropper");
        let times: Vec<u64> = bag
            .read_topic::<GenerationStats>(GENERATION.name())
            .unwrap()
            .into_iter()
            .map(|(t, m)| {
                assert_eq!((m.seed, m.run, m.team_size), (99, 1, 2));
                assert_eq!(m.header.stamp.sec as u32, m.generation);
                t
            })
            .collect();
        assert_eq!(times, vec![1_000_000_000, 2_000_000_000]);
    }

    #[test]
    fn the_same_generations_give_the_same_bytes() {
        let a = written(4);
        let b = written(4);
        for file in [LOG_FILE, STATS_FILE] {
            assert_eq!(
                std::fs::read(a.path().join(file)).unwrap(),
                std::fs::read(b.path().join(file)).unwrap()
            );
        }
    }

    #[test]
    fn stats_csv_has_one_row_per_generation() {
        // Generation 2: best 4, mean 2, median 2, std 2·√(2/3) = 1.632993161855452.
        let dir = written(2);
        let text = std::fs::read_to_string(dir.path().join(STATS_FILE)).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "generation,best,mean,median,std,best_index");
        assert_eq!(
            lines[2],
            format!("2,4,2,2,{},1", 2.0 * (2.0f64 / 3.0).sqrt())
        );
        assert_eq!(lines.len(), 3);
        // Its checksum beside it, in sha256sum's format.
        let path = dir.path().join(STATS_FILE);
        assert_eq!(
            msgs::checksum_file::verify(&path).unwrap(),
            msgs::checksum_file::Checked::Matches
        );
        let mut changed = text.into_bytes();
        let digit = text_digit(&changed);
        changed[digit] ^= 1;
        std::fs::write(&path, changed).unwrap();
        assert!(msgs::checksum_file::verify(&path).is_err());
    }

    /// The offset of the first digit of the second line.
    fn text_digit(text: &[u8]) -> usize {
        let second = text.iter().position(|&b| b == b'\n').unwrap() + 1;
        second + text[second..].iter().position(u8::is_ascii_digit).unwrap()
    }

    #[test]
    fn best_genome_is_a_genome_file_of_that_generation() {
        let dir = written(3);
        let file = best_genome(dir.path(), 2).unwrap();
        assert_eq!(file.behaviour, Behaviour::Dropper);
        assert_eq!((file.team_size, file.run, file.seed), (2, 1, 99));
        assert_eq!((file.generation, file.fitness), (2, 4.0));
        assert_eq!(file.genome.genes()[505], 0.002);
        assert!(matches!(
            best_genome(dir.path(), 4),
            Err(RunDirError::NoSuchGeneration {
                generation: 4,
                last: 3,
                ..
            })
        ));
        assert!(best_genome(dir.path(), 0).is_err());
    }

    #[test]
    fn best_of_run_takes_the_highest_best_earliest_on_ties() {
        let dir = tempfile::tempdir().unwrap();
        let mut stats: Vec<_> = (1..=4).map(generation).collect();
        // Bests 2, 8, 8, 6: the first 8 (generation 2) wins.
        stats[1].best = 8.0;
        stats[2].best = 8.0;
        stats[3].best = 6.0;
        write_log(dir.path(), &identity(), "", &stats).unwrap();
        assert_eq!(best_of_run(dir.path()).unwrap().generation, 2);
    }

    #[test]
    fn a_missing_log_is_an_error_naming_it() {
        let dir = tempfile::tempdir().unwrap();
        let error = read_generations(dir.path()).unwrap_err();
        assert!(error.to_string().contains("log.mcap"), "{error}");
    }
}
