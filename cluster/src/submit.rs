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
    /// `sbatch` refused the script (or `squeue` failed).
    #[error("{script} failed ({status}): {stderr}")]
    Refused {
        /// The script.
        script: String,
        /// Its exit status.
        status: String,
        /// What it said.
        stderr: String,
    },
    /// `sbatch` or `squeue` did not answer in time.
    #[error("{script} did not answer within {} s; is the Slurm controller up?", SBATCH_TIMEOUT.as_secs())]
    Timeout {
        /// The script.
        script: String,
    },
    /// Jobs of an earlier submission of this experiment are still queued or running:
    /// two tasks must never write one run directory.
    #[error(
        "jobs of this experiment are still queued or running here ({}): wait for them or `scancel` them, then submit again",
        jobs.join(", ")
    )]
    AlreadyQueued {
        /// Their ids.
        jobs: Vec<String>,
    },
    /// `sbatch --parsable` printed no job id.
    #[error("{script} printed no job id: {stdout:?}")]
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
                && std::fs::metadata(&file).is_ok_and(|m| {
                    std::os::unix::fs::PermissionsExt::mode(&m.permissions()) & 0o111 != 0
                })
        })
    })
}

/// Reads `pipe` to its end on a thread.
fn drain<R: std::io::Read + Send + 'static>(pipe: Option<R>) -> std::thread::JoinHandle<Vec<u8>> {
    std::thread::spawn(move || {
        let mut bytes = Vec::new();
        if let Some(mut pipe) = pipe {
            let _ = pipe.read_to_end(&mut bytes);
        }
        bytes
    })
}

/// Runs `command` to its end, at most [`SBATCH_TIMEOUT`]; `what` names it in errors.
fn run_bounded(mut command: Command, what: &str) -> Result<std::process::Output, SubmitError> {
    let mut child = command
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(SubmitError::Start)?;
    let deadline = Instant::now() + SBATCH_TIMEOUT;
    // The pipes are small: read them while waiting, so a talkative child cannot block.
    let out_reader = drain(child.stdout.take());
    let err_reader = drain(child.stderr.take());
    let status = loop {
        if let Some(status) = child.try_wait().map_err(SubmitError::Start)? {
            break status;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            return Err(SubmitError::Timeout {
                script: what.to_owned(),
            });
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    Ok(std::process::Output {
        status,
        stdout: out_reader.join().unwrap_or_default(),
        stderr: err_reader.join().unwrap_or_default(),
    })
}

/// Runs `sbatch --parsable [--dependency=afterok:after] script` and returns the job id.
fn sbatch(script: &Path, after: Option<&str>) -> Result<String, SubmitError> {
    let name = format!("sbatch {}", script.display());
    let mut command = Command::new("sbatch");
    command.arg("--parsable");
    if let Some(after) = after {
        command
            .arg("--kill-on-invalid-dep=yes")
            .arg(format!("--dependency=afterok:{after}"));
    }
    command.arg(script);
    let output = run_bounded(command, &name)?;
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

/// Fails with [`SubmitError::AlreadyQueued`] if jobs of this user named as `names`
/// ([`job_names`](super::job_names)) are pending or running in `workdir`: an earlier
/// submission of the same experiment still under way. Nothing to check (Ok) where
/// `squeue` is not on the PATH.
pub fn ensure_not_queued(names: &[String], workdir: &Path) -> Result<(), SubmitError> {
    if !on_path("squeue") {
        return Ok(());
    }
    let jobs = queued(names, workdir)?;
    if jobs.is_empty() {
        Ok(())
    } else {
        Err(SubmitError::AlreadyQueued { jobs })
    }
}

/// The jobs of this user, pending or running, with one of `names` and working in
/// `workdir`.
fn queued(names: &[String], workdir: &Path) -> Result<Vec<String>, SubmitError> {
    let mut command = Command::new("squeue");
    command.args(["--noheader", "--me", "--format=%i|%j|%Z"]);
    let output = run_bounded(command, "squeue")?;
    if !output.status.success() {
        return Err(SubmitError::Refused {
            script: "squeue".to_owned(),
            status: output.status.to_string(),
            stderr: String::from_utf8_lossy(&output.stderr).trim().to_owned(),
        });
    }
    Ok(String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|line| {
            let mut fields = line.splitn(3, '|');
            let (id, name, dir) = (fields.next()?, fields.next()?, fields.next()?);
            (names.iter().any(|n| n == name.trim()) && Path::new(dir.trim()) == workdir)
                .then(|| id.trim().to_owned())
        })
        .collect())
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
    ensure_not_queued(&scripts.job_names, &scripts.workdir)?;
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
