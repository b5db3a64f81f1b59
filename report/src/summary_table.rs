//! The summary table `summary.csv`: one row per team size and budget.

use std::fmt::Write as _;
use std::path::Path;

use super::ReportError;
use super::analysis::TeamSizeAnalysis;

/// The header of `summary.csv`.
pub const SUMMARY_HEADER: &str = "S,budget,generalist_median,generalist_q1,generalist_q3,specialist_median,specialist_q1,specialist_q3,u,p,p_holm";

/// The summary table as CSV text: [`SUMMARY_HEADER`], then one row per team size
/// and budget in the analysis' order; numbers in Rust's shortest round-trip form.
pub fn summary_csv(analyses: &[TeamSizeAnalysis]) -> String {
    let mut text = format!("{SUMMARY_HEADER}\n");
    for analysis in analyses {
        for c in &analysis.comparisons {
            let (g, s) = (c.generalist, c.specialist);
            writeln!(
                text,
                "{},{},{},{},{},{},{},{},{},{},{}",
                analysis.team_size,
                c.budget,
                g.median,
                g.q1,
                g.q3,
                s.median,
                s.q1,
                s.q3,
                c.u,
                c.p,
                c.p_holm
            )
            .expect("writing to a String cannot fail");
        }
    }
    text
}

/// Writes [`summary_csv`] to `path`, atomically (a kill or a full disk leaves the old
/// table whole), with its checksum beside it (`<path>.sha256`).
pub fn write_summary(path: &Path, analyses: &[TeamSizeAnalysis]) -> Result<(), ReportError> {
    msgs::checksum_file::write(path, summary_csv(analyses).as_bytes()).map_err(|source| {
        ReportError::Write {
            path: path.to_owned(),
            source,
        }
    })
}
