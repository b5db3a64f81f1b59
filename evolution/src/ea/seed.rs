//! Seeds derived from identities: every evolution episode's, re-evaluation episode's
//! and post-evaluation trial's seed and every random stream of the EA is a pure
//! function of who it belongs to, never of thread or machine. Every seed domain is
//! here ([`Domain`]), so that no two purposes can share one.
//!
//! Hashing is SplitMix64 mixing (Steele, Lea & Flood, 2014), written here so that
//! the values can never change with a Rust release (std's `DefaultHasher` may).

use serde::{Deserialize, Serialize};

use controller::Behaviour;

use super::run_key::RunKey;

/// SplitMix64's increment, the golden ratio as a 64-bit fraction.
const GOLDEN_GAMMA: u64 = 0x9E37_79B9_7F4A_7C15;

/// Domain tags: seeds of different purposes never coincide for one identity.
#[derive(Clone, Copy)]
#[repr(u64)]
enum Domain {
    Episode = 1,
    Variation = 2,
    InitialPopulation = 3,
    /// The post-evaluation trials' ([`trial_seed`]).
    Trial = 4,
    Reevaluation = 5,
}

/// SplitMix64's output function: the generator's value for state `state`.
///
/// The sequence of a SplitMix64 generator started at `s` is
/// `splitmix64(s + γ)`, `splitmix64(s + 2γ)`, … where this function first adds γ.
pub const fn splitmix64(state: u64) -> u64 {
    let mut z = state.wrapping_add(GOLDEN_GAMMA);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A stable hash of a sequence of words: each word is mixed, then folded into the
/// running state and mixed again, so that order matters.
fn hash_words(words: &[u64]) -> u64 {
    words.iter().fold(0, |state, &word| fold_word(state, word))
}

/// One step of [`hash_words`]: `word` mixed into the running `state`.
const fn fold_word(state: u64, word: u64) -> u64 {
    splitmix64(state ^ splitmix64(word))
}

/// A behaviour's code in seed derivation. Part of the model: never renumber.
const fn behaviour_code(behaviour: Behaviour) -> u64 {
    match behaviour {
        Behaviour::Generalist => 0,
        Behaviour::Dropper => 1,
        Behaviour::Collector => 2,
    }
}

/// Who an evolutionary run is: its experiment's seed and which run of the
/// experiment it is (MODEL.md §8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct RunIdentity {
    /// The experiment's seed.
    pub experiment_seed: u64,
    /// The behaviour, S* and run number.
    #[serde(flatten)]
    pub key: RunKey,
}

impl RunIdentity {
    fn words(&self, domain: Domain) -> [u64; 5] {
        [
            domain as u64,
            self.experiment_seed,
            behaviour_code(self.key.behaviour),
            u64::from(self.key.team_size),
            u64::from(self.key.run),
        ]
    }

    /// The seed of the episode that evaluates individual `index` of `generation`
    /// (1-based, as MODEL.md §8 counts) in this run; see [`episode_seed`].
    pub fn episode_seed(&self, generation: u32, index: u32) -> u64 {
        self.seed_of(Domain::Episode, &[generation, index])
    }

    /// The hash of this run's words in `domain`, then the words of `tail`.
    fn seed_of(&self, domain: Domain, tail: &[u32]) -> u64 {
        let head = hash_words(&self.words(domain));
        tail.iter()
            .fold(head, |state, &word| fold_word(state, u64::from(word)))
    }

    /// The seed of the random stream that breeds generation `generation + 1` from
    /// generation `generation` (selection, crossover and mutation).
    pub fn variation_seed(&self, generation: u32) -> u64 {
        self.seed_of(Domain::Variation, &[generation])
    }

    /// The seed of episode `episode` (0-based) of the re-evaluation of `generation`'s
    /// best genome on fresh seeds (`runs::reevaluation`): never the seed of an
    /// evolution episode or a post-evaluation trial.
    pub fn reevaluation_seed(&self, generation: u32, episode: u32) -> u64 {
        self.seed_of(Domain::Reevaluation, &[generation, episode])
    }

    /// The seed of the random stream that draws the initial population (generation 1).
    pub fn initial_population_seed(&self) -> u64 {
        self.seed_of(Domain::InitialPopulation, &[])
    }
}

/// The seed of one evaluation episode, a pure function of the episode's identity:
/// the experiment's seed, the behaviour, S*, the run (0-based), the generation
/// (1-based) and the individual's index in the population (0-based).
///
/// The value is part of the model (changing the hash changes every result); it
/// depends on no thread, worker or platform, so an episode run anywhere is the same.
pub fn episode_seed(
    experiment_seed: u64,
    behaviour: Behaviour,
    team_size: u32,
    run: u32,
    generation: u32,
    index: u32,
) -> u64 {
    RunIdentity {
        experiment_seed,
        key: RunKey {
            behaviour,
            team_size,
            run,
        },
    }
    .episode_seed(generation, index)
}

/// The seed of post-evaluation trial `trial` (0-based) of run `run` for team size S = `team_size`:
/// a pure function of (experiment seed, S, run, trial), mixed as the EA's seeds are
/// (each word through SplitMix64, folded in order).
///
/// Neither the strategy nor the budget enters: trial k of run r starts from the
/// same initial conditions (robot poses, object positions, respawn draws) for the
/// generalists and the specialists (MODEL.md §9's paired initial conditions) and at
/// every budget, so that along a budget curve only the controllers change (common
/// random numbers), and a difference between budgets or strategies is never an
/// accident of the arenas drawn.
pub fn trial_seed(experiment_seed: u64, team_size: u32, run: u32, trial: u32) -> u64 {
    hash_words(&[
        Domain::Trial as u64,
        experiment_seed,
        u64::from(team_size),
        u64::from(run),
        u64::from(trial),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn splitmix64_matches_the_reference_sequence() {
        // Reference outputs of SplitMix64 seeded with 0 (Vigna's splitmix64.c):
        // states γ, 2γ, 3γ after the first three increments.
        assert_eq!(splitmix64(0), 0xE220_A839_7B1D_CDAF);
        assert_eq!(splitmix64(GOLDEN_GAMMA), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(
            splitmix64(GOLDEN_GAMMA.wrapping_mul(2)),
            0x06C4_5D18_8009_454F
        );
    }

    #[test]
    fn hash_of_one_word_is_two_mixes() {
        // hash([w]) = splitmix64(0 ^ splitmix64(w)); with w = γ·k − γ the inner mix
        // is the reference value for state γ·(k−1), e.g. w = 0 → 0xE220A8397B1DCDAF.
        assert_eq!(hash_words(&[0]), splitmix64(0xE220_A839_7B1D_CDAF));
        assert_eq!(hash_words(&[]), 0);
    }

    #[test]
    fn episode_seed_is_pinned() {
        // Words (domain 1, seed 42, dropper 1, S* 3, run 1, generation 7, index 95)
        // folded by an independent Python transcription of `hash_words`. A change
        // here changes every episode of every experiment.
        let seed = episode_seed(42, Behaviour::Dropper, 3, 1, 7, 95);
        assert_eq!(seed, 0x62E9_220C_757B_2B30);
    }

    #[test]
    fn domains_do_not_collide() {
        let id = RunIdentity {
            experiment_seed: 1,
            key: RunKey {
                behaviour: Behaviour::Generalist,
                team_size: 2,
                run: 0,
            },
        };
        let seeds = [
            id.episode_seed(1, 0),
            id.variation_seed(1),
            id.initial_population_seed(),
        ];
        assert_ne!(seeds[0], seeds[1]);
        assert_ne!(seeds[1], seeds[2]);
        assert_ne!(seeds[0], seeds[2]);
    }

    fn behaviour() -> impl Strategy<Value = Behaviour> {
        prop_oneof![
            Just(Behaviour::Generalist),
            Just(Behaviour::Dropper),
            Just(Behaviour::Collector)
        ]
    }

    proptest! {
        #[test]
        fn changing_any_part_of_the_identity_changes_the_seed(
            seed in any::<u64>(), b in behaviour(), s in 1u32..9, r in 0u32..5,
            g in 1u32..5000, i in 0u32..96, which in 0usize..6, delta in 1u32..1000,
        ) {
            let base = episode_seed(seed, b, s, r, g, i);
            let other = match which {
                0 => episode_seed(seed.wrapping_add(u64::from(delta)), b, s, r, g, i),
                1 => {
                    let b2 = match b {
                        Behaviour::Generalist => Behaviour::Dropper,
                        Behaviour::Dropper => Behaviour::Collector,
                        Behaviour::Collector => Behaviour::Generalist,
                    };
                    episode_seed(seed, b2, s, r, g, i)
                }
                2 => episode_seed(seed, b, s + delta, r, g, i),
                3 => episode_seed(seed, b, s, r + delta, g, i),
                4 => episode_seed(seed, b, s, r, g + delta, i),
                _ => episode_seed(seed, b, s, r, g, i + delta),
            };
            prop_assert_ne!(base, other);
        }
    }
}

#[cfg(test)]
mod trial_seed_tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn trial_seed_is_pinned() {
        // Words (domain 4, seed 2026, S 2, run 0, trial 0) folded by an independent
        // Python transcription of SplitMix64 and the fold:
        //   state = 0; for w in words: state = sm(state ^ sm(w))
        // A change here changes every post-evaluation trial.
        assert_eq!(trial_seed(2026, 2, 0, 0), 0x58A6_ADCC_E04B_38D3);
    }

    proptest! {
        #[test]
        fn every_part_of_the_identity_changes_the_seed(
            seed in any::<u64>(), s in 1u32..9, r in 0u32..5, k in 0u32..20,
            which in 0usize..4, delta in 1u32..100,
        ) {
            let base = trial_seed(seed, s, r, k);
            let other = match which {
                0 => trial_seed(seed.wrapping_add(u64::from(delta)), s, r, k),
                1 => trial_seed(seed, s + delta, r, k),
                2 => trial_seed(seed, s, r + delta, k),
                _ => trial_seed(seed, s, r, k + delta),
            };
            prop_assert_ne!(base, other);
        }

        #[test]
        fn trial_seeds_are_not_evolution_episode_seeds(
            seed in any::<u64>(), s in 1u32..9, r in 0u32..5, k in 0u32..96,
        ) {
            // Generation 1, individual k of the generalist run: same numbers, other domain.
            prop_assert_ne!(
                trial_seed(seed, s, r, k),
                episode_seed(seed, Behaviour::Generalist, s, r, 1, k)
            );
        }
    }
}
