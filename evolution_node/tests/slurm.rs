//! `evolution_node slurm` against a real Slurm: a one-host cluster (slurmctld +
//! slurmd on loopback) that `scripts/slurm-cluster start` runs and `scripts/test`
//! starts for these tests. They are `#[ignore]`d in a plain `cargo test` (no cluster
//! there); `scripts/test` runs them with `--ignored` and SLURM_CONF set.
//!
//! Every test compares what the cluster wrote with `evolution_node run` in process:
//! the run directories, trials.csv, summary.csv, the figures and the report, byte for
//! byte. The experiment's `output_dir` is relative, so the two directories have equal
//! configs. Every wait is bounded.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// Two runs each of generalists (S* = 2, 120 generations) and of droppers and
/// collectors (S* = 1, 60); 20-s episodes at 5 sub-steps: runs long enough (seconds)
/// to signal one in the middle; post-evaluated in two parts.
const EXPERIMENT: &str = r#"
name = "slurmtiny"
seed = 13
output_dir = "out"
runs = 2
[ea]
population = 8
[simulation]
episode_seconds = 20
substeps_per_tick = 5
[behaviours.generalist]
team_sizes = [2]
generations = 120
[behaviours.dropper]
team_sizes = [1]
generations = 60
[behaviours.collector]
team_sizes = [1]
generations = 60
[post_evaluation]
team_sizes = [2]
trials = 3
budgets = [20, 120]
"#;

const RUNS: [&str; 6] = [
    "generalist-s2-run0",
    "generalist-s2-run1",
    "dropper-s1-run0",
    "dropper-s1-run1",
    "collector-s1-run0",
    "collector-s1-run1",
];
const RUN_FILES: [&str; 6] = [
    "config.toml",
    "log.mcap",
    "stats.csv",
    "stats.csv.sha256",
    "generations.jsonl",
    "checkpoint.json",
];
/// The longest a whole submission may take on the 2-CPU test cluster.
const JOB_DEADLINE: Duration = Duration::from_secs(600);

fn binary() -> &'static str {
    env!("CARGO_BIN_EXE_evolution_node")
}

/// The cluster's config; the tests need one.
fn slurm_conf() -> String {
    std::env::var("SLURM_CONF").unwrap_or_else(|_| {
        panic!("SLURM_CONF is not set: start the test cluster with `scripts/slurm-cluster start` and export what it prints")
    })
}

fn workspace(name: &str) -> tempfile::TempDir {
    let dir = tempfile::Builder::new().prefix(name).tempdir().unwrap();
    std::fs::write(dir.path().join("exp.toml"), EXPERIMENT).unwrap();
    dir
}

/// Runs `program args` with a time limit (a Slurm command that hangs fails the test).
fn bounded(program: &str, args: &[&str]) -> Output {
    let output = Command::new("timeout")
        .arg("60")
        .arg(program)
        .args(args)
        .env("SLURM_CONF", slurm_conf())
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert!(
        output.status.code() != Some(124),
        "{program} {args:?} did not answer within 60 s"
    );
    output
}

fn evolution_node(dir: &Path, args: &[&str]) -> Output {
    Command::new(binary())
        .current_dir(dir)
        .args(args)
        .env("SLURM_CONF", slurm_conf())
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// The in-process reference: `evolution_node run`, once for all tests.
fn reference() -> &'static Path {
    static REFERENCE: OnceLock<tempfile::TempDir> = OnceLock::new();
    REFERENCE
        .get_or_init(|| {
            let dir = workspace("slurm-reference");
            let output = evolution_node(dir.path(), &["run", "exp.toml", "--threads", "1"]);
            assert!(output.status.success(), "run: {}", text(&output.stderr));
            dir
        })
        .path()
}

/// The job ids `slurm --submit` printed (evolution, post-evaluation, report).
#[derive(Debug)]
struct Jobs {
    evolve: Option<String>,
    post_evaluate: Option<String>,
    report: String,
}

fn submit(dir: &Path) -> (Jobs, String) {
    let output = evolution_node(
        dir,
        &["slurm", "exp.toml", "--submit", "--cpus-per-task", "1"],
    );
    let stdout = text(&output.stdout);
    assert!(
        output.status.success(),
        "slurm --submit: {stdout}{}",
        text(&output.stderr)
    );
    let id_after = |prefix: &str| {
        stdout
            .lines()
            .find_map(|l| l.strip_prefix(prefix))
            .map(|rest| rest.split_whitespace().next().unwrap().to_owned())
    };
    let jobs = Jobs {
        evolve: id_after("submitted evolution job array "),
        post_evaluate: id_after("submitted post-evaluation job array "),
        report: id_after("submitted report job ").expect("a report job"),
    };
    (jobs, stdout)
}

/// `scontrol show job ID` as (JobId / ArrayTaskId, field) pairs, one map per job record.
fn job_records(id: &str) -> Vec<Vec<(String, String)>> {
    let output = bounded("scontrol", &["show", "job", "--oneliner", id]);
    text(&output.stdout)
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            line.split_whitespace()
                .filter_map(|f| f.split_once('='))
                .map(|(k, v)| (k.to_owned(), v.to_owned()))
                .collect()
        })
        .collect()
}

fn field<'a>(record: &'a [(String, String)], key: &str) -> &'a str {
    record
        .iter()
        .find(|(k, _)| k == key)
        .map_or("", |(_, v)| v.as_str())
}

fn states(id: &str) -> Vec<String> {
    job_records(id)
        .iter()
        .map(|r| field(r, "JobState").to_owned())
        .collect()
}

const DONE: [&str; 6] = [
    "COMPLETED",
    "FAILED",
    "CANCELLED",
    "TIMEOUT",
    "NODE_FAIL",
    "OUT_OF_MEMORY",
];

/// Waits (bounded) until every record of job `id` is in a final state; returns them.
fn wait_until_done(id: &str, deadline: Instant) -> Vec<String> {
    loop {
        let now = states(id);
        if !now.is_empty() && now.iter().all(|s| DONE.contains(&s.as_str())) {
            return now;
        }
        assert!(
            Instant::now() < deadline,
            "job {id} still not done: {now:?}"
        );
        std::thread::sleep(Duration::from_millis(500));
    }
}

/// The record of task `task` of array job `array`.
fn task_record(array: &str, task: usize) -> Vec<(String, String)> {
    job_records(&format!("{array}_{task}"))
        .into_iter()
        .next()
        .unwrap_or_default()
}

fn journalled(dir: &Path, run: &str) -> usize {
    std::fs::read(
        dir.join("out/evolution")
            .join(run)
            .join("generations.jsonl"),
    )
    .map(|b| b.iter().filter(|&&c| c == b'\n').count())
    .unwrap_or(0)
}

/// Waits (bounded) until `run`'s journal holds at least `generations` lines.
fn wait_for_generations(dir: &Path, run: &str, generations: usize) {
    let deadline = Instant::now() + JOB_DEADLINE;
    while journalled(dir, run) < generations {
        assert!(
            Instant::now() < deadline,
            "{run} never reached generation {generations}"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
}

fn assert_same_results(reference: &Path, dir: &Path) {
    for run in RUNS {
        for file in RUN_FILES {
            let path = |root: &Path| root.join("out/evolution").join(run).join(file);
            let (left, right) = (std::fs::read(path(reference)), std::fs::read(path(dir)));
            assert!(
                left.as_ref().unwrap() == right.as_ref().unwrap(),
                "{run}/{file} differs from the in-process run"
            );
        }
    }
    let mut files: Vec<PathBuf> = vec![
        "out/post_evaluation/trials.csv".into(),
        "out/post_evaluation/summary.csv".into(),
        "out/report.md".into(),
    ];
    let figures = reference.join("out/figures");
    for entry in std::fs::read_dir(&figures).unwrap() {
        files.push(Path::new("out/figures").join(entry.unwrap().file_name()));
    }
    assert!(files.len() > 3, "the reference drew no figures");
    for file in files {
        let (left, right) = (
            std::fs::read(reference.join(&file)).unwrap(),
            std::fs::read(dir.join(&file)).unwrap_or_default(),
        );
        assert!(
            left == right,
            "{} differs from the in-process run",
            file.display()
        );
    }
}

fn log_of(dir: &Path, prefix: &str) -> String {
    let logs = dir.join("out/slurm/logs");
    std::fs::read_dir(&logs)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with(prefix))
        })
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect()
}

/// A child process ended when dropped (also when a test fails).
struct KillOnDrop(std::process::Child);

impl KillOnDrop {
    fn stop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

impl Drop for KillOnDrop {
    fn drop(&mut self) {
        self.stop();
    }
}

#[test]
#[ignore = "needs the test Slurm cluster (scripts/slurm-cluster start; scripts/test runs it)"]
fn the_grid_on_slurm_writes_the_bytes_of_the_in_process_run() {
    let reference = reference();
    let dir = workspace("slurm-grid");
    let (jobs, stdout) = submit(dir.path());
    assert!(stdout.contains("6 array tasks"), "{stdout}");
    assert!(stdout.contains("2 array tasks"), "{stdout}");
    // While it is under way, the same experiment is not submitted twice here.
    let twice = evolution_node(dir.path(), &["slurm", "exp.toml", "--submit"]);
    assert!(!twice.status.success());
    assert!(
        text(&twice.stderr).contains("still queued or running"),
        "{}",
        text(&twice.stderr)
    );
    let deadline = Instant::now() + JOB_DEADLINE;
    let report = wait_until_done(&jobs.report, deadline);
    let evolve = states(jobs.evolve.as_deref().unwrap());
    let post = states(jobs.post_evaluate.as_deref().unwrap());
    assert_eq!(
        (evolve.len(), post.len()),
        (6, 2),
        "{evolve:?} {post:?}\n{}",
        log_of(dir.path(), "")
    );
    for state in evolve.iter().chain(&post).chain(&report) {
        assert_eq!(state, "COMPLETED", "{}", log_of(dir.path(), ""));
    }
    assert_same_results(reference, dir.path());
    // The two parts' tables were merged into trials.csv.
    let parts = dir.path().join("out/post_evaluation/parts");
    assert!(
        parts.join("trials-s2-b20.csv").is_file() && parts.join("trials-s2-b120.csv").is_file()
    );

    // `status` of the finished directory: nothing missing; `slurm` again: nothing to do.
    let status = text(&evolution_node(dir.path(), &["status", "exp.toml"]).stdout);
    assert!(
        status.contains("6 finished, 0 partial, 0 not started"),
        "{status}"
    );
    assert!(status.contains("complete: nothing missing"), "{status}");
    let again = text(&evolution_node(dir.path(), &["slurm", "exp.toml", "--submit"]).stdout);
    assert!(again.contains("nothing to do"), "{again}");
}

#[test]
#[ignore = "needs the test Slurm cluster (scripts/slurm-cluster start; scripts/test runs it)"]
fn a_task_warned_by_slurm_checkpoints_requeues_and_resumes_to_the_same_bytes() {
    let reference = reference();
    let dir = workspace("slurm-preempt");
    let (jobs, _) = submit(dir.path());
    let array = jobs.evolve.clone().unwrap();
    // Task 0 is generalist-s2-run0 (120 generations): once it has 3, send its batch
    // shell what Slurm sends before a time limit or preemption (--signal=B:USR1).
    wait_for_generations(dir.path(), RUNS[0], 3);
    let task = format!("{array}_0");
    // scancel retries while the task is in a transition (being launched, or already
    // requeued by the signal and held back), so it is not waited for: the effect is.
    let mut scancel = KillOnDrop(
        Command::new("scancel")
            .args(["--signal=USR1", "--batch", &task])
            .env("SLURM_CONF", slurm_conf())
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap(),
    );
    // The task requeues itself; Slurm holds a requeued job back for a while
    // (BeginTime); let it start again at once.
    let deadline = Instant::now() + JOB_DEADLINE;
    loop {
        let record = task_record(&array, 0);
        let restarts: u32 = field(&record, "Restarts").parse().unwrap_or(0);
        if restarts >= 1 && field(&record, "JobState") == "PENDING" {
            // No retry of scancel may reach the task once it runs again.
            scancel.stop();
            let job = field(&record, "JobId").to_owned();
            bounded(
                "scontrol",
                &["update", &format!("jobid={job}"), "starttime=now"],
            );
            break;
        }
        assert!(
            field(&record, "JobState") != "COMPLETED" || restarts >= 1,
            "the task finished without being requeued (was the signal too late?)\n{}",
            log_of(dir.path(), "evolve")
        );
        assert!(
            Instant::now() < deadline,
            "the task was never requeued: {record:?}"
        );
        std::thread::sleep(Duration::from_millis(200));
    }
    for state in wait_until_done(&jobs.report, Instant::now() + JOB_DEADLINE) {
        assert_eq!(state, "COMPLETED", "{}", log_of(dir.path(), ""));
    }
    let record = task_record(&array, 0);
    assert_eq!(field(&record, "JobState"), "COMPLETED");
    assert_eq!(field(&record, "Restarts"), "1", "{record:?}");
    let log = log_of(dir.path(), "evolve");
    assert!(
        log.contains("stopped at a generation boundary; requeueing"),
        "{log}"
    );
    assert!(
        log.contains("generalist-s2-run0: resumed after generation"),
        "{log}"
    );
    assert_same_results(reference, dir.path());
}

#[test]
#[ignore = "needs the test Slurm cluster (scripts/slurm-cluster start; scripts/test runs it)"]
fn a_killed_task_shows_in_status_and_a_resubmission_finishes_with_the_same_bytes() {
    let reference = reference();
    let dir = workspace("slurm-kill");
    let (jobs, _) = submit(dir.path());
    let array = jobs.evolve.clone().unwrap();
    // SIGKILL every process of task 1 (generalist-s2-run1) in the middle of its run.
    wait_for_generations(dir.path(), RUNS[1], 3);
    let task = format!("{array}_1");
    let output = bounded("scancel", &["--signal=KILL", "--full", &task]);
    assert!(output.status.success(), "scancel: {}", text(&output.stderr));
    // The others finish; the post-evaluation and report, whose dependency can no
    // longer be met, are cancelled.
    let deadline = Instant::now() + JOB_DEADLINE;
    let evolve = wait_until_done(&array, deadline);
    let killed = field(&task_record(&array, 1), "JobState").to_owned();
    assert_ne!(killed, "COMPLETED", "the kill came too late");
    assert_eq!(
        evolve.iter().filter(|s| *s == "COMPLETED").count(),
        5,
        "{evolve:?}"
    );
    wait_until_done(jobs.post_evaluate.as_deref().unwrap(), deadline);
    wait_until_done(&jobs.report, deadline);

    // The directory alone says exactly what is missing.
    let output = evolution_node(dir.path(), &["status", "exp.toml"]);
    let status = text(&output.stdout);
    assert!(output.status.success(), "{}", text(&output.stderr));
    let missing: Vec<&str> = status
        .lines()
        .skip_while(|l| !l.starts_with("missing ("))
        .skip(1)
        .map(str::trim)
        .collect();
    assert_eq!(
        missing,
        [
            "run generalist-s2-run1",
            "post-evaluation part s2-b20",
            "post-evaluation part s2-b120",
            "trial table out/post_evaluation/trials.csv",
            "report out/report.md",
        ],
        "{status}"
    );
    assert!(
        status.contains("5 finished, 1 partial, 0 not started"),
        "{status}"
    );
    let partial = status
        .lines()
        .find(|l| l.contains("generalist-s2-run1"))
        .unwrap();
    assert!(partial.trim_start().starts_with("partial"), "{partial}");

    // Submitted again: only the missing run, then the post-evaluation and report.
    let (jobs, stdout) = submit(dir.path());
    assert!(
        stdout.contains("evolution:       1 array tasks"),
        "{stdout}"
    );
    for state in wait_until_done(&jobs.report, Instant::now() + JOB_DEADLINE) {
        assert_eq!(state, "COMPLETED", "{}", log_of(dir.path(), ""));
    }
    assert_same_results(reference, dir.path());
}
