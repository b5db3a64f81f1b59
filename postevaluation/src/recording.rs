//! Post-evaluation bags: which trials are recorded, where each one's bag goes, and
//! what its metadata says (see `docs/BAGS.md`).

use std::collections::BTreeSet;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use simulation::episode::{Scenario, run_episode};
use simulation::trial::{TopicNames, TrialError, TrialMetadata, TrialRecorder, record_trial};

use super::error::PostEvaluationError;
use super::plan::Trial;
use super::team::Team;
use evolution::experiment::Experiment;
use evolution::output_dir::OutputDir;

/// Which post-evaluation trials are recorded to bags.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RecordPolicy {
    /// None: only the trial table.
    None,
    /// Only the trials in which the team delivered nothing (C_target = 0): each is
    /// run, and run again recorded if it failed.
    Failures,
    /// The first trial of every team (trial 0 of each S, strategy, budget and run):
    /// one recording of what each evolved team does, a `trials`-th of the bytes of
    /// [`RecordPolicy::All`] (the default; docs/BAGS.md).
    #[default]
    First,
    /// Every trial.
    All,
}

impl RecordPolicy {
    /// Every policy, in the order `--help` lists them.
    pub const ALL: [RecordPolicy; 4] = [Self::None, Self::Failures, Self::First, Self::All];

    /// The name used on the command line (`--record`).
    pub const fn name(self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Failures => "failures",
            Self::First => "first",
            Self::All => "all",
        }
    }

    /// Whether `trial` is recorded whatever its outcome: every trial under
    /// [`RecordPolicy::All`], the first of each team under [`RecordPolicy::First`].
    fn records_before_running(self, trial: &Trial) -> bool {
        match self {
            RecordPolicy::All => true,
            RecordPolicy::First => trial.trial == 0,
            RecordPolicy::None | RecordPolicy::Failures => false,
        }
    }
}

/// Where and which trials are recorded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TrialBags {
    /// The `bags/` folder.
    pub dir: PathBuf,
    /// Which trials.
    pub policy: RecordPolicy,
}

impl TrialBags {
    /// No recording.
    pub fn none() -> TrialBags {
        TrialBags {
            dir: PathBuf::new(),
            policy: RecordPolicy::None,
        }
    }

    /// The experiment's `<output_dir>/post_evaluation/bags/` with `policy`.
    pub fn of(experiment: &Experiment, policy: RecordPolicy) -> TrialBags {
        TrialBags {
            dir: OutputDir::of(experiment).trial_bags(),
            policy,
        }
    }
}

/// The bag of one trial, under the post-evaluation's `bags/` folder:
/// `S<S>/<strategy>/E<budget>/run<r>-trial<k>.mcap`, e.g.
/// `S8/specialist/E90/run2-trial7.mcap`: found by (S, strategy, Ẽ, run, trial) and
/// played on its own.
pub fn trial_bag_path(bags_dir: &Path, trial: &Trial) -> PathBuf {
    bags_dir
        .join(format!("S{}", trial.team_size))
        .join(trial.strategy.name())
        .join(format!("E{}", trial.budget))
        .join(format!("run{}-trial{}.mcap", trial.run, trial.trial))
}

/// The metadata of `trial`'s bag: scenario, seed, the team's genomes embedded,
/// each robot's role, the trial's identity and where its genomes come from.
pub fn trial_metadata(
    experiment: &Experiment,
    scenario: &Scenario,
    team: &Team,
    trial: &Trial,
) -> TrialMetadata {
    let robots: Vec<_> = team
        .networks
        .iter()
        .zip(team.roles())
        .map(|(network, role)| (network.genes(), role))
        .collect();
    let sources: Vec<String> = team
        .members
        .iter()
        .map(|m| format!("{} generation {}", m.run, m.generation))
        .collect();
    TrialMetadata::new(scenario, trial.seed)
        .with_team(&robots)
        .label("experiment", experiment.name())
        .label("S", trial.team_size)
        .label("strategy", trial.strategy.name())
        .label("budget", trial.budget)
        .label("run", trial.run)
        .label("trial", trial.trial)
        .label("genome_sources", sources.join("; "))
}

/// Runs `trial` with `team` and returns its C_target; records it to its bag as
/// `bags` says.
pub fn run_trial(
    experiment: &Experiment,
    scenario: &Scenario,
    team: &Team,
    trial: &Trial,
    bags: &TrialBags,
) -> Result<u32, PostEvaluationError> {
    let episode_error = |source| PostEvaluationError::episode(trial, source);
    let controllers = team.controllers();
    let path = trial_bag_path(&bags.dir, trial);
    if !bags.policy.records_before_running(trial) {
        let result = run_episode(scenario, trial.seed, &controllers).map_err(episode_error)?;
        if bags.policy != RecordPolicy::Failures || result.deliveries > 0 {
            // Not recorded this time: the bag an earlier post-evaluation recorded
            // for this trial goes, so the folder holds what this policy records.
            if !bags.dir.as_os_str().is_empty() {
                match std::fs::remove_file(&path) {
                    Err(error) if error.kind() != std::io::ErrorKind::NotFound => {
                        return Err(PostEvaluationError::Bag {
                            path,
                            source: TrialError::Bag(error.into()),
                        });
                    }
                    _ => {}
                }
            }
            return Ok(result.deliveries);
        }
    }
    let bag_error = |source| PostEvaluationError::Bag {
        path: path.clone(),
        source,
    };
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|source| PostEvaluationError::Directory {
            path: dir.to_owned(),
            source,
        })?;
    }
    let metadata = trial_metadata(experiment, scenario, team, trial);
    let names = TopicNames::new("/", scenario.robots);
    let io_error = |e: std::io::Error| bag_error(TrialError::Bag(e.into()));
    // Written under a temporary name beside the bag and renamed over it once whole,
    // so a kill or an error during a re-run leaves the bag that was there; a
    // temporary left by a kill is swept by the next post-evaluation
    // ([`remove_temporary_bags`]).
    let temporary = msgs::atomic_file::temporary_beside(&path).map_err(io_error)?;
    let mut recorder = TrialRecorder::new(BufWriter::new(temporary), names, Some(&metadata))
        .map_err(|e| bag_error(TrialError::Bag(e)))?;
    let result = match record_trial(
        scenario,
        trial.seed,
        trial.seed,
        &controllers,
        &mut recorder,
    ) {
        Ok(result) => result,
        Err(TrialError::Episode(source)) => return Err(episode_error(source)),
        Err(other) => return Err(bag_error(other)),
    };
    let temporary = recorder
        .finish()
        .map_err(|e| bag_error(TrialError::Bag(e)))?
        .into_inner()
        .map_err(|e| io_error(e.into_error()))?;
    msgs::atomic_file::persist(temporary, &path).map_err(io_error)?;
    Ok(result.deliveries)
}

/// Whether `name` is a trial bag's file name, `run<r>-trial<k>.mcap`.
fn is_trial_bag_name(name: &str) -> bool {
    let number = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    name.strip_prefix("run")
        .and_then(|n| n.strip_suffix(".mcap"))
        .and_then(|n| n.split_once("-trial"))
        .is_some_and(|(run, trial)| number(run) && number(trial))
}

/// Removes the temporary bags (`.run<r>-trial<k>.mcap.<random>.tmp`) that a killed
/// post-evaluation left in the folders of `plan`'s bags (and nothing else); returns
/// how many. Called before the trials run, under the post-evaluation's lock (for a
/// part, its own folders only: another part may be writing its bags).
pub fn remove_temporary_bags(
    bags_dir: &Path,
    plan: &[Trial],
) -> Result<usize, PostEvaluationError> {
    if bags_dir.as_os_str().is_empty() {
        return Ok(0);
    }
    let folders: BTreeSet<PathBuf> = plan
        .iter()
        .filter_map(|trial| trial_bag_path(bags_dir, trial).parent().map(Path::to_owned))
        .collect();
    let mut removed = 0;
    for folder in folders {
        removed += msgs::atomic_file::remove_temporaries_in(&folder, is_trial_bag_name).map_err(
            |source| PostEvaluationError::Sweep {
                path: folder.clone(),
                source,
            },
        )?;
    }
    Ok(removed)
}

#[cfg(test)]
mod tests {
    use super::*;
    use evolution::experiment::Strategy;

    #[test]
    fn only_trial_bag_names_are_trial_bags() {
        for name in ["run0-trial0.mcap", "run12-trial305.mcap"] {
            assert!(is_trial_bag_name(name), "{name}");
        }
        for name in [
            "run-trial0.mcap",
            "run0-trial.mcap",
            "run0-trial0.mcap.x",
            "log.mcap",
            "run0-trialx.mcap",
            "srun0-trial0.mcap",
        ] {
            assert!(!is_trial_bag_name(name), "{name}");
        }
    }

    #[test]
    fn a_trial_bag_is_named_by_its_identity() {
        let trial = Trial {
            team_size: 8,
            strategy: Strategy::Specialist,
            budget: 90,
            run: 2,
            trial: 7,
            seed: 1,
        };
        assert_eq!(
            trial_bag_path(Path::new("b"), &trial),
            Path::new("b/S8/specialist/E90/run2-trial7.mcap")
        );
    }
}
