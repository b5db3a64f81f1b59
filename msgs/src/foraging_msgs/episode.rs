//! Progress reports: of one episode, and of one generation of evolution.

use serde::{Deserialize, Serialize};

use crate::std_msgs::Header;

/// `foraging_msgs/msg/EpisodeStatus`: progress of one episode.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Eq, Default)]
pub struct EpisodeStatus {
    /// Stamp: simulation time.
    pub header: Header,
    /// Control ticks done so far.
    pub tick: u32,
    /// Control ticks of the whole episode.
    pub ticks_total: u32,
    /// Objects delivered to the goal area so far.
    pub deliveries: u32,
    /// Seed of the episode.
    pub seed: u64,
    /// One of the `STATE_*` constants.
    pub state: u8,
    /// Why the episode was aborted; empty otherwise.
    pub message: String,
}

impl EpisodeStatus {
    /// The episode is running.
    pub const STATE_RUNNING: u8 = 0;
    /// The episode ran to its end.
    pub const STATE_FINISHED: u8 = 1;
    /// The episode was stopped early (see `message`).
    pub const STATE_ABORTED: u8 = 2;
}

/// `foraging_msgs/msg/GenerationStats`: the fitness of one generation.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct GenerationStats {
    /// Stamp of the report.
    pub header: Header,
    /// `generalist`, `dropper` or `collector`.
    pub behaviour: String,
    /// Robots sharing the evolved genome (S*).
    pub team_size: u32,
    /// Index of the independent run.
    pub run: u32,
    /// Generation number, 1 for the initial population.
    pub generation: u32,
    /// Best fitness.
    pub best: f64,
    /// Mean fitness.
    pub mean: f64,
    /// Median fitness.
    pub median: f64,
    /// Standard deviation of the fitness.
    pub std: f64,
    /// Fitness of every individual, in population order.
    pub fitness: Vec<f64>,
    /// Genome of the fittest individual (ties: lowest index).
    pub best_genome: Vec<f64>,
    /// Experiment seed.
    pub seed: u64,
}

impl_ros_message!(EpisodeStatus => foraging_msgs/EpisodeStatus, deps: [
    std_msgs/Header, builtin_interfaces/Time,
]);
impl_ros_message!(GenerationStats => foraging_msgs/GenerationStats, deps: [
    std_msgs/Header, builtin_interfaces/Time,
]);
