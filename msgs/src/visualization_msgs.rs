//! `visualization_msgs`: markers for RViz and Foxglove, as defined in ROS 2 Jazzy
//! (earlier distributions lack `texture*`, `uv_coordinates` and `mesh_file`, so
//! their decoders cannot read these bytes).

use serde::{Deserialize, Serialize};

use crate::builtin_interfaces::Duration;
use crate::geometry_msgs::{Point, Pose, Vector3};
use crate::sensor_msgs::CompressedImage;
use crate::std_msgs::{ColorRGBA, Header};

/// `visualization_msgs/msg/UVCoordinate`: a texture coordinate.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Default)]
pub struct UVCoordinate {
    /// u.
    pub u: f32,
    /// v.
    pub v: f32,
}

/// `visualization_msgs/msg/MeshFile`: a mesh sent inline.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct MeshFile {
    /// File name, whose extension tells the format.
    pub filename: String,
    /// File contents.
    pub data: Vec<u8>,
}

/// `visualization_msgs/msg/Marker` (ROS 2 Jazzy): one shape to draw.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct Marker {
    /// Stamp and frame of the pose.
    pub header: Header,
    /// Namespace; (`ns`, `id`) identifies the marker.
    pub ns: String,
    /// Identifier within the namespace.
    pub id: i32,
    /// Shape: one of the shape constants ([`Marker::CYLINDER`], …).
    pub r#type: i32,
    /// [`Marker::ADD`], [`Marker::DELETE`] or [`Marker::DELETEALL`].
    pub action: i32,
    /// Pose of the shape.
    pub pose: Pose,
    /// Size, metres (meaning depends on the shape).
    pub scale: Vector3,
    /// Colour.
    pub color: ColorRGBA,
    /// How long the marker lasts; zero: forever.
    pub lifetime: Duration,
    /// Whether the marker moves with its frame.
    pub frame_locked: bool,
    /// Points of list and strip shapes.
    pub points: Vec<Point>,
    /// Per-point colours (may be empty).
    pub colors: Vec<ColorRGBA>,
    /// Texture URI.
    pub texture_resource: String,
    /// Inline texture.
    pub texture: CompressedImage,
    /// Texture coordinates.
    pub uv_coordinates: Vec<UVCoordinate>,
    /// Text of [`Marker::TEXT_VIEW_FACING`].
    pub text: String,
    /// Mesh URI of [`Marker::MESH_RESOURCE`].
    pub mesh_resource: String,
    /// Inline mesh.
    pub mesh_file: MeshFile,
    /// Whether the mesh's own materials are used.
    pub mesh_use_embedded_materials: bool,
}

#[allow(missing_docs)] // Constant names are the .msg file's.
impl Marker {
    pub const ARROW: i32 = 0;
    pub const CUBE: i32 = 1;
    pub const SPHERE: i32 = 2;
    pub const CYLINDER: i32 = 3;
    pub const LINE_STRIP: i32 = 4;
    pub const LINE_LIST: i32 = 5;
    pub const CUBE_LIST: i32 = 6;
    pub const SPHERE_LIST: i32 = 7;
    pub const POINTS: i32 = 8;
    pub const TEXT_VIEW_FACING: i32 = 9;
    pub const MESH_RESOURCE: i32 = 10;
    pub const TRIANGLE_LIST: i32 = 11;
    pub const ARROW_STRIP: i32 = 12;
    pub const ADD: i32 = 0;
    pub const MODIFY: i32 = 0;
    pub const DELETE: i32 = 2;
    pub const DELETEALL: i32 = 3;
}

/// `visualization_msgs/msg/MarkerArray`: markers published together.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct MarkerArray {
    /// The markers.
    pub markers: Vec<Marker>,
}

impl_ros_message!(UVCoordinate => visualization_msgs/UVCoordinate, deps: []);
impl_ros_message!(MeshFile => visualization_msgs/MeshFile, deps: []);
impl_ros_message!(Marker => visualization_msgs/Marker, deps: [
    std_msgs/Header, builtin_interfaces/Time,
    geometry_msgs/Pose, geometry_msgs/Point, geometry_msgs/Quaternion,
    geometry_msgs/Vector3, std_msgs/ColorRGBA, builtin_interfaces/Duration,
    sensor_msgs/CompressedImage, visualization_msgs/UVCoordinate, visualization_msgs/MeshFile,
]);
impl_ros_message!(MarkerArray => visualization_msgs/MarkerArray, deps: [
    visualization_msgs/Marker,
    std_msgs/Header, builtin_interfaces/Time,
    geometry_msgs/Pose, geometry_msgs/Point, geometry_msgs/Quaternion,
    geometry_msgs/Vector3, std_msgs/ColorRGBA, builtin_interfaces/Duration,
    sensor_msgs/CompressedImage, visualization_msgs/UVCoordinate, visualization_msgs/MeshFile,
]);
