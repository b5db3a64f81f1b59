//! The EA's random stream: ChaCha8 with uniform and Gaussian draws written out
//! here, in IEEE-754 basic arithmetic (+, −, ×, ÷, √) and `libm`'s pure-Rust `log`,
//! so that a seed gives the same numbers on every platform and with every version
//! of `rand` (std's `f64::ln` is the platform libm's, whose last bit may differ).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::seed::splitmix64;

/// 2⁻⁵³: the spacing of the 53-bit uniform grid on [0, 1).
const UNIT_SPACING: f64 = 1.0 / (1u64 << 53) as f64;

/// A deterministic random stream, seeded once from an identity's seed.
pub(crate) struct Stream(ChaCha8Rng);

impl Stream {
    /// The stream whose 256-bit ChaCha key is SplitMix64's first four outputs from
    /// state `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        let mut key = [0u8; 32];
        let mut state = seed;
        for chunk in key.chunks_exact_mut(8) {
            chunk.copy_from_slice(&splitmix64(state).to_le_bytes());
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        }
        Self(ChaCha8Rng::from_seed(key))
    }

    /// Uniform on [0, 1), a multiple of 2⁻⁵³ (like Python's `random.random()`).
    pub(crate) fn unit(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 * UNIT_SPACING
    }

    /// Uniform on [low, high).
    pub(crate) fn uniform(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }

    /// Uniform integer in [0, n), unbiased (Lemire's multiply-and-reject). `n > 0`.
    pub(crate) fn below(&mut self, n: u64) -> u64 {
        debug_assert!(n > 0);
        let threshold = n.wrapping_neg() % n;
        loop {
            let product = u128::from(self.0.next_u64()) * u128::from(n);
            if (product as u64) >= threshold {
                return (product >> 64) as u64;
            }
        }
    }

    /// Normal with mean `mean` and standard deviation `sigma`: Marsaglia's polar
    /// method, keeping the first of each accepted pair.
    pub(crate) fn normal(&mut self, mean: f64, sigma: f64) -> f64 {
        loop {
            let u = 2.0 * self.unit() - 1.0;
            let v = 2.0 * self.unit() - 1.0;
            let s = u * u + v * v;
            if s > 0.0 && s < 1.0 {
                return mean + sigma * u * (-2.0 * libm::log(s) / s).sqrt();
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn below_stays_in_range(seed in any::<u64>(), n in 1u64..1000) {
            let mut stream = Stream::new(seed);
            for _ in 0..100 {
                prop_assert!(stream.below(n) < n);
            }
        }
    }

    #[test]
    fn unit_is_on_the_53_bit_grid_in_range() {
        let mut stream = Stream::new(7);
        for _ in 0..10_000 {
            let u = stream.unit();
            assert!((0.0..1.0).contains(&u));
            assert_eq!((u * (1u64 << 53) as f64).fract(), 0.0);
        }
    }

    #[test]
    fn same_seed_same_stream_other_seed_other_stream() {
        let draw = |seed| {
            let mut s = Stream::new(seed);
            (0..8).map(|_| s.unit().to_bits()).collect::<Vec<_>>()
        };
        assert_eq!(draw(3), draw(3));
        assert_ne!(draw(3), draw(4));
    }

    #[test]
    fn below_is_uniform() {
        // 60 000 draws over 6 values: each count ~ Binomial(60000, 1/6), mean 10 000,
        // sd ≈ 91; ±5 sd = ±456.
        let mut stream = Stream::new(11);
        let mut counts = [0u32; 6];
        for _ in 0..60_000 {
            counts[stream.below(6) as usize] += 1;
        }
        for c in counts {
            assert!((9_544..=10_456).contains(&c), "{counts:?}");
        }
    }

    #[test]
    fn normal_has_the_requested_moments() {
        // 100 000 draws of N(0.3, 0.2²): the sample mean has sd 0.2/√1e5 ≈ 6.3e-4 (±5 sd
        // = ±3.2e-3); the sample variance of a normal has sd σ²·√(2/n) ≈ 1.8e-4 (±5 sd
        // ≈ ±9e-4 around 0.04); P(|z| < 1) = 0.6827 with sd 1.5e-3.
        let mut stream = Stream::new(5);
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|_| stream.normal(0.3, 0.2)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        let within = xs.iter().filter(|x| ((*x - 0.3) / 0.2).abs() < 1.0).count();
        assert!((mean - 0.3).abs() < 3.2e-3, "mean {mean}");
        assert!((var - 0.04).abs() < 9e-4, "variance {var}");
        assert!((within as f64 / n as f64 - 0.6827).abs() < 7.5e-3);
    }
}
