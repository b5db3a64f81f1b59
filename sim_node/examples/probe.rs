use controller_node::Network;
use rand::{RngExt, SeedableRng};
use sim_node::episode::{Scenario, run_episode};
fn main() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    for s in [2usize, 8] {
        for sub in [1u32, 10] {
            let genes: Vec<f64> = (0..506).map(|_| rng.random_range(-1.0..1.0)).collect();
            let net = Network::from_genes(&genes).unwrap();
            let nets = vec![&net; s];
            let sc = Scenario::full_task(s).with_substeps(sub);
            let t = std::time::Instant::now();
            let mut d = 0;
            for seed in 0..10 { d += run_episode(&sc, seed, &nets).unwrap().deliveries; }
            println!("S={s} sub={sub}: {:.2} ms/episode, deliveries {d}", t.elapsed().as_secs_f64() * 100.0);
        }
    }
}
