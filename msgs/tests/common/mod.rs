//! Sample messages shared by the integration tests: the same values as the
//! samples of `golden/make_golden.py`, so their encodings can be compared.
#![allow(dead_code)] // Each test binary uses a different subset.

use msgs::builtin_interfaces::{Duration, Time};
use msgs::foraging_msgs::*;
use msgs::geometry_msgs::*;
use msgs::rosgraph_msgs::Clock;
use msgs::sensor_msgs::{CompressedImage, LaserScan};
use msgs::std_msgs::{ColorRGBA, Header};
use msgs::tf2_msgs::TFMessage;
use msgs::visualization_msgs::{Marker, MarkerArray, MeshFile, UVCoordinate};

pub fn header(sec: i32, nanosec: u32, frame: &str) -> Header {
    Header::new(Time { sec, nanosec }, frame)
}

pub fn identity() -> Quaternion {
    Quaternion {
        x: 0.0,
        y: 0.0,
        z: 0.0,
        w: 1.0,
    }
}

pub fn header_sample() -> Header {
    header(1, 2, "footbot_0/base_link")
}

pub fn clock_sample() -> Clock {
    Clock {
        clock: Time {
            sec: 59,
            nanosec: 900_000_000,
        },
    }
}

pub fn laser_scan_sample() -> LaserScan {
    LaserScan {
        header: header(0, 100_000_000, "footbot_1/base_link"),
        angle_min: 0.0,
        angle_max: 6.108_652_4,
        angle_increment: 0.087_266_46,
        time_increment: 0.0,
        scan_time: 0.1,
        range_min: 0.0,
        range_max: 4.0,
        ranges: vec![0.5, 4.0, 1.25],
        intensities: vec![],
    }
}

pub fn pose_array_sample() -> PoseArray {
    PoseArray {
        header: header(2, 0, "arena"),
        poses: vec![
            Pose {
                position: Point {
                    x: 0.1,
                    y: 5.5,
                    z: 0.0,
                },
                orientation: identity(),
            },
            Pose {
                position: Point {
                    x: 1.9,
                    y: 0.3,
                    z: 0.0,
                },
                orientation: Quaternion {
                    x: 0.0,
                    y: 0.0,
                    z: std::f64::consts::FRAC_1_SQRT_2,
                    w: std::f64::consts::FRAC_1_SQRT_2,
                },
            },
        ],
    }
}

pub fn tf_sample() -> TFMessage {
    TFMessage {
        transforms: vec![TransformStamped {
            header: header(4, 200_000_000, "arena"),
            child_frame_id: "footbot_0/base_link".into(),
            transform: Transform {
                translation: Vector3 {
                    x: 1.0,
                    y: 2.5,
                    z: 0.0,
                },
                rotation: Quaternion {
                    x: 0.0,
                    y: 0.0,
                    z: -0.5,
                    w: 0.866_025_403_784_438_6,
                },
            },
        }],
    }
}

pub fn marker_array_sample() -> MarkerArray {
    MarkerArray {
        markers: vec![Marker {
            header: header(3, 5, "arena"),
            ns: "objects".into(),
            id: 7,
            r#type: Marker::CYLINDER,
            action: Marker::ADD,
            pose: Pose {
                position: Point {
                    x: 0.5,
                    y: 1.25,
                    z: 0.04,
                },
                orientation: identity(),
            },
            scale: Vector3 {
                x: 0.1,
                y: 0.1,
                z: 0.08,
            },
            color: ColorRGBA {
                r: 1.0,
                g: 0.5,
                b: 0.25,
                a: 1.0,
            },
            lifetime: Duration { sec: 0, nanosec: 0 },
            frame_locked: true,
            points: vec![Point {
                x: 1.0,
                y: 2.0,
                z: 3.0,
            }],
            colors: vec![ColorRGBA {
                r: 0.1,
                g: 0.2,
                b: 0.3,
                a: 0.4,
            }],
            texture_resource: String::new(),
            texture: CompressedImage {
                header: header(0, 0, ""),
                format: "png".into(),
                data: vec![1, 2, 3],
            },
            uv_coordinates: vec![UVCoordinate { u: 0.5, v: 0.75 }],
            text: "hi".into(),
            mesh_resource: String::new(),
            mesh_file: MeshFile {
                filename: "m.stl".into(),
                data: vec![9],
            },
            mesh_use_embedded_materials: false,
        }],
    }
}

pub fn sensors_sample() -> FootBotSensors {
    FootBotSensors {
        header: header(12, 300_000_000, "footbot_3/base_link"),
        trial: 0x0123_4567_89AB_CDEF,
        light: std::array::from_fn(|i| i as f64 / 24.0),
        proximity: std::array::from_fn(|i| 1.0 - i as f64 / 48.0),
        ground: [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0],
        lidar: std::array::from_fn(|k| 0.125 * k as f64),
    }
}

pub fn wheels_sample() -> WheelVelocities {
    WheelVelocities {
        header: header(12, 300_000_000, "footbot_3/base_link"),
        trial: 0x0123_4567_89AB_CDEF,
        left: 0.25,
        right: 0.75,
    }
}

pub fn episode_status_sample() -> EpisodeStatus {
    EpisodeStatus {
        header: header(60, 0, ""),
        tick: 600,
        ticks_total: 600,
        deliveries: 17,
        seed: 1_234_567_890_123,
        state: EpisodeStatus::STATE_FINISHED,
        message: String::new(),
    }
}

pub fn generation_stats_sample() -> GenerationStats {
    GenerationStats {
        header: header(0, 0, ""),
        behaviour: "generalist".into(),
        team_size: 4,
        run: 3,
        generation: 17,
        best: 12.0,
        mean: 3.5,
        median: 3.0,
        std: 2.25,
        fitness: vec![12.0, 0.0, 3.0],
        best_genome: vec![0.1, -0.2],
        seed: 7,
    }
}

pub fn batch_sample() -> EvaluationBatch {
    EvaluationBatch {
        worker: "w1".into(),
        batch_id: 42,
        behaviour: "dropper".into(),
        team_size: 2,
        substeps: 10,
        ticks: 600,
        ticks_per_second: 10,
        genomes: vec![0.5, -0.25, 1.0],
        tasks: vec![
            EpisodeTask { index: 0, seed: 11 },
            EpisodeTask {
                index: 5,
                seed: (1 << 63) + 1,
            },
        ],
    }
}

pub fn results_sample() -> EvaluationResults {
    EvaluationResults {
        worker: "w1".into(),
        batch_id: 42,
        indices: vec![0, 5],
        fitness: vec![3.0, 8.0],
        error: String::new(),
        error_kind: EvaluationResults::ERROR_NONE,
    }
}

pub fn worker_status_sample() -> WorkerStatus {
    WorkerStatus {
        worker: "sim_a".into(),
        state: WorkerStatus::STATE_BUSY,
        batch_id: 9,
        threads: 2,
    }
}
