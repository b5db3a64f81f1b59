//! `checkpoint.json`: the EA's state after the last journalled generation, whether
//! the run is finished, and the SHA-256 of the journal up to it.

use std::path::Path;

use msgs::atomic_file::write_atomically;
use msgs::checksum_file::hex_sha256;
use serde::{Deserialize, Serialize};

use super::error::RunDirError;
use evolution::ea::Checkpoint;

/// The `format` tag of a run checkpoint file.
const FORMAT: &str = "foraging-evolution-checkpoint";
/// The version this build writes: 2 carries the SHA-256 of its content, 3 also that
/// of the journal's lines up to it.
const VERSION: u32 = 3;
/// The versions this build reads (1 without a SHA-256, 2 without the journal's, from
/// before).
const READS: [u32; 3] = [1, 2, 3];

/// The content of `checkpoint.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RunCheckpoint {
    format: String,
    version: u32,
    /// Set once `log.mcap` and `stats.csv` hold every generation of the run.
    pub finished: bool,
    /// The EA at its next, not yet evaluated, generation.
    pub evolution: Checkpoint,
    /// Hex SHA-256 of the journal's lines of every generation before `evolution`'s
    /// (version 3 on; [`super::Journal::sha256`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    journal_sha256: Option<String>,
    /// Hex SHA-256 of the content above as JSON ([`content_sha256`]): a flipped bit
    /// that still parses is found, not resumed from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    sha256: Option<String>,
}

/// The SHA-256 a checkpoint carries: of `[finished, evolution]` as JSON (version 2),
/// with the journal's SHA-256 as a third item (version 3); JSON that reads back bit for
/// bit (floats in their shortest round-trip form).
fn content_sha256(finished: bool, evolution: &Checkpoint, journal_sha256: Option<&str>) -> String {
    let bytes = match journal_sha256 {
        None => serde_json::to_vec(&(finished, evolution)),
        Some(journal) => serde_json::to_vec(&(finished, evolution, journal)),
    };
    hex_sha256(&bytes.expect("a checkpoint serialises"))
}

impl RunCheckpoint {
    /// A checkpoint of an unfinished (`finished` false) or finished run whose journal's
    /// lines so far have the SHA-256 `journal_sha256`.
    pub(crate) fn new(evolution: Checkpoint, finished: bool, journal_sha256: String) -> Self {
        Self {
            format: FORMAT.to_owned(),
            version: VERSION,
            finished,
            sha256: Some(content_sha256(finished, &evolution, Some(&journal_sha256))),
            journal_sha256: Some(journal_sha256),
            evolution,
        }
    }

    /// The SHA-256 of the journal's lines before this checkpoint's generation (none in
    /// a checkpoint of version 1 or 2).
    pub(crate) fn journal_sha256(&self) -> Option<&str> {
        self.journal_sha256.as_deref()
    }

    /// Replaces the checkpoint at `path` atomically.
    pub(crate) fn save(&self, path: &Path) -> Result<(), RunDirError> {
        let bytes = serde_json::to_vec(self).expect("a checkpoint of finite genes serialises");
        write_atomically(path, &bytes).map_err(|source| RunDirError::io(path, source))
    }

    /// Reads the checkpoint at `path`.
    pub(crate) fn load(path: &Path) -> Result<Self, RunDirError> {
        let bytes = std::fs::read(path).map_err(|source| RunDirError::io(path, source))?;
        let checkpoint: Self =
            serde_json::from_slice(&bytes).map_err(|source| RunDirError::Checkpoint {
                path: path.to_owned(),
                reason: source.to_string(),
            })?;
        if checkpoint.format != FORMAT || !READS.contains(&checkpoint.version) {
            return Err(RunDirError::Checkpoint {
                path: path.to_owned(),
                reason: format!(
                    "format {:?} version {}, expected {FORMAT:?} version {}",
                    checkpoint.format,
                    checkpoint.version,
                    READS.map(|v| v.to_string()).join(" or ")
                ),
            });
        }
        let summed = checkpoint.version >= 2;
        let journal_summed = checkpoint.version >= 3;
        match &checkpoint.sha256 {
            None if !summed => {}
            Some(sha)
                if checkpoint.journal_sha256.is_some() == journal_summed
                    && *sha
                        == content_sha256(
                            checkpoint.finished,
                            &checkpoint.evolution,
                            checkpoint.journal_sha256(),
                        ) => {}
            _ => {
                return Err(RunDirError::Checkpoint {
                    path: path.to_owned(),
                    reason: "its content does not match the SHA-256 it carries (a damaged file, or \
                             one changed by hand): the run cannot go on from it; restore its archive \
                             or evolve it again"
                        .to_owned(),
                });
            }
        }
        Ok(checkpoint)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::Behaviour;
    use evolution::ea::{EaParams, Evolution, RunIdentity, RunKey};

    /// A new EA of `population` genomes of `genome_length` genes, for run `run` of
    /// `behaviour` (S* = 1) under `experiment_seed`.
    fn evolution(
        population: u32,
        genome_length: u32,
        behaviour: Behaviour,
        experiment_seed: u64,
        run: u32,
    ) -> Evolution {
        let params = EaParams {
            population,
            genome_length,
            ..EaParams::default()
        };
        let key = RunKey {
            behaviour,
            team_size: 1,
            run,
        };
        Evolution::new(
            params,
            RunIdentity {
                experiment_seed,
                key,
            },
        )
        .unwrap()
    }

    #[test]
    fn a_checkpoint_reads_back_equal() {
        let evolution = evolution(4, 3, Behaviour::Collector, 5, 2);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("checkpoint.json");
        let saved = RunCheckpoint::new(evolution.checkpoint(), true, hex_sha256(b"a journal"));
        saved.save(&path).unwrap();
        assert_eq!(RunCheckpoint::load(&path).unwrap(), saved);
        std::fs::write(&path, b"{\"format\":\"x\"").unwrap();
        assert!(matches!(
            RunCheckpoint::load(&path),
            Err(RunDirError::Checkpoint { .. })
        ));
    }

    #[test]
    fn a_checkpoint_torn_at_any_byte_is_never_taken_for_a_good_one() {
        let evolution = evolution(3, 2, Behaviour::Dropper, 1, 0);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("checkpoint.json");
        RunCheckpoint::new(evolution.checkpoint(), false, hex_sha256(b"a journal"))
            .save(&path)
            .unwrap();
        let whole = std::fs::read(&path).unwrap();
        for cut in 0..whole.len() {
            std::fs::write(&path, &whole[..cut]).unwrap();
            let error = RunCheckpoint::load(&path).unwrap_err();
            assert!(
                matches!(error, RunDirError::Checkpoint { .. }),
                "cut at {cut}: {error}"
            );
            assert!(error.to_string().contains("checkpoint.json"), "{error}");
        }
    }

    #[test]
    fn a_flipped_digit_of_a_checkpoint_is_found_and_versions_1_and_2_still_read() {
        let evolution = evolution(3, 2, Behaviour::Dropper, 1, 0);
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("checkpoint.json");
        let saved = RunCheckpoint::new(evolution.checkpoint(), false, hex_sha256(b"a journal"));
        saved.save(&path).unwrap();
        let whole = std::fs::read_to_string(&path).unwrap();
        // Every digit of the EA's state and of the journal's SHA-256, one at a time,
        // changed to another digit: the file still parses, as another state.
        let evolution_at = whole.find("\"evolution\"").unwrap();
        let sha_at = whole.find("\"sha256\"").unwrap();
        let mut flipped = 0;
        for (at, c) in whole.char_indices() {
            if !(evolution_at..sha_at).contains(&at) || !c.is_ascii_digit() {
                continue;
            }
            let other = if c == '9' { '8' } else { (c as u8 + 1) as char };
            let mut changed = whole.clone();
            changed.replace_range(at..at + 1, &other.to_string());
            std::fs::write(&path, &changed).unwrap();
            match RunCheckpoint::load(&path) {
                Err(RunDirError::Checkpoint { reason, .. }) => {
                    assert!(!reason.is_empty());
                    flipped += 1;
                }
                Err(other) => panic!("at {at}: {other}"),
                // A 17th significant digit may name the same float: the same state.
                Ok(read) => assert_eq!(read, saved, "at {at}: a changed state was read"),
            }
        }
        assert!(flipped > 10, "{flipped} digits");
        // A version 1 checkpoint, without a SHA-256, is read as it is; so is a version
        // 2 one, whose SHA-256 covers no journal.
        let v1 = RunCheckpoint {
            version: 1,
            sha256: None,
            journal_sha256: None,
            ..saved.clone()
        };
        let v2 = RunCheckpoint {
            version: 2,
            sha256: Some(content_sha256(false, &saved.evolution, None)),
            journal_sha256: None,
            ..saved.clone()
        };
        for old in [v1, v2] {
            std::fs::write(&path, serde_json::to_vec(&old).unwrap()).unwrap();
            let read = RunCheckpoint::load(&path).unwrap();
            assert_eq!((read.journal_sha256(), &read), (None, &old));
        }
        // A version 3 one without either SHA-256 is not.
        let unsummed = RunCheckpoint {
            sha256: None,
            ..saved.clone()
        };
        let journal_unsummed = RunCheckpoint {
            sha256: Some(content_sha256(false, &saved.evolution, None)),
            journal_sha256: None,
            ..saved
        };
        for bad in [unsummed, journal_unsummed] {
            std::fs::write(&path, serde_json::to_vec(&bad).unwrap()).unwrap();
            assert!(RunCheckpoint::load(&path).is_err());
        }
    }
}
