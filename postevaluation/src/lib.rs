//! Post-evaluation (MODEL.md §9): for every team size S and budget Ẽ, the best
//! genomes a budget buys each strategy, put on the full task for the experiment's
//! trials, with the same trial seeds for both strategies.
//!
//! - [`members`]: which genomes of a [`Strategy`] make up a team;
//! - [`trial_plan`] and [`trial_seed`]: which trials, in which order, with which seeds;
//! - [`post_evaluate`]: runs them all in parallel, deterministically;
//! - [`write_trials`] / [`read_trials`]: the trial table `trials.csv`;
//! - [`TrialBags`] and [`trial_bag_path`]: which trials are recorded to MCAP, and where;
//! - [`Part`]: the post-evaluation split by (S, Ẽ) for separate processes (cluster
//!   jobs), whose tables [`merge_parts`] joins into the same `trials.csv`;
//! - [`BestGenome`]: which genome of a run a budget buys; [`NeededGenomes`]: which
//!   genomes of each run the budgets buy (both the experiment's, named here too);
//! - [`RunArchive`]: where the genomes come from; [`DiskArchive`]: the run
//!   directories on disk;
//! - [`PostEvaluationLock`]: one process writing each of its files at a time.

mod archive;
mod disk;
mod error;
mod lock;
mod members;
mod part;
mod parts;
mod plan;
mod recording;
mod table;
mod team;
mod trials;

pub use archive::{ArchiveError, GenomeRef, RunArchive, RunKey};
pub use disk::DiskArchive;
pub use error::PostEvaluationError;
pub use evolution::ea::trial_seed;
pub use evolution::experiment::{BestGenome, NeededGenomes, Strategy};
pub use evolution::output_dir::{BAGS_DIR, RESULTS_LOCK};
pub use lock::{PART_LOCK_SUFFIX, PostEvaluationLock};
pub use members::members;
pub use part::{Part, PartError, parts};
pub use parts::{merge_parts, write_part};
pub use plan::{TeamKey, Trial, trial_plan};
pub use recording::{RecordPolicy, TrialBags, trial_bag_path, trial_metadata};
pub use table::{TrialRecord, read_trials, write_trials};
pub use team::Team;
pub use trials::{
    TrialProgress, evaluate_trials, full_task_scenario, post_evaluate, post_evaluate_recorded,
    trace_trial,
};
