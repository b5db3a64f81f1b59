//! DDS Security (docs/SECURITY.md): nodes secured with an
//! SROS2 keystore that `scripts/make-keystore` makes in a temporary directory.
//!
//! * Secured, the simulator and two controllers run a lockstep trial whose trace
//!   and bag are byte for byte those of the open trial and of the in-process one.
//! * Participants without credentials (a node of ours, `evolution_node bag
//!   record`, and Eclipse Cyclone DDS from Python, see stranger_dds.py) see the
//!   topics of an open trial and drive its robot; of a secured trial they see
//!   nothing and move nothing.
//! * A missing or bad enclave stops a node with an error that says what is wrong.
//!
//! Run inside `../shared/netns`; needs openssl and Cyclone DDS's Python binding
//! (`scripts/test` installs it into target/python-venv).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Receiver;
use std::thread;
use std::time::Duration;

use controller::{Behaviour, GenomeFile, Network};
use integration_tests::{
    Node, bag_record, binary, domains, genome_file, make_keystore, require_dds, secured,
    test_python,
};
use msgs::bag::BagReader;
use msgs::foraging_msgs::WheelVelocities;
use msgs::ros::security::{ENCLAVE_OVERRIDE_VARIABLE, Security};
use msgs::ros::{RosArgs, RosNode};
use msgs::std_msgs::Header;
use msgs::topics;
use simulation::episode::{Scenario, SimulationSetting, run_episode_traced};

/// Long enough for any wait here on a loaded 2-core machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(180);
const TICKS: u32 = 60;
const SEED: u64 = 29;
/// The enclaves of a trial: one per node, named after it as SROS2 users do.
const SIM_ENCLAVE: &str = "/sim_node";

fn controller_enclave(robot: usize) -> String {
    format!("/footbot_{robot}/controller_node")
}

/// The lines a node wrote to stderr, once it has exited.
fn drain(lines: Receiver<String>) -> Vec<String> {
    lines.iter().collect()
}

/// What one trial leaves: the simulator's stdout, trace and bag, and every
/// node's stderr.
struct Trial {
    stdout: String,
    trace: Vec<u8>,
    bag: Vec<u8>,
    stderr: Vec<String>,
}

/// Runs `sim_node` (lockstep) and one `controller_node` per genome on
/// `domain`, secured from `keystore` when given: the controllers' enclaves by
/// `--ros-args --enclave`, the simulator's by `ROS_SECURITY_ENCLAVE_OVERRIDE`,
/// the two ways ROS 2 offers.
fn trial(dir: &Path, genomes: &[&Path], domain: u16, tag: &str, keystore: Option<&Path>) -> Trial {
    let env = keystore.map(secured).unwrap_or_default();
    let trace = dir.join(format!("{tag}.csv"));
    let bag = dir.join(format!("{tag}.mcap"));
    let mut controllers: Vec<(Node, Receiver<String>)> = genomes
        .iter()
        .enumerate()
        .map(|(i, genome)| {
            let robot = i.to_string();
            let enclave = controller_enclave(i);
            let mut args = vec!["--genome", genome.to_str().unwrap(), "--robot", &robot];
            if keystore.is_some() {
                args.extend(["--ros-args", "--enclave", &enclave]);
            }
            let mut node = Node::start_with_env(&binary("controller_node"), &args, domain, &env);
            let lines = node.stderr_lines();
            (node, lines)
        })
        .collect();
    let mut sim_env = env.clone();
    if keystore.is_some() {
        sim_env.push((ENCLAVE_OVERRIDE_VARIABLE, SIM_ENCLAVE.into()));
    }
    let robots = genomes.len().to_string();
    let ticks = TICKS.to_string();
    let seed = SEED.to_string();
    let args = [
        "--robots",
        &robots,
        "--ticks",
        &ticks,
        "--episode-seed",
        &seed,
        "--discovery-timeout",
        "90",
        "--trace",
        trace.to_str().unwrap(),
        "--bag",
        bag.to_str().unwrap(),
    ];
    let mut sim = Node::start_with_env(&binary("sim_node"), &args, domain, &sim_env);
    let sim_lines = sim.stderr_lines();
    let (status, stdout) = sim.wait(LIMIT).expect("sim_node finished in time");
    let mut stderr = drain(sim_lines);
    assert!(status.success(), "sim_node failed: {status}: {stderr:#?}");
    for (controller, lines) in controllers.drain(..) {
        assert!(controller.terminate().success(), "a controller failed");
        stderr.extend(drain(lines));
    }
    Trial {
        stdout,
        trace: std::fs::read(trace).unwrap(),
        bag: std::fs::read(bag).unwrap(),
        stderr,
    }
}

/// Whether `stderr` says the node of `enclave` ran secured.
fn ran_secured(stderr: &[String], enclave: &str) -> bool {
    let said = format!("DDS Security: enclave {enclave} (");
    stderr.iter().any(|line| line.contains(&said))
}

#[test]
fn secured_nodes_run_a_lockstep_trial_bit_for_bit_as_open_ones() {
    require_dds("secured_nodes_run_a_lockstep_trial_bit_for_bit_as_open_ones");
    const OPEN: u16 = domains::SECURITY_OPEN_TRIAL;
    const SECURED: u16 = domains::SECURITY_SECURED_TRIAL;
    let dir = tempfile::tempdir().unwrap();
    let keystore = make_keystore(
        dir.path(),
        SECURED,
        &[SIM_ENCLAVE, &controller_enclave(0), &controller_enclave(1)],
    );
    let dropper = genome_file(dir.path(), Behaviour::Dropper, 4);
    let collector = genome_file(dir.path(), Behaviour::Collector, 5);

    // The in-process trial: what both DDS trials must reproduce.
    let setting = SimulationSetting {
        ticks: TICKS,
        ..SimulationSetting::PAPER
    };
    let scenario = Scenario::new(Behaviour::Generalist, 2, &setting);
    let network = |path: &Path| Network::new(&GenomeFile::load(path).unwrap().genome);
    let (net_d, net_c) = (network(&dropper), network(&collector));
    let (result, in_process) = run_episode_traced(&scenario, SEED, &[&net_d, &net_c]).unwrap();
    let mut expected = Vec::new();
    in_process
        .write_csv(scenario.tick_seconds(), &mut expected)
        .unwrap();
    // The comparison means something only if the robots moved.
    assert_ne!(
        in_process.ticks[0].robots[0].pose,
        in_process.ticks[TICKS as usize].robots[0].pose
    );

    let genomes = [dropper.as_path(), collector.as_path()];
    let open = trial(dir.path(), &genomes, OPEN, "open", None);
    let secure = trial(dir.path(), &genomes, SECURED, "secured", Some(&keystore));

    // Security was on in every node of the secured trial, and in none of the open one.
    for enclave in [SIM_ENCLAVE, &controller_enclave(0), &controller_enclave(1)] {
        assert!(
            ran_secured(&secure.stderr, enclave),
            "{enclave} did not run secured: {:#?}",
            secure.stderr
        );
    }
    assert!(!open.stderr.iter().any(|l| l.contains("DDS Security")));

    let deliveries = format!("deliveries: {}", result.deliveries);
    assert_eq!(open.stdout.trim(), deliveries);
    assert_eq!(secure.stdout.trim(), deliveries);
    assert!(
        open.trace == expected,
        "the open trial's trajectory differs from the in-process one"
    );
    assert!(
        secure.trace == expected,
        "the secured trial's trajectory differs from the in-process one"
    );
    assert!(
        secure.bag == open.bag,
        "the secured trial recorded a different bag"
    );
    // And the bag holds the whole trial: every robot's command at every tick.
    let commands: Vec<(u64, WheelVelocities)> = BagReader::from_bytes(secure.bag)
        .read_topic("/footbot_1/cmd_wheels")
        .unwrap();
    assert_eq!(commands.len(), TICKS as usize);
}

/// What our unsecured stranger saw and did.
#[derive(Debug, Default)]
struct Seen {
    readings: u64,
    clocks: u64,
    written: u64,
    /// The most publishers its sensors subscription was ever matched with (only
    /// a simulator publishes sensors).
    matched: usize,
}

/// Robot 0's wheel command from our stranger and robot 1's from the Cyclone DDS
/// one: speeds no controller of ours sends, so a trace shows whose command was
/// acted on.
const OUR_STRANGER: (f64, f64) = (0.123_456, 0.654_321);
const CYCLONE_STRANGER: (f64, f64) = (0.314_159, 0.271_828);

/// An unsecured participant of our own stack (msgs' RosNode, as every binary
/// uses it) on `domain`, as robot 0's controller would be: reads its sensors and
/// /clock and floods its cmd_wheels with [`OUR_STRANGER`] (stamp 0, no frame:
/// what a free-running simulator acts on), until `stop`.
fn our_stranger(domain: u16, stop: Arc<AtomicBool>) -> Seen {
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .unwrap();
    let mut node = RosNode::on_domain(domain, "stranger", "/", &RosArgs::default())
        .expect("a DDS participant");
    assert_eq!(
        node.security(),
        &Security::Off,
        "the stranger has no credentials"
    );
    runtime.spawn(node.spinner().unwrap());
    let sensors = topics::SENSORS.of(0).subscription(&mut node).unwrap();
    let clock = topics::CLOCK.subscription(&mut node).unwrap();
    let commands = topics::CMD_WHEELS.of(0).publisher(&mut node).unwrap();
    let command = WheelVelocities {
        header: Header::default(),
        // Trial 0, the free-running simulator's (its default episode seed): a
        // stranger can read it off the sensors.
        trial: 0,
        left: OUR_STRANGER.0,
        right: OUR_STRANGER.1,
    };
    let mut seen = Seen::default();
    while !stop.load(Ordering::Relaxed) {
        while let Ok(Some(_)) = sensors.take() {
            seen.readings += 1;
        }
        while let Ok(Some(_)) = clock.take() {
            seen.clocks += 1;
        }
        if commands.publish(command.clone()).is_ok() {
            seen.written += 1;
        }
        seen.matched = seen.matched.max(node.publisher_count(&sensors));
        // Runs the spinner a little.
        runtime.block_on(async { tokio::time::sleep(Duration::from_millis(2)).await });
    }
    drop(runtime);
    seen
}

/// The Cyclone DDS stranger (stranger_dds.py) on `domain` as robot 1's
/// controller would be, until SIGTERM.
fn cyclone_stranger(domain: u16) -> Child {
    let python = test_python("cyclonedds");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/stranger_dds.py");
    let mut child = Command::new(python)
        .arg(script)
        .args([domain.to_string(), "300".into(), "1".into()])
        .args([
            CYCLONE_STRANGER.0.to_string(),
            CYCLONE_STRANGER.1.to_string(),
        ])
        .env("ROS_DOMAIN_ID", domain.to_string())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starting stranger_dds.py");
    let stderr = child.stderr.take().expect("piped stderr");
    thread::spawn(move || {
        for line in BufReader::new(stderr).lines().map_while(Result::ok) {
            eprintln!("  cyclone| {line}");
        }
    });
    child
}

/// The Cyclone DDS stranger's JSON line, after SIGTERM.
fn cyclone_report(mut child: Child) -> String {
    let _ = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status();
    let mut out = String::new();
    std::io::Read::read_to_string(&mut child.stdout.take().unwrap(), &mut out).unwrap();
    assert!(child.wait().unwrap().success(), "stranger_dds.py failed");
    out.trim().to_owned()
}

/// The number `key` of a flat JSON line (`"key":12`).
fn json_number(json: &str, key: &str) -> u64 {
    let at = json
        .find(&format!("\"{key}\":"))
        .unwrap_or_else(|| panic!("no {key} in {json}"))
        + key.len()
        + 3;
    json[at..]
        .trim_start()
        .chars()
        .take_while(char::is_ascii_digit)
        .collect::<String>()
        .parse()
        .unwrap_or_else(|_| panic!("{key} is not a number in {json}"))
}

/// The topic names of other participants the Cyclone DDS stranger discovered.
fn cyclone_topics(json: &str) -> Vec<String> {
    let at = json.find("\"topics\": [").expect("topics") + "\"topics\": [".len();
    let list = &json[at..at + json[at..].find(']').expect("end of topics")];
    list.split(',')
        .map(|t| t.trim().trim_matches('"').to_owned())
        .filter(|t| !t.is_empty())
        .collect()
}

/// Robot `robot`'s (left, right) wheel commands of a trace, tick by tick.
fn commands_of(trace: &[u8], robot: usize) -> Vec<(f64, f64)> {
    let csv = std::str::from_utf8(trace).unwrap();
    let entity = format!(",footbot_{robot},");
    csv.lines()
        .filter(|l| l.contains(&entity))
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (cells[6].parse().unwrap(), cells[7].parse().unwrap())
        })
        .collect()
}

/// The topics only the simulator publishes (the strangers publish commands, and
/// see each other's: they are all open).
const SIMULATOR_TOPICS: [&str; 9] = [
    "rt/clock",
    "rt/tf",
    "rt/objects",
    "rt/arena/markers",
    "rt/episode/status",
    "rt/footbot_0/sensors",
    "rt/footbot_1/sensors",
    "rt/footbot_0/scan",
    "rt/footbot_1/scan",
];

/// Messages of the bag at `path` on [`SIMULATOR_TOPICS`].
fn simulator_messages_in(path: &Path) -> usize {
    BagReader::open(path)
        .unwrap()
        .messages()
        .unwrap()
        .filter_map(Result::ok)
        .filter(|m| SIMULATOR_TOPICS.contains(&format!("rt{}", m.topic()).as_str()))
        .count()
}

/// What the strangers saw of a trial and did to it.
struct Encounter {
    ours: Seen,
    cyclone: String,
    recorded: usize,
}

/// Runs `during` (a trial on `domain`) with three strangers on the domain from
/// before it starts to after it ends: [`our_stranger`] as robot 0's controller,
/// [`cyclone_stranger`] as robot 1's, and an unsecured `evolution_node bag
/// record` of every topic.
fn with_strangers<T>(
    dir: &Path,
    domain: u16,
    tag: &str,
    during: impl FnOnce() -> T,
) -> (Encounter, T) {
    let recording: PathBuf = dir.join(format!("{tag}-stranger.mcap"));
    let recorder = bag_record(&recording, &["--robots", "2"], domain);
    let cyclone = cyclone_stranger(domain);
    let stop = Arc::new(AtomicBool::new(false));
    let ours = {
        let stop = Arc::clone(&stop);
        thread::spawn(move || our_stranger(domain, stop))
    };
    let result = during();
    stop.store(true, Ordering::Relaxed);
    let ours = ours.join().expect("our stranger");
    let cyclone = cyclone_report(cyclone);
    assert!(recorder.terminate().success(), "bag record failed");
    let encounter = Encounter {
        ours,
        cyclone,
        recorded: simulator_messages_in(&recording),
    };
    eprintln!(
        "{tag}: ours {:?}, cyclone {}, bag record {} messages",
        encounter.ours, encounter.cyclone, encounter.recorded
    );
    (encounter, result)
}

/// A free-running simulator of two robots on `domain` for [`TICKS`] ticks,
/// tracing, secured from `keystore` when given, with `--discovery-timeout
/// discovery`; its exit status's success, stdout, trace and stderr.
fn free_running_sim(
    dir: &Path,
    domain: u16,
    tag: &str,
    keystore: Option<&Path>,
    discovery: &str,
) -> (bool, String, Vec<u8>, Vec<String>) {
    let mut env = keystore.map(secured).unwrap_or_default();
    if keystore.is_some() {
        env.push((ENCLAVE_OVERRIDE_VARIABLE, SIM_ENCLAVE.into()));
    }
    let trace = dir.join(format!("{tag}.csv"));
    let ticks = TICKS.to_string();
    let mut sim = Node::start_with_env(
        &binary("sim_node"),
        &[
            "--mode",
            "free-run",
            "--robots",
            "2",
            "--ticks",
            &ticks,
            "--real-time-factor",
            "2",
            "--discovery-timeout",
            discovery,
            "--json",
            "--trace",
            trace.to_str().unwrap(),
        ],
        domain,
        &env,
    );
    let lines = sim.stderr_lines();
    let (status, stdout) = sim.wait(LIMIT).expect("sim_node ended in time");
    let trace = std::fs::read(trace).unwrap_or_default();
    (status.success(), stdout, trace, drain(lines))
}

#[test]
fn strangers_without_credentials_neither_see_nor_drive_a_secured_robot() {
    require_dds("strangers_without_credentials_neither_see_nor_drive_a_secured_robot");
    const OPEN: u16 = domains::SECURITY_STRANGERS_OPEN;
    const SECURED: u16 = domains::SECURITY_STRANGERS_SECURED;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path();
    let keystore = make_keystore(
        path,
        SECURED,
        &[SIM_ENCLAVE, &controller_enclave(0), &controller_enclave(1)],
    );

    // Open: the strangers are taken for the robots' controllers, see every topic
    // and drive both robots.
    let (open, (ok, _, trace, _)) = with_strangers(path, OPEN, "open", || {
        free_running_sim(path, OPEN, "open", None, "60")
    });
    assert!(ok, "the open trial failed");
    assert!(
        open.ours.readings > 0 && open.ours.clocks > 0 && open.ours.matched > 0,
        "{:?}",
        open.ours
    );
    assert!(
        json_number(&open.cyclone, "readings") > 0,
        "{}",
        open.cyclone
    );
    assert!(
        open.cyclone.contains("\"matched\": true"),
        "{}",
        open.cyclone
    );
    let topics = cyclone_topics(&open.cyclone);
    assert!(
        topics.iter().any(|t| t == "rt/footbot_1/sensors"),
        "{topics:?}"
    );
    assert!(
        open.recorded > 0,
        "bag record recorded nothing of an open trial"
    );
    assert!(
        commands_of(&trace, 0).contains(&OUR_STRANGER),
        "{:?}",
        commands_of(&trace, 0)
    );
    assert!(
        commands_of(&trace, 1).contains(&CYCLONE_STRANGER),
        "{:?}",
        commands_of(&trace, 1)
    );

    // Secured, strangers only: the simulator sees no controller, and no robot moves.
    let (alone, (ok, _, trace, stderr)) = with_strangers(path, SECURED, "alone", || {
        free_running_sim(path, SECURED, "alone", Some(&keystore), "10")
    });
    assert!(
        !ok,
        "a secured simulator ran with strangers for controllers"
    );
    assert!(ran_secured(&stderr, SIM_ENCLAVE), "{stderr:#?}");
    assert!(
        stderr
            .iter()
            .any(|l| l.contains("no controller for footbot_0, footbot_1")),
        "{stderr:#?}"
    );
    for robot in [0, 1] {
        assert!(commands_of(&trace, robot).iter().all(|&c| c == (0.0, 0.0)));
    }
    assert_nothing_seen(&alone);

    // Secured, with the robots' own (secured) controllers: the trial runs, and the
    // strangers still see nothing and reach nothing.
    let genomes = [
        genome_file(path, Behaviour::Generalist, 6),
        genome_file(path, Behaviour::Generalist, 7),
    ];
    let (secure, (ok, stdout, trace, stderr)) = with_strangers(path, SECURED, "secured", || {
        let env = secured(&keystore);
        let controllers: Vec<Node> = genomes
            .iter()
            .enumerate()
            .map(|(i, genome)| {
                let robot = i.to_string();
                let enclave = controller_enclave(i);
                Node::start_with_env(
                    &binary("controller_node"),
                    &[
                        "--genome",
                        genome.to_str().unwrap(),
                        "--robot",
                        &robot,
                        "--ros-args",
                        "-e",
                        &enclave,
                    ],
                    SECURED,
                    &env,
                )
            })
            .collect();
        let result = free_running_sim(path, SECURED, "secured", Some(&keystore), "90");
        for controller in controllers {
            assert!(controller.terminate().success(), "a controller failed");
        }
        result
    });
    assert!(ok, "the secured trial failed: {stderr:#?}");
    assert_nothing_seen(&secure);
    for (robot, stranger) in [(0, OUR_STRANGER), (1, CYCLONE_STRANGER)] {
        let acted_on = commands_of(&trace, robot);
        assert!(
            !acted_on.contains(&stranger),
            "a stranger drove robot {robot}: {acted_on:?}"
        );
        // The robot's own controller drove it.
        assert!(acted_on.iter().any(|&c| c != (0.0, 0.0)), "{acted_on:?}");
    }
    for count in ["clamped", "early", "foreign_frame", "undecodable"] {
        assert_eq!(json_number(&stdout, count), 0, "{count}: {stdout}");
    }
}

/// The strangers of a secured trial saw none of the simulator's topics or
/// messages and matched no publisher of sensors (while sending commands all along).
fn assert_nothing_seen(encounter: &Encounter) {
    let ours = &encounter.ours;
    assert!(ours.written > 0, "{ours:?}");
    assert_eq!(
        (ours.readings, ours.clocks, ours.matched),
        (0, 0, 0),
        "{ours:?}"
    );
    let cyclone = &encounter.cyclone;
    assert!(json_number(cyclone, "written") > 0, "{cyclone}");
    assert_eq!(json_number(cyclone, "readings"), 0, "{cyclone}");
    assert_eq!(json_number(cyclone, "clocks"), 0, "{cyclone}");
    assert!(cyclone.contains("\"matched\": false"), "{cyclone}");
    let topics = cyclone_topics(cyclone);
    assert!(
        !topics
            .iter()
            .any(|t| SIMULATOR_TOPICS.contains(&t.as_str())),
        "the Cyclone stranger discovered {topics:?}"
    );
    assert_eq!(encounter.recorded, 0, "bag record recorded a secured trial");
}

/// Runs a secured `sim_node` on `domain` with enclave `enclave` of `keystore`
/// and returns its exit status's success and its stderr.
fn secured_sim(keystore: &Path, enclave: &str, domain: u16) -> (bool, Vec<String>) {
    let mut env = secured(keystore);
    env.push((ENCLAVE_OVERRIDE_VARIABLE, enclave.into()));
    let mut sim = Node::start_with_env(
        &binary("sim_node"),
        &["--robots", "1", "--discovery-timeout", "5"],
        domain,
        &env,
    );
    let lines = sim.stderr_lines();
    let (status, _) = sim.wait(LIMIT).expect("sim_node ended in time");
    (status.success(), drain(lines))
}

#[test]
fn a_missing_or_bad_enclave_stops_a_node_with_a_clear_error() {
    require_dds("a_missing_or_bad_enclave_stops_a_node_with_a_clear_error");
    const DOMAIN: u16 = domains::SECURITY_BAD_ENCLAVE;
    let dir = tempfile::tempdir().unwrap();
    let keystore = make_keystore(dir.path(), DOMAIN, &[SIM_ENCLAVE, "/tampered", "/stranger"]);
    let no_panic = |stderr: &[String]| !stderr.iter().any(|l| l.contains("panicked"));

    // An enclave that is not in the keystore.
    let (ok, stderr) = secured_sim(&keystore, "/footbot_3/sim_node", DOMAIN);
    assert!(!ok && no_panic(&stderr));
    let said = stderr.join("\n");
    assert!(
        said.contains("DDS Security: enclave /footbot_3/sim_node:")
            && said.contains("enclaves/footbot_3/sim_node is missing")
            && said.contains("ros2 security create_enclave"),
        "{said}"
    );

    // Permissions whose signed text was changed ("rt/*" → "rt/a"): the signature fails.
    let permissions = keystore.join("enclaves/tampered/permissions.p7s");
    let text = std::fs::read_to_string(&permissions).unwrap();
    assert!(text.contains("<topic>rt/*</topic>"));
    std::fs::write(
        &permissions,
        text.replace("<topic>rt/*</topic>", "<topic>rt/a</topic>"),
    )
    .unwrap();
    let (ok, stderr) = secured_sim(&keystore, "/tampered", DOMAIN);
    assert!(!ok && no_panic(&stderr));
    let said = stderr.join("\n");
    assert!(
        said.contains(&format!(
            "DDS Security: cannot join domain {DOMAIN} with enclave /tampered"
        )),
        "{said}"
    );

    // An identity from another keystore's CA.
    let other = make_keystore(&dir.path().join("other"), DOMAIN, &["/stranger"]);
    for file in ["cert.pem", "key.pem"] {
        std::fs::copy(
            other.join("enclaves/stranger").join(file),
            keystore.join("enclaves/stranger").join(file),
        )
        .unwrap();
    }
    let (ok, stderr) = secured_sim(&keystore, "/stranger", DOMAIN);
    assert!(!ok && no_panic(&stderr));
    let said = stderr.join("\n");
    assert!(
        said.contains(&format!(
            "DDS Security: cannot join domain {DOMAIN} with enclave /stranger"
        )),
        "{said}"
    );

    // And the good enclave gets as far as waiting for its controller.
    let (ok, stderr) = secured_sim(&keystore, SIM_ENCLAVE, DOMAIN);
    assert!(!ok && no_panic(&stderr));
    assert!(ran_secured(&stderr, SIM_ENCLAVE), "{stderr:#?}");
    assert!(
        stderr
            .iter()
            .any(|l| l.contains("no controller for footbot_0")),
        "{stderr:#?}"
    );
}
