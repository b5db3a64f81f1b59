//! One foot-bot's controller node.
//!
//! `controller_node (--genome FILE | --log RUN_DIR/log.mcap --generation G) [--robot I]
//! [--ros-args -r __ns:=/footbot_<i> ...]` answers each reading on
//! `<ns>/sensors` with wheel velocities on `<ns>/cmd_wheels` (and/or a Twist on
//! `<ns>/cmd_vel` with `--output`), until SIGINT or SIGTERM; `--lidar-from-scan`
//! takes the LiDAR inputs from a real `<ns>/scan` (docs/HARDWARE.md).

#[cfg(feature = "ros2")]
#[path = "controller_node/ros_main.rs"]
mod ros_main;

#[cfg(feature = "ros2")]
fn main() -> std::process::ExitCode {
    ros_main::main()
}

/// Built without DDS: the node cannot run, and says why.
#[cfg(not(feature = "ros2"))]
fn main() -> std::process::ExitCode {
    msgs::WithoutRos2::node("controller_node").exit()
}
