//! Which best genomes make up a team of each [`Strategy`]: [`members`].

use controller::Behaviour;

use super::archive::{GenomeRef, RunKey};
use evolution::experiment::Strategy;

/// The genome of every robot of `strategy`'s team of `team_size` robots for
/// `budget` from evolutionary run `run`, in robot order: for generalists, the best
/// genome of generation Ẽ of the generalist run with S* = S; for specialists, the
/// best dropper of generation Ẽ/2 of the dropper run with S* = S/2 for the first
/// S/2 robots, then the best collector of generation Ẽ/2 of the collector run with
/// S* = S/2 (the same run number: "in the order of the evolutionary runs").
///
/// `team_size` must be even for specialists and `budget` divisible by n, as a
/// validated [`Experiment`](evolution::experiment::Experiment) guarantees.
pub fn members(strategy: Strategy, team_size: u32, budget: u32, run: u32) -> Vec<GenomeRef> {
    let generation = budget / strategy.subtasks();
    let evolved_with = strategy.evolved_team_size(team_size);
    let member = |behaviour| GenomeRef {
        run: RunKey {
            behaviour,
            team_size: evolved_with,
            run,
        },
        generation,
    };
    match strategy {
        Strategy::Generalist => {
            vec![member(Behaviour::Generalist); team_size as usize]
        }
        Strategy::Specialist => Behaviour::specialist_team(team_size as usize)
            .map(member)
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generalists_use_generation_budget_of_their_own_team_size() {
        let members = members(Strategy::Generalist, 4, 300, 2);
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
        let members = members(Strategy::Specialist, 6, 100, 1);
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
