//! `evolution_node archive` and `restore` across processes and machines: an
//! experiment run uninterrupted, its finished runs archived, then continued in a fresh
//! directory (another machine with only git) from the archives alone, with the same
//! bytes of every result; corrupt archives, archives of another configuration and
//! unfinished runs refused.

use std::path::{Path, PathBuf};
use std::process::Output;

use crate::support::{evolution_node, files_under};

/// Two runs of each behaviour; generalists to 4 generations, specialists to 2;
/// post-evaluated at two budgets on short episodes.
const EXPERIMENT: &str = r#"
name = "archived"
seed = 17
output_dir = "out"
runs = 2
[ea]
population = 8
[simulation]
episode_seconds = 3
substeps_per_tick = 2
[behaviours.generalist]
team_sizes = [2]
generations = 4
[behaviours.dropper]
team_sizes = [1]
generations = 2
[behaviours.collector]
team_sizes = [1]
generations = 2
[post_evaluation]
team_sizes = [2]
trials = 2
budgets = [2, 4]
"#;

const RUNS: [&str; 6] = [
    "generalist-s2-run0",
    "generalist-s2-run1",
    "dropper-s1-run0",
    "dropper-s1-run1",
    "collector-s1-run0",
    "collector-s1-run1",
];

const REEVALUATE: [&str; 6] = ["reevaluate", "e.toml", "--every", "2", "--episodes", "2"];

fn workspace() -> tempfile::TempDir {
    let dir = tempfile::Builder::new()
        .prefix("archive")
        .tempdir()
        .unwrap();
    std::fs::write(dir.path().join("e.toml"), EXPERIMENT).unwrap();
    dir
}

fn succeeded(output: &Output) -> String {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn failed(output: &Output) -> String {
    assert!(
        !output.status.success(),
        "succeeded: {}",
        String::from_utf8_lossy(&output.stdout)
    );
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Copies every file under `from` to `to` (as git would bring them to another
/// machine).
fn copy_tree(from: &Path, to: &Path) {
    for file in files_under(from) {
        let target = to.join(&file);
        std::fs::create_dir_all(target.parent().unwrap()).unwrap();
        std::fs::copy(from.join(&file), target).unwrap();
    }
}

/// The results of the experiment in `root`: every file of the post-evaluation
/// (no bags: `--record none`), the figures and the report.
fn results(root: &Path) -> Vec<PathBuf> {
    let out = root.join("out");
    let mut files: Vec<PathBuf> = files_under(&out)
        .into_iter()
        .filter(|f| !f.starts_with("evolution") && f.extension().is_none_or(|e| e != "lock"))
        .collect();
    files.sort();
    files
}

fn assert_same_results(a: &Path, b: &Path) {
    let (left, right) = (results(a), results(b));
    assert_eq!(left, right, "the result files differ");
    for name in [
        "post_evaluation/trials.csv",
        "post_evaluation/summary.csv",
        "report.md",
    ] {
        assert!(
            left.contains(&PathBuf::from(name)),
            "{name} missing: {left:?}"
        );
    }
    assert!(left.iter().any(|f| f.starts_with("figures")), "{left:?}");
    for file in &left {
        let (x, y) = (
            std::fs::read(a.join("out").join(file)).unwrap(),
            std::fs::read(b.join("out").join(file)).unwrap(),
        );
        assert!(x == y, "{} differs", file.display());
    }
}

/// The uninterrupted campaign in a fresh workspace: run, re-evaluate, report, then
/// archive into `arch/`.
fn uninterrupted() -> tempfile::TempDir {
    let original = workspace();
    let a = original.path();
    succeeded(&evolution_node(a, &["run", "e.toml", "--record", "none"]));
    succeeded(&evolution_node(a, &REEVALUATE));
    succeeded(&evolution_node(a, &["report", "e.toml"]));
    let out = succeeded(&evolution_node(a, &["archive", "e.toml", "--into", "arch"]));
    for run in RUNS {
        assert!(
            out.contains(&format!("  archived     {run} → arch/{run} (")),
            "{out}"
        );
    }
    original
}

#[test]
fn a_campaign_continued_from_its_archives_alone_gives_the_same_bytes() {
    let original = uninterrupted();
    let a = original.path();
    // Archived again: a no-op.
    let again = succeeded(&evolution_node(a, &["archive", "e.toml", "--into", "arch"]));
    assert!(
        again.contains("  unchanged    generalist-s2-run0 (already archived"),
        "{again}"
    );
    for run in RUNS {
        let size: u64 = files_under(&a.join("arch").join(run))
            .iter()
            .map(|f| {
                std::fs::metadata(a.join("arch").join(run).join(f))
                    .unwrap()
                    .len()
            })
            .sum();
        eprintln!("archive of {run}: {size} bytes");
        assert!(size < 100_000, "{run}: {size} bytes");
    }

    // Another machine: only the experiment file and the archives (without one run,
    // not archived yet when the first machine stopped).
    let fresh = workspace();
    let b = fresh.path();
    copy_tree(&a.join("arch"), &b.join("arch"));
    std::fs::remove_dir_all(b.join("arch/collector-s1-run1")).unwrap();
    let restored = succeeded(&evolution_node(b, &["restore", "e.toml", "--from", "arch"]));
    assert!(
        restored.contains("  restored     generalist-s2-run0 → out/evolution/generalist-s2-run0"),
        "{restored}"
    );
    assert!(
        restored.contains("  not archived collector-s1-run1"),
        "{restored}"
    );
    let status = succeeded(&evolution_node(b, &["status", "e.toml"]));
    assert!(
        status.contains("  archived     generalist-s2-run0 (4/4 generations)"),
        "{status}"
    );
    assert!(
        status.contains("  not started  collector-s1-run1 (0/2 generations)"),
        "{status}"
    );
    assert!(
        status.contains(
            "6 evolutionary runs: 5 finished (5 of them archived), 0 partial, 1 not started"
        ),
        "{status}"
    );

    // evolve --resume evolves the missing run, the same bytes as the first machine's,
    // and leaves the archived ones as they are.
    let before: Vec<_> = RUNS[..5]
        .iter()
        .map(|run| files_under(&b.join("out/evolution").join(run)))
        .collect();
    succeeded(&crate::support::evolution_node(
        b,
        &["evolve", "e.toml", "--resume"],
    ));
    for (run, listed) in RUNS[..5].iter().zip(&before) {
        let dir = b.join("out/evolution").join(run);
        assert!(!dir.join("log.mcap").exists(), "{run} was evolved again");
        let now: Vec<_> = files_under(&dir)
            .into_iter()
            .filter(|f| f.as_os_str() != "run.lock")
            .collect();
        assert_eq!(&now, listed, "{run}");
    }
    for file in [
        "log.mcap",
        "stats.csv",
        "generations.jsonl",
        "checkpoint.json",
        "config.toml",
    ] {
        let path = |root: &Path| root.join("out/evolution/collector-s1-run1").join(file);
        assert!(
            std::fs::read(path(a)).unwrap() == std::fs::read(path(b)).unwrap(),
            "{file} differs"
        );
    }
    // Only the evolved run is re-evaluated; the archived ones bring theirs.
    let reevaluated = succeeded(&evolution_node(
        b,
        &[&REEVALUATE[..], &["--missing"]].concat(),
    ));
    assert!(
        reevaluated.contains("generalist-s2-run0: archived, not re-evaluated"),
        "{reevaluated}"
    );
    assert!(
        reevaluated.contains(": 1 runs re-evaluated"),
        "{reevaluated}"
    );

    // Post-evaluation and report from the restored archives: the same bytes.
    succeeded(&evolution_node(
        b,
        &["post-evaluate", "e.toml", "--record", "none"],
    ));
    assert_same_results(a, b);
    succeeded(&evolution_node(b, &["report", "e.toml"]));
    assert_same_results(a, b);

    // A team extracted from the restored runs: the first machine's genome files.
    for root in [a, b] {
        succeeded(&evolution_node(
            root,
            &[
                "extract-team",
                "e.toml",
                "--team-size",
                "2",
                "--strategy",
                "specialist",
                "--budget",
                "4",
                "-o",
                "team",
            ],
        ));
    }
    let team = files_under(&a.join("team"));
    assert_eq!(team.len(), 2);
    assert_eq!(team, files_under(&b.join("team")));
    for file in team {
        assert!(
            std::fs::read(a.join("team").join(&file)).unwrap()
                == std::fs::read(b.join("team").join(&file)).unwrap()
        );
    }

    // The finished run archived on this machine: the first machine's bytes.
    let archived = succeeded(&evolution_node(b, &["archive", "e.toml", "--into", "arch"]));
    assert!(
        archived.contains("  archived     collector-s1-run1"),
        "{archived}"
    );
    assert!(
        archived.contains("  unchanged    generalist-s2-run0"),
        "{archived}"
    );
    for file in files_under(&a.join("arch")) {
        assert!(
            std::fs::read(a.join("arch").join(&file)).unwrap()
                == std::fs::read(b.join("arch").join(&file)).unwrap(),
            "{} differs",
            file.display()
        );
    }
    assert_eq!(files_under(&a.join("arch")), files_under(&b.join("arch")));
}

#[test]
fn corrupt_foreign_and_unfinished_runs_are_refused() {
    let original = uninterrupted();
    let a = original.path();

    // One flipped bit in an archived genome: restore refuses, naming the file.
    let fresh = workspace();
    let b = fresh.path();
    copy_tree(&a.join("arch"), &b.join("arch"));
    let genome = b.join("arch/generalist-s2-run1/best-g4.json");
    let good = std::fs::read(&genome).unwrap();
    let mut bad = good.clone();
    let middle = bad.len() / 2;
    bad[middle] ^= 0x01;
    std::fs::write(&genome, &bad).unwrap();
    let error = failed(&evolution_node(b, &["restore", "e.toml", "--from", "arch"]));
    assert!(
        error.contains("arch/generalist-s2-run1/best-g4.json does not match its sha256"),
        "{error}"
    );
    // Restored intact, then flipped in the run directory: post-evaluate refuses and
    // writes no results.
    std::fs::write(&genome, &good).unwrap();
    succeeded(&evolution_node(b, &["restore", "e.toml", "--from", "arch"]));
    let restored = b.join("out/evolution/generalist-s2-run1/best-g4.json");
    std::fs::write(&restored, &bad).unwrap();
    let error = failed(&evolution_node(
        b,
        &["post-evaluate", "e.toml", "--record", "none"],
    ));
    assert!(
        error.contains("out/evolution/generalist-s2-run1/best-g4.json does not match its sha256"),
        "{error}"
    );
    assert!(!b.join("out/post_evaluation/trials.csv").exists());
    assert!(!b.join("out/report.md").exists());
    let error = failed(&evolution_node(b, &["evolve", "e.toml", "--resume"]));
    assert!(
        error.contains("best-g4.json does not match its sha256"),
        "{error}"
    );

    // An archive of another configuration: refused by restore.
    let other = workspace();
    let c = other.path();
    copy_tree(&a.join("arch"), &c.join("arch"));
    let error = failed(&evolution_node(
        c,
        &[
            "restore",
            "e.toml",
            "--from",
            "arch",
            "--set",
            "ea.mutation_sigma=0.3",
        ],
    ));
    assert!(
        error.contains("was archived from another configuration"),
        "{error}"
    );
    assert!(!c.join("out").exists());

    // Unfinished runs are not archived: only the droppers are evolved here.
    let partial = workspace();
    let d = partial.path();
    succeeded(&evolution_node(
        d,
        &["evolve", "e.toml", "--only", "dropper"],
    ));
    let out = succeeded(&evolution_node(d, &["archive", "e.toml", "--into", "arch"]));
    assert!(
        out.contains("  skipped      generalist-s2-run0 (not finished: not started)"),
        "{out}"
    );
    assert!(out.contains("  archived     dropper-s1-run1"), "{out}");
    let archived: Vec<_> = std::fs::read_dir(d.join("arch"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let mut archived = archived;
    archived.sort();
    assert_eq!(archived, ["dropper-s1-run0", "dropper-s1-run1"]);
    // A differing archive is never overwritten: the first machine's dropper archive
    // against this one's of another seed.
    let e = tempfile::Builder::new()
        .prefix("archive")
        .tempdir()
        .unwrap();
    std::fs::write(
        e.path().join("e.toml"),
        EXPERIMENT.replace("seed = 17", "seed = 18"),
    )
    .unwrap();
    succeeded(&evolution_node(
        e.path(),
        &["evolve", "e.toml", "--only", "dropper"],
    ));
    copy_tree(
        &a.join("arch/dropper-s1-run0"),
        &e.path().join("arch/dropper-s1-run0"),
    );
    let error = failed(&evolution_node(
        e.path(),
        &["archive", "e.toml", "--into", "arch"],
    ));
    assert!(
        error.contains("arch/dropper-s1-run0 already holds an archive of this run that differs"),
        "{error}"
    );
    assert_eq!(
        std::fs::read(e.path().join("arch/dropper-s1-run0/best-g2.json")).unwrap(),
        std::fs::read(a.join("arch/dropper-s1-run0/best-g2.json")).unwrap()
    );
}
