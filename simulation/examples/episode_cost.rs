//! `episode_cost`: one in-process 60 s episode of the full task with S robots and M
//! objects, every robot driven by the same genome file, for measuring how an episode's
//! cost grows with S and M under callgrind (BENCHMARKS.md, "Faster at the same bits"):
//!
//! ```text
//! cargo build --release -p simulation --example episode_cost
//! valgrind --tool=callgrind target/release/examples/episode_cost GENOME S M [SEED]
//! ```

use std::process::ExitCode;

use controller::{GenomeFile, Network};
use simulation::episode::{Scenario, run_episode};

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: episode_cost GENOME ROBOTS OBJECTS [SEED]";
    let [genome, robots, objects, rest @ ..] = args.as_slice() else {
        eprintln!("{usage}");
        return ExitCode::FAILURE;
    };
    let parse = |what: &str| what.parse::<u64>().map_err(|e| format!("{what}: {e}"));
    let run = || -> Result<(), String> {
        let file = GenomeFile::load(genome).map_err(|e| e.to_string())?;
        let network = Network::new(&file.genome);
        let robots = parse(robots)? as usize;
        let mut scenario = Scenario::full_task(robots);
        scenario.objects = parse(objects)? as usize;
        let seed = rest.first().map(|s| parse(s)).transpose()?.unwrap_or(3);
        let controllers = vec![&network; robots];
        let result = run_episode(&scenario, seed, &controllers).map_err(|e| e.to_string())?;
        println!(
            "{robots} robots, {} objects, seed {seed}: {} deliveries",
            scenario.objects, result.deliveries
        );
        Ok(())
    };
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("episode_cost: {e}");
            ExitCode::FAILURE
        }
    }
}
