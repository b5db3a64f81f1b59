//! `evolution_node archive` and `evolution_node restore`: every run of an experiment
//! into its archive directory, and back into the experiment's output directory.

use std::fmt;
use std::path::{Path, PathBuf};

use super::contents::ArchiveContents;
use super::error::ArchivedRunError;
use super::read::ArchivedRun;
use crate::run_dir::{RunLock, RunState, run_state};
use evolution::experiment::{EvolutionRun, Experiment};
use evolution::output_dir::OutputDir;

/// What `archive` did with one run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Archiving {
    /// Written as a new archive directory of `bytes` bytes.
    Written {
        /// The archive directory.
        dir: PathBuf,
        /// Its size, every file.
        bytes: u64,
    },
    /// The archive was there already, with the same bytes: nothing written.
    Unchanged {
        /// The archive directory.
        dir: PathBuf,
        /// Its size.
        bytes: u64,
    },
    /// The run has not finished evolving: not archived.
    Skipped {
        /// How far it is.
        state: RunState,
        /// E*.
        generations: u32,
    },
}

/// What `restore` did with one run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Restoring {
    /// The archived run was copied into its run directory.
    Restored {
        /// The run directory.
        dir: PathBuf,
    },
    /// The run directory already held the same archive.
    Unchanged {
        /// The run directory.
        dir: PathBuf,
    },
    /// The run directory holds the run evolved here, finished, and equal to the
    /// archive: it stays.
    Evolved {
        /// The run directory.
        dir: PathBuf,
    },
    /// The archive does not hold the run: `evolve` evolves it.
    NotArchived,
}

/// One line per run: `<what>  <run> (…)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunLine<T> {
    /// The run directory's name, e.g. `generalist-s2-run0`.
    pub run: String,
    /// What became of it.
    pub what: T,
}

impl fmt::Display for RunLine<Archiving> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let run = &self.run;
        match &self.what {
            Archiving::Written { dir, bytes } => {
                write!(
                    f,
                    "  archived     {run} → {} ({})",
                    dir.display(),
                    size(*bytes)
                )
            }
            Archiving::Unchanged { dir, bytes } => write!(
                f,
                "  unchanged    {run} (already archived, the same bytes, in {}; {})",
                dir.display(),
                size(*bytes)
            ),
            Archiving::Skipped { state, generations } => {
                let how = match state {
                    RunState::Partial { generations: done } => {
                        format!("partial, {done}/{generations} generations")
                    }
                    _ => "not started".to_owned(),
                };
                write!(f, "  skipped      {run} (not finished: {how})")
            }
        }
    }
}

impl fmt::Display for RunLine<Restoring> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let run = &self.run;
        match &self.what {
            Restoring::Restored { dir } => write!(f, "  restored     {run} → {}", dir.display()),
            Restoring::Unchanged { dir } => {
                write!(
                    f,
                    "  unchanged    {run} (already restored in {})",
                    dir.display()
                )
            }
            Restoring::Evolved { dir } => write!(
                f,
                "  evolved      {run} (finished in {}, equal to its archive; kept)",
                dir.display()
            ),
            Restoring::NotArchived => {
                write!(f, "  not archived {run} (`evolve` evolves it)")
            }
        }
    }
}

fn size(bytes: u64) -> String {
    format!("{:.1} kB", bytes as f64 / 1000.0)
}

/// The default archive directory of `experiment`:
/// `docs/reproduction/archives/<experiment name>` (relative, as `output_dir` is, to
/// the directory the command runs in: the repository's top).
pub fn default_archive_dir(experiment: &Experiment) -> PathBuf {
    Path::new("docs/reproduction/archives").join(experiment.name())
}

/// The archive of one run as its run directory holds it: made from the finished
/// run's log (its directory locked meanwhile), or read back (verified) from an
/// archived run directory; `None` if the run has not finished.
fn contents_of_run(
    experiment: &Experiment,
    run: &EvolutionRun,
    dir: &Path,
) -> Result<Result<ArchiveContents, RunState>, ArchivedRunError> {
    match run_state(dir)? {
        RunState::Finished => {
            let _lock = RunLock::acquire(dir)?;
            Ok(Ok(ArchiveContents::of_finished_run(experiment, run, dir)?))
        }
        RunState::Archived => {
            let contents = ArchiveContents::read(dir)?;
            ArchivedRun::from_contents(dir, &contents, experiment, run)?;
            Ok(Ok(contents))
        }
        state => Ok(Err(state)),
    }
}

/// Archives every finished run of `experiment` into `<into>/<run dir name>/`: a new
/// archive is written; an existing one with the same bytes is left as it is; one
/// that differs is an error ([`ArchivedRunError::Differs`]), never overwritten. Runs
/// not finished are skipped. Returns one line per run, in the experiment's order.
pub fn archive_experiment(
    experiment: &Experiment,
    into: &Path,
) -> Result<Vec<RunLine<Archiving>>, ArchivedRunError> {
    let mut lines = Vec::new();
    for run in experiment.evolution_runs() {
        let name = run.identity.key.dir_name();
        let dir = OutputDir::of(experiment).run(run.identity.key);
        let contents = match contents_of_run(experiment, &run, &dir)? {
            Ok(contents) => contents,
            Err(state) => {
                lines.push(RunLine {
                    run: name,
                    what: Archiving::Skipped {
                        state,
                        generations: run.generations,
                    },
                });
                continue;
            }
        };
        let target = into.join(&name);
        let bytes = contents.size();
        let what = if target.exists() {
            let existing = ArchiveContents::read(&target)?;
            if let Some(file) = existing.first_difference(&contents) {
                return Err(ArchivedRunError::Differs { dir: target, file });
            }
            Archiving::Unchanged { dir: target, bytes }
        } else {
            contents.write_new(&target)?;
            Archiving::Written { dir: target, bytes }
        };
        lines.push(RunLine { run: name, what });
    }
    Ok(lines)
}

/// Restores every run of `experiment` that `from` holds an archive of into its run
/// directory, each archive verified (checksums, run, configuration) first. A run
/// directory that already holds the same archive, or the same run evolved and
/// finished, is left as it is; one that holds an unfinished run of its own is an
/// error ([`ArchivedRunError::Occupied`]); so is a differing one. Returns one line per
/// run, in the experiment's order.
pub fn restore_experiment(
    experiment: &Experiment,
    from: &Path,
) -> Result<Vec<RunLine<Restoring>>, ArchivedRunError> {
    let mut lines = Vec::new();
    for run in experiment.evolution_runs() {
        let name = run.identity.key.dir_name();
        let source = from.join(&name);
        let what = if source.is_dir() {
            let contents = ArchiveContents::read(&source)?;
            ArchivedRun::from_contents(&source, &contents, experiment, &run)?;
            let dir = OutputDir::of(experiment).run(run.identity.key);
            match contents_of_run(experiment, &run, &dir)? {
                Ok(here) => {
                    if let Some(file) = contents.first_difference(&here) {
                        return Err(ArchivedRunError::Differs { dir: source, file });
                    }
                    if run_state(&dir)? == RunState::Archived {
                        Restoring::Unchanged { dir }
                    } else {
                        Restoring::Evolved { dir }
                    }
                }
                Err(RunState::NotStarted) if !dir.exists() => {
                    contents.write_new(&dir)?;
                    Restoring::Restored { dir }
                }
                Err(state) => {
                    let state = match state {
                        RunState::Partial { generations } => {
                            format!("partial, {generations}/{} generations", run.generations)
                        }
                        _ => "not started".to_owned(),
                    };
                    return Err(ArchivedRunError::Occupied { dir, state });
                }
            }
        } else {
            Restoring::NotArchived
        };
        lines.push(RunLine { run: name, what });
    }
    Ok(lines)
}
