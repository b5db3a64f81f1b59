//! The sensors held against ARGoS 3, reading by reading: 738 robot-states (tick 0 of 30
//! episodes, and 84 moments of evolved-controller episodes in which bodies touch and
//! overlap by a few mm), each rebuilt from `argos/sensors/configurations.csv`, and
//! every light, proximity and motor-ground reading compared with what ARGoS read for
//! the same poses (`argos/sensors/readings.csv`; `argos/README.md` says how they were
//! recorded). The rules these readings pin are MODEL.md §4's "ray queries": a ray is
//! not stopped by a body it starts inside, and another robot's gripper disc is seen.

use std::collections::BTreeMap;
use std::path::Path;

use simulation::body::{Point, Pose};
use simulation::sensors::{
    GROUND_SENSORS, RING_SIZE, Scene, SensorReadings, gripper_centres, sense,
};

/// Largest difference allowed from ARGoS: its float literals (`0.085036758f` for the
/// ring radius, `0.1f` for the proximity range) move a proximity reading by up to
/// 9.3·10⁻⁷ (MODEL.md §4); everything else agrees to rounding.
const TOLERANCE: f64 = 1e-6;

/// One configuration: every robot's pose and every object's centre, in index order.
#[derive(Default)]
struct Configuration {
    robots: BTreeMap<usize, Pose>,
    objects: BTreeMap<usize, Point>,
}

/// A robot of a configuration: the configuration's name and the robot's index.
type RobotState = (String, usize);

/// One ARGoS reading: which robot, which sensor, the value, and the rule it exercises.
struct Reading {
    config: String,
    robot: usize,
    kind: String,
    index: usize,
    argos: f64,
    cause: String,
}

fn data(file: &str) -> csv::Reader<std::fs::File> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/argos/sensors")
        .join(file);
    csv::Reader::from_path(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn number(field: &str) -> f64 {
    field.parse().unwrap_or_else(|e| panic!("{field:?}: {e}"))
}

fn configurations() -> BTreeMap<String, Configuration> {
    let mut configurations: BTreeMap<String, Configuration> = BTreeMap::new();
    for record in data("configurations.csv").records() {
        let r = record.unwrap();
        let config = configurations.entry(r[1].to_string()).or_default();
        let index: usize = r[3].parse().unwrap();
        let (x, y) = (number(&r[4]), number(&r[5]));
        match &r[2] {
            "robot" => {
                let heading = number(&r[6]);
                config.robots.insert(index, Pose { x, y, heading });
            }
            "object" => {
                config.objects.insert(index, Point { x, y });
            }
            other => panic!("unknown entity {other:?}"),
        }
    }
    configurations
}

fn readings() -> Vec<Reading> {
    data("readings.csv")
        .records()
        .map(|record| {
            let r = record.unwrap();
            Reading {
                config: r[1].to_string(),
                robot: r[2].parse().unwrap(),
                kind: r[3].to_string(),
                index: r[4].parse().unwrap(),
                argos: number(&r[5]),
                cause: r[6].to_string(),
            }
        })
        .collect()
}

/// What the simulator senses for every robot of every configuration.
fn sensed(
    configurations: &BTreeMap<String, Configuration>,
) -> BTreeMap<RobotState, SensorReadings> {
    let mut out = BTreeMap::new();
    for (name, config) in configurations {
        let robots: Vec<Pose> = config.robots.values().copied().collect();
        let objects: Vec<Point> = config.objects.values().copied().collect();
        assert_eq!(
            config.robots.keys().copied().collect::<Vec<_>>(),
            (0..robots.len()).collect::<Vec<_>>()
        );
        let grippers = gripper_centres(&robots);
        let scene = Scene {
            robots: &robots,
            grippers: &grippers,
            objects: &objects,
        };
        for me in 0..robots.len() {
            let mut readings = SensorReadings::default();
            sense(&scene, me, &mut readings, None);
            out.insert((name.clone(), me), readings);
        }
    }
    out
}

fn ours(readings: &SensorReadings, kind: &str, index: usize) -> f64 {
    match kind {
        "light" => readings.light[index],
        "proximity" => readings.proximity[index],
        "ground" => readings.ground[index],
        other => panic!("unknown sensor kind {other:?}"),
    }
}

#[test]
fn every_reading_of_the_738_robot_states_matches_argos() {
    let configurations = configurations();
    let robot_states: usize = configurations.values().map(|c| c.robots.len()).sum();
    assert_eq!(robot_states, 738, "the reference data changed");
    let sensed = sensed(&configurations);
    let readings = readings();
    // Every robot-state has all 24 + 24 + 4 readings.
    assert_eq!(
        readings.len(),
        robot_states * (2 * RING_SIZE + GROUND_SENSORS)
    );

    // Per rule the readings exercise: how many, how many off, and the largest difference.
    let mut by_cause: BTreeMap<String, (usize, usize, f64)> = BTreeMap::new();
    let mut worst = Vec::new();
    for r in &readings {
        let robot = &sensed[&(r.config.clone(), r.robot)];
        let diff = (ours(robot, &r.kind, r.index) - r.argos).abs();
        let cause = if r.cause.is_empty() {
            "agrees"
        } else {
            &r.cause
        };
        let entry = by_cause.entry(format!("{} {cause}", r.kind)).or_default();
        entry.0 += 1;
        entry.2 = entry.2.max(diff);
        if diff.is_nan() || diff > TOLERANCE {
            entry.1 += 1;
            if worst.len() < 20 {
                worst.push(format!(
                    "{} robot {} {} {}: ours {} ARGoS {} ({cause})",
                    r.config,
                    r.robot,
                    r.kind,
                    r.index,
                    ours(robot, &r.kind, r.index),
                    r.argos
                ));
            }
        }
    }
    let table: Vec<String> = by_cause
        .iter()
        .map(|(cause, (n, off, max))| {
            format!("{cause}: {n} readings, {off} off, max diff {max:.1e}")
        })
        .collect();
    eprintln!("{}", table.join("\n"));
    let off: usize = by_cause.values().map(|v| v.1).sum();
    assert_eq!(
        off,
        0,
        "{off} readings differ from ARGoS by more than {TOLERANCE}:\n{}\nfirst ones:\n{}",
        table.join("\n"),
        worst.join("\n")
    );
    // The rules the data pins were exercised: contact readings and the gripper disc.
    for rule in [
        "proximity ray_starts_inside_wall",
        "proximity ray_starts_inside_robot",
        "proximity ray_starts_inside_object",
        "proximity gripper_nub_hit",
        "light gripper_nub_occludes_light",
    ] {
        assert!(
            by_cause.get(rule).is_some_and(|v| v.0 > 0),
            "no reading exercises {rule}"
        );
    }
}

/// A configuration as a scene file: the paper's areas (for the floor the ground sensors
/// read), one tick, every robot standing.
fn scene_file(config: &Configuration) -> String {
    let mut toml = String::from("ticks = 1\nareas = true\n");
    for pose in config.robots.values() {
        toml += &format!(
            "[[robot]]\nx = {:?}\ny = {:?}\nheading = {:?}\nleft = 0.0\nright = 0.0\n",
            pose.x, pose.y, pose.heading
        );
    }
    for object in config.objects.values() {
        toml += &format!("[[object]]\nx = {:?}\ny = {:?}\n", object.x, object.y);
    }
    toml
}

#[test]
fn a_scene_of_touching_bodies_records_argos_readings_in_its_bag() {
    // Every moving reference state (bodies overlapping each other and the walls by a few
    // mm) run from outside as a scene, `foraging-episode --scene … --bag …`; the bag's
    // tick-0 sensors messages hold ARGoS's readings.
    let configurations = configurations();
    // Per robot-state: (sensor kind, index, ARGoS's value).
    let mut expected: BTreeMap<RobotState, Vec<(String, usize, f64)>> = BTreeMap::new();
    for r in readings() {
        expected
            .entry((r.config, r.robot))
            .or_default()
            .push((r.kind, r.index, r.argos));
    }
    let dir = tempfile::tempdir().unwrap();
    let mut checked = 0;
    for (name, config) in configurations.iter().filter(|(n, _)| n.starts_with('m')) {
        let scene = dir.path().join(format!("{name}.toml"));
        std::fs::write(&scene, scene_file(config)).unwrap();
        let bag = dir.path().join(format!("{name}.mcap"));
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
            .arg("--scene")
            .arg(&scene)
            .arg("--bag")
            .arg(&bag)
            .output()
            .unwrap();
        assert!(
            output.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        let reader = msgs::bag::BagReader::open(&bag).unwrap();
        for robot in 0..config.robots.len() {
            let topic = format!("/footbot_{robot}/sensors");
            let messages = reader
                .read_topic::<msgs::foraging_msgs::FootBotSensors>(&topic)
                .unwrap();
            let (time, tick0) = &messages[0];
            assert_eq!(*time, 0, "{name} {topic}: the first sensors are tick 0's");
            for (kind, index, argos) in &expected[&(name.clone(), robot)] {
                let ours = match kind.as_str() {
                    "light" => tick0.light[*index],
                    "proximity" => tick0.proximity[*index],
                    _ => tick0.ground[*index],
                };
                assert!(
                    (ours - argos).abs() <= TOLERANCE,
                    "{name} robot {robot} {kind} {index}: bag {ours}, ARGoS {argos}"
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 528 * (2 * RING_SIZE + GROUND_SENSORS));
}

#[test]
fn a_scene_refuses_the_flags_it_would_ignore() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("one.toml");
    std::fs::write(
        &scene,
        "ticks = 1\n[[robot]]\nx = 1.0\ny = 1.0\nheading = 0.0\nleft = 0.0\nright = 0.0\n",
    )
    .unwrap();
    for flag in [
        ["--slide-rest", "cache"],
        ["--slope-speed-rule", "continuous"],
    ] {
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
            .arg("--scene")
            .arg(&scene)
            .args(flag)
            .output()
            .unwrap();
        assert!(
            !output.status.success(),
            "{flag:?} was accepted with --scene"
        );
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains("cannot be used with"), "{flag:?}: {stderr}");
    }
}

#[test]
fn a_scene_refuses_only_what_cannot_be_simulated() {
    let dir = tempfile::tempdir().unwrap();
    let run = |body: &str| {
        let scene = dir.path().join("s.toml");
        std::fs::write(&scene, format!("ticks = 1\n{body}")).unwrap();
        std::process::Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
            .arg("--scene")
            .arg(&scene)
            .output()
            .unwrap()
    };
    let robot = |x: f64, y: f64| {
        format!("[[robot]]\nx = {x}\ny = {y}\nheading = 0.0\nleft = 0.0\nright = 0.0\n")
    };
    // Pressed 5 mm into the wall, and two robots overlapping by 8 mm: accepted.
    let pressed = robot(2.0 - 0.085036758 + 0.005, 3.0);
    let touching = robot(1.0, 1.0) + &robot(1.0 + 2.0 * 0.085036758 - 0.008, 1.0);
    for ok in [pressed, touching] {
        let output = run(&ok);
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
    // A centre beyond the wall, or inside another body: refused, saying why.
    for (bad, why) in [
        (robot(2.01, 3.0), "outside the arena"),
        (robot(1.0, 1.0) + &robot(1.05, 1.0), "inside the other body"),
    ] {
        let output = run(&bad);
        assert!(!output.status.success());
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(why), "{stderr}");
    }
}
