//! The evolutionary runs seen together: best fitness per generation over runs.

use controller::Behaviour;

use super::ReportError;
use crate::figures::FitnessSeries;
use evolution::experiment::Experiment;
use postevaluation::{ArchiveError, RunArchive, RunKey};
use runs::reevaluation::ReevaluatedGeneration;

/// The best fitness of one behaviour and S* over the experiment's runs.
#[derive(Debug, Clone, PartialEq)]
pub struct EvolvedFitness {
    /// The behaviour.
    pub behaviour: Behaviour,
    /// S*.
    pub team_size: u32,
    /// Per generation (element i is generation i + 1), the mean over runs of the
    /// generation's best fitness.
    pub mean: Vec<f64>,
    /// Per generation, the standard deviation over runs (population form, divided
    /// by the number of runs, as numpy's default).
    pub std: Vec<f64>,
    /// Each run's best fitness in the last generation, in run order.
    pub final_best: Vec<f64>,
    /// Where every run was re-evaluated ([`runs::reevaluation`]) at the same
    /// generations: per re-evaluated generation, the mean over runs of the mean
    /// fitness of its best genome on the fresh episodes. Empty otherwise.
    pub reevaluated: Vec<(u32, f64)>,
}

impl EvolvedFitness {
    /// The mean over runs of the last generation's best fitness (MODEL.md §10's F).
    pub fn final_mean(&self) -> f64 {
        mean(&self.final_best)
    }

    /// The standard deviation over runs of the last generation's best fitness.
    pub fn final_std(&self) -> f64 {
        std(&self.final_best)
    }

    /// The curve as the fitness figure draws it.
    pub fn series(&self) -> FitnessSeries {
        FitnessSeries {
            behaviour: self.behaviour.name().to_owned(),
            team_size: self.team_size,
            generations: (1..=self.mean.len() as u32).collect(),
            mean: self.mean.clone(),
            std: self.std.clone(),
            reevaluated: self.reevaluated.clone(),
        }
    }

    /// The re-evaluated mean of the last generation's best genomes, when re-evaluated.
    pub fn final_reevaluated(&self) -> Option<f64> {
        self.reevaluated
            .last()
            .filter(|(g, _)| *g as usize == self.mean.len())
            .map(|&(_, mean)| mean)
    }
}

fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

fn std(values: &[f64]) -> f64 {
    let m = mean(values);
    (values.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / values.len() as f64).sqrt()
}

/// Per generation, the mean over runs of each run's re-evaluated mean; empty unless
/// every run was re-evaluated at the same generations.
fn reevaluated_mean(runs: &[Option<Vec<ReevaluatedGeneration>>]) -> Vec<(u32, f64)> {
    let Some(Some(first)) = runs.first() else {
        return Vec::new();
    };
    let generations: Vec<u32> = first.iter().map(|r| r.generation).collect();
    let same = |run: &Option<Vec<ReevaluatedGeneration>>| {
        run.as_ref().is_some_and(|rows| {
            rows.iter()
                .map(|r| r.generation)
                .eq(generations.iter().copied())
        })
    };
    if !runs.iter().all(same) {
        return Vec::new();
    }
    generations
        .iter()
        .enumerate()
        .map(|(i, &generation)| {
            let means: Vec<f64> = runs.iter().flatten().map(|rows| rows[i].mean()).collect();
            (generation, mean(&means))
        })
        .collect()
}

/// Reads every evolutionary run of `experiment` from `archive` and summarises each
/// behaviour and S* (in the experiment's order). Each run must have logged all its
/// E* generations.
pub fn evolved_fitness(
    experiment: &Experiment,
    archive: &dyn RunArchive,
) -> Result<Vec<EvolvedFitness>, ReportError> {
    let mut summaries = Vec::new();
    for plan in experiment.evolution() {
        for &team_size in plan.team_sizes() {
            let mut runs = Vec::with_capacity(experiment.runs() as usize);
            let mut reevaluations = Vec::with_capacity(experiment.runs() as usize);
            for run in 0..experiment.runs() {
                let key = RunKey {
                    behaviour: plan.behaviour(),
                    team_size,
                    run,
                };
                let mut best = archive.best_fitness(&key)?;
                if best.len() < plan.generations() as usize {
                    return Err(ArchiveError::MissingGeneration {
                        run: key,
                        generation: plan.generations(),
                        logged: best.len() as u32,
                    }
                    .into());
                }
                best.truncate(plan.generations() as usize);
                runs.push(best);
                reevaluations.push(archive.reevaluation(&key)?);
            }
            let per_generation = |g: usize| -> Vec<f64> { runs.iter().map(|r| r[g]).collect() };
            let generations = plan.generations() as usize;
            summaries.push(EvolvedFitness {
                behaviour: plan.behaviour(),
                team_size,
                mean: (0..generations).map(|g| mean(&per_generation(g))).collect(),
                std: (0..generations).map(|g| std(&per_generation(g))).collect(),
                final_best: per_generation(generations - 1),
                reevaluated: reevaluated_mean(&reevaluations),
            });
        }
    }
    Ok(summaries)
}
