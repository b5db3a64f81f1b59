//! [`ArchiveContents`]: the files of one archived run, made from a finished run
//! directory or read back (verified) from an archive, and written as a new archive.

use std::collections::BTreeMap;
use std::path::Path;

use controller::{Genome, GenomeFile};

use super::checksums::{CHECKSUM_FILE, checksum_text, read_verified};
use super::error::ArchivedRunError;
use super::manifest::{Manifest, genome_file_name};
use crate::reevaluation::{self, REEVALUATION_FILE};
use crate::run_dir::{self, ARCHIVE_MANIFEST, CONFIG_FILE, STATS_FILE, is_of_config};
use evolution::experiment::{EvolutionRun, Experiment, NeededGenomes};

/// The files of one archived run, name → bytes; the checksum file is made from them.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ArchiveContents {
    files: BTreeMap<String, Vec<u8>>,
}

/// `bytes` of `path` as UTF-8 text.
pub(crate) fn text<'a>(path: &Path, bytes: &'a [u8]) -> Result<&'a str, ArchivedRunError> {
    std::str::from_utf8(bytes).map_err(|_| ArchivedRunError::malformed(path, "not UTF-8"))
}

/// Whether the `config.toml` text `stored` is of `experiment`'s configuration (the
/// check `evolve` makes of a run directory: the software line aside, equal).
pub(crate) fn same_config(experiment: &Experiment, stored: &str) -> Result<bool, ArchivedRunError> {
    Ok(is_of_config(stored, &experiment.to_toml_string()?))
}

impl ArchiveContents {
    /// The archive of `run` of `experiment` from its finished run directory `dir`:
    /// its `config.toml` and `stats.csv` as they are, its `reevaluation.csv` if it has
    /// one, the best genome of every generation [`NeededGenomes`] names as a genome
    /// file without `software` (so the bytes depend on the run alone), and the
    /// manifest. The run must have every generation logged and the experiment's
    /// configuration.
    pub fn of_finished_run(
        experiment: &Experiment,
        run: &EvolutionRun,
        dir: &Path,
    ) -> Result<Self, ArchivedRunError> {
        let read = |name: &str| {
            let path = dir.join(name);
            std::fs::read(&path).map_err(|e| ArchivedRunError::io(&path, e))
        };
        let config = read(CONFIG_FILE)?;
        if !same_config(experiment, text(&dir.join(CONFIG_FILE), &config)?)? {
            return Err(ArchivedRunError::ConfigMismatch {
                dir: dir.to_owned(),
            });
        }
        let records = run_dir::read_generations(dir)?;
        let log = dir.join(run_dir::LOG_FILE);
        if records.len() != run.generations as usize {
            return Err(ArchivedRunError::malformed(
                &log,
                format!(
                    "{} generations logged, but the run has {}",
                    records.len(),
                    run.generations
                ),
            ));
        }
        let (stats, _) = msgs::checksum_file::read(&dir.join(STATS_FILE))?;
        if stats != run_dir::stats_csv(&records).into_bytes() {
            return Err(ArchivedRunError::malformed(
                &dir.join(STATS_FILE),
                "differs from the generations of log.mcap",
            ));
        }
        let mut files = BTreeMap::from([
            (CONFIG_FILE.to_owned(), config),
            (STATS_FILE.to_owned(), stats),
        ]);
        let reevaluation_path = dir.join(REEVALUATION_FILE);
        if let Some(bytes) = reevaluation::read_bytes(dir)? {
            reevaluation::from_csv(&reevaluation_path, text(&reevaluation_path, &bytes)?)?;
            files.insert(REEVALUATION_FILE.to_owned(), bytes);
        }
        let best: Vec<f64> = records.iter().map(|r| r.best).collect();
        let key = run.identity.key;
        let genomes: Vec<u32> = NeededGenomes::of(experiment)
            .generations(key.behaviour, &best)
            .into_iter()
            .filter(|&g| g >= 1 && g <= run.generations)
            .collect();
        for &generation in &genomes {
            let record = &records[generation as usize - 1];
            let genome = Genome::from_genes(&record.best_genome).map_err(|source| {
                run_dir::RunDirError::Genome {
                    path: log.clone(),
                    generation,
                    source,
                }
            })?;
            let file = GenomeFile {
                behaviour: key.behaviour,
                team_size: key.team_size,
                run: key.run,
                generation,
                fitness: record.best,
                seed: run.identity.experiment_seed,
                genome,
            };
            let name = genome_file_name(generation);
            let json = file.to_json_without_software(&dir.join(&name))?;
            files.insert(name, json.into_bytes());
        }
        let manifest = Manifest::new(experiment.name(), key, run.generations, genomes);
        files.insert(ARCHIVE_MANIFEST.to_owned(), manifest.to_bytes());
        Ok(Self { files })
    }

    /// The files of the archive in `dir`, each checked against `SHA256SUMS`.
    pub fn read(dir: &Path) -> Result<Self, ArchivedRunError> {
        Ok(Self {
            files: read_verified(dir)?,
        })
    }

    /// The files, name → bytes (without `SHA256SUMS`).
    pub fn files(&self) -> &BTreeMap<String, Vec<u8>> {
        &self.files
    }

    /// The text of `SHA256SUMS`.
    pub fn checksums(&self) -> String {
        checksum_text(&self.files)
    }

    /// Bytes of every file, `SHA256SUMS` included.
    pub fn size(&self) -> u64 {
        let files: usize = self.files.values().map(Vec::len).sum();
        (files + self.checksums().len()) as u64
    }

    /// The name of the first file that differs between `self` and `other` (or is in
    /// only one of them); `None` if they are equal.
    pub fn first_difference(&self, other: &Self) -> Option<String> {
        let names: std::collections::BTreeSet<&String> =
            self.files.keys().chain(other.files.keys()).collect();
        names
            .into_iter()
            .find(|name| self.files.get(*name) != other.files.get(*name))
            .cloned()
    }

    /// Writes the archive as the new directory `dir` (which must not exist): into a
    /// staging directory beside it, every file synced, `SHA256SUMS` last, then renamed
    /// to `dir`; so a kill leaves no archive or a whole one (and a staging directory
    /// that the next write replaces).
    pub fn write_new(&self, dir: &Path) -> Result<(), ArchivedRunError> {
        let name = dir
            .file_name()
            .ok_or_else(|| ArchivedRunError::malformed(dir, "not a directory name"))?;
        let parent = dir.parent().unwrap_or(Path::new("."));
        let staging = parent.join(format!(".{}.partial", name.to_string_lossy()));
        if staging.exists() {
            std::fs::remove_dir_all(&staging).map_err(|e| ArchivedRunError::io(&staging, e))?;
        }
        std::fs::create_dir_all(&staging).map_err(|e| ArchivedRunError::io(&staging, e))?;
        let checksums = self.checksums();
        let all = self
            .files
            .iter()
            .map(|(name, bytes)| (name.as_str(), bytes.as_slice()))
            .chain([(CHECKSUM_FILE, checksums.as_bytes())]);
        for (file, bytes) in all {
            let path = staging.join(file);
            write_synced(&path, bytes)?;
        }
        sync_dir(&staging)?;
        std::fs::rename(&staging, dir).map_err(|e| ArchivedRunError::io(dir, e))?;
        sync_dir(parent)
    }
}

fn write_synced(path: &Path, bytes: &[u8]) -> Result<(), ArchivedRunError> {
    use std::io::Write;
    std::fs::File::create(path)
        .and_then(|mut file| {
            file.write_all(bytes)?;
            file.sync_all()
        })
        .map_err(|e| ArchivedRunError::io(path, e))
}

fn sync_dir(dir: &Path) -> Result<(), ArchivedRunError> {
    std::fs::File::open(dir)
        .and_then(|d| d.sync_all())
        .map_err(|e| ArchivedRunError::io(dir, e))
}
