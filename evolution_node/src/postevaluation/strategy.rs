//! The two strategies compared, and which best genomes make up a team of each.

use std::fmt;

use clap::ValueEnum;
use controller_node::Behaviour;
use serde::{Deserialize, Serialize};

use super::archive::{GenomeRef, RunKey};

/// A way of solving the full task with S robots (MODEL.md §9).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize, ValueEnum,
)]
#[serde(rename_all = "lowercase")]
pub enum Strategy {
    /// S robots sharing the generalist genome evolved with S* = S (n = 1 subtask).
    Generalist,
    /// S/2 droppers then S/2 collectors, each evolved with S* = S/2 (n = 2 subtasks).
    Specialist,
}

impl Strategy {
    /// Both strategies, in the order the trial table lists them.
    pub const ALL: [Strategy; 2] = [Self::Generalist, Self::Specialist];

    /// The lowercase name used in tables and file names.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Generalist => "generalist",
            Self::Specialist => "specialist",
        }
    }

    /// The strategy whose teams `behaviour` is evolved for.
    pub const fn of(behaviour: Behaviour) -> Self {
        match behaviour {
            Behaviour::Generalist => Self::Generalist,
            Behaviour::Dropper | Behaviour::Collector => Self::Specialist,
        }
    }

    /// S* = S/n: the robots each behaviour of the strategy is evolved with, for a
    /// team of S robots (MODEL.md §9).
    pub const fn evolved_team_size(self, team_size: u32) -> u32 {
        team_size / self.subtasks()
    }

    /// n, the subtasks the strategy evolves separately: a budget of Ẽ evaluations
    /// buys each of them Ẽ/n generations (MODEL.md §9).
    pub const fn subtasks(self) -> u32 {
        match self {
            Self::Generalist => 1,
            Self::Specialist => 2,
        }
    }

    /// The genome of every robot of the strategy's team of `team_size` robots for
    /// `budget` from evolutionary run `run`, in robot order: for generalists, the best
    /// genome of generation Ẽ of the generalist run with S* = S; for specialists, the
    /// best dropper of generation Ẽ/2 of the dropper run with S* = S/2 for the first
    /// S/2 robots, then the best collector of generation Ẽ/2 of the collector run with
    /// S* = S/2 (the same run number: "in the order of the evolutionary runs").
    ///
    /// `team_size` must be even for specialists and `budget` divisible by n, as a
    /// validated [`Experiment`](crate::experiment::Experiment) guarantees.
    pub fn members(self, team_size: u32, budget: u32, run: u32) -> Vec<GenomeRef> {
        let generation = budget / self.subtasks();
        let evolved_with = self.evolved_team_size(team_size);
        let member = |behaviour| GenomeRef {
            run: RunKey {
                behaviour,
                team_size: evolved_with,
                run,
            },
            generation,
        };
        match self {
            Self::Generalist => {
                vec![member(Behaviour::Generalist); team_size as usize]
            }
            Self::Specialist => Behaviour::specialist_team(team_size as usize)
                .map(member)
                .collect(),
        }
    }
}

impl fmt::Display for Strategy {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_behaviour_belongs_to_one_strategy_evolved_with_s_over_n() {
        assert_eq!(Strategy::of(Behaviour::Generalist), Strategy::Generalist);
        assert_eq!(Strategy::of(Behaviour::Dropper), Strategy::Specialist);
        assert_eq!(Strategy::of(Behaviour::Collector), Strategy::Specialist);
        assert_eq!(Strategy::Generalist.evolved_team_size(6), 6);
        assert_eq!(Strategy::Specialist.evolved_team_size(6), 3);
    }

    #[test]
    fn generalists_use_generation_budget_of_their_own_team_size() {
        let members = Strategy::Generalist.members(4, 300, 2);
        assert_eq!(members.len(), 4);
        for member in members {
            assert_eq!(member.run.behaviour, Behaviour::Generalist);
            assert_eq!((member.run.team_size, member.run.run), (4, 2));
            assert_eq!(member.generation, 300);
        }
    }

    #[test]
    fn specialists_are_half_droppers_then_half_collectors_at_half_the_budget() {
        // S = 6, Ẽ = 100: 3 droppers then 3 collectors, each S* = 3, generation 50.
        let members = Strategy::Specialist.members(6, 100, 1);
        let behaviours: Vec<Behaviour> = members.iter().map(|m| m.run.behaviour).collect();
        assert_eq!(
            behaviours,
            [
                Behaviour::Dropper,
                Behaviour::Dropper,
                Behaviour::Dropper,
                Behaviour::Collector,
                Behaviour::Collector,
                Behaviour::Collector
            ]
        );
        for member in members {
            assert_eq!((member.run.team_size, member.run.run), (3, 1));
            assert_eq!(member.generation, 50);
        }
    }
}
