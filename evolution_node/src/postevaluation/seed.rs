//! The seeds of the post-evaluation trials.

use crate::ea::splitmix64;

/// Domain tag of trial seeds; the EA's episode, variation and initial-population
/// streams use 1, 2 and 3 (`ea::seed`), so no trial reuses an evolution episode's seed.
const TRIAL_DOMAIN: u64 = 4;

/// The seed of trial `trial` (0-based) of run `run` for team size S = `team_size`:
/// a pure function of (experiment seed, S, run, trial), mixed as the EA's seeds are
/// (each word through SplitMix64, folded in order).
///
/// Neither the strategy nor the budget enters: trial k of run r starts from the
/// same initial conditions (robot poses, object positions, respawn draws) for the
/// generalists and the specialists (SPEC §9's paired initial conditions) and at
/// every budget, so that along a budget curve only the controllers change (common
/// random numbers), and a difference between budgets or strategies is never an
/// accident of the arenas drawn.
pub fn trial_seed(experiment_seed: u64, team_size: u32, run: u32, trial: u32) -> u64 {
    [
        TRIAL_DOMAIN,
        experiment_seed,
        u64::from(team_size),
        u64::from(run),
        u64::from(trial),
    ]
    .iter()
    .fold(0, |state, &word| splitmix64(state ^ splitmix64(word)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ea::episode_seed;
    use controller_node::Behaviour;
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
