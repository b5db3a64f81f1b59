//! Which batches a worker takes on. Anyone on the DDS domain can publish a batch
//! naming a worker, so each is checked before anything is allocated or simulated
//! for it: a batch that could exhaust the worker's memory or keep it busy for
//! ever, or that does not describe one genome per episode, is refused with its
//! reason ([`BatchRejection`]) instead of being evaluated.

use std::collections::BTreeSet;

use controller::genome::GENOME_LENGTH;
use msgs::foraging_msgs::EvaluationBatch;
use thiserror::Error;

use simulation::episode::{BatchError, EvolutionSetting};

/// Most episodes in one batch: a generation of 65 536 individuals in one batch.
/// The evolution node cuts batches of threads × a few episodes.
pub const MAX_EPISODES: usize = 65_536;
/// Largest team a batch may ask for (the paper's teams have at most 8 robots).
pub const MAX_TEAM_SIZE: u32 = 1024;
/// Most control ticks per episode: ten simulated hours at 10 Hz.
pub const MAX_TICKS: u32 = 360_000;
/// Most control ticks per simulated second.
pub const MAX_TICKS_PER_SECOND: u32 = 1000;
/// Most physics sub-steps per control tick.
pub const MAX_SUBSTEPS: u32 = 1000;

/// Why a worker refuses a batch.
#[derive(Debug, Error, PartialEq)]
pub enum BatchRejection {
    /// The setting cannot be read (an unknown behaviour).
    #[error(transparent)]
    Setting(#[from] BatchError),
    /// More episodes than [`MAX_EPISODES`].
    #[error("batch {batch_id}: {episodes} episodes, at most {MAX_EPISODES} are taken")]
    TooManyEpisodes {
        /// The batch.
        batch_id: u64,
        /// Its tasks.
        episodes: usize,
    },
    /// The genome values are not [`GENOME_LENGTH`] per task.
    #[error(
        "batch {batch_id}: {values} genome values for {tasks} tasks, {GENOME_LENGTH} per task expected"
    )]
    GenomeLength {
        /// The batch.
        batch_id: u64,
        /// Values in `genomes`.
        values: usize,
        /// Tasks in the batch.
        tasks: usize,
    },
    /// Two tasks of the batch are the same individual's.
    #[error("batch {batch_id}: individual {index} appears twice")]
    DuplicateIndividual {
        /// The batch.
        batch_id: u64,
        /// The repeated index.
        index: u32,
    },
    /// A size of the setting is zero or beyond its limit.
    #[error("batch {batch_id}: {name} = {value} is outside 1..={max}")]
    OutOfRange {
        /// The batch.
        batch_id: u64,
        /// The field.
        name: &'static str,
        /// Its value.
        value: u32,
        /// Its limit.
        max: u32,
    },
    /// The worker already holds as many batches as it queues.
    #[error("batch {batch_id}: {waiting} batches already wait on this worker")]
    QueueFull {
        /// The batch.
        batch_id: u64,
        /// Batches waiting.
        waiting: usize,
    },
}

/// The setting of `batch` if the worker takes it on: every size within its
/// limit, [`GENOME_LENGTH`] genome values per task, each individual once.
pub fn admit(batch: &EvaluationBatch) -> Result<EvolutionSetting, BatchRejection> {
    let batch_id = batch.batch_id;
    let tasks = batch.tasks.len();
    if tasks > MAX_EPISODES {
        return Err(BatchRejection::TooManyEpisodes {
            batch_id,
            episodes: tasks,
        });
    }
    let values = batch.genomes.len();
    if tasks.checked_mul(GENOME_LENGTH) != Some(values) {
        return Err(BatchRejection::GenomeLength {
            batch_id,
            values,
            tasks,
        });
    }
    let limits = [
        ("team_size", batch.team_size, MAX_TEAM_SIZE),
        ("ticks", batch.ticks, MAX_TICKS),
        (
            "ticks_per_second",
            batch.ticks_per_second,
            MAX_TICKS_PER_SECOND,
        ),
        ("substeps", batch.substeps, MAX_SUBSTEPS),
    ];
    for (name, value, max) in limits {
        if !(1..=max).contains(&value) {
            return Err(BatchRejection::OutOfRange {
                batch_id,
                name,
                value,
                max,
            });
        }
    }
    let mut seen = BTreeSet::new();
    if let Some(task) = batch.tasks.iter().find(|t| !seen.insert(t.index)) {
        return Err(BatchRejection::DuplicateIndividual {
            batch_id,
            index: task.index,
        });
    }
    Ok(EvolutionSetting::of_batch(batch)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::Behaviour;
    use msgs::foraging_msgs::EpisodeTask;

    fn batch(tasks: u32) -> EvaluationBatch {
        let mut batch = EvaluationBatch {
            worker: "w".into(),
            batch_id: 3,
            genomes: vec![0.1; tasks as usize * GENOME_LENGTH],
            tasks: (0..tasks)
                .map(|index| EpisodeTask {
                    index,
                    seed: u64::from(index),
                })
                .collect(),
            ..EvaluationBatch::default()
        };
        EvolutionSetting {
            behaviour: Behaviour::Dropper,
            team_size: 2,
            simulation: simulation::episode::SimulationSetting::PAPER,
        }
        .write_into(&mut batch);
        batch
    }

    #[test]
    fn a_dispatchers_batch_is_taken() {
        let setting = admit(&batch(4)).unwrap();
        assert_eq!(
            (setting.behaviour, setting.team_size),
            (Behaviour::Dropper, 2)
        );
        // An empty batch is harmless.
        assert!(admit(&batch(0)).is_ok());
    }

    #[test]
    fn too_many_episodes_are_refused_before_anything_else() {
        let mut absurd = batch(0);
        absurd.tasks = vec![EpisodeTask { index: 0, seed: 0 }; MAX_EPISODES + 1];
        assert_eq!(
            admit(&absurd),
            Err(BatchRejection::TooManyEpisodes {
                batch_id: 3,
                episodes: MAX_EPISODES + 1
            })
        );
    }

    #[test]
    fn genomes_of_the_wrong_length_are_refused() {
        for values in [
            0,
            GENOME_LENGTH,
            2 * GENOME_LENGTH - 1,
            2 * GENOME_LENGTH + 1,
            4,
        ] {
            let mut wrong = batch(2);
            wrong.genomes.resize(values, 0.0);
            assert_eq!(
                admit(&wrong),
                Err(BatchRejection::GenomeLength {
                    batch_id: 3,
                    values,
                    tasks: 2
                }),
                "{values} values"
            );
        }
    }

    #[test]
    fn sizes_out_of_range_are_refused() {
        type Setter = fn(&mut EvaluationBatch, u32);
        let cases: [(&str, Setter); 4] = [
            ("team_size", |b, v| b.team_size = v),
            ("ticks", |b, v| b.ticks = v),
            ("ticks_per_second", |b, v| b.ticks_per_second = v),
            ("substeps", |b, v| b.substeps = v),
        ];
        for (name, set) in cases {
            for value in [0, u32::MAX] {
                let mut bad = batch(1);
                set(&mut bad, value);
                assert!(
                    matches!(
                        admit(&bad),
                        Err(BatchRejection::OutOfRange { name: n, value: v, .. }) if n == name && v == value
                    ),
                    "{name} = {value}"
                );
            }
        }
    }

    #[test]
    fn unknown_task_kinds_and_repeated_individuals_are_refused() {
        let mut unknown = batch(1);
        unknown.behaviour = "juggler".into();
        let refusal = admit(&unknown).unwrap_err();
        assert!(matches!(refusal, BatchRejection::Setting(_)));
        assert!(refusal.to_string().contains("juggler"), "{refusal}");
        let mut twice = batch(3);
        twice.tasks[2].index = 0;
        assert_eq!(
            admit(&twice),
            Err(BatchRejection::DuplicateIndividual {
                batch_id: 3,
                index: 0
            })
        );
    }
}
