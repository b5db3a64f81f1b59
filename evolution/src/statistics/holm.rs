//! Holm–Bonferroni adjustment of a family of p-values.

/// Holm's step-down adjusted p-values, in the order given, as statsmodels'
/// `multipletests(p, method="holm")[1]`: sort ascending, multiply the k-th
/// smallest (k from 0) by m − k, take the running maximum, clip to 1.
/// An adjusted p-value below α rejects its hypothesis at family-wise level α.
pub fn holm_bonferroni(p_values: &[f64]) -> Vec<f64> {
    let m = p_values.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p_values[a].total_cmp(&p_values[b]));
    let mut adjusted = vec![0.0; m];
    let mut running_max = 0.0_f64;
    for (rank, &index) in order.iter().enumerate() {
        running_max = running_max.max(p_values[index] * (m - rank) as f64);
        adjusted[index] = running_max.min(1.0);
    }
    adjusted
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Reference from statsmodels 0.15.0:
    /// ```python
    /// from statsmodels.stats.multitest import multipletests
    /// p = [0.01, 0.04, 0.03, 0.005, 0.5, 0.04, 0.2]
    /// [repr(v) for v in multipletests(p, method="holm")[1]]
    /// # ['0.06', '0.16', '0.15', '0.035', '0.5', '0.16', '0.4']
    /// ```
    #[test]
    fn matches_statsmodels() {
        let p = [0.01, 0.04, 0.03, 0.005, 0.5, 0.04, 0.2];
        // Sorted 0.005 0.01 0.03 0.04 0.04 0.2 0.5 times 7..1, running max.
        let expected = vec![0.06, 0.16, 0.15, 0.035, 0.5, 0.16, 0.4];
        assert_eq!(holm_bonferroni(&p), expected);
    }

    #[test]
    fn hand_worked_family_of_three() {
        // Sorted 0.01, 0.02, 0.04 → ×3, ×2, ×1 = 0.03, 0.04, 0.04; running max
        // keeps 0.03, 0.04, 0.04.
        assert_eq!(holm_bonferroni(&[0.04, 0.01, 0.02]), vec![0.04, 0.03, 0.04]);
        assert!(holm_bonferroni(&[]).is_empty());
    }

    proptest! {
        #[test]
        fn adjusted_values_dominate_raw_and_keep_order(
            p in prop::collection::vec(0.0f64..=1.0, 1..40),
        ) {
            let adjusted = holm_bonferroni(&p);
            for i in 0..p.len() {
                prop_assert!(adjusted[i] >= p[i] && adjusted[i] <= 1.0);
                prop_assert!(adjusted[i] <= (p[i] * p.len() as f64).min(1.0));
                for j in 0..p.len() {
                    if p[i] <= p[j] {
                        prop_assert!(adjusted[i] <= adjusted[j]);
                    }
                }
            }
        }
    }
}
