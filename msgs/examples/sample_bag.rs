//! Writes a small bag with every message type, for checking it with other readers
//! (`tests/read_bag_with_python.py`, Foxglove, `ros2 bag info`).
//!
//! `cargo run -p msgs --example sample_bag -- OUT.mcap [TICKS]`

use std::collections::BTreeMap;

use msgs::bag::{BagError, BagOptions, BagWriter, TopicQos};
use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::*;
use msgs::geometry_msgs::{
    Point, Pose, PoseArray, Quaternion, Transform, TransformStamped, Vector3,
};
use msgs::rosgraph_msgs::Clock;
use msgs::sensor_msgs::LaserScan;
use msgs::std_msgs::{ColorRGBA, Header};
use msgs::tf2_msgs::TFMessage;
use msgs::visualization_msgs::{Marker, MarkerArray};

const TICK_NS: u64 = 100_000_000;
const ROBOTS: usize = 4;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args.next().ok_or("usage: sample_bag OUT.mcap [TICKS]")?;
    let ticks: u64 = args.next().map_or(Ok(600), |t| t.parse())?;
    let start = std::time::Instant::now();
    let messages = write(&path, ticks)?;
    eprintln!("{path}: {messages} messages in {:?}", start.elapsed());
    Ok(())
}

fn write(path: &str, ticks: u64) -> Result<u64, BagError> {
    let mut bag = BagWriter::create(path, BagOptions::default())?;
    bag.add_metadata(
        "experiment",
        BTreeMap::from([("seed".to_owned(), "1".to_owned())]),
    )?;
    bag.declare_topic::<MarkerArray>("/arena/markers", TopicQos::LATCHED)?;
    let arena = MarkerArray {
        markers: vec![Marker {
            header: Header::new(Time::default(), "arena"),
            ns: "areas".into(),
            r#type: Marker::CUBE,
            pose: Pose {
                position: Point {
                    x: 1.0,
                    y: 0.5,
                    z: 0.0,
                },
                ..Pose::default()
            },
            scale: Vector3 {
                x: 2.0,
                y: 1.0,
                z: 0.01,
            },
            color: ColorRGBA {
                r: 0.2,
                g: 0.8,
                b: 0.2,
                a: 0.5,
            },
            ..Marker::default()
        }],
    };
    bag.write("/arena/markers", 0, &arena)?;
    let mut count = 1;
    for tick in 0..ticks {
        let t = tick * TICK_NS;
        let stamp = Time::from_nanos(t);
        bag.write("/clock", t, &Clock { clock: stamp })?;
        let mut tf = TFMessage::default();
        for i in 0..ROBOTS {
            let frame = format!("footbot_{i}/base_link");
            let phase = (tick as f64) * 0.01 + i as f64;
            let sensors = FootBotSensors {
                header: Header::new(stamp, frame.clone()),
                trial: 0,
                light: std::array::from_fn(|k| ((phase + k as f64).sin() + 1.0) / 2.0),
                proximity: std::array::from_fn(|k| if k == i { 0.5 } else { 0.0 }),
                ground: [2.0 / 3.0; 4],
                lidar: std::array::from_fn(|k| k as f64 / 8.0),
            };
            bag.write(&format!("/footbot_{i}/sensors"), t, &sensors)?;
            let wheels = WheelVelocities {
                header: Header::new(stamp, frame.clone()),
                trial: 0,
                left: 0.5,
                right: 0.25 + i as f64 * 0.1,
            };
            bag.write(&format!("/footbot_{i}/cmd_wheels"), t, &wheels)?;
            let scan = LaserScan {
                header: Header::new(stamp, frame.clone()),
                angle_increment: 5f32.to_radians(),
                angle_max: 355f32.to_radians(),
                scan_time: 0.1,
                range_max: 4.0,
                ranges: (0..72).map(|m| 1.0 + m as f32 / 72.0).collect(),
                ..LaserScan::default()
            };
            bag.write(&format!("/footbot_{i}/scan"), t, &scan)?;
            tf.transforms.push(TransformStamped {
                header: Header::new(stamp, "arena"),
                child_frame_id: frame,
                transform: Transform {
                    translation: Vector3 {
                        x: 0.5 + 0.3 * i as f64,
                        y: 3.0,
                        z: 0.0,
                    },
                    rotation: Quaternion::from_yaw(phase),
                },
            });
            count += 3;
        }
        bag.write("/tf", t, &tf)?;
        let objects = PoseArray {
            header: Header::new(stamp, "arena"),
            poses: (0..10)
                .map(|k| Pose {
                    position: Point {
                        x: 0.1 + 0.18 * k as f64,
                        y: 5.5,
                        z: 0.0,
                    },
                    ..Pose::default()
                })
                .collect(),
        };
        bag.write("/objects", t, &objects)?;
        let status = EpisodeStatus {
            header: Header::new(stamp, ""),
            tick: tick as u32,
            ticks_total: ticks as u32,
            state: EpisodeStatus::STATE_RUNNING,
            ..EpisodeStatus::default()
        };
        bag.write("/episode/status", t, &status)?;
        count += 4;
    }
    let end = ticks * TICK_NS;
    bag.write(
        "/evolution/generation",
        end,
        &GenerationStats {
            behaviour: "generalist".into(),
            team_size: ROBOTS as u32,
            generation: 1,
            fitness: vec![1.0, 2.0, 3.0],
            best_genome: vec![0.5; 506],
            ..GenerationStats::default()
        },
    )?;
    bag.write(
        "/workers/status",
        end,
        &WorkerStatus {
            worker: "w".into(),
            ..WorkerStatus::default()
        },
    )?;
    bag.write(
        "/workers/batch",
        end,
        &EvaluationBatch {
            worker: "w".into(),
            genomes: vec![0.1; 1012],
            tasks: vec![
                EpisodeTask { index: 0, seed: 1 },
                EpisodeTask { index: 1, seed: 2 },
            ],
            ..EvaluationBatch::default()
        },
    )?;
    bag.write(
        "/workers/results",
        end,
        &EvaluationResults {
            worker: "w".into(),
            indices: vec![0, 1],
            fitness: vec![3.0, 4.0],
            ..EvaluationResults::default()
        },
    )?;
    bag.finish()?;
    Ok(count + 4)
}
