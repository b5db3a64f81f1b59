//! A foreign DDS implementation drives robot 0 in lockstep: see foreign_dds.py.
//!
//! Needs Cyclone DDS's Python binding in a venv under target/, installed
//! beforehand (outside netns, with network):
//! `scripts/test` (it installs cyclonedds into target/python-venv and sets FORAGING_TEST_PYTHON).
//! Without it the test fails, saying so.

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use integration_tests::{Node, binary, domains, require_dds, test_python};

const TICKS: u32 = 50;
const DOMAIN: u16 = domains::FOREIGN_DDS;

#[test]
fn cyclone_dds_discovers_decodes_and_drives_a_robot() {
    require_dds("cyclone_dds_discovers_decodes_and_drives_a_robot");
    let python = test_python("cyclonedds");
    let dir = tempfile::tempdir().unwrap();
    let trace = dir.path().join("trace.csv");
    let sim = Node::start(
        &binary("sim_node"),
        &[
            "--robots",
            "1",
            "--ticks",
            &TICKS.to_string(),
            "--trace",
            trace.to_str().unwrap(),
            "--discovery-timeout",
            "30",
        ],
        DOMAIN,
    );
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/foreign_dds.py");
    let status = Command::new(&python)
        .arg(script)
        .args([DOMAIN.to_string(), TICKS.to_string()])
        .env("ROS_DOMAIN_ID", DOMAIN.to_string())
        .status()
        .unwrap();
    assert!(status.success(), "the Cyclone DDS controller failed");
    let (status, stdout) = sim
        .wait(Duration::from_secs(60))
        .expect("sim_node finished");
    assert!(status.success());
    assert!(stdout.starts_with("deliveries: "));
    // Robot 0 moved: its first and last rows differ in position.
    let csv = std::fs::read_to_string(trace).unwrap();
    let rows: Vec<&str> = csv.lines().filter(|l| l.contains(",footbot_0,")).collect();
    assert_eq!(rows.len(), TICKS as usize + 1);
    let position = |row: &str| row.split(',').skip(3).take(2).collect::<Vec<_>>().join(",");
    assert_ne!(position(rows[0]), position(rows[rows.len() - 1]));
}
