//! Submitting the batch scripts with `sbatch`, chained by `--dependency=afterok`.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use thiserror::Error;

use super::scripts::BatchScripts;

/// How long one `sbatch` may take before it is given up (a controller that does not
/// answer): Slurm's own client timeout is 10 s per try.
const SBATCH_TIMEOUT: Duration = Duration::from_secs(120);

/// Why a submission failed.
#[derive(Debug, Error)]
pub enum SubmitError {
    /// `sbatch` is not on the PATH.
    #[error(
        "`sbatch` was not found on the PATH: submit from a Slurm login node (or install Slurm's client commands); the scripts are written, `{}` submits them by hand",
        submit.display()
    )]
    NoSbatch {
        /// The written `submit.sh`.
        submit: std::path::PathBuf,
    },
    /// `sbatch` could not be started.
    #[error("cannot start sbatch")]
    Start(#[source] std::io::Error),
    /// `sbatch` refused the script.
    #[error("sbatch {script} failed ({status}): {stderr}")]
    Refused {
        /// The script.
        script: String,
        /// Its exit status.
        status: String,
        /// What it said.
        stderr: String,
    },
    /// `sbatch` did not answer in time.
    #[error("sbatch {script} did not answer within {} s; is the Slurm controller up?", SBATCH_TIMEOUT.as_secs())]
    Timeout {
        /// The script.
        script: String,
    },
    /// `sbatch --parsable` printed no job id.
    #[error("sbatch {script} printed no job id: {stdout:?}")]
    NoJobId {
        /// The script.
        script: String,
        /// What it printed.
        stdout: String,
    },
}

/// The job ids of a submission.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Submitted {
    /// The evolution array, if submitted.
    pub evolve: Option<String>,
    /// The post-evaluation array, if submitted.
    pub post_evaluate: Option<String>,
    /// The report job.
    pub report: String,
}

impl Submitted {
    /// Every job id, in submission order.
    pub fn ids(&self) -> Vec<&str> {
        self.evolve
            .iter()
            .chain(&self.post_evaluate)
            .map(String::as_str)
            .chain([self.report.as_str()])
            .collect()
    }
}

/// Whether `program` is an executable file on the PATH.
fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| {
        std::env::split_paths(&paths).any(|dir| {
            let file = dir.join(program);
            file.is_file()
                && std::fs::metadata(&file)
                    .is_ok_and(|m| std::os::unix::fs::PermissionsExt::mode(&m.permissions()) & 0o111 != 0)
        })
    })
}

/// Runs `sbatch --parsable [--dependency=afterok:after] script` and returns the job id.
fn sbatch(script: &Path, after: Option<&str>) -> Result<String, SubmitError> {
    let name = script.display().to_string();
    let mut command = Command::new("sbatch");
    command.arg("--parsable");
    if let Some(after) = after {
        command
            .arg("--kill-on-invalid-dep=yes")
            .arg(format!("--dependency=afterok:{after}"));
    }
    let mut child = command
        .arg(script)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(SubmitError::Start)?;
    let deadline = Instant::now() + SBATCH_TIMEOUT;
    loop {
        if child.try_wait().map_err(SubmitError::Start)?.is_some() {
            break;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            return Err(SubmitError::Timeout { script: name });
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let output = child.wait_with_output().map_err(SubmitError::Start)?;
    let stdout = String::from_utf8_lossy(&output.stdout).trim().to_owned();
    if !output.status.success() {
        return Err(SubmitError::Refused {
            script: name,
            status: output.status.to_string(),
            stderr: String::from_utf8_lossy(&output.stderr).trim().to_owned(),
        });
    }
    // `--parsable` prints `<id>` or `<id>;<cluster>`.
    let id = stdout.split(';').next().unwrap_or_default().trim();
    if id.is_empty() || !id.chars().all(|c| c.is_ascii_digit()) {
        return Err(SubmitError::NoJobId {
            script: name,
            stdout,
        });
    }
    Ok(id.to_owned())
}

/// Submits `scripts`: the evolution array, then the post-evaluation array after it
/// ends well, then the report after that (`--kill-on-invalid-dep=yes`: a failed
/// predecessor cancels its followers, so a resubmission starts clean).
pub fn submit(scripts: &BatchScripts) -> Result<Submitted, SubmitError> {
    if !on_path("sbatch") {
        return Err(SubmitError::NoSbatch {
            submit: scripts.submit.clone(),
        });
    }
    let evolve = scripts
        .evolve
        .as_ref()
        .map(|s| sbatch(&s.path, None))
        .transpose()?;
    let post_evaluate = scripts
        .post_evaluate
        .as_ref()
        .map(|s| sbatch(&s.path, evolve.as_deref()))
        .transpose()?;
    let report = sbatch(
        &scripts.report.path,
        post_evaluate.as_deref().or(evolve.as_deref()),
    )?;
    Ok(Submitted {
        evolve,
        post_evaluate,
        report,
    })
}
