//! Workers that hang or lie during a real `evolution_node evolve --workers dds`
//! (docs/RELIABILITY.md): a worker stopped (SIGSTOP) while it holds a batch, one that is
//! still heard but never finishes, ones that answer garbage (a NaN fitness, a
//! fitness short, results for a batch sent to another) and one whose episodes
//! fail. Each time the work is done by another worker, the refusal is logged,
//! and the run's log.mcap is the in-process run's, byte for byte. Workers that
//! misbehave on purpose do so through the test hook `FORAGING_WORKER_FAULT`
//! (`sim_node::worker::fault`). Run inside `../shared/netns`; each test has its
//! own ROS_DOMAIN_ID.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

use integration_tests::{Node, binary, domains, require_dds};

/// Longer than any wait here on a loaded 2-core machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(180);

/// Where a run of the experiment below writes its log, relative to the run's directory.
const LOG: &str = "out/evolution/generalist-s2-run0/log.mcap";

/// The test hook's variable (`sim_node::worker::fault::WORKER_FAULT_VARIABLE`).
const FAULT: &str = sim_node::worker::fault::WORKER_FAULT_VARIABLE;

/// A tiny experiment: `population` generalists in pairs, 3 generations of 10 s
/// episodes (a batch of 4 takes long enough to be caught running). The output
/// directory is relative, so runs in different directories record the same
/// configuration.
fn experiment(dir: &Path, population: u32) -> PathBuf {
    let path = dir.join("tiny.toml");
    std::fs::write(
        &path,
        format!(
            "name = \"tiny\"\nseed = 11\noutput_dir = \"out\"\nruns = 1\n\n\
             [ea]\npopulation = {population}\n\n[simulation]\nepisode_seconds = 10\n\n\
             [behaviours.generalist]\nteam_sizes = [2]\ngenerations = 3\n"
        ),
    )
    .unwrap();
    path
}

/// An `evolution_node evolve` running in `dir`: its stderr lines come on the
/// receiver as they are written.
struct Evolution {
    child: std::process::Child,
    dir: PathBuf,
}

impl Evolution {
    fn start(
        dir: &Path,
        experiment: &Path,
        workers: &str,
        domain: u16,
        extra: &[&str],
    ) -> (Evolution, Receiver<String>) {
        std::fs::create_dir_all(dir).unwrap();
        let mut child = Command::new(binary("evolution_node"))
            .current_dir(dir)
            .args(["evolve", experiment.to_str().unwrap(), "--workers", workers])
            .args(extra)
            .env("ROS_DOMAIN_ID", domain.to_string())
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("running evolution_node");
        let stderr = child.stderr.take().expect("piped stderr");
        let (send, receive) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                eprintln!("  evolve| {line}");
                let _ = send.send(line);
            }
        });
        let evolution = Evolution {
            child,
            dir: dir.to_owned(),
        };
        (evolution, receive)
    }

    /// Waits for the exit (killing it after the limit); its status and, if
    /// written, its log's bytes.
    fn finish(mut self) -> (ExitStatus, Option<Vec<u8>>) {
        let start = std::time::Instant::now();
        let status = loop {
            if let Some(status) = self.child.try_wait().unwrap() {
                break status;
            }
            assert!(start.elapsed() < LIMIT, "evolution_node evolve hangs");
            std::thread::sleep(Duration::from_millis(50));
        };
        (status, std::fs::read(self.dir.join(LOG)).ok())
    }
}

impl Drop for Evolution {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The in-process run's log of `experiment`.
fn in_process(dir: &Path, experiment: &Path) -> Vec<u8> {
    let (evolution, _) =
        Evolution::start(&dir.join("in-process"), experiment, "in-process", 0, &[]);
    let (status, log) = evolution.finish();
    assert!(
        status.success(),
        "the in-process evolution failed: {status}"
    );
    log.expect("the in-process run's log")
}

/// A worker with one thread, logging every batch it starts, misbehaving as
/// `fault` says (or not).
fn worker(name: &str, domain: u16, fault: Option<&str>) -> Node {
    let args = [
        "--worker",
        "--name",
        name,
        "--threads",
        "1",
        "--ros-args",
        "--log-level",
        "debug",
    ];
    match fault {
        None => Node::start(&binary("sim_node"), &args, domain),
        Some(fault) => Node::start_with_env(&binary("sim_node"), &args, domain, &[(FAULT, fault)]),
    }
}

/// Waits (at most the limit) for a line containing `what`; true if it came.
fn wait_for(lines: &Receiver<String>, what: &str) -> bool {
    std::iter::from_fn(|| lines.recv_timeout(LIMIT).ok()).any(|line| line.contains(what))
}

/// Sends `signal` (e.g. "STOP") to process `pid`.
fn signal(pid: u32, signal: &str) {
    let status = Command::new("kill")
        .args([&format!("-{signal}"), &pid.to_string()])
        .status()
        .expect("running kill");
    assert!(status.success(), "kill -{signal} {pid} failed");
}

/// Every line until the stream ends.
fn all(lines: Receiver<String>) -> Vec<String> {
    lines.into_iter().collect()
}

fn said(lines: &[String], what: &str) -> bool {
    lines.iter().any(|line| line.contains(what))
}

#[test]
fn a_worker_stopped_holding_a_batch_has_it_run_elsewhere_and_changes_nothing() {
    require_dds("a_worker_stopped_holding_a_batch_has_it_run_elsewhere_and_changes_nothing");
    const DOMAIN: u16 = domains::WORKER_STOPPED;
    let dir = tempfile::tempdir().unwrap();
    let experiment = experiment(dir.path(), 8);
    let reference = in_process(dir.path(), &experiment);
    // Its first batch starts 3 s late: stopped when it logs that batch, it surely
    // still holds it (a batch of this experiment can be done in milliseconds).
    let mut stopped = worker("sim_stopped", DOMAIN, Some("slow-first"));
    let stopped_lines = stopped.stderr_lines();
    let pid = stopped.id();
    let (evolution, lines) =
        Evolution::start(&dir.path().join("dds"), &experiment, "dds", DOMAIN, &[]);
    // Stopped as it starts a batch: it stays in DDS discovery, but is silent.
    assert!(
        wait_for(&stopped_lines, " episodes"),
        "sim_stopped never started a batch"
    );
    signal(pid, "STOP");
    // The survivor joins only now: started together, it could take every batch
    // before sim_stopped got one.
    let _survivor = worker("sim_survivor", DOMAIN, None);
    // Once the evolution node has given its batches to another worker, it goes
    // on: its late results must not be counted twice.
    let watcher = std::thread::spawn(move || {
        let mut seen = Vec::new();
        let mut continued = false;
        for line in lines {
            if !continued && line.contains("worker sim_stopped is no longer heard") {
                signal(pid, "CONT");
                continued = true;
            }
            seen.push(line);
        }
        seen
    });
    let (status, log) = evolution.finish();
    let seen = watcher.join().unwrap();
    assert!(status.success(), "evolve failed: {status}");
    assert!(
        said(&seen, "worker sim_stopped is no longer heard; its batches "),
        "the stopped worker's batches were not given back"
    );
    assert!(
        log.unwrap() == reference,
        "the DDS run's log differs from the in-process one"
    );
}

#[test]
fn a_hung_worker_still_heard_has_its_batch_run_elsewhere_after_the_batch_timeout() {
    require_dds("a_hung_worker_still_heard_has_its_batch_run_elsewhere_after_the_batch_timeout");
    const DOMAIN: u16 = domains::WORKER_HUNG;
    let dir = tempfile::tempdir().unwrap();
    let experiment = experiment(dir.path(), 8);
    let reference = in_process(dir.path(), &experiment);
    let mut hung = worker("sim_hung", DOMAIN, Some("hang"));
    let hung_lines = hung.stderr_lines();
    let (evolution, lines) = Evolution::start(
        &dir.path().join("dds"),
        &experiment,
        "dds",
        DOMAIN,
        &["--batch-timeout", "5"],
    );
    // The survivor joins only once the hung worker holds a batch: started
    // together, the survivor could take every batch first (seen once in CI).
    assert!(
        wait_for(&hung_lines, " episodes"),
        "the hung worker never took a batch"
    );
    let _survivor = worker("sim_survivor", DOMAIN, None);
    let (status, log) = evolution.finish();
    let seen = all(lines);
    assert!(status.success(), "evolve failed: {status}");
    assert!(
        said(&seen, "worker sim_hung is late with batch "),
        "the hung worker's batch was never taken back"
    );
    // It was heard all along: never taken for dead.
    assert!(!said(&seen, "worker sim_hung is no longer heard"));
    assert!(
        log.unwrap() == reference,
        "the DDS run's log differs from the in-process one"
    );
    drop(hung);
}

#[test]
fn garbage_results_are_refused_logged_and_their_batches_run_elsewhere() {
    require_dds("garbage_results_are_refused_logged_and_their_batches_run_elsewhere");
    const DOMAIN: u16 = domains::WORKER_GARBAGE_RESULTS;
    let dir = tempfile::tempdir().unwrap();
    // 16 individuals: 4 batches of 4 a generation, one for each worker heard.
    let experiment = experiment(dir.path(), 16);
    let reference = in_process(dir.path(), &experiment);
    let mut nan = worker("sim_nan", DOMAIN, Some("nan-fitness"));
    let mut short = worker("sim_short", DOMAIN, Some("short-fitness"));
    let liars_lines = [
        ("sim_nan", nan.stderr_lines()),
        ("sim_short", short.stderr_lines()),
    ];
    let (evolution, lines) =
        Evolution::start(&dir.path().join("dds"), &experiment, "dds", DOMAIN, &[]);
    // The forger and the honest worker join only once the two liars hold a batch:
    // started together, the honest one could take every batch first. The forger
    // then answers the honest worker's batches.
    for (liar, lines) in &liars_lines {
        assert!(wait_for(lines, " episodes"), "{liar} never started a batch");
    }
    let _forger = worker("sim_forger", DOMAIN, Some("foreign-results"));
    let _honest = worker("sim_honest", DOMAIN, None);
    let (status, log) = evolution.finish();
    let seen = all(lines);
    assert!(status.success(), "evolve failed: {status}");
    for (refusal, what) in [
        ("from sim_nan: fitness NaN of individual ", "a NaN fitness"),
        (
            "from sim_short: 4 indices but 3 fitness values",
            "a fitness short",
        ),
        (
            "from sim_forger: the batch was never sent to it",
            "a forged result",
        ),
    ] {
        assert!(said(&seen, refusal), "{what} was not refused");
    }
    for liar in ["sim_nan", "sim_short", "sim_forger"] {
        assert!(
            said(&seen, &format!("worker {liar} is no longer trusted")),
            "{liar} is still trusted"
        );
    }
    assert!(
        log.unwrap() == reference,
        "the DDS run's log differs from the in-process one"
    );
}

#[test]
fn a_failed_episode_is_run_again_on_another_worker() {
    require_dds("a_failed_episode_is_run_again_on_another_worker");
    const DOMAIN: u16 = domains::WORKER_FAILED_EPISODE;
    let dir = tempfile::tempdir().unwrap();
    let experiment = experiment(dir.path(), 8);
    let reference = in_process(dir.path(), &experiment);
    let mut failing = worker("sim_failing", DOMAIN, Some("episode-failed"));
    let failing_lines = failing.stderr_lines();
    let (evolution, lines) =
        Evolution::start(&dir.path().join("dds"), &experiment, "dds", DOMAIN, &[]);
    // The sound worker joins only once the failing one holds a batch: started
    // together, the sound one could take every batch first. Its failed batch
    // waits (up to the discovery timeout) for a worker it has not failed on.
    assert!(
        wait_for(&failing_lines, " episodes"),
        "sim_failing never started a batch"
    );
    let _sound = worker("sim_sound", DOMAIN, None);
    let (status, log) = evolution.finish();
    let seen = all(lines);
    assert!(status.success(), "evolve failed: {status}");
    assert!(
        said(
            &seen,
            "failed on worker sim_failing (failure 1), it is tried again"
        ),
        "the failed batch was not retried"
    );
    assert!(
        log.unwrap() == reference,
        "the DDS run's log differs from the in-process one"
    );
}

#[test]
fn episodes_that_fail_on_every_attempt_fail_the_run_with_the_reason() {
    require_dds("episodes_that_fail_on_every_attempt_fail_the_run_with_the_reason");
    const DOMAIN: u16 = domains::WORKER_EPISODES_ALWAYS_FAIL;
    let dir = tempfile::tempdir().unwrap();
    let experiment = experiment(dir.path(), 8);
    // Three workers whose episodes all fail: a batch is tried on each, once.
    let _failing = ["sim_fail_a", "sim_fail_b", "sim_fail_c"]
        .map(|name| worker(name, DOMAIN, Some("episode-failed")));
    let (evolution, lines) =
        Evolution::start(&dir.path().join("dds"), &experiment, "dds", DOMAIN, &[]);
    let (status, log) = evolution.finish();
    let seen = all(lines);
    assert_eq!(status.code(), Some(1), "evolve should fail");
    assert!(
        said(
            &seen,
            "failed 3 times (on sim_fail_a, sim_fail_b, sim_fail_c), the last on worker sim_fail_"
        ) && said(
            &seen,
            "(episode failed): FORAGING_WORKER_FAULT=episode-failed: episode failed"
        ),
        "the run's error does not say why"
    );
    assert!(log.is_none(), "a failed run wrote a log");
}
