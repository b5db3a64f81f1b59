//! [`RunKey`]: which evolutionary run, within an experiment.

use std::fmt;

use controller::Behaviour;
use serde::{Deserialize, Serialize};

/// One evolutionary run of an experiment: the behaviour evolved, the team size S*
/// it is evolved in, and its number (0-based) among the independent runs of that
/// behaviour and S* (MODEL.md §8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct RunKey {
    /// The behaviour evolved.
    pub behaviour: Behaviour,
    /// S*: robots in each evaluation episode, all sharing the genome.
    pub team_size: u32,
    /// The run's number, 0-based.
    pub run: u32,
}

impl RunKey {
    /// The name of the run's directory: `<behaviour>-s<S*>-run<r>`, e.g.
    /// `dropper-s2-run0`.
    pub fn dir_name(&self) -> String {
        format!("{}-s{}-run{}", self.behaviour, self.team_size, self.run)
    }
}

impl fmt::Display for RunKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} run {} (S* = {})",
            self.behaviour, self.run, self.team_size
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_reads_and_names_its_directory_as_behaviour_size_run() {
        let key = RunKey {
            behaviour: Behaviour::Collector,
            team_size: 3,
            run: 4,
        };
        assert_eq!(key.dir_name(), "collector-s3-run4");
        assert_eq!(key.to_string(), "collector run 4 (S* = 3)");
    }
}
