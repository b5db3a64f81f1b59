//! A team on the full task: the networks of its robots and where they come from.

use controller::{Behaviour, Network};

use super::archive::{ArchiveError, GenomeRef, RunArchive};
use super::error::PostEvaluationError;
use super::members::members;
use super::plan::TeamKey;
use evolution::experiment::BestGenome;

/// The error of a genome of `team` that could not be read.
fn genome_error(team: TeamKey) -> impl Fn(ArchiveError) -> PostEvaluationError {
    move |source| PostEvaluationError::Genome {
        strategy: team.strategy,
        team_size: team.team_size,
        budget: team.budget,
        source,
    }
}

/// The robots of one strategy's team for one budget and run, in robot order.
#[derive(Debug, Clone, PartialEq)]
pub struct Team {
    /// The genome of each robot (see [`members`](super::members)).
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
        let members = Self::members(archive, team, best)?;
        let mut loaded: Vec<(GenomeRef, Network)> = Vec::new();
        let mut networks = Vec::with_capacity(members.len());
        for member in &members {
            let network = match loaded.iter().find(|(m, _)| m == member) {
                Some((_, network)) => network.clone(),
                None => {
                    let genome = archive.best_genome(member).map_err(genome_error(team))?;
                    let network = Network::new(&genome);
                    loaded.push((*member, network.clone()));
                    network
                }
            };
            networks.push(network);
        }
        Ok(Self { members, networks })
    }

    /// Which genome each robot of `team` runs, in robot order: the strategy's
    /// members, with the generation that `best` reads generation Ẽ/n as.
    pub fn members(
        archive: &dyn RunArchive,
        team: TeamKey,
        best: BestGenome,
    ) -> Result<Vec<GenomeRef>, PostEvaluationError> {
        let mut members = members(team.strategy, team.team_size, team.budget, team.run);
        if !best.is_generation() {
            for member in &mut members {
                let fitness = archive
                    .best_fitness(&member.run)
                    .map_err(genome_error(team))?;
                member.generation = best.generation(member.generation, &fitness);
            }
        }
        Ok(members)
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
