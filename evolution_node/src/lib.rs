//! Evolution of foraging controllers: the EA, experiments, post-evaluation and statistics.
#![deny(missing_docs)]
