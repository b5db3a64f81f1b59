//! Why the statistics, figures or report could not be made.

use std::path::PathBuf;

use thiserror::Error;

use crate::figures::FigureError;
use evolution::statistics::StatisticsError;
use postevaluation::{ArchiveError, PostEvaluationError, Strategy};

/// Why the statistics, figures or report could not be made.
#[derive(Debug, Error)]
pub enum ReportError {
    /// Post-evaluating, or reading the trial table, failed.
    #[error(transparent)]
    PostEvaluation(#[from] PostEvaluationError),
    /// An evolutionary run the report needs is missing or unreadable.
    #[error(transparent)]
    Archive(#[from] ArchiveError),
    /// The trial table lacks trials of a cell, or has too many.
    #[error(
        "the trial table has {found} {strategy} trials for S = {team_size}, budget {budget}; the experiment wants {expected}"
    )]
    Samples {
        /// S.
        team_size: u32,
        /// The strategy.
        strategy: Strategy,
        /// Ẽ.
        budget: u32,
        /// Runs × trials.
        expected: usize,
        /// Rows found.
        found: usize,
    },
    /// A statistic could not be computed.
    #[error("statistics of S = {team_size}")]
    Statistics {
        /// S.
        team_size: u32,
        /// Why.
        #[source]
        source: StatisticsError,
    },
    /// A figure could not be drawn.
    #[error(transparent)]
    Figure(#[from] FigureError),
    /// A file could not be written.
    #[error("cannot write {}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
}
