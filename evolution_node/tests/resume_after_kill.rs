//! The runner's determinism promises, held with the real binary: a run killed with
//! SIGKILL at several moments and resumed writes the same bytes as one never
//! interrupted, and 1 thread writes the same bytes as 2.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use crate::support::{
    RUNS, assert_same_files, evolve, journalled, kill_after, run_to_end, workspace,
};

#[test]
fn kill_9_at_any_moment_then_resume_gives_the_uninterrupted_bytes() {
    let (reference, _) = workspace("reference");
    run_to_end(reference.path(), &["--threads", "2"]);

    let (killed, _) = workspace("killed");
    // Kills at 1, 9, 17, 25, … journalled generations, i.e. inside the first
    // generation of some runs and in the middle of others; then runs to the end.
    let mut kills = 0;
    for target in (1..40).step_by(8) {
        if kill_after(killed.path(), target, &["--threads", "2", "--resume"]) {
            kills += 1;
        }
    }
    assert!(kills >= 2, "only {kills} kills landed before the end");
    let stderr = run_to_end(killed.path(), &["--threads", "2", "--resume"]);
    assert_same_files(reference.path(), killed.path());

    // Finished runs are skipped, and say so.
    let again = run_to_end(killed.path(), &[]);
    assert_eq!(
        again.matches("already finished, skipped").count(),
        4,
        "{again}"
    );
    let _ = stderr;
}

#[test]
fn an_interrupted_run_is_not_continued_without_resume() {
    let (dir, _) = workspace("noresume");
    if kill_after(dir.path(), 2, &["--threads", "1"]) {
        let output = evolve(dir.path(), &["--threads", "1"]).output().unwrap();
        assert!(!output.status.success());
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains("--resume"), "{stderr}");
    }
}

#[test]
fn one_thread_and_two_threads_write_the_same_bytes() {
    let (one, _) = workspace("one");
    let (two, _) = workspace("two");
    run_to_end(one.path(), &["--threads", "1"]);
    run_to_end(two.path(), &["--threads", "2"]);
    assert_same_files(one.path(), two.path());
}

/// Generations done of each run, as `evolution_node status` prints them
/// (`partial      dropper-s1-run0 (5/12 generations)`).
fn status_generations(dir: &Path) -> Vec<(String, usize)> {
    let output = Command::new(env!("CARGO_BIN_EXE_evolution_node"))
        .current_dir(dir)
        .args(["status", "tiny.toml"])
        .output()
        .unwrap();
    assert!(output.status.success());
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|line| {
            let run = RUNS.iter().find(|r| line.contains(&format!(" {r} ")))?;
            let done = line.split('(').nth(1)?.split('/').next()?.parse().ok()?;
            Some(((*run).to_owned(), done))
        })
        .collect()
}

#[test]
fn sigusr1_or_ctrl_c_stops_at_a_generation_boundary_with_exit_75_and_resume_gives_the_same_bytes() {
    let (reference, _) = workspace("usr1-reference");
    run_to_end(reference.path(), &["--threads", "2"]);
    for signal in ["-USR1", "-INT"] {
        stop_and_resume(reference.path(), signal);
    }
}

/// Evolves the tiny experiment, sends `signal` once 6 generations are journalled,
/// checks the stop, resumes and compares with `reference`.
fn stop_and_resume(reference: &Path, signal: &str) {
    let (stopped, _) = workspace("usr1-stopped");
    let mut child = evolve(stopped.path(), &["--threads", "2"]).spawn().unwrap();
    let deadline = Instant::now() + Duration::from_secs(300);
    while journalled(stopped.path()) < 6 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "finished before the signal"
        );
        assert!(Instant::now() < deadline, "the evolution never got going");
        std::thread::sleep(Duration::from_millis(2));
    }
    let signalled = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(signalled.success());
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(75), "{signal}: {stderr}");
    assert!(stderr.contains("stopped by a signal"), "{stderr}");
    assert!(
        stderr.contains(": stopping every run after its current generation, checkpointed"),
        "{signal}: {stderr}"
    );
    // At a generation boundary: every run's checkpoint is at its journal's end.
    let done = status_generations(stopped.path());
    assert_eq!(done.len(), RUNS.len(), "{done:?}");
    for (run, generations) in &done {
        let lines = std::fs::read(
            stopped
                .path()
                .join("out/evolution")
                .join(run)
                .join("generations.jsonl"),
        )
        .map(|b| b.iter().filter(|&&c| c == b'\n').count())
        .unwrap_or(0);
        assert_eq!(
            lines, *generations,
            "{run}: journal and checkpoint disagree"
        );
    }
    assert!(
        done.iter().any(|(_, g)| *g < 12),
        "nothing was left to do: {done:?}"
    );
    run_to_end(stopped.path(), &["--threads", "2", "--resume"]);
    assert_same_files(reference, stopped.path());
}
