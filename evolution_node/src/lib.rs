//! Evolution of foraging controllers: the EA, experiments, post-evaluation and statistics.
#![deny(missing_docs)]
pub mod distributed;
pub mod ea;
pub mod experiment;
pub mod figures;
pub mod statistics;
