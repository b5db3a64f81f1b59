//! The trial table `trials.csv`: one row per trial ([`TrialRecord`]), so anyone can
//! redo the statistics; its writer and its reader.

use std::path::Path;

use msgs::checksum_file;
use serde::ser::SerializeStruct;
use serde::{Deserialize, Serialize, Serializer};

use super::error::PostEvaluationError;
use super::plan::Trial;

/// One row of the trial table: a trial and what the team delivered.
///
/// In `trials.csv` the trial's fields come first, flat, then `c_target`:
/// `S,strategy,budget,run,trial,seed,c_target`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub struct TrialRecord {
    /// The trial.
    #[serde(flatten)]
    pub trial: Trial,
    /// C_target: objects delivered to the target in the trial.
    pub c_target: u32,
}

impl TrialRecord {
    /// The record of `trial` with its outcome.
    pub fn new(trial: &Trial, c_target: u32) -> Self {
        Self {
            trial: *trial,
            c_target,
        }
    }
}

/// Written flat, as [`Trial`]'s fields then `c_target` (the CSV writer has no
/// `#[serde(flatten)]`: it writes no maps).
impl Serialize for TrialRecord {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let Trial {
            team_size,
            strategy,
            budget,
            run,
            trial,
            seed,
        } = self.trial;
        let mut row = serializer.serialize_struct("TrialRecord", 7)?;
        row.serialize_field("S", &team_size)?;
        row.serialize_field("strategy", &strategy)?;
        row.serialize_field("budget", &budget)?;
        row.serialize_field("run", &run)?;
        row.serialize_field("trial", &trial)?;
        row.serialize_field("seed", &seed)?;
        row.serialize_field("c_target", &self.c_target)?;
        row.end()
    }
}

/// Writes `records` to `path` as CSV with the header
/// `S,strategy,budget,run,trial,seed,c_target`, in the order given, replacing the
/// file atomically (a killed process leaves the old table or the new, never half),
/// and its checksum beside it (`<path>.sha256`, [`checksum_file`]).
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
    checksum_file::write(path, &bytes).map_err(|e| table_error(csv::Error::from(e)))
}

/// Reads a table written by [`write_trials`], rows in file order, after checking
/// it against its checksum (a table without one, written before checksums were, is
/// read as it is).
pub fn read_trials(path: &Path) -> Result<Vec<TrialRecord>, PostEvaluationError> {
    let table_error = |source| PostEvaluationError::Table {
        path: path.to_owned(),
        source,
    };
    let (bytes, _) = checksum_file::read(path)?;
    let mut reader = csv::Reader::from_reader(bytes.as_slice());
    reader
        .deserialize()
        .collect::<Result<Vec<TrialRecord>, _>>()
        .map_err(table_error)
}

#[cfg(test)]
mod tests {
    use super::*;
    use evolution::experiment::Strategy;

    #[test]
    fn a_table_is_flat_csv_and_reads_back_equal() {
        let records = [
            TrialRecord::new(
                &Trial {
                    team_size: 4,
                    strategy: Strategy::Generalist,
                    budget: 10,
                    run: 1,
                    trial: 2,
                    seed: u64::MAX,
                },
                7,
            ),
            TrialRecord::new(
                &Trial {
                    team_size: 2,
                    strategy: Strategy::Specialist,
                    budget: 30,
                    run: 0,
                    trial: 0,
                    seed: 5,
                },
                0,
            ),
        ];
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("trials.csv");
        write_trials(&path, &records).unwrap();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            "S,strategy,budget,run,trial,seed,c_target\n\
             4,generalist,10,1,2,18446744073709551615,7\n\
             2,specialist,30,0,0,5,0\n"
        );
        assert_eq!(read_trials(&path).unwrap(), records);
    }

    #[test]
    fn an_empty_table_is_an_empty_file_and_reads_back_empty() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("trials.csv");
        write_trials(&path, &[]).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"");
        assert_eq!(read_trials(&path).unwrap(), []);
    }

    #[test]
    fn a_row_that_is_not_a_trial_is_an_error_naming_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("trials.csv");
        std::fs::write(
            &path,
            "S,strategy,budget,run,trial,seed,c_target\n4,nobody,10,1,2,3,7\n",
        )
        .unwrap();
        let error = read_trials(&path).unwrap_err();
        assert!(error.to_string().contains("trials.csv"), "{error}");
    }
}
