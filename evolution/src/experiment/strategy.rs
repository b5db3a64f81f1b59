//! [`Strategy`]: the two ways of solving the full task that post-evaluation compares
//! (MODEL.md §9), and what each needs evolved.

use std::fmt;

use controller::Behaviour;
use serde::{Deserialize, Serialize};

/// A way of solving the full task with S robots (MODEL.md §9). Which best genomes make
/// up its team is the post-evaluation's (`postevaluation::members`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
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
}
