//! Evolution of foraging controllers, in process: the EA (MODEL.md §8) and its
//! statistics, experiments as TOML files, the evaluation of a generation, the run
//! directories on disk and their archives, and the runner that carries an
//! experiment's runs out, resumably.
//!
//! Over DDS, a generation is evaluated by `evolution_node`'s worker pool, under
//! [`distributed`]'s rules; this crate has no DDS.
pub mod archive;
pub mod distributed;
pub mod ea;
pub mod evaluation;
pub mod experiment;
pub mod file_lock;
pub mod reevaluation;
pub mod run_dir;
pub mod runner;
pub mod statistics;
