//! The statistics of the post-evaluation: per team size and budget, both
//! strategies' C_target summarised and compared (MODEL.md §9).

use std::collections::BTreeMap;

use super::ReportError;
use evolution::experiment::Experiment;
use evolution::statistics::{Summary, break_even, holm_bonferroni, mann_whitney_u};
use postevaluation::{Strategy, TrialRecord};

/// Generalists against specialists at one team size and budget.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comparison {
    /// The budget Ẽ.
    pub budget: u32,
    /// The generalists' C_target over runs × trials.
    pub generalist: Summary,
    /// The specialists' C_target over runs × trials.
    pub specialist: Summary,
    /// Mann-Whitney U of the generalists' sample (scipy's `statistic` of
    /// `mannwhitneyu(generalist, specialist)`).
    pub u: f64,
    /// The two-sided p-value.
    pub p: f64,
    /// p adjusted by Holm–Bonferroni over the budgets of this team size.
    pub p_holm: f64,
}

/// Everything the post-evaluation says about one team size.
#[derive(Debug, Clone, PartialEq)]
pub struct TeamSizeAnalysis {
    /// S.
    pub team_size: u32,
    /// One comparison per budget, budgets ascending.
    pub comparisons: Vec<Comparison>,
    /// The break-even budget (MODEL.md §9), if the specialists lead at the largest budget.
    pub break_even: Option<u32>,
}

impl TeamSizeAnalysis {
    /// Whether the break-even is only a tie: at the break-even budget and every
    /// larger one the two medians are equal (e.g. both 0), so no budget shows the
    /// specialists ahead. `false` when there is no break-even.
    pub fn break_even_is_a_tie(&self) -> bool {
        self.break_even.is_some_and(|from| {
            self.comparisons
                .iter()
                .filter(|c| c.budget >= from)
                .all(|c| c.specialist.median == c.generalist.median)
        })
    }

    /// The budgets, ascending.
    pub fn budgets(&self) -> Vec<u32> {
        self.comparisons.iter().map(|c| c.budget).collect()
    }
}

/// Analyses the trial table of `experiment`'s post-evaluation: for each team size
/// (in the experiment's order) and budget, each strategy's sample of runs × trials
/// C_target values, their median and quartiles, the Mann-Whitney test, Holm over
/// the budgets, and the break-even budget. Every cell must have exactly runs ×
/// trials rows; an experiment without post-evaluation gives no analysis.
pub fn analyse(
    experiment: &Experiment,
    records: &[TrialRecord],
) -> Result<Vec<TeamSizeAnalysis>, ReportError> {
    let Some(post) = experiment.post_evaluation() else {
        return Ok(Vec::new());
    };
    let expected = experiment.runs() as usize * post.trials() as usize;
    let mut samples: BTreeMap<(u32, Strategy, u32), Vec<f64>> = BTreeMap::new();
    for record in records {
        samples
            .entry((
                record.trial.team_size,
                record.trial.strategy,
                record.trial.budget,
            ))
            .or_default()
            .push(f64::from(record.c_target));
    }
    let sample = |team_size, strategy, budget| {
        let values = samples
            .get(&(team_size, strategy, budget))
            .map_or(&[][..], Vec::as_slice);
        if values.len() == expected {
            Ok(values)
        } else {
            Err(ReportError::Samples {
                team_size,
                strategy,
                budget,
                expected,
                found: values.len(),
            })
        }
    };
    post.team_sizes()
        .iter()
        .map(|&team_size| {
            let statistics = |source| ReportError::Statistics { team_size, source };
            let mut comparisons = Vec::with_capacity(post.budgets().len());
            for &budget in post.budgets() {
                let generalist = sample(team_size, Strategy::Generalist, budget)?;
                let specialist = sample(team_size, Strategy::Specialist, budget)?;
                let test = mann_whitney_u(generalist, specialist).map_err(statistics)?;
                comparisons.push(Comparison {
                    budget,
                    generalist: Summary::of(generalist).map_err(statistics)?,
                    specialist: Summary::of(specialist).map_err(statistics)?,
                    u: test.u1,
                    p: test.p_value,
                    p_holm: f64::NAN,
                });
            }
            let p: Vec<f64> = comparisons.iter().map(|c| c.p).collect();
            for (comparison, adjusted) in comparisons.iter_mut().zip(holm_bonferroni(&p)) {
                comparison.p_holm = adjusted;
            }
            let medians = |pick: fn(&Comparison) -> f64| -> Vec<f64> {
                comparisons.iter().map(pick).collect()
            };
            let break_even = break_even(
                post.budgets(),
                &medians(|c| c.generalist.median),
                &medians(|c| c.specialist.median),
            )
            .map_err(statistics)?;
            Ok(TeamSizeAnalysis {
                team_size,
                comparisons,
                break_even,
            })
        })
        .collect()
}
