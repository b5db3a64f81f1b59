//! The batch scripts of `evolution_node slurm`: one job array for the evolutionary
//! runs, one for the parts of the post-evaluation, one job for the report, and
//! `submit.sh`, which submits them chained by `--dependency=afterok`.
//!
//! Only what is missing is scripted: runs not finished, parts not done; so writing
//! the scripts again after a failure resubmits just that.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use thiserror::Error;

use super::resources::{
    DEFAULT_MEMORY, part_cpu_seconds, run_cpu_seconds, time_limit, warning_seconds,
};
use super::status::ExperimentStatus;
use evolution::experiment::Experiment;
use evolution::output_dir::OutputDir;
use postevaluation::{Part, parts};

/// The exit code with which `evolution_node evolve` says "stopped by a signal at a
/// generation boundary, resumable" (`EX_TEMPFAIL` of sysexits.h); the evolution
/// script requeues its task on it after Slurm's warning signal.
pub const EXIT_STOPPED: u8 = 75;

/// The signal Slurm sends the evolution tasks before their time limit (and that a
/// preempting site may send): `--signal=B:USR1@…`.
pub const WARNING_SIGNAL: &str = "USR1";

/// The file names under `<output_dir>/slurm/`.
pub const EVOLVE_SCRIPT: &str = "evolve.sbatch";
/// The post-evaluation array's script.
pub const POST_EVALUATE_SCRIPT: &str = "post-evaluate.sbatch";
/// The report job's script.
pub const REPORT_SCRIPT: &str = "report.sbatch";
/// The script that submits the others, chained.
pub const SUBMIT_SCRIPT: &str = "submit.sh";
/// The resolved experiment every job reads.
pub const EXPERIMENT_COPY: &str = "experiment.toml";

/// What the jobs ask of Slurm.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SlurmOptions {
    /// `--partition`.
    pub partition: Option<String>,
    /// `--account`.
    pub account: Option<String>,
    /// `--time` of each evolution task (default: from the cluster module's resource estimates).
    pub time: Option<String>,
    /// `--time` of each post-evaluation task and of the report (default: estimated).
    pub post_evaluation_time: Option<String>,
    /// `--cpus-per-task`, also the threads of each task.
    pub cpus_per_task: u32,
    /// `--mem` of each task (default [`DEFAULT_MEMORY`]).
    pub mem: Option<String>,
    /// Further `#SBATCH` options, written as given, e.g. `--qos=long`.
    pub extra_sbatch: Vec<String>,
    /// The `evolution_node` binary the jobs run (absolute).
    pub binary: PathBuf,
    /// The directory the jobs run in, against which a relative `output_dir` is
    /// resolved (absolute).
    pub workdir: PathBuf,
}

/// Why the scripts cannot be written.
#[derive(Debug, Error)]
pub enum ScriptError {
    /// An option would break the script (a line break, or an empty value).
    #[error("{option} {value:?}: {reason}")]
    BadOption {
        /// The option.
        option: &'static str,
        /// Its value.
        value: String,
        /// What is wrong.
        reason: &'static str,
    },
    /// A path is not valid UTF-8 or holds a character a batch script cannot quote.
    #[error("{} cannot be written into a batch script (not UTF-8, or a line break or '%')", path.display())]
    BadPath {
        /// The path.
        path: PathBuf,
    },
    /// Reading the state of the runs failed.
    #[error("cannot read the state of the runs")]
    Status(#[source] runs::runner::RunError),
    /// Writing a file failed.
    #[error("cannot write {}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// The system's error.
        #[source]
        source: std::io::Error,
    },
    /// The experiment could not be written out.
    #[error("cannot write the experiment as TOML")]
    Toml(#[from] toml::ser::Error),
}

/// One batch script and its array (absent for the report job).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BatchScript {
    /// The file.
    pub path: PathBuf,
    /// One entry per array task: the run (`behaviour:S*:run`) or part (`s<S>-b<Ẽ>`).
    pub tasks: Vec<String>,
    /// Its time limit.
    pub time: String,
}

/// The scripts written for an experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchScripts {
    /// `<output_dir>/slurm/` (absolute).
    pub dir: PathBuf,
    /// The evolution array, if a run is not finished.
    pub evolve: Option<BatchScript>,
    /// The post-evaluation array, if a part is not done.
    pub post_evaluate: Option<BatchScript>,
    /// The report job.
    pub report: BatchScript,
    /// `submit.sh`.
    pub submit: PathBuf,
    /// Estimated core-hours of the scripted work (see the cluster module's resource estimates).
    pub core_hours: f64,
    /// The jobs' names (`<experiment>-evolve`, `-post-evaluate`, `-report`).
    pub job_names: [String; 3],
    /// The directory the jobs run in.
    pub workdir: PathBuf,
}

/// The names of the jobs of `experiment`: `<name>-evolve`, `<name>-post-evaluate`,
/// `<name>-report` (the name's characters other than letters, digits, `-`, `_` as `_`).
pub fn job_names(experiment: &Experiment) -> [String; 3] {
    let name: String = experiment
        .name()
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    ["evolve", "post-evaluate", "report"].map(|kind| format!("{name}-{kind}"))
}

fn check_value(option: &'static str, value: &str) -> Result<(), ScriptError> {
    let bad = |reason| ScriptError::BadOption {
        option,
        value: value.to_owned(),
        reason,
    };
    if value.trim().is_empty() {
        return Err(bad("must not be empty"));
    }
    if value.contains(['\n', '\r']) {
        return Err(bad("must not hold a line break"));
    }
    Ok(())
}

/// `path` as a single-quoted shell word.
fn quoted(path: &Path) -> Result<String, ScriptError> {
    let text = path_text(path)?;
    Ok(format!("'{}'", text.replace('\'', r"'\''")))
}

/// `path` as text for an `#SBATCH` line (where `%` is a pattern).
fn path_text(path: &Path) -> Result<&str, ScriptError> {
    path.to_str()
        .filter(|t| !t.contains(['\n', '\r', '%']))
        .ok_or_else(|| ScriptError::BadPath {
            path: path.to_owned(),
        })
}

fn write_file(path: &Path, text: &str) -> Result<(), ScriptError> {
    std::fs::write(path, text).map_err(|source| ScriptError::Write {
        path: path.to_owned(),
        source,
    })
}

/// Writes `text` to `path` as an executable script (mode 0755, also when `path`
/// was there before with another mode): `submit.sh`, which users run by hand.
fn write_script(path: &Path, text: &str) -> Result<(), ScriptError> {
    use std::os::unix::fs::PermissionsExt;
    write_file(path, text)?;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755)).map_err(|source| {
        ScriptError::Write {
            path: path.to_owned(),
            source,
        }
    })
}

/// The `#SBATCH` lines every job shares.
fn common_header(
    out: &mut String,
    options: &SlurmOptions,
    name: &str,
    time: &str,
    logs: &Path,
    log_pattern: &str,
) -> Result<(), ScriptError> {
    let _ = writeln!(out, "#SBATCH --job-name={name}");
    let _ = writeln!(out, "#SBATCH --time={time}");
    let _ = writeln!(out, "#SBATCH --cpus-per-task={}", options.cpus_per_task);
    let _ = writeln!(
        out,
        "#SBATCH --mem={}",
        options.mem.as_deref().unwrap_or(DEFAULT_MEMORY)
    );
    let _ = writeln!(out, "#SBATCH --requeue");
    let _ = writeln!(out, "#SBATCH --open-mode=append");
    let _ = writeln!(out, "#SBATCH --output={}/{log_pattern}", path_text(logs)?);
    let _ = writeln!(out, "#SBATCH --chdir={}", path_text(&options.workdir)?);
    if let Some(partition) = &options.partition {
        let _ = writeln!(out, "#SBATCH --partition={partition}");
    }
    if let Some(account) = &options.account {
        let _ = writeln!(out, "#SBATCH --account={account}");
    }
    for extra in &options.extra_sbatch {
        let _ = writeln!(out, "#SBATCH {extra}");
    }
    Ok(())
}

fn bash_array(name: &str, items: &[String]) -> String {
    format!("{name}=({})\n", items.join(" "))
}

/// Writes the resolved experiment and the batch scripts for what of `experiment` is
/// missing into `<workdir>/<output_dir>/slurm/`; returns what was written.
pub fn write_batch_scripts(
    experiment: &Experiment,
    options: &SlurmOptions,
) -> Result<BatchScripts, ScriptError> {
    for (option, value) in [
        ("--partition", &options.partition),
        ("--account", &options.account),
        ("--time", &options.time),
        ("--post-evaluation-time", &options.post_evaluation_time),
        ("--mem", &options.mem),
    ] {
        if let Some(value) = value {
            check_value(option, value)?;
        }
    }
    for extra in &options.extra_sbatch {
        check_value("--extra-sbatch", extra)?;
    }
    let dir = options.workdir.join(OutputDir::of(experiment).slurm());
    let logs = dir.join("logs");
    std::fs::create_dir_all(&logs).map_err(|source| ScriptError::Write {
        path: logs.clone(),
        source,
    })?;
    let experiment_copy = dir.join(EXPERIMENT_COPY);
    write_file(&experiment_copy, &experiment.to_toml_string()?)?;
    // The status is read from the current directory, which the CLI makes the jobs'.
    let status = ExperimentStatus::read(experiment).map_err(ScriptError::Status)?;
    let cpus = options.cpus_per_task;
    let binary = quoted(&options.binary)?;
    let exp = quoted(&experiment_copy)?;
    let [evolve_name, post_name, report_name] = job_names(experiment);
    let mut core_seconds = 0.0;

    // The evolutionary runs not finished.
    let runs: Vec<_> = experiment
        .evolution_runs()
        .zip(&status.runs)
        .filter(|(_, s)| !s.state.is_finished())
        .map(|(run, _)| run)
        .collect();
    let evolve = if runs.is_empty() {
        None
    } else {
        let slowest = runs
            .iter()
            .map(|run| run_cpu_seconds(experiment, run))
            .fold(0.0, f64::max);
        core_seconds += runs
            .iter()
            .map(|run| run_cpu_seconds(experiment, run))
            .sum::<f64>();
        let time = options
            .time
            .clone()
            .unwrap_or_else(|| time_limit(slowest, cpus).to_string());
        let tasks: Vec<String> = runs
            .iter()
            .map(|run| {
                let id = run.identity;
                format!("{}:{}:{}", id.key.behaviour, id.key.team_size, id.key.run)
            })
            .collect();
        let mut text = String::from("#!/bin/bash\n");
        let _ = writeln!(
            text,
            "# Written by `evolution_node slurm`: the evolutionary runs of {:?} not yet\n# finished, one array task per run ({}), each resumed from its checkpoint.",
            experiment.name(),
            runs.iter()
                .map(|r| r.identity.key.dir_name())
                .collect::<Vec<_>>()
                .join(", ")
        );
        common_header(
            &mut text,
            options,
            &evolve_name,
            &time,
            &logs,
            "evolve-%A_%a.out",
        )?;
        let _ = writeln!(text, "#SBATCH --array=0-{}", tasks.len() - 1);
        let _ = writeln!(
            text,
            "#SBATCH --signal=B:{WARNING_SIGNAL}@{}",
            warning_seconds(experiment, cpus)
        );
        text.push_str("set -u\n");
        text.push_str(&bash_array("runs", &tasks));
        text.push_str("run=${runs[$SLURM_ARRAY_TASK_ID]}\n");
        text.push_str(
            "echo \"== $(date -u +%FT%TZ) run $run: job $SLURM_JOB_ID, restart ${SLURM_RESTART_COUNT:-0}\"\n",
        );
        let _ = writeln!(
            text,
            "{binary} evolve {exp} --resume --threads {cpus} --only \"$run\" &"
        );
        let _ = write!(
            text,
            r#"child=$!
# Slurm's warning before the time limit or a preemption (--signal=B:{WARNING_SIGNAL}): the run
# ends its current generation, checkpoints and exits with {EXIT_STOPPED}; then this task is requeued
# and resumes where it stopped. A cancellation's SIGTERM stops it the same way, not requeued.
requeue=0
trap 'requeue=1; kill -{WARNING_SIGNAL} "$child" 2>/dev/null' {WARNING_SIGNAL}
trap 'kill -TERM "$child" 2>/dev/null' TERM
status=0
wait "$child" || status=$?
while kill -0 "$child" 2>/dev/null; do
  status=0
  wait "$child" || status=$?
done
if [ "$status" -eq {EXIT_STOPPED} ] && [ "$requeue" -eq 1 ]; then
  echo "== $(date -u +%FT%TZ) run $run stopped at a generation boundary; requeueing job $SLURM_JOB_ID"
  scontrol requeue "$SLURM_JOB_ID"
fi
exit "$status"
"#
        );
        let path = dir.join(EVOLVE_SCRIPT);
        write_file(&path, &text)?;
        Some(BatchScript { path, tasks, time })
    };

    // The parts of the post-evaluation not done.
    let trials_done = status.trials.as_ref().is_none_or(|(_, done)| *done);
    let missing_parts: Vec<Part> = if trials_done {
        Vec::new()
    } else {
        parts(experiment)
            .into_iter()
            .zip(&status.parts)
            .filter(|(_, s)| !s.done)
            .map(|(part, _)| part)
            .collect()
    };
    let post_time = |cpu_seconds: f64| {
        options
            .post_evaluation_time
            .clone()
            .unwrap_or_else(|| time_limit(cpu_seconds, cpus).to_string())
    };
    let post_evaluate = if missing_parts.is_empty() {
        None
    } else {
        let slowest = missing_parts
            .iter()
            .map(|&p| part_cpu_seconds(experiment, p))
            .fold(0.0, f64::max);
        core_seconds += missing_parts
            .iter()
            .map(|&p| part_cpu_seconds(experiment, p))
            .sum::<f64>();
        let time = post_time(slowest);
        let tasks: Vec<String> = missing_parts.iter().map(Part::to_string).collect();
        let mut text = String::from("#!/bin/bash\n");
        let _ = writeln!(
            text,
            "# Written by `evolution_node slurm`: the parts of the post-evaluation of {:?}\n# not yet done, one array task per (S, budget); each writes post_evaluation/parts/trials-<part>.csv.",
            experiment.name()
        );
        common_header(
            &mut text,
            options,
            &post_name,
            &time,
            &logs,
            "post-evaluate-%A_%a.out",
        )?;
        let _ = writeln!(text, "#SBATCH --array=0-{}", tasks.len() - 1);
        text.push_str("set -u\n");
        text.push_str(&bash_array("parts", &tasks));
        text.push_str("part=${parts[$SLURM_ARRAY_TASK_ID]}\n");
        let _ = writeln!(
            text,
            "exec {binary} post-evaluate {exp} --part \"$part\" --threads {cpus}"
        );
        let path = dir.join(POST_EVALUATE_SCRIPT);
        write_file(&path, &text)?;
        Some(BatchScript { path, tasks, time })
    };

    // The report: merges the parts into trials.csv, then statistics, figures, report.
    let time = post_time(part_cpu_seconds_of_traces(experiment));
    let mut text = String::from("#!/bin/bash\n");
    let _ = writeln!(
        text,
        "# Written by `evolution_node slurm`: merges the parts of the post-evaluation of {:?}\n# into trials.csv, then writes statistics, figures and report.",
        experiment.name()
    );
    common_header(
        &mut text,
        options,
        &report_name,
        &time,
        &logs,
        "report-%j.out",
    )?;
    let _ = writeln!(text, "exec {binary} report {exp} --merge-parts");
    let report_path = dir.join(REPORT_SCRIPT);
    write_file(&report_path, &text)?;
    let report = BatchScript {
        path: report_path,
        tasks: Vec::new(),
        time,
    };

    let submit = dir.join(SUBMIT_SCRIPT);
    write_script(
        &submit,
        &submit_script(evolve.is_some(), post_evaluate.is_some()),
    )?;
    Ok(BatchScripts {
        dir,
        evolve,
        post_evaluate,
        report,
        submit,
        core_hours: core_seconds / 3600.0,
        job_names: job_names(experiment),
        workdir: options.workdir.clone(),
    })
}

/// The report re-runs a few traced trials for the trajectory figure: as one part.
fn part_cpu_seconds_of_traces(experiment: &Experiment) -> f64 {
    parts(experiment)
        .first()
        .map_or(0.0, |&part| part_cpu_seconds(experiment, part) / 10.0)
}

/// `submit.sh`: the jobs, chained with `--dependency=afterok`, for submitting by hand.
fn submit_script(evolve: bool, post_evaluate: bool) -> String {
    let mut text = String::from(
        "#!/bin/bash\n# Written by `evolution_node slurm`: submits the jobs, each after the previous ends well.\nset -euo pipefail\ncd \"$(dirname \"$0\")\"\ncommand -v sbatch >/dev/null || { echo \"sbatch not found: run this on a Slurm login node\" >&2; exit 1; }\nafter=\n",
    );
    let mut step = |script: &str, var: &str| {
        let _ = writeln!(
            text,
            "{var}=$(sbatch --parsable --kill-on-invalid-dep=yes ${{after:+--dependency=afterok:$after}} {script})\n{var}=${{{var}%%;*}}\nafter=${var}\necho \"{var} job $after\""
        );
    };
    if evolve {
        step(EVOLVE_SCRIPT, "evolve");
    }
    if post_evaluate {
        step(POST_EVALUATE_SCRIPT, "post_evaluate");
    }
    step(REPORT_SCRIPT, "report");
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::os::unix::fs::PermissionsExt;

    #[test]
    fn submit_sh_is_written_executable_even_over_a_file_that_was_not() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(SUBMIT_SCRIPT);
        std::fs::write(&path, "old").unwrap();
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o644)).unwrap();
        write_script(&path, &submit_script(true, true)).unwrap();
        let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o755, "{mode:o}");
        assert!(
            std::fs::read_to_string(&path)
                .unwrap()
                .starts_with("#!/bin/bash\n")
        );
    }
}
