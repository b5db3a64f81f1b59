//! Advisory locks on a lock file (`flock` on Unix, through [`File::try_lock`] and
//! [`File::try_lock_shared`]), so that two processes never write the same files of
//! an output directory: a run's `run.lock` (`run_dir` (`runs::run_dir`)) and the
//! post-evaluation's locks (`postevaluation::PostEvaluationLock`). The lock files are empty
//! and stay; the kernel releases a lock when its process ends, however it ends
//! (`kill -9` included), so a stale lock never blocks a resume.

use std::fs::{File, OpenOptions, TryLockError};
use std::io;
use std::path::Path;

/// How a lock is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Access {
    /// By one holder alone (a writer).
    Exclusive,
    /// By any number of holders at once, none exclusive (readers, or writers of
    /// disjoint files under a common lock).
    Shared,
}

/// A held lock; released when dropped.
#[derive(Debug)]
pub struct FileLock {
    _file: File,
}

impl FileLock {
    /// Takes the lock file `path` with `access`, creating the file and its directory
    /// if need be; `Ok(None)` if another holder's access conflicts with it. (Two
    /// takes in one process conflict as two processes' would.)
    ///
    /// # Errors
    /// The system's error, if the directory or file cannot be created or locked.
    pub fn try_take(path: &Path, access: Access) -> io::Result<Option<Self>> {
        if let Some(dir) = path.parent().filter(|dir| !dir.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir)?;
        }
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(path)?;
        let taken = match access {
            Access::Exclusive => file.try_lock(),
            Access::Shared => file.try_lock_shared(),
        };
        match taken {
            Ok(()) => Ok(Some(Self { _file: file })),
            Err(TryLockError::WouldBlock) => Ok(None),
            Err(TryLockError::Error(error)) => Err(error),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shared_holders_coexist_and_exclude_an_exclusive_one() {
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join("a/b.lock");
        let first = FileLock::try_take(&path, Access::Shared).unwrap().unwrap();
        let second = FileLock::try_take(&path, Access::Shared).unwrap().unwrap();
        assert!(
            FileLock::try_take(&path, Access::Exclusive)
                .unwrap()
                .is_none()
        );
        drop(first);
        assert!(
            FileLock::try_take(&path, Access::Exclusive)
                .unwrap()
                .is_none()
        );
        drop(second);
        let exclusive = FileLock::try_take(&path, Access::Exclusive)
            .unwrap()
            .unwrap();
        assert!(FileLock::try_take(&path, Access::Shared).unwrap().is_none());
        assert!(
            FileLock::try_take(&path, Access::Exclusive)
                .unwrap()
                .is_none()
        );
        drop(exclusive);
        assert!(FileLock::try_take(&path, Access::Shared).unwrap().is_some());
    }
}
