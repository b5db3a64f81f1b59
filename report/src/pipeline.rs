//! What follows evolution in `evolution_node run`: post-evaluate, analyse, draw,
//! report (MODEL.md §9), from the runs on disk.

use std::io::{self, Write};

use thiserror::Error;

use crate::{ReportError, write_report};
use evolution::experiment::Experiment;
use evolution::output_dir::OutputDir;
use postevaluation::{
    DiskArchive, Part, PostEvaluationError, PostEvaluationLock, RecordPolicy, RunArchive,
    TrialBags, TrialProgress, evaluate_trials, merge_parts, post_evaluate_recorded, read_trials,
    write_part, write_trials,
};

/// Why the pipeline after evolution stopped.
#[derive(Debug, Error)]
pub enum PipelineError {
    /// Post-evaluation, statistics, figures or report failed.
    #[error(transparent)]
    Report(#[from] ReportError),
    /// Saying where the results are failed.
    #[error("cannot print where the results are")]
    Print(#[source] io::Error),
}

/// Called by `evolution_node run` once every evolutionary run of `experiment` is
/// finished: post-evaluates the runs on disk (the trials counted on `progress`),
/// recording the trials `record` says to bags, writes the trial table, statistics,
/// figures and report, and prints where they are to `out`.
pub fn after_evolution(
    experiment: &Experiment,
    record: RecordPolicy,
    progress: &dyn TrialProgress,
    out: &mut dyn Write,
) -> Result<(), PipelineError> {
    let _lock = PostEvaluationLock::whole(experiment).map_err(ReportError::from)?;
    let archive = DiskArchive::new(experiment);
    let bags = TrialBags::of(experiment, record);
    let paths = post_evaluate_and_report(experiment, &archive, progress, &bags)?;
    print_paths(experiment, &paths, out).map_err(PipelineError::Print)?;
    if record != RecordPolicy::None && experiment.post_evaluation().is_some() {
        writeln!(out, "  trial bags: {}", bags.dir.display()).map_err(PipelineError::Print)?;
        if record == RecordPolicy::First {
            writeln!(
                out,
                "  (the first trial of each team; `--record all` records every trial)"
            )
            .map_err(PipelineError::Print)?;
        }
    }
    Ok(())
}

/// `evolution_node report`: the statistics, figures and report again from the trial
/// table and runs on disk, without re-running the trials; prints where they are.
pub fn report_again(experiment: &Experiment, out: &mut dyn Write) -> Result<(), PipelineError> {
    let _lock = PostEvaluationLock::whole(experiment).map_err(ReportError::from)?;
    let archive = DiskArchive::new(experiment);
    let paths = report_from_trial_table(experiment, &archive)?;
    print_paths(experiment, &paths, out).map_err(PipelineError::Print)
}

/// `evolution_node post-evaluate --part`: runs one part (S, Ẽ) of the
/// post-evaluation from the runs on disk and writes its table (see
/// [`Part::table`]), recording its trials to bags as `record` says and counting
/// them on `progress`; prints where it is. The report waits for every part
/// ([`merge_and_report`]).
pub fn post_evaluate_part(
    experiment: &Experiment,
    part: Part,
    record: RecordPolicy,
    progress: &dyn TrialProgress,
    out: &mut dyn Write,
) -> Result<(), PipelineError> {
    let part = part
        .check(experiment)
        .map_err(|e| ReportError::from(PostEvaluationError::from(e)))?;
    let _lock = PostEvaluationLock::part(experiment, part).map_err(ReportError::from)?;
    remove_table_temporaries(&part.table(experiment))?;
    let archive = DiskArchive::new(experiment);
    let bags = TrialBags::of(experiment, record);
    let records = evaluate_trials(
        experiment,
        &archive,
        &part.trials(experiment),
        progress,
        &bags,
    )
    .map_err(ReportError::from)?;
    let path = write_part(experiment, part, &records).map_err(ReportError::from)?;
    writeln!(
        out,
        "{}: part {part} of the post-evaluation ({} trials) in {}",
        experiment.name(),
        records.len(),
        path.display()
    )
    .map_err(PipelineError::Print)
}

/// `evolution_node report --merge-parts`: merges the tables of every part of the
/// post-evaluation into `trials.csv` (the same bytes as an in-process
/// post-evaluation's), then writes statistics, figures and report as
/// [`after_evolution`] does; prints where they are.
pub fn merge_and_report(experiment: &Experiment, out: &mut dyn Write) -> Result<(), PipelineError> {
    let _lock = PostEvaluationLock::whole(experiment).map_err(ReportError::from)?;
    let archive = DiskArchive::new(experiment);
    let paths = OutputDir::of(experiment);
    let records = if experiment.post_evaluation().is_some() {
        remove_table_temporaries(&paths.trial_table())?;
        let records = merge_parts(experiment).map_err(ReportError::from)?;
        if let Some(dir) = paths.trial_table().parent() {
            std::fs::create_dir_all(dir)
                .map_err(|source| PostEvaluationError::Directory {
                    path: dir.to_owned(),
                    source,
                })
                .map_err(ReportError::from)?;
        }
        write_trials(&paths.trial_table(), &records).map_err(ReportError::from)?;
        records
    } else {
        Vec::new()
    };
    let paths = write_report(experiment, &archive, &records)?;
    print_paths(experiment, &paths, out).map_err(PipelineError::Print)
}

/// Removes the temporary files a kill in the middle of its atomic write left of
/// the trial table `table` (the caller holds the lock that covers it).
fn remove_table_temporaries(table: &std::path::Path) -> Result<(), ReportError> {
    [table.to_owned(), msgs::checksum_file::checksum_path(table)]
        .iter()
        .try_for_each(|path| msgs::atomic_file::remove_temporaries(path))
        .map_err(|source| {
            ReportError::from(PostEvaluationError::Sweep {
                path: table.parent().unwrap_or(table).to_owned(),
                source,
            })
        })
}

fn print_paths(experiment: &Experiment, paths: &OutputDir, out: &mut dyn Write) -> io::Result<()> {
    writeln!(
        out,
        "{}: report in {}",
        experiment.name(),
        paths.report().display()
    )?;
    if experiment.post_evaluation().is_some() {
        writeln!(out, "  trials:     {}", paths.trial_table().display())?;
        writeln!(out, "  statistics: {}", paths.summary().display())?;
    }
    writeln!(out, "  figures:    {}", paths.figures().display())
}

/// Post-evaluates `experiment`'s runs in `archive` (if it has a post-evaluation),
/// writes the trial table, then the statistics, figures and report; returns where
/// they are. `progress` counts the trials; `bags` says which to record.
pub fn post_evaluate_and_report(
    experiment: &Experiment,
    archive: &dyn RunArchive,
    progress: &dyn TrialProgress,
    bags: &TrialBags,
) -> Result<OutputDir, ReportError> {
    let paths = OutputDir::of(experiment);
    let records = if experiment.post_evaluation().is_some() {
        remove_table_temporaries(&paths.trial_table())?;
        let records = post_evaluate_recorded(experiment, archive, progress, bags)?;
        if let Some(dir) = paths.trial_table().parent() {
            std::fs::create_dir_all(dir).map_err(|source| PostEvaluationError::Directory {
                path: dir.to_owned(),
                source,
            })?;
        }
        write_trials(&paths.trial_table(), &records)?;
        records
    } else {
        Vec::new()
    };
    write_report(experiment, archive, &records)
}

/// Redoes the statistics, figures and report from the trial table already on disk
/// (`<output_dir>/post_evaluation/trials.csv`) without re-running the trials.
pub fn report_from_trial_table(
    experiment: &Experiment,
    archive: &dyn RunArchive,
) -> Result<OutputDir, ReportError> {
    let paths = OutputDir::of(experiment);
    let records = if experiment.post_evaluation().is_some() {
        read_trials(&paths.trial_table())?
    } else {
        Vec::new()
    };
    write_report(experiment, archive, &records)
}
