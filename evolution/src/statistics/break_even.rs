//! The break-even evaluation budget of a team size (MODEL.md §9).

use super::StatisticsError;

/// The break-even budget: the smallest budget from which on the specialists'
/// median C_target is greater than or equal to the generalists' at that and
/// every larger budget. `None` when the specialists are behind at the largest
/// budget. Budgets must be strictly increasing; the medians are parallel to
/// them.
pub fn break_even(
    budgets: &[u32],
    generalist_median: &[f64],
    specialist_median: &[f64],
) -> Result<Option<u32>, StatisticsError> {
    for (what, slice) in [
        ("generalist medians", generalist_median),
        ("specialist medians", specialist_median),
    ] {
        if slice.len() != budgets.len() {
            return Err(StatisticsError::LengthMismatch {
                what,
                expected: budgets.len(),
                actual: slice.len(),
            });
        }
    }
    if budgets.windows(2).any(|pair| pair[0] >= pair[1]) {
        return Err(StatisticsError::BudgetsNotIncreasing);
    }
    if generalist_median
        .iter()
        .chain(specialist_median)
        .any(|m| m.is_nan())
    {
        return Err(StatisticsError::NotANumber);
    }
    let specialists_ahead_from = budgets
        .iter()
        .zip(generalist_median.iter().zip(specialist_median))
        .rev()
        .take_while(|(_, (generalist, specialist))| specialist >= generalist)
        .last()
        .map(|(&budget, _)| budget);
    Ok(specialists_ahead_from)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn first_budget_of_the_final_run_of_specialist_wins() {
        let budgets = [10, 20, 30, 40, 50];
        // Specialists tie at 20 but fall behind at 30, then lead from 40 on.
        let generalist = [5.0, 6.0, 7.0, 7.0, 7.0];
        let specialist = [1.0, 6.0, 6.5, 7.0, 9.0];
        assert_eq!(break_even(&budgets, &generalist, &specialist), Ok(Some(40)));
    }

    #[test]
    fn never_or_from_the_start() {
        let budgets = [10, 20];
        assert_eq!(break_even(&budgets, &[1.0, 2.0], &[3.0, 1.0]), Ok(None));
        assert_eq!(break_even(&budgets, &[1.0, 2.0], &[1.0, 2.0]), Ok(Some(10)));
        assert_eq!(break_even(&[], &[], &[]), Ok(None));
    }

    #[test]
    fn rejects_inconsistent_input() {
        assert!(matches!(
            break_even(&[10, 20], &[1.0], &[1.0, 2.0]),
            Err(StatisticsError::LengthMismatch { actual: 1, .. })
        ));
        assert_eq!(
            break_even(&[20, 10], &[1.0, 1.0], &[1.0, 1.0]),
            Err(StatisticsError::BudgetsNotIncreasing)
        );
    }

    proptest! {
        #[test]
        fn specialists_lead_exactly_from_the_break_even_on(
            medians in prop::collection::vec((0u8..5, 0u8..5), 0..30),
        ) {
            let budgets: Vec<u32> = (1..=medians.len() as u32).map(|i| 10 * i).collect();
            let generalist: Vec<f64> = medians.iter().map(|m| f64::from(m.0)).collect();
            let specialist: Vec<f64> = medians.iter().map(|m| f64::from(m.1)).collect();
            let result = break_even(&budgets, &generalist, &specialist).unwrap();
            let first_index = result.map_or(budgets.len(), |b| (b / 10 - 1) as usize);
            for i in first_index..budgets.len() {
                prop_assert!(specialist[i] >= generalist[i]);
            }
            if first_index > 0 {
                prop_assert!(specialist[first_index - 1] < generalist[first_index - 1]);
            }
        }
    }
}
