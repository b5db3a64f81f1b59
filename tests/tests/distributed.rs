//! Distributed evolution: `evolution_node evolve --workers dds` with `sim_node`
//! workers as separate processes writes the in-process run's log.mcap byte for
//! byte, also when a worker is killed (SIGKILL) while it holds a batch. Run inside
//! `../shared/netns`; each test has its own ROS_DOMAIN_ID.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use integration_tests::{Node, assert_python_reads_bag, binary, domains, require_dds};

/// Longer than any wait here on a loaded 2-core machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(120);

/// Where a run of the experiment below writes its log, relative to the run's directory.
const LOG: &str = "out/evolution/generalist-s2-run0/log.mcap";

/// A tiny experiment: 8 generalists in pairs, 3 generations of `seconds`-long
/// episodes. The output directory is relative, so runs in different directories
/// record the same configuration.
fn experiment(dir: &Path, seconds: u32) -> PathBuf {
    let path = dir.join("tiny.toml");
    std::fs::write(
        &path,
        format!(
            "name = \"tiny\"\nseed = 11\noutput_dir = \"out\"\nruns = 1\n\n\
             [ea]\npopulation = 8\n\n[simulation]\nepisode_seconds = {seconds}\n\n\
             [behaviours.generalist]\nteam_sizes = [2]\ngenerations = 3\n"
        ),
    )
    .unwrap();
    path
}

/// Runs `evolution_node evolve` in `dir` with `workers`; the log's bytes.
fn evolve(dir: &Path, experiment: &Path, workers: &str, domain: u16) -> Vec<u8> {
    std::fs::create_dir_all(dir).unwrap();
    let status = Command::new(binary("evolution_node"))
        .current_dir(dir)
        .args(["evolve", experiment.to_str().unwrap(), "--workers", workers])
        .env("ROS_DOMAIN_ID", domain.to_string())
        .status()
        .expect("running evolution_node");
    assert!(
        status.success(),
        "evolution_node evolve --workers {workers} failed"
    );
    std::fs::read(dir.join(LOG)).unwrap()
}

fn worker(name: &str, domain: u16) -> Node {
    Node::start(
        &binary("sim_node"),
        &[
            "--worker",
            "--name",
            name,
            "--threads",
            "1",
            "--ros-args",
            "--log-level",
            "debug",
        ],
        domain,
    )
}

#[test]
fn two_workers_write_the_in_process_log() {
    require_dds("two_workers_write_the_in_process_log");
    let dir = tempfile::tempdir().unwrap();
    let experiment = experiment(dir.path(), 2);
    let in_process = evolve(
        &dir.path().join("in-process"),
        &experiment,
        "in-process",
        domains::NONE,
    );
    let domain = domains::DISTRIBUTED_TWO_WORKERS;
    let _workers = [worker("sim_a", domain), worker("sim_b", domain)];
    let over_dds = evolve(&dir.path().join("dds"), &experiment, "dds", domain);
    assert!(
        in_process == over_dds,
        "the DDS run's log differs from the in-process one"
    );
    // The run log is a ROS 2 bag that rosbag2-based tools and Foxglove decode.
    assert_python_reads_bag(&dir.path().join("dds").join(LOG));
}

#[test]
fn a_worker_killed_holding_a_batch_changes_nothing() {
    require_dds("a_worker_killed_holding_a_batch_changes_nothing");
    let dir = tempfile::tempdir().unwrap();
    // 10 s episodes: a batch of 4 takes long enough to be killed while running.
    let experiment = experiment(dir.path(), 10);
    let in_process = evolve(
        &dir.path().join("in-process"),
        &experiment,
        "in-process",
        domains::NONE,
    );
    // The doomed worker alone first, so that it is the one given a batch; the
    // survivor comes once it has been killed holding it.
    let mut doomed = worker("sim_doomed", domains::DISTRIBUTED_WORKER_KILLED);
    let lines = doomed.stderr_lines();
    let run = {
        let (dds_dir, experiment) = (dir.path().join("dds"), experiment.clone());
        std::thread::spawn(move || {
            evolve(
                &dds_dir,
                &experiment,
                "dds",
                domains::DISTRIBUTED_WORKER_KILLED,
            )
        })
    };
    // The worker logs each batch as it starts it: kill it right then.
    let started = std::iter::from_fn(|| lines.recv_timeout(LIMIT).ok())
        .any(|line| line.contains("batch ") && line.contains(" episodes"));
    doomed.kill();
    assert!(started, "the doomed worker never started a batch");
    let _survivor = worker("sim_survivor", domains::DISTRIBUTED_WORKER_KILLED);
    let over_dds = run.join().expect("the DDS run ended");
    assert!(
        in_process == over_dds,
        "the DDS run's log differs from the in-process one"
    );
}
