//! Test fixtures: a tiny experiment and its runs held in memory.

use std::collections::BTreeMap;
use std::path::Path;

use controller::{Behaviour, Genome};

use super::{ArchiveError, GenomeRef, RunArchive, RunKey};
use crate::ea::GENOME_LENGTH;
use crate::experiment::Experiment;

/// Runs in memory: per run, each generation's best genome and best fitness.
#[derive(Debug, Default)]
pub(crate) struct MemoryArchive {
    pub(crate) runs: BTreeMap<RunKey, Vec<(Genome, f64)>>,
}

impl MemoryArchive {
    /// Adds `run` with `generations` generations; generation g's best genome has
    /// every gene equal to [`gene_code`]`(run, g)`, its best fitness is `fitness(run, g)`.
    pub(crate) fn add_run(
        &mut self,
        run: RunKey,
        generations: u32,
        fitness: impl Fn(&RunKey, u32) -> f64,
    ) {
        let records = (1..=generations)
            .map(|g| {
                let genes = vec![gene_code(&run, g); GENOME_LENGTH as usize];
                (Genome::from_genes(&genes).unwrap(), fitness(&run, g))
            })
            .collect();
        self.runs.insert(run, records);
    }
}

/// A gene value that says which run and generation a genome is from:
/// behaviour·0.1 + S*·0.01 + run·0.001 + generation·0.0001 (all small, so the
/// networks stay in the sigmoid's live range).
pub(crate) fn gene_code(run: &RunKey, generation: u32) -> f64 {
    let behaviour = match run.behaviour {
        Behaviour::Generalist => 0.0,
        Behaviour::Dropper => 1.0,
        Behaviour::Collector => 2.0,
    };
    behaviour * 0.1
        + f64::from(run.team_size) * 0.01
        + f64::from(run.run) * 0.001
        + f64::from(generation) * 0.0001
}

impl RunArchive for MemoryArchive {
    fn best_genome(&self, genome: &GenomeRef) -> Result<Genome, ArchiveError> {
        let records = self.runs.get(&genome.run).ok_or(ArchiveError::MissingRun {
            run: genome.run,
            dir: "(memory)".into(),
        })?;
        (genome.generation as usize)
            .checked_sub(1)
            .and_then(|index| records.get(index))
            .map(|(g, _)| g.clone())
            .ok_or(ArchiveError::MissingGeneration {
                run: genome.run,
                generation: genome.generation,
                logged: records.len() as u32,
            })
    }

    fn best_fitness(&self, run: &RunKey) -> Result<Vec<f64>, ArchiveError> {
        self.runs
            .get(run)
            .map(|records| records.iter().map(|(_, f)| *f).collect())
            .ok_or(ArchiveError::MissingRun {
                run: *run,
                dir: "(memory)".into(),
            })
    }
}

/// A tiny experiment writing to `output_dir`: 2 runs; generalists S* = 2, 4 for 4
/// generations; droppers and collectors S* = 1, 2 for 2; post-evaluation of S = 2,
/// 4 at budgets 2 and 4 with 3 trials of 2 s (20 ticks, 2 sub-steps each).
pub(crate) fn tiny_experiment(output_dir: &Path) -> Experiment {
    let text = format!(
        r#"
name = "tiny"
seed = 7
output_dir = {output_dir:?}
runs = 2
[simulation]
substeps_per_tick = 2
episode_seconds = 2
[behaviours.generalist]
team_sizes = [2, 4]
generations = 4
[behaviours.dropper]
team_sizes = [1, 2]
generations = 2
[behaviours.collector]
team_sizes = [1, 2]
generations = 2
[post_evaluation]
team_sizes = [2, 4]
budgets = [2, 4]
trials = 3
"#
    );
    Experiment::from_toml_str(&text, &[]).unwrap()
}

/// Every run of `experiment`, full length; run r's best fitness in generation g
/// is r + g.
pub(crate) fn full_archive(experiment: &Experiment) -> MemoryArchive {
    let mut archive = MemoryArchive::default();
    for run in experiment.evolution_runs() {
        let key = RunKey {
            behaviour: run.identity.key.behaviour,
            team_size: run.identity.key.team_size,
            run: run.identity.key.run,
        };
        archive.add_run(key, run.generations, |r, g| f64::from(r.run + g));
    }
    archive
}
