//! Statistics of the post-evaluation (MODEL.md §9): the Mann-Whitney U test with
//! scipy's conventions, Holm–Bonferroni adjustment, medians and interquartile
//! ranges with numpy's conventions, and the break-even budget.

mod break_even;
mod error;
mod holm;
mod mann_whitney;
mod normal;
mod summary;
mod u_distribution;

pub use break_even::break_even;
pub use error::StatisticsError;
pub use holm::holm_bonferroni;
pub use mann_whitney::{EXACT_MAX_SAMPLE, MannWhitney, MannWhitneyMethod, mann_whitney_u};
pub use normal::normal_sf;
pub use summary::{Summary, median, quantile};

/// Significance level of the two-sided tests (MODEL.md §9).
pub const SIGNIFICANCE_LEVEL: f64 = 0.05;
