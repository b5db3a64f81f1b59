//! The layout of an experiment's output directory (`output_dir` of the experiment
//! file): every path under it that the runs, the post-evaluation, the report and the
//! cluster scripts write, named in one place.
//!
//! | path under `output_dir` | what |
//! |---|---|
//! | `evolution/<behaviour>-s<S*>-run<r>/` | an evolutionary run's directory (`runs::run_dir`) |
//! | `post_evaluation/trials.csv` | the trial table |
//! | `post_evaluation/summary.csv` | the statistics |
//! | `post_evaluation/parts/` | the tables (and locks) of the post-evaluation's parts |
//! | `post_evaluation/bags/` | the trials' bags |
//! | `figures/` | the figures |
//! | `report.md` | the report |
//! | `results.lock` | the lock on what follows evolution |
//! | `slurm/` | the cluster's batch scripts and their logs |

use std::path::{Path, PathBuf};

use crate::ea::RunKey;
use crate::experiment::Experiment;

/// The folder of the trials' bags, inside `post_evaluation/`.
pub const BAGS_DIR: &str = "bags";

/// The lock on what follows evolution (the trial table, the trials' bags, the
/// statistics, figures and report), at the top of the output directory.
pub const RESULTS_LOCK: &str = "results.lock";

/// An experiment's output directory, and where each of its files goes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutputDir {
    root: PathBuf,
}

impl OutputDir {
    /// The output directory of `experiment`.
    pub fn of(experiment: &Experiment) -> Self {
        Self {
            root: experiment.output_dir().to_owned(),
        }
    }

    /// The directory itself.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// `evolution/`: one directory per evolutionary run.
    pub fn evolution(&self) -> PathBuf {
        self.root.join("evolution")
    }

    /// `evolution/<behaviour>-s<S*>-run<r>` ([`RunKey::dir_name`]): the directory of
    /// `run`.
    pub fn run(&self, run: RunKey) -> PathBuf {
        self.evolution().join(run.dir_name())
    }

    /// `post_evaluation/`: the trial table, its parts, the trials' bags and the
    /// statistics.
    pub fn post_evaluation(&self) -> PathBuf {
        self.root.join("post_evaluation")
    }

    /// `post_evaluation/trials.csv`.
    pub fn trial_table(&self) -> PathBuf {
        self.post_evaluation().join("trials.csv")
    }

    /// `post_evaluation/summary.csv`.
    pub fn summary(&self) -> PathBuf {
        self.post_evaluation().join("summary.csv")
    }

    /// `post_evaluation/parts/`.
    pub fn parts(&self) -> PathBuf {
        self.post_evaluation().join("parts")
    }

    /// `post_evaluation/bags/` ([`BAGS_DIR`]).
    pub fn trial_bags(&self) -> PathBuf {
        self.post_evaluation().join(BAGS_DIR)
    }

    /// `figures/`.
    pub fn figures(&self) -> PathBuf {
        self.root.join("figures")
    }

    /// `report.md`.
    pub fn report(&self) -> PathBuf {
        self.root.join("report.md")
    }

    /// `results.lock` ([`RESULTS_LOCK`]).
    pub fn results_lock(&self) -> PathBuf {
        self.root.join(RESULTS_LOCK)
    }

    /// `slurm/`.
    pub fn slurm(&self) -> PathBuf {
        self.root.join("slurm")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_is_under_the_output_dir_as_the_table_says() {
        let experiment = Experiment::from_toml_str(
            "name = \"t\"\nseed = 1\noutput_dir = \"bags/t\"\nruns = 1\n[behaviours.collector]\nteam_sizes = [3]\ngenerations = 2\n",
            &[],
        )
        .unwrap();
        let out = OutputDir::of(&experiment);
        let run = RunKey {
            behaviour: controller::Behaviour::Collector,
            team_size: 3,
            run: 4,
        };
        let paths = [
            out.run(run),
            out.trial_table(),
            out.summary(),
            out.parts(),
            out.trial_bags(),
            out.figures(),
            out.report(),
            out.results_lock(),
            out.slurm(),
        ];
        let expected = [
            "bags/t/evolution/collector-s3-run4",
            "bags/t/post_evaluation/trials.csv",
            "bags/t/post_evaluation/summary.csv",
            "bags/t/post_evaluation/parts",
            "bags/t/post_evaluation/bags",
            "bags/t/figures",
            "bags/t/report.md",
            "bags/t/results.lock",
            "bags/t/slurm",
        ];
        assert_eq!(paths.map(PathBuf::from), expected.map(PathBuf::from));
    }
}
