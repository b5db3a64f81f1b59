//! Evolution of foraging controllers: the EA, experiments, post-evaluation and statistics.
//!
//! With the feature `ros2` (on by default), a run can evaluate its generations on
//! `sim_node` workers over DDS ([`distributed`]) and [`bags`] can play and record
//! over DDS; without it everything else works in process ([`features`]).
pub mod archive;
pub mod bags;
pub mod cluster;
pub mod distributed;
pub mod ea;
pub mod evaluation;
pub mod experiment;
pub mod features;
pub mod figures;
mod file_lock;
pub mod pipeline;
pub mod postevaluation;
pub mod reevaluation;
pub mod report;
pub mod run_dir;
pub mod runner;
pub mod statistics;
