//! Evolution of foraging controllers: the EA, experiments, post-evaluation and statistics.
pub mod bags;
pub mod cluster;
pub mod distributed;
pub mod ea;
pub mod evaluation;
pub mod experiment;
pub mod figures;
pub mod pipeline;
pub mod postevaluation;
pub mod reevaluation;
pub mod report;
pub mod runlog;
pub mod runner;
pub mod statistics;
