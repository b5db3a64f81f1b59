//! The post-evaluation's locks: one process writing each of its files at a time.
//!
//! A process that writes the whole trial table, the bags of any trial or the report
//! (`run` once evolution is over, `post-evaluate`, `report`) holds
//! [`RESULTS_LOCK`](evolution::output_dir::RESULTS_LOCK) exclusively. One that post-evaluates a part
//! (`post-evaluate --part`, a cluster's array task) holds it shared, and the part's
//! own lock exclusively: parts run side by side, but not beside a whole
//! post-evaluation or a report, and no part twice at once. A process that cannot
//! take its locks refuses to start, before writing anything.

use std::path::Path;

use super::error::PostEvaluationError;
use super::part::Part;
use evolution::experiment::Experiment;
use evolution::file_lock::{Access, FileLock};
use evolution::output_dir::OutputDir;

/// A part's lock is `<output_dir>/post_evaluation/parts/<part><suffix>`, e.g.
/// `parts/s2-b10.lock`.
pub const PART_LOCK_SUFFIX: &str = ".lock";

/// The locks a post-evaluation holds; released when dropped.
#[derive(Debug)]
pub struct PostEvaluationLock {
    _locks: Vec<FileLock>,
}

impl PostEvaluationLock {
    /// For writing the whole trial table, any trial's bag and the report.
    ///
    /// # Errors
    /// [`PostEvaluationError::Locked`] if another process post-evaluates or reports
    /// in this output directory; [`PostEvaluationError::Lock`] on a system error.
    pub fn whole(experiment: &Experiment) -> Result<Self, PostEvaluationError> {
        let lock = take(
            &OutputDir::of(experiment).results_lock(),
            Access::Exclusive,
            "post-evaluating or reporting in this output_dir",
        )?;
        Ok(Self { _locks: vec![lock] })
    }

    /// For post-evaluating `part` alone (its table and its trials' bags).
    ///
    /// # Errors
    /// [`PostEvaluationError::Locked`] if another process post-evaluates the whole
    /// plan, reports, or post-evaluates `part`; [`PostEvaluationError::Lock`] on a
    /// system error.
    pub fn part(experiment: &Experiment, part: Part) -> Result<Self, PostEvaluationError> {
        let common = take(
            &OutputDir::of(experiment).results_lock(),
            Access::Shared,
            "post-evaluating the whole plan or reporting in this output_dir",
        )?;
        let own = take(
            &OutputDir::of(experiment)
                .parts()
                .join(format!("{part}{PART_LOCK_SUFFIX}")),
            Access::Exclusive,
            &format!("post-evaluating part {part}"),
        )?;
        Ok(Self {
            _locks: vec![common, own],
        })
    }
}

fn take(path: &Path, access: Access, holder: &str) -> Result<FileLock, PostEvaluationError> {
    match FileLock::try_take(path, access) {
        Ok(Some(lock)) => Ok(lock),
        Ok(None) => Err(PostEvaluationError::Locked {
            lock: path.to_owned(),
            holder: holder.to_owned(),
        }),
        Err(source) => Err(PostEvaluationError::Lock {
            path: path.to_owned(),
            source,
        }),
    }
}
