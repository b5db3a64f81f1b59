//! One type per topic on the graph: a separate DDS participant lists every
//! endpoint (publications and subscriptions) our running nodes announce in
//! discovery, and fails on any `/clock` endpoint not typed
//! `rosgraph_msgs::msg::dds_::Clock_` and on any topic announced with two types.
//! (ros2-client's own spinner subscribes to `/clock` as
//! `builtin_interfaces::msg::dds_::Time_`: the nodes must not run it.)

use std::collections::{BTreeMap, BTreeSet};
use std::time::{Duration, Instant};

use controller::Behaviour;
use integration_tests::{Node, binary, domains, genome_file, require_dds};
use msgs::ros::ros2_client::dds::rustdds::{
    DomainParticipant, DomainParticipantStatusEvent, EndpointDescription, RTPSEntity, StatusEvented,
};

const DOMAIN: u16 = domains::ENDPOINTS;
/// Longest wait for the nodes' endpoints on a loaded machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(60);
/// Listening goes on this long after the last expected endpoint showed up, so
/// that endpoints announced a little later are heard too.
const SETTLE: Duration = Duration::from_secs(3);

/// An announced endpoint: (`"writer"` or `"reader"`, DDS topic, DDS type).
type Endpoint = (&'static str, String, String);

/// The endpoints announced on `participant`'s domain by other participants,
/// once every `(kind, topic)` of `expected` has been seen (and [`SETTLE`] more).
fn listen(participant: &DomainParticipant, expected: &[(&str, &str)]) -> BTreeSet<Endpoint> {
    let own = participant.guid().prefix;
    let listener = participant.status_listener();
    let mut seen = BTreeSet::new();
    let start = Instant::now();
    let mut complete_at = None;
    loop {
        while let Some(event) = listener.try_recv_status() {
            let (kind, endpoint): (&'static str, EndpointDescription) = match event {
                DomainParticipantStatusEvent::ReaderDetected { reader } => ("reader", reader),
                DomainParticipantStatusEvent::WriterDetected { writer } => ("writer", writer),
                _ => continue,
            };
            if endpoint.guid.prefix != own {
                seen.insert((kind, endpoint.topic_name, endpoint.type_name));
            }
        }
        let all_there = expected
            .iter()
            .all(|(k, t)| seen.iter().any(|(kind, topic, _)| kind == k && topic == t));
        match complete_at {
            None if all_there => complete_at = Some(Instant::now()),
            Some(at) if at.elapsed() >= SETTLE => return seen,
            _ => {}
        }
        assert!(
            start.elapsed() < LIMIT,
            "not every expected endpoint was announced; seen: {seen:#?}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn every_topic_has_one_type_and_clock_is_rosgraph_msgs_clock() {
    require_dds("every_topic_has_one_type_and_clock_is_rosgraph_msgs_clock");
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist, 5);
    // A free-running simulator with one robot's controller, and a worker of
    // distributed evolution: every node binary of the stack.
    let _sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "1",
            "--mode",
            "free-run",
            "--discovery-timeout",
            "60",
        ],
        DOMAIN,
    );
    let _controller = Node::start(
        &binary("controller_node"),
        &["--genome", genome.to_str().unwrap(), "--robot", "0"],
        DOMAIN,
    );
    let _worker = Node::start(
        &binary("sim_node"),
        &["--worker", "--name", "endpoints_worker", "--threads", "1"],
        DOMAIN,
    );
    let participant = DomainParticipant::new(DOMAIN).expect("a DDS participant");
    let endpoints = listen(
        &participant,
        &[
            ("writer", "rt/clock"),
            ("writer", "rt/footbot_0/sensors"),
            ("reader", "rt/footbot_0/sensors"),
            ("writer", "rt/footbot_0/cmd_wheels"),
            ("reader", "rt/footbot_0/cmd_wheels"),
            ("writer", "rt/evolution/workers"),
        ],
    );
    for (kind, topic, type_name) in &endpoints {
        eprintln!("{kind:6} {topic:40} {type_name}");
    }
    let mut types: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for (_, topic, type_name) in &endpoints {
        types.entry(topic).or_default().insert(type_name);
    }
    let clock: Vec<&Endpoint> = endpoints.iter().filter(|e| e.1 == "rt/clock").collect();
    assert!(
        clock
            .iter()
            .all(|(_, _, t)| t == "rosgraph_msgs::msg::dds_::Clock_"),
        "a /clock endpoint of another type: {clock:?}"
    );
    let mixed: Vec<_> = types.iter().filter(|(_, t)| t.len() > 1).collect();
    assert!(mixed.is_empty(), "topics with several types: {mixed:?}");
}
