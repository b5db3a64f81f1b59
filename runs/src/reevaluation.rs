//! Each generation's best genome re-evaluated on fresh seeds: how much the logged best
//! fitness overstates the best individual.
//!
//! The log's best fitness of a generation (the paper's Fig. 2) is the maximum of one
//! noisy episode per individual, so it is biased upwards: the individual that scored it
//! was partly lucky. Re-evaluating that individual's genome on `episodes` fresh
//! episodes ([`RunIdentity::reevaluation_seed`](evolution::ea::RunIdentity::reevaluation_seed), a seed domain of its own) in the run's
//! own setting gives an unbiased estimate of how good it is. The result of one run
//! is `<run_dir>/reevaluation.csv`, which the report draws as a second line in the
//! fitness figure and tabulates; nothing else reads it, so it changes no other output.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use msgs::checksum_file::{self, ChecksumError};
use thiserror::Error;

use crate::run_dir::{self, RunDirError};
use evolution::ea::{EvaluationError, EvaluationRequest, Evaluator};
use evolution::evaluation::{InProcessEvaluator, evolution_setting};
use evolution::experiment::{EvolutionRun, Experiment};
use evolution::output_dir::OutputDir;
use evolution::statistics;

/// The file of a run's re-evaluation, in its run directory.
pub const REEVALUATION_FILE: &str = "reevaluation.csv";

/// The header line of [`REEVALUATION_FILE`]; `fitness` holds the episodes' fitness
/// values separated by spaces, in episode order.
pub const REEVALUATION_HEADER: &str = "generation,logged_best,episodes,mean,median,std,fitness";

/// Episodes per re-evaluated genome unless told otherwise.
pub const DEFAULT_EPISODES: u32 = 20;

/// Which generations are re-evaluated, and on how many episodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sampling {
    /// Every `every`-th generation from the first (1, 1 + every, …), and the last.
    pub every: u32,
    /// Fresh episodes per genome.
    pub episodes: u32,
}

impl Sampling {
    /// The generations of a run of `generations` generations to re-evaluate, in order.
    pub fn generations(&self, generations: u32) -> Vec<u32> {
        let every = self.every.max(1) as usize;
        let mut chosen: Vec<u32> = (1..=generations).step_by(every).collect();
        if chosen.last() != Some(&generations) && generations > 0 {
            chosen.push(generations);
        }
        chosen
    }
}

/// One generation's best genome, re-evaluated.
#[derive(Debug, Clone, PartialEq)]
pub struct ReevaluatedGeneration {
    /// The generation, 1-based.
    pub generation: u32,
    /// The best fitness the log holds for it (one episode).
    pub logged_best: f64,
    /// The genome's fitness in each fresh episode, in episode order.
    pub fitness: Vec<f64>,
}

impl ReevaluatedGeneration {
    /// The mean of the fresh episodes' fitness.
    pub fn mean(&self) -> f64 {
        self.fitness.iter().sum::<f64>() / self.fitness.len() as f64
    }

    /// The median of the fresh episodes' fitness (NaN if there are none).
    fn median(&self) -> f64 {
        statistics::median(&self.fitness).unwrap_or(f64::NAN)
    }

    fn std(&self) -> f64 {
        let m = self.mean();
        let n = self.fitness.len() as f64;
        (self.fitness.iter().map(|f| (f - m) * (f - m)).sum::<f64>() / n).sqrt()
    }
}

/// Why a run could not be re-evaluated, or its re-evaluation read.
#[derive(Debug, Error)]
pub enum ReevaluationError {
    /// The run's log could not be read.
    #[error("cannot read the log of {}", dir.display())]
    Log {
        /// The run directory.
        dir: PathBuf,
        /// What went wrong.
        #[source]
        source: Box<RunDirError>,
    },
    /// The run has not logged all its generations yet.
    #[error("{} has {logged} of its {generations} generations logged: finish it first (`evolve --resume`)", dir.display())]
    Unfinished {
        /// The run directory.
        dir: PathBuf,
        /// Generations logged.
        logged: u32,
        /// Generations the experiment asks for.
        generations: u32,
    },
    /// The run's setting cannot be simulated.
    #[error("the setting of {} cannot be simulated", dir.display())]
    Setting {
        /// The run directory.
        dir: PathBuf,
        /// What is wrong with it.
        #[source]
        source: simulation::episode::ScenarioError,
    },
    /// An episode failed.
    #[error("re-evaluating {}", dir.display())]
    Episode {
        /// The run directory.
        dir: PathBuf,
        /// What went wrong.
        #[source]
        source: Box<EvaluationError>,
    },
    /// The file could not be written or read.
    #[error("{}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// The file does not match its checksum (`reevaluation.csv.sha256`).
    #[error(transparent)]
    Damaged(#[from] msgs::checksum_file::ChecksumError),
    /// The file is not a re-evaluation table.
    #[error("{}, line {line}: {reason}", path.display())]
    Format {
        /// The file.
        path: PathBuf,
        /// The line, 1-based.
        line: usize,
        /// What is wrong.
        reason: String,
    },
}

/// Re-evaluates the best genome of the sampled generations of `run`, which must be
/// finished, in its own setting on the current rayon pool. The result depends only on
/// the experiment, the run and `sampling`.
pub fn reevaluate_run(
    experiment: &Experiment,
    run: &EvolutionRun,
    sampling: Sampling,
) -> Result<Vec<ReevaluatedGeneration>, ReevaluationError> {
    let identity = &run.identity;
    let dir = OutputDir::of(experiment).run(identity.key);
    let records = run_dir::read_generations(&dir).map_err(|source| ReevaluationError::Log {
        dir: dir.clone(),
        source: Box::new(source),
    })?;
    let logged = records.len() as u32;
    if logged < run.generations {
        return Err(ReevaluationError::Unfinished {
            dir,
            logged,
            generations: run.generations,
        });
    }
    let evaluator = InProcessEvaluator::new(evolution_setting(experiment.simulation(), identity))
        .map_err(|source| ReevaluationError::Setting {
        dir: dir.clone(),
        source,
    })?;
    let generations = sampling.generations(run.generations);
    let mut requests = Vec::with_capacity(generations.len() * sampling.episodes as usize);
    for &generation in &generations {
        let record = &records[generation as usize - 1];
        for episode in 0..sampling.episodes {
            requests.push(EvaluationRequest {
                index: requests.len() as u32,
                seed: identity.reevaluation_seed(generation, episode),
                genome: &record.best_genome,
            });
        }
    }
    let fitness = evaluator
        .evaluate(&requests)
        .map_err(|source| ReevaluationError::Episode {
            dir: dir.clone(),
            source: Box::new(source),
        })?;
    Ok(generations
        .iter()
        .zip(fitness.chunks(sampling.episodes as usize))
        .map(|(&generation, fitness)| ReevaluatedGeneration {
            generation,
            logged_best: records[generation as usize - 1].best,
            fitness: fitness.to_vec(),
        })
        .collect())
}

/// The table of [`REEVALUATION_FILE`].
pub fn to_csv(rows: &[ReevaluatedGeneration]) -> String {
    let mut text = format!("{REEVALUATION_HEADER}\n");
    for row in rows {
        let fitness: Vec<String> = row.fitness.iter().map(f64::to_string).collect();
        writeln!(
            text,
            "{},{},{},{},{},{},{}",
            row.generation,
            row.logged_best,
            row.fitness.len(),
            row.mean(),
            row.median(),
            row.std(),
            fitness.join(" ")
        )
        .expect("writing to a String cannot fail");
    }
    text
}

/// Parses a [`REEVALUATION_FILE`] read from `path` (named in errors).
pub fn from_csv(path: &Path, text: &str) -> Result<Vec<ReevaluatedGeneration>, ReevaluationError> {
    let bad = |line: usize, reason: String| ReevaluationError::Format {
        path: path.to_owned(),
        line,
        reason,
    };
    let mut lines = text.lines();
    if lines.next() != Some(REEVALUATION_HEADER) {
        return Err(bad(
            1,
            format!("the header must be {REEVALUATION_HEADER:?}"),
        ));
    }
    let mut rows: Vec<ReevaluatedGeneration> = Vec::new();
    for (i, line) in lines.enumerate() {
        let number = i + 2;
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != 7 {
            return Err(bad(number, format!("{} fields, expected 7", fields.len())));
        }
        let generation: u32 = fields[0]
            .parse()
            .map_err(|_| bad(number, format!("generation {:?}", fields[0])))?;
        if rows.last().is_some_and(|r| r.generation >= generation) || generation == 0 {
            return Err(bad(number, "generations must increase from 1".into()));
        }
        let number_of = |text: &str, what: &str| -> Result<f64, ReevaluationError> {
            text.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(number, format!("{what} {text:?} is not a finite number")))
        };
        let logged_best = number_of(fields[1], "logged_best")?;
        let episodes: usize = fields[2]
            .parse()
            .map_err(|_| bad(number, format!("episodes {:?}", fields[2])))?;
        let fitness = fields[6]
            .split(' ')
            .map(|f| number_of(f, "fitness"))
            .collect::<Result<Vec<_>, _>>()?;
        if episodes == 0 || fitness.len() != episodes {
            return Err(bad(
                number,
                format!("{} fitness values for {episodes} episodes", fitness.len()),
            ));
        }
        rows.push(ReevaluatedGeneration {
            generation,
            logged_best,
            fitness,
        });
    }
    Ok(rows)
}

/// Writes `rows` as `dir`'s [`REEVALUATION_FILE`], atomically, and its checksum
/// beside it ([`msgs::checksum_file`]).
pub fn write(dir: &Path, rows: &[ReevaluatedGeneration]) -> Result<(), ReevaluationError> {
    let path = dir.join(REEVALUATION_FILE);
    checksum_file::write(&path, to_csv(rows).as_bytes())
        .map_err(|source| ReevaluationError::Io { path, source })
}

/// The bytes of `dir`'s [`REEVALUATION_FILE`], checked against its checksum if it has
/// one (a file written before checksums were has none); `None` if the run was never
/// re-evaluated.
pub fn read_bytes(dir: &Path) -> Result<Option<Vec<u8>>, ReevaluationError> {
    match checksum_file::read(&dir.join(REEVALUATION_FILE)) {
        Ok((bytes, _)) => Ok(Some(bytes)),
        Err(ChecksumError::Io { error, .. }) if error.kind() == std::io::ErrorKind::NotFound => {
            Ok(None)
        }
        Err(ChecksumError::Io { path, error }) => Err(ReevaluationError::Io {
            path,
            source: error,
        }),
        Err(damaged) => Err(damaged.into()),
    }
}

/// Reads `dir`'s [`REEVALUATION_FILE`] ([`read_bytes`]); `None` if the run was never
/// re-evaluated.
pub fn read(dir: &Path) -> Result<Option<Vec<ReevaluatedGeneration>>, ReevaluationError> {
    let path = dir.join(REEVALUATION_FILE);
    let Some(bytes) = read_bytes(dir)? else {
        return Ok(None);
    };
    let text = std::str::from_utf8(&bytes).map_err(|_| ReevaluationError::Format {
        path: path.clone(),
        line: 1,
        reason: "not UTF-8".to_owned(),
    })?;
    from_csv(&path, text).map(Some)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(generation: u32, logged_best: f64, fitness: &[f64]) -> ReevaluatedGeneration {
        ReevaluatedGeneration {
            generation,
            logged_best,
            fitness: fitness.to_vec(),
        }
    }

    #[test]
    fn samples_every_nth_generation_from_the_first_and_the_last() {
        let every = |every| Sampling { every, episodes: 1 };
        assert_eq!(every(5).generations(12), [1, 6, 11, 12]);
        assert_eq!(every(5).generations(11), [1, 6, 11]);
        assert_eq!(every(1).generations(3), [1, 2, 3]);
        assert_eq!(every(10).generations(1), [1]);
        assert!(every(3).generations(0).is_empty());
    }

    #[test]
    fn the_table_round_trips_with_its_statistics() {
        let rows = [row(1, 4.0, &[1.0, 3.0, 2.0, 0.0]), row(6, 7.0, &[5.0])];
        let text = to_csv(&rows);
        assert_eq!(
            text,
            format!(
                "{REEVALUATION_HEADER}\n1,4,4,1.5,1.5,1.118033988749895,1 3 2 0\n6,7,1,5,5,0,5\n"
            )
        );
        assert_eq!(from_csv(Path::new("r.csv"), &text).unwrap(), rows);
    }

    #[test]
    fn a_bad_table_is_refused_naming_the_line() {
        let cases = [
            ("generation,best\n", 1),
            ("HEADER\n1,4,2,1,1,0,1\n", 2),
            ("HEADER\n1,4,2,1,1,0,1 x\n", 2),
            ("HEADER\n2,4,1,1,1,0,1\n2,4,1,1,1,0,1\n", 3),
            ("HEADER\n1,NaN,1,1,1,0,1\n", 2),
        ];
        for (text, line) in cases {
            let text = text.replace("HEADER", REEVALUATION_HEADER);
            match from_csv(Path::new("r.csv"), &text) {
                Err(ReevaluationError::Format { line: found, .. }) => {
                    assert_eq!(found, line, "{text}")
                }
                other => panic!("{text}: {other:?}"),
            }
        }
    }

    #[test]
    fn a_missing_file_is_none_and_a_written_one_reads_back() {
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(read(dir.path()).unwrap(), None);
        let rows = vec![row(1, 2.0, &[0.0, 1.0])];
        write(dir.path(), &rows).unwrap();
        assert_eq!(read(dir.path()).unwrap(), Some(rows));
    }

    #[test]
    fn a_changed_digit_is_refused_by_its_checksum_and_an_unsummed_file_still_reads() {
        let dir = tempfile::tempdir().unwrap();
        let rows = vec![row(1, 2.0, &[0.25, 1.0]), row(6, 3.0, &[2.0])];
        write(dir.path(), &rows).unwrap();
        let path = dir.path().join(REEVALUATION_FILE);
        let whole = std::fs::read_to_string(&path).unwrap();
        // Every digit of the table, changed to another: still a table, another one.
        let mut refused = 0;
        for (at, c) in whole.char_indices().filter(|(_, c)| c.is_ascii_digit()) {
            let other = if c == '9' { '8' } else { (c as u8 + 1) as char };
            let mut changed = whole.clone();
            changed.replace_range(at..at + 1, &other.to_string());
            std::fs::write(&path, &changed).unwrap();
            let error = read(dir.path()).unwrap_err();
            assert!(
                matches!(error, ReevaluationError::Damaged(_))
                    && error.to_string().contains("does not match its checksum"),
                "at {at}: {error}"
            );
            refused += 1;
        }
        assert!(refused > 10, "{refused} digits");
        // A file from before checksums, without one, reads as it is.
        std::fs::write(&path, &whole).unwrap();
        std::fs::remove_file(checksum_file::checksum_path(&path)).unwrap();
        assert_eq!(read(dir.path()).unwrap(), Some(rows));
    }
}
