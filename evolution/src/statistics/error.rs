//! Why a statistic could not be computed.

use thiserror::Error;

/// Why a statistic could not be computed from the data given.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StatisticsError {
    /// A sample had no observations.
    #[error("the sample is empty")]
    EmptySample,
    /// A sample held a NaN, which has no rank and no order.
    #[error("the sample contains NaN")]
    NotANumber,
    /// A quantile level outside [0, 1].
    #[error("quantile level {0} is not in [0, 1]")]
    QuantileLevel(f64),
    /// Parallel slices of different lengths.
    #[error("{what}: expected {expected} values, got {actual}")]
    LengthMismatch {
        /// Which slice had the wrong length.
        what: &'static str,
        /// The length of the reference slice.
        expected: usize,
        /// The length found.
        actual: usize,
    },
    /// Budgets that are not strictly increasing.
    #[error("budgets must be strictly increasing")]
    BudgetsNotIncreasing,
}
