//! `sensor_msgs`: laser scans (the LiDAR) and compressed images (used by markers).

use serde::{Deserialize, Serialize};

use crate::std_msgs::Header;

/// `sensor_msgs/msg/LaserScan`: one sweep of a planar range finder.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct LaserScan {
    /// Stamp of the first ray and frame of the sensor.
    pub header: Header,
    /// Angle of the first ray, rad.
    pub angle_min: f32,
    /// Angle of the last ray, rad.
    pub angle_max: f32,
    /// Angle between rays, rad.
    pub angle_increment: f32,
    /// Time between rays, s.
    pub time_increment: f32,
    /// Time between scans, s.
    pub scan_time: f32,
    /// Smallest valid range, m.
    pub range_min: f32,
    /// Largest valid range, m.
    pub range_max: f32,
    /// Ranges, m (outside [range_min, range_max]: no hit).
    pub ranges: Vec<f32>,
    /// Intensities (may be empty).
    pub intensities: Vec<f32>,
}

/// `sensor_msgs/msg/CompressedImage`: an encoded image (a marker's texture).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct CompressedImage {
    /// Stamp and camera frame.
    pub header: Header,
    /// Encoding, e.g. `"png"`.
    pub format: String,
    /// The encoded image.
    pub data: Vec<u8>,
}

impl_ros_message!(LaserScan => sensor_msgs/LaserScan, deps: [
    std_msgs/Header, builtin_interfaces/Time,
]);
impl_ros_message!(CompressedImage => sensor_msgs/CompressedImage, deps: [
    std_msgs/Header, builtin_interfaces/Time,
]);
