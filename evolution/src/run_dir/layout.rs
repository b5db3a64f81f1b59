//! Where a run's files are.

use std::path::PathBuf;

use crate::ea::RunKey;
use crate::experiment::Experiment;

/// The resolved experiment.
pub const CONFIG_FILE: &str = "config.toml";
/// The MCAP log of every generation.
pub const LOG_FILE: &str = "log.mcap";
/// The statistics for humans.
pub const STATS_FILE: &str = "stats.csv";
/// The append-only journal of evaluated generations.
pub const JOURNAL_FILE: &str = "generations.jsonl";
/// The EA's state after the last journalled generation.
pub const CHECKPOINT_FILE: &str = "checkpoint.json";
/// The lock file, held by the one process evolving or re-evaluating the run.
pub const LOCK_FILE: &str = "run.lock";
/// The manifest of an archived run ([`crate::archive`]): a run directory holding it
/// is the compact archive of a finished run, not a run being evolved.
pub const ARCHIVE_MANIFEST: &str = "archive.json";

/// The directory of `run`: `<output_dir>/evolution/<behaviour>-s<S*>-run<r>`
/// ([`RunKey::dir_name`]).
pub fn path(experiment: &Experiment, run: RunKey) -> PathBuf {
    experiment
        .output_dir()
        .join("evolution")
        .join(run.dir_name())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_layout_is_output_evolution_behaviour_size_run() {
        let experiment = Experiment::from_toml_str(
            "name = \"t\"\nseed = 1\noutput_dir = \"bags/t\"\nruns = 1\n[behaviours.collector]\nteam_sizes = [3]\ngenerations = 2\n",
            &[],
        )
        .unwrap();
        assert_eq!(
            path(
                &experiment,
                RunKey {
                    behaviour: controller::Behaviour::Collector,
                    team_size: 3,
                    run: 4
                }
            ),
            PathBuf::from("bags/t/evolution/collector-s3-run4")
        );
    }
}
