//! The archive end to end in process: runs evolved with a synthetic fitness, archived,
//! restored into an emptied output directory, and read as the runs themselves.

use std::path::Path;
use std::sync::atomic::{AtomicU32, Ordering};

use msgs::checksum_file::hex_sha256;

use evolution::ea::{EvaluationError, EvaluationRequest, Evaluator, ParallelEvaluator};
use evolution::experiment::Experiment;
use evolution::output_dir::OutputDir;
use postevaluation::{DiskArchive, GenomeRef, RunArchive, RunKey};
use runs::archive::*;
use runs::reevaluation::{self, ReevaluatedGeneration};
use runs::run_dir::{RunState, run_state};
use runs::runner::{RunError, RunOutcome, SilentProgress, evolve_run};

fn configured(dir: &Path, overrides: &[&str]) -> Experiment {
    let overrides: Vec<_> = overrides.iter().map(|o| o.parse().unwrap()).collect();
    Experiment::from_toml_str(
        &format!(
            "name = \"ar\"\nseed = 9\noutput_dir = {:?}\nruns = 1\n[ea]\npopulation = 4\n[behaviours.generalist]\nteam_sizes = [2]\ngenerations = 6\n[behaviours.dropper]\nteam_sizes = [1]\ngenerations = 3\n[behaviours.collector]\nteam_sizes = [1]\ngenerations = 3\n[post_evaluation]\nteam_sizes = [2]\ntrials = 2\nbudgets = [2, 6]\n",
            dir.join("out").display()
        ),
        &overrides,
    )
    .unwrap()
}

/// A fitness of the first gene: deterministic and cheap.
fn fitness(request: &EvaluationRequest) -> Result<f64, std::convert::Infallible> {
    Ok(request.genome[0])
}

/// Synthetic fitness for `generations` generations, then a failure.
struct FailAfter(AtomicU32);
impl Evaluator for FailAfter {
    fn evaluate(&self, requests: &[EvaluationRequest<'_>]) -> Result<Vec<f64>, EvaluationError> {
        if self.0.fetch_sub(1, Ordering::Relaxed) == 0 {
            return Err(EvaluationError::Backend("stopped".into()));
        }
        Ok(requests.iter().map(|r| r.genome[0]).collect())
    }
}

/// Evolves the generalist and dropper runs to the end and the collector to 1 of 3
/// generations; re-evaluation tables (made up) for the generalist.
fn evolved(dir: &Path) -> Experiment {
    let experiment = configured(dir, &[]);
    let runs: Vec<_> = experiment.evolution_runs().collect();
    let whole = ParallelEvaluator::new(fitness);
    for run in &runs[..2] {
        evolve_run(&experiment, run, &whole, false, &SilentProgress).unwrap();
    }
    let partial = FailAfter(AtomicU32::new(1));
    assert!(evolve_run(&experiment, &runs[2], &partial, false, &SilentProgress).is_err());
    let rows = vec![ReevaluatedGeneration {
        generation: 6,
        logged_best: 1.0,
        fitness: vec![0.5, 0.25],
    }];
    reevaluation::write(&OutputDir::of(&experiment).run(runs[0].identity.key), &rows).unwrap();
    experiment
}

fn key(experiment: &Experiment, index: usize) -> RunKey {
    experiment.evolution_runs().nth(index).unwrap().identity.key
}

/// What post-evaluation and report read of the finished runs through `archive`.
type Read = Vec<(Vec<f64>, Vec<Vec<f64>>, Option<Vec<ReevaluatedGeneration>>)>;

fn read_through(experiment: &Experiment, archive: &DiskArchive, generations: &[&[u32]]) -> Read {
    (0..2)
        .map(|i| {
            let run = key(experiment, i);
            let genomes = generations[i]
                .iter()
                .map(|&generation| {
                    archive
                        .best_genome(&GenomeRef { run, generation })
                        .unwrap()
                        .genes()
                        .to_vec()
                })
                .collect();
            (
                archive.best_fitness(&run).unwrap(),
                genomes,
                archive.reevaluation(&run).unwrap(),
            )
        })
        .collect()
}

#[test]
fn finished_runs_are_archived_restored_and_read_as_the_runs_themselves() {
    let tmp = tempfile::tempdir().unwrap();
    let experiment = evolved(tmp.path());
    let into = tmp.path().join("archives");
    let lines = archive_experiment(&experiment, &into).unwrap();
    let text: Vec<String> = lines.iter().map(ToString::to_string).collect();
    assert!(
        text[0].starts_with("  archived     generalist-s2-run0 → "),
        "{text:?}"
    );
    assert!(
        text[1].starts_with("  archived     dropper-s1-run0 → "),
        "{text:?}"
    );
    assert_eq!(
        text[2],
        "  skipped      collector-s1-run0 (not finished: partial, 1/3 generations)"
    );
    assert!(!into.join("collector-s1-run0").exists());
    // The generalist: genomes of generations 2 and 6 (the budgets); the dropper: 1
    // and 3 (budgets / 2).
    let listing = |run: &str| {
        let mut names: Vec<String> = std::fs::read_dir(into.join(run))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        names.sort();
        names
    };
    assert_eq!(
        listing("generalist-s2-run0"),
        [
            "SHA256SUMS",
            "archive.json",
            "best-g2.json",
            "best-g6.json",
            "config.toml",
            "reevaluation.csv",
            "stats.csv"
        ]
    );
    assert_eq!(
        listing("dropper-s1-run0"),
        [
            "SHA256SUMS",
            "archive.json",
            "best-g1.json",
            "best-g3.json",
            "config.toml",
            "stats.csv"
        ]
    );
    // sha256sum's format.
    let sums = std::fs::read_to_string(into.join("dropper-s1-run0/SHA256SUMS")).unwrap();
    let config = std::fs::read(into.join("dropper-s1-run0/config.toml")).unwrap();
    assert!(
        sums.contains(&format!("{}  config.toml\n", hex_sha256(&config))),
        "{sums}"
    );
    // A genome file the controller reads, without software.
    let genome =
        controller::GenomeFile::load(into.join("generalist-s2-run0/best-g6.json")).unwrap();
    assert_eq!(genome.generation, 6);
    let live = DiskArchive::new(&experiment);
    let before = read_through(&experiment, &live, &[&[2, 6], &[1, 3]]);
    // Generation 1 of the generalist is read from the log here, not from an archive.
    assert!(
        live.best_genome(&GenomeRef {
            run: key(&experiment, 0),
            generation: 1
        })
        .is_ok()
    );

    // Archived again: nothing written, the same bytes.
    let again = archive_experiment(&experiment, &into).unwrap();
    assert!(
        again[0]
            .to_string()
            .starts_with("  unchanged    generalist-s2-run0"),
        "{}",
        again[0]
    );

    // A fresh output directory with the archives restored.
    std::fs::remove_dir_all(tmp.path().join("out")).unwrap();
    let restored = restore_experiment(&experiment, &into).unwrap();
    let text: Vec<String> = restored.iter().map(ToString::to_string).collect();
    assert!(
        text[0].starts_with("  restored     generalist-s2-run0 → "),
        "{text:?}"
    );
    assert_eq!(
        text[2],
        "  not archived collector-s1-run0 (`evolve` evolves it)"
    );
    let dir = OutputDir::of(&experiment).run(key(&experiment, 0));
    assert_eq!(run_state(&dir).unwrap(), RunState::Archived);
    let archived = DiskArchive::new(&experiment);
    let after = read_through(&experiment, &archived, &[&[2, 6], &[1, 3]]);
    assert_eq!(after, before);
    assert!(after[0].2.is_some());
    // Generation 1 of the generalist is not in the archive: an error saying so.
    let error = archived
        .best_genome(&GenomeRef {
            run: key(&experiment, 0),
            generation: 1,
        })
        .unwrap_err();
    let chain = format!("{error}: {}", std::error::Error::source(&error).unwrap());
    assert!(chain.contains("generation 1 is not archived"), "{chain}");

    // Restored again: unchanged. Archived from the restored directories: unchanged.
    let again = restore_experiment(&experiment, &into).unwrap();
    assert!(
        again[0]
            .to_string()
            .starts_with("  unchanged    generalist-s2-run0"),
        "{}",
        again[0]
    );
    let again = archive_experiment(&experiment, &into).unwrap();
    assert!(
        again[1]
            .to_string()
            .starts_with("  unchanged    dropper-s1-run0"),
        "{}",
        again[1]
    );

    // evolve skips an archived run, whatever its evaluator.
    let run = experiment.evolution_runs().next().unwrap();
    let failing = FailAfter(AtomicU32::new(0));
    assert_eq!(
        evolve_run(&experiment, &run, &failing, true, &SilentProgress).unwrap(),
        RunOutcome::AlreadyFinished
    );
    let status = cluster::ExperimentStatus::read(&experiment)
        .unwrap()
        .to_string();
    assert!(
        status.contains("archived     generalist-s2-run0 (6/6 generations)"),
        "{status}"
    );
    assert!(
        status.contains("2 finished (2 of them archived), 0 partial, 1 not started"),
        "{status}"
    );
}

#[test]
fn a_differing_archive_is_an_error_and_left_as_it_is() {
    let tmp = tempfile::tempdir().unwrap();
    let experiment = evolved(tmp.path());
    let into = tmp.path().join("archives");
    archive_experiment(&experiment, &into).unwrap();
    // The run re-evaluated differently after it was archived.
    let dir = OutputDir::of(&experiment).run(key(&experiment, 0));
    let rows = vec![ReevaluatedGeneration {
        generation: 6,
        logged_best: 1.0,
        fitness: vec![0.75],
    }];
    reevaluation::write(&dir, &rows).unwrap();
    let archived = into.join("generalist-s2-run0/reevaluation.csv");
    let before = std::fs::read(&archived).unwrap();
    let error = archive_experiment(&experiment, &into).unwrap_err();
    assert!(matches!(error, ArchivedRunError::Differs { .. }), "{error}");
    let message = error.to_string();
    assert!(
        message.contains("generalist-s2-run0") && message.contains("reevaluation.csv differs"),
        "{message}"
    );
    assert_eq!(std::fs::read(&archived).unwrap(), before);
    // Restoring it over the finished run that differs is refused as well.
    let error = restore_experiment(&experiment, &into).unwrap_err();
    assert!(matches!(error, ArchivedRunError::Differs { .. }), "{error}");
}

#[test]
fn a_changed_byte_in_any_archived_file_is_refused_naming_it() {
    let tmp = tempfile::tempdir().unwrap();
    let experiment = evolved(tmp.path());
    let into = tmp.path().join("archives");
    archive_experiment(&experiment, &into).unwrap();
    std::fs::remove_dir_all(tmp.path().join("out")).unwrap();
    restore_experiment(&experiment, &into).unwrap();
    let run = key(&experiment, 0);
    let dir = OutputDir::of(&experiment).run(run);
    let names: Vec<String> = ArchiveContents::read(&dir)
        .unwrap()
        .files()
        .keys()
        .cloned()
        .collect();
    assert_eq!(names.len(), 6);
    for name in &names {
        let path = dir.join(name);
        let source = into.join("generalist-s2-run0").join(name);
        let whole = std::fs::read(&path).unwrap();
        let mut flipped = whole.clone();
        let middle = flipped.len() / 2;
        flipped[middle] ^= 1;
        std::fs::write(&path, &flipped).unwrap();
        std::fs::write(&source, &flipped).unwrap();
        // Post-evaluation and report read nothing of it.
        let error = DiskArchive::new(&experiment)
            .best_fitness(&run)
            .unwrap_err();
        let why = std::error::Error::source(&error).unwrap().to_string();
        assert!(
            why.contains(&format!("{name} does not match its sha256")),
            "{why}"
        );
        // Neither does restore from it, nor evolve.
        let error = restore_experiment(&experiment, &into).unwrap_err();
        assert!(
            matches!(error, ArchivedRunError::Checksum { .. }),
            "{name}: {error}"
        );
        let evolution_run = experiment.evolution_runs().next().unwrap();
        let failing = FailAfter(AtomicU32::new(0));
        let error =
            evolve_run(&experiment, &evolution_run, &failing, true, &SilentProgress).unwrap_err();
        assert!(error.to_string().contains(name.as_str()), "{error}");
        std::fs::write(&path, &whole).unwrap();
        std::fs::write(&source, &whole).unwrap();
    }
    DiskArchive::new(&experiment).best_fitness(&run).unwrap();
}

#[test]
fn an_archive_of_another_configuration_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let experiment = evolved(tmp.path());
    let into = tmp.path().join("archives");
    archive_experiment(&experiment, &into).unwrap();
    std::fs::remove_dir_all(tmp.path().join("out")).unwrap();
    let other = configured(tmp.path(), &["ea.mutation_sigma=0.3"]);
    let error = restore_experiment(&other, &into).unwrap_err();
    assert!(
        matches!(error, ArchivedRunError::ConfigMismatch { .. }),
        "{error}"
    );
    assert!(
        error.to_string().contains("another configuration"),
        "{error}"
    );
    assert!(!tmp.path().join("out").exists());
    // Restored for the right experiment, it is refused to the other one's evolve
    // and post-evaluation.
    restore_experiment(&experiment, &into).unwrap();
    let run = other.evolution_runs().next().unwrap();
    let failing = FailAfter(AtomicU32::new(0));
    assert!(matches!(
        evolve_run(&other, &run, &failing, true, &SilentProgress),
        Err(RunError::RunDir(
            runs::run_dir::RunDirError::ConfigMismatch { .. }
        ))
    ));
    let error = DiskArchive::new(&other)
        .best_fitness(&key(&other, 0))
        .unwrap_err();
    let source = std::error::Error::source(&error).unwrap().to_string();
    assert!(source.contains("another configuration"), "{source}");
}

#[test]
fn restoring_over_an_unfinished_run_of_its_own_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let experiment = evolved(tmp.path());
    let into = tmp.path().join("archives");
    archive_experiment(&experiment, &into).unwrap();
    // The dropper's directory now holds a partial run.
    let dropper = experiment.evolution_runs().nth(1).unwrap();
    let dir = OutputDir::of(&experiment).run(dropper.identity.key);
    std::fs::remove_dir_all(&dir).unwrap();
    let partial = FailAfter(AtomicU32::new(2));
    assert!(evolve_run(&experiment, &dropper, &partial, false, &SilentProgress).is_err());
    let error = restore_experiment(&experiment, &into).unwrap_err();
    assert!(
        matches!(error, ArchivedRunError::Occupied { .. }),
        "{error}"
    );
    assert!(
        error.to_string().contains("partial, 2/3 generations"),
        "{error}"
    );
    assert_eq!(
        run_state(&dir).unwrap(),
        RunState::Partial { generations: 2 }
    );
}
