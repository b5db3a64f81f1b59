//! On-disk faults, done for real with the binary (docs/RELIABILITY.md): the evolution
//! node killed with SIGKILL inside its checkpoint, journal and log writes, again and
//! again, then resumed, writes the bytes of an uninterrupted run and never takes a torn
//! checkpoint or journal line for a good one; and a second evolution node (or a
//! re-evaluation) on the same runs, and a second post-evaluation or report on the same
//! output directory, refuse to start while the first goes on undisturbed.
//!
//! The kills use the test hook `FORAGING_KILL_AT=<point>:<n>` (`msgs::kill_point`):
//! the process SIGKILLs itself at the n-th arrival at a named write point, so every
//! kill lands at a chosen moment of a chosen write, not by timing.

use std::os::unix::process::ExitStatusExt;
use std::path::Path;
use std::process::Command;

use crate::support::{
    POST_EVALUATE_EVERY_TRIAL, RUNS, WITH_BAGS, assert_same_run_dirs, bags_under, evolution_node,
    evolve, journalled, listing, run_to_end, signal, spawn_evolution_node, workspace,
};

/// Write points and arrivals, in the order the killed processes meet them; each
/// process resumes what the one before left. The arrivals count within one process.
const KILLS: [(&str, u32); 14] = [
    // The very start: config.toml renamed into place, its directory not yet synced.
    ("after-rename@config.toml", 1),
    // Checkpoint writes: half the temporary file, the file whole before its rename,
    // renamed before the directory sync.
    ("temp-half@checkpoint.json", 3),
    ("before-rename@checkpoint.json", 5),
    ("after-rename@checkpoint.json", 6),
    // Journal appends: half a line on disk, and a whole line before its checkpoint.
    ("line-half@generations.jsonl", 2),
    ("after-line@generations.jsonl", 4),
    ("line-half@generations.jsonl", 7),
    ("temp-half@checkpoint.json", 9),
    ("line-half@generations.jsonl", 1),
    ("line-half@generations.jsonl", 3),
    // The log (MCAP chunks and all) and the CSV written at a run's end.
    ("temp-half@log.mcap", 1),
    ("before-rename@log.mcap", 1),
    ("after-rename@log.mcap", 2),
    ("temp-half@stats.csv", 1),
];

/// Runs `evolve --resume` with the hook armed at `point`:`n`; asserts the process
/// died of SIGKILL there.
fn killed_at(dir: &Path, point: &str, n: u32) {
    let output = evolve(dir, &["--threads", "2", "--resume"])
        .env("FORAGING_KILL_AT", format!("{point}:{n}"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(
        output.status.signal(),
        Some(9),
        "{point}:{n} did not kill the process ({:?}): {stderr}",
        output.status
    );
}

/// Whether some run's journal ends in a torn line (no final newline).
fn a_journal_is_torn(dir: &Path) -> bool {
    RUNS.iter().any(|run| {
        std::fs::read(
            dir.join("out/evolution")
                .join(run)
                .join("generations.jsonl"),
        )
        .is_ok_and(|bytes| !bytes.is_empty() && !bytes.ends_with(b"\n"))
    })
}

/// Whether some run directory holds a temporary file of an interrupted atomic write.
fn a_temporary_is_left(dir: &Path) -> bool {
    RUNS.iter().any(|run| {
        dir.join("out/evolution").join(run).is_dir()
            && listing(dir, run).iter().any(|name| name.ends_with(".tmp"))
    })
}

/// `evolution_node status`: reads every checkpoint; must succeed after any kill.
fn status(dir: &Path) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_evolution_node"))
        .current_dir(dir)
        .args(["status", "tiny.toml"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
    assert!(
        output.status.success(),
        "status failed after a kill: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    stdout
}

#[test]
fn kill_9_inside_every_kind_of_write_then_resume_gives_the_uninterrupted_bytes() {
    let (reference, _) = workspace("faults-reference");
    run_to_end(reference.path(), &["--threads", "2"]);

    let (killed, _) = workspace("faults-killed");
    let mut torn_lines = 0;
    let mut temporaries = 0;
    for (point, n) in KILLS {
        killed_at(killed.path(), point, n);
        status(killed.path());
        if point.starts_with("line-half") {
            assert!(
                a_journal_is_torn(killed.path()),
                "{point}:{n} left no torn line"
            );
            torn_lines += 1;
        }
        if point.starts_with("temp-half") || point.starts_with("before-rename") {
            assert!(
                a_temporary_is_left(killed.path()),
                "{point}:{n} left no temporary file"
            );
            temporaries += 1;
        }
    }
    assert_eq!((torn_lines, temporaries), (4, 6));
    run_to_end(killed.path(), &["--threads", "2", "--resume"]);
    // Same bytes, and no torn line, temporary file or other leftover anywhere.
    assert_same_run_dirs(reference.path(), killed.path());
}

#[test]
fn a_second_evolution_node_on_the_same_output_refuses_to_start() {
    let (solo, _) = workspace("lock-solo");
    run_to_end(solo.path(), &["--threads", "2"]);

    let (shared, _) = workspace("lock-shared");
    let mut first = evolve(shared.path(), &["--threads", "2"]).spawn().unwrap();
    // Once the first has journalled a generation it holds every run's lock; stopped
    // (SIGSTOP), it cannot finish while the second one tries.
    while journalled(shared.path()) < 1 {
        assert!(
            first.try_wait().unwrap().is_none(),
            "the first node ended early"
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    signal(&first, "-STOP");
    let second = evolve(shared.path(), &["--threads", "2", "--resume"])
        .output()
        .unwrap();
    // Nor may the runs be re-evaluated meanwhile (refused for the lock, not for the
    // runs being unfinished).
    let reevaluation = evolution_node(shared.path(), &["reevaluate", "tiny.toml"]);
    signal(&first, "-CONT");
    for (what, output) in [("evolve", &second), ("reevaluate", &reevaluation)] {
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{what}: {stderr}");
        assert!(
            stderr.contains("is in use by another process") && stderr.contains("run.lock"),
            "{what}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{what}: {stderr}");
    }

    let first = first.wait_with_output().unwrap();
    assert!(
        first.status.success(),
        "the first node failed: {}",
        String::from_utf8_lossy(&first.stderr)
    );
    assert_same_run_dirs(solo.path(), shared.path());
}

#[test]
fn a_second_post_evaluation_or_report_on_the_same_output_refuses_to_start() {
    let dir = tempfile::Builder::new()
        .prefix("lock-post")
        .tempdir()
        .unwrap();
    std::fs::write(dir.path().join("bags.toml"), WITH_BAGS).unwrap();
    let evolved = evolution_node(dir.path(), &["evolve", "bags.toml", "--threads", "2"]);
    assert!(
        evolved.status.success(),
        "{}",
        String::from_utf8_lossy(&evolved.stderr)
    );
    let mut first = spawn_evolution_node(dir.path(), &POST_EVALUATE_EVERY_TRIAL);
    // Once it has started a trial's bag it holds the results' lock; stopped (SIGSTOP),
    // it cannot finish while the others try.
    let bags = dir.path().join("out/post_evaluation/bags");
    while !bags.is_dir() || bags_under(&bags).is_empty() {
        assert!(
            first.try_wait().unwrap().is_none(),
            "the first post-evaluation ended early"
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    signal(&first, "-STOP");
    let others = [
        vec!["post-evaluate", "bags.toml"],
        vec!["post-evaluate", "bags.toml", "--part", "s2-b2"],
        vec!["report", "bags.toml"],
        vec!["report", "bags.toml", "--merge-parts"],
        vec!["run", "bags.toml"],
    ]
    .map(|args| (args.join(" "), evolution_node(dir.path(), &args)));
    signal(&first, "-CONT");
    for (what, output) in &others {
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{what}: {stderr}");
        assert!(
            stderr.contains("results.lock is held by another process"),
            "{what}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{what}: {stderr}");
    }
    let first = first.wait_with_output().unwrap();
    assert!(
        first.status.success(),
        "the first post-evaluation failed: {}",
        String::from_utf8_lossy(&first.stderr)
    );
    assert_eq!(bags_under(&bags).len(), 8);
    // Parts run side by side (a part twice at once is refused: the lock's unit tests).
    let parts = ["s2-b2", "s2-b4"].map(|part| {
        spawn_evolution_node(dir.path(), &["post-evaluate", "bags.toml", "--part", part])
    });
    for part in parts {
        let output = part.wait_with_output().unwrap();
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
}

#[test]
fn ctrl_c_during_post_evaluation_says_what_is_kept_and_the_command_that_goes_on() {
    let dir = tempfile::Builder::new()
        .prefix("ctrl-c-post")
        .tempdir()
        .unwrap();
    std::fs::write(dir.path().join("bags.toml"), WITH_BAGS).unwrap();
    let evolved = evolution_node(dir.path(), &["evolve", "bags.toml", "--threads", "2"]);
    assert!(evolved.status.success());
    let args = [
        "post-evaluate",
        "bags.toml",
        "--set",
        "post_evaluation.trials=2",
        "--threads",
        "1",
        "--record",
        "all",
    ];
    let mut child = spawn_evolution_node(dir.path(), &args);
    // Stopped (SIGSTOP) once a trial's bag exists, it is surely inside the
    // post-evaluation when the SIGINT it receives meanwhile is handled.
    let bags = dir.path().join("out/post_evaluation/bags");
    while !bags.is_dir() || bags_under(&bags).is_empty() {
        assert!(child.try_wait().unwrap().is_none(), "it ended early");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    signal(&child, "-STOP");
    signal(&child, "-INT");
    signal(&child, "-CONT");
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{stderr}");
    let said = "stopped by SIGINT (Ctrl-C). The evolved runs are kept; the post-evaluation wrote no trial table (an earlier out/post_evaluation/trials.csv is unchanged) and every trial bag on disk is whole; to post-evaluate again: ";
    assert!(stderr.contains(said), "{stderr}");
    let again = stderr.split(said).nth(1).unwrap().lines().next().unwrap();
    assert!(
        again.ends_with(" post-evaluate bags.toml --set post_evaluation.trials=2"),
        "{again}"
    );
    assert!(!dir.path().join("out/post_evaluation/trials.csv").exists());
    let words: Vec<&str> = again.split(' ').skip(1).collect();
    let rerun = evolution_node(dir.path(), &words);
    assert!(
        rerun.status.success(),
        "{}",
        String::from_utf8_lossy(&rerun.stderr)
    );
    assert!(dir.path().join("out/post_evaluation/trials.csv").is_file());
}
