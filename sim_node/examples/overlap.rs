use controller_node::Network;
use rand::{RngExt, SeedableRng};
use sim_node::body::{OBJECT_RADIUS, ROBOT_RADIUS};
use sim_node::episode::{Scenario, run_episode_traced};
fn main() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let sub: u32 = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(10);
    let mut worst: f64 = 0.0;
    let mut total = 0;
    let t = std::time::Instant::now();
    for seed in 0..20 {
        let genes: Vec<f64> = (0..506).map(|_| rng.random_range(-4.0..4.0)).collect();
        let net = Network::from_genes(&genes).unwrap();
        let beh = [
            controller_node::Behaviour::Generalist,
            controller_node::Behaviour::Dropper,
            controller_node::Behaviour::Collector,
        ][seed as usize % 3];
        let sc = Scenario::for_behaviour(beh, 8).with_substeps(sub);
        let (r, trace) = run_episode_traced(&sc, seed, &[&net; 8]).unwrap();
        total += r.deliveries;
        for rec in &trace.ticks {
            let mut d: Vec<(f64, f64, f64)> = rec
                .robots
                .iter()
                .map(|r| (r.pose.x, r.pose.y, ROBOT_RADIUS))
                .collect();
            d.extend(
                rec.objects
                    .iter()
                    .flatten()
                    .map(|p| (p.x, p.y, OBJECT_RADIUS)),
            );
            for i in 0..d.len() {
                for j in i + 1..d.len() {
                    let g = (d[i].0 - d[j].0).hypot(d[i].1 - d[j].1) - d[i].2 - d[j].2;
                    if -g > worst {
                        worst = -g;
                        println!(
                            "seed {seed} {beh:?} tick {} pair {i} {j} (robots 0..8) overlap {:.2} mm",
                            rec.tick,
                            -g * 1000.0
                        );
                    }
                }
                worst = worst
                    .max(d[i].2 - d[i].0)
                    .max(d[i].0 + d[i].2 - 2.0)
                    .max(d[i].2 - d[i].1)
                    .max(d[i].1 + d[i].2 - 6.0);
            }
        }
    }
    println!(
        "sub={sub} worst overlap {:.4} mm, deliveries {total}, {:.1} ms/ep",
        worst * 1000.0,
        t.elapsed().as_secs_f64() * 50.0
    );
}
