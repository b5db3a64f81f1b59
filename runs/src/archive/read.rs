//! [`ArchivedRun`]: an archived run read back, verified, as post-evaluation and the
//! report read a run.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use controller::GenomeFile;

use super::contents::{ArchiveContents, same_config, text};
use super::error::ArchivedRunError;
use super::manifest::{Manifest, genome_file_name};
use crate::reevaluation::{self, REEVALUATION_FILE, ReevaluatedGeneration};
use crate::run_dir::{ARCHIVE_MANIFEST, CONFIG_FILE, STATS_FILE, STATS_HEADER};
use evolution::experiment::{EvolutionRun, Experiment};

/// An archived run, every file checked against its checksum and against the
/// experiment and run it must be of.
#[derive(Debug, Clone, PartialEq)]
pub struct ArchivedRun {
    dir: PathBuf,
    /// The logged best fitness of every generation (element i: generation i + 1),
    /// from `stats.csv`.
    pub best_fitness: Vec<f64>,
    /// The archived best genomes, by generation.
    pub genomes: BTreeMap<u32, GenomeFile>,
    /// The run's re-evaluation, if it was re-evaluated before it was archived.
    pub reevaluation: Option<Vec<ReevaluatedGeneration>>,
}

impl ArchivedRun {
    /// Reads the archive of `run` of `experiment` in `dir`: refused if any file does
    /// not match its checksum, if the archive is of another run or experiment, or of
    /// another configuration.
    pub fn open(
        dir: &Path,
        experiment: &Experiment,
        run: &EvolutionRun,
    ) -> Result<Self, ArchivedRunError> {
        Self::from_contents(dir, &ArchiveContents::read(dir)?, experiment, run)
    }

    /// The run in `contents`, read from `dir` (named in errors), checked as
    /// [`open`](Self::open) does.
    pub fn from_contents(
        dir: &Path,
        contents: &ArchiveContents,
        experiment: &Experiment,
        run: &EvolutionRun,
    ) -> Result<Self, ArchivedRunError> {
        let files = contents.files();
        let file = |name: &str| -> Result<(PathBuf, &[u8]), ArchivedRunError> {
            let path = dir.join(name);
            match files.get(name) {
                Some(bytes) => Ok((path, bytes)),
                None => Err(ArchivedRunError::malformed(
                    &dir.join(super::CHECKSUM_FILE),
                    format!("{name} is not listed"),
                )),
            }
        };
        let (path, bytes) = file(ARCHIVE_MANIFEST)?;
        let manifest = Manifest::parse(&path, bytes)?;
        let key = run.identity.key;
        if manifest.key() != key
            || manifest.experiment != experiment.name()
            || manifest.generations != run.generations
        {
            return Err(ArchivedRunError::malformed(
                &path,
                format!(
                    "an archive of {} of {:?} ({} generations), expected {key} of {:?} ({} generations)",
                    manifest.key(),
                    manifest.experiment,
                    manifest.generations,
                    experiment.name(),
                    run.generations
                ),
            ));
        }
        let (path, bytes) = file(CONFIG_FILE)?;
        if !same_config(experiment, text(&path, bytes)?)? {
            return Err(ArchivedRunError::ConfigMismatch {
                dir: dir.to_owned(),
            });
        }
        let (path, bytes) = file(STATS_FILE)?;
        let best_fitness = parse_best_fitness(&path, text(&path, bytes)?)?;
        if best_fitness.len() != run.generations as usize {
            return Err(ArchivedRunError::malformed(
                &path,
                format!(
                    "{} generations, but the run has {}",
                    best_fitness.len(),
                    run.generations
                ),
            ));
        }
        let mut genomes = BTreeMap::new();
        for &generation in &manifest.genomes {
            let (path, bytes) = file(&genome_file_name(generation))?;
            let genome = GenomeFile::from_bytes(bytes, &path)?;
            let fitness = best_fitness[generation as usize - 1];
            if (
                genome.behaviour,
                genome.team_size,
                genome.run,
                genome.generation,
            ) != (key.behaviour, key.team_size, key.run, generation)
                || genome.seed != run.identity.experiment_seed
                || genome.fitness.to_bits() != fitness.to_bits()
            {
                return Err(ArchivedRunError::malformed(
                    &path,
                    format!("not the best genome of generation {generation} of {key}"),
                ));
            }
            genomes.insert(generation, genome);
        }
        let reevaluation = match files.get(REEVALUATION_FILE) {
            Some(bytes) => {
                let path = dir.join(REEVALUATION_FILE);
                Some(reevaluation::from_csv(&path, text(&path, bytes)?)?)
            }
            None => None,
        };
        Ok(Self {
            dir: dir.to_owned(),
            best_fitness,
            genomes,
            reevaluation,
        })
    }

    /// The archived best genome of `generation`.
    pub fn best_genome(&self, generation: u32) -> Result<&GenomeFile, ArchivedRunError> {
        self.genomes
            .get(&generation)
            .ok_or_else(|| ArchivedRunError::NotArchived {
                dir: self.dir.clone(),
                generation,
            })
    }
}

/// The `best` column of a `stats.csv` (`path`, named in errors): header
/// `generation,best,mean,median,std,best_index`, then generations 1, 2, 3, ….
fn parse_best_fitness(path: &Path, text: &str) -> Result<Vec<f64>, ArchivedRunError> {
    let mut lines = text.lines();
    let header = STATS_HEADER;
    if lines.next() != Some(header) {
        return Err(ArchivedRunError::malformed(
            path,
            format!("line 1: the header must be {header:?}"),
        ));
    }
    let mut best = Vec::new();
    for (i, line) in lines.enumerate() {
        let bad =
            |reason: &str| ArchivedRunError::malformed(path, format!("line {}: {reason}", i + 2));
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != 6 {
            return Err(bad(&format!("{} fields, expected 6", fields.len())));
        }
        if fields[0].parse::<usize>().ok() != Some(i + 1) {
            return Err(bad(&format!(
                "generation {:?}, expected {}",
                fields[0],
                i + 1
            )));
        }
        let value: f64 = fields[1]
            .parse()
            .map_err(|_| bad(&format!("best {:?} is not a number", fields[1])))?;
        best.push(value);
    }
    Ok(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_best_column_reads_back_bit_for_bit() {
        let records: Vec<_> = [0.1 + 0.2, 1e-300, 7.0]
            .iter()
            .enumerate()
            .map(|(i, &best)| evolution::ea::GenerationRecord {
                generation: i as u32 + 1,
                best,
                mean: 0.5,
                median: 0.0,
                std: 1.0 / 3.0,
                best_index: 0,
                fitness: vec![best],
                best_genome: vec![],
            })
            .collect();
        let text = crate::run_dir::stats_csv(&records);
        let best = parse_best_fitness(Path::new("s.csv"), &text).unwrap();
        let bits: Vec<u64> = best.iter().map(|b| b.to_bits()).collect();
        let expected: Vec<u64> = records.iter().map(|r| r.best.to_bits()).collect();
        assert_eq!(bits, expected);
        for bad in [
            text.replacen("generation,", "gen,", 1),
            text.replacen("\n2,", "\n3,", 1),
            text.replacen("\n2,", "\n2,x", 1),
            text.replacen("\n2,", "\n2,1,", 1),
        ] {
            let error = parse_best_fitness(Path::new("s.csv"), &bad).unwrap_err();
            assert!(error.to_string().starts_with("s.csv: line "), "{error}");
        }
    }
}
