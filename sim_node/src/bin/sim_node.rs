//! The simulator node: one episode served over DDS to one controller per robot.
//!
//! `sim_node [--mode lockstep|free-run] [--robots S] [--seed N] ... [--ros-args -p name:=value ...]`
//! prints the deliveries at the end (`--json`: one JSON line, with the counts of
//! clamped and rejected commands); exits non-zero
//! if the episode could not be completed (a controller missing or silent).

use std::process::ExitCode;

use anyhow::Context as _;
use clap::Parser;
use msgs::ros::{RosArgs, RosNode, shutdown_signal};
use sim_node::node::{self, SimArgs, SimOutcome};

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(error) => {
            eprintln!("sim_node: {error:#}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> anyhow::Result<ExitCode> {
    let (own, ros) = RosArgs::split(std::env::args_os())?;
    let own = RosArgs::clap_args(own, &ros);
    if sim_node::worker::WorkerArgs::requested(&own) {
        let options = sim_node::worker::WorkerArgs::parse_from(own).into_options(ros);
        sim_node::worker::run_worker(options)?;
        return Ok(ExitCode::SUCCESS);
    }
    let args = SimArgs::parse_from(own);
    let config = args.validate()?;
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .context("starting the async runtime")?;
    let mut ros_node = RosNode::new(node::NODE_NAME, "/", &ros)?;
    runtime.spawn(ros_node.spinner()?);
    let result = runtime.block_on(async {
        tokio::select! {
            result = node::run(&mut ros_node, &config) => Some(result),
            _ = shutdown_signal() => None,
        }
    });
    // The runtime first (it holds the spinner), then the node: peers see it leave.
    drop(runtime);
    drop(ros_node);
    match result {
        None => Ok(ExitCode::from(130)),
        Some(Ok(outcome)) => {
            print_outcome(&outcome, config.json);
            Ok(ExitCode::SUCCESS)
        }
        Some(Err(error)) => Err(error.into()),
    }
}

fn print_outcome(outcome: &SimOutcome, json: bool) {
    if json {
        let c = &outcome.commands;
        println!(
            "{{\"deliveries\":{},\"ticks\":{},\"seed\":{},\"robots\":{},\"discovery_s\":{},\"tick_loop_s\":{},\
             \"commands\":{{\"clamped\":{},\"stale\":{},\"early\":{},\"foreign_frame\":{},\"undecodable\":{}}}}}",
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
            c.undecodable
        );
    } else {
        println!("deliveries: {}", outcome.deliveries);
    }
}
