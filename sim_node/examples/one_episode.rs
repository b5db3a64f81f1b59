use controller_node::Network;
fn main() {
    let robots: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(8);
    let genes: Vec<f64> = (0..506)
        .map(|i| ((i * 7919) % 201) as f64 / 100.0 - 1.0)
        .collect();
    let net = Network::from_genes(&genes).unwrap();
    let scenario = sim_node::episode::Scenario::full_task(robots);
    let r = sim_node::episode::run_episode(&scenario, 3, &vec![&net; robots]).unwrap();
    println!("{}", r.deliveries);
}
