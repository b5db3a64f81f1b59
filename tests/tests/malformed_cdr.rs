//! Malformed CDR from a foreign DDS peer (docs/RELIABILITY.md): a Cyclone DDS participant
//! (see malformed_cdr.py) publishes truncated, huge-length and invalid-UTF-8
//! samples under our type names on every topic the nodes subscribe to. Each node
//! skips and counts them and goes on: the simulator finishes its lockstep trial,
//! the controller keeps answering (its readings and its laser scans), `bag record`
//! keeps recording what decodes, a worker keeps serving, an evolution over DDS
//! writes the in-process run's log. Run inside
//! `../shared/netns`; needs Cyclone DDS's Python binding (`scripts/test`
//! installs it into target/python-venv).

use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::Receiver;
use std::time::Duration;

use controller::Behaviour;
use integration_tests::{
    Node, bag_record, binary, controller, domains, genome_file, json_count, require_dds,
    test_python,
};
use msgs::RosMessage;
use msgs::bag::BagReader;
use msgs::foraging_msgs::{EpisodeStatus, FootBotSensors, WheelVelocities};
use msgs::sensor_msgs::LaserScan;
use msgs::topics::{self, Topic};

/// Long enough for any wait here on a loaded 2-core machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(120);
const TICKS: u32 = 100;

/// Starts the hostile peer on `domain` for `seconds` against `targets`
/// (`rt/<topic>=<DDS type name>`); its stderr lines come on the receiver.
fn hostile_peer(domain: u16, seconds: u32, targets: &[&str]) -> (Child, Receiver<String>) {
    let python = test_python("cyclonedds");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/malformed_cdr.py");
    let mut child = Command::new(python)
        .arg(script)
        .args([domain.to_string(), seconds.to_string()])
        .args(targets)
        .env("ROS_DOMAIN_ID", domain.to_string())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starting malformed_cdr.py");
    let stderr = child.stderr.take().expect("piped stderr");
    let (send, receive) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        // Read to the end even when nobody listens: a closed pipe would kill the peer.
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            eprintln!("  peer| {line}");
            let _ = send.send(line);
        }
    });
    (child, receive)
}

/// The peer's target for a topic of the registry: its DDS topic and type names.
fn target<T: RosMessage>(topic: &Topic<T>) -> String {
    format!("rt{}={}", topic.resolve("/"), T::dds_type_name())
}

/// A one-robot lockstep `sim_node` of [`TICKS`] ticks on `domain`, printing its
/// result as JSON.
fn lockstep_trial(domain: u16) -> Node {
    let ticks = TICKS.to_string();
    Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "1",
            "--ticks",
            &ticks,
            "--json",
            "--discovery-timeout",
            "90",
        ],
        domain,
    )
}

/// Waits for the peer to end; fails unless every one of its writers matched.
fn peer_finished(mut peer: Child) -> u64 {
    let status = peer.wait().expect("waiting for the peer");
    let mut out = String::new();
    std::io::Read::read_to_string(&mut peer.stdout.take().unwrap(), &mut out).unwrap();
    assert!(status.success(), "the hostile peer failed: {status}");
    out.trim().parse().expect("the peer prints its rounds")
}

/// Whether a line saying `what` comes within the limit.
fn says(lines: &Receiver<String>, what: &str) -> bool {
    integration_tests::says(lines, what, LIMIT)
}

#[test]
fn malformed_commands_and_readings_are_skipped_and_counted() {
    require_dds("malformed_commands_and_readings_are_skipped_and_counted");
    const DOMAIN: u16 = domains::MALFORMED_COMMANDS;
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist, 7);
    let sim = lockstep_trial(DOMAIN);
    // Malformed commands first, before the trial starts (the controller is not
    // there yet): they wait in the simulator's reader and keep coming during it.
    let (commands_peer, commands_lines) = hostile_peer(
        DOMAIN,
        6,
        &["rt/footbot_0/cmd_wheels=foraging_msgs::msg::dds_::WheelVelocities_"],
    );
    assert!(
        says(&commands_lines, "all writers matched"),
        "the peer never matched the simulator's reader"
    );
    let mut controller = controller(&genome, 0, &[], DOMAIN);
    let controller_lines = controller.stderr_lines();
    let (readings_peer, _) = hostile_peer(
        DOMAIN,
        3,
        &["rt/footbot_0/sensors=foraging_msgs::msg::dds_::FootBotSensors_"],
    );

    let (status, stdout) = sim.wait(LIMIT).expect("sim_node finished in time");
    assert!(status.success(), "sim_node failed: {status}");
    let json = stdout.trim();
    assert_eq!(json_count(json, "ticks"), u64::from(TICKS), "{json}");
    assert!(json_count(json, "undecodable") > 0, "{json}");
    assert!(peer_finished(commands_peer) > 0);
    assert!(peer_finished(readings_peer) > 0);
    // The controller skipped the malformed readings and is still running: a
    // clean shutdown exits 0.
    assert!(
        says(&controller_lines, "ignored (1 so far)"),
        "the controller never reported a skipped reading"
    );
    assert!(controller.terminate().success());
}

#[test]
fn malformed_batches_do_not_stop_a_worker() {
    require_dds("malformed_batches_do_not_stop_a_worker");
    const DOMAIN: u16 = domains::MALFORMED_BATCHES;
    let mut worker = Node::start(
        &binary("sim_node"),
        &["--worker", "--name", "sim_target", "--threads", "1"],
        DOMAIN,
    );
    let lines = worker.stderr_lines();
    assert!(says(&lines, "ready with"), "the worker never got ready");
    let (peer, _) = hostile_peer(
        DOMAIN,
        2,
        &["rt/evolution/batches=foraging_msgs::msg::dds_::EvaluationBatch_"],
    );
    assert!(peer_finished(peer) > 0);
    assert!(
        says(&lines, "undecodable batch ignored (1 so far)"),
        "the worker never reported a skipped batch"
    );
    // Still serving: it leaves cleanly when asked.
    assert!(worker.terminate().success());
}

#[test]
fn malformed_heartbeats_and_results_do_not_stop_an_evolution() {
    require_dds("malformed_heartbeats_and_results_do_not_stop_an_evolution");
    const DOMAIN: u16 = domains::MALFORMED_HEARTBEATS;
    let dir = tempfile::tempdir().unwrap();
    let experiment = dir.path().join("tiny.toml");
    std::fs::write(
        &experiment,
        "name = \"tiny\"\nseed = 11\noutput_dir = \"out\"\nruns = 1\n\n\
         [ea]\npopulation = 8\n\n[simulation]\nepisode_seconds = 10\n\n\
         [behaviours.generalist]\nteam_sizes = [2]\ngenerations = 3\n",
    )
    .unwrap();
    let evolve = |workers: &str, sub: &str| {
        let run_dir = dir.path().join(sub);
        std::fs::create_dir_all(&run_dir).unwrap();
        let child = Command::new(binary("evolution_node"))
            .current_dir(&run_dir)
            // The worker starts only once the peer (a Python process, slow to start
            // on a loaded machine) has matched: far longer than that to wait for it.
            .args(["evolve", experiment.to_str().unwrap(), "--workers", workers])
            .args(["--discovery-timeout", "300"])
            .env("ROS_DOMAIN_ID", DOMAIN.to_string())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("running evolution_node");
        (
            child,
            run_dir.join("out/evolution/generalist-s2-run0/log.mcap"),
        )
    };
    let (reference, reference_log) = evolve("in-process", "in-process");
    assert!(reference.wait_with_output().unwrap().status.success());
    // The evolution starts with no worker (it waits for one, at most its
    // discovery timeout): the peer's writers match its readers, then a worker
    // comes while the malformed samples keep coming.
    let (mut over_dds, log) = evolve("dds", "dds");
    let stderr = over_dds.stderr.take().unwrap();
    let (send, lines) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            eprintln!("  evolve| {line}");
            let _ = send.send(line);
        }
    });
    let (peer, peer_lines) = hostile_peer(
        DOMAIN,
        5,
        &[
            "rt/evolution/workers=foraging_msgs::msg::dds_::WorkerStatus_",
            "rt/evolution/results=foraging_msgs::msg::dds_::EvaluationResults_",
        ],
    );
    assert!(
        says(&peer_lines, "all writers matched"),
        "the peer never matched the evolution node's readers"
    );
    let _worker = Node::start(
        &binary("sim_node"),
        &["--worker", "--name", "sim_honest", "--threads", "1"],
        DOMAIN,
    );
    assert!(peer_finished(peer) > 0);
    let status = over_dds.wait().unwrap();
    let seen: Vec<String> = lines.into_iter().collect();
    assert!(status.success(), "evolve failed: {status}");
    for what in ["unreadable heartbeat ignored", "unreadable results ignored"] {
        assert!(
            seen.iter().any(|l| l.contains(what)),
            "no {what:?} in the log"
        );
    }
    assert!(
        std::fs::read(log).unwrap() == std::fs::read(reference_log).unwrap(),
        "the DDS run's log differs from the in-process one"
    );
}

#[test]
fn malformed_scans_stop_neither_the_controller_nor_bag_record() {
    require_dds("malformed_scans_stop_neither_the_controller_nor_bag_record");
    const DOMAIN: u16 = domains::MALFORMED_SCANS;
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist, 7);
    let bag = dir.path().join("recorded.mcap");
    let (sensors, scan, commands, status) = (
        topics::SENSORS.of(0),
        topics::SCAN.of(0),
        topics::CMD_WHEELS.of(0),
        topics::EPISODE_STATUS,
    );
    let recorded = [
        sensors.resolve("/"),
        scan.resolve("/"),
        commands.resolve("/"),
        status.resolve("/"),
    ];
    let mut recorder = bag_record(
        &bag,
        &["--topics", &recorded.join(","), "--until-finished"],
        DOMAIN,
    );
    let recorder_lines = recorder.stderr_lines();
    let mut controller = controller(&genome, 0, &["--lidar-from-scan"], DOMAIN);
    let controller_lines = controller.stderr_lines();
    // Malformed scans (to the controller and the recorder) and episode statuses
    // (to the recorder) before the trial starts: both must have skipped some
    // before a good sample comes, and keep going.
    let (peer, peer_lines) = hostile_peer(DOMAIN, 4, &[&target(&scan), &target(&status)]);
    assert!(
        says(&peer_lines, "all writers matched"),
        "the peer never matched the controller's and the recorder's readers"
    );
    assert!(
        std::iter::from_fn(|| controller_lines.recv_timeout(LIMIT).ok())
            .any(|line| line.contains("ignored (1 so far)") && line.contains("scans")),
        "the controller never reported a skipped scan"
    );
    let mut skipped_by_recorder = vec![scan.resolve("/"), status.resolve("/")];
    for line in std::iter::from_fn(|| recorder_lines.recv_timeout(LIMIT).ok()) {
        if line.starts_with("bag record: ignored (") {
            skipped_by_recorder.retain(|topic| !line.contains(&format!("{topic}:")));
        }
        if skipped_by_recorder.is_empty() {
            break;
        }
    }
    assert!(
        skipped_by_recorder.is_empty(),
        "bag record never reported a skipped sample on {skipped_by_recorder:?}"
    );

    // The flood ends before the trial starts, so the trial's samples are the
    // only ones in flight: what follows shows the nodes back at normal work after
    // the malformed ones.
    assert!(peer_finished(peer) > 0);
    let sim = lockstep_trial(DOMAIN);
    let (sim_status, stdout) = sim.wait(LIMIT).expect("sim_node finished in time");
    assert!(sim_status.success(), "sim_node failed: {sim_status}");
    assert_eq!(
        json_count(stdout.trim(), "ticks"),
        u64::from(TICKS),
        "{stdout}"
    );
    // The controller answered every tick of the trial after the bad scans, and
    // is still running: a clean shutdown exits 0.
    assert!(controller.terminate().success());
    let (recorder_status, stdout) = recorder
        .wait(LIMIT)
        .expect("bag record stopped at the end of the episode");
    assert!(recorder_status.success(), "bag record failed: {stdout}");

    // What it recorded is the trial's samples, every one of them readable as its
    // topic's type: the malformed ones were not written.
    let recorded = BagReader::open(&bag).unwrap();
    let counts = [
        recorded
            .read_topic::<FootBotSensors>(&sensors.resolve("/"))
            .unwrap()
            .len(),
        recorded
            .read_topic::<LaserScan>(&scan.resolve("/"))
            .unwrap()
            .len(),
        recorded
            .read_topic::<WheelVelocities>(&commands.resolve("/"))
            .unwrap()
            .len(),
    ];
    assert!(
        counts.iter().all(|&n| n > 0),
        "{counts:?} messages recorded"
    );
    let statuses = recorded
        .read_topic::<EpisodeStatus>(&status.resolve("/"))
        .unwrap();
    assert!(
        statuses
            .last()
            .is_some_and(|(_, s)| s.state != EpisodeStatus::STATE_RUNNING),
        "the recording does not end with the episode's end"
    );
}
