//! One scenario + one seed + one set of genomes gives the same trace, bit for bit,
//! whatever else runs alongside and on whichever thread.

use controller::{Behaviour, Network};
use rayon::prelude::*;
use simulation::episode::{Scenario, run_episode_traced};

use crate::support::genomes;

fn network(salt: u64) -> Network {
    genomes::pseudo_random_network(salt, 1.0)
}

fn trace_bytes(behaviour: Behaviour, robots: usize, seed: u64, net: &Network) -> Vec<u8> {
    let scenario = Scenario::for_behaviour(behaviour, robots);
    let (_, trace) = run_episode_traced(&scenario, seed, &vec![net; robots]).unwrap();
    let mut bytes = Vec::new();
    trace.write_csv(0.1, &mut bytes).unwrap();
    bytes
}

#[test]
fn the_same_episode_twice_gives_the_same_trace() {
    let net = network(3);
    let first = trace_bytes(Behaviour::Generalist, 4, 42, &net);
    assert_eq!(first, trace_bytes(Behaviour::Generalist, 4, 42, &net));
    assert_ne!(
        first,
        trace_bytes(Behaviour::Generalist, 4, 43, &net),
        "the seed matters"
    );
}

#[test]
fn episodes_in_parallel_and_in_any_order_give_the_same_traces() {
    let nets: Vec<Network> = (0..3).map(network).collect();
    let jobs: Vec<(Behaviour, usize, u64, usize)> = (0..12)
        .map(|i| (Behaviour::ALL[i % 3], 1 + i % 4, 100 + i as u64, i % 3))
        .collect();
    let sequential: Vec<Vec<u8>> = jobs
        .iter()
        .map(|&(b, s, seed, n)| trace_bytes(b, s, seed, &nets[n]))
        .collect();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(4)
        .build()
        .unwrap();
    let parallel: Vec<Vec<u8>> = pool.install(|| {
        jobs.par_iter()
            .rev()
            .map(|&(b, s, seed, n)| trace_bytes(b, s, seed, &nets[n]))
            .collect()
    });
    let parallel: Vec<Vec<u8>> = parallel.into_iter().rev().collect();
    assert!(
        sequential == parallel,
        "a trace changed when run in parallel / in another order"
    );
}
