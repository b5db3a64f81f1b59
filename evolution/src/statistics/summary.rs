//! Median, quantiles and the interquartile summary, with numpy's conventions.

use super::StatisticsError;

/// Median and interquartile range of one sample (MODEL.md §9: "report median and
/// interquartile range").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// The median, as `numpy.median`.
    pub median: f64,
    /// The first quartile, as `numpy.quantile(x, 0.25)`.
    pub q1: f64,
    /// The third quartile, as `numpy.quantile(x, 0.75)`.
    pub q3: f64,
}

impl Summary {
    /// Summarises a sample; fails on an empty sample or NaN.
    pub fn of(sample: &[f64]) -> Result<Self, StatisticsError> {
        let sorted = sorted(sample)?;
        Ok(Self {
            median: median_of_sorted(&sorted),
            q1: quantile_of_sorted(&sorted, 0.25),
            q3: quantile_of_sorted(&sorted, 0.75),
        })
    }

    /// The interquartile range q3 − q1.
    pub fn iqr(&self) -> f64 {
        self.q3 - self.q1
    }
}

/// The median as `numpy.median`: the middle value, or the mean of the two
/// middle values of an even-sized sample.
pub fn median(sample: &[f64]) -> Result<f64, StatisticsError> {
    Ok(median_of_sorted(&sorted(sample)?))
}

/// The quantile at level `q` as `numpy.quantile(x, q)` with its default
/// method `linear` (Hyndman & Fan's type 7): the virtual index (n − 1)·q is
/// interpolated between its two neighbours in the sorted sample.
pub fn quantile(sample: &[f64], q: f64) -> Result<f64, StatisticsError> {
    if !(0.0..=1.0).contains(&q) {
        return Err(StatisticsError::QuantileLevel(q));
    }
    Ok(quantile_of_sorted(&sorted(sample)?, q))
}

fn sorted(sample: &[f64]) -> Result<Vec<f64>, StatisticsError> {
    if sample.is_empty() {
        return Err(StatisticsError::EmptySample);
    }
    if sample.iter().any(|v| v.is_nan()) {
        return Err(StatisticsError::NotANumber);
    }
    let mut sorted = sample.to_vec();
    sorted.sort_by(f64::total_cmp);
    Ok(sorted)
}

fn median_of_sorted(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    if n % 2 == 1 {
        sorted[n / 2]
    } else {
        (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0
    }
}

fn quantile_of_sorted(sorted: &[f64], q: f64) -> f64 {
    let virtual_index = (sorted.len() - 1) as f64 * q;
    let below = virtual_index.floor();
    let gamma = virtual_index - below;
    let below = below as usize;
    let above = (below + 1).min(sorted.len() - 1);
    lerp(sorted[below], sorted[above], gamma)
}

/// numpy's `_lerp`: interpolates from whichever end is nearer, so that the
/// result is exactly `b` at t = 1 and monotone in t.
fn lerp(a: f64, b: f64, t: f64) -> f64 {
    let diff = b - a;
    if t >= 0.5 {
        b - diff * (1.0 - t)
    } else {
        a + diff * t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Reference values from numpy 2.x:
    /// ```python
    /// import numpy as np
    /// x = [7.0, 1.0, 3.0, 3.0, 10.0, 2.0]
    /// [repr(v) for v in (np.median(x), np.quantile(x, .25), np.quantile(x, .75),
    ///  np.quantile(x, .1), np.quantile(x, .9))]
    /// # ['3.0', '2.25', '6.0', '1.5', '8.5']
    /// y = [0.1, 0.7, 0.2, 0.45, 0.3]
    /// [repr(v) for v in (np.median(y), np.quantile(y, .25), np.quantile(y, .75), np.quantile(y, .33))]
    /// # ['0.3', '0.2', '0.45', '0.232']
    /// ```
    #[test]
    fn matches_numpy() {
        let x = [7.0, 1.0, 3.0, 3.0, 10.0, 2.0];
        assert_eq!(median(&x), Ok(3.0));
        // Sorted 1 2 3 3 7 10; (n−1)·0.25 = 1.25 → 2 + 0.25·(3 − 2) = 2.25.
        assert_eq!(quantile(&x, 0.25), Ok(2.25));
        // (n−1)·0.75 = 3.75 → 3 + 0.75·(7 − 3) = 6.
        assert_eq!(quantile(&x, 0.75), Ok(6.0));
        assert_eq!(quantile(&x, 0.1), Ok(1.5));
        assert_eq!(quantile(&x, 0.9), Ok(8.5));
        let y = [0.1, 0.7, 0.2, 0.45, 0.3];
        let summary = Summary::of(&y).unwrap();
        // Sorted 0.1 0.2 0.3 0.45 0.7: indices 2, 1 and 3 fall on samples.
        assert_eq!(
            summary,
            Summary {
                median: 0.3,
                q1: 0.2,
                q3: 0.45
            }
        );
        // (n−1)·0.33 = 1.32 → 0.2 + 0.32·(0.3 − 0.2) = 0.232 (numpy's repr).
        assert_eq!(quantile(&y, 0.33), Ok(0.232));
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(median(&[]), Err(StatisticsError::EmptySample));
        assert_eq!(median(&[1.0, f64::NAN]), Err(StatisticsError::NotANumber));
        assert_eq!(
            quantile(&[1.0], 1.5),
            Err(StatisticsError::QuantileLevel(1.5))
        );
    }

    proptest! {
        #[test]
        fn quantiles_are_ordered_and_bounded(
            sample in prop::collection::vec(-1e6f64..1e6, 1..60),
            a in 0.0f64..=1.0,
            b in 0.0f64..=1.0,
        ) {
            let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
            let qlo = quantile(&sample, lo).unwrap();
            let qhi = quantile(&sample, hi).unwrap();
            prop_assert!(qlo <= qhi);
            let min = sample.iter().copied().fold(f64::INFINITY, f64::min);
            let max = sample.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            prop_assert_eq!(quantile(&sample, 0.0).unwrap(), min);
            prop_assert_eq!(quantile(&sample, 1.0).unwrap(), max);
            prop_assert!(min <= qlo && qhi <= max);
        }

        #[test]
        fn median_is_quantile_one_half_up_to_rounding(
            sample in prop::collection::vec(-1e3f64..1e3, 1..60),
        ) {
            let m = median(&sample).unwrap();
            let q = quantile(&sample, 0.5).unwrap();
            prop_assert!((m - q).abs() <= 1e-12 * (1.0 + m.abs()));
        }
    }
}
