//! Episodes: a scenario and a seed in, deliveries (and optionally a trace) out.
//!
//! [`SimulationSetting`] is how every episode is simulated (the paper's tick rate and
//! episode length are defined here, its [`SUBSTEPS_PER_TICK`] by the physics); [`Scenario::new`] adds a task
//! ([`Task`], as command lines name it) and a team to it; [`EvolutionSetting::fitness`] is what an episode of evolution scores.
//!
//! [`Episode`] is the stepper (reset with a seed, sense, apply one command per robot,
//! advance one tick); [`run_episode`] drives it with in-process networks. A node that
//! receives commands over DDS drives the very same stepper, so both paths give the
//! same result bit for bit.

mod batch;
mod choices;
mod fitness;
mod freeze;
mod runner;
mod scenario;
mod setting;
mod stepper;
mod task;
mod trace;

pub use crate::physics::SUBSTEPS_PER_TICK;
pub use batch::{BatchError, batch_genomes};
pub use choices::ModelChoices;
pub use fitness::{EvolutionSetting, FitnessError};
pub use freeze::{
    FREEZE_MAX_TICK_MOTION, FREEZE_MIN_TARGET_SPEED, FREEZE_MIN_TICKS, FreezeTime, freeze_time,
};
pub use runner::{EpisodeResult, run_episode, run_episode_traced};
pub use scenario::{Scenario, ScenarioError, behaviour_of_areas, goal_area, initial_area};
pub use setting::{EPISODE_SECONDS, SettingError, SimulationSetting, TICKS_PER_SECOND};
pub use stepper::{Episode, EpisodeError, Layout, TickReport};
pub use task::Task;
pub use trace::{ObjectRecord, RobotRecord, TickRecord, Trace};

/// The episode seed of a trial when none is given: the same for `foraging-episode`,
/// `sim_node` and `launch_scripts/trial.sh` (`--episode-seed`).
pub const DEFAULT_EPISODE_SEED: u64 = 0;
