//! One foot-bot's controller node.
//!
//! `controller_node (--genome FILE | --log RUN_DIR/log.mcap --generation G) [--robot I]
//! [--ros-args -r __ns:=/footbot_<i> ...]` answers each reading on
//! `<ns>/sensors` with wheel velocities on `<ns>/cmd_wheels`, until SIGINT or
//! SIGTERM.

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;
use clap::Parser;
use controller_node::node::{self, GenomeSource};
use msgs::ros::{LogLevel, RosArgs, RosNode, shutdown_signal};

/// Command line of the controller node (flags can also be `-p name:=value`).
#[derive(Debug, Parser)]
#[command(
    name = "controller_node",
    version = msgs::SOFTWARE_VERSION,
    about = "One foot-bot's ANN controller as a ROS 2 node"
)]
struct Args {
    /// Genome file to run.
    #[arg(long, conflicts_with_all = ["log", "generation"], required_unless_present = "log")]
    genome: Option<PathBuf>,
    /// Evolution run log (`log.mcap`) to take the best genome of a generation from.
    #[arg(long, requires = "generation")]
    log: Option<PathBuf>,
    /// The generation whose best genome to run (with `--log`).
    #[arg(long)]
    generation: Option<u32>,
    /// Robot index: the node's namespace is `/footbot_<robot>` unless `-r __ns:=` says otherwise.
    #[arg(long, default_value_t = 0)]
    robot: usize,
}

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(error) => {
            eprintln!("controller_node: {error:#}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> anyhow::Result<ExitCode> {
    let (own, ros) = RosArgs::split(std::env::args_os())?;
    let args = Args::parse_from(RosArgs::clap_args(own, &ros));
    let source = match (args.genome, args.log, args.generation) {
        (Some(file), _, _) => GenomeSource::File(file),
        (None, Some(path), Some(generation)) => GenomeSource::Log { path, generation },
        _ => anyhow::bail!("give --genome FILE, or --log FILE with --generation G"),
    };
    let network = source.network()?;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")?;
    let namespace = format!("/footbot_{}", args.robot);
    let mut ros_node = RosNode::new(node::NODE_NAME, &namespace, &ros)?;
    runtime.spawn(ros_node.spinner()?);
    ros_node.log(LogLevel::Info, &format!("running {source:?}"));
    let result = runtime.block_on(async {
        tokio::select! {
            result = node::run(&mut ros_node, &network) => Some(result),
            signal = shutdown_signal() => { signal.ok(); None }
        }
    });
    // The runtime first (it holds the spinner), then the node: peers see it leave.
    drop(runtime);
    drop(ros_node);
    match result {
        None => Ok(ExitCode::SUCCESS),
        Some(Ok(())) => Ok(ExitCode::SUCCESS),
        Some(Err(error)) => Err(error.into()),
    }
}
