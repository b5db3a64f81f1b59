//! The experiment on a cluster: Slurm batch scripts, their submission, resource hints,
//! and the status of an output directory.
//!
//! `evolution_node slurm EXP` writes, under `<output_dir>/slurm/`, one job array of
//! the evolutionary runs (one task per run, each `evolution_node evolve --resume
//! --only <behaviour>:<S*>:<run>`), one job array of the post-evaluation (one task per
//! (S, Ẽ) [`Part`](postevaluation::Part)), and the report job, which merges the
//! parts into the `trials.csv` an in-process run writes. Tasks are requeueable: on
//! Slurm's warning signal an evolution task finishes its generation, checkpoints,
//! exits with [`EXIT_STOPPED`] and requeues itself; resumed, the run writes the bytes
//! of an uninterrupted one. [`ExperimentStatus`] says what is done from the files alone.

mod resources;
mod scripts;
mod status;
mod submit;

pub use resources::{
    DEFAULT_MEMORY, Duration, episode_cpu_ms, part_cpu_seconds, run_cpu_seconds, time_limit,
    wall_seconds, warning_seconds,
};
pub use scripts::{
    BatchScript, BatchScripts, EVOLVE_SCRIPT, EXIT_STOPPED, EXPERIMENT_COPY, POST_EVALUATE_SCRIPT,
    REPORT_SCRIPT, SUBMIT_SCRIPT, ScriptError, SlurmOptions, WARNING_SIGNAL, job_names,
    write_batch_scripts,
};
pub use status::{ExperimentStatus, PartStatus, RunStatus};
pub use submit::{SubmitError, Submitted, ensure_not_queued, submit};
