//! Evolution of foraging controllers: the EA (MODEL.md §8) and its statistics,
//! experiments as TOML files, the evaluation of a generation (in process, or the
//! rules by which `evolution_node`'s worker pool hands it to `sim_node` workers over
//! DDS), the layout of an experiment's output directory, and file locks. A library
//! with no DDS; the runs on disk are the `runs` crate's.
pub mod distributed;
pub mod ea;
pub mod evaluation;
pub mod experiment;
pub mod file_lock;
pub mod output_dir;
pub mod statistics;
