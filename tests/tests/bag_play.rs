//! `bag play` onto DDS: a foreign DDS implementation (Eclipse Cyclone DDS, from
//! Python) receives what it publishes, typed and in order, and `bag record`
//! records it back to the same messages at the same log times. Run inside
//! `../shared/netns`; each test has its own ROS_DOMAIN_ID.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use integration_tests::{Node, bag_record, binary, controller, domains, require_dds, test_python};
use msgs::bag::BagReader;

const LIMIT: Duration = Duration::from_secs(120);

fn reference_bag() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../bags/reference/s2-specialists.mcap")
}

/// (topic, log time, CDR bytes) of every message on `topics`, in file order.
fn messages(bag: &BagReader, topics: &[&str]) -> Vec<(String, u64, Vec<u8>)> {
    bag.messages()
        .unwrap()
        .map(|m| m.unwrap())
        .filter(|m| topics.contains(&m.topic()))
        .map(|m| (m.topic().to_owned(), m.log_time(), m.cdr().to_vec()))
        .collect()
}

#[test]
fn a_cyclone_dds_subscriber_receives_what_bag_play_publishes_typed_and_in_order() {
    require_dds("a_cyclone_dds_subscriber_receives_what_bag_play_publishes_typed_and_in_order");
    let domain = domains::BAG_PLAY_CYCLONE;
    let python = test_python("cyclonedds");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bag_play_subscriber.py");
    let expected = BagReader::open(reference_bag()).unwrap();
    let sensors: Vec<(u64, msgs::foraging_msgs::FootBotSensors)> =
        expected.read_topic("/footbot_0/sensors").unwrap();
    let clock: Vec<(u64, msgs::rosgraph_msgs::Clock)> = expected.read_topic("/clock").unwrap();
    // Built before the subscriber starts: a first build of the binaries can take
    // longer than the subscriber's deadline.
    let evolution_node = binary("evolution_node");
    let subscriber = Command::new(python)
        .arg(&script)
        .args([domain.to_string(), sensors.len().to_string()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let player = Node::start(
        &evolution_node,
        &[
            "bag",
            "play",
            reference_bag().to_str().unwrap(),
            "--rate",
            "2",
            "--topics",
            "/clock,/footbot_0/sensors",
            "--wait-for-subscribers",
            // A raw DDS reader is not on the ROS graph that the player counts
            // subscribers in: it waits this long, then plays.
            "10",
        ],
        domain,
    );
    let (status, stdout) = player.wait(LIMIT).expect("bag play ended in time");
    assert!(status.success(), "bag play failed: {stdout}");
    let out = subscriber.wait_with_output().unwrap();
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "the Cyclone DDS subscriber failed:\n{said}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Each line: topic, stamp (ns) and, for sensors, the first light reading.
    let lines: Vec<&str> = said.lines().collect();
    let got_sensors: Vec<(u64, f64)> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("sensors "))
        .map(|l| {
            let (t, v) = l.split_once(' ').unwrap();
            (t.parse().unwrap(), v.parse().unwrap())
        })
        .collect();
    let want: Vec<(u64, f64)> = sensors
        .iter()
        .map(|(_, s)| {
            (
                u64::try_from(s.header.stamp.as_nanos()).unwrap(),
                s.light[0],
            )
        })
        .collect();
    assert_eq!(
        got_sensors, want,
        "sensors: every one, in order, with the recorded values"
    );
    let got_clock: Vec<u64> = lines
        .iter()
        .filter_map(|l| l.strip_prefix("clock "))
        .map(|t| t.parse().unwrap())
        .collect();
    assert!(
        !got_clock.is_empty() && got_clock.windows(2).all(|w| w[0] < w[1]),
        "clock not increasing: {got_clock:?}"
    );
    let all_clock: Vec<u64> = clock
        .iter()
        .map(|(_, c)| u64::try_from(c.clock.as_nanos()).unwrap())
        .collect();
    assert!(got_clock.iter().all(|t| all_clock.contains(t)));
}

#[test]
fn bag_record_records_what_bag_play_publishes() {
    require_dds("bag_record_records_what_bag_play_publishes");
    let domain = domains::BAG_PLAY_RECORD;
    let dir = tempfile::tempdir().unwrap();
    let output = dir.path().join("recorded.mcap");
    let topics = [
        "/footbot_0/sensors",
        "/footbot_1/cmd_wheels",
        "/episode/status",
        "/arena/markers",
    ];
    let recorder = bag_record(
        &output,
        &["--topics", &topics.join(","), "--until-finished"],
        domain,
    );
    let player = Node::start(
        &binary("evolution_node"),
        &[
            "bag",
            "play",
            reference_bag().to_str().unwrap(),
            "--rate",
            "2",
            "--topics",
            &topics.join(","),
            "--wait-for-subscribers",
            "30",
        ],
        domain,
    );
    let (status, _) = player.wait(LIMIT).expect("bag play ended in time");
    assert!(status.success());
    let (status, stdout) = recorder
        .wait(LIMIT)
        .expect("bag record stopped at the end of the episode");
    assert!(status.success(), "bag record failed: {stdout}");
    let recorded = BagReader::open(&output).unwrap();
    let expected = BagReader::open(reference_bag()).unwrap();
    // The control topics (keep last 16, reliable) and the status: every message,
    // in order, same bytes, same log times (the messages' own stamps).
    for topic in ["/footbot_0/sensors", "/footbot_1/cmd_wheels"] {
        assert_eq!(
            messages(&recorded, &[topic]),
            messages(&expected, &[topic]),
            "{topic}"
        );
    }
    let markers = messages(&recorded, &["/arena/markers"]);
    assert_eq!(markers.len(), 1);
    assert_eq!(markers[0].2, messages(&expected, &["/arena/markers"])[0].2);
    let status: Vec<(u64, msgs::foraging_msgs::EpisodeStatus)> =
        recorded.read_topic("/episode/status").unwrap();
    assert_eq!(
        status.last().unwrap().1.state,
        msgs::foraging_msgs::EpisodeStatus::STATE_FINISHED
    );
}

/// `bag record --until-finished` beside a lockstep trial of `sim_node` (which
/// ends 100 ticks in well under a second): the recorder stops at the episode's
/// end, and what it recorded of each topic is the simulator's own recording of
/// it (`sim_node --bag`) from some message on to the last, with no gap. The
/// recorder may join a topic late (the trial waits for the controller, not for
/// observers), but it must get the end: before sim_node kept its writers
/// through [`msgs::ros::LAST_SAMPLES_GRACE`], it dropped them right after the
/// last publish, a lost sample of the last ticks was never repaired, and the
/// recorder never saw the episode end (3 of 3 runs hung on this machine).
#[test]
fn bag_record_beside_a_lockstep_trial_records_its_end() {
    require_dds("bag_record_beside_a_lockstep_trial_records_its_end");
    let domain = domains::BAG_RECORD_BESIDE_LOCKSTEP;
    let dir = tempfile::tempdir().unwrap();
    let recorded = dir.path().join("recorded.mcap");
    let own = dir.path().join("own.mcap");
    let genome = integration_tests::genome_file(dir.path(), controller::Behaviour::Generalist, 3);
    let recorder = bag_record(&recorded, &["--robots", "1", "--until-finished"], domain);
    let mut controller = controller(&genome, 0, &[], domain);
    let sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "1",
            "--ticks",
            "100",
            "--bag",
            own.to_str().unwrap(),
            "--discovery-timeout",
            "90",
        ],
        domain,
    );
    let (status, _) = sim.wait(LIMIT).expect("sim_node finished in time");
    assert!(status.success(), "sim_node failed: {status}");
    let (status, stdout) = recorder
        .wait(LIMIT)
        .expect("bag record stopped at the end of the episode");
    assert!(status.success(), "bag record failed: {stdout}");
    controller.kill();
    assert!(
        stdout.contains("messages"),
        "bag record's summary: {stdout}"
    );

    let recorded = BagReader::open(&recorded).unwrap();
    let own = BagReader::open(&own).unwrap();
    let names = simulation::trial::TopicNames::new("/", 1);
    let robot = &names.robots[0];
    let topics = [
        &names.markers,
        &names.clock,
        &names.tf,
        &names.objects,
        &names.status,
        &robot.sensors,
        &robot.scan,
        &robot.commands,
    ];
    // The CDR bytes (which hold the stamps): a latched marker array arriving
    // late takes the last stamp seen as its log time.
    let payloads = |bag: &BagReader, topic: &str| -> Vec<Vec<u8>> {
        messages(bag, &[topic]).into_iter().map(|m| m.2).collect()
    };
    for topic in topics {
        let got = payloads(&recorded, topic);
        let sent = payloads(&own, topic);
        assert!(!got.is_empty(), "{topic}: nothing recorded");
        assert!(
            got.len() <= sent.len() && got[..] == sent[sent.len() - got.len()..],
            "{topic}: {} of {} messages recorded, not the trial's last ones",
            got.len(),
            sent.len()
        );
    }
}

/// `bag record --until-finished` whose simulator is stopped (SIGTERM) in the
/// middle of a free-running trial, so that no status ever says the episode
/// ended: the recorder stops once the status's publisher has left, says why,
/// and keeps what it recorded. Without `/episode/status` among the topics,
/// `--until-finished` is refused.
#[test]
fn bag_record_until_finished_stops_when_the_simulator_leaves_without_an_end() {
    require_dds("bag_record_until_finished_stops_when_the_simulator_leaves_without_an_end");
    let domain = domains::BAG_RECORD_UNTIL_FINISHED;
    let dir = tempfile::tempdir().unwrap();
    let recorded = dir.path().join("recorded.mcap");
    let refused = Command::new(binary("evolution_node"))
        .args(["bag", "record", "-o"])
        .arg(dir.path().join("refused.mcap"))
        .args(["--topics", "/clock", "--until-finished", "--domain"])
        .arg(domain.to_string())
        .output()
        .unwrap();
    assert!(!refused.status.success());
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(
        message.contains("--until-finished") && message.contains("/episode/status"),
        "{message}"
    );
    assert!(!dir.path().join("refused.mcap").exists());

    let genome = integration_tests::genome_file(dir.path(), controller::Behaviour::Generalist, 4);
    let mut recorder = bag_record(&recorded, &["--robots", "1", "--until-finished"], domain);
    let recorder_lines = recorder.stderr_lines();
    let mut controller = controller(&genome, 0, &[], domain);
    // 600 simulated seconds at real time: it is stopped long before its end.
    let mut sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "1",
            "--mode",
            "free-run",
            "--ticks",
            "6000",
            "--discovery-timeout",
            "90",
        ],
        domain,
    );
    let sim_lines = sim.stderr_lines();
    assert!(
        std::iter::from_fn(|| sim_lines.recv_timeout(LIMIT).ok())
            .any(|line| line.contains("controllers connected")),
        "the trial never started"
    );
    std::thread::sleep(Duration::from_secs(3));
    assert_eq!(sim.terminate().code(), Some(143), "sim_node on SIGTERM");
    let (status, _) = recorder
        .wait(LIMIT)
        .expect("bag record stopped once the simulator had left");
    assert!(status.success(), "bag record failed: {status}");
    controller.kill();
    assert!(
        std::iter::from_fn(|| recorder_lines.recv_timeout(Duration::from_secs(1)).ok())
            .any(|line| line.contains("left before the episode's end was received")),
        "bag record did not say why it stopped"
    );
    let statuses: Vec<(u64, msgs::foraging_msgs::EpisodeStatus)> = BagReader::open(&recorded)
        .unwrap()
        .read_topic("/episode/status")
        .unwrap();
    assert!(!statuses.is_empty(), "no status recorded");
    assert!(
        statuses
            .iter()
            .all(|(_, s)| s.state == msgs::foraging_msgs::EpisodeStatus::STATE_RUNNING),
        "a status said the episode ended"
    );
}

/// `bag record --until-finished` with nobody publishing the episode's status: it
/// says, after a few seconds, what it waits for and what stops it (before, it
/// waited forever, silently), and SIGTERM ends it with a whole, empty bag.
#[test]
fn bag_record_until_finished_with_nobody_publishing_says_what_it_waits_for() {
    require_dds("bag_record_until_finished_with_nobody_publishing_says_what_it_waits_for");
    let domain = domains::BAG_RECORD_NOBODY_PUBLISHING;
    let dir = tempfile::tempdir().unwrap();
    let recorded = dir.path().join("waiting.mcap");
    let mut recorder = bag_record(&recorded, &["--robots", "1", "--until-finished"], domain);
    let lines = recorder.stderr_lines();
    assert!(
        std::iter::from_fn(|| lines.recv_timeout(LIMIT).ok()).any(|line| line.contains(
            "bag record: no publisher of /episode/status after 5 s: --until-finished waits for \
             an episode to start and end (Ctrl-C or SIGTERM stops and keeps what was recorded; \
             --duration sets a limit)"
        )),
        "bag record never said what it waits for"
    );
    let status = recorder.terminate();
    assert!(status.success(), "bag record on SIGTERM: {status}");
    let scan = BagReader::open(&recorded).unwrap().scan().unwrap();
    assert!(scan.complete && scan.message_count == 0, "{scan:?}");
}
