//! The episode's state as ROS 2 messages: pure conversions, one per topic.

use msgs::builtin_interfaces::{Duration, Time};
use msgs::foraging_msgs::{EpisodeStatus, FootBotSensors};
use msgs::geometry_msgs::{
    Point as RosPoint, Pose as RosPose, PoseArray, Quaternion, Transform, TransformStamped, Vector3,
};
use msgs::rosgraph_msgs::Clock;
use msgs::sensor_msgs::LaserScan;
use msgs::std_msgs::{ColorRGBA, Header};
use msgs::tf2_msgs::TFMessage;
use msgs::visualization_msgs::{Marker, MarkerArray};

use crate::arena::{ARENA_LENGTH, ARENA_WIDTH, Area, LIGHTS, WALL_HEIGHT};
use crate::body::{OBJECT_HEIGHT, Point, Pose, ROBOT_RADIUS};
use crate::episode::Episode;
use crate::sensors::{LIDAR_RANGE, LIDAR_RAY_SPACING};
use crate::sensors::{LIDAR_RAYS, SensorReadings};

/// The fixed frame of the arena: origin at its corner (0, 0), z up.
pub const ARENA_FRAME: &str = "arena";

pub use msgs::topics::robot_name;

/// Frame of robot `i`'s body: `footbot_<i>/base_link` (`robot_name(i)` + `/base_link`).
/// Built without `format!`: a recorded trial names a frame in ≈ 20 000 messages.
pub fn base_link(robot: usize) -> String {
    const PREFIX: &str = "footbot_";
    const SUFFIX: &str = "/base_link";
    let mut digits = itoa::Buffer::new();
    let number = digits.format(robot);
    let mut frame = String::with_capacity(PREFIX.len() + number.len() + SUFFIX.len());
    frame.push_str(PREFIX);
    frame.push_str(number);
    frame.push_str(SUFFIX);
    frame
}

/// `/clock` at `stamp`.
pub fn clock(stamp: Time) -> Clock {
    Clock { clock: stamp }
}

/// `/footbot_<i>/sensors` of trial `trial`: the readings, in the ANN's input order.
pub fn sensors(robot: usize, trial: u64, stamp: Time, readings: &SensorReadings) -> FootBotSensors {
    FootBotSensors {
        header: header(stamp, base_link(robot)),
        trial,
        light: readings.light,
        proximity: readings.proximity,
        ground: readings.ground,
        lidar: readings.lidar,
    }
}

/// `/footbot_<i>/scan`: the 72 LiDAR rays, ranges from the body's centre
/// (the frame's origin), `+inf` where nothing is within range (REP 117), one scan
/// every `scan_seconds` (the control tick).
pub fn scan(robot: usize, stamp: Time, scan_seconds: f64, rays: &[f64; LIDAR_RAYS]) -> LaserScan {
    LaserScan {
        header: header(stamp, base_link(robot)),
        angle_min: 0.0,
        angle_max: (LIDAR_RAY_SPACING * (LIDAR_RAYS - 1) as f64) as f32,
        angle_increment: LIDAR_RAY_SPACING as f32,
        time_increment: 0.0,
        scan_time: scan_seconds as f32,
        range_min: ROBOT_RADIUS as f32,
        range_max: (ROBOT_RADIUS + LIDAR_RANGE) as f32,
        ranges: rays.iter().map(|d| (d + ROBOT_RADIUS) as f32).collect(),
        intensities: Vec::new(),
    }
}

/// `/tf`: arena → `footbot_<i>/base_link` for every robot.
pub fn transforms(stamp: Time, poses: &[Pose]) -> TFMessage {
    TFMessage {
        transforms: poses
            .iter()
            .enumerate()
            .map(|(i, pose)| TransformStamped {
                header: header(stamp, ARENA_FRAME.to_owned()),
                child_frame_id: base_link(i),
                transform: Transform {
                    translation: Vector3 {
                        x: pose.x,
                        y: pose.y,
                        z: 0.0,
                    },
                    rotation: Quaternion::from_yaw(pose.heading),
                },
            })
            .collect(),
    }
}

/// `/objects`: the objects now in the arena (those waiting to respawn left out).
pub fn objects(stamp: Time, episode: &Episode) -> PoseArray {
    PoseArray {
        header: header(stamp, ARENA_FRAME.to_owned()),
        poses: (0..episode.object_count())
            .filter_map(|j| episode.object(j))
            .map(|p| floor_pose(p, OBJECT_HEIGHT / 2.0))
            .collect(),
    }
}

/// `/episode/status`.
pub fn status(stamp: Time, episode: &Episode, state: u8, message: String) -> EpisodeStatus {
    EpisodeStatus {
        header: header(stamp, ARENA_FRAME.to_owned()),
        tick: episode.tick(),
        ticks_total: episode.scenario().setting.ticks,
        deliveries: episode.deliveries(),
        seed: episode.seed(),
        state,
        message,
    }
}

/// `/arena/markers`: the four areas (floor tiles in their grey), the four walls
/// and the three lights, for RViz and Foxglove.
pub fn arena_markers() -> MarkerArray {
    let mut markers = Vec::new();
    for (id, area) in Area::ALL.into_iter().enumerate() {
        let (y0, y1) = area.y_range();
        let grey = area.floor_grey() as f32;
        markers.push(marker(
            "areas",
            id,
            Marker::CUBE,
            floor_pose(
                Point {
                    x: ARENA_WIDTH / 2.0,
                    y: (y0 + y1) / 2.0,
                },
                -0.005,
            ),
            [ARENA_WIDTH, y1 - y0, 0.01],
            [grey, grey, grey, 1.0],
        ));
    }
    const WALL: f64 = 0.02;
    let walls = [
        (ARENA_WIDTH / 2.0, 0.0, ARENA_WIDTH, WALL),
        (ARENA_WIDTH / 2.0, ARENA_LENGTH, ARENA_WIDTH, WALL),
        (0.0, ARENA_LENGTH / 2.0, WALL, ARENA_LENGTH),
        (ARENA_WIDTH, ARENA_LENGTH / 2.0, WALL, ARENA_LENGTH),
    ];
    for (id, (x, y, dx, dy)) in walls.into_iter().enumerate() {
        markers.push(marker(
            "walls",
            id,
            Marker::CUBE,
            floor_pose(Point { x, y }, WALL_HEIGHT / 2.0),
            [dx, dy, WALL_HEIGHT],
            [0.4, 0.3, 0.2, 1.0],
        ));
    }
    for (id, light) in LIGHTS.iter().enumerate() {
        markers.push(marker(
            "lights",
            id,
            Marker::SPHERE,
            floor_pose(
                Point {
                    x: light.x,
                    y: light.y,
                },
                light.height,
            ),
            [0.05, 0.05, 0.05],
            [1.0, 0.9, 0.0, 1.0],
        ));
    }
    MarkerArray { markers }
}

fn marker(
    ns: &str,
    id: usize,
    shape: i32,
    pose: RosPose,
    [x, y, z]: [f64; 3],
    [r, g, b, a]: [f32; 4],
) -> Marker {
    Marker {
        header: header(Time::default(), ARENA_FRAME.to_owned()),
        ns: ns.to_owned(),
        id: id as i32,
        r#type: shape,
        action: Marker::ADD,
        pose,
        scale: Vector3 { x, y, z },
        color: ColorRGBA { r, g, b, a },
        lifetime: Duration::default(),
        ..Marker::default()
    }
}

fn floor_pose(p: Point, z: f64) -> RosPose {
    RosPose {
        position: RosPoint { x: p.x, y: p.y, z },
        orientation: Quaternion::default(),
    }
}

fn header(stamp: Time, frame_id: String) -> Header {
    Header { stamp, frame_id }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_base_link_is_the_robot_name_and_base_link() {
        for robot in [0, 1, 9, 10, 99, 100, 12_345, usize::MAX] {
            assert_eq!(base_link(robot), format!("{}/base_link", robot_name(robot)));
        }
    }

    #[test]
    fn scan_ranges_are_from_the_centre_and_infinite_when_empty() {
        let mut rays = [f64::INFINITY; LIDAR_RAYS];
        rays[0] = 1.0;
        let scan = scan(3, Time::default(), 0.1, &rays);
        assert_eq!(scan.header.frame_id, "footbot_3/base_link");
        assert_eq!(scan.ranges.len(), 72);
        assert_eq!(scan.scan_time, 0.1);
        // 1 m from the surface is 1 + 0.085036758 m from the centre.
        assert_eq!(scan.ranges[0], (1.0 + ROBOT_RADIUS) as f32);
        assert!(scan.ranges[1].is_infinite());
        // 71 rays of 5° span 355°.
        assert!((f64::from(scan.angle_max) - 355f64.to_radians()).abs() < 1e-6);
    }

    #[test]
    fn transforms_carry_each_pose() {
        let poses = [
            Pose {
                x: 1.0,
                y: 2.0,
                heading: 0.0,
            },
            Pose {
                x: 0.5,
                y: 4.0,
                heading: std::f64::consts::PI,
            },
        ];
        let tf = transforms(Time::default(), &poses);
        assert_eq!(tf.transforms.len(), 2);
        assert_eq!(tf.transforms[1].child_frame_id, "footbot_1/base_link");
        assert_eq!(tf.transforms[1].header.frame_id, ARENA_FRAME);
        assert_eq!(tf.transforms[1].transform.translation.y, 4.0);
        // A half turn about z: w = cos(π/2) ≈ 0, z = sin(π/2) = 1.
        assert!(tf.transforms[1].transform.rotation.w.abs() < 1e-12);
        assert_eq!(tf.transforms[1].transform.rotation.z, 1.0);
    }

    #[test]
    fn the_controllers_folding_of_our_scan_is_the_simulators_lidar() {
        use crate::episode::Scenario;
        use controller::WheelSpeeds;
        use controller::lidar::{FOOT_BOT_RADIUS, LIDAR_RANGE, LidarFolding};
        assert_eq!(FOOT_BOT_RADIUS, ROBOT_RADIUS);
        assert_eq!(LIDAR_RANGE, crate::sensors::LIDAR_RANGE);
        let mut episode = Episode::new(&Scenario::full_task(4), 3).unwrap();
        let speeds = [0.2, 0.9, 0.5, 0.0].map(|left| WheelSpeeds { left, right: 0.6 });
        let mut sectors_seen = 0;
        for tick in 0..40 {
            for i in 0..4 {
                let stamp =
                    msgs::builtin_interfaces::stamp_of_tick(tick, crate::episode::TICKS_PER_SECOND);
                let published = scan(i, stamp, 0.1, &episode.lidar_scan(i));
                // As recorded in a bag and read back.
                let recorded: LaserScan = msgs::decode_cdr(&msgs::encode_cdr(&published)).unwrap();
                let folded = LidarFolding::default().sectors(&recorded);
                let sensed = episode.sensors(i).lidar;
                for k in 0..8 {
                    // The wire's f32 ranges (< 4.1 m, rounded within 2.4e-7 m) move a
                    // sector value (d / 4) by less than 1e-7.
                    assert!(
                        (folded[k] - sensed[k]).abs() < 1e-7,
                        "tick {tick}, robot {i}, sector {k}: {} vs {}",
                        folded[k],
                        sensed[k]
                    );
                    sectors_seen += usize::from(sensed[k] > 0.0);
                }
            }
            episode.step(&speeds).unwrap();
        }
        // Not a comparison of empty sectors: walls and robots were in range.
        assert!(sectors_seen > 40 * 4, "{sectors_seen}");
    }

    #[test]
    fn markers_show_four_areas_four_walls_three_lights() {
        let markers = arena_markers().markers;
        let count = |ns: &str| markers.iter().filter(|m| m.ns == ns).count();
        assert_eq!((count("areas"), count("walls"), count("lights")), (4, 4, 3));
        // The source is the whitest tile.
        assert_eq!(markers[3].color.r, 1.0);
    }
}
