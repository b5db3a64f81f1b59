//! The same trial in process and as 1 + S processes over DDS in lockstep:
//! same deliveries, same trajectory bit for bit, same bag on a re-run; and a
//! missing or dying controller ends the episode with a clear error, never a
//! hang. Run inside `../shared/netns`; each test has its own ROS_DOMAIN_ID.

use std::io::Cursor;
use std::path::Path;
use std::time::Duration;

use controller::{Behaviour, GenomeFile, Network};
use integration_tests::{
    Node, assert_python_reads_bag, binary, controller, domains, genome_file, messages_of,
    require_dds,
};
use msgs::bag::BagReader;
use msgs::foraging_msgs::{EpisodeStatus, WheelVelocities};
use simulation::episode::{Scenario, SimulationSetting, run_episode_traced};
use simulation::trial::{TopicNames, TrialMetadata, TrialRecorder, record_trial};

/// Long enough for any trial here on a loaded 2-core machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(120);

const TICKS: u32 = 100;
const SEED: u64 = 17;

fn network(path: &Path) -> Network {
    Network::new(&GenomeFile::load(path).unwrap().genome)
}

/// Runs sim_node (with `extra` flags) and one controller_node per genome on
/// `domain`; the sim's stdout, and its trace and bag bytes.
fn dds_trial_with(
    dir: &Path,
    genomes: &[&Path],
    domain: u16,
    tag: &str,
    extra: &[&str],
) -> (String, Vec<u8>, Vec<u8>) {
    let trace = dir.join(format!("{tag}.csv"));
    let bag = dir.join(format!("{tag}.mcap"));
    let controllers: Vec<Node> = genomes
        .iter()
        .enumerate()
        .map(|(i, genome)| controller(genome, i, &[], domain))
        .collect();
    // Flags and ROS parameters mixed, as a launch file would pass them.
    let mut args = vec![
        "--trace",
        trace.to_str().unwrap(),
        "--bag",
        bag.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let sim = Node::start(
        &binary("sim_node"),
        &[
            args.as_slice(),
            &[
                "--ros-args",
                "-p",
                &format!("robots:={}", genomes.len()),
                "-p",
                &format!("ticks:={TICKS}"),
                "-p",
                &format!("seed:={SEED}"),
            ],
        ]
        .concat(),
        domain,
    );
    let (status, stdout) = sim.wait(LIMIT).expect("sim_node finished in time");
    assert!(status.success(), "sim_node failed: {status}");
    for controller in controllers {
        // SIGTERM is a clean shutdown: exit status 0.
        assert!(controller.terminate().success());
    }
    (
        stdout,
        std::fs::read(trace).unwrap(),
        std::fs::read(bag).unwrap(),
    )
}

/// [`dds_trial_with`] at the paper's setting.
fn dds_trial(dir: &Path, genomes: &[&Path], domain: u16, tag: &str) -> (String, Vec<u8>, Vec<u8>) {
    dds_trial_with(dir, genomes, domain, tag, &[])
}

#[test]
fn lockstep_over_dds_is_the_in_process_episode_bit_for_bit() {
    require_dds("lockstep_over_dds_is_the_in_process_episode_bit_for_bit");
    let dir = tempfile::tempdir().unwrap();
    // A specialist pair: robot 0 runs a dropper genome, robot 1 a collector genome.
    let dropper = genome_file(dir.path(), Behaviour::Dropper, 1);
    let collector = genome_file(dir.path(), Behaviour::Collector, 2);

    let setting = SimulationSetting {
        ticks: TICKS,
        ..SimulationSetting::PAPER
    };
    let scenario = Scenario::new(Behaviour::Generalist, 2, &setting);
    let (net_d, net_c) = (network(&dropper), network(&collector));
    let (result, trace) = run_episode_traced(&scenario, SEED, &[&net_d, &net_c]).unwrap();
    let mut expected = Vec::new();
    trace
        .write_csv(scenario.tick_seconds(), &mut expected)
        .unwrap();
    // The comparison means something only if the robots moved.
    assert_ne!(
        trace.ticks[0].robots[0].pose,
        trace.ticks[TICKS as usize].robots[0].pose
    );

    let (stdout, dds_trace, bag) = dds_trial(
        dir.path(),
        &[&dropper, &collector],
        domains::LOCKSTEP_BIT_FOR_BIT,
        "first",
    );
    assert_eq!(stdout.trim(), format!("deliveries: {}", result.deliveries));
    assert!(
        dds_trace == expected,
        "the DDS trajectory differs from the in-process one"
    );

    // The bag: a status per tick 0..T−1, the final state's, then FINISHED at
    // T × 0.1 s; one command per tick and robot.
    let reader = BagReader::from_bytes(bag.clone());
    let status: Vec<(u64, EpisodeStatus)> = reader.read_topic("/episode/status").unwrap();
    assert_eq!(status.len(), TICKS as usize + 2);
    let (last_time, last) = status.last().unwrap();
    assert_eq!(last.state, EpisodeStatus::STATE_FINISHED);
    assert_eq!(last.deliveries, result.deliveries);
    assert_eq!(*last_time, u64::from(TICKS) * 100_000_000);
    let commands: Vec<(u64, WheelVelocities)> = reader.read_topic("/footbot_1/cmd_wheels").unwrap();
    assert_eq!(commands.len(), TICKS as usize);
    // What rosbag2-based tools and Foxglove see: every message decodes the same.
    assert_python_reads_bag(&dir.path().join("first.mcap"));

    // The same trial recorded in process (as post-evaluation records it): the same
    // messages on the same topics, with the same QoS, at the same log times.
    let names = TopicNames::new("/", 2);
    let metadata = TrialMetadata::new(&scenario, SEED);
    let mut recorder = TrialRecorder::new(Cursor::new(Vec::new()), names, Some(&metadata)).unwrap();
    let recorded = record_trial(&scenario, SEED, SEED, &[&net_d, &net_c], &mut recorder).unwrap();
    assert_eq!(recorded, result);
    let in_process = BagReader::from_bytes(recorder.finish().unwrap().into_inner());
    assert_eq!(in_process.topics().unwrap(), reader.topics().unwrap());
    let (ours, dds) = (messages_of(&in_process), messages_of(&reader));
    assert_eq!(ours.len(), dds.len());
    for (k, (a, b)) in ours.iter().zip(&dds).enumerate() {
        assert!(
            a == b,
            "message {k}: in process {} at {}, over DDS {} at {}",
            a.0,
            a.1,
            b.0,
            b.1
        );
    }

    // A re-run records the same bytes: log time is simulation time.
    let (_, _, bag_again) = dds_trial(
        dir.path(),
        &[&dropper, &collector],
        domains::LOCKSTEP_BIT_FOR_BIT_AGAIN,
        "second",
    );
    assert!(bag_again == bag, "a re-run recorded a different bag");
}

#[test]
fn lockstep_at_another_tick_rate_is_the_in_process_episode_bit_for_bit() {
    require_dds("lockstep_at_another_tick_rate_is_the_in_process_episode_bit_for_bit");
    // 8 ticks per second: every tick lasts 0.125 s, in the physics, the stamps, the
    // trace and the bag's log times alike.
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist, 3);
    let setting = SimulationSetting::new(8, TICKS, SimulationSetting::PAPER.physics.substeps);
    let scenario = Scenario::new(Behaviour::Generalist, 2, &setting);
    let net = network(&genome);
    let (result, trace) = run_episode_traced(&scenario, SEED, &[&net, &net]).unwrap();
    let mut expected = Vec::new();
    trace.write_csv(0.125, &mut expected).unwrap();
    // At 10 Hz the same seed and genome give another trajectory: the rate matters.
    let paper = Scenario::new(
        Behaviour::Generalist,
        2,
        &SimulationSetting {
            ticks: TICKS,
            ..SimulationSetting::PAPER
        },
    );
    let (_, paper_trace) = run_episode_traced(&paper, SEED, &[&net, &net]).unwrap();
    assert_ne!(
        trace.ticks[TICKS as usize],
        paper_trace.ticks[TICKS as usize]
    );

    let (stdout, dds_trace, bag) = dds_trial_with(
        dir.path(),
        &[&genome, &genome],
        domains::LOCKSTEP_TICK_RATE,
        "rate8",
        &["--ticks-per-second", "8"],
    );
    assert_eq!(stdout.trim(), format!("deliveries: {}", result.deliveries));
    assert!(
        dds_trace == expected,
        "the DDS trajectory at 8 Hz differs from the in-process one"
    );
    let reader = BagReader::from_bytes(bag);
    let status: Vec<(u64, EpisodeStatus)> = reader.read_topic("/episode/status").unwrap();
    let (last_time, last) = status.last().unwrap();
    assert_eq!(last.state, EpisodeStatus::STATE_FINISHED);
    assert_eq!(*last_time, u64::from(TICKS) * 125_000_000);
    // The bag says the tick length, so it replays as recorded.
    let tick_seconds: Vec<String> = reader
        .metadata()
        .unwrap()
        .iter()
        .filter_map(|record| record.entries.get("tick_seconds").cloned())
        .collect();
    assert_eq!(tick_seconds, ["0.125"]);
    let metadata = TrialMetadata::new(&scenario, SEED);
    // The same trial recorded in process: the same messages at the same log times.
    let names = TopicNames::new("/", 2);
    let mut recorder = TrialRecorder::new(Cursor::new(Vec::new()), names, Some(&metadata)).unwrap();
    record_trial(&scenario, SEED, SEED, &[&net, &net], &mut recorder).unwrap();
    let in_process = BagReader::from_bytes(recorder.finish().unwrap().into_inner());
    let (ours, dds) = (messages_of(&in_process), messages_of(&reader));
    assert_eq!(ours.len(), dds.len());
    assert!(
        ours == dds,
        "the 8 Hz bags differ between in process and DDS"
    );
}

#[test]
fn a_controller_that_never_comes_is_named_and_the_episode_aborts() {
    require_dds("a_controller_that_never_comes_is_named_and_the_episode_aborts");
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist, 3);
    let bag = dir.path().join("aborted.mcap");
    let _only_robot_0 = Node::start(
        &binary("controller_node"),
        &["--genome", genome.to_str().unwrap(), "--robot", "0"],
        domains::LOCKSTEP_CONTROLLER_NEVER_COMES,
    );
    let mut sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "2",
            "--discovery-timeout",
            "3",
            "--bag",
            bag.to_str().unwrap(),
        ],
        domains::LOCKSTEP_CONTROLLER_NEVER_COMES,
    );
    let lines = sim.stderr_lines();
    let (status, _) = sim.wait(LIMIT).expect("sim_node gave up in time");
    assert!(!status.success());
    // The reader thread forwards stderr until the pipe closes.
    let errors: Vec<String> = lines.iter().collect();
    assert!(
        errors
            .iter()
            .any(|l| l.contains("no controller for footbot_1 after 3.0 s")),
        "{errors:#?}"
    );
    let status: Vec<(u64, EpisodeStatus)> = BagReader::open(&bag)
        .unwrap()
        .read_topic("/episode/status")
        .unwrap();
    let last = &status.last().unwrap().1;
    assert_eq!(last.state, EpisodeStatus::STATE_ABORTED);
    assert!(last.message.contains("footbot_1"));
}

#[test]
fn a_controller_killed_mid_episode_ends_it_with_a_clear_error() {
    require_dds("a_controller_killed_mid_episode_ends_it_with_a_clear_error");
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist, 4);
    let mut controllers: Vec<Node> = (0..2)
        .map(|i| {
            Node::start(
                &binary("controller_node"),
                &[
                    "--genome",
                    genome.to_str().unwrap(),
                    "--robot",
                    &i.to_string(),
                ],
                domains::LOCKSTEP_CONTROLLER_KILLED,
            )
        })
        .collect();
    // An episode far too long to end by itself during the test.
    let mut sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "2",
            "--ticks",
            "100000000",
            "--command-timeout",
            "1",
        ],
        domains::LOCKSTEP_CONTROLLER_KILLED,
    );
    let lines = sim.stderr_lines();
    // Kill robot 1's controller once the episode runs.
    for line in lines.iter() {
        if line.contains("controllers connected") {
            break;
        }
    }
    controllers[1].kill();
    let (status, _) = sim.wait(LIMIT).expect("sim_node gave up in time");
    assert!(!status.success());
    let errors: Vec<String> = lines.iter().collect();
    assert!(
        errors
            .iter()
            .any(|l| l.contains("controller of footbot_1 silent at tick")
                && l.contains("no command within 1.0 s")),
        "{errors:#?}"
    );
}

#[test]
fn a_controller_stalled_mid_episode_ends_it_with_the_reason_in_a_complete_bag() {
    require_dds("a_controller_stalled_mid_episode_ends_it_with_the_reason_in_a_complete_bag");
    const DOMAIN: u16 = domains::LOCKSTEP_CONTROLLER_STALLED;
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist, 4);
    let bag = dir.path().join("stalled.mcap");
    let controllers: Vec<Node> = (0..2)
        .map(|i| {
            Node::start(
                &binary("controller_node"),
                &[
                    "--genome",
                    genome.to_str().unwrap(),
                    "--robot",
                    &i.to_string(),
                ],
                DOMAIN,
            )
        })
        .collect();
    // An episode far too long to end by itself during the test.
    let mut sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "2",
            "--ticks",
            "100000000",
            "--command-timeout",
            "2",
            "--bag",
            bag.to_str().unwrap(),
        ],
        DOMAIN,
    );
    let lines = sim.stderr_lines();
    assert!(
        lines
            .iter()
            .any(|line| line.contains("controllers connected")),
        "the episode never started"
    );
    // Robot 1's controller stops (SIGSTOP) once some ticks have run: it stays in
    // DDS discovery but never answers again.
    std::thread::sleep(Duration::from_millis(500));
    let stalled = controllers[1].id().to_string();
    assert!(
        std::process::Command::new("kill")
            .args(["-STOP", &stalled])
            .status()
            .unwrap()
            .success()
    );
    let (status, _) = sim.wait(LIMIT).expect("sim_node gave up in time");
    let _ = std::process::Command::new("kill")
        .args(["-CONT", &stalled])
        .status();
    assert!(!status.success());
    let errors: Vec<String> = lines.iter().collect();
    let error = errors
        .iter()
        .find(|l| l.contains("controller of footbot_1 silent at tick"))
        .unwrap_or_else(|| panic!("no error naming footbot_1: {errors:#?}"));
    assert!(error.contains("no command within 2.0 s"), "{error}");
    let tick: u32 = error
        .split("silent at tick ")
        .nth(1)
        .and_then(|rest| rest.split(':').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no tick in {error}"));
    assert!(tick > 0, "stalled before the first tick");
    // The bag is finished (readable, summary and all) and holds every tick up to
    // the stall: each tick's state, and the commands of every tick stepped.
    let reader = BagReader::open(&bag).unwrap();
    let clock: Vec<(u64, msgs::rosgraph_msgs::Clock)> = reader.read_topic("/clock").unwrap();
    assert_eq!(clock.len(), tick as usize + 1);
    for robot in 0..2 {
        let commands: Vec<(u64, WheelVelocities)> = reader
            .read_topic(&format!("/footbot_{robot}/cmd_wheels"))
            .unwrap();
        assert_eq!(commands.len(), tick as usize, "robot {robot}");
    }
    // It says why the trial ended: the last status, and a metadata record.
    let status: Vec<(u64, EpisodeStatus)> = reader.read_topic("/episode/status").unwrap();
    let last = &status.last().unwrap().1;
    assert_eq!(last.state, EpisodeStatus::STATE_ABORTED);
    assert!(
        last.message.contains("footbot_1 silent"),
        "{}",
        last.message
    );
    let metadata = reader.metadata().unwrap();
    let end = metadata
        .iter()
        .find(|m| m.name == sim_node::node::TRIAL_END_METADATA)
        .expect("a trial_end metadata record");
    assert_eq!(end.entries["state"], "aborted");
    assert_eq!(end.entries["tick"], tick.to_string());
    assert_eq!(end.entries["reason"], last.message);
}

/// One lockstep trial of `genome` (both robots), episode seed `seed`, started on
/// `domain` beside whatever else runs there; the controllers are given `trial`.
/// Returns the simulator's node, to be waited for, and its controllers.
fn trial_beside(
    dir: &Path,
    genome: &Path,
    seed: u64,
    trial: u64,
    domain: u16,
    tag: &str,
) -> (Node, Vec<Node>) {
    let trial = trial.to_string();
    let controllers = (0..2)
        .map(|i| controller(genome, i, &["--trial-id", &trial], domain))
        .collect();
    let bag = dir.join(format!("{tag}.mcap"));
    let sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "2",
            "--ticks",
            &TICKS.to_string(),
            "--episode-seed",
            &seed.to_string(),
            "--trial-id",
            &trial,
            "--json",
            "--discovery-timeout",
            "60",
            "--bag",
            bag.to_str().unwrap(),
        ],
        domain,
    );
    (sim, controllers)
}

/// The bag of `genome`'s trial of episode seed `seed` and trial id `trial`, recorded
/// in process.
fn in_process_bag(genome: &Path, seed: u64, trial: u64) -> BagReader {
    let scenario = Scenario::new(
        Behaviour::Generalist,
        2,
        &SimulationSetting {
            ticks: TICKS,
            ..SimulationSetting::PAPER
        },
    );
    let net = network(genome);
    let metadata = TrialMetadata::new(&scenario, seed).with_trial(trial);
    let names = TopicNames::new("/", 2);
    let mut recorder = TrialRecorder::new(Cursor::new(Vec::new()), names, Some(&metadata)).unwrap();
    record_trial(&scenario, seed, trial, &[&net, &net], &mut recorder).unwrap();
    BagReader::from_bytes(recorder.finish().unwrap().into_inner())
}

#[test]
fn two_trials_on_one_domain_run_side_by_side_each_as_alone() {
    require_dds("two_trials_on_one_domain_run_side_by_side_each_as_alone");
    // Two experiments on one lab network: the same robot names and topics, other
    // genomes and seeds. Each sim and its controllers share a trial id (here the
    // seed, sim_node's default), and each ignores the other trial's messages.
    // Whether the two trials overlap depends on how fast each pair discovers itself:
    // under load the first can finish before the second's controllers speak. An
    // attempt without overlap proves nothing about ignoring the other trial, so it is
    // made again (each attempt's bags must still equal the in-process ones).
    const DOMAIN: u16 = domains::LOCKSTEP_TWO_TRIALS;
    const ATTEMPTS: usize = 3;
    let mut rejected = Vec::new();
    for _ in 0..ATTEMPTS {
        let heard_the_other = two_trials_side_by_side(DOMAIN);
        if heard_the_other.iter().all(|&n| n > 0) {
            return;
        }
        rejected.push(heard_the_other);
    }
    panic!(
        "in {ATTEMPTS} attempts the two trials never overlapped (foreign-trial commands \
         rejected per attempt: {rejected:?}), so ignoring the other trial was not shown"
    );
}

/// Runs the trials of seeds 3 and 4 on `domain` at once, checks that each bag equals
/// its trial's in process, and gives how many of the other trial's commands each
/// simulator rejected.
fn two_trials_side_by_side(domain: u16) -> Vec<u64> {
    let dir = tempfile::tempdir().unwrap();
    let genomes = [
        genome_file(dir.path(), Behaviour::Generalist, 5),
        genome_file(dir.path(), Behaviour::Generalist, 6),
    ];
    let started: Vec<_> = [3u64, 4]
        .iter()
        .zip(&genomes)
        .map(|(&seed, genome)| {
            let tag = format!("seed{seed}");
            (
                seed,
                trial_beside(dir.path(), genome, seed, seed, domain, &tag),
            )
        })
        .collect();
    let mut heard_the_other = Vec::new();
    for (seed, (sim, controllers)) in started {
        let (status, stdout) = sim.wait(LIMIT).expect("sim_node finished in time");
        assert!(
            status.success(),
            "the trial of seed {seed} failed: {status}"
        );
        heard_the_other.push(integration_tests::json_count(&stdout, "foreign_trial"));
        for controller in controllers {
            assert!(controller.terminate().success());
        }
    }
    for (seed, genome) in [3u64, 4].iter().zip(&genomes) {
        let dds = BagReader::open(dir.path().join(format!("seed{seed}.mcap"))).unwrap();
        let (ours, theirs) = (
            messages_of(&in_process_bag(genome, *seed, *seed)),
            messages_of(&dds),
        );
        assert_eq!(ours.len(), theirs.len(), "seed {seed}");
        if let Some(k) = (0..ours.len()).find(|&k| ours[k] != theirs[k]) {
            panic!(
                "seed {seed}: message {k} ({} at {} ns) differs from the trial's in process",
                theirs[k].0, theirs[k].1
            );
        }
    }
    heard_the_other
}

#[test]
fn two_trials_with_one_trial_id_on_one_domain_end_with_the_reason_not_a_mixed_result() {
    require_dds(
        "two_trials_with_one_trial_id_on_one_domain_end_with_the_reason_not_a_mixed_result",
    );
    // Two trials given the same trial id: each simulator hears two controllers per
    // robot. A trial may end cleanly only with the bag it has alone; the one that
    // hears the other's answers stops and says why.
    const DOMAIN: u16 = domains::LOCKSTEP_ONE_TRIAL_ID;
    let dir = tempfile::tempdir().unwrap();
    let genomes = [
        genome_file(dir.path(), Behaviour::Generalist, 5),
        genome_file(dir.path(), Behaviour::Generalist, 6),
    ];
    let started: Vec<_> = [3u64, 4]
        .iter()
        .zip(&genomes)
        .map(|(&seed, genome)| {
            let tag = format!("seed{seed}");
            let mut sim = trial_beside(dir.path(), genome, seed, 7, DOMAIN, &tag);
            let lines = sim.0.stderr_lines();
            (seed, genome, sim, lines)
        })
        .collect();
    let mut stopped = 0;
    for (seed, genome, (sim, controllers), lines) in started {
        let (status, _) = sim.wait(LIMIT).expect("sim_node finished in time");
        for controller in controllers {
            controller.terminate();
        }
        if status.success() {
            let dds = BagReader::open(dir.path().join(format!("seed{seed}.mcap"))).unwrap();
            let metadata = dds.metadata().unwrap();
            let trial_id = metadata
                .iter()
                .find_map(|record| record.entries.get("trial_id").cloned());
            assert_eq!(trial_id.as_deref(), Some("7"), "the bag names its trial id");
            let alone = in_process_bag(genome, seed, 7);
            assert!(
                messages_of(&alone) == messages_of(&dds),
                "seed {seed} exited 0 with a bag other than its own"
            );
        } else {
            stopped += 1;
            let errors: Vec<String> = lines.iter().collect();
            assert!(
                errors
                    .iter()
                    .any(|l| l.contains("two controllers answer footbot_")
                        && l.contains("--trial-id")),
                "seed {seed}: {errors:#?}"
            );
        }
    }
    assert!(stopped > 0, "neither trial noticed the other");
}
