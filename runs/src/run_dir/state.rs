//! How far a run directory is, read from its files alone (for `evolution_node status`).

use std::path::Path;

use super::checkpoint::RunCheckpoint;
use super::error::RunDirError;
use super::layout::{ARCHIVE_MANIFEST, CHECKPOINT_FILE, LOG_FILE, STATS_FILE};

/// The state of one run directory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunState {
    /// No checkpoint: the run has not started (or was killed before its first
    /// checkpoint, which is the same: it starts from scratch).
    NotStarted,
    /// Started, not finished: `generations` generations are evaluated and recorded;
    /// `--resume` continues it from the next one.
    Partial {
        /// Generations done, from 1.
        generations: u32,
    },
    /// Every generation is evaluated and the log and CSV are written.
    Finished,
    /// Finished, and held as the compact archive of the run ([`crate::archive`],
    /// put there by `evolution_node restore`): no log or checkpoint, but what
    /// post-evaluation and report read of it.
    Archived,
}

impl RunState {
    /// Whether every generation of the run is done: [`RunState::Finished`] or
    /// [`RunState::Archived`].
    pub fn is_finished(&self) -> bool {
        matches!(self, RunState::Finished | RunState::Archived)
    }
}

/// Whether the run directory `dir` holds an archived run (its [`ARCHIVE_MANIFEST`]).
pub fn is_archived(dir: &Path) -> bool {
    dir.join(ARCHIVE_MANIFEST).is_file()
}

/// The state of the run directory `dir` (which need not exist), from its checkpoint
/// (or its archive manifest).
pub fn run_state(dir: &Path) -> Result<RunState, RunDirError> {
    if is_archived(dir) {
        return Ok(RunState::Archived);
    }
    let path = dir.join(CHECKPOINT_FILE);
    if !path.exists() {
        return Ok(RunState::NotStarted);
    }
    let checkpoint = RunCheckpoint::load(&path)?;
    Ok(if checkpoint.finished {
        RunState::Finished
    } else {
        RunState::Partial {
            generations: checkpoint.evolution.generation - 1,
        }
    })
}

/// The files a finished run has written from its journal (`log.mcap`,
/// `stats.csv`) that are not in `dir`, e.g. deleted since: what the rest of the
/// experiment would miss. A run's journal keeps every generation, so `evolve
/// --resume` writes them again, byte for byte.
pub fn missing_results(dir: &Path) -> Vec<&'static str> {
    [LOG_FILE, STATS_FILE]
        .into_iter()
        .filter(|file| !dir.join(file).is_file())
        .collect()
}
