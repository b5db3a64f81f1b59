//! [`EvolutionSetting`] and its [`fitness`](EvolutionSetting::fitness): what an
//! episode of evolution scores (MODEL.md §7), the one definition the evolution node's
//! in-process evaluator and every `sim_node` worker share, so an episode gives the same
//! fitness wherever it runs.

use controller::{Behaviour, GenomeError, Network};
use thiserror::Error;

use super::runner::run_episode;
use super::scenario::Scenario;
use super::setting::SimulationSetting;
use super::stepper::EpisodeError;

/// The setting of every episode of one evolutionary run (MODEL.md §5, §7): the behaviour
/// evolved, the team size S* and how each episode is simulated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EvolutionSetting {
    /// The behaviour evolved: it fixes the initial and goal areas.
    pub behaviour: Behaviour,
    /// Robots per team, S*; all share the individual's genome.
    pub team_size: u32,
    /// How each episode is simulated. A batch message carries its tick rate, episode
    /// length and sub-steps, not the model's open choices: a worker always simulates
    /// the default choices, and the evolution node refuses DDS workers for any other
    /// reading.
    pub simulation: SimulationSetting,
}

/// Why an episode's fitness could not be measured.
#[derive(Debug, Error)]
pub enum FitnessError {
    /// The genome is not a network's.
    #[error("bad genome")]
    Genome(#[from] GenomeError),
    /// The simulation failed.
    #[error("episode failed")]
    Episode(#[from] EpisodeError),
}

impl EvolutionSetting {
    /// The scenario of every episode: the behaviour's areas (MODEL.md §7), `team_size`
    /// robots, simulated as `simulation` says.
    pub fn scenario(&self) -> Scenario {
        Scenario::new(self.behaviour, self.team_size as usize, &self.simulation)
    }

    /// The fitness of `genome` in the episode of `seed` (MODEL.md §7): the deliveries to
    /// the behaviour's goal area of a team of `team_size` robots all controlled by it.
    pub fn fitness(&self, seed: u64, genome: &[f64]) -> Result<f64, FitnessError> {
        let network = Network::from_genes(genome)?;
        let controllers = vec![&network; self.team_size as usize];
        let result = run_episode(&self.scenario(), seed, &controllers)?;
        Ok(f64::from(result.deliveries))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::arena::Area;

    fn setting() -> EvolutionSetting {
        EvolutionSetting {
            behaviour: Behaviour::Collector,
            team_size: 2,
            simulation: SimulationSetting::new(8, 20, 3),
        }
    }

    #[test]
    fn scenario_has_the_behaviours_areas_and_the_settings_sizes() {
        let scenario = setting().scenario();
        assert_eq!(scenario.initial_area, Area::Cache);
        assert_eq!(scenario.goal_area, Area::Target);
        assert_eq!(scenario.robots, 2);
        assert_eq!(scenario.setting.ticks, 20);
        assert_eq!(scenario.setting.physics.substeps, 3);
        assert_eq!(scenario.tick_seconds(), 0.125);
    }

    #[test]
    fn fitness_is_the_deliveries_of_the_homogeneous_team() {
        let genome = vec![0.1; controller::genome::GENOME_LENGTH];
        let network = Network::from_genes(&genome).unwrap();
        let expected = run_episode(&setting().scenario(), 77, &[&network, &network])
            .unwrap()
            .deliveries;
        assert_eq!(setting().fitness(77, &genome).unwrap(), f64::from(expected));
        assert!(matches!(
            setting().fitness(77, &genome[1..]),
            Err(FitnessError::Genome(_))
        ));
    }
}
