//! `geometry_msgs`: points, orientations, poses, transforms and velocities.

use serde::{Deserialize, Serialize};

use crate::std_msgs::Header;

/// `geometry_msgs/msg/Point`: a position, metres.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Default)]
pub struct Point {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// `geometry_msgs/msg/Vector3`: a free vector.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Default)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// `geometry_msgs/msg/Quaternion`: an orientation. The default is the identity
/// (`w` = 1), as the `.msg` file's default values say.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

impl Default for Quaternion {
    fn default() -> Self {
        Self::from_yaw(0.0)
    }
}

impl Quaternion {
    /// The rotation by `yaw` radians about +z (heading in the plane).
    pub fn from_yaw(yaw: f64) -> Self {
        let (s, c) = (libm::sin(yaw / 2.0), libm::cos(yaw / 2.0));
        Self {
            x: 0.0,
            y: 0.0,
            z: s,
            w: c,
        }
    }
}

/// `geometry_msgs/msg/Pose`: position and orientation.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Default)]
pub struct Pose {
    /// Position.
    pub position: Point,
    /// Orientation.
    pub orientation: Quaternion,
}

/// `geometry_msgs/msg/PoseArray`: poses in one frame (the objects, here).
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct PoseArray {
    /// Stamp and frame of all poses.
    pub header: Header,
    /// The poses.
    pub poses: Vec<Pose>,
}

/// `geometry_msgs/msg/Transform`: a rigid transform.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Default)]
pub struct Transform {
    /// Translation.
    pub translation: Vector3,
    /// Rotation.
    pub rotation: Quaternion,
}

/// `geometry_msgs/msg/TransformStamped`: the transform from `header.frame_id`
/// to `child_frame_id`.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct TransformStamped {
    /// Stamp and parent frame.
    pub header: Header,
    /// Child frame.
    pub child_frame_id: String,
    /// Pose of the child frame in the parent frame.
    pub transform: Transform,
}

/// `geometry_msgs/msg/Twist`: a velocity, linear (m/s) and angular (rad/s). On
/// `cmd_vel` a differential-drive robot reads `linear.x` (forward speed) and
/// `angular.z` (turn rate, counter-clockwise); the other components are 0.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Default)]
pub struct Twist {
    /// Linear velocity, m/s.
    pub linear: Vector3,
    /// Angular velocity, rad/s.
    pub angular: Vector3,
}

impl_ros_message!(Point => geometry_msgs/Point, deps: []);
impl_ros_message!(Twist => geometry_msgs/Twist, deps: [geometry_msgs/Vector3]);
impl_ros_message!(Vector3 => geometry_msgs/Vector3, deps: []);
impl_ros_message!(Quaternion => geometry_msgs/Quaternion, deps: []);
impl_ros_message!(Pose => geometry_msgs/Pose, deps: [geometry_msgs/Point, geometry_msgs/Quaternion]);
impl_ros_message!(PoseArray => geometry_msgs/PoseArray, deps: [
    std_msgs/Header, builtin_interfaces/Time,
    geometry_msgs/Pose, geometry_msgs/Point, geometry_msgs/Quaternion,
]);
impl_ros_message!(Transform => geometry_msgs/Transform, deps: [
    geometry_msgs/Vector3, geometry_msgs/Quaternion,
]);
impl_ros_message!(TransformStamped => geometry_msgs/TransformStamped, deps: [
    std_msgs/Header, builtin_interfaces/Time,
    geometry_msgs/Transform, geometry_msgs/Vector3, geometry_msgs/Quaternion,
]);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turn_yaw() {
        // Yaw π/2: z = sin(π/4) = √2/2, w = cos(π/4) = √2/2.
        let q = Quaternion::from_yaw(std::f64::consts::FRAC_PI_2);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((q.z - h).abs() < 1e-15 && (q.w - h).abs() < 1e-15);
        assert_eq!(Quaternion::default().w, 1.0);
    }
}
