//! The journal: one JSON line per evaluated generation, appended and synced before
//! the checkpoint that follows it, so that it always holds at least the generations
//! the checkpoint has left behind.

use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use super::error::RunError;
use crate::ea::GenerationStats;

/// The journal of a run, open for appending.
#[derive(Debug)]
pub(crate) struct Journal {
    path: PathBuf,
    file: File,
}

impl Journal {
    /// Creates an empty journal at `path`, replacing any.
    pub(crate) fn create(path: &Path) -> Result<Self, RunError> {
        let file = File::create(path).map_err(|source| RunError::io(path, source))?;
        file.sync_all()
            .map_err(|source| RunError::io(path, source))?;
        Ok(Self {
            path: path.to_owned(),
            file,
        })
    }

    /// Opens the journal at `path` for a run whose checkpoint is at `generation`
    /// (not yet evaluated): keeps generations 1 to `generation − 1`, cuts off anything
    /// after them (a generation journalled before a kill that left no checkpoint, a
    /// half-written line), and returns the journal with the generations kept.
    pub(crate) fn resume(
        path: &Path,
        generation: u32,
    ) -> Result<(Self, Vec<GenerationStats>), RunError> {
        let bytes = std::fs::read(path).map_err(|source| RunError::io(path, source))?;
        let wanted = generation - 1;
        let mut kept = Vec::with_capacity(wanted as usize);
        let mut length = 0;
        for line in bytes.split_inclusive(|&b| b == b'\n') {
            if kept.len() as u32 == wanted || !line.ends_with(b"\n") {
                break;
            }
            let Ok(stats) = serde_json::from_slice::<GenerationStats>(line) else {
                break;
            };
            if stats.generation != kept.len() as u32 + 1 {
                break;
            }
            length += line.len();
            kept.push(stats);
        }
        if (kept.len() as u32) < wanted {
            return Err(RunError::JournalBehind {
                path: path.to_owned(),
                journalled: kept.len() as u32,
                checkpoint: generation,
            });
        }
        let file = OpenOptions::new()
            .write(true)
            .open(path)
            .and_then(|file| {
                file.set_len(length as u64)?;
                file.sync_all()?;
                Ok(file)
            })
            .map_err(|source| RunError::io(path, source))?;
        let mut journal = Self {
            path: path.to_owned(),
            file,
        };
        io::Seek::seek(&mut journal.file, io::SeekFrom::End(0))
            .map_err(|source| RunError::io(path, source))?;
        Ok((journal, kept))
    }

    /// Appends one generation as a line and syncs it to disk.
    pub(crate) fn append(&mut self, stats: &GenerationStats) -> Result<(), RunError> {
        let mut line = serde_json::to_vec(stats).expect("statistics of finite numbers serialise");
        line.push(b'\n');
        self.file
            .write_all(&line)
            .and_then(|()| self.file.sync_data())
            .map_err(|source| RunError::io(&self.path, source))
    }
}

/// Every generation in the journal at `path`, which must be 1, 2, 3, … complete lines.
pub(crate) fn read_journal(path: &Path) -> Result<Vec<GenerationStats>, RunError> {
    let bytes = std::fs::read(path).map_err(|source| RunError::io(path, source))?;
    bytes
        .split_inclusive(|&b| b == b'\n')
        .enumerate()
        .map(|(i, line)| {
            let bad = |reason: String| RunError::JournalLine {
                path: path.to_owned(),
                line: i + 1,
                reason,
            };
            if !line.ends_with(b"\n") {
                return Err(bad("the line is not complete".to_owned()));
            }
            let stats: GenerationStats =
                serde_json::from_slice(line).map_err(|e| bad(e.to_string()))?;
            if stats.generation as usize != i + 1 {
                return Err(bad(format!("holds generation {}", stats.generation)));
            }
            Ok(stats)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn generation(g: u32) -> GenerationStats {
        GenerationStats {
            generation: g,
            best: f64::from(g),
            mean: 0.1 * f64::from(g),
            median: 0.0,
            std: 1.0 / 3.0,
            best_index: 0,
            fitness: vec![f64::from(g), 0.0],
            best_genome: vec![-0.123_456_789_012_345_67, 1e-300],
        }
    }

    #[test]
    fn lines_read_back_bit_for_bit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.jsonl");
        let mut journal = Journal::create(&path).unwrap();
        for g in 1..=3 {
            journal.append(&generation(g)).unwrap();
        }
        let read = read_journal(&path).unwrap();
        assert_eq!(read, (1..=3).map(generation).collect::<Vec<_>>());
    }

    #[test]
    fn resume_cuts_what_the_checkpoint_has_not_reached_and_half_lines() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.jsonl");
        let mut journal = Journal::create(&path).unwrap();
        for g in 1..=3 {
            journal.append(&generation(g)).unwrap();
        }
        drop(journal);
        let mut bytes = std::fs::read(&path).unwrap();
        let whole = bytes.len();
        bytes.extend_from_slice(b"{\"generation\":4,\"be");
        std::fs::write(&path, &bytes).unwrap();

        // Checkpoint at generation 3: generation 3 was journalled but not checkpointed.
        let (mut journal, kept) = Journal::resume(&path, 3).unwrap();
        assert_eq!(kept, vec![generation(1), generation(2)]);
        journal.append(&generation(3)).unwrap();
        assert_eq!(std::fs::read(&path).unwrap().len(), whole);
        assert_eq!(read_journal(&path).unwrap().len(), 3);
    }

    #[test]
    fn a_journal_behind_its_checkpoint_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.jsonl");
        let mut journal = Journal::create(&path).unwrap();
        journal.append(&generation(1)).unwrap();
        assert!(matches!(
            Journal::resume(&path, 4),
            Err(RunError::JournalBehind {
                journalled: 1,
                checkpoint: 4,
                ..
            })
        ));
    }
}
