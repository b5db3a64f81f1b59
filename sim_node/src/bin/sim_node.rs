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

use std::process::ExitCode;

use msgs::ros::{Ended, RosArgs, RunningNode, exit_status};
use sim_node::command_line::{Role, SimNodeArgs};
use sim_node::node::{self, SimConfig, SimOutcome};

fn main() -> ExitCode {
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
