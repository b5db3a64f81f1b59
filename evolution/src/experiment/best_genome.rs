//! [`BestGenome`]: which genome of a run stands for a budget Ẽ — the paper's "best
//! evolved genome of the generation Ẽ/n", read two ways.

use serde::{Deserialize, Serialize};

/// Which genome of an evolutionary run a budget buys, given the generation g = Ẽ/n it
/// reaches (docs/MODEL.md §9).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BestGenome {
    /// The best genome of generation g itself (the default; MODEL.md §9's reading).
    #[default]
    Generation,
    /// The best genome of the generations 1 … g: of the generation whose logged best
    /// fitness is the highest, ties going to the earliest such generation (a later
    /// generation replaces it only when strictly better, as DEAP's `HallOfFame(1)`);
    /// within a generation, its best genome as logged (ties to the lowest index).
    SoFar,
}

impl BestGenome {
    /// Whether this is the default reading ([`BestGenome::Generation`]).
    pub fn is_generation(&self) -> bool {
        *self == BestGenome::Generation
    }

    /// The name used in experiment files.
    pub const fn name(self) -> &'static str {
        match self {
            BestGenome::Generation => "generation",
            BestGenome::SoFar => "so_far",
        }
    }

    /// The generation whose best genome stands for generation `generation` of a run
    /// whose logged best fitness is `best_fitness` (element i: generation i + 1).
    /// Generation 0 or one beyond the log is returned unchanged, for the archive to
    /// report as missing.
    pub fn generation(self, generation: u32, best_fitness: &[f64]) -> u32 {
        match self {
            BestGenome::Generation => generation,
            BestGenome::SoFar if generation == 0 || generation as usize > best_fitness.len() => {
                generation
            }
            BestGenome::SoFar => {
                let mut best = 1;
                for g in 2..=generation {
                    if best_fitness[g as usize - 1] > best_fitness[best as usize - 1] {
                        best = g;
                    }
                }
                best
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generation_is_the_generation_itself() {
        let fitness = [3.0, 9.0, 1.0];
        for g in 1..=3 {
            assert_eq!(BestGenome::Generation.generation(g, &fitness), g);
        }
    }

    #[test]
    fn so_far_is_the_best_logged_generation_up_to_it_ties_to_the_earliest() {
        // Generation:   1    2    3    4    5    6
        let fitness = [2.0, 5.0, 4.0, 5.0, 7.0, 1.0];
        let so_far: Vec<u32> = (1..=6)
            .map(|g| BestGenome::SoFar.generation(g, &fitness))
            .collect();
        // 4 ties with 2 (5.0): 2 stays; 5 is strictly better; 6 is worse.
        assert_eq!(so_far, [1, 2, 2, 2, 5, 5]);
        // All equal: always generation 1.
        assert_eq!(BestGenome::SoFar.generation(4, &[1.0; 4]), 1);
        // Beyond the log: unchanged, so the archive names the missing generation.
        assert_eq!(BestGenome::SoFar.generation(9, &fitness), 9);
    }
}
