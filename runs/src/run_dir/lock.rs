//! `run.lock`: one process writing a run directory at a time.
//!
//! Before it touches any run, a process that evolves runs, or re-evaluates them
//! (`reevaluation.csv`), takes an exclusive lock ([`FileLock`]) on `run.lock` in the
//! directory of every run it is to carry out, and holds the locks until it is done
//! with them all. A second process given one of those runs (e.g. the same experiment
//! started twice on the same `output_dir`) refuses to start, before writing
//! anything, instead of interleaving generations with the first. Processes given
//! disjoint runs of one output directory (a Slurm job array's `--only` tasks) do not
//! conflict.

use std::path::{Path, PathBuf};

use super::error::RunDirError;
use super::layout::LOCK_FILE;
use evolution::file_lock::{Access, FileLock};

/// A held lock on a run directory; released when dropped.
#[derive(Debug)]
pub struct RunLock {
    _lock: FileLock,
}

impl RunLock {
    /// Takes the lock of run directory `dir`, creating the directory if need be;
    /// [`RunDirError::Locked`] if another process holds it.
    pub(crate) fn acquire(dir: &Path) -> Result<Self, RunDirError> {
        let path = dir.join(LOCK_FILE);
        match FileLock::try_take(&path, Access::Exclusive) {
            Ok(Some(lock)) => Ok(Self { _lock: lock }),
            Ok(None) => Err(RunDirError::Locked {
                dir: dir.to_owned(),
                lock: path,
            }),
            Err(source) => Err(RunDirError::io(&path, source)),
        }
    }
}

/// The locks of every directory in `dirs`, taken in order; the first held by another
/// process is the error (and the locks already taken are released).
pub fn lock_all(dirs: impl IntoIterator<Item = PathBuf>) -> Result<Vec<RunLock>, RunDirError> {
    dirs.into_iter().map(|dir| RunLock::acquire(&dir)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_lock_refuses_a_second_holder_until_released() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("a/dropper-s1-run0");
        let first = RunLock::acquire(&dir).unwrap();
        // A second open file description (as another process would have) is refused.
        let error = RunLock::acquire(&dir).unwrap_err();
        assert!(matches!(error, RunDirError::Locked { .. }), "{error}");
        let message = error.to_string();
        assert!(message.contains("dropper-s1-run0"), "{message}");
        assert!(message.contains("another process"), "{message}");
        drop(first);
        RunLock::acquire(&dir).unwrap();
    }

    #[test]
    fn locking_several_fails_on_the_first_held_and_releases_the_rest() {
        let tmp = tempfile::tempdir().unwrap();
        let dirs: Vec<_> = ["r0", "r1", "r2"].map(|r| tmp.path().join(r)).into();
        let held = RunLock::acquire(&dirs[1]).unwrap();
        let error = lock_all(dirs.clone()).unwrap_err();
        assert!(error.to_string().contains("r1"), "{error}");
        // r0 was released when the attempt failed.
        drop(RunLock::acquire(&dirs[0]).unwrap());
        drop(held);
        assert_eq!(lock_all(dirs).unwrap().len(), 3);
    }
}
