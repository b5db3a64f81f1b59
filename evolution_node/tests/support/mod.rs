//! What the tests of the evolution node's runs on disk share: a tiny experiment, the
//! binary run on it, and byte comparisons of run directories.
#![allow(dead_code)] // each test file uses some of these

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Two runs each of a pair of generalists and of a single dropper; episodes of 3 s.
/// `output_dir` is relative, so runs in different directories have equal configs.
pub const EXPERIMENT: &str = r#"
name = "tiny"
seed = 5
output_dir = "out"
runs = 2
[ea]
population = 6
[simulation]
episode_seconds = 3
substeps_per_tick = 5
[behaviours.generalist]
team_sizes = [2]
generations = 12
[behaviours.dropper]
team_sizes = [1]
generations = 12
"#;

pub const RUNS: [&str; 4] = [
    "generalist-s2-run0",
    "generalist-s2-run1",
    "dropper-s1-run0",
    "dropper-s1-run1",
];
pub const FILES: [&str; 6] = [
    "config.toml",
    "log.mcap",
    "stats.csv",
    "stats.csv.sha256",
    "generations.jsonl",
    "checkpoint.json",
];

/// The arguments of a post-evaluation of [`WITH_BAGS`] (as `bags.toml`) on one thread
/// that records every trial.
pub const POST_EVALUATE_EVERY_TRIAL: [&str; 6] = [
    "post-evaluate",
    "bags.toml",
    "--threads",
    "1",
    "--record",
    "all",
];

/// Two trials of each of the 4 (strategy, budget) cells of S = 2, recorded to bags.
pub const WITH_BAGS: &str = r#"
name = "bags"
seed = 3
output_dir = "out"
runs = 1
[ea]
population = 4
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
budgets = [2, 4]
trials = 2
"#;

/// Every file under `dir`, relative to it, sorted.
pub fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut pending = vec![dir.to_owned()];
    while let Some(next) = pending.pop() {
        for entry in std::fs::read_dir(&next).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                pending.push(path);
            } else {
                found.push(path.strip_prefix(dir).unwrap().to_owned());
            }
        }
    }
    found.sort();
    found
}

/// Every `.mcap` under `dir`, relative to it, sorted.
pub fn bags_under(dir: &Path) -> Vec<PathBuf> {
    files_under(dir)
        .into_iter()
        .filter(|path| path.extension().is_some_and(|e| e == "mcap"))
        .collect()
}

pub fn workspace(name: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::Builder::new().prefix(name).tempdir().unwrap();
    let file = dir.path().join("tiny.toml");
    std::fs::write(&file, EXPERIMENT).unwrap();
    (dir, file)
}

/// `evolution_node <args>` in `dir`, run to its end.
pub fn evolution_node(dir: &Path, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_evolution_node"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

/// `evolution_node <args>` started in `dir`, its stderr piped.
pub fn spawn_evolution_node(dir: &Path, args: &[&str]) -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_evolution_node"))
        .current_dir(dir)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Sends `signal` (e.g. "-STOP") to `child`.
pub fn signal(child: &std::process::Child, signal: &str) {
    let sent = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success(), "kill {signal} failed");
}

pub fn evolve(dir: &Path, extra: &[&str]) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_evolution_node"));
    command
        .current_dir(dir)
        .args(["evolve", "tiny.toml"])
        .args(extra)
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    command
}

pub fn run_to_end(dir: &Path, extra: &[&str]) -> String {
    let output = evolve(dir, extra).output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(output.status.success(), "evolve failed: {stderr}");
    stderr
}

pub fn journalled(dir: &Path) -> usize {
    RUNS.iter()
        .map(|run| {
            std::fs::read(
                dir.join("out/evolution")
                    .join(run)
                    .join("generations.jsonl"),
            )
            .map(|b| b.iter().filter(|&&c| c == b'\n').count())
            .unwrap_or(0)
        })
        .sum()
}

/// Starts the evolution and SIGKILLs it once `generations` generations (over all
/// runs) are journalled; returns whether it was killed before finishing.
pub fn kill_after(dir: &Path, generations: usize, extra: &[&str]) -> bool {
    let mut child = evolve(dir, extra).stderr(Stdio::null()).spawn().unwrap();
    let deadline = Instant::now() + Duration::from_secs(300);
    loop {
        if child.try_wait().unwrap().is_some() {
            return false;
        }
        if journalled(dir) >= generations {
            child.kill().unwrap(); // SIGKILL on Unix
            child.wait().unwrap();
            return true;
        }
        assert!(Instant::now() < deadline, "the evolution never got going");
        std::thread::sleep(Duration::from_millis(2));
    }
}

pub fn assert_same_files(a: &Path, b: &Path) {
    for run in RUNS {
        for file in FILES {
            let path = |root: &Path| root.join("out/evolution").join(run).join(file);
            let (left, right) = (
                std::fs::read(path(a)).unwrap(),
                std::fs::read(path(b)).unwrap(),
            );
            assert!(left == right, "{run}/{file} differs");
        }
    }
}

/// The names of the files in run `run`'s directory under `root`, sorted.
pub fn listing(root: &Path, run: &str) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(root.join("out/evolution").join(run))
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// Every run directory under `a` and `b` holds the same files with the same bytes
/// (the compared [`FILES`] and nothing else but `run.lock`).
pub fn assert_same_run_dirs(a: &Path, b: &Path) {
    assert_same_files(a, b);
    for run in RUNS {
        let expected: Vec<String> = {
            let mut names: Vec<String> = FILES
                .iter()
                .chain(&["run.lock"])
                .map(|f| (*f).to_owned())
                .collect();
            names.sort();
            names
        };
        assert_eq!(listing(a, run), expected, "{run} in {}", a.display());
        assert_eq!(listing(b, run), expected, "{run} in {}", b.display());
    }
}
