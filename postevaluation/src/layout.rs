//! Where the post-evaluation's files go in an experiment's output directory.

use std::path::PathBuf;

use evolution::experiment::Experiment;

/// `<output_dir>/post_evaluation`: the trial table, its parts, the trials' bags and
/// the summary.
pub fn post_evaluation_dir(experiment: &Experiment) -> PathBuf {
    experiment.output_dir().join("post_evaluation")
}

/// `<output_dir>/post_evaluation/parts`, where the parts' tables go.
pub fn parts_dir(experiment: &Experiment) -> PathBuf {
    post_evaluation_dir(experiment).join("parts")
}
