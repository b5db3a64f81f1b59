//! A real ROS 2 stack on the other end: rclpy, rcl and rmw_fastrtps_cpp (Fast DDS) of
//! ROS 2 Jazzy and of Kilted, from PyPI's wheels, meet our nodes (see rclpy_peer.py).
//! Every test runs once per distribution.
//!
//! [`rclpy_meets_our_nodes`]: a free-running `sim_node` of two robots; robot 0 is
//! driven by rclpy's Twist on `/footbot_0/cmd_vel` (teleop), robot 1 by our
//! controller. Checked:
//! - **Graph**: rclpy lists our nodes, and every topic of theirs with the ROS type
//!   and QoS (reliability, durability) of the registry `msgs::topics`: every
//!   endpoint, none missing and none extra.
//! - **Messages**: rclpy decodes the standard-typed topics (`/clock`, `/objects`,
//!   `/arena/markers`, `/footbot_<i>/scan`); re-serialized by rclpy,
//!   every message received equals one of the trial's bag (`sim_node --bag`) byte
//!   for byte, and most of them arrive.
//! - **Commands**: rclpy's Twist drives robot 0: its pose on `/tf` (the bag's)
//!   moves, and the commands acted on are the Twist's wheel speeds.
//! - **Time**: an rclpy node with `use_sim_time` follows our `/clock`.
//!
//! Then: an observer alone ([`an_rclpy_observer_alone_gets_the_initial_state`]);
//! `bag play` → rclpy ([`rclpy_hears_what_bag_play_publishes`]); rclpy → `bag record`
//! ([`rclpy_publishes_what_bag_record_records`]); an rclpy lockstep controller with a
//! numpy port of the network, whose trial is ours bit for bit, and our own
//! `foraging_msgs` and `/tf` through rclpy
//! ([`an_rclpy_numpy_controller_runs_a_lockstep_trial_as_ours`]); rosidl's type
//! hashes of our messages ([`rosidl_type_hashes_of_our_messages_are_ours`]).
//!
//! Needs the wheels in `target/ros-jazzy-venv` and `target/ros-kilted-venv`, which
//! `scripts/test` installs (outside the netns) from scripts/ros-<distro>-requirements.txt,
//! with `foraging_msgs` and `tf2_msgs` built into them by rosidl (scripts/ros-msgs).
//! Without them each test fails, saying so. To leave them out knowingly, skip this
//! module: `cargo test --workspace -- --skip rclpy_peers::`, which libtest counts as
//! "filtered out". Run inside `../shared/netns`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use controller::Behaviour;
use controller::drive::DifferentialDrive;
use integration_tests::{Node, binary, controller, domains, genome_file, messages_of, require_dds};
use msgs::RosMessage;
use msgs::bag::BagReader;
use msgs::foraging_msgs::WheelVelocities;
use msgs::geometry_msgs::{PoseArray, Twist, Vector3};
use msgs::qos::{Durability, Reliability};
use msgs::rosgraph_msgs::Clock;
use msgs::sensor_msgs::LaserScan;
use msgs::tf2_msgs::TFMessage;
use msgs::topics::{self, Topic};
use msgs::visualization_msgs::MarkerArray;

const ROBOTS: usize = 2;
const TICKS: u32 = 60;
/// rclpy's teleop: 0.3 m/s ahead, turning left at 0.5 rad/s.
const TWIST: (f64, f64) = (0.3, 0.5);

/// The venv of `distro`'s wheels; fails, saying so, when it is not installed.
fn ros_python(distro: &str) -> PathBuf {
    let python = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../target/ros-{distro}-venv/bin/python"));
    let installed = Command::new(&python)
        .args(["-c", "import rclpy, rmw_fastrtps_cpp, geometry_msgs.msg, sensor_msgs.msg, rosgraph_msgs.msg, visualization_msgs.msg, foraging_msgs.msg, tf2_msgs.msg"])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        installed,
        "no rclpy of ROS 2 {distro} with our messages at {}: run scripts/test, which installs \
         scripts/ros-{distro}-requirements.txt there and builds foraging_msgs and tf2_msgs into it \
         (scripts/ros-msgs {distro}); or leave the rclpy tests out knowingly with \
         `cargo test -- --skip rclpy_peers::`",
        python.display()
    );
    python
}

/// The start of every rclpy test over DDS (`test`, of `distro`): fails it where DDS
/// tests may not run or the distribution is not installed; the venv's Python and a
/// scratch directory.
fn rclpy_test(test: &str, distro: &str) -> (PathBuf, tempfile::TempDir) {
    require_dds(test);
    (ros_python(distro), tempfile::tempdir().unwrap())
}

/// `rclpy_peer.py` run by `python` (a distribution's venv) on `domain`, over
/// rmw_fastrtps_cpp; its arguments follow.
fn rclpy_peer(python: &Path, domain: u16) -> Command {
    let mut command = Command::new(python);
    command
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/rclpy_peer.py"))
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp");
    command
}

fn reliability(r: Reliability) -> &'static str {
    match r {
        Reliability::Reliable => "reliable",
        Reliability::BestEffort => "best_effort",
    }
}

fn durability(d: Durability) -> &'static str {
    match d {
        Durability::Volatile => "volatile",
        Durability::TransientLocal => "transient_local",
    }
}

/// One endpoint as rclpy should list it, in JSON.
fn endpoint<T: RosMessage>(topic: &Topic<T>, namespace: &str, kind: &str, node: &str) -> String {
    let policies = topic.qos().policies;
    format!(
        r#"{{"topic": "{}", "type": "{}", "kind": "{kind}", "node": "{node}", "namespace": "{namespace}", "reliability": "{}", "durability": "{}"}}"#,
        topic.resolve(namespace),
        T::TYPE_NAME,
        reliability(policies.reliability),
        durability(policies.durability)
    )
}

/// What rclpy must see of a free-running sim_node of [`ROBOTS`] robots and robot
/// 1's controller_node, from the registry `msgs::topics`; and what it subscribes to.
fn expected_graph() -> String {
    let sim = |e: &mut Vec<String>| {
        e.push(endpoint(&topics::CLOCK, "/", "publisher", "sim_node"));
        e.push(endpoint(&topics::TF, "/", "publisher", "sim_node"));
        e.push(endpoint(&topics::OBJECTS, "/", "publisher", "sim_node"));
        e.push(endpoint(&topics::MARKERS, "/", "publisher", "sim_node"));
        e.push(endpoint(
            &topics::EPISODE_STATUS,
            "/",
            "publisher",
            "sim_node",
        ));
        for i in 0..ROBOTS {
            e.push(endpoint(
                &topics::SENSORS.of(i),
                "/",
                "publisher",
                "sim_node",
            ));
            e.push(endpoint(&topics::SCAN.of(i), "/", "publisher", "sim_node"));
            e.push(endpoint(
                &topics::CMD_WHEELS.of(i),
                "/",
                "subscription",
                "sim_node",
            ));
            e.push(endpoint(
                &topics::CMD_VEL.of(i),
                "/",
                "subscription",
                "sim_node",
            ));
        }
    };
    let mut endpoints = Vec::new();
    sim(&mut endpoints);
    // Robot 1's controller, in /footbot_1 (default output: cmd_wheels).
    endpoints.push(endpoint(
        &topics::SENSORS.own(),
        "/footbot_1",
        "subscription",
        "controller_node",
    ));
    endpoints.push(endpoint(
        &topics::CMD_WHEELS.own(),
        "/footbot_1",
        "publisher",
        "controller_node",
    ));
    let mut subscribe = vec![
        subscribed(&topics::CLOCK),
        subscribed(&topics::OBJECTS),
        subscribed(&topics::MARKERS),
    ];
    subscribe.extend((0..ROBOTS).map(|i| subscribed(&topics::SCAN.of(i))));
    format!(
        r#"{{"nodes": [["sim_node", "/"], ["controller_node", "/footbot_1"]], "endpoints": [{}], "subscribe": [{}], "twist_topic": "{}", "twist": [{}, {}]}}"#,
        endpoints.join(", "),
        subscribe.join(", "),
        topics::CMD_VEL.of(0).resolve("/"),
        TWIST.0,
        TWIST.1
    )
}

fn subscribed<T: RosMessage>(topic: &Topic<T>) -> String {
    format!(
        r#"["{}", "{}", "{}"]"#,
        topic.resolve("/"),
        T::TYPE_NAME,
        durability(topic.qos().policies.durability)
    )
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

fn rclpy_meets_our_nodes(distro: &str, domain: u16) {
    let (python, dir) = rclpy_test(
        &format!("rclpy_{distro}_sees_decodes_drives_and_follows_our_nodes"),
        distro,
    );
    let expected = dir.path().join("expected.json");
    std::fs::write(&expected, expected_graph()).unwrap();
    let received = dir.path().join("received.txt");
    let bag = dir.path().join("trial.mcap");
    let genome = genome_file(dir.path(), Behaviour::Generalist, 3);
    // binary() builds the nodes first: not on the peer's clock.
    let (sim_binary, _) = (binary("sim_node"), binary("controller_node"));
    let start = Instant::now();
    let peer = rclpy_peer(&python, domain)
        .arg(&expected)
        .arg(&received)
        .arg("120")
        .stdout(std::process::Stdio::inherit())
        .spawn()
        .unwrap();
    let sim = Node::start(
        &sim_binary,
        &[
            "--robots",
            &ROBOTS.to_string(),
            "--mode",
            "free-run",
            "--ticks",
            &TICKS.to_string(),
            "--real-time-factor",
            "2",
            "--discovery-timeout",
            "60",
            "--bag",
            bag.to_str().unwrap(),
        ],
        domain,
    );
    let robot_1 = controller(&genome, 1, &[], domain);
    let (status, _) = sim
        .wait(Duration::from_secs(150))
        .expect("sim_node finished in time");
    assert!(status.success(), "sim_node failed: {status}");
    let output = peer.wait_with_output().unwrap();
    assert!(robot_1.terminate().success());
    assert!(
        output.status.success(),
        "the rclpy {distro} peer failed (its stderr above)"
    );

    // Messages: every one rclpy decoded, serialized again by rclpy, is the bag's.
    let reader = BagReader::open(&bag).unwrap();
    let mut in_bag: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for message in reader.messages().unwrap() {
        let message = message.unwrap();
        in_bag
            .entry(message.topic().to_owned())
            .or_default()
            .insert(hex(message.cdr()));
    }
    let text = std::fs::read_to_string(&received).unwrap();
    let mut got: BTreeMap<&str, usize> = BTreeMap::new();
    for line in text.lines() {
        let (topic, bytes) = line.split_once(' ').unwrap();
        assert!(
            in_bag.get(topic).is_some_and(|set| set.contains(bytes)),
            "rclpy {distro} received on {topic} a message the bag does not hold: {bytes}"
        );
        *got.entry(topic).or_default() += 1;
    }
    let counted = |topic: &str| reader.read_topic::<Clock>(topic).map(|m| m.len());
    let clocks = counted("/clock").unwrap();
    let markers = reader.read_topic::<MarkerArray>("/arena/markers").unwrap();
    assert_eq!(markers.len(), 1);
    assert_eq!(
        got.get("/arena/markers"),
        Some(&1),
        "the latched markers: {got:?}"
    );
    // Depth-1 writers may replace a sample before it is acknowledged: most arrive.
    let objects = reader.read_topic::<PoseArray>("/objects").unwrap().len();
    for (topic, total) in [
        ("/clock".to_owned(), clocks),
        ("/objects".to_owned(), objects),
        (
            "/footbot_0/scan".to_owned(),
            reader
                .read_topic::<LaserScan>("/footbot_0/scan")
                .unwrap()
                .len(),
        ),
        (
            "/footbot_1/scan".to_owned(),
            reader
                .read_topic::<LaserScan>("/footbot_1/scan")
                .unwrap()
                .len(),
        ),
    ] {
        let n = got.get(topic.as_str()).copied().unwrap_or(0);
        assert!(
            n * 2 > total,
            "rclpy {distro} decoded {n} of the {total} messages on {topic}"
        );
    }

    // Commands: robot 0 obeyed rclpy's Twist, and its pose on /tf moved.
    let twist = Twist {
        linear: Vector3 {
            x: TWIST.0,
            y: 0.0,
            z: 0.0,
        },
        angular: Vector3 {
            x: 0.0,
            y: 0.0,
            z: TWIST.1,
        },
    };
    let wheels = DifferentialDrive::FOOT_BOT.wheel_speeds(&twist);
    let commands = reader
        .read_topic::<WheelVelocities>("/footbot_0/cmd_wheels")
        .unwrap();
    let driven = commands
        .iter()
        .filter(|(_, c)| (c.left, c.right) == (wheels.left, wheels.right))
        .count();
    assert!(
        driven * 2 > commands.len()
            && commands.iter().all(|(_, c)| (c.left, c.right) == (0.0, 0.0)
                || (c.left, c.right) == (wheels.left, wheels.right)),
        "robot 0's commands acted on: {commands:?}"
    );
    let pose = |tf: &TFMessage| {
        let t = tf
            .transforms
            .iter()
            .find(|t| t.child_frame_id == "footbot_0/base_link")
            .expect("footbot_0 on /tf");
        (t.transform.translation.x, t.transform.translation.y)
    };
    let tf = reader.read_topic::<TFMessage>("/tf").unwrap();
    let (first, last) = (pose(&tf[0].1), pose(&tf[tf.len() - 1].1));
    let moved = (last.0 - first.0).hypot(last.1 - first.1);
    assert!(moved > 0.1, "robot 0 moved {moved} m on /tf");
    eprintln!(
        "rclpy {distro}: {:.1} s; received {got:?}; robot 0 moved {moved:.3} m",
        start.elapsed().as_secs_f64()
    );
}

#[test]
fn rclpy_jazzy_sees_decodes_drives_and_follows_our_nodes() {
    rclpy_meets_our_nodes("jazzy", domains::RCLPY_JAZZY_MEETS);
}

#[test]
fn rclpy_kilted_sees_decodes_drives_and_follows_our_nodes() {
    rclpy_meets_our_nodes("kilted", domains::RCLPY_KILTED_MEETS);
}

/// An observer alone: with no controller connected, a free-running `sim_node`
/// serves rclpy the latched markers and, again and again while it waits, the
/// initial `/clock` (at 0), `/objects` and scans, and says what it waits for.
fn an_rclpy_observer_alone_gets_the_initial_state(distro: &str, domain: u16) {
    let (python, dir) = rclpy_test(
        &format!("an_rclpy_{distro}_observer_alone_gets_the_initial_state"),
        distro,
    );
    let expected = dir.path().join("expected.json");
    std::fs::write(&expected, expected_graph()).unwrap();
    let sim_binary = binary("sim_node");
    let start = Instant::now();
    let mut sim = Node::start(
        &sim_binary,
        &[
            "--robots",
            &ROBOTS.to_string(),
            "--mode",
            "free-run",
            "--discovery-timeout",
            "60",
        ],
        domain,
    );
    let lines = sim.stderr_lines();
    let status = rclpy_peer(&python, domain)
        .arg("observe")
        .arg(&expected)
        .status()
        .unwrap();
    assert!(
        status.success(),
        "the rclpy {distro} observer got too little (its stderr above)"
    );
    let said: Vec<String> = lines.try_iter().collect();
    assert!(
        said.iter().any(|l| l.contains("waiting up to 60.0 s")
            && l.contains("footbot_0, footbot_1")
            && l.contains("cmd_vel")
            && l.contains("/clock, /tf, /objects")),
        "sim_node did not say what it waits for: {said:?}"
    );
    sim.kill();
    eprintln!(
        "rclpy {distro} observer: {:.1} s",
        start.elapsed().as_secs_f64()
    );
}

#[test]
fn an_rclpy_jazzy_observer_alone_gets_the_initial_state() {
    an_rclpy_observer_alone_gets_the_initial_state("jazzy", domains::RCLPY_JAZZY_OBSERVER);
}

#[test]
fn an_rclpy_kilted_observer_alone_gets_the_initial_state() {
    an_rclpy_observer_alone_gets_the_initial_state("kilted", domains::RCLPY_KILTED_OBSERVER);
}

/// `bag play` onto rclpy: a node that reads 4 of the reference bag's 11 topics
/// (standard types of ROS 2's own wheels) receives every message of them, in order,
/// byte for byte. The player,
/// told to wait for subscribers, starts once the listener's 4 are matched and no
/// other is (not after its whole limit), and names the 7 topics nobody reads.
///
/// "Byte for byte" is rclpy's serialization of what it decoded, with its CDR
/// alignment padding set to 0 (`serialized` in rclpy_peer.py): Fast CDR leaves
/// padding unwritten, so now and then it holds heap garbage (the 2 bytes after
/// `/objects`' frame id "arena", e.g. `3366`, ASCII of an earlier hex line: in about
/// a third of Kilted's runs here). The peer's padding layout must span exactly
/// rclpy's bytes; every other byte is compared as rclpy wrote it. docs/ROS2.md
/// ("Tested against a real ROS 2 stack") says why.
fn rclpy_hears_what_bag_play_publishes(distro: &str, domain: u16) {
    let (python, dir) = rclpy_test(
        &format!("rclpy_{distro}_hears_what_bag_play_publishes"),
        distro,
    );
    let expected = dir.path().join("listen.json");
    let listened = [
        subscribed(&topics::CLOCK),
        subscribed(&topics::SCAN.of(0)),
        subscribed(&topics::OBJECTS),
        subscribed(&topics::MARKERS),
    ];
    std::fs::write(
        &expected,
        format!(r#"{{"subscribe": [{}]}}"#, listened.join(", ")),
    )
    .unwrap();
    let received = dir.path().join("received.txt");
    let player_binary = binary("evolution_node");
    let start = Instant::now();
    let mut listener = rclpy_peer(&python, domain)
        .arg("listen")
        .arg(&expected)
        .arg(&received)
        .arg("120")
        .stdout(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut ready = String::new();
    std::io::BufRead::read_line(
        &mut std::io::BufReader::new(listener.stdout.take().unwrap()),
        &mut ready,
    )
    .unwrap();
    assert_eq!(
        ready, "listening\n",
        "the rclpy {distro} listener did not start"
    );
    let bag = Path::new(env!("CARGO_MANIFEST_DIR")).join("../bags/reference/s2-specialists.mcap");
    let listening = start.elapsed();
    let mut player = Node::start(
        &player_binary,
        &[
            "bag",
            "play",
            bag.to_str().unwrap(),
            "--wait-for-subscribers",
            "90",
        ],
        domain,
    );
    let said = player.stderr_lines();
    let (status, _) = player
        .wait(Duration::from_secs(150))
        .expect("bag play ended in time");
    let played = start.elapsed();
    assert!(status.success(), "bag play: {status}");
    assert!(
        listener.wait().unwrap().success(),
        "the rclpy {distro} listener failed"
    );
    eprintln!(
        "rclpy {distro} listener: listening at {:.1} s, bag play done at {:.1} s, listener done at {:.1} s",
        listening.as_secs_f64(),
        played.as_secs_f64(),
        start.elapsed().as_secs_f64()
    );
    let said: Vec<String> = said.try_iter().collect();
    assert!(
        said.iter().any(|l| l.starts_with(
            "bag play: 1 s after the last topic matched, no other was; playing 4 of 11 topics to subscribers (no subscriber on /episode/status, /footbot_0/cmd_wheels, /footbot_0/sensors, /footbot_1/cmd_wheels, /footbot_1/scan, /footbot_1/sensors, /tf)"
        )),
        "bag play did not start on the settled subscribers: {said:?}"
    );
    let reader = BagReader::open(&bag).unwrap();
    let names: Vec<String> = [
        topics::CLOCK.resolve("/"),
        topics::SCAN.of(0).resolve("/"),
        topics::OBJECTS.resolve("/"),
        topics::MARKERS.resolve("/"),
    ]
    .into();
    // Per topic, in order: the bag's messages, and rclpy's re-serialization of those
    // it heard (a reliable KEEP_ALL reader of a single writer gets them in order).
    let mut in_bag: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for message in reader.messages().unwrap() {
        let message = message.unwrap();
        if names.iter().any(|n| n == message.topic()) {
            in_bag
                .entry(message.topic().to_owned())
                .or_default()
                .push(hex(message.cdr()));
        }
    }
    let mut heard: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for line in std::fs::read_to_string(&received).unwrap().lines() {
        let (topic, bytes) = line.split_once(' ').unwrap();
        heard
            .entry(topic.to_owned())
            .or_default()
            .push(bytes.to_owned());
    }
    assert_eq!(
        in_bag.values().map(Vec::len).sum::<usize>(),
        1 + 51 + 51 + 51
    );
    let counts: Vec<(&String, usize, usize)> = names
        .iter()
        .map(|n| {
            let len = |m: &BTreeMap<String, Vec<String>>| m.get(n).map_or(0, Vec::len);
            (n, len(&heard), len(&in_bag))
        })
        .collect();
    let differences = differing_messages(&heard, &in_bag);
    assert!(
        differences.is_empty(),
        "rclpy {distro} heard other messages than the bag's: (topic, heard, in the bag) {counts:?}; \
         {} heard differ from the bag's at the same index; the first:\n{}",
        differences.len(),
        differences
            .iter()
            .take(5)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

/// The messages of `heard` that differ from `in_bag`'s at the same index of the
/// same topic (or that `in_bag` lacks), each told as topic, index, lengths, first
/// differing byte and both in hex; and each of `in_bag` that was not heard.
fn differing_messages(
    heard: &BTreeMap<String, Vec<String>>,
    in_bag: &BTreeMap<String, Vec<String>>,
) -> Vec<String> {
    let empty = Vec::new();
    let mut differences = Vec::new();
    for topic in heard.keys().chain(in_bag.keys()).collect::<BTreeSet<_>>() {
        let (got, want) = (
            heard.get(topic).unwrap_or(&empty),
            in_bag.get(topic).unwrap_or(&empty),
        );
        for i in 0..got.len().max(want.len()) {
            match (got.get(i), want.get(i)) {
                (Some(g), Some(w)) if g == w => {}
                (Some(g), Some(w)) => {
                    let offset = g
                        .as_bytes()
                        .chunks(2)
                        .zip(w.as_bytes().chunks(2))
                        .position(|(a, b)| a != b)
                        .unwrap_or(g.len().min(w.len()) / 2);
                    let also = want
                        .iter()
                        .position(|b| b == g)
                        .map_or("in no message of the bag".to_owned(), |j| {
                            format!("the bag's message {j}")
                        });
                    differences.push(format!(
                        "  {topic} #{i}: {} bytes heard, {} in the bag, first differing byte {offset}; \
                         heard ({also}) {g}; bag {w}",
                        g.len() / 2,
                        w.len() / 2
                    ));
                }
                (Some(g), None) => differences.push(format!(
                    "  {topic} #{i}: heard beyond the bag's {}: {g}",
                    want.len()
                )),
                (None, Some(w)) => differences.push(format!("  {topic} #{i}: not heard: {w}")),
                (None, None) => unreachable!(),
            }
        }
    }
    differences
}

#[test]
fn rclpy_jazzy_hears_what_bag_play_publishes() {
    rclpy_hears_what_bag_play_publishes("jazzy", domains::RCLPY_JAZZY_BAG_PLAY);
}

#[test]
fn rclpy_kilted_hears_what_bag_play_publishes() {
    rclpy_hears_what_bag_play_publishes("kilted", domains::RCLPY_KILTED_BAG_PLAY);
}

/// A value as `serde_json` gives it, with every float replaced by `{"bits": <the
/// f64's bits>}` (an `f32` field is widened to `f64` first, exactly): how the rclpy
/// publisher takes exact values, and how `rosbags_values.py` reports them.
fn exact(value: serde_json::Value) -> serde_json::Value {
    use serde_json::Value;
    match value {
        Value::Number(n) if n.is_f64() => {
            serde_json::json!({"bits": n.as_f64().expect("a float").to_bits()})
        }
        Value::Array(items) => Value::Array(items.into_iter().map(exact).collect()),
        Value::Object(fields) => Value::Object(
            fields
                .into_iter()
                .map(|(name, v)| (name, exact(v)))
                .collect(),
        ),
        other => other,
    }
}

/// What the rclpy publisher sends, per topic: the messages (typed, to compare),
/// and the same in JSON for it.
struct Published {
    topic: String,
    type_name: &'static str,
    durability: &'static str,
    messages: Vec<serde_json::Value>,
    cdr: Vec<Vec<u8>>,
    hash: String,
}

impl Published {
    fn new<T: RosMessage + serde::Serialize>(topic: &Topic<T>, messages: &[T]) -> Published {
        Published {
            topic: topic.resolve("/"),
            type_name: T::TYPE_NAME,
            durability: durability(topic.qos().policies.durability),
            messages: messages
                .iter()
                .map(|m| exact(serde_json::to_value(m).unwrap()))
                .collect(),
            cdr: messages.iter().map(msgs::encode_cdr).collect(),
            hash: msgs::type_hash::type_hash::<T>(),
        }
    }

    fn json(&self) -> serde_json::Value {
        serde_json::json!([self.topic, self.type_name, self.durability, self.messages])
    }
}

/// The messages an rclpy node publishes to `bag record`: standard types (a teleop's
/// `Twist`s on cmd_vel, `/clock`, a scan, `/objects`, the latched markers), `/tf`
/// through the `tf2_msgs` that scripts/ros-msgs generates, and our own
/// `foraging_msgs` (sensors, wheel commands; the episode's statuses, last). Values
/// chosen to catch a lost bit: −0.0, subnormals, the largest finite f64, u64::MAX,
/// non-ASCII text. (Not NaN nor ±∞: JSON, which carries them to the publisher, has
/// none. Not f32::MAX either: rosidl_generator_py's setters refuse a float32 above
/// 3.402823466e+38, and f32::MAX is 3.4028234663852886e+38, so rclpy cannot publish
/// it from Python; 3.4e38 instead.)
fn published_to_the_recorder() -> Vec<Published> {
    use msgs::builtin_interfaces::{Duration as RosDuration, Time};
    use msgs::foraging_msgs::{EpisodeStatus, FootBotSensors};
    use msgs::geometry_msgs::{Point, Pose, Quaternion, Transform, TransformStamped};
    use msgs::std_msgs::{ColorRGBA, Header};
    use msgs::visualization_msgs::Marker;
    let header = |sec, nanosec, frame: &str| Header {
        stamp: Time { sec, nanosec },
        frame_id: frame.into(),
    };
    let v = |x, y, z| Vector3 { x, y, z };
    let twists = [
        (v(0.3, 0.0, 0.0), v(0.0, 0.0, 0.5)),
        (
            v(-0.0, 5e-324, -2.2250738585072014e-308),
            v(1.0 / 3.0, -0.1, 1e300),
        ),
        (
            v(f64::MAX, -f64::MAX, f64::MIN_POSITIVE),
            v(-1.5, 0.0, -0.0),
        ),
    ]
    .map(|(linear, angular)| Twist { linear, angular });
    let clocks = [(0, 0), (1, 500_000_000), (i32::MAX, 999_999_999)].map(|(sec, nanosec)| Clock {
        clock: Time { sec, nanosec },
    });
    let scan = LaserScan {
        header: header(1, 500_000_000, "footbot_0/base_link"),
        angle_min: -std::f32::consts::PI,
        angle_max: std::f32::consts::PI,
        angle_increment: 0.1,
        time_increment: 0.0,
        scan_time: 0.1,
        range_min: 0.01,
        range_max: 3.4e38,
        ranges: vec![0.1, 1.0e-45, -0.0, 3.4e38, 2.5],
        intensities: vec![],
    };
    let pose = |x, y| Pose {
        position: Point { x, y, z: 0.0 },
        orientation: Quaternion {
            x: 0.0,
            y: 0.0,
            z: (0.7f64).sin(),
            w: (0.7f64).cos(),
        },
    };
    let objects = PoseArray {
        header: header(1, 500_000_000, "arena"),
        poses: vec![pose(0.1, -0.2), pose(-1.25, 2.0 / 3.0)],
    };
    let transform = |robot: usize, x| TransformStamped {
        header: header(2, 0, "arena"),
        child_frame_id: format!("footbot_{robot}/base_link"),
        transform: Transform {
            translation: v(x, -x / 7.0, 0.0),
            rotation: pose(0.0, 0.0).orientation,
        },
    };
    let tf = [
        TFMessage {
            transforms: vec![transform(0, 0.5), transform(1, -0.75)],
        },
        TFMessage {
            transforms: vec![transform(0, 0.1 + 0.2)],
        },
    ];
    let markers = MarkerArray {
        markers: vec![Marker {
            header: header(0, 0, "arena"),
            ns: "arena".into(),
            id: 7,
            r#type: Marker::TEXT_VIEW_FACING,
            pose: pose(0.0, 1.0),
            scale: v(0.1, 0.1, 0.1),
            color: ColorRGBA {
                r: 1.0,
                g: 0.5,
                b: 0.1,
                a: 1.0,
            },
            lifetime: RosDuration { sec: 0, nanosec: 1 },
            points: vec![Point {
                x: 1.0,
                y: 2.0,
                z: 3.0,
            }],
            text: "Nest ✓ (Zielbereich, zone d'arrivée)".into(),
            ..Marker::default()
        }],
    };
    let mut sensors = FootBotSensors {
        header: header(3, 100_000_000, "footbot_0/base_link"),
        trial: u64::MAX,
        ..FootBotSensors::default()
    };
    for (k, x) in sensors
        .light
        .iter_mut()
        .chain(&mut sensors.proximity)
        .chain(&mut sensors.ground)
        .chain(&mut sensors.lidar)
        .enumerate()
    {
        *x = k as f64 * 0.1 - 1e-17;
    }
    let wheels = [(0.25, 1.0 / 3.0), (-0.0, 1.0)].map(|(left, right)| WheelVelocities {
        header: header(3, 100_000_000, "footbot_0/base_link"),
        trial: 1 << 63,
        left,
        right,
    });
    let status = |state, tick, message: &str| EpisodeStatus {
        header: header(4, 0, ""),
        tick,
        ticks_total: 40,
        deliveries: 3,
        seed: u64::MAX - 1,
        state,
        message: message.into(),
    };
    vec![
        Published::new(&topics::CMD_VEL.of(0), &twists),
        Published::new(&topics::CLOCK, &clocks),
        Published::new(&topics::SCAN.of(0), &[scan]),
        Published::new(&topics::OBJECTS, &[objects]),
        Published::new(&topics::MARKERS, &[markers]),
        Published::new(&topics::TF, &tf),
        Published::new(&topics::SENSORS.of(0), &[sensors]),
        Published::new(&topics::CMD_WHEELS.of(0), &wheels),
        // Last: the recorder stops (--until-finished) at the second.
        Published::new(
            &topics::EPISODE_STATUS,
            &[
                status(EpisodeStatus::STATE_RUNNING, 39, ""),
                status(EpisodeStatus::STATE_FINISHED, 40, "fertig: 3 Lieferungen ✓"),
            ],
        ),
    ]
}

/// rclpy → `bag record`: an rclpy node publishes standard types (Twist on
/// `/footbot_0/cmd_vel`, `/clock`, a scan, `/objects`, the latched markers), `/tf`
/// and our `foraging_msgs` (see [`published_to_the_recorder`]); `evolution_node bag
/// record --until-finished` records them and stops at the episode's final status.
/// The bag holds, per topic and in order, exactly the messages published: our
/// reader's bytes are our serialization of each one (so every value, to the bit),
/// and `rosbags` decodes every field of every message to the bits published.
fn rclpy_publishes_what_bag_record_records(distro: &str, domain: u16) {
    let (python, dir) = rclpy_test(
        &format!("rclpy_{distro}_publishes_what_bag_record_records"),
        distro,
    );
    let published = published_to_the_recorder();
    let (last, data) = published.split_last().unwrap();
    let config = dir.path().join("publish.json");
    std::fs::write(
        &config,
        serde_json::json!({
            "messages": data.iter().map(Published::json).collect::<Vec<_>>(),
            "last": last.json(),
        })
        .to_string(),
    )
    .unwrap();
    let bag = dir.path().join("recorded.mcap");
    let names: Vec<&str> = published.iter().map(|p| p.topic.as_str()).collect();
    let _ = binary("evolution_node");
    let start = Instant::now();
    let recorder = integration_tests::bag_record(
        &bag,
        &["--topics", &names.join(","), "--until-finished"],
        domain,
    );
    let status = rclpy_peer(&python, domain)
        .arg("publish")
        .arg(&config)
        .status()
        .unwrap();
    assert!(
        status.success(),
        "the rclpy {distro} publisher failed (its stderr above)"
    );
    let (status, _) = recorder
        .wait(Duration::from_secs(60))
        .expect("bag record stopped at the final status");
    assert!(status.success(), "bag record: {status}");
    let recorded = start.elapsed();

    let reader = BagReader::open(&bag).unwrap();
    let mut in_bag: BTreeMap<String, Vec<Vec<u8>>> = BTreeMap::new();
    for message in reader.messages().unwrap() {
        let message = message.unwrap();
        in_bag
            .entry(message.topic().to_owned())
            .or_default()
            .push(message.cdr().to_vec());
    }
    let python_values = Command::new(integration_tests::test_python("rosbags"))
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/rosbags_values.py"))
        .arg(&bag)
        .output()
        .unwrap();
    assert!(
        python_values.status.success(),
        "rosbags could not read the bag: {}",
        String::from_utf8_lossy(&python_values.stderr)
    );
    let mut by_rosbags: BTreeMap<String, Vec<serde_json::Value>> = BTreeMap::new();
    for line in String::from_utf8(python_values.stdout).unwrap().lines() {
        let mut line: serde_json::Value = serde_json::from_str(line).unwrap();
        by_rosbags
            .entry(line["topic"].as_str().unwrap().to_owned())
            .or_default()
            .push(line["value"].take());
    }
    let mut compared = 0;
    for p in &published {
        assert!(
            in_bag.get(&p.topic) == Some(&p.cdr),
            "rclpy {distro} → bag record: {} holds {:?} messages, not the {} published (or other bytes)",
            p.topic,
            in_bag.get(&p.topic).map(Vec::len),
            p.cdr.len()
        );
        assert_eq!(
            by_rosbags.get(&p.topic),
            Some(&p.messages),
            "rclpy {distro} → bag record: rosbags decodes {} otherwise than published",
            p.topic
        );
        compared += p.cdr.len();
    }
    assert_eq!(in_bag.len(), published.len(), "topics: {:?}", in_bag.keys());
    // Each channel is of the registry's type, with our RIHS01 hash of it.
    for topic in reader.topics().unwrap() {
        let p = published.iter().find(|p| p.topic == topic.topic).unwrap();
        assert_eq!(
            (topic.type_name.as_str(), topic.topic_type_hash.as_ref()),
            (p.type_name, Some(&p.hash)),
            "{}",
            topic.topic
        );
    }
    eprintln!(
        "rclpy {distro} → bag record: {compared} messages on {} topics, each read back to the bit \
         by our reader and by rosbags; recorded in {:.1} s, all checked in {:.1} s",
        published.len(),
        recorded.as_secs_f64(),
        start.elapsed().as_secs_f64()
    );
}

#[test]
fn rclpy_jazzy_publishes_what_bag_record_records() {
    rclpy_publishes_what_bag_record_records("jazzy", domains::RCLPY_JAZZY_BAG_RECORD);
}

#[test]
fn rclpy_kilted_publishes_what_bag_record_records() {
    rclpy_publishes_what_bag_record_records("kilted", domains::RCLPY_KILTED_BAG_RECORD);
}

/// Ticks of the rclpy-controlled lockstep trial.
const LOCKSTEP_TICKS: u32 = 100;
const LOCKSTEP_SEED: u64 = 17;

/// The lines of a peer's OUT file (`<topic> <hex>`), per topic, in order.
fn heard_per_topic(path: &Path) -> BTreeMap<String, Vec<String>> {
    let mut heard: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for line in std::fs::read_to_string(path).unwrap().lines() {
        let (topic, bytes) = line.split_once(' ').unwrap();
        heard
            .entry(topic.to_owned())
            .or_default()
            .push(bytes.to_owned());
    }
    heard
}

/// An rclpy lockstep controller with a numpy port of the 60-8-2 network
/// (`Network` in rclpy_peer.py) drives robot 0 of a `sim_node` trial (100 ticks,
/// episode seed 17); robot 1 is our `controller_node`. Robot 0 runs a dropper
/// genome, robot 1 a collector genome. Checked:
/// - **The trace is ours, bit for bit**: the trial's bag (`sim_node --bag`) holds
///   exactly the messages, at the same log times, of the same trial run in process
///   with our Rust `Network` for both robots (`record_trial`, as post-evaluation
///   records it): every wheel command of robot 0 that numpy computed equals the
///   Rust network's to the last bit, and so does every pose after it.
/// - **Our own types through rclpy** (`foraging_msgs` and `tf2_msgs`, Python type
///   support built by rosidl, scripts/ros-msgs): re-serialized by rclpy (padding
///   set to 0, see [`rclpy_hears_what_bag_play_publishes`]), every
///   `FootBotSensors` on `/footbot_0/sensors` (the controller's own) is the bag's,
///   all of them, in order; of robot 1's `FootBotSensors` and `WheelVelocities`,
///   which rclpy only listens to, the bag's last ones from the first heard, more
///   than half (the simulator waits for controllers, not listeners: the first may
///   go before a listener is matched; the peer subscribes as robot 0's controller
///   only once its listening subscriptions are matched, so here they get all 100);
///   and each `/tf` and `/episode/status` heard is the bag's, in order (a depth-1
///   writer may replace one before it is acknowledged: more than half; here all). rosidl's type hashes of those types
///   are ours (test `rosidl_type_hashes_of_our_messages_are_ours_*`).
///
/// The numpy port reproduces the Rust network's arithmetic, not numpy's habits:
/// each unit's sum runs from its bias through the inputs in index order, and σ uses
/// a port of `libm::exp` (FreeBSD msun's algorithm, which network.rs calls instead
/// of the platform's exp for cross-platform bits). With numpy's own `np.exp` the
/// outputs differ in the last bit at some ticks (the peer counts them and says so
/// on stderr; docs/ROS2.md gives the numbers measured), and from the first such
/// tick the trajectory is another: that is what this test would catch.
fn an_rclpy_numpy_controller_runs_a_lockstep_trial_as_ours(distro: &str, domain: u16) {
    use controller::{GenomeFile, Network};
    use simulation::episode::{Scenario, SimulationSetting};
    use simulation::trial::{TopicNames, TrialMetadata, TrialRecorder, record_trial};

    let (python, dir) = rclpy_test(
        &format!("an_rclpy_{distro}_numpy_controller_runs_a_lockstep_trial_as_ours"),
        distro,
    );
    let dropper = genome_file(dir.path(), Behaviour::Dropper, 1);
    let collector = genome_file(dir.path(), Behaviour::Collector, 2);
    let genes = GenomeFile::load(&dropper).unwrap().genome;
    let subscribe = [
        subscribed(&topics::TF),
        subscribed(&topics::EPISODE_STATUS),
        subscribed(&topics::SENSORS.of(1)),
        subscribed(&topics::CMD_WHEELS.of(1)),
    ];
    let config = dir.path().join("control.json");
    std::fs::write(
        &config,
        format!(
            r#"{{"genome_bits": {:?}, "namespace": "/footbot_0", "sensors": "{}", "commands": "{}", "depth": {}, "subscribe": [{}]}}"#,
            genes.genes().map(f64::to_bits),
            topics::SENSORS.of(0).resolve("/"),
            topics::CMD_WHEELS.of(0).resolve("/"),
            topics::CMD_WHEELS.of(0).qos().policies.depth,
            subscribe.join(", ")
        ),
    )
    .unwrap();
    let received = dir.path().join("received.txt");
    let bag = dir.path().join("trial.mcap");
    let (sim_binary, _) = (binary("sim_node"), binary("controller_node"));
    let start = Instant::now();
    let peer = rclpy_peer(&python, domain)
        .arg("control")
        .arg(&config)
        .arg(&received)
        .arg("120")
        .spawn()
        .unwrap();
    let robot_1 = controller(&collector, 1, &[], domain);
    let sim = Node::start(
        &sim_binary,
        &[
            "--robots",
            "2",
            "--ticks",
            &LOCKSTEP_TICKS.to_string(),
            "--episode-seed",
            &LOCKSTEP_SEED.to_string(),
            "--discovery-timeout",
            "60",
            "--bag",
            bag.to_str().unwrap(),
        ],
        domain,
    );
    let (status, _) = sim
        .wait(Duration::from_secs(150))
        .expect("sim_node finished in time");
    assert!(status.success(), "sim_node failed: {status}");
    let output = peer.wait_with_output().unwrap();
    assert!(robot_1.terminate().success());
    assert!(
        output.status.success(),
        "the rclpy {distro} controller failed (its stderr above)"
    );
    let ran = start.elapsed();

    // The same trial in process, both robots on our Rust network.
    let scenario = Scenario::new(
        Behaviour::Generalist,
        2,
        &SimulationSetting {
            ticks: LOCKSTEP_TICKS,
            ..SimulationSetting::PAPER
        },
    );
    let (net_d, net_c) = (
        Network::new(&genes),
        Network::new(&GenomeFile::load(&collector).unwrap().genome),
    );
    let metadata = TrialMetadata::new(&scenario, LOCKSTEP_SEED);
    let mut recorder = TrialRecorder::new(
        std::io::Cursor::new(Vec::new()),
        TopicNames::new("/", 2),
        Some(&metadata),
    )
    .unwrap();
    record_trial(
        &scenario,
        LOCKSTEP_SEED,
        LOCKSTEP_SEED,
        &[&net_d, &net_c],
        &mut recorder,
    )
    .unwrap();
    let ours = BagReader::from_bytes(recorder.finish().unwrap().into_inner());
    let reader = BagReader::open(&bag).unwrap();
    let (expected, got) = (messages_of(&ours), messages_of(&reader));
    let commands_0 = topics::CMD_WHEELS.of(0).resolve("/");
    let first_difference = expected.iter().zip(&got).position(|(a, b)| a != b);
    if let Some(k) = first_difference {
        let (a, b) = (&expected[k], &got[k]);
        let detail = if a.0 == commands_0 && b.0 == commands_0 {
            let decode = |cdr: &[u8]| msgs::decode_cdr::<WheelVelocities>(cdr).unwrap();
            let (a, b) = (decode(&a.2), decode(&b.2));
            format!(
                "robot 0's command at {:?}: Rust (left, right) bits ({:016x}, {:016x}), numpy ({:016x}, {:016x})",
                a.header.stamp,
                a.left.to_bits(),
                a.right.to_bits(),
                b.left.to_bits(),
                b.right.to_bits()
            )
        } else {
            format!("Rust {} at {}, over rclpy {} at {}", a.0, a.1, b.0, b.1)
        };
        panic!(
            "rclpy {distro}: the trial differs from ours from message {k} of {}: {detail}",
            expected.len()
        );
    }
    assert_eq!(
        expected.len(),
        got.len(),
        "rclpy {distro}: as many messages"
    );
    let commands: Vec<(u64, WheelVelocities)> = reader.read_topic(&commands_0).unwrap();
    assert_eq!(commands.len(), LOCKSTEP_TICKS as usize);
    let tf = reader.read_topic::<TFMessage>("/tf").unwrap();
    let pose = |tf: &TFMessage| {
        let t = &tf.transforms[0].transform.translation;
        (t.x, t.y)
    };
    let (first, last) = (pose(&tf[0].1), pose(&tf[tf.len() - 1].1));
    let moved = (last.0 - first.0).hypot(last.1 - first.1);
    assert!(
        moved > 0.05,
        "robot 0 moved {moved} m: the comparison means little"
    );

    // Our own types through rclpy: what it heard is the bag's.
    let mut in_bag: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for (topic, _, cdr) in &got {
        in_bag.entry(topic.clone()).or_default().push(hex(cdr));
    }
    let heard = heard_per_topic(&received);
    // Robot 0's readings are the controller's own: every one, or the trial would
    // have stalled; so are the commands it published.
    let mut every = Vec::new();
    for topic in [topics::SENSORS.of(0).resolve("/"), commands_0.clone()] {
        let (h, b) = (
            heard.get(&topic).cloned().unwrap_or_default(),
            in_bag[&topic].clone(),
        );
        let differences = differing_messages(
            &BTreeMap::from([(topic.clone(), h.clone())]),
            &BTreeMap::from([(topic.clone(), b)]),
        );
        assert!(
            differences.is_empty(),
            "rclpy {distro} on {topic}: {} heard, {} differ from the bag's; the first:\n{}",
            h.len(),
            differences.len(),
            differences[..differences.len().min(3)].join("\n")
        );
        every.push(format!("{topic} {}", h.len()));
    }
    // Robot 1's, which rclpy only listens to: the simulator starts once robot 1's
    // controller is matched, not this listener, so the first may go before it is;
    // from the first heard on, reliable and deep enough, every one: the bag's last.
    for topic in [
        topics::SENSORS.of(1).resolve("/"),
        topics::CMD_WHEELS.of(1).resolve("/"),
    ] {
        let (h, b) = (
            heard.get(&topic).cloned().unwrap_or_default(),
            &in_bag[&topic],
        );
        assert!(
            h.len() * 2 > b.len() && b.ends_with(&h),
            "rclpy {distro} on {topic}: heard {} of {}, not the bag's last ones: {:?}",
            h.len(),
            b.len(),
            differing_messages(
                &BTreeMap::from([(topic.clone(), h.clone())]),
                &BTreeMap::from([(topic.clone(), b[b.len().saturating_sub(h.len())..].to_vec())]),
            )
            .first()
        );
        every.push(format!("{topic} the last {} of {}", h.len(), b.len()));
    }
    let mut most = Vec::new();
    for topic in ["/tf".to_owned(), topics::EPISODE_STATUS.resolve("/")] {
        let (h, b) = (
            heard.get(&topic).cloned().unwrap_or_default(),
            &in_bag[&topic],
        );
        // In order, each the bag's: a subsequence of the bag's messages.
        let mut rest = b.iter();
        for (i, message) in h.iter().enumerate() {
            assert!(
                rest.any(|m| m == message),
                "rclpy {distro} on {topic}: message {i} heard is not the bag's next ones: {message}"
            );
        }
        assert!(
            h.len() * 2 > b.len(),
            "rclpy {distro} on {topic}: heard {} of {}",
            h.len(),
            b.len()
        );
        most.push(format!("{topic} {} of {}", h.len(), b.len()));
    }
    eprintln!(
        "rclpy {distro} lockstep: trial {:.1} s, all checked in {:.1} s; {} messages bit for bit those of the in-process trial \
         ({} commands of the numpy network); rclpy heard: {}; {}; robot 0 moved {moved:.3} m",
        ran.as_secs_f64(),
        start.elapsed().as_secs_f64(),
        got.len(),
        commands.len(),
        every.join(", "),
        most.join(", ")
    );
}

#[test]
fn an_rclpy_jazzy_numpy_controller_runs_a_lockstep_trial_as_ours() {
    an_rclpy_numpy_controller_runs_a_lockstep_trial_as_ours(
        "jazzy",
        domains::RCLPY_JAZZY_NUMPY_CONTROLLER,
    );
}

#[test]
fn an_rclpy_kilted_numpy_controller_runs_a_lockstep_trial_as_ours() {
    an_rclpy_numpy_controller_runs_a_lockstep_trial_as_ours(
        "kilted",
        domains::RCLPY_KILTED_NUMPY_CONTROLLER,
    );
}

/// rosidl's RIHS01 hashes of our messages (the `type_hashes` of the type
/// descriptions scripts/ros-msgs generated into the venv's share/) equal ours
/// (`msgs::type_hash`): so rclpy's `foraging_msgs` and `tf2_msgs` are the types our
/// nodes speak, field for field, not just of the same names. No DDS.
fn rosidl_type_hashes_of_our_messages_are_ours(distro: &str) {
    use msgs::foraging_msgs::{
        EpisodeStatus, EpisodeTask, EvaluationBatch, EvaluationResults, FootBotSensors,
        GenerationStats, WorkerStatus,
    };
    use msgs::type_hash::type_hash;
    let python = ros_python(distro);
    let share = python.parent().unwrap().join("../share");
    let ours = [
        (FootBotSensors::TYPE_NAME, type_hash::<FootBotSensors>()),
        (WheelVelocities::TYPE_NAME, type_hash::<WheelVelocities>()),
        (EpisodeStatus::TYPE_NAME, type_hash::<EpisodeStatus>()),
        (GenerationStats::TYPE_NAME, type_hash::<GenerationStats>()),
        (EpisodeTask::TYPE_NAME, type_hash::<EpisodeTask>()),
        (EvaluationBatch::TYPE_NAME, type_hash::<EvaluationBatch>()),
        (
            EvaluationResults::TYPE_NAME,
            type_hash::<EvaluationResults>(),
        ),
        (WorkerStatus::TYPE_NAME, type_hash::<WorkerStatus>()),
        (TFMessage::TYPE_NAME, type_hash::<TFMessage>()),
    ];
    for (type_name, hash) in ours {
        let path = share.join(format!("{type_name}.json"));
        let description = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}: scripts/ros-msgs {distro} builds it (scripts/test runs it)",
                path.display()
            )
        });
        let description: serde_json::Value = serde_json::from_str(&description).unwrap();
        let theirs = description["type_hashes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|h| h["type_name"] == type_name)
            .and_then(|h| h["hash_string"].as_str())
            .unwrap_or_else(|| panic!("no hash of {type_name} in {}", path.display()));
        assert_eq!(
            theirs, hash,
            "rosidl ({distro}) and we hash {type_name} apart"
        );
    }
}

#[test]
fn rosidl_type_hashes_of_our_messages_are_ours_jazzy() {
    rosidl_type_hashes_of_our_messages_are_ours("jazzy");
}

#[test]
fn rosidl_type_hashes_of_our_messages_are_ours_kilted() {
    rosidl_type_hashes_of_our_messages_are_ours("kilted");
}
