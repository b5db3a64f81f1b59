//! The variation operators of MODEL.md §8, as DEAP's `selTournament`, `cxOnePoint`,
//! `mutGaussian` and `varAnd` draw them: the same draws, in the same order.

use super::params::EaParams;
use super::random::Stream;

/// `count` tournaments of `tournament_size` aspirants drawn uniformly with
/// replacement from `fitness`; each winner is the fittest aspirant, ties going to
/// the lowest index. Returns the winners' indices.
pub(crate) fn select_tournament(
    fitness: &[f64],
    count: usize,
    tournament_size: usize,
    stream: &mut Stream,
) -> Vec<usize> {
    let n = fitness.len() as u64;
    (0..count)
        .map(|_| {
            let mut winner = stream.below(n) as usize;
            for _ in 1..tournament_size {
                let aspirant = stream.below(n) as usize;
                let fitter = fitness[aspirant] > fitness[winner];
                let tie_to_lower = fitness[aspirant] == fitness[winner] && aspirant < winner;
                if fitter || tie_to_lower {
                    winner = aspirant;
                }
            }
            winner
        })
        .collect()
}

/// One-point crossover: a cut `c` uniform in [1, len − 1], genes from `c` on
/// swapped between `a` and `b` (equal lengths, at least 2).
pub(crate) fn crossover_one_point(a: &mut [f64], b: &mut [f64], stream: &mut Stream) {
    debug_assert!(a.len() == b.len() && a.len() >= 2);
    let cut = 1 + stream.below(a.len() as u64 - 1) as usize;
    a[cut..].swap_with_slice(&mut b[cut..]);
}

/// Gaussian mutation: each gene in turn, with probability `probability`, gains a
/// draw of N(0, sigma²). No clamping.
pub(crate) fn mutate_gaussian(
    genome: &mut [f64],
    probability: f64,
    sigma: f64,
    stream: &mut Stream,
) {
    for gene in genome {
        if stream.unit() < probability {
            *gene += stream.normal(0.0, sigma);
        }
    }
}

/// DEAP's `varAnd` on the selected copies: first every pair (0, 1), (2, 3), …
/// crosses over with the crossover probability (an odd last individual is left
/// alone), then each individual in turn is mutated with the individual mutation
/// probability p: when p < 1 one uniform u is drawn before its genes' draws and it is
/// mutated if u < p; p = 1 (the default) mutates every individual without that draw,
/// so runs of the default keep their random streams.
pub(crate) fn vary(offspring: &mut [Vec<f64>], params: &EaParams, stream: &mut Stream) {
    for pair in offspring.chunks_exact_mut(2) {
        if stream.unit() < params.crossover_probability {
            let (first, second) = pair.split_at_mut(1);
            crossover_one_point(&mut first[0], &mut second[0], stream);
        }
    }
    let every = params.individual_mutation_probability >= 1.0;
    for genome in offspring {
        if !every && stream.unit() >= params.individual_mutation_probability {
            continue;
        }
        mutate_gaussian(
            genome,
            params.mutation_probability,
            params.mutation_sigma,
            stream,
        );
    }
}

/// One generation's breeding: tournament selection of a full population, copies,
/// then [`vary`]. The parents are untouched.
pub(crate) fn breed(
    parents: &[Vec<f64>],
    fitness: &[f64],
    params: &EaParams,
    stream: &mut Stream,
) -> Vec<Vec<f64>> {
    let winners = select_tournament(
        fitness,
        parents.len(),
        params.tournament_size as usize,
        stream,
    );
    let mut offspring: Vec<Vec<f64>> = winners.iter().map(|&i| parents[i].clone()).collect();
    vary(&mut offspring, params, stream);
    offspring
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The same draws a fresh stream of `seed` will make, replayed by hand.
    fn replay(seed: u64) -> Stream {
        Stream::new(seed)
    }

    #[test]
    fn tournament_winner_is_the_fittest_aspirant_of_the_same_draws() {
        // Replay the stream: draw the 5 aspirants of each of 4 tournaments and pick
        // the maximum by hand (fitness values are distinct, so no ties).
        let fitness: [f64; 7] = [3.0, 9.0, 1.0, 7.0, 5.0, 8.0, 2.0];
        let mut by_hand = replay(21);
        let expected: Vec<usize> = (0..4)
            .map(|_| {
                let aspirants: Vec<usize> = (0..5).map(|_| by_hand.below(7) as usize).collect();
                *aspirants
                    .iter()
                    .max_by(|&&x, &&y| fitness[x].total_cmp(&fitness[y]))
                    .unwrap()
            })
            .collect();
        let winners = select_tournament(&fitness, 4, 5, &mut replay(21));
        assert_eq!(winners, expected);
    }

    #[test]
    fn tournament_ties_go_to_the_lowest_index() {
        // All equal: every winner is the smallest index among its aspirants.
        let fitness = [1.0; 10];
        let mut by_hand = replay(8);
        let expected: Vec<usize> = (0..50)
            .map(|_| (0..5).map(|_| by_hand.below(10) as usize).min().unwrap())
            .collect();
        assert_eq!(select_tournament(&fitness, 50, 5, &mut replay(8)), expected);
        // Two tied maxima at 2 and 5, the rest lower: whenever both are aspirants, 2 wins.
        let fitness = [0.0, 0.0, 4.0, 0.0, 0.0, 4.0];
        let mut by_hand = replay(9);
        for winner in select_tournament(&fitness, 200, 5, &mut replay(9)) {
            let aspirants: Vec<usize> = (0..5).map(|_| by_hand.below(6) as usize).collect();
            let expected = if aspirants.contains(&2) {
                2
            } else if aspirants.contains(&5) {
                5
            } else {
                *aspirants.iter().min().unwrap()
            };
            assert_eq!(winner, expected, "aspirants {aspirants:?}");
        }
    }

    #[test]
    fn tournament_of_one_is_uniform_sampling() {
        let fitness = [5.0, 1.0, 3.0];
        let mut by_hand = replay(2);
        let expected: Vec<usize> = (0..20).map(|_| by_hand.below(3) as usize).collect();
        assert_eq!(select_tournament(&fitness, 20, 1, &mut replay(2)), expected);
    }

    #[test]
    fn crossover_swaps_the_tails_at_the_drawn_cut() {
        // len 6 → cut = 1 + below(5); a = 0..6, b = 10..16; tails from the cut swapped.
        let cut = 1 + replay(4).below(5) as usize;
        let mut a: Vec<f64> = (0..6).map(f64::from).collect();
        let mut b: Vec<f64> = (10..16).map(f64::from).collect();
        crossover_one_point(&mut a, &mut b, &mut replay(4));
        for i in 0..6 {
            let (ea, eb) = if i < cut { (i, 10 + i) } else { (10 + i, i) };
            assert_eq!((a[i], b[i]), (ea as f64, eb as f64), "gene {i}, cut {cut}");
        }
    }

    #[test]
    fn crossover_of_two_genes_always_cuts_at_one() {
        // The only cut in [1, 1] is 1: [a0, b1] and [b0, a1].
        for seed in 0..20 {
            let (mut a, mut b) = (vec![1.0, 2.0], vec![3.0, 4.0]);
            crossover_one_point(&mut a, &mut b, &mut replay(seed));
            assert_eq!((a, b), (vec![1.0, 4.0], vec![3.0, 2.0]));
        }
    }

    #[test]
    fn crossover_cut_covers_1_to_505_and_nothing_else() {
        // Recover the cut as the first index whose gene came from the other parent.
        let mut stream = replay(13);
        let mut seen = [false; 506];
        for _ in 0..20_000 {
            let mut a = vec![0.0; 506];
            let mut b = vec![1.0; 506];
            crossover_one_point(&mut a, &mut b, &mut stream);
            let cut = a.iter().position(|&g| g == 1.0).unwrap();
            assert!(a[cut..].iter().all(|&g| g == 1.0) && b[cut..].iter().all(|&g| g == 0.0));
            seen[cut] = true;
        }
        // Each of 505 cuts has probability 1/505; missing one in 20 000 draws has
        // probability ≈ 505·e^(−39.6), negligible.
        assert!(!seen[0]);
        assert!(seen[1..].iter().all(|&s| s));
    }

    #[test]
    fn mutation_replays_its_draws() {
        // Per gene: one uniform; when below p, one normal. Replayed by hand.
        let mut by_hand = replay(17);
        let original = [0.5, -0.5, 0.25, 0.0, 1.0, -1.0, 0.75, 0.125];
        let expected: Vec<f64> = original
            .iter()
            .map(|&g| {
                if by_hand.unit() < 0.2 {
                    g + by_hand.normal(0.0, 0.2)
                } else {
                    g
                }
            })
            .collect();
        let mut genome = original.to_vec();
        mutate_gaussian(&mut genome, 0.2, 0.2, &mut replay(17));
        assert_eq!(genome, expected);
    }

    #[test]
    fn mutation_rate_is_the_gene_probability() {
        // 96 × 506 = 48 576 genes at p = 0.2: mutated count ~ Binomial, mean 9715.2,
        // sd ≈ 88.2; ±5 sd = ±441. A mutated gene changes unless N(0, σ) draws 0.
        let mut stream = replay(99);
        let mut changed = 0;
        for _ in 0..96 {
            let mut genome = vec![0.0; 506];
            mutate_gaussian(&mut genome, 0.2, 0.2, &mut stream);
            changed += genome.iter().filter(|&&g| g != 0.0).count();
        }
        assert!((9_274..=10_157).contains(&changed), "{changed}");
    }

    #[test]
    fn vary_crosses_all_pairs_before_mutating() {
        // With mutation off, vary = for each pair, one uniform then maybe a cut.
        let params = EaParams {
            mutation_probability: 0.0,
            crossover_probability: 0.5,
            genome_length: 4,
            ..EaParams::default()
        };
        // Parent i is [i, i, i, i]: crossing pair (a, b) at cut c gives
        // [a; c] ++ [b; 4 − c] and [b; c] ++ [a; 4 − c].
        let parents: Vec<Vec<f64>> = (0..5).map(|i| vec![f64::from(i); 4]).collect();
        let mut expected = parents.clone();
        let mut by_hand = replay(31);
        for (a, b) in [(0.0, 1.0), (2.0, 3.0)] {
            if by_hand.unit() < 0.5 {
                let cut = 1 + by_hand.below(3) as usize;
                let child =
                    |head, tail| (0..4).map(|g| if g < cut { head } else { tail }).collect();
                expected[a as usize] = child(a, b);
                expected[b as usize] = child(b, a);
            }
        }
        let mut offspring = parents.clone();
        vary(&mut offspring, &params, &mut replay(31));
        assert_eq!(offspring, expected);
        assert_eq!(offspring[4], parents[4], "the odd one out is never crossed");
    }

    #[test]
    fn vary_with_nothing_to_do_still_consumes_the_same_draws() {
        // crossover 0, mutation 0: genomes unchanged, and one uniform per pair and
        // per gene was drawn (2 pairs + 4 × 3 genes = 14), as DEAP does.
        let params = EaParams {
            mutation_probability: 0.0,
            crossover_probability: 0.0,
            genome_length: 3,
            ..EaParams::default()
        };
        let mut offspring: Vec<Vec<f64>> = (0..4).map(|i| vec![f64::from(i); 3]).collect();
        let before = offspring.clone();
        let mut stream = replay(1);
        vary(&mut offspring, &params, &mut stream);
        assert_eq!(offspring, before);
        let mut by_hand = replay(1);
        for _ in 0..14 {
            by_hand.unit();
        }
        assert_eq!(stream.unit(), by_hand.unit());
    }

    #[test]
    fn with_an_individual_probability_each_offspring_draws_once_then_maybe_its_genes() {
        // p = 0.5, crossover 0: per pair one uniform (no cut), then per individual one
        // uniform and, if below 0.5, the per-gene draws of mutate_gaussian. Replayed
        // by hand from the same stream.
        let params = EaParams {
            crossover_probability: 0.0,
            individual_mutation_probability: 0.5,
            genome_length: 6,
            ..EaParams::default()
        };
        let parents: Vec<Vec<f64>> = (0..8).map(|i| vec![f64::from(i); 6]).collect();
        let mut by_hand = replay(41);
        for _ in 0..4 {
            by_hand.unit();
        }
        let mut expected = parents.clone();
        let mut mutated = 0;
        for genome in &mut expected {
            if by_hand.unit() < 0.5 {
                mutated += 1;
                mutate_gaussian(genome, 0.2, 0.2, &mut by_hand);
            }
        }
        assert!(
            (1..8).contains(&mutated),
            "{mutated} of 8: pick another seed"
        );
        let mut offspring = parents.clone();
        vary(&mut offspring, &params, &mut replay(41));
        assert_eq!(offspring, expected);
    }

    #[test]
    fn an_individual_probability_of_one_is_the_default_stream_and_zero_mutates_none() {
        // p = 1 (the default) draws nothing per individual: pair draws, then every
        // genome's gene draws, replayed by hand.
        let parents: Vec<Vec<f64>> = (0..6).map(|i| vec![f64::from(i); 5]).collect();
        let default = EaParams {
            crossover_probability: 0.0,
            genome_length: 5,
            ..EaParams::default()
        };
        assert_eq!(default.individual_mutation_probability, 1.0);
        let mut by_hand = replay(5);
        for _ in 0..3 {
            by_hand.unit();
        }
        let mut expected = parents.clone();
        for genome in &mut expected {
            mutate_gaussian(genome, 0.2, 0.2, &mut by_hand);
        }
        let mut every = parents.clone();
        vary(&mut every, &default, &mut replay(5));
        assert_eq!(every, expected);
        // p = 0 with crossover 0: nobody changes.
        let none = EaParams {
            individual_mutation_probability: 0.0,
            ..default
        };
        let mut c = parents.clone();
        vary(&mut c, &none, &mut replay(5));
        assert_eq!(c, parents);
        // p = 0.3 over many offspring: about 30 % change (Binomial(960, 0.3): mean
        // 288, sd 14.2; ±5 sd). A mutated genome of 506 genes at 0.2 per gene changes
        // unless none of its genes is drawn: (0.8)^506, negligible.
        let params = EaParams {
            individual_mutation_probability: 0.3,
            crossover_probability: 0.0,
            ..EaParams::default()
        };
        let mut offspring = vec![vec![0.0; 506]; 960];
        vary(&mut offspring, &params, &mut replay(77));
        let changed = offspring
            .iter()
            .filter(|g| g.iter().any(|&x| x != 0.0))
            .count();
        assert!((217..=359).contains(&changed), "{changed}");
    }

    proptest! {
        #[test]
        fn crossover_preserves_the_multiset_of_genes_at_each_locus(
            seed in any::<u64>(), len in 2usize..40,
        ) {
            let a0: Vec<f64> = (0..len).map(|i| i as f64).collect();
            let b0: Vec<f64> = (0..len).map(|i| -(i as f64) - 1.0).collect();
            let (mut a, mut b) = (a0.clone(), b0.clone());
            crossover_one_point(&mut a, &mut b, &mut Stream::new(seed));
            prop_assert_eq!(a[0], a0[0]);
            prop_assert_eq!(a[len - 1], b0[len - 1]);
            for i in 0..len {
                let swapped = a[i] == b0[i] && b[i] == a0[i];
                let kept = a[i] == a0[i] && b[i] == b0[i];
                prop_assert!(swapped || kept);
            }
        }

        #[test]
        fn breeding_selects_only_existing_genomes_when_variation_is_off(
            seed in any::<u64>(), fitness in proptest::collection::vec(0.0f64..10.0, 1..30),
        ) {
            let params = EaParams {
                crossover_probability: 0.0,
                mutation_probability: 0.0,
                genome_length: 2,
                ..EaParams::default()
            };
            let parents: Vec<Vec<f64>> = (0..fitness.len()).map(|i| vec![i as f64, 0.0]).collect();
            let offspring = breed(&parents, &fitness, &params, &mut Stream::new(seed));
            prop_assert_eq!(offspring.len(), parents.len());
            for child in offspring {
                prop_assert!(parents.contains(&child));
            }
        }
    }
}
