//! Bad wheel commands from a DDS peer (docs/RELIABILITY.md, "Bad input from DDS peers"):
//! a participant of this test process is robot 1's controller and answers every
//! reading with a stale, an early, a foreign-frame and a NaN/huge command, while a
//! second participant floods robot 1's topic with early commands as fast as it
//! can. The lockstep trial still completes; the physics only ever sees the
//! clamped speeds; every rejection is counted, in the JSON line and in the bag;
//! the simulator's memory stays bounded. Run inside `../shared/netns`.

use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::thread;
use std::time::Duration;

use controller::Behaviour;
use integration_tests::{Node, binary, controller, domains, genome_file, json_count, require_dds};
use msgs::bag::BagReader;
use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::{EpisodeStatus, WheelVelocities};
use msgs::ros::{RosArgs, RosNode, stamp_of_tick};
use msgs::std_msgs::Header;
use msgs::tf2_msgs::TFMessage;
use msgs::topics;
use sim_node::node::COMMAND_CHECKS_METADATA;

/// Long enough for the trial on a loaded 2-core machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(120);
const TICKS: u32 = 40;
const DOMAIN: u16 = domains::WHEEL_COMMANDS;
/// Growth of the simulator's resident memory during the flood that fails the test:
/// an unbounded queue of the flood's commands would pass it within seconds.
const MEMORY_GROWTH_LIMIT_KB: u64 = 128 * 1024;

/// The simulator's trial: its default episode seed.
const TRIAL: u64 = 0;

fn command(stamp: Time, frame: &str, left: f64, right: f64) -> WheelVelocities {
    WheelVelocities {
        header: Header {
            stamp,
            frame_id: frame.into(),
        },
        trial: TRIAL,
        left,
        right,
    }
}

/// The tick of a 10 Hz stamp.
fn tick_of(stamp: Time) -> u32 {
    msgs::ros::tick_of_stamp(stamp, 10).expect("the simulator stamps whole ticks")
}

/// Resident memory of process `pid`, in kB (0 once it has exited).
fn resident_kb(pid: u32) -> u64 {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    status
        .lines()
        .find_map(|line| line.strip_prefix("VmRSS:"))
        .and_then(|rest| rest.split_whitespace().next())
        .and_then(|kb| kb.parse().ok())
        .unwrap_or(0)
}

/// Robot 1's bad controller: answers every reading (resent ones too) with a stale
/// (after tick 0), an early, a foreign-frame and another trial's command, then the one
/// acted on, NaN left and 5 m/s right (the early one too). Tracks the simulator's resident memory as it goes.
fn bad_controller(stop: Arc<AtomicBool>, sim_pid: u32, memory: Arc<[AtomicU64; 2]>) {
    let mut node = RosNode::on_domain(DOMAIN, "bad_controller", "/footbot_1", &RosArgs::default())
        .expect("a DDS participant");
    let sensors = topics::SENSORS.own().subscription(&mut node).unwrap();
    let commands = topics::CMD_WHEELS.own().publisher(&mut node).unwrap();
    let own = "footbot_1/base_link";
    let mut polls = 0u64;
    while !stop.load(Ordering::Relaxed) {
        polls += 1;
        if polls.is_multiple_of(50) {
            let kb = resident_kb(sim_pid);
            memory[0]
                .compare_exchange(0, kb, Ordering::Relaxed, Ordering::Relaxed)
                .ok();
            memory[1].fetch_max(kb, Ordering::Relaxed);
        }
        let Ok(Some((reading, _))) = sensors.take() else {
            thread::sleep(Duration::from_millis(1));
            continue;
        };
        let stamp = reading.header.stamp;
        let tick = tick_of(stamp);
        // The early command carries the acted-on one's speeds: when the simulator
        // resends a reading (a controller slower than RESEND_INTERVAL under load),
        // this answers it twice, and the second early command may be read once its
        // tick has come, when it is a valid command for that tick and is acted on.
        let mut answers = vec![
            command(stamp_of_tick(tick + 1, 10), own, f64::NAN, 5.0),
            command(stamp, "footbot_7/base_link", 0.5, 0.5),
            WheelVelocities {
                trial: TRIAL + 1,
                ..command(stamp, own, 0.5, 0.5)
            },
            command(stamp, own, f64::NAN, 5.0),
        ];
        if tick > 0 {
            answers.insert(0, command(stamp_of_tick(tick - 1, 10), own, 0.5, 0.5));
        }
        for answer in answers {
            commands.publish(answer).expect("publishing a command");
        }
    }
}

/// Floods robot 1's command topic with commands stamped far in the future, as
/// fast as one participant can publish; returns how many it sent.
fn flood(stop: Arc<AtomicBool>) -> u64 {
    let mut node = RosNode::on_domain(DOMAIN, "flood", "/footbot_1", &RosArgs::default())
        .expect("a DDS participant");
    let commands = topics::CMD_WHEELS.own().publisher(&mut node).unwrap();
    let far = Time {
        sec: 1_000_000,
        nanosec: 0,
    };
    let mut sent = 0;
    while !stop.load(Ordering::Relaxed) {
        let speed = if sent % 2 == 0 { f64::INFINITY } else { -1e308 };
        if commands
            .publish(command(far, "footbot_1/base_link", speed, speed))
            .is_ok()
        {
            sent += 1;
        }
    }
    sent
}

#[test]
fn bad_and_flooding_commands_are_clamped_or_rejected_and_counted() {
    require_dds("bad_and_flooding_commands_are_clamped_or_rejected_and_counted");
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist, 6);
    let bag = dir.path().join("trial.mcap");
    let controller = controller(&genome, 0, &[], DOMAIN);
    let sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "2",
            "--ticks",
            &TICKS.to_string(),
            "--json",
            "--bag",
            bag.to_str().unwrap(),
            "--discovery-timeout",
            "60",
        ],
        DOMAIN,
    );
    let stop = Arc::new(AtomicBool::new(false));
    let memory = Arc::new([AtomicU64::new(0), AtomicU64::new(0)]);
    let bad = {
        let (stop, memory, pid) = (Arc::clone(&stop), Arc::clone(&memory), sim.id());
        thread::spawn(move || bad_controller(stop, pid, memory))
    };
    let flooder = {
        let stop = Arc::clone(&stop);
        thread::spawn(move || flood(stop))
    };

    let finished = sim.wait(LIMIT);
    stop.store(true, Ordering::Relaxed);
    bad.join().expect("the bad controller ran");
    let flooded = flooder.join().expect("the flood ran");
    drop(controller);
    let (status, stdout) = finished.expect("sim_node finished in time: the flood did not hang it");
    assert!(status.success(), "sim_node failed: {status}\n{stdout}");
    eprintln!("flood: {flooded} commands; sim_node: {}", stdout.trim());

    // Robot 1's acted-on command was clamped at every tick; the flood and the
    // bad controller's other commands were rejected, each for its reason.
    let json = stdout.trim();
    assert_eq!(json_count(json, "ticks"), u64::from(TICKS));
    assert_eq!(json_count(json, "clamped"), u64::from(TICKS));
    // Under the flood, robot 1's command reader (keep last 16) may drop any writer's
    // samples before they are read, so not every stale or foreign command the bad
    // controller sent is seen (one run counted 38 stale of 39 sent); each reason is
    // counted, and none of them was acted on (`clamped` is one per tick).
    assert!(json_count(json, "stale") > 0, "{json}");
    assert!(json_count(json, "early") >= u64::from(TICKS), "{json}");
    assert!(json_count(json, "foreign_frame") > 0, "{json}");
    assert!(json_count(json, "foreign_trial") > 0, "{json}");
    assert_eq!(json_count(json, "undecodable"), 0);

    // The bag records what the physics acted on, and the counts.
    let reader = BagReader::open(&bag).unwrap();
    let acted: Vec<(u64, WheelVelocities)> = reader.read_topic("/footbot_1/cmd_wheels").unwrap();
    assert_eq!(acted.len(), TICKS as usize);
    for (k, (_, c)) in acted.iter().enumerate() {
        assert_eq!((c.left, c.right), (0.0, 1.0), "command of tick {k}");
        assert_eq!(tick_of(c.header.stamp), k as u32);
    }
    let tf: Vec<(u64, TFMessage)> = reader.read_topic("/tf").unwrap();
    assert!(tf.iter().all(|(_, m)| m.transforms.iter().all(|t| {
        let p = &t.transform.translation;
        p.x.is_finite() && p.y.is_finite()
    })));
    let status: Vec<(u64, EpisodeStatus)> = reader.read_topic("/episode/status").unwrap();
    assert_eq!(
        status.last().unwrap().1.state,
        EpisodeStatus::STATE_FINISHED
    );
    let checks = reader
        .metadata()
        .unwrap()
        .into_iter()
        .find(|m| m.name == COMMAND_CHECKS_METADATA)
        .expect("the bag records the command counts");
    for key in [
        "clamped",
        "stale",
        "early",
        "foreign_frame",
        "foreign_trial",
        "undecodable",
    ] {
        assert_eq!(
            checks.entries[key],
            json_count(json, key).to_string(),
            "{key}"
        );
    }

    let [start, peak] = [0, 1].map(|i| memory[i].load(Ordering::Relaxed));
    eprintln!("sim_node resident memory: {start} kB at the start, at most {peak} kB");
    assert!(start > 0, "the simulator's memory was read");
    assert!(
        peak < start + MEMORY_GROWTH_LIMIT_KB,
        "sim_node grew from {start} kB to {peak} kB under the flood"
    );
    assert!(Path::new(&bag).exists());
}
