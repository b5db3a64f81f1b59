//! The runs on disk, as the evolution runner leaves them (see [`crate::run_dir`]).

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

use controller_node::{Behaviour, Genome};

use super::archive::{ArchiveError, GenomeRef, RunArchive, RunKey};
use super::selection::BestGenome;
use super::strategy::Strategy;
use crate::experiment::Experiment;
use crate::run_dir::{self, RunDirError};

/// What is kept of one run: its best fitness per generation and the best genomes of
/// the generations the post-evaluation needs (a whole log of the paper's 5000
/// generations holds 20 MB of genomes; the post-evaluation needs 27 of them).
#[derive(Debug)]
struct RunSummary {
    best_fitness: Vec<f64>,
    genomes: BTreeMap<u32, Genome>,
}

/// The experiment's run directories `<output_dir>/evolution/<behaviour>-s<S*>-run<r>/`,
/// each log read at most once.
#[derive(Debug)]
pub struct DiskArchive {
    experiment: Experiment,
    needed: BTreeMap<Behaviour, BTreeSet<u32>>,
    best: BestGenome,
    runs: RefCell<BTreeMap<RunKey, RunSummary>>,
}

impl DiskArchive {
    /// The runs of `experiment`, read lazily.
    pub fn new(experiment: &Experiment) -> Self {
        let mut needed: BTreeMap<Behaviour, BTreeSet<u32>> = BTreeMap::new();
        if let Some(post) = experiment.post_evaluation() {
            for &budget in post.budgets() {
                for strategy in Strategy::ALL {
                    for member in strategy.members(2, budget, 0) {
                        needed
                            .entry(member.run.behaviour)
                            .or_default()
                            .insert(member.generation);
                    }
                }
            }
        }
        Self {
            experiment: experiment.clone(),
            needed,
            best: experiment
                .post_evaluation()
                .map_or(BestGenome::default(), |post| post.best_genome()),
            runs: RefCell::new(BTreeMap::new()),
        }
    }

    fn dir(&self, run: &RunKey) -> PathBuf {
        run_dir::path(&self.experiment, *run)
    }

    fn read(&self, run: &RunKey) -> Result<RunSummary, ArchiveError> {
        let dir = self.dir(run);
        if !dir.is_dir() {
            return Err(ArchiveError::MissingRun { run: *run, dir });
        }
        let unreadable = |source: RunDirError| ArchiveError::Unreadable {
            run: *run,
            source: Box::new(source),
        };
        let records = run_dir::read_generations(&dir).map_err(unreadable)?;
        let best_fitness: Vec<f64> = records.iter().map(|r| r.best).collect();
        // The generations whose best genomes stand for the budgets' generations.
        let needed: BTreeSet<u32> = self
            .needed
            .get(&run.behaviour)
            .into_iter()
            .flatten()
            .map(|&g| self.best.generation(g, &best_fitness))
            .collect();
        let mut genomes = BTreeMap::new();
        for record in &records {
            if needed.contains(&record.generation) {
                let genome = Genome::from_genes(&record.best_genome).map_err(|source| {
                    unreadable(RunDirError::Genome {
                        path: dir.join(run_dir::LOG_FILE),
                        generation: record.generation,
                        source,
                    })
                })?;
                genomes.insert(record.generation, genome);
            }
        }
        Ok(RunSummary {
            best_fitness,
            genomes,
        })
    }

    fn with_run<T>(
        &self,
        run: &RunKey,
        use_run: impl FnOnce(&RunSummary) -> Result<T, ArchiveError>,
    ) -> Result<T, ArchiveError> {
        if !self.runs.borrow().contains_key(run) {
            let summary = self.read(run)?;
            self.runs.borrow_mut().insert(*run, summary);
        }
        use_run(&self.runs.borrow()[run])
    }
}

impl RunArchive for DiskArchive {
    fn best_genome(&self, genome: &GenomeRef) -> Result<Genome, ArchiveError> {
        let cached = self.with_run(&genome.run, |summary| {
            let logged = summary.best_fitness.len() as u32;
            if genome.generation == 0 || genome.generation > logged {
                return Err(ArchiveError::MissingGeneration {
                    run: genome.run,
                    generation: genome.generation,
                    logged,
                });
            }
            Ok(summary.genomes.get(&genome.generation).cloned())
        })?;
        match cached {
            Some(found) => Ok(found),
            None => run_dir::best_genome(&self.dir(&genome.run), genome.generation)
                .map(|file| file.genome)
                .map_err(|source| ArchiveError::Unreadable {
                    run: genome.run,
                    source: Box::new(source),
                }),
        }
    }

    fn best_fitness(&self, run: &RunKey) -> Result<Vec<f64>, ArchiveError> {
        self.with_run(run, |summary| Ok(summary.best_fitness.clone()))
    }

    fn reevaluation(
        &self,
        run: &RunKey,
    ) -> Result<Option<Vec<crate::reevaluation::ReevaluatedGeneration>>, ArchiveError> {
        crate::reevaluation::read(&self.dir(run)).map_err(|source| ArchiveError::Unreadable {
            run: *run,
            source: Box::new(source),
        })
    }
}
