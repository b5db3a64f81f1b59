//! The standard normal distribution's survival function.

/// P(Z > z) for a standard normal Z, computed as scipy's `norm.sf(z)`, i.e.
/// Cephes' `ndtr(-z)`: `0.5 + 0.5 erf(x)` near zero, `0.5 erfc(|x|)` in the
/// tails (x = −z/√2), so that small tail probabilities keep full relative
/// precision. `erf` and `erfc` are musl's (crate `libm`).
pub fn normal_sf(z: f64) -> f64 {
    let x = -z * std::f64::consts::FRAC_1_SQRT_2;
    if x.abs() < std::f64::consts::FRAC_1_SQRT_2 {
        0.5 + 0.5 * libm::erf(x)
    } else {
        let tail = 0.5 * libm::erfc(x.abs());
        if x > 0.0 { 1.0 - tail } else { tail }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference values from scipy 1.17.1:
    /// `[repr(scipy.stats.norm.sf(z)) for z in (-3, -0.5, 0, 0.3, 1.96, 5, 10, 30)]`
    #[test]
    fn matches_scipy_norm_sf() {
        let cases = [
            (-3.0, 0.9986501019683699),
            (-0.5, 0.6914624612740131),
            (0.0, 0.5),
            (0.3, 0.3820885778110474),
            (1.96, 0.024997895148220435),
            (5.0, 2.866515718791933e-07),
            (10.0, 7.61985302416047e-24),
            (30.0, 4.906713927147908e-198),
        ];
        for (z, expected) in cases {
            let got = normal_sf(z);
            assert!(
                ((got - expected) / expected).abs() < 1e-13,
                "sf({z}) = {got:e}, scipy {expected:e}"
            );
        }
    }

    #[test]
    fn infinities_give_the_limits() {
        assert_eq!(normal_sf(f64::NEG_INFINITY), 1.0);
        assert_eq!(normal_sf(f64::INFINITY), 0.0);
    }
}
