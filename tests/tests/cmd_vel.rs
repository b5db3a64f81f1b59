//! `geometry_msgs/Twist` on `cmd_vel`: a teleop-like publisher drives a simulated
//! foot-bot in free-run, and a controller publishing Twist (its LiDAR from the
//! simulator's `scan`) drives one too. Run inside `../shared/netns`.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use controller::Behaviour;
use controller::drive::DifferentialDrive;
use integration_tests::{Node, binary, domains, genome_file, require_dds};
use msgs::geometry_msgs::{Twist, Vector3};
use msgs::ros::{RosArgs, RosNode};
use msgs::topics;

/// Longer than any wait here on a loaded machine; a hang fails.
const LIMIT: Duration = Duration::from_secs(120);

/// A free-running simulator of one robot for 3 simulated seconds, tracing.
fn free_run_sim(trace: &std::path::Path, domain: u16) -> Node {
    Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "1",
            "--mode",
            "free-run",
            "--ticks",
            "30",
            "--real-time-factor",
            "2",
            "--discovery-timeout",
            "60",
            "--trace",
            trace.to_str().unwrap(),
        ],
        domain,
    )
}

/// The (left, right) commands of robot 0 in a trace, tick by tick.
fn commands(trace: &str) -> Vec<(f64, f64)> {
    let csv = std::fs::read_to_string(trace).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (left, right) = (column("left"), column("right"));
    csv.lines()
        .filter(|l| l.contains(",footbot_0,"))
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            (cells[left].parse().unwrap(), cells[right].parse().unwrap())
        })
        .collect()
}

#[test]
fn a_teleop_twist_drives_a_simulated_foot_bot() {
    require_dds("a_teleop_twist_drives_a_simulated_foot_bot");
    const DOMAIN: u16 = domains::CMD_VEL_TELEOP;
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("trace.csv");
    let sim = free_run_sim(&trace, DOMAIN);
    // What teleop_twist_keyboard sends for "forward, turning left".
    let twist = Twist {
        linear: Vector3 {
            x: 0.5,
            y: 0.0,
            z: 0.0,
        },
        angular: Vector3 {
            x: 0.0,
            y: 0.0,
            z: 1.0,
        },
    };
    let stop = Arc::new(AtomicBool::new(false));
    let teleop = {
        let stop = Arc::clone(&stop);
        std::thread::spawn(move || {
            let mut node = RosNode::on_domain(DOMAIN, "teleop", "/", &RosArgs::default()).unwrap();
            let publisher = topics::CMD_VEL.of(0).publisher(&mut node).unwrap();
            while !stop.load(Ordering::Relaxed) {
                publisher.publish(twist).unwrap();
                std::thread::sleep(Duration::from_millis(20));
            }
        })
    };
    let (status, _) = sim.wait(LIMIT).expect("sim_node finished in time");
    stop.store(true, Ordering::Relaxed);
    teleop.join().unwrap();
    assert!(status.success(), "sim_node failed: {status}");
    let expected = DifferentialDrive::FOOT_BOT.wheel_speeds(&twist);
    let commands = commands(trace.to_str().unwrap());
    let driven = commands
        .iter()
        .filter(|&&c| c == (expected.left, expected.right))
        .count();
    // 0.5 ∓ 0.07 m/s on every tick after the first command arrived (the last row
    // is the idle state after the episode).
    assert!(driven > 10, "{commands:?}");
    assert!(
        commands
            .iter()
            .all(|&c| c == (0.0, 0.0) || c == (expected.left, expected.right)),
        "{commands:?}"
    );
}

#[test]
fn a_controller_publishing_twist_with_lidar_from_scan_drives_a_foot_bot() {
    require_dds("a_controller_publishing_twist_with_lidar_from_scan_drives_a_foot_bot");
    const DOMAIN: u16 = domains::CMD_VEL_CONTROLLER;
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("trace.csv");
    let genome = genome_file(dir.path(), Behaviour::Generalist, 4);
    let sim = free_run_sim(&trace, DOMAIN);
    let controller = Node::start(
        &binary("controller_node"),
        &[
            "--genome",
            genome.to_str().unwrap(),
            "--output",
            "twist",
            "--lidar-from-scan",
        ],
        DOMAIN,
    );
    let (status, _) = sim.wait(LIMIT).expect("sim_node finished in time");
    assert!(status.success(), "sim_node failed: {status}");
    assert!(controller.terminate().success());
    // The network's speeds are sigmoids, never 0: every tick after the first
    // command is driven through cmd_vel.
    let commands = commands(trace.to_str().unwrap());
    let driven = commands
        .iter()
        .filter(|&&(l, r)| l > 0.0 && r > 0.0)
        .count();
    assert!(driven > 10, "{commands:?}");
}
