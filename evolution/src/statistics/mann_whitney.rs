//! The two-sided Mann-Whitney U test, as `scipy.stats.mannwhitneyu`'s defaults.

use super::{StatisticsError, normal::normal_sf, u_distribution};

/// How the p-value was computed, as scipy's `method="auto"` chooses it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MannWhitneyMethod {
    /// The exact null distribution of U: some sample has at most
    /// [`EXACT_MAX_SAMPLE`] observations and there are no ties.
    Exact,
    /// The normal approximation with tie and continuity correction.
    Asymptotic,
}

/// The result of a two-sided Mann-Whitney U test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MannWhitney {
    /// The U statistic of the first sample: its rank sum minus n1(n1 + 1)/2
    /// (scipy's `statistic`). The second sample's is n1·n2 − u1.
    pub u1: f64,
    /// The two-sided p-value.
    pub p_value: f64,
    /// How `p_value` was computed.
    pub method: MannWhitneyMethod,
}

/// Largest sample size for which scipy's `method="auto"` still uses the exact
/// distribution (when the other sample is larger, and there are no ties).
pub const EXACT_MAX_SAMPLE: usize = 8;

/// Two-sided Mann-Whitney U test of `x` against `y`, exactly as
/// `scipy.stats.mannwhitneyu(x, y)` with its defaults (`use_continuity=True`,
/// `alternative="two-sided"`, `method="auto"`):
/// - ranks are averaged over ties; U1 = R1 − n1(n1 + 1)/2, U = max(U1, n1·n2 − U1);
/// - *exact* when min(n1, n2) ≤ 8 and no value is tied: p = 2·P(U' ≥ U);
/// - otherwise *asymptotic*: z = (U − n1·n2/2 − 1/2) / s with
///   s² = n1·n2/12 · (n + 1 − Σ(t³ − t) / (n(n − 1))), t the tie-group sizes,
///   p = 2·P(Z > z);
/// - p is clipped to [0, 1] (so identical samples give p = 1).
pub fn mann_whitney_u(x: &[f64], y: &[f64]) -> Result<MannWhitney, StatisticsError> {
    if x.is_empty() || y.is_empty() {
        return Err(StatisticsError::EmptySample);
    }
    if x.iter().chain(y).any(|v| v.is_nan()) {
        return Err(StatisticsError::NotANumber);
    }
    let (n1, n2) = (x.len(), y.len());
    let ranks = RankSum::of_first(x, y);
    let u1 = ranks.first_rank_sum - (n1 * (n1 + 1)) as f64 / 2.0;
    let u2 = (n1 * n2) as f64 - u1;
    let u = u1.max(u2);
    let has_ties = ranks.tie_term > 0.0;
    let (method, one_sided) = if n1.min(n2) <= EXACT_MAX_SAMPLE && !has_ties {
        // Without ties U is an integer; by symmetry P(U' ≥ U) = P(U' ≤ n1·n2 − U).
        let complement = n1 * n2 - u as usize;
        (
            MannWhitneyMethod::Exact,
            u_distribution::cdf(n1, n2, complement),
        )
    } else {
        (
            MannWhitneyMethod::Asymptotic,
            normal_sf(z_score(u, n1, n2, ranks.tie_term)),
        )
    };
    Ok(MannWhitney {
        u1,
        p_value: (2.0 * one_sided).clamp(0.0, 1.0),
        method,
    })
}

/// The standardised U with tie and continuity correction (scipy's
/// `_get_mwu_z`, same order of operations). All values tied gives s = 0 and
/// z = −∞, hence p = 1.
fn z_score(u: f64, n1: usize, n2: usize, tie_term: f64) -> f64 {
    let mu = (n1 * n2) as f64 / 2.0;
    let n = n1 + n2;
    let s = ((n1 * n2) as f64 / 12.0 * ((n + 1) as f64 - tie_term / (n * (n - 1)) as f64)).sqrt();
    (u - mu - 0.5) / s
}

/// Ranks of the pooled sample.
struct RankSum {
    /// Sum of the average ranks (from 1) of the first sample's values.
    first_rank_sum: f64,
    /// Σ(t³ − t) over the groups of t tied values.
    tie_term: f64,
}

impl RankSum {
    fn of_first(x: &[f64], y: &[f64]) -> Self {
        let mut pooled: Vec<(f64, bool)> = x
            .iter()
            .map(|&v| (v, true))
            .chain(y.iter().map(|&v| (v, false)))
            .collect();
        pooled.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut first_rank_sum = 0.0;
        let mut tie_term = 0.0;
        let mut start = 0;
        while start < pooled.len() {
            // -0.0 and 0.0 are one value to scipy's ranking, hence `==`.
            let end = start
                + pooled[start..]
                    .iter()
                    .take_while(|(v, _)| *v == pooled[start].0)
                    .count();
            let t = end - start;
            // Ranks start + 1 ..= end share their mean.
            let average_rank = (start + 1 + end) as f64 / 2.0;
            let from_first = pooled[start..end]
                .iter()
                .filter(|(_, first)| *first)
                .count();
            first_rank_sum += average_rank * from_first as f64;
            tie_term += (t * t * t - t) as f64;
            start = end;
        }
        Self {
            first_rank_sum,
            tie_term,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Integer counts in 0..m, like deliveries; built without an RNG so that
    /// the Python reference rebuilds the same samples.
    fn deliveries(n: usize, a: usize, b: usize, m: usize) -> Vec<f64> {
        (0..n)
            .map(|i| (((i * a + b) * (i % 7 + 1)) % m) as f64)
            .collect()
    }

    /// Produced with scipy 1.17.1 (`python3 script.py`):
    /// ```python
    /// from scipy.stats import mannwhitneyu
    /// def deliveries(n, a, b, m):
    ///     return [float(((i * a + b) * (i % 7 + 1)) % m) for i in range(n)]
    /// cases = {
    ///   "exact_5_6": ([1.1, 2.3, 0.7, 4.0, 3.3], [2.9, 5.1, 6.2, 4.4, 3.8, 7.0]),
    ///   "exact_3_12": ([0.5, 1.5, 12.5], [1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13]),
    ///   "exact_8_9": ([float(v) for v in range(1, 9)], [v + 0.5 for v in range(3, 12)]),
    ///   "exact_centre": ([1.0, 4.0], [2.0, 3.0]),
    ///   "ties_5_6": ([1, 2, 2, 3, 5], [2, 3, 3, 4, 6, 6]),
    ///   "deliveries_100": (deliveries(100, 37, 11, 23), deliveries(100, 53, 5, 31)),
    ///   "deliveries_far": (deliveries(100, 37, 11, 12),
    ///                      [v + 10 for v in deliveries(100, 53, 5, 21)]),
    ///   "identical": ([3, 1, 4, 1, 5], [3, 1, 4, 1, 5]),
    ///   "all_zero": ([0.0] * 100, [0.0] * 100),
    ///   "no_ties_9_9": ([float(v) for v in range(1, 10)], [v + 0.5 for v in range(3, 12)]),
    /// }
    /// for name, (x, y) in cases.items():
    ///     r = mannwhitneyu(x, y)
    ///     print(name, repr(float(r.statistic)), repr(float(r.pvalue)))
    /// ```
    fn assert_scipy(x: &[f64], y: &[f64], u1: f64, p: f64, method: MannWhitneyMethod) {
        let result = mann_whitney_u(x, y).unwrap();
        assert_eq!(result.u1, u1);
        assert_eq!(result.method, method);
        let relative = ((result.p_value - p) / p).abs();
        assert!(relative < 1e-12, "p = {:e}, scipy {p:e}", result.p_value);
    }

    #[test]
    fn exact_without_ties_matches_scipy() {
        use MannWhitneyMethod::Exact;
        let x = [1.1, 2.3, 0.7, 4.0, 3.3];
        let y = [2.9, 5.1, 6.2, 4.4, 3.8, 7.0];
        // By hand: x's ranks 2, 3, 1, 7, 5 sum to 18, U1 = 18 − 15 = 3; the 10
        // of C(11, 5) = 462 orders with U ≤ 3 give p = 2·10/462 = 0.0303….
        assert_scipy(&x, &y, 3.0, 0.030303030303030304, Exact);
        let y12 = [
            1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 11.0, 12.0, 13.0,
        ];
        assert_scipy(&[0.5, 1.5, 12.5], &y12, 12.0, 0.44835164835164837, Exact);
        let x8: Vec<f64> = (1..9).map(f64::from).collect();
        let y9: Vec<f64> = (3..12).map(|v| f64::from(v) + 0.5).collect();
        assert_scipy(&x8, &y9, 15.0, 0.046400658165364046, Exact);
        // U = n1·n2/2: twice the central tail exceeds 1 and is clipped.
        assert_scipy(&[1.0, 4.0], &[2.0, 3.0], 2.0, 1.0, Exact);
    }

    #[test]
    fn asymptotic_with_ties_matches_scipy() {
        use MannWhitneyMethod::Asymptotic;
        let x = [1.0, 2.0, 2.0, 3.0, 5.0];
        let y = [2.0, 3.0, 3.0, 4.0, 6.0, 6.0];
        assert_scipy(&x, &y, 7.0, 0.1620516143696369, Asymptotic);
        let x = deliveries(100, 37, 11, 23);
        let y = deliveries(100, 53, 5, 31);
        assert_scipy(&x, &y, 3754.5, 0.0023336085057075744, Asymptotic);
        let x = deliveries(100, 37, 11, 12);
        let y: Vec<f64> = deliveries(100, 53, 5, 21)
            .iter()
            .map(|v| v + 10.0)
            .collect();
        assert_scipy(&x, &y, 67.5, 1.3748632109738208e-33, Asymptotic);
    }

    #[test]
    fn asymptotic_without_ties_above_eight_matches_scipy() {
        let x9: Vec<f64> = (1..10).map(f64::from).collect();
        let y9: Vec<f64> = (3..12).map(|v| f64::from(v) + 0.5).collect();
        assert_scipy(
            &x9,
            &y9,
            21.0,
            0.0933976745287926,
            MannWhitneyMethod::Asymptotic,
        );
    }

    #[test]
    fn identical_and_all_zero_samples_give_p_one() {
        let x = [3.0, 1.0, 4.0, 1.0, 5.0];
        assert_scipy(&x, &x, 12.5, 1.0, MannWhitneyMethod::Asymptotic);
        let zeros = [0.0; 100];
        assert_scipy(&zeros, &zeros, 5000.0, 1.0, MannWhitneyMethod::Asymptotic);
    }

    #[test]
    fn rejects_empty_and_nan() {
        assert_eq!(
            mann_whitney_u(&[], &[1.0]),
            Err(StatisticsError::EmptySample)
        );
        assert_eq!(
            mann_whitney_u(&[1.0], &[f64::NAN]),
            Err(StatisticsError::NotANumber)
        );
    }

    proptest! {
        #[test]
        fn swapping_samples_keeps_p_and_mirrors_u(
            x in prop::collection::vec(0u8..12, 1..30),
            y in prop::collection::vec(0u8..12, 1..30),
        ) {
            let x: Vec<f64> = x.into_iter().map(f64::from).collect();
            let y: Vec<f64> = y.into_iter().map(f64::from).collect();
            let xy = mann_whitney_u(&x, &y).unwrap();
            let yx = mann_whitney_u(&y, &x).unwrap();
            prop_assert_eq!(xy.u1 + yx.u1, (x.len() * y.len()) as f64);
            prop_assert_eq!(xy.p_value, yx.p_value);
            prop_assert!((0.0..=1.0).contains(&xy.p_value));
        }

        #[test]
        fn shifting_one_sample_far_away_gives_the_extreme_u(
            x in prop::collection::vec(0.0f64..1.0, 1..20),
            y in prop::collection::vec(0.0f64..1.0, 1..20),
        ) {
            let shifted: Vec<f64> = y.iter().map(|v| v + 2.0).collect();
            prop_assert_eq!(mann_whitney_u(&x, &shifted).unwrap().u1, 0.0);
        }
    }
}
