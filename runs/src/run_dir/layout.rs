//! The files of a run's directory (which is [`OutputDir::run`](evolution::output_dir::OutputDir::run)).

/// The resolved experiment.
pub const CONFIG_FILE: &str = "config.toml";
/// The MCAP log of every generation.
pub const LOG_FILE: &str = "log.mcap";
/// The statistics for humans.
pub const STATS_FILE: &str = "stats.csv";
/// The append-only journal of evaluated generations.
pub const JOURNAL_FILE: &str = "generations.jsonl";
/// The EA's state after the last journalled generation.
pub const CHECKPOINT_FILE: &str = "checkpoint.json";
/// The lock file, held by the one process evolving or re-evaluating the run.
pub const LOCK_FILE: &str = "run.lock";
/// The manifest of an archived run ([`crate::archive`]): a run directory holding it
/// is the compact archive of a finished run, not a run being evolved.
pub const ARCHIVE_MANIFEST: &str = "archive.json";
