//! The experiment file as written: the first of the two parsing stages. Every
//! table refuses unknown fields; defaults are the paper's.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::best_genome::BestGenome;
use super::paper::{PAPER_BUDGETS, PAPER_POST_EVALUATION_TEAM_SIZES, PAPER_TRIALS};
use super::simulation::Simulation;
use crate::ea::EaParams;

/// An experiment file before validation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawExperiment {
    pub name: String,
    /// Any `u64`; from 2^63 on, a string in TOML ([`super::seed`]).
    #[serde(with = "super::seed")]
    pub seed: u64,
    pub output_dir: PathBuf,
    pub runs: u32,
    #[serde(default)]
    pub ea: EaParams,
    #[serde(default)]
    pub simulation: Simulation,
    pub behaviours: RawBehaviours,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub post_evaluation: Option<RawPostEvaluation>,
}

/// Which behaviours are evolved, each with its own plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawBehaviours {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub generalist: Option<RawEvolutionPlan>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dropper: Option<RawEvolutionPlan>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collector: Option<RawEvolutionPlan>,
}

/// The team sizes S* one behaviour is evolved with, and for how many generations E*.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawEvolutionPlan {
    pub team_sizes: Vec<u32>,
    pub generations: u32,
}

/// The post-evaluation of MODEL.md §9.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub(super) struct RawPostEvaluation {
    pub budgets: Vec<u32>,
    pub trials: u32,
    pub team_sizes: Vec<u32>,
    /// Written only when not the default, so earlier runs' configs keep their bytes.
    #[serde(skip_serializing_if = "BestGenome::is_generation")]
    pub best_genome: BestGenome,
}

impl Default for RawPostEvaluation {
    fn default() -> Self {
        Self {
            budgets: PAPER_BUDGETS.to_vec(),
            trials: PAPER_TRIALS,
            team_sizes: PAPER_POST_EVALUATION_TEAM_SIZES.to_vec(),
            best_genome: BestGenome::Generation,
        }
    }
}
