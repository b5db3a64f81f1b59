//! The run directory of one evolutionary run, and its recordings.
//!
//! `<output_dir>/evolution/<behaviour>-s<S*>-run<r>/` (run `r` counted from 0) holds
//!
//! | file | what |
//! |---|---|
//! | `config.toml` | the resolved experiment ([`Experiment::to_toml_string`](crate::experiment::Experiment::to_toml_string)) under a comment line naming the software that started the run ([`config_file_text`]) |
//! | `log.mcap` | one `foraging_msgs/msg/GenerationStats` per generation on [`msgs::topics::GENERATION`], log time = generation × 1 s; the config as metadata [`EXPERIMENT_METADATA`]; the software that wrote it as metadata `software` (as every bag) |
//! | `stats.csv` | `generation,best,mean,median,std,best_index`, one row per generation |
//! | `generations.jsonl` | the journal: one JSON line per evaluated generation, appended and synced as the run goes |
//! | `checkpoint.json` | the EA's state after the last journalled generation, replaced atomically |
//! | `run.lock` | empty; locked by the process evolving the run ([`crate::runner::LOCK_FILE`]) |
//!
//! `log.mcap` and `stats.csv` are written from the journal alone, atomically, every
//! [`SNAPSHOT_EVERY`] generations and at the end of the run; so a run killed at any
//! moment and resumed writes the same bytes as one never interrupted. A journal's
//! torn last line (a kill in the middle of an append) is ignored and cut off on
//! resume; anything else wrong in it is an error naming the file and line.

mod config_file;
mod error;
mod layout;
mod log;
mod stats_csv;

pub use config_file::{CONFIG_SOFTWARE_PREFIX, config_file_text, config_of_file_text};
pub use error::RunLogError;
pub use layout::{CHECKPOINT_FILE, CONFIG_FILE, JOURNAL_FILE, LOG_FILE, STATS_FILE, run_dir};
pub use log::{
    EXPERIMENT_METADATA, RUN_METADATA, best_genome, best_of_run, generation_message,
    read_generations, write_log,
};
pub use stats_csv::stats_csv;

/// Generations between two rewrites of `log.mcap` and `stats.csv` during a run.
pub const SNAPSHOT_EVERY: u32 = 50;
