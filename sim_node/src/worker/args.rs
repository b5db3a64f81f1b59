//! The worker's command line: `sim_node --worker [--name N] [--threads T]`, or the
//! ROS way, `sim_node --ros-args -p mode:=worker -p threads:=2`.

use std::ffi::OsString;

use clap::Parser;
use msgs::ros::RosArgs;

use super::node::{WorkerOptions, default_worker_name};

/// Flags of `sim_node` in worker mode.
#[derive(Debug, Clone, Parser)]
#[command(
    name = "sim_node",
    version = msgs::SOFTWARE_VERSION,
    about = "Simulation worker of distributed evolution"
)]
pub struct WorkerArgs {
    /// Run as a worker (the same as `--mode worker`).
    #[arg(long)]
    pub worker: bool,
    /// `worker` (other modes are the episode node's).
    #[arg(long)]
    pub mode: Option<String>,
    /// The worker's unique name (default: sim_worker_HOST_PID, this host's name and process id).
    #[arg(long)]
    pub name: Option<String>,
    /// Episodes evaluated in parallel [default: the machine's cores].
    #[arg(long)]
    pub threads: Option<usize>,
}

impl WorkerArgs {
    /// Whether the (program's own and ROS parameter) flags ask for worker mode.
    pub fn requested(args: &[OsString]) -> bool {
        args.iter().enumerate().any(|(i, arg)| {
            arg == "--worker"
                || arg == "--mode=worker"
                || (arg == "--mode" && args.get(i + 1).is_some_and(|next| next == "worker"))
        })
    }

    /// The worker's options, with the command line's ROS section.
    pub fn into_options(self, ros_args: RosArgs) -> WorkerOptions {
        WorkerOptions {
            name: self.name.unwrap_or_else(default_worker_name),
            threads: self.threads.unwrap_or_else(|| {
                std::thread::available_parallelism().map_or(1, std::num::NonZero::get)
            }),
            ros_args,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<OsString> {
        list.iter().map(OsString::from).collect()
    }

    #[test]
    fn worker_mode_is_asked_by_flag_or_by_mode() {
        assert!(WorkerArgs::requested(&args(&["sim_node", "--worker"])));
        assert!(WorkerArgs::requested(&args(&[
            "sim_node", "--mode", "worker"
        ])));
        assert!(WorkerArgs::requested(&args(&["sim_node", "--mode=worker"])));
        assert!(!WorkerArgs::requested(&args(&[
            "sim_node", "--mode", "lockstep"
        ])));
        assert!(!WorkerArgs::requested(&args(&[
            "sim_node", "--name", "worker"
        ])));
    }

    #[test]
    fn ros_parameters_set_the_options() {
        let (own, ros) = RosArgs::split(args(&[
            "sim_node",
            "--ros-args",
            "-p",
            "mode:=worker",
            "-p",
            "name:=w7",
            "-p",
            "threads:=3",
        ]))
        .unwrap();
        let all = RosArgs::clap_args(own, &ros);
        assert!(WorkerArgs::requested(&all));
        let options = WorkerArgs::parse_from(all).into_options(ros);
        assert_eq!((options.name.as_str(), options.threads), ("w7", 3));
    }
}
