//! The worker protocol of distributed evolution: batches of episodes out,
//! fitness back, and workers announcing themselves.

use serde::{Deserialize, Serialize};

/// `foraging_msgs/msg/EpisodeTask`: one episode of a batch.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct EpisodeTask {
    /// Index of the individual in the population.
    pub index: u32,
    /// Seed of the episode (fixed by its identity).
    pub seed: u64,
}

/// `foraging_msgs/msg/EvaluationBatch`: episodes handed to one worker.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct EvaluationBatch {
    /// Name of the worker the batch is for.
    pub worker: String,
    /// Identifier of the batch.
    pub batch_id: u64,
    /// `generalist`, `dropper` or `collector`.
    pub behaviour: String,
    /// Robots per team.
    pub team_size: u32,
    /// Physics sub-steps per control tick.
    pub substeps: u32,
    /// Control ticks of each episode (600 for 60 s).
    pub ticks: u32,
    /// Control ticks per simulated second (10).
    pub ticks_per_second: u32,
    /// Genomes, concatenated (506 values each); `tasks[i]` uses genome `i`.
    pub genomes: Vec<f64>,
    /// The episodes.
    pub tasks: Vec<EpisodeTask>,
}

/// `foraging_msgs/msg/EvaluationResults`: fitness measured for a batch.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct EvaluationResults {
    /// Name of the worker.
    pub worker: String,
    /// The batch.
    pub batch_id: u64,
    /// Individual indices: every one of the batch's tasks, once.
    pub indices: Vec<u32>,
    /// `fitness[i]` belongs to `indices[i]`.
    pub fitness: Vec<f64>,
    /// Empty on success; otherwise why the batch could not be evaluated (fitness
    /// is then empty).
    pub error: String,
    /// One of the `ERROR_*` constants; [`EvaluationResults::ERROR_NONE`] exactly
    /// when `error` is empty.
    pub error_kind: u8,
}

impl EvaluationResults {
    /// Fitness measured: no error.
    pub const ERROR_NONE: u8 = 0;
    /// The batch was refused before any episode ran (malformed, or beyond the
    /// worker's limits).
    pub const ERROR_BAD_REQUEST: u8 = 1;
    /// An individual's genome is not a network's.
    pub const ERROR_BAD_GENOME: u8 = 2;
    /// An episode could not be simulated.
    pub const ERROR_EPISODE_FAILED: u8 = 3;
}

/// `foraging_msgs/msg/WorkerStatus`: a worker's announcement of itself.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Eq, Default)]
pub struct WorkerStatus {
    /// Name of the worker.
    pub worker: String,
    /// One of the `STATE_*` constants.
    pub state: u8,
    /// Batch being evaluated (meaningful when busy).
    pub batch_id: u64,
    /// Episodes the worker runs in parallel.
    pub threads: u32,
}

impl WorkerStatus {
    /// Waiting for a batch.
    pub const STATE_IDLE: u8 = 0;
    /// Evaluating `batch_id`.
    pub const STATE_BUSY: u8 = 1;
    /// Shutting down; hand it nothing more.
    pub const STATE_LEAVING: u8 = 2;
}

impl_ros_message!(EpisodeTask => foraging_msgs/EpisodeTask, deps: []);
impl_ros_message!(EvaluationBatch => foraging_msgs/EvaluationBatch, deps: [foraging_msgs/EpisodeTask]);
impl_ros_message!(EvaluationResults => foraging_msgs/EvaluationResults, deps: []);
impl_ros_message!(WorkerStatus => foraging_msgs/WorkerStatus, deps: []);
