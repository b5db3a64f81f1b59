//! The node itself (built with the `ros2` feature).

use std::process::ExitCode;

use msgs::ros::{Ended, RosArgs, RunningNode, exit_status};
use sim_node::command_line::{Role, SimNodeArgs};
use sim_node::node::{self, SimConfig, SimOutcome};

/// The node\'s `main`.
pub fn main() -> ExitCode {
    exit_status("sim_node", run())
}

fn run() -> anyhow::Result<ExitCode> {
    let (own, ros) = RosArgs::split(std::env::args_os())?;
    let role =
        SimNodeArgs::role_from(RosArgs::clap_args(own, &ros)).unwrap_or_else(|error| error.exit());
    match role {
        Role::Worker(flags) => {
            sim_node::worker::run_worker(flags.into_options(ros))?;
            Ok(ExitCode::SUCCESS)
        }
        Role::Trial { mode, args } => trial(&args.validate(mode)?, &ros),
    }
}

/// Serves one trial; a signal ends it unfinished, with the signal's exit status.
fn trial(config: &SimConfig, ros: &RosArgs) -> anyhow::Result<ExitCode> {
    let mut running = RunningNode::start(node::NODE_NAME, "/", ros)?;
    let ended = running.until_shutdown(async |ros_node| node::run(ros_node, config).await)?;
    // The runtime first (it holds the spinner), then the node: peers see it leave.
    drop(running);
    match ended {
        Ended::Signalled(signal) => Ok(ExitCode::from(signal.exit_code())),
        Ended::Done(outcome) => {
            print_outcome(&outcome?, config.json);
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn print_outcome(outcome: &SimOutcome, json: bool) {
    if json {
        let c = &outcome.commands;
        println!(
            "{{\"deliveries\":{},\"ticks\":{},\"seed\":{},\"robots\":{},\"discovery_s\":{},\"tick_loop_s\":{},\
             \"commands\":{{\"clamped\":{},\"stale\":{},\"early\":{},\"foreign_frame\":{},\"foreign_trial\":{},\"undecodable\":{}}}}}",
            outcome.deliveries,
            outcome.ticks,
            outcome.seed,
            outcome.robots,
            outcome.discovery.as_secs_f64(),
            outcome.tick_loop.as_secs_f64(),
            c.clamped,
            c.stale,
            c.early,
            c.foreign_frame,
            c.foreign_trial,
            c.undecodable
        );
    } else {
        println!("deliveries: {}", outcome.deliveries);
    }
}
