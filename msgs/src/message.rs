//! The [`RosMessage`] trait and the macros that implement it from `.msg` files.

use serde::{Serialize, de::DeserializeOwned};

/// The line (80 `=`) that separates a message's definition from each of its
/// dependencies in a `ros2msg` schema, as rosbag2 writes it.
pub const SCHEMA_SEPARATOR: &str =
    "================================================================================";

/// A ROS 2 interface type: its names and its full `ros2msg` definition.
pub trait RosMessage: Serialize + DeserializeOwned {
    /// ROS package, e.g. `"foraging_msgs"`.
    const PACKAGE: &'static str;
    /// Interface kind: `"msg"` (the stack defines no services or actions).
    const KIND: &'static str;
    /// Type name inside the package, e.g. `"FootBotSensors"`.
    const NAME: &'static str;
    /// Full ROS 2 name, e.g. `"foraging_msgs/msg/FootBotSensors"` (the MCAP
    /// schema name rosbag2 uses).
    const TYPE_NAME: &'static str;
    /// The `ros2msg` schema: the type's own definition, then for each type it
    /// depends on (depth first, each once) a line of [`SCHEMA_SEPARATOR`], a
    /// line `MSG: pkg/Name` and that type's definition.
    const SCHEMA: &'static str;

    /// Name of the type on DDS, e.g.
    /// `"foraging_msgs::msg::dds_::FootBotSensors_"`.
    fn dds_type_name() -> String {
        format!("{}::{}::dds_::{}_", Self::PACKAGE, Self::KIND, Self::NAME)
    }
}

/// The text of a `.msg` file: ours from `msg/`, standard ones from
/// `src/standard/<pkg>/msg/`.
macro_rules! msg_text {
    (foraging_msgs, $name:ident) => {
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/msg/",
            stringify!($name),
            ".msg"
        ))
    };
    ($pkg:ident, $name:ident) => {
        include_str!(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/src/standard/",
            stringify!($pkg),
            "/msg/",
            stringify!($name),
            ".msg"
        ))
    };
}

/// Implements [`RosMessage`] (and, with feature `ros2`, `ros2_client::Message`).
///
/// `impl_ros_message!(Type => pkg/Name, deps: [pkg/Dep, ...])` takes the
/// definition from the `.msg` file.
macro_rules! impl_ros_message {
    ($ty:ty => $pkg:ident / $name:ident, deps: [$($dpkg:ident / $dname:ident),* $(,)?]) => {
        impl_ros_message!(@impl $ty, $pkg, msg, $name, [msg_text!($pkg, $name)], [$($dpkg / $dname),*]);
    };
    (@impl $ty:ty, $pkg:ident, $kind:ident, $name:ident, [$($own:tt)*],
     [$($dpkg:ident / $dname:ident),*]) => {
        impl $crate::RosMessage for $ty {
            const PACKAGE: &'static str = stringify!($pkg);
            const KIND: &'static str = stringify!($kind);
            const NAME: &'static str = stringify!($name);
            const TYPE_NAME: &'static str =
                concat!(stringify!($pkg), "/", stringify!($kind), "/", stringify!($name));
            const SCHEMA: &'static str = concat!(
                $($own)*
                $(,
                    "================================================================================\n",
                    "MSG: ", stringify!($dpkg), "/", stringify!($dname), "\n",
                    msg_text!($dpkg, $dname)
                )*
            );
        }

        #[cfg(feature = "ros2")]
        impl ros2_client::Message for $ty {}
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{foraging_msgs, geometry_msgs, std_msgs, visualization_msgs};

    #[test]
    fn separator_is_eighty_equals_signs() {
        assert_eq!(SCHEMA_SEPARATOR.len(), 80);
        assert!(SCHEMA_SEPARATOR.bytes().all(|b| b == b'='));
    }

    #[test]
    fn dds_name_follows_the_rmw_convention() {
        // rosidl's DDS name: package::kind::dds_::Name_ .
        assert_eq!(
            foraging_msgs::FootBotSensors::dds_type_name(),
            "foraging_msgs::msg::dds_::FootBotSensors_"
        );
        assert_eq!(
            geometry_msgs::PoseArray::dds_type_name(),
            "geometry_msgs::msg::dds_::PoseArray_"
        );
        assert_eq!(std_msgs::Header::TYPE_NAME, "std_msgs/msg/Header");
    }

    #[test]
    fn schema_lists_dependencies_after_separators() {
        let expected = "\
builtin_interfaces/Time stamp
string frame_id
================================================================================
MSG: builtin_interfaces/Time
int32 sec
uint32 nanosec
";
        assert_eq!(std_msgs::Header::SCHEMA, expected);
        assert!(geometry_msgs::PoseArray::SCHEMA.contains("\nMSG: geometry_msgs/Quaternion\n"));
        assert!(
            visualization_msgs::MarkerArray::SCHEMA
                .contains("\nMSG: visualization_msgs/MeshFile\n")
        );
    }
}
