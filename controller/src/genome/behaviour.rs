//! The three behaviours the paper evolves (MODEL.md §7).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A behaviour a genome is evolved for (MODEL.md §7). Written in files and on command
/// lines by its lowercase name: `generalist`, `dropper`, `collector`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Behaviour {
    /// Does the whole task: objects start in the source, the goal is the target.
    Generalist,
    /// First subtask: objects start in the source, the goal is the cache.
    Dropper,
    /// Second subtask: objects start in the cache, the goal is the target.
    Collector,
}

impl Behaviour {
    /// All behaviours, in the paper's order.
    pub const ALL: [Behaviour; 3] = [Self::Generalist, Self::Dropper, Self::Collector];

    /// The lowercase name used in files, topics and command lines.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Generalist => "generalist",
            Self::Dropper => "dropper",
            Self::Collector => "collector",
        }
    }
}

impl Behaviour {
    /// The role of each robot of a specialist team of `robots` robots, in robot
    /// order: the first S/2 are droppers, the other S/2 collectors (MODEL.md §9).
    /// Every team of specialists — post-evaluation, `foraging-episode`,
    /// `evolution_node extract-team` — is laid out by this one rule.
    pub fn specialist_team(robots: usize) -> impl Iterator<Item = Behaviour> {
        (0..robots).map(move |robot| {
            if robot < robots / 2 {
                Self::Dropper
            } else {
                Self::Collector
            }
        })
    }
}

impl fmt::Display for Behaviour {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A string that names no behaviour.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unknown behaviour {input:?}: expected generalist, dropper or collector")]
pub struct ParseBehaviourError {
    /// The string that was given.
    pub input: String,
}

impl FromStr for Behaviour {
    type Err = ParseBehaviourError;

    /// Parses a lowercase behaviour name, exactly as [`Behaviour::name`] writes it.
    fn from_str(input: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|behaviour| behaviour.name() == input)
            .ok_or_else(|| ParseBehaviourError {
                input: input.to_owned(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_specialist_team_is_droppers_then_as_many_collectors() {
        use Behaviour::{Collector, Dropper};
        let team = |s| Behaviour::specialist_team(s).collect::<Vec<_>>();
        assert_eq!(team(2), [Dropper, Collector]);
        assert_eq!(
            team(6),
            [Dropper, Dropper, Dropper, Collector, Collector, Collector]
        );
        assert!(team(0).is_empty());
    }

    #[test]
    fn names_round_trip_through_display_from_str_and_serde() {
        for (behaviour, name) in
            Behaviour::ALL
                .into_iter()
                .zip(["generalist", "dropper", "collector"])
        {
            assert_eq!(behaviour.to_string(), name);
            assert_eq!(name.parse::<Behaviour>(), Ok(behaviour));
            let json = serde_json::to_string(&behaviour).unwrap();
            assert_eq!(json, format!("\"{name}\""));
            assert_eq!(serde_json::from_str::<Behaviour>(&json).unwrap(), behaviour);
        }
    }

    #[test]
    fn unknown_or_capitalised_names_are_rejected() {
        let error = "Dropper".parse::<Behaviour>().unwrap_err();
        assert_eq!(
            error.to_string(),
            "unknown behaviour \"Dropper\": expected generalist, dropper or collector"
        );
        assert!("forager".parse::<Behaviour>().is_err());
        assert!(serde_json::from_str::<Behaviour>("\"forager\"").is_err());
    }
}
