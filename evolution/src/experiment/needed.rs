//! [`NeededGenomes`]: which best genomes of each run the post-evaluation reads (and
//! with them the report, whose traced trials are post-evaluation teams), as the
//! experiment's `[post_evaluation]` table fixes them.

use std::collections::{BTreeMap, BTreeSet};

use controller::Behaviour;

use super::best_genome::BestGenome;
use super::settings::Experiment;
use super::strategy::Strategy;

/// The generations whose best genomes an experiment's post-evaluation needs, per
/// behaviour: one definition for the runs on disk
/// (the post-evaluation's `DiskArchive`) and for what an archive of a
/// run keeps (`runs::archive`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NeededGenomes {
    budgets: BTreeMap<Behaviour, BTreeSet<u32>>,
    best: BestGenome,
}

impl NeededGenomes {
    /// The genomes `experiment`'s budgets buy (none without a post-evaluation): a
    /// budget Ẽ buys each behaviour generation Ẽ/n of its strategy's n subtasks, as
    /// its teams' members (`postevaluation::members`).
    pub fn of(experiment: &Experiment) -> Self {
        let mut budgets: BTreeMap<Behaviour, BTreeSet<u32>> = BTreeMap::new();
        if let Some(post) = experiment.post_evaluation() {
            for &budget in post.budgets() {
                for behaviour in Behaviour::ALL {
                    budgets
                        .entry(behaviour)
                        .or_default()
                        .insert(budget / Strategy::of(behaviour).subtasks());
                }
            }
        }
        Self {
            budgets,
            best: experiment
                .post_evaluation()
                .map_or(BestGenome::default(), |post| post.best_genome()),
        }
    }

    /// The generations of a run of `behaviour` whose best genomes stand for the
    /// budgets' generations, given its logged best fitness (element i: generation
    /// i + 1; [`BestGenome::generation`]). Generations beyond the log are included
    /// unchanged.
    pub fn generations(&self, behaviour: Behaviour, best_fitness: &[f64]) -> BTreeSet<u32> {
        self.budgets
            .get(&behaviour)
            .into_iter()
            .flatten()
            .map(|&g| self.best.generation(g, best_fitness))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budgets_generations_per_behaviour_under_either_reading() {
        let text = "name = \"n\"\nseed = 1\noutput_dir = \"o\"\nruns = 1\n[behaviours.generalist]\nteam_sizes = [2]\ngenerations = 6\n[behaviours.dropper]\nteam_sizes = [1]\ngenerations = 3\n[behaviours.collector]\nteam_sizes = [1]\ngenerations = 3\n[post_evaluation]\nteam_sizes = [2]\ntrials = 1\nbudgets = [2, 6]\n";
        let experiment = Experiment::from_toml_str(text, &[]).unwrap();
        let needed = NeededGenomes::of(&experiment);
        let fitness = [1.0, 5.0, 2.0, 0.0, 0.0, 3.0];
        let set = |v: &[u32]| v.iter().copied().collect::<BTreeSet<u32>>();
        assert_eq!(
            needed.generations(Behaviour::Generalist, &fitness),
            set(&[2, 6])
        );
        assert_eq!(
            needed.generations(Behaviour::Dropper, &fitness),
            set(&[1, 3])
        );
        let so_far = Experiment::from_toml_str(
            text,
            &["post_evaluation.best_genome=\"so_far\"".parse().unwrap()],
        )
        .unwrap();
        // Generation 6's best so far is generation 2 (5.0).
        assert_eq!(
            NeededGenomes::of(&so_far).generations(Behaviour::Generalist, &fitness),
            set(&[2])
        );
        assert!(
            NeededGenomes::of(&experiment)
                .generations(Behaviour::Generalist, &[])
                .contains(&6)
        );
    }
}
