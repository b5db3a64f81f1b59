//! One evolutionary run from its directory's state to its last generation, and all
//! the runs of an experiment in parallel.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};

use msgs::atomic_file::{remove_temporaries, write_atomically};
use rayon::prelude::*;

use super::error::RunError;
use crate::archive::{ArchivedRun, ArchivedRunError};
use crate::run_dir::{
    self, CHECKPOINT_FILE, CONFIG_FILE, JOURNAL_FILE, Journal, LOG_FILE, RunCheckpoint,
    RunDirError, SNAPSHOT_EVERY, STATS_FILE, config_file_text, lock_all, read_journal, write_log,
};
use evolution::ea::{Evaluator, Evolution, GenerationRecord};
use evolution::evaluation::Workers;
use evolution::experiment::{EvolutionRun, Experiment};
use evolution::output_dir::OutputDir;

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RunOutcome {
    /// The run evolved up to its last generation, starting after `resumed_after`
    /// generations already done (0 for a fresh run).
    Evolved {
        /// Generations found done in the directory.
        resumed_after: u32,
    },
    /// The directory already held the finished run; nothing was done.
    AlreadyFinished,
    /// The directory held the finished run without some of the files it writes
    /// from its journal at its end (`log.mcap`, `stats.csv`: deleted, say); they
    /// were written again from the journal, byte for byte (with `--resume` only).
    Rebuilt,
    /// Another run of the experiment failed, so this one stopped after a generation;
    /// its directory can be resumed.
    Stopped,
}

/// What a run reports as it goes, e.g. to progress bars. Called from the threads
/// that run the generations; the order of calls of different runs is arbitrary.
pub trait Progress: Sync {
    /// The run begins with `evaluated` of its generations already done.
    fn started(&self, run: &EvolutionRun, evaluated: u32);
    /// Generation `stats.generation` of the run was evaluated and recorded.
    fn generation(&self, run: &EvolutionRun, stats: &GenerationRecord);
    /// The run is over.
    fn finished(&self, run: &EvolutionRun, outcome: RunOutcome);
}

/// Reports nothing.
#[derive(Debug, Clone, Copy, Default)]
pub struct SilentProgress;

impl Progress for SilentProgress {
    fn started(&self, _: &EvolutionRun, _: u32) {}
    fn generation(&self, _: &EvolutionRun, _: &GenerationRecord) {}
    fn finished(&self, _: &EvolutionRun, _: RunOutcome) {}
}

/// The files of one run directory.
struct RunFiles {
    dir: PathBuf,
    config: PathBuf,
    journal: PathBuf,
    checkpoint: PathBuf,
}

impl RunFiles {
    fn new(dir: PathBuf) -> Self {
        Self {
            config: dir.join(CONFIG_FILE),
            journal: dir.join(JOURNAL_FILE),
            checkpoint: dir.join(CHECKPOINT_FILE),
            dir,
        }
    }
}

/// A run directory opened for evolution.
enum Opening {
    Finished,
    Rebuilt,
    /// Boxed: the journal carries its SHA-256 state.
    Going {
        evolution: Evolution,
        journal: Box<Journal>,
    },
}

/// Opens `files` for `run`: a new directory is created with its config, an empty
/// journal and the generation-1 checkpoint (the checkpoint's existence marks a run as
/// started, so a kill before it leaves a directory that simply starts again).
fn open(
    files: &RunFiles,
    config: &str,
    experiment: &Experiment,
    run: &EvolutionRun,
    resume: bool,
) -> Result<Opening, RunError> {
    // What a kill in the middle of an atomic write left (the directory is locked).
    let stats = files.dir.join(STATS_FILE);
    for path in [CONFIG_FILE, CHECKPOINT_FILE, LOG_FILE, STATS_FILE]
        .map(|file| files.dir.join(file))
        .into_iter()
        .chain([msgs::checksum_file::checksum_path(&stats)])
    {
        remove_temporaries(&path).map_err(|e| RunDirError::io(&path, e))?;
    }
    // A restored archive of the finished run: nothing to evolve, if it is of this
    // configuration and intact.
    if run_dir::is_archived(&files.dir) {
        return match ArchivedRun::open(&files.dir, experiment, run) {
            Ok(_) => Ok(Opening::Finished),
            Err(ArchivedRunError::ConfigMismatch { .. }) => Err(RunDirError::ConfigMismatch {
                dir: files.dir.clone(),
            }
            .into()),
            Err(error) => Err(error.into()),
        };
    }
    if !files.checkpoint.exists() {
        std::fs::create_dir_all(&files.dir).map_err(|e| RunDirError::io(&files.dir, e))?;
        write_atomically(&files.config, config_file_text(config).as_bytes())
            .map_err(|e| RunDirError::io(&files.config, e))?;
        let journal = Journal::create(&files.journal)?;
        let evolution = Evolution::new(*experiment.ea(), run.identity)?;
        RunCheckpoint::new(evolution.checkpoint(), false, journal.sha256())
            .save(&files.checkpoint)?;
        return Ok(Opening::Going {
            evolution,
            journal: Box::new(journal),
        });
    }
    run_dir::check_config(&files.dir, config)?;
    let checkpoint = RunCheckpoint::load(&files.checkpoint)?;
    if checkpoint.evolution.identity != run.identity
        || checkpoint.evolution.params != *experiment.ea()
    {
        return Err(RunDirError::Checkpoint {
            path: files.checkpoint.clone(),
            reason: "it belongs to another run or other EA parameters".to_owned(),
        }
        .into());
    }
    if checkpoint.finished {
        return finished(files, config, run, resume, checkpoint.journal_sha256());
    }
    if !resume {
        return Err(RunError::NotResumed {
            dir: files.dir.clone(),
        });
    }
    let (journal, _) = Journal::resume(
        &files.journal,
        checkpoint.evolution.generation,
        checkpoint.journal_sha256(),
    )?;
    let evolution = Evolution::restore(checkpoint.evolution)?;
    Ok(Opening::Going {
        evolution,
        journal: Box::new(journal),
    })
}

/// A finished run's directory: as it is if its log and CSV are there; else, with
/// `resume`, those written again from the journal.
///
/// Rebuilding rather than refusing, because the journal is what the run's end
/// wrote them from (`write_snapshot`), and they are a pure function of it, the
/// configuration (checked equal before) and the run's identity: the same bytes,
/// but for the `software` record if another build rebuilds them. The journal must
/// hold every generation of the run, or the files cannot be made whole, and that
/// is refused, and so is one whose SHA-256 is not `journal_sha256`, the final
/// checkpoint's.
fn finished(
    files: &RunFiles,
    config: &str,
    run: &EvolutionRun,
    resume: bool,
    journal_sha256: Option<&str>,
) -> Result<Opening, RunError> {
    let missing = run_dir::missing_results(&files.dir);
    if missing.is_empty() {
        return Ok(Opening::Finished);
    }
    let missing = missing.join(" and ");
    if !resume {
        return Err(RunError::ResultsMissing {
            dir: files.dir.clone(),
            missing,
        });
    }
    // A journal short of generations cannot match the final checkpoint's SHA-256
    // either; its shortness is what to say.
    let generations = match read_journal(&files.journal, journal_sha256) {
        Err(RunDirError::JournalSha256 { generations, .. })
            if generations != run.generations as usize =>
        {
            return Err(RunError::CannotRebuild {
                dir: files.dir.clone(),
                missing,
                journalled: generations,
                generations: run.generations,
            });
        }
        read => read?,
    };
    let journalled = generations.len();
    if journalled != run.generations as usize {
        return Err(RunError::CannotRebuild {
            dir: files.dir.clone(),
            missing,
            journalled,
            generations: run.generations,
        });
    }
    write_log(&files.dir, &run.identity, config, &generations)?;
    Ok(Opening::Rebuilt)
}

/// Rewrites `log.mcap` and `stats.csv` from the journal, as `journal` has written it.
fn write_snapshot(
    files: &RunFiles,
    config: &str,
    run: &EvolutionRun,
    journal: &Journal,
) -> Result<(), RunError> {
    let generations = read_journal(&files.journal, Some(&journal.sha256()))?;
    write_log(&files.dir, &run.identity, config, &generations)?;
    Ok(())
}

/// Carries out `run` of `experiment` in `dir` with `evaluator`: from scratch if the
/// directory has no checkpoint, from its checkpoint if `resume`, not at all if it is
/// finished (or holds the run's archive, [`crate::archive`]). Stops after a generation when `stop` is set.
fn evolve_in(
    dir: PathBuf,
    experiment: &Experiment,
    run: &EvolutionRun,
    evaluator: &(dyn Evaluator + Sync),
    resume: bool,
    progress: &dyn Progress,
    stop: &AtomicBool,
) -> Result<RunOutcome, RunError> {
    let config = experiment.to_toml_string()?;
    let files = RunFiles::new(dir);
    let (mut evolution, mut journal) = match open(&files, &config, experiment, run, resume)? {
        Opening::Finished => {
            progress.finished(run, RunOutcome::AlreadyFinished);
            return Ok(RunOutcome::AlreadyFinished);
        }
        Opening::Rebuilt => {
            progress.finished(run, RunOutcome::Rebuilt);
            return Ok(RunOutcome::Rebuilt);
        }
        Opening::Going { evolution, journal } => (evolution, journal),
    };
    let resumed_after = evolution.generation() - 1;
    progress.started(run, resumed_after);
    while evolution.generation() <= run.generations {
        if stop.load(Ordering::Relaxed) {
            progress.finished(run, RunOutcome::Stopped);
            return Ok(RunOutcome::Stopped);
        }
        let stats = evolution.step(evaluator)?;
        journal.append(&stats)?;
        RunCheckpoint::new(evolution.checkpoint(), false, journal.sha256())
            .save(&files.checkpoint)?;
        if stats.generation.is_multiple_of(SNAPSHOT_EVERY) && stats.generation < run.generations {
            write_snapshot(&files, &config, run, &journal)?;
        }
        progress.generation(run, &stats);
    }
    write_snapshot(&files, &config, run, &journal)?;
    RunCheckpoint::new(evolution.checkpoint(), true, journal.sha256()).save(&files.checkpoint)?;
    let outcome = RunOutcome::Evolved { resumed_after };
    progress.finished(run, outcome);
    Ok(outcome)
}

/// Carries out one run of `experiment` in its run directory with `evaluator` (see
/// [`evolve`]).
pub fn evolve_run(
    experiment: &Experiment,
    run: &EvolutionRun,
    evaluator: &(dyn Evaluator + Sync),
    resume: bool,
    progress: &dyn Progress,
) -> Result<RunOutcome, RunError> {
    let dir = OutputDir::of(experiment).run(run.identity.key);
    let _lock = lock_all([dir.clone()])?;
    evolve_in(
        dir,
        experiment,
        run,
        evaluator,
        resume,
        progress,
        &AtomicBool::new(false),
    )
}

/// Carries out `runs` (of `experiment`) side by side on the current rayon pool, their
/// episodes on `workers`, holding the lock of every run's directory throughout (an
/// error, before anything is written, if another process holds one). A run directory that holds a finished run is skipped; one
/// that holds an unfinished run is continued if `resume`, else an error. When a run
/// fails, the others stop after their current generation, resumable, and the first
/// failure is returned.
pub fn evolve(
    experiment: &Experiment,
    runs: &[EvolutionRun],
    workers: &dyn Workers,
    resume: bool,
    progress: &dyn Progress,
) -> Result<Vec<RunOutcome>, RunError> {
    evolve_until(
        experiment,
        runs,
        workers,
        resume,
        progress,
        &AtomicBool::new(false),
    )
}

/// As [`evolve`], and every run also stops after its current generation once `stop`
/// is set (e.g. by a signal handler: a cluster's warning before preemption or the
/// time limit), leaving its directory resumable; those runs end as
/// [`RunOutcome::Stopped`]. Resumed, they write the bytes of uninterrupted runs. A
/// failing run sets `stop` too (the others stop, and the failure is returned).
pub fn evolve_until(
    experiment: &Experiment,
    runs: &[EvolutionRun],
    workers: &dyn Workers,
    resume: bool,
    progress: &dyn Progress,
    stop: &AtomicBool,
) -> Result<Vec<RunOutcome>, RunError> {
    // Every run's directory is locked before any run starts, and until all are done.
    let _locks = lock_all(runs.iter().map(|run| {
        let id = &run.identity;
        OutputDir::of(experiment).run(id.key)
    }))?;
    let results: Vec<Result<RunOutcome, RunError>> = runs
        .par_iter()
        .with_max_len(1)
        .map(|run| {
            let id = &run.identity;
            let result = workers
                .evaluator(experiment, id)
                .map_err(RunError::from)
                .and_then(|evaluator| {
                    let dir = OutputDir::of(experiment).run(id.key);
                    evolve_in(dir, experiment, run, &*evaluator, resume, progress, stop)
                });
            if result.is_err() {
                stop.store(true, Ordering::Relaxed);
            }
            result.map_err(|error| RunError::Run {
                name: id.key.dir_name(),
                source: Box::new(error),
            })
        })
        .collect();
    results.into_iter().collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run_dir::read_generations;
    use evolution::ea::{EvaluationError, EvaluationRequest, ParallelEvaluator, RunIdentity};
    use evolution::evaluation::{EvaluatorSetupError, Workers, check_over_dds};
    use std::convert::Infallible;
    use std::path::Path;

    /// Three generations of four individuals, genomes of 506 genes, in `dir`.
    fn tiny(dir: &Path) -> Experiment {
        Experiment::from_toml_str(
            &format!(
                "name = \"t\"\nseed = 11\noutput_dir = {:?}\nruns = 2\n[ea]\npopulation = 4\n[behaviours.dropper]\nteam_sizes = [1]\ngenerations = 3\n",
                dir.display()
            ),
            &[],
        )
        .unwrap()
    }

    /// Synthetic fitness: genes above 0.5, fast enough for unit tests.
    fn synthetic(request: &EvaluationRequest) -> Result<f64, Infallible> {
        Ok(request.genome.iter().filter(|&&g| g > 0.5).count() as f64)
    }

    struct Failing;
    impl Evaluator for Failing {
        fn evaluate(&self, _: &[EvaluationRequest<'_>]) -> Result<Vec<f64>, EvaluationError> {
            Err(EvaluationError::Backend("down".into()))
        }
    }

    fn first_run(experiment: &Experiment) -> EvolutionRun {
        experiment.evolution_runs().next().unwrap()
    }

    fn dir_of(experiment: &Experiment) -> PathBuf {
        let id = first_run(experiment).identity;
        OutputDir::of(experiment).run(id.key)
    }

    #[test]
    fn a_run_records_every_generation_and_is_then_skipped() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = tiny(tmp.path());
        let run = first_run(&experiment);
        let evaluator = ParallelEvaluator::new(synthetic);
        let outcome = evolve_run(&experiment, &run, &evaluator, false, &SilentProgress).unwrap();
        assert_eq!(outcome, RunOutcome::Evolved { resumed_after: 0 });
        let dir = dir_of(&experiment);
        let records = read_generations(&dir).unwrap();
        assert_eq!(
            records.iter().map(|r| r.generation).collect::<Vec<_>>(),
            [1, 2, 3]
        );
        assert_eq!(
            std::fs::read_to_string(dir.join(CONFIG_FILE)).unwrap(),
            crate::run_dir::config_file_text(&experiment.to_toml_string().unwrap())
        );
        assert_eq!(
            std::fs::read_to_string(dir.join(STATS_FILE))
                .unwrap()
                .lines()
                .count(),
            4
        );
        // Re-invoked, with or without resume: skipped, nothing rewritten.
        let log = std::fs::read(dir.join(LOG_FILE)).unwrap();
        for resume in [false, true] {
            let again = evolve_run(&experiment, &run, &Failing, resume, &SilentProgress).unwrap();
            assert_eq!(again, RunOutcome::AlreadyFinished);
        }
        assert_eq!(std::fs::read(dir.join(LOG_FILE)).unwrap(), log);
    }

    #[test]
    fn an_unfinished_run_needs_resume_and_then_ends_as_an_uninterrupted_one() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = tiny(tmp.path());
        let run = first_run(&experiment);
        let dir = dir_of(&experiment);
        // A failure in generation 1 leaves a started run.
        assert!(evolve_run(&experiment, &run, &Failing, false, &SilentProgress).is_err());
        assert!(matches!(
            evolve_run(&experiment, &run, &Failing, false, &SilentProgress),
            Err(RunError::NotResumed { .. })
        ));
        let evaluator = ParallelEvaluator::new(synthetic);
        let resumed = evolve_run(&experiment, &run, &evaluator, true, &SilentProgress).unwrap();
        assert_eq!(resumed, RunOutcome::Evolved { resumed_after: 0 });
        let log = std::fs::read(dir.join(LOG_FILE)).unwrap();
        let journal = std::fs::read(dir.join(JOURNAL_FILE)).unwrap();

        let fresh_tmp = tempfile::tempdir().unwrap();
        let fresh = tiny(fresh_tmp.path());
        evolve_run(&fresh, &run, &evaluator, false, &SilentProgress).unwrap();
        let fresh_dir = dir_of(&fresh);
        assert_eq!(
            std::fs::read(fresh_dir.join(JOURNAL_FILE)).unwrap(),
            journal
        );
        // The logs differ only by the config's output_dir: compare the records.
        assert_eq!(
            read_generations(&fresh_dir).unwrap(),
            read_generations(&dir).unwrap()
        );
        assert!(!log.is_empty());
    }

    /// Synthetic fitness for the first `generations` batches, then down.
    struct FailsAfter(std::sync::atomic::AtomicU32);
    impl Evaluator for FailsAfter {
        fn evaluate(
            &self,
            requests: &[EvaluationRequest<'_>],
        ) -> Result<Vec<f64>, EvaluationError> {
            if self.0.fetch_sub(1, Ordering::Relaxed) == 0 {
                return Err(EvaluationError::Backend("down".into()));
            }
            Ok(requests.iter().map(|r| synthetic(r).unwrap()).collect())
        }
    }

    /// `bytes` with the first digit of the first line's best genome changed.
    fn with_a_gene_changed(bytes: &[u8]) -> Vec<u8> {
        let text = std::str::from_utf8(bytes).unwrap();
        let genome = text.find("\"best_genome\":[").unwrap();
        let digit = genome + text[genome..].find(|c: char| c.is_ascii_digit()).unwrap();
        let mut changed = bytes.to_vec();
        changed[digit] = if changed[digit] == b'9' {
            b'8'
        } else {
            changed[digit] + 1
        };
        changed
    }

    fn is_journal_sha256(error: &RunError) -> bool {
        matches!(error, RunError::RunDir(RunDirError::JournalSha256 { .. }))
            && error.to_string().contains("do not match the SHA-256")
    }

    #[test]
    fn a_journal_changed_under_its_checkpoint_is_neither_resumed_nor_cut() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = tiny(tmp.path());
        let run = first_run(&experiment);
        let dir = dir_of(&experiment);
        let two = FailsAfter(2.into());
        assert!(evolve_run(&experiment, &run, &two, false, &SilentProgress).is_err());
        let journal = std::fs::read(dir.join(JOURNAL_FILE)).unwrap();
        assert_eq!(
            read_journal(&dir.join(JOURNAL_FILE), None).unwrap().len(),
            2
        );
        // Another gene of generation 1, still a journal that parses.
        let changed = with_a_gene_changed(&journal);
        std::fs::write(dir.join(JOURNAL_FILE), &changed).unwrap();
        assert_eq!(
            read_journal(&dir.join(JOURNAL_FILE), None).unwrap().len(),
            2
        );
        let evaluator = ParallelEvaluator::new(synthetic);
        let error = evolve_run(&experiment, &run, &evaluator, true, &SilentProgress).unwrap_err();
        assert!(is_journal_sha256(&error), "{error}");
        assert_eq!(std::fs::read(dir.join(JOURNAL_FILE)).unwrap(), changed);
        // The journal as it was: the run goes on, to the bytes of an uninterrupted one.
        std::fs::write(dir.join(JOURNAL_FILE), &journal).unwrap();
        let resumed = evolve_run(&experiment, &run, &evaluator, true, &SilentProgress).unwrap();
        assert_eq!(resumed, RunOutcome::Evolved { resumed_after: 2 });
        let fresh_tmp = tempfile::tempdir().unwrap();
        let fresh = tiny(fresh_tmp.path());
        evolve_run(&fresh, &run, &evaluator, false, &SilentProgress).unwrap();
        assert_eq!(
            std::fs::read(dir_of(&fresh).join(JOURNAL_FILE)).unwrap(),
            std::fs::read(dir.join(JOURNAL_FILE)).unwrap()
        );
    }

    #[test]
    fn a_finished_run_s_log_is_not_rebuilt_from_a_changed_journal() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = tiny(tmp.path());
        let run = first_run(&experiment);
        let dir = dir_of(&experiment);
        let evaluator = ParallelEvaluator::new(synthetic);
        evolve_run(&experiment, &run, &evaluator, false, &SilentProgress).unwrap();
        let log = std::fs::read(dir.join(LOG_FILE)).unwrap();
        let journal = std::fs::read(dir.join(JOURNAL_FILE)).unwrap();
        std::fs::remove_file(dir.join(LOG_FILE)).unwrap();
        std::fs::write(dir.join(JOURNAL_FILE), with_a_gene_changed(&journal)).unwrap();
        let error = evolve_run(&experiment, &run, &evaluator, true, &SilentProgress).unwrap_err();
        assert!(is_journal_sha256(&error), "{error}");
        assert!(!dir.join(LOG_FILE).exists());
        std::fs::write(dir.join(JOURNAL_FILE), &journal).unwrap();
        let rebuilt = evolve_run(&experiment, &run, &evaluator, true, &SilentProgress).unwrap();
        assert_eq!(rebuilt, RunOutcome::Rebuilt);
        assert_eq!(std::fs::read(dir.join(LOG_FILE)).unwrap(), log);
    }

    #[test]
    fn a_run_started_by_another_build_of_the_software_resumes() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = tiny(tmp.path());
        let run = first_run(&experiment);
        assert!(evolve_run(&experiment, &run, &Failing, false, &SilentProgress).is_err());
        let config = dir_of(&experiment).join(CONFIG_FILE);
        let text = std::fs::read_to_string(&config).unwrap();
        assert!(text.contains(msgs::SOFTWARE_VERSION), "{text}");
        let older = text.replace(msgs::SOFTWARE_VERSION, "0.0.9 (commit unknown)");
        std::fs::write(&config, &older).unwrap();
        let evaluator = ParallelEvaluator::new(synthetic);
        let resumed = evolve_run(&experiment, &run, &evaluator, true, &SilentProgress).unwrap();
        assert_eq!(resumed, RunOutcome::Evolved { resumed_after: 0 });
        // config.toml still names the build that started the run.
        assert_eq!(std::fs::read_to_string(&config).unwrap(), older);
    }

    #[test]
    fn another_configuration_is_refused() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = tiny(tmp.path());
        let run = first_run(&experiment);
        assert!(evolve_run(&experiment, &run, &Failing, false, &SilentProgress).is_err());
        let changed = Experiment::from_toml_str(
            &experiment.to_toml_string().unwrap(),
            &["ea.mutation_sigma=0.3".parse().unwrap()],
        )
        .unwrap();
        assert!(matches!(
            evolve_run(&changed, &run, &Failing, true, &SilentProgress),
            Err(RunError::RunDir(RunDirError::ConfigMismatch { .. }))
        ));
    }

    #[test]
    fn a_failing_run_names_itself() {
        let tmp = tempfile::tempdir().unwrap();
        // A setting DDS workers cannot run: workers that refuse it as the DDS
        // worker pool does, before any DDS participant is created.
        struct OverDds;
        impl Workers for OverDds {
            fn evaluator(
                &self,
                experiment: &Experiment,
                _: &RunIdentity,
            ) -> Result<Box<dyn Evaluator + Send + Sync>, EvaluatorSetupError> {
                check_over_dds(experiment)?;
                unreachable!("the experiment asks for a reading the batch cannot carry")
            }
        }
        let experiment = Experiment::from_toml_str(
            &tiny(tmp.path()).to_toml_string().unwrap(),
            &["simulation.slide_rest=\"cache\"".parse().unwrap()],
        )
        .unwrap();
        let runs: Vec<_> = experiment.evolution_runs().collect();
        let error = evolve(&experiment, &runs, &OverDds, false, &SilentProgress).unwrap_err();
        assert!(error.to_string().contains("dropper-s1-run"), "{error}");
        let chain: Vec<String> =
            std::iter::successors(Some(&error as &dyn std::error::Error), |e| e.source())
                .map(ToString::to_string)
                .collect();
        assert!(chain.iter().any(|e| e.contains("slide_rest")), "{chain:?}");
    }
}
