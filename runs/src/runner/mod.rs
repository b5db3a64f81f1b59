//! The experiment runner: the loop that drives every evolutionary run of an
//! experiment, side by side on the current rayon pool, each recorded in its run
//! directory (whose files are [`run_dir`](crate::run_dir)'s) and resumable from its
//! last generation after a kill at any moment.
//!
//! Each run directory is locked by the one process carrying it out
//! ([`LOCK_FILE`](crate::run_dir::LOCK_FILE)).
//!
//! A run is a loop over generations: evaluate (the episodes in parallel), append
//! the generation to the journal and sync it, then replace the checkpoint. The log
//! and the CSV are written from the journal only. Every generation is a pure
//! function of the configuration, so the journal's bytes, and with them the log's,
//! do not depend on threads, scheduling or interruptions.

mod error;
mod run;

pub use error::RunError;
pub use run::{Progress, RunOutcome, SilentProgress, evolve, evolve_run, evolve_until};
