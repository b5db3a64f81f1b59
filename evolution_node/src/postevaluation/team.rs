//! A team on the full task: the networks of its robots and where they come from.

use controller_node::{Behaviour, Network};

use super::archive::{GenomeRef, RunArchive};
use super::error::PostEvaluationError;
use super::plan::TeamKey;
use super::selection::BestGenome;

/// The robots of one strategy's team for one budget and run, in robot order.
#[derive(Debug, Clone, PartialEq)]
pub struct Team {
    /// The genome of each robot (see [`Strategy::members`](super::Strategy::members)).
    pub members: Vec<GenomeRef>,
    /// Each robot's network, built from its member's genome.
    pub networks: Vec<Network>,
}

impl Team {
    /// Reads the genomes of `team` (S robots of a strategy, budget Ẽ, run) from
    /// `archive`, each distinct genome once; `best` says which generation's best
    /// genome the budget's generation Ẽ/n stands for.
    pub fn load(
        archive: &dyn RunArchive,
        team: TeamKey,
        best: BestGenome,
    ) -> Result<Self, PostEvaluationError> {
        let TeamKey {
            team_size,
            strategy,
            budget,
            run,
        } = team;
        let genome_error = |source| PostEvaluationError::Genome {
            strategy,
            team_size,
            budget,
            source,
        };
        let mut members = strategy.members(team_size, budget, run);
        if !best.is_generation() {
            for member in &mut members {
                let fitness = archive.best_fitness(&member.run).map_err(genome_error)?;
                member.generation = best.generation(member.generation, &fitness);
            }
        }
        let mut loaded: Vec<(GenomeRef, Network)> = Vec::new();
        let mut networks = Vec::with_capacity(members.len());
        for member in &members {
            let network = match loaded.iter().find(|(m, _)| m == member) {
                Some((_, network)) => network.clone(),
                None => {
                    let genome = archive.best_genome(member).map_err(genome_error)?;
                    let network = Network::new(&genome);
                    loaded.push((*member, network.clone()));
                    network
                }
            };
            networks.push(network);
        }
        Ok(Self { members, networks })
    }

    /// The controllers in the form the simulator takes them.
    pub fn controllers(&self) -> Vec<&Network> {
        self.networks.iter().collect()
    }

    /// Each robot's role: the behaviour its genome was evolved for.
    pub fn roles(&self) -> impl Iterator<Item = Behaviour> + '_ {
        self.members.iter().map(|m| m.run.behaviour)
    }
}
