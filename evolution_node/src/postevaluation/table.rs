//! The trial table `trials.csv`: one row per trial, so anyone can redo the statistics.

use std::path::Path;

use super::error::PostEvaluationError;
use super::trials::TrialRecord;

/// Writes `records` to `path` as CSV with the header
/// `S,strategy,budget,run,trial,seed,c_target`, in the order given.
pub fn write_trials(path: &Path, records: &[TrialRecord]) -> Result<(), PostEvaluationError> {
    let table_error = |source| PostEvaluationError::Table {
        path: path.to_owned(),
        source,
    };
    let mut writer = csv::Writer::from_path(path).map_err(table_error)?;
    for record in records {
        writer.serialize(record).map_err(table_error)?;
    }
    writer.flush().map_err(|e| table_error(csv::Error::from(e)))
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
