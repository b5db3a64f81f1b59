//! Experiments as TOML files: what to evolve, how, and how to post-evaluate it.
//!
//! Parsing is in two stages (as ripgrep's flags): the file's TOML tree, with the
//! command line's `--set key.path=value` overrides applied, is deserialised into a
//! raw form that refuses unknown fields, then validated into one [`Experiment`]
//! that the rest of the program trusts. Every error names the field at fault.
//!
//! ```toml
//! name = "small"
//! seed = 2026                   # any u64; from 2^63 on as a string, "9223372036854775808"
//! output_dir = "bags/small"
//! runs = 2                      # independent runs per behaviour and S*
//!
//! [ea]                          # optional; defaults are MODEL.md §8's
//! population = 24
//!
//! [simulation]                  # optional; defaults are MODEL.md §5's
//! substeps_per_tick = 10
//!
//! [behaviours.generalist]       # each behaviour optional, at least one
//! team_sizes = [2]              # S*
//! generations = 40              # E*
//!
//! [behaviours.dropper]
//! team_sizes = [1]
//! generations = 20
//!
//! [behaviours.collector]
//! team_sizes = [1]
//! generations = 20
//!
//! [post_evaluation]             # optional; present = post-evaluate (MODEL.md §9)
//! team_sizes = [2]              # S, even; needs generalists S*=S, specialists S*=S/2
//! budgets = [10, 20, 30, 40]    # Ẽ ≤ generalist E*, Ẽ/2 ≤ specialist E*
//! trials = 5
//! ```
//!
//! The presets are `experiments/paper.toml` (the paper's grid) and
//! `experiments/small.toml` (a quick job).

mod best_genome;
mod error;
mod needed;
mod overrides;
mod paper;
mod raw;
mod seed;
mod settings;
mod simulation;
mod strategy;

pub use best_genome::BestGenome;
pub use error::ExperimentError;
pub use needed::NeededGenomes;
pub use overrides::{NumericKey, Override, OverrideError, numeric_keys};
pub use paper::{PAPER_BUDGETS, PAPER_POST_EVALUATION_TEAM_SIZES, PAPER_TRIALS};
pub use settings::{
    EvolutionPlan, EvolutionRun, Experiment, MAX_POPULATION, MAX_RUNS, MAX_TEAM_SIZE,
    PostEvaluation,
};
pub use simulation::Simulation;
pub use strategy::Strategy;

#[cfg(test)]
mod tests;
