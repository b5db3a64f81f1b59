//! The worker's flags: `sim_node --worker [--name N] [--threads T]`, or the ROS
//! way, `sim_node --ros-args -p mode:=worker -p threads:=2` (the mode itself is
//! chosen by [`crate::command_line`]).

use clap::Args;
use msgs::ros::RosArgs;

use super::node::{WorkerOptions, default_worker_name};

/// Flags of `sim_node` in worker mode, a part of its command line
/// ([`crate::command_line::SimNodeArgs`]).
#[derive(Debug, Clone, Args)]
pub struct WorkerArgs {
    /// The worker's unique name (default: sim_worker_HOST_PID, this host's name and process id).
    #[arg(long)]
    pub name: Option<String>,
    /// Episodes evaluated in parallel [default: the machine's cores; at most 4 per
    /// core, a larger count is lowered with a warning].
    #[arg(long)]
    pub threads: Option<usize>,
}

impl WorkerArgs {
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
