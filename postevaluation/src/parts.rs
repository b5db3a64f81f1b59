//! The tables of the post-evaluation's parts: each [`Part`] run by its own process (a
//! cluster's array task) writes its own table; merged, the parts give the records of
//! [`post_evaluate`](super::post_evaluate), in its order, so the same `trials.csv`
//! bytes.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use super::error::PostEvaluationError;
use super::part::{Part, PartError, parts};
use super::plan::{Trial, trial_plan};
use super::table::{TrialRecord, read_trials, write_trials};
use evolution::experiment::Experiment;
use evolution::output_dir::OutputDir;

/// Writes `records` (the part's, from [`evaluate_trials`](super::evaluate_trials)) as
/// the part's table, atomically: a killed job leaves no half table. Returns its path.
pub fn write_part(
    experiment: &Experiment,
    part: Part,
    records: &[TrialRecord],
) -> Result<PathBuf, PostEvaluationError> {
    let dir = OutputDir::of(experiment).parts();
    std::fs::create_dir_all(&dir).map_err(|source| PostEvaluationError::Directory {
        path: dir.clone(),
        source,
    })?;
    let path = part.table(experiment);
    write_trials(&path, records)?;
    Ok(path)
}

fn read_part(
    experiment: &Experiment,
    part: Part,
    path: &Path,
) -> Result<Vec<TrialRecord>, PostEvaluationError> {
    if !path.exists() {
        return Err(PartError::Missing {
            part,
            path: path.to_owned(),
        }
        .into());
    }
    let records = read_trials(path)?;
    let expected = part.trials(experiment);
    let mismatch = |reason: String| PartError::Mismatch {
        part,
        path: path.to_owned(),
        reason,
    };
    if records.len() != expected.len() {
        return Err(mismatch(format!(
            "{} rows, the part has {} trials",
            records.len(),
            expected.len()
        ))
        .into());
    }
    if let Some((row, _)) = records
        .iter()
        .zip(&expected)
        .enumerate()
        .find(|(_, (record, trial))| record.trial != **trial)
    {
        return Err(mismatch(format!("row {} is another trial", row + 1)).into());
    }
    Ok(records)
}

/// Reads every part's table and returns all records in the order of
/// [`trial_plan`]: what [`post_evaluate`](super::post_evaluate) returns for the
/// whole experiment. Fails, naming the part, if one is missing or is not the part's
/// trials of this experiment.
pub fn merge_parts(experiment: &Experiment) -> Result<Vec<TrialRecord>, PostEvaluationError> {
    let mut outcomes: HashMap<Trial, u32> = HashMap::new();
    for part in parts(experiment) {
        let path = part.table(experiment);
        for record in read_part(experiment, part, &path)? {
            outcomes.insert(record.trial, record.c_target);
        }
    }
    Ok(trial_plan(experiment)
        .iter()
        .map(|trial| TrialRecord::new(trial, outcomes[trial]))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn experiment(dir: &Path) -> Experiment {
        Experiment::from_toml_str(
            &format!(
                "name = \"p\"\nseed = 3\noutput_dir = {:?}\nruns = 2\n[behaviours.generalist]\nteam_sizes = [2, 4]\ngenerations = 20\n[behaviours.dropper]\nteam_sizes = [1, 2]\ngenerations = 10\n[behaviours.collector]\nteam_sizes = [1, 2]\ngenerations = 10\n[post_evaluation]\nteam_sizes = [2, 4]\ntrials = 3\nbudgets = [10, 20]\n",
                dir.display()
            ),
            &[],
        )
        .unwrap()
    }

    /// A made-up outcome per trial, so that every row differs.
    fn outcome(trial: &Trial) -> u32 {
        trial.team_size * 1000 + trial.budget * 10 + trial.run * 3 + trial.trial
    }

    fn write_all_parts(experiment: &Experiment) {
        for part in parts(experiment) {
            let records: Vec<_> = part
                .trials(experiment)
                .iter()
                .map(|t| TrialRecord::new(t, outcome(t)))
                .collect();
            write_part(experiment, part, &records).unwrap();
        }
    }

    #[test]
    fn the_parts_cover_the_plan_once_and_merge_into_its_order() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = experiment(tmp.path());
        let all = parts(&experiment);
        assert_eq!(
            all.iter().map(Part::to_string).collect::<Vec<_>>(),
            ["s2-b10", "s2-b20", "s4-b10", "s4-b20"]
        );
        let plan = trial_plan(&experiment);
        let covered: usize = all.iter().map(|p| p.trials(&experiment).len()).sum();
        assert_eq!(covered, plan.len());
        write_all_parts(&experiment);
        let merged = merge_parts(&experiment).unwrap();
        let expected: Vec<_> = plan
            .iter()
            .map(|t| TrialRecord::new(t, outcome(t)))
            .collect();
        assert_eq!(merged, expected);
        // The merged table is the bytes of the whole plan's table.
        let (whole, joined) = (tmp.path().join("whole.csv"), tmp.path().join("joined.csv"));
        write_trials(&whole, &expected).unwrap();
        write_trials(&joined, &merged).unwrap();
        assert_eq!(
            std::fs::read(whole).unwrap(),
            std::fs::read(joined).unwrap()
        );
    }

    #[test]
    fn a_missing_or_foreign_part_is_named() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = experiment(tmp.path());
        write_all_parts(&experiment);
        let part = Part {
            team_size: 4,
            budget: 10,
        };
        std::fs::remove_file(part.table(&experiment)).unwrap();
        let error = merge_parts(&experiment).unwrap_err().to_string();
        assert!(
            error.contains("part s4-b10") && error.contains("missing"),
            "{error}"
        );
        // Another part's rows under this part's name.
        let other = Part {
            team_size: 2,
            budget: 10,
        };
        std::fs::copy(other.table(&experiment), part.table(&experiment)).unwrap();
        // Beside the checksum of the part's own table: a mismatch.
        let error = merge_parts(&experiment).unwrap_err().to_string();
        assert!(error.contains("does not match its checksum"), "{error}");
        // With no checksum (a table from before checksums): its rows are checked.
        std::fs::remove_file(msgs::checksum_file::checksum_path(&part.table(&experiment))).unwrap();
        let error = merge_parts(&experiment).unwrap_err().to_string();
        assert!(error.contains("another trial"), "{error}");
    }

    #[test]
    fn part_names_read_back_and_unknown_parts_are_refused() {
        let tmp = tempfile::tempdir().unwrap();
        let experiment = experiment(tmp.path());
        let part: Part = "s4-b20".parse().unwrap();
        assert_eq!(part.check(&experiment).unwrap().to_string(), "s4-b20");
        assert!("4:20".parse::<Part>().is_err());
        let error = "s6-b10"
            .parse::<Part>()
            .unwrap()
            .check(&experiment)
            .unwrap_err()
            .to_string();
        assert!(error.contains("s2-b10, s2-b20, s4-b10, s4-b20"), "{error}");
    }
}
