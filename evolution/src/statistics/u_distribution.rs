//! The exact null distribution of the Mann-Whitney U statistic without ties.

/// P(U ≤ k) under the null hypothesis for samples of sizes `n1` and `n2`
/// without ties, as scipy's `_MWU.cdf`: the frequencies of U = 0..=k come from
/// Löffler's recurrence (1983), f(u) = Σ_{i<u} f(i)·σ(u − i) / u, in exact
/// integers while they fit (in floating point otherwise), and the
/// probabilities f(u) / C(n1 + n2, n1) are summed in order. Time O(k²), as
/// scipy's: fine for the small samples the exact test is chosen for.
pub(super) fn cdf(n1: usize, n2: usize, k: usize) -> f64 {
    let (small, large) = (n1.min(n2), n1.max(n2));
    let total = binomial(small + large, small);
    let sigma = sigma_array(small, large, k);
    let frequencies: Vec<f64> = match integer_frequencies(&sigma, k) {
        Some(exact) => exact.into_iter().map(|f| f as f64).collect(),
        None => float_frequencies(&sigma, k),
    };
    frequencies.iter().fold(0.0, |sum, f| sum + f / total)
}

/// σ(a) for a = 0..=max: the sum of the divisors d of a with 1 ≤ d ≤ n1,
/// minus the sum of those with n2 < d ≤ n1 + n2 (n1 ≤ n2). σ(0) is unused.
fn sigma_array(n1: usize, n2: usize, max: usize) -> Vec<i128> {
    let mut sigma = vec![0_i128; max + 1];
    for d in 1..=n1 {
        for multiple in (d..=max).step_by(d) {
            sigma[multiple] += d as i128;
        }
    }
    for d in n2 + 1..=n1 + n2 {
        for multiple in (d..=max).step_by(d) {
            sigma[multiple] -= d as i128;
        }
    }
    sigma
}

fn integer_frequencies(sigma: &[i128], max: usize) -> Option<Vec<i128>> {
    let mut f = Vec::with_capacity(max + 1);
    f.push(1_i128);
    for u in 1..=max {
        let mut dot = 0_i128;
        for (i, &fi) in f.iter().enumerate() {
            dot = dot.checked_add(fi.checked_mul(sigma[u - i])?)?;
        }
        f.push(dot / u as i128);
    }
    Some(f)
}

fn float_frequencies(sigma: &[i128], max: usize) -> Vec<f64> {
    let mut f = Vec::with_capacity(max + 1);
    f.push(1.0);
    for u in 1..=max {
        let dot: f64 = f
            .iter()
            .enumerate()
            .map(|(i, fi)| fi * sigma[u - i] as f64)
            .sum();
        f.push(dot / u as f64);
    }
    f
}

/// C(n, k) as a float, exact while it fits in 128 bits.
fn binomial(n: usize, k: usize) -> f64 {
    let mut exact = Some(1_u128);
    let mut float = 1.0_f64;
    for i in 0..k {
        // C(n, i + 1) = C(n, i)·(n − i)/(i + 1) is an integer at every step.
        exact = exact
            .and_then(|c| c.checked_mul((n - i) as u128))
            .map(|c| c / (i as u128 + 1));
        float = float * (n - i) as f64 / (i + 1) as f64;
    }
    exact.map_or(float, |c| c as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_by_two_by_enumeration() {
        // The C(4, 2) = 6 placements of x among 4 ranks give U = 0, 1, 2, 2, 3, 4.
        let expected = [1.0 / 6.0, 2.0 / 6.0, 4.0 / 6.0, 5.0 / 6.0, 1.0];
        for (k, &p) in expected.iter().enumerate() {
            assert!((cdf(2, 2, k) - p).abs() < 1e-15, "k = {k}");
        }
    }

    #[test]
    fn matches_enumeration_of_every_placement() {
        // Each subset of the n1 + n2 ranks taken by x (a bit mask) is one
        // equally likely order; U = Σ over x's ranks r of (number of y below r).
        for n1 in 1..=6_usize {
            for n2 in 1..=6_usize {
                let n = n1 + n2;
                let mut counts = vec![0_u32; n1 * n2 + 1];
                for mask in 0_u32..(1 << n) {
                    if mask.count_ones() as usize != n1 {
                        continue;
                    }
                    let mut ys_below = 0;
                    let mut u = 0;
                    for rank in 0..n {
                        if mask & (1 << rank) != 0 {
                            u += ys_below;
                        } else {
                            ys_below += 1;
                        }
                    }
                    counts[u] += 1;
                }
                let total: u32 = counts.iter().sum();
                let mut below = 0;
                for (k, count) in counts.iter().enumerate() {
                    below += count;
                    let expected = f64::from(below) / f64::from(total);
                    assert!(
                        (cdf(n1, n2, k) - expected).abs() < 1e-14,
                        "n1 {n1}, n2 {n2}, k {k}"
                    );
                }
            }
        }
    }

    #[test]
    fn frequencies_sum_to_the_binomial() {
        // All of U = 0..=n1·n2 accounts for every one of C(n1 + n2, n1) orders.
        for (n1, n2) in [(1, 1), (3, 5), (7, 8), (4, 20)] {
            let max = n1 * n2;
            let f = integer_frequencies(&sigma_array(n1.min(n2), n1.max(n2), max), max).unwrap();
            assert_eq!(f.iter().sum::<i128>() as f64, binomial(n1 + n2, n1));
            // The distribution is symmetric about n1·n2 / 2.
            assert!(f.iter().eq(f.iter().rev()));
        }
    }

    #[test]
    fn float_path_agrees_with_integers() {
        let sigma = sigma_array(6, 9, 27);
        let exact = integer_frequencies(&sigma, 27).unwrap();
        let float = float_frequencies(&sigma, 27);
        for (e, f) in exact.iter().zip(&float) {
            assert!((*e as f64 - f).abs() <= 1e-9 * (*e as f64));
        }
    }
}
