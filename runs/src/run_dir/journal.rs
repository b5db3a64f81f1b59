//! The journal: one JSON line per evaluated generation, appended and synced before
//! the checkpoint that follows it, so that it always holds at least the generations
//! the checkpoint has left behind. Each checkpoint carries the SHA-256 of the journal's
//! lines up to it ([`Journal::sha256`]): a changed digit that still parses (another
//! gene, another fitness) is found before a log is written from it or a run goes on.

use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use msgs::checksum_file::{hex, hex_sha256};
use msgs::kill_point;
use sha2::{Digest, Sha256};

use super::error::RunDirError;
use evolution::ea::GenerationRecord;

/// The journal of a run, open for appending.
#[derive(Debug)]
pub(crate) struct Journal {
    path: PathBuf,
    file: File,
    /// Of the journal's bytes so far, whole lines only.
    sha256: Sha256,
}

impl Journal {
    /// Creates an empty journal at `path`, replacing any.
    pub(crate) fn create(path: &Path) -> Result<Self, RunDirError> {
        let file = File::create(path).map_err(|source| RunDirError::io(path, source))?;
        file.sync_all()
            .map_err(|source| RunDirError::io(path, source))?;
        Ok(Self {
            path: path.to_owned(),
            file,
            sha256: Sha256::new(),
        })
    }

    /// Opens the journal at `path` for a run whose checkpoint is at `generation`
    /// (not yet evaluated): keeps generations 1 to `generation − 1`, cuts off anything
    /// after them (a generation journalled before a kill that left no checkpoint, a
    /// torn last line), and returns the journal with the generations kept. A journal
    /// corrupt before its last line is an error (see [`read_journal`]), and so are
    /// kept generations whose SHA-256 is not `expected` (the checkpoint's, if it has
    /// one); nothing is cut off then.
    pub(crate) fn resume(
        path: &Path,
        generation: u32,
        expected: Option<&str>,
    ) -> Result<(Self, Vec<GenerationRecord>), RunDirError> {
        let bytes = std::fs::read(path).map_err(|source| RunDirError::io(path, source))?;
        let mut lines = parse(path, &bytes)?;
        let wanted = generation as usize - 1;
        if lines.len() < wanted {
            return Err(RunDirError::JournalBehind {
                path: path.to_owned(),
                journalled: lines.len() as u32,
                checkpoint: generation,
            });
        }
        lines.truncate(wanted);
        let length = lines.last().map_or(0, |line| line.end);
        check_sha256(path, &bytes[..length], wanted, expected)?;
        let file = OpenOptions::new()
            .write(true)
            .open(path)
            .and_then(|file| {
                file.set_len(length as u64)?;
                file.sync_all()?;
                Ok(file)
            })
            .map_err(|source| RunDirError::io(path, source))?;
        let mut journal = Self {
            path: path.to_owned(),
            file,
            sha256: Sha256::new_with_prefix(&bytes[..length]),
        };
        io::Seek::seek(&mut journal.file, io::SeekFrom::End(0))
            .map_err(|source| RunDirError::io(path, source))?;
        Ok((journal, lines.into_iter().map(|line| line.stats).collect()))
    }

    /// Appends one generation as a line and syncs it to disk.
    ///
    /// Write points of the test hook [`msgs::kill_point`]: `line-half@<file>` (half
    /// the line written and synced) and `after-line@<file>` (the line synced).
    pub(crate) fn append(&mut self, stats: &GenerationRecord) -> Result<(), RunDirError> {
        let mut line = serde_json::to_vec(stats).expect("statistics of finite numbers serialise");
        line.push(b'\n');
        let name = self.path.file_name().unwrap_or_default();
        if kill_point::arrived("line-half", name) {
            let _ = self
                .file
                .write_all(&line[..line.len() / 2])
                .and_then(|()| self.file.sync_data());
            kill_point::kill();
        }
        self.file
            .write_all(&line)
            .and_then(|()| self.file.sync_data())
            .map_err(|source| RunDirError::io(&self.path, source))?;
        self.sha256.update(&line);
        kill_point::reached("after-line", name);
        Ok(())
    }

    /// The SHA-256 of the journal's lines so far, in hex: what the checkpoint that
    /// follows them carries.
    pub(crate) fn sha256(&self) -> String {
        hex(&self.sha256.clone().finalize())
    }
}

/// Checks `kept`, the journal's first `generations` lines, against `expected`.
fn check_sha256(
    path: &Path,
    kept: &[u8],
    generations: usize,
    expected: Option<&str>,
) -> Result<(), RunDirError> {
    match expected {
        Some(expected) if hex_sha256(kept) != expected => Err(RunDirError::JournalSha256 {
            path: path.to_owned(),
            generations,
        }),
        _ => Ok(()),
    }
}

/// One whole line of the journal: its generation and where the line ends.
struct Line {
    stats: GenerationRecord,
    /// The offset just past the line's newline.
    end: usize,
}

/// The journal's one reading rule, for resuming and for writing the log alike. Every
/// line must be complete (end with a newline), parse as a generation and hold
/// generation 1, 2, 3, … in order. The last line alone may be torn (a write cut off by
/// a kill or a full disk: no final newline, or not parsing): it is ignored, as if never
/// written, and cut off on resume. Anything wrong anywhere else is corruption: an
/// error naming the file and the line.
fn parse(path: &Path, bytes: &[u8]) -> Result<Vec<Line>, RunDirError> {
    let mut lines = Vec::new();
    let mut end = 0;
    let mut rest = bytes;
    while !rest.is_empty() {
        let number = lines.len() + 1;
        let bad = |reason: String| RunDirError::JournalLine {
            path: path.to_owned(),
            line: number,
            reason,
        };
        let (line, after) = match rest.iter().position(|&b| b == b'\n') {
            Some(newline) => rest.split_at(newline + 1),
            // No final newline: a torn write, only possible as the last line.
            None => break,
        };
        let stats: GenerationRecord = match serde_json::from_slice(line) {
            Ok(stats) => stats,
            Err(_) if after.is_empty() => break,
            Err(error) => return Err(bad(format!("not a generation ({error})"))),
        };
        if stats.generation as usize != number {
            return Err(bad(format!(
                "holds generation {}, expected {number}",
                stats.generation
            )));
        }
        end += line.len();
        lines.push(Line { stats, end });
        rest = after;
    }
    Ok(lines)
}

/// Every generation in the journal at `path`, 1, 2, 3, … (by the rule of [`parse`]:
/// a torn last line is left out, corruption before it is an error), checked against
/// `expected`, the SHA-256 of those lines (a checkpoint's or a live [`Journal`]'s),
/// if given.
pub(crate) fn read_journal(
    path: &Path,
    expected: Option<&str>,
) -> Result<Vec<GenerationRecord>, RunDirError> {
    let bytes = std::fs::read(path).map_err(|source| RunDirError::io(path, source))?;
    let lines = parse(path, &bytes)?;
    let length = lines.last().map_or(0, |line| line.end);
    check_sha256(path, &bytes[..length], lines.len(), expected)?;
    Ok(lines.into_iter().map(|line| line.stats).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn generation(g: u32) -> GenerationRecord {
        GenerationRecord {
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
        let read = read_journal(&path, None).unwrap();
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
        let (mut journal, kept) = Journal::resume(&path, 3, None).unwrap();
        assert_eq!(kept, vec![generation(1), generation(2)]);
        journal.append(&generation(3)).unwrap();
        assert_eq!(std::fs::read(&path).unwrap().len(), whole);
        assert_eq!(read_journal(&path, None).unwrap().len(), 3);
    }

    #[test]
    fn the_sha256_of_the_lines_is_what_reading_and_resuming_check() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.jsonl");
        let mut journal = Journal::create(&path).unwrap();
        assert_eq!(journal.sha256(), hex_sha256(b""));
        let mut after = Vec::new();
        for g in 1..=3 {
            journal.append(&generation(g)).unwrap();
            after.push(journal.sha256());
        }
        let whole = std::fs::read(&path).unwrap();
        assert_eq!(after[2], hex_sha256(&whole));
        assert_eq!(read_journal(&path, Some(&after[2])).unwrap().len(), 3);
        // Resumed at generation 3 against the SHA-256 after generation 2, and the
        // journal goes on to the same SHA-256 after generation 3.
        let (mut resumed, kept) = Journal::resume(&path, 3, Some(&after[1])).unwrap();
        assert_eq!(kept.len(), 2);
        resumed.append(&generation(3)).unwrap();
        assert_eq!(resumed.sha256(), after[2]);
        // One byte of generation 1's best genome changed, still a journal that parses.
        let mut changed = whole.clone();
        let at = whole.windows(4).position(|w| w == b"1e-3").unwrap();
        changed[at + 3] = b'2';
        std::fs::write(&path, &changed).unwrap();
        assert_eq!(read_journal(&path, None).unwrap().len(), 3);
        for error in [
            read_journal(&path, Some(&after[2])).unwrap_err(),
            Journal::resume(&path, 3, Some(&after[1])).unwrap_err(),
        ] {
            assert!(
                matches!(error, RunDirError::JournalSha256 { .. }),
                "{error}"
            );
            assert!(error.to_string().contains("j.jsonl"), "{error}");
        }
        // Nothing was cut off.
        assert_eq!(std::fs::read(&path).unwrap(), changed);
    }

    #[test]
    fn a_journal_behind_its_checkpoint_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.jsonl");
        let mut journal = Journal::create(&path).unwrap();
        journal.append(&generation(1)).unwrap();
        assert!(matches!(
            Journal::resume(&path, 4, None),
            Err(RunDirError::JournalBehind {
                journalled: 1,
                checkpoint: 4,
                ..
            })
        ));
    }

    /// The bytes of a journal of generations 1 to `n`.
    fn journal_bytes(dir: &Path, n: u32) -> Vec<u8> {
        let path = dir.join("whole.jsonl");
        let mut journal = Journal::create(&path).unwrap();
        for g in 1..=n {
            journal.append(&generation(g)).unwrap();
        }
        std::fs::read(&path).unwrap()
    }

    #[test]
    fn a_last_line_torn_at_any_byte_is_ignored_and_cut_off_on_resume() {
        let dir = tempfile::tempdir().unwrap();
        let whole = journal_bytes(dir.path(), 3);
        let two = journal_bytes(dir.path(), 2).len();
        let path = dir.path().join("j.jsonl");
        // Every prefix of line 3, and line 3 whole but without its newline.
        for cut in two..whole.len() {
            std::fs::write(&path, &whole[..cut]).unwrap();
            let read = read_journal(&path, None).unwrap();
            assert_eq!(read, vec![generation(1), generation(2)], "cut at {cut}");
            let (_, kept) = Journal::resume(&path, 3, None).unwrap();
            assert_eq!(kept.len(), 2);
            assert_eq!(std::fs::read(&path).unwrap(), &whole[..two], "cut at {cut}");
        }
    }

    #[test]
    fn a_last_line_with_its_newline_that_does_not_parse_is_torn() {
        let dir = tempfile::tempdir().unwrap();
        let mut bytes = journal_bytes(dir.path(), 2);
        let two = bytes.len();
        bytes.extend_from_slice(&[0; 40]);
        bytes.push(b'\n');
        let path = dir.path().join("j.jsonl");
        std::fs::write(&path, &bytes).unwrap();
        assert_eq!(read_journal(&path, None).unwrap().len(), 2);
        let (_, kept) = Journal::resume(&path, 3, None).unwrap();
        assert_eq!(kept.len(), 2);
        assert_eq!(std::fs::read(&path).unwrap().len(), two);
    }

    #[test]
    fn a_bad_line_before_the_last_is_corruption_naming_file_and_line() {
        let dir = tempfile::tempdir().unwrap();
        let whole = journal_bytes(dir.path(), 3);
        let one = journal_bytes(dir.path(), 1).len();
        let path = dir.path().join("j.jsonl");
        let mut corrupt = whole.clone();
        corrupt[one + 3] = b'#';
        // Line 2 torn and line 3 whole: a newline in the middle of line 2.
        let mut cut = whole.clone();
        cut.insert(one + 10, b'\n');
        for bytes in [corrupt, cut] {
            std::fs::write(&path, &bytes).unwrap();
            for error in [
                read_journal(&path, None).unwrap_err(),
                Journal::resume(&path, 3, None).unwrap_err(),
            ] {
                assert!(
                    matches!(error, RunDirError::JournalLine { line: 2, .. }),
                    "{error}"
                );
                let message = error.to_string();
                assert!(message.contains("j.jsonl line 2"), "{message}");
            }
            // Nothing was cut off.
            assert_eq!(std::fs::read(&path).unwrap(), bytes);
        }
    }

    #[test]
    fn a_line_out_of_sequence_is_corruption_even_last() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("j.jsonl");
        let mut journal = Journal::create(&path).unwrap();
        journal.append(&generation(1)).unwrap();
        journal.append(&generation(3)).unwrap();
        let error = read_journal(&path, None).unwrap_err();
        assert!(
            error.to_string().contains("holds generation 3, expected 2"),
            "{error}"
        );
    }
}
