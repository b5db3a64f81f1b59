//! The simulator node: one episode served over DDS to one controller per robot,
//! or a simulation worker.
//!
//! `sim_node [--mode lockstep|free-run] [--robots S] [--episode-seed N] ... [--ros-args -p name:=value ...]`
//! prints the deliveries at the end (`--json`: one JSON line, with the counts of
//! clamped and rejected commands); exits non-zero
//! if the episode could not be completed (a controller missing or silent), with
//! 128 + the signal's number if SIGINT or SIGTERM stopped it.
//!
//! `sim_node --worker [--name N] [--threads T]` (or `--mode worker`) is a
//! simulation worker of distributed evolution instead (see
//! [`sim_node::command_line`]).

#[cfg(feature = "ros2")]
#[path = "sim_node/ros_main.rs"]
mod ros_main;

#[cfg(feature = "ros2")]
fn main() -> std::process::ExitCode {
    ros_main::main()
}

/// Built without DDS: the node cannot run, and says why.
#[cfg(not(feature = "ros2"))]
fn main() -> std::process::ExitCode {
    msgs::WithoutRos2::node("sim_node").exit()
}
