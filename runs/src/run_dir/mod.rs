//! The run directory of one evolutionary run (where it is:
//! [`OutputDir::run`](evolution::output_dir::OutputDir::run)), every file in
//! it, and how each is written and read. The loop that drives a run through them is
//! [`runner`](crate::runner).
//!
//! `<output_dir>/evolution/<behaviour>-s<S*>-run<r>/` (run `r` counted from 0) holds
//!
//! | file | what |
//! |---|---|
//! | `config.toml` | the resolved experiment ([`Experiment::to_toml_string`](evolution::experiment::Experiment::to_toml_string)) under a comment line naming the software that started the run ([`config_file_text`]) |
//! | `log.mcap` | one `foraging_msgs/msg/GenerationStats` per generation on [`msgs::topics::GENERATION`], log time = generation × 1 s; the config as metadata [`EXPERIMENT_METADATA`](controller::evolution_log::EXPERIMENT_METADATA); the software that wrote it as metadata `software` (as every bag) |
//! | `stats.csv` | `generation,best,mean,median,std,best_index`, one row per generation, with `stats.csv.sha256` beside it ([`msgs::checksum_file`]) |
//! | `generations.jsonl` | the journal: one JSON line per evaluated generation, appended and synced as the run goes |
//! | `checkpoint.json` | the EA's state after the last journalled generation and the SHA-256 of the journal up to it, replaced atomically |
//! | `run.lock` | empty; locked by the process evolving or re-evaluating the run ([`LOCK_FILE`]: one process per run directory) |
//! | `reevaluation.csv` | only after `reevaluate`: fresh episodes of sampled generations' best genomes ([`crate::reevaluation`]), replaced atomically, with `reevaluation.csv.sha256` beside it |
//!
//! A run directory may instead hold the compact archive of a finished run
//! (`evolution_node restore`; [`crate::archive`]): `archive.json`
//! ([`ARCHIVE_MANIFEST`]), `config.toml`, `stats.csv`, the best genomes the
//! post-evaluation needs, `reevaluation.csv` if any, and `SHA256SUMS`; no log, journal
//! or checkpoint. [`run_state`] calls it [`RunState::Archived`].
//!
//! `log.mcap` and `stats.csv` are written from the journal alone, atomically, every
//! [`SNAPSHOT_EVERY`] generations and at the end of the run; so a run killed at any
//! moment and resumed writes the same bytes as one never interrupted. A journal's
//! torn last line (a kill in the middle of an append) is ignored and cut off on
//! resume; anything else wrong in it is an error naming the file and line.
//!
//! How far a run is, [`run_state`], is read from its checkpoint alone.

mod checkpoint;
mod config_file;
mod error;
mod journal;
mod layout;
mod lock;
mod log;
mod state;
mod stats_csv;

pub(crate) use checkpoint::RunCheckpoint;
pub use config_file::{
    CONFIG_SOFTWARE_PREFIX, check_config, config_file_text, config_of_file_text, is_of_config,
};
pub use error::RunDirError;
pub(crate) use journal::{Journal, read_journal};
pub use layout::{
    ARCHIVE_MANIFEST, CHECKPOINT_FILE, CONFIG_FILE, JOURNAL_FILE, LOCK_FILE, LOG_FILE, STATS_FILE,
};
pub use lock::{RunLock, lock_all};
pub use log::{best_genome, best_of_run, generation_message, read_generations, write_log};
pub use state::{RunState, is_archived, missing_results, run_state};
pub use stats_csv::{STATS_HEADER, stats_csv};

/// Generations between two rewrites of `log.mcap` and `stats.csv` during a run.
pub const SNAPSHOT_EVERY: u32 = 50;
