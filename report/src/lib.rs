//! From trials to answers: the statistics of the post-evaluation (`summary.csv`),
//! the paper's figures and the experiment's report (`report.md`).
//!
//! Everything written is a function of the experiment, the runs and the trial
//! table: re-running gives the same bytes.

mod analysis;
mod error;
mod evolved;
mod markdown;
mod paper;
mod plots;
mod summary_table;

pub mod figures;
pub mod pipeline;

use std::path::{Path, PathBuf};

pub use analysis::{Comparison, TeamSizeAnalysis, analyse};
pub use error::ReportError;
pub use evolved::{EvolvedFitness, evolved_fitness};
pub use markdown::{BUDGET_FIGURE, FITNESS_FIGURE, Report, SIGNIFICANCE_FIGURE, TRAJECTORY_FIGURE};
pub use paper::{PAPER_BREAK_EVEN, PAPER_FINAL_FITNESS, paper_break_even, paper_final_fitness};
pub use plots::{
    TRAJECTORY_TEAM_SIZE, draw_budgets, draw_fitness, draw_significance, draw_trajectories,
};
pub use summary_table::{SUMMARY_HEADER, summary_csv, write_summary};

use evolution::experiment::Experiment;
use evolution::output_dir::OutputDir;
use postevaluation::{RunArchive, TrialRecord};

/// A figure's path stem (no extension) in `out`, from its name relative to the report
/// (e.g. [`FITNESS_FIGURE`]).
fn figure(out: &OutputDir, name: &str) -> PathBuf {
    out.root().join(name)
}

/// Removes the temporary files (`.<name>.<random>.tmp`) that a kill in the middle of
/// an atomic write left of the summary, the report and every figure's SVG and PNG in
/// `out`, and of nothing else.
///
/// # Errors
/// [`ReportError::Write`] if a directory cannot be read or a file removed.
fn remove_temporaries(out: &OutputDir) -> Result<(), ReportError> {
    let figures = [
        FITNESS_FIGURE,
        BUDGET_FIGURE,
        SIGNIFICANCE_FIGURE,
        TRAJECTORY_FIGURE,
    ]
    .into_iter()
    .flat_map(|name| {
        let stem = figure(out, name);
        ["svg", "png"].map(|extension| stem.with_extension(extension))
    });
    let summary_checksum = msgs::checksum_file::checksum_path(&out.summary());
    for path in [out.summary(), summary_checksum, out.report()]
        .into_iter()
        .chain(figures)
    {
        msgs::atomic_file::remove_temporaries(&path)
            .map_err(|source| ReportError::Write { path, source })?;
    }
    Ok(())
}

/// Writes the statistics, figures and report of `experiment` from its runs in
/// `archive` and its trial table `records` (the post-evaluation's, in any order);
/// returns where they are. Without post-evaluation, the report covers evolution only.
/// Each file is replaced atomically: a kill or a full disk leaves it old or new.
/// The temporary files such a kill left of them are removed first (the caller
/// holds the post-evaluation's lock).
pub fn write_report(
    experiment: &Experiment,
    archive: &dyn RunArchive,
    records: &[TrialRecord],
) -> Result<OutputDir, ReportError> {
    let paths = OutputDir::of(experiment);
    remove_temporaries(&paths)?;
    create_dir(&paths.figures())?;
    let evolved = evolved_fitness(experiment, archive)?;
    draw_fitness(&figure(&paths, FITNESS_FIGURE), &evolved)?;
    let analyses = analyse(experiment, records)?;
    let mut traced = Vec::new();
    if !analyses.is_empty() {
        if let Some(dir) = paths.summary().parent() {
            create_dir(dir)?;
        }
        write_summary(&paths.summary(), &analyses)?;
        draw_budgets(&figure(&paths, BUDGET_FIGURE), &analyses)?;
        draw_significance(&figure(&paths, SIGNIFICANCE_FIGURE), &analyses)?;
        traced = draw_trajectories(&figure(&paths, TRAJECTORY_FIGURE), experiment, archive)?;
    }
    let report = Report {
        experiment,
        evolved: &evolved,
        analyses: &analyses,
        traced: &traced,
    };
    msgs::atomic_file::write_atomically(&paths.report(), report.to_markdown().as_bytes()).map_err(
        |source| ReportError::Write {
            path: paths.report(),
            source,
        },
    )?;
    Ok(paths)
}

fn create_dir(dir: &Path) -> Result<(), ReportError> {
    std::fs::create_dir_all(dir).map_err(|source| ReportError::Write {
        path: dir.to_owned(),
        source,
    })
}

#[cfg(test)]
mod tests;
