//! `checkpoint.json`: the EA's state after the last journalled generation, and
//! whether the run is finished.

use std::path::Path;

use msgs::atomic_file::write_atomically;
use serde::{Deserialize, Serialize};

use super::error::RunDirError;
use crate::ea::Checkpoint;

/// The `format` tag of a run checkpoint file.
const FORMAT: &str = "foraging-evolution-checkpoint";
/// The version this build writes and reads.
const VERSION: u32 = 1;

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
}

impl RunCheckpoint {
    /// A checkpoint of an unfinished (`finished` false) or finished run.
    pub(crate) fn new(evolution: Checkpoint, finished: bool) -> Self {
        Self {
            format: FORMAT.to_owned(),
            version: VERSION,
            finished,
            evolution,
        }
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
        if checkpoint.format != FORMAT || checkpoint.version != VERSION {
            return Err(RunDirError::Checkpoint {
                path: path.to_owned(),
                reason: format!(
                    "format {:?} version {}, expected {FORMAT:?} version {VERSION}",
                    checkpoint.format, checkpoint.version
                ),
            });
        }
        Ok(checkpoint)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ea::{EaParams, Evolution, RunIdentity, RunKey};
    use controller_node::Behaviour;

    #[test]
    fn a_checkpoint_reads_back_equal() {
        let params = EaParams {
            population: 4,
            genome_length: 3,
            ..EaParams::default()
        };
        let identity = RunIdentity {
            experiment_seed: 5,
            key: RunKey {
                behaviour: Behaviour::Collector,
                team_size: 1,
                run: 2,
            },
        };
        let evolution = Evolution::new(params, identity).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("checkpoint.json");
        let saved = RunCheckpoint::new(evolution.checkpoint(), true);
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
        let params = EaParams {
            population: 3,
            genome_length: 2,
            ..EaParams::default()
        };
        let identity = RunIdentity {
            experiment_seed: 1,
            key: RunKey {
                behaviour: Behaviour::Dropper,
                team_size: 1,
                run: 0,
            },
        };
        let evolution = Evolution::new(params, identity).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("checkpoint.json");
        RunCheckpoint::new(evolution.checkpoint(), false)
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
}
