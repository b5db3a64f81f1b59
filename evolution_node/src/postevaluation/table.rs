//! The trial table `trials.csv`: one row per trial, so anyone can redo the statistics.

use std::path::Path;

use msgs::atomic_file::write_atomically;

use super::error::PostEvaluationError;
use super::trials::TrialRecord;

/// Writes `records` to `path` as CSV with the header
/// `S,strategy,budget,run,trial,seed,c_target`, in the order given, replacing the
/// file atomically (a killed process leaves the old table or the new, never half).
pub fn write_trials(path: &Path, records: &[TrialRecord]) -> Result<(), PostEvaluationError> {
    let table_error = |source| PostEvaluationError::Table {
        path: path.to_owned(),
        source,
    };
    let mut writer = csv::Writer::from_writer(Vec::new());
    for record in records {
        writer.serialize(record).map_err(table_error)?;
    }
    let bytes = writer
        .into_inner()
        .map_err(|e| table_error(csv::Error::from(e.into_error())))?;
    write_atomically(path, &bytes).map_err(|e| table_error(csv::Error::from(e)))
}

/// Reads a table written by [`write_trials`], rows in file order.
pub fn read_trials(path: &Path) -> Result<Vec<TrialRecord>, PostEvaluationError> {
    let table_error = |source| PostEvaluationError::Table {
        path: path.to_owned(),
        source,
    };
    let mut reader = csv::Reader::from_path(path).map_err(table_error)?;
    reader
        .deserialize()
        .collect::<Result<Vec<TrialRecord>, _>>()
        .map_err(table_error)
}
