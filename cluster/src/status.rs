//! `evolution_node status`: how far an experiment is, from its output directory alone
//! (with or without a cluster): which runs are finished (and which of them are
//! restored archives, [`runs::archive`]), which partial (to which generation), which
//! not started; which parts of the post-evaluation are done; whether
//! the trial table and the report are written. Every started run is checked against
//! the experiment's configuration, as `evolve` checks it
//! ([`run_dir::check_config`]): a directory evolved with another configuration is an
//! error, not a status.

use std::fmt;
use std::path::{Path, PathBuf};

use evolution::experiment::Experiment;
use evolution::output_dir::OutputDir;
use postevaluation::{Part, parts};
use runs::run_dir::{self, RunState, run_state};
use runs::runner::RunError;

/// One evolutionary run and its state.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RunStatus {
    /// The run directory's name, e.g. `generalist-s2-run0`.
    pub name: String,
    /// E*, the run's generations.
    pub generations: u32,
    /// How far it is.
    pub state: RunState,
    /// For a finished run, the files it wrote from its journal that are not there
    /// (`log.mcap`, `stats.csv`; see [`run_dir::missing_results`]).
    pub missing: Vec<&'static str>,
}

/// One part of the post-evaluation and whether its table is there.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PartStatus {
    /// The part.
    pub part: Part,
    /// Trials in the part.
    pub trials: usize,
    /// Whether its table is written.
    pub done: bool,
}

/// The state of every output of an experiment.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExperimentStatus {
    /// The experiment's name.
    pub name: String,
    /// Every evolutionary run, in the experiment's order.
    pub runs: Vec<RunStatus>,
    /// The parts of the post-evaluation (empty without one).
    pub parts: Vec<PartStatus>,
    /// `trials.csv`, if the experiment post-evaluates, and whether it is written.
    pub trials: Option<(PathBuf, bool)>,
    /// `report.md` and whether it is written.
    pub report: (PathBuf, bool),
}

impl ExperimentStatus {
    /// Reads the state of `experiment`'s outputs from its output directory. Fails on
    /// a checkpoint that cannot be read, and on a started run whose `config.toml` is
    /// not of `experiment`'s configuration ([`RunDirError::ConfigMismatch`](run_dir::RunDirError::ConfigMismatch),
    /// as `evolve` refuses it).
    pub fn read(experiment: &Experiment) -> Result<Self, RunError> {
        let config = experiment.to_toml_string()?;
        let runs = experiment
            .evolution_runs()
            .map(|run| {
                let id = run.identity;
                let dir = OutputDir::of(experiment).run(id.key);
                let state = run_state(&dir)?;
                if state != RunState::NotStarted {
                    run_dir::check_config(&dir, &config)?;
                }
                Ok(RunStatus {
                    name: id.key.dir_name(),
                    generations: run.generations,
                    missing: if state == RunState::Finished {
                        run_dir::missing_results(&dir)
                    } else {
                        Vec::new()
                    },
                    state,
                })
            })
            .collect::<Result<Vec<_>, RunError>>()?;
        // A trial table is done if it is there and matches its checksum; one that
        // does not match is an error, as a run of another configuration is.
        let table_done = |path: &Path| -> Result<bool, RunError> {
            if !path.is_file() {
                return Ok(false);
            }
            msgs::checksum_file::verify(path)?;
            Ok(true)
        };
        let parts = parts(experiment)
            .into_iter()
            .map(|part| {
                Ok(PartStatus {
                    part,
                    trials: part.trials(experiment).len(),
                    done: table_done(&part.table(experiment))?,
                })
            })
            .collect::<Result<Vec<_>, RunError>>()?;
        let paths = OutputDir::of(experiment);
        let trials = match experiment.post_evaluation() {
            Some(_) => Some((paths.trial_table(), table_done(&paths.trial_table())?)),
            None => None,
        };
        let report_done = paths.report().is_file();
        Ok(Self {
            name: experiment.name().to_owned(),
            runs,
            parts,
            trials,
            report: (paths.report(), report_done),
        })
    }

    /// Whether every run is finished with its files, the trial table (if any) and
    /// the report written.
    pub fn complete(&self) -> bool {
        self.runs
            .iter()
            .all(|r| r.state.is_finished() && r.missing.is_empty())
            && self.trials.as_ref().is_none_or(|(_, done)| *done)
            && self.report.1
    }

    /// What is still to do, one line each: runs not finished, parts not done (when the
    /// trial table is not written), the trial table, the report.
    pub fn missing(&self) -> Vec<String> {
        let mut missing: Vec<String> = self
            .runs
            .iter()
            .filter(|r| !r.state.is_finished() || !r.missing.is_empty())
            .map(|r| {
                if r.missing.is_empty() {
                    format!("run {}", r.name)
                } else {
                    format!(
                        "run {}: its {} (evolve --resume writes it again from the run's journal)",
                        r.name,
                        r.missing.join(" and ")
                    )
                }
            })
            .collect();
        if let Some((path, false)) = &self.trials {
            missing.extend(
                self.parts
                    .iter()
                    .filter(|p| !p.done)
                    .map(|p| format!("post-evaluation part {}", p.part)),
            );
            missing.push(format!("trial table {}", path.display()));
        }
        if !self.report.1 {
            missing.push(format!("report {}", self.report.0.display()));
        }
        missing
    }
}

impl fmt::Display for ExperimentStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let count =
            |wanted: fn(&RunState) -> bool| self.runs.iter().filter(|r| wanted(&r.state)).count();
        let archived = count(|s| *s == RunState::Archived);
        let finished = if archived == 0 {
            String::new()
        } else {
            format!(" ({archived} of them archived)")
        };
        writeln!(
            f,
            "{}: {} evolutionary runs: {} finished{finished}, {} partial, {} not started",
            self.name,
            self.runs.len(),
            count(RunState::is_finished),
            count(|s| matches!(s, RunState::Partial { .. })),
            count(|s| *s == RunState::NotStarted),
        )?;
        for run in &self.runs {
            let (state, done) = match run.state {
                RunState::Finished => ("finished", run.generations),
                RunState::Archived => ("archived", run.generations),
                RunState::Partial { generations } => ("partial", generations),
                RunState::NotStarted => ("not started", 0),
            };
            write!(
                f,
                "  {state:<12} {} ({done}/{} generations)",
                run.name, run.generations
            )?;
            if run.missing.is_empty() {
                writeln!(f)?;
            } else {
                writeln!(f, ", but its {} is missing", run.missing.join(" and "))?;
            }
        }
        if let Some((path, done)) = &self.trials {
            if *done {
                writeln!(f, "post-evaluation: done ({})", path.display())?;
            } else {
                writeln!(
                    f,
                    "post-evaluation: {} of {} parts done",
                    self.parts.iter().filter(|p| p.done).count(),
                    self.parts.len()
                )?;
                for part in &self.parts {
                    let state = if part.done { "done" } else { "missing" };
                    writeln!(f, "  {state:<12} {} ({} trials)", part.part, part.trials)?;
                }
            }
        }
        let (path, done) = &self.report;
        writeln!(
            f,
            "report: {} ({})",
            if *done { "written" } else { "missing" },
            path.display()
        )?;
        let missing = self.missing();
        if missing.is_empty() {
            writeln!(f, "complete: nothing missing")
        } else {
            writeln!(f, "missing ({}):", missing.len())?;
            for item in missing {
                writeln!(f, "  {item}")?;
            }
            Ok(())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use evolution::ea::{EvaluationError, EvaluationRequest, Evaluator, ParallelEvaluator};
    use postevaluation::{TrialRecord, write_part};
    use runs::runner::{SilentProgress, evolve_run};
    use std::sync::atomic::{AtomicU32, Ordering};

    fn experiment(dir: &std::path::Path) -> Experiment {
        Experiment::from_toml_str(
            &format!(
                "name = \"st\"\nseed = 9\noutput_dir = {:?}\nruns = 1\n[ea]\npopulation = 4\n[behaviours.generalist]\nteam_sizes = [2]\ngenerations = 4\n[behaviours.dropper]\nteam_sizes = [1]\ngenerations = 2\n[behaviours.collector]\nteam_sizes = [1]\ngenerations = 2\n[post_evaluation]\nteam_sizes = [2]\ntrials = 2\nbudgets = [2, 4]\n",
                dir.display()
            ),
            &[],
        )
        .unwrap()
    }

    /// Synthetic fitness for `generations` generations, then a failure.
    struct FailAfter(AtomicU32);
    impl Evaluator for FailAfter {
        fn evaluate(
            &self,
            requests: &[EvaluationRequest<'_>],
        ) -> Result<Vec<f64>, EvaluationError> {
            if self.0.fetch_sub(1, Ordering::Relaxed) == 0 {
                return Err(EvaluationError::Backend("stopped".into()));
            }
            Ok(requests.iter().map(|r| r.genome[0]).collect())
        }
    }

    #[test]
    fn status_lists_exactly_what_is_missing() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = experiment(tmp.path());
        let runs: Vec<_> = experiment.evolution_runs().collect();
        // generalist: 3 of 4 generations; dropper: finished; collector: not started.
        let partial = FailAfter(AtomicU32::new(3));
        assert!(evolve_run(&experiment, &runs[0], &partial, false, &SilentProgress).is_err());
        let whole = ParallelEvaluator::new(|r: &EvaluationRequest| {
            Ok::<_, std::convert::Infallible>(r.genome[0])
        });
        evolve_run(&experiment, &runs[1], &whole, false, &SilentProgress).unwrap();
        let part: Part = "s2-b4".parse().unwrap();
        let records: Vec<_> = part
            .trials(&experiment)
            .iter()
            .map(|t| TrialRecord::new(t, 1))
            .collect();
        write_part(&experiment, part, &records).unwrap();

        let status = ExperimentStatus::read(&experiment).unwrap();
        let states: Vec<_> = status
            .runs
            .iter()
            .map(|r| (r.name.as_str(), r.state))
            .collect();
        assert_eq!(
            states,
            [
                ("generalist-s2-run0", RunState::Partial { generations: 3 }),
                ("dropper-s1-run0", RunState::Finished),
                ("collector-s1-run0", RunState::NotStarted),
            ]
        );
        let out = tmp.path().display().to_string();
        assert_eq!(
            status.missing(),
            [
                "run generalist-s2-run0".to_owned(),
                "run collector-s1-run0".to_owned(),
                "post-evaluation part s2-b2".to_owned(),
                format!("trial table {out}/post_evaluation/trials.csv"),
                format!("report {out}/report.md"),
            ]
        );
        assert!(!status.complete());
        let text = status.to_string();
        assert!(
            text.contains("partial      generalist-s2-run0 (3/4 generations)"),
            "{text}"
        );
        assert!(
            text.contains("1 finished, 1 partial, 1 not started"),
            "{text}"
        );
        assert!(text.contains("done         s2-b4 (4 trials)"), "{text}");
        assert!(text.contains("missing      s2-b2 (4 trials)"), "{text}");
    }

    #[test]
    fn a_run_of_another_configuration_is_refused_as_evolve_refuses_it() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = experiment(tmp.path());
        let run = experiment.evolution_runs().next().unwrap();
        let whole = ParallelEvaluator::new(|r: &EvaluationRequest| {
            Ok::<_, std::convert::Infallible>(r.genome[0])
        });
        evolve_run(&experiment, &run, &whole, false, &SilentProgress).unwrap();
        ExperimentStatus::read(&experiment).unwrap();
        // The finished 4 generations read as the 8 of this one before.
        let other = Experiment::from_toml_str(
            &experiment.to_toml_string().unwrap(),
            &["behaviours.generalist.generations=8".parse().unwrap()],
        )
        .unwrap();
        let error = ExperimentStatus::read(&other).unwrap_err();
        assert!(
            matches!(
                error,
                RunError::RunDir(run_dir::RunDirError::ConfigMismatch { .. })
            ),
            "{error}"
        );
        let refused = evolve_run(&other, &run, &whole, true, &SilentProgress).unwrap_err();
        assert_eq!(error.to_string(), refused.to_string());
        assert!(
            error
                .to_string()
                .contains("generalist-s2-run0 was started with another configuration"),
            "{error}"
        );
    }
}
