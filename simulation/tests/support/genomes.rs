//! Fixed pseudo-random networks for tests and benchmarks, needing no RNG crate.
//! Included by path (`#[path = "…/support/genomes.rs"] mod genomes;`) from
//! `tests/` and `benches/`, so every one of them draws the same genomes.

use controller::Network;

/// A network whose 506 genes are SplitMix64 draws from `salt`, uniform in
/// [−scale, scale] (scale 1: as generation 1 of the EA draws them).
pub fn pseudo_random_network(salt: u64, scale: f64) -> Network {
    let mut state = salt.wrapping_mul(0x2545_F491_4F6C_DD1D);
    let genes: Vec<f64> = (0..controller::network::GENOME_LENGTH)
        .map(|_| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            (((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * scale
        })
        .collect();
    Network::from_genes(&genes).expect("finite genes of the right length")
}
