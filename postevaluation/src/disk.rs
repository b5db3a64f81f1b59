//! The runs on disk, as the evolution runner leaves them (see [`runs::run_dir`]), or
//! as `restore` puts their archives there ([`runs::archive`]).

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

use controller::Genome;

use super::archive::{ArchiveError, GenomeRef, RunArchive, RunKey};
use evolution::experiment::{Experiment, NeededGenomes};
use evolution::output_dir::OutputDir;
use runs::archive::ArchivedRun;
use runs::reevaluation::ReevaluatedGeneration;
use runs::run_dir::{self, RunDirError};

/// What is kept of one run: its best fitness per generation and the best genomes of
/// the generations the post-evaluation needs (a whole log of the paper's 5000
/// generations holds 20 MB of genomes; the post-evaluation needs 27 of them).
#[derive(Debug)]
struct RunSummary {
    best_fitness: Vec<f64>,
    genomes: BTreeMap<u32, Genome>,
    /// For an archived run, its re-evaluation as archived (`None` for a run
    /// directory, whose `reevaluation.csv` is read when asked for).
    archived: Option<Archived>,
}

/// What an archived run holds beyond the summary.
#[derive(Debug)]
struct Archived {
    reevaluation: Option<Vec<ReevaluatedGeneration>>,
}

/// The experiment's run directories `<output_dir>/evolution/<behaviour>-s<S*>-run<r>/`,
/// each log read at most once. A run directory that holds an archived run
/// ([`runs::archive`]) is read from its archive, every file checked against its
/// checksum and the archive against the experiment's configuration: the same best
/// fitness and genomes, bit for bit, as its log.
#[derive(Debug)]
pub struct DiskArchive {
    experiment: Experiment,
    needed: NeededGenomes,
    runs: RefCell<BTreeMap<RunKey, RunSummary>>,
}

impl DiskArchive {
    /// The runs of `experiment`, read lazily.
    pub fn new(experiment: &Experiment) -> Self {
        Self {
            experiment: experiment.clone(),
            needed: NeededGenomes::of(experiment),
            runs: RefCell::new(BTreeMap::new()),
        }
    }

    fn dir(&self, run: &RunKey) -> PathBuf {
        OutputDir::of(&self.experiment).run(*run)
    }

    fn read(&self, run: &RunKey) -> Result<RunSummary, ArchiveError> {
        let dir = self.dir(run);
        if !dir.is_dir() {
            return Err(ArchiveError::MissingRun { run: *run, dir });
        }
        if run_dir::is_archived(&dir) {
            return self.read_archived(run, dir);
        }
        let unreadable = |source: RunDirError| ArchiveError::Unreadable {
            run: *run,
            source: Box::new(source),
        };
        let records = run_dir::read_generations(&dir).map_err(unreadable)?;
        let best_fitness: Vec<f64> = records.iter().map(|r| r.best).collect();
        // The generations whose best genomes stand for the budgets' generations.
        let needed: BTreeSet<u32> = self.needed.generations(run.behaviour, &best_fitness);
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
            archived: None,
        })
    }

    fn read_archived(&self, run: &RunKey, dir: PathBuf) -> Result<RunSummary, ArchiveError> {
        let Some(evolution_run) = self
            .experiment
            .evolution_runs()
            .find(|r| r.identity.key == *run)
        else {
            return Err(ArchiveError::MissingRun { run: *run, dir });
        };
        let archived =
            ArchivedRun::open(&dir, &self.experiment, &evolution_run).map_err(|source| {
                ArchiveError::Unreadable {
                    run: *run,
                    source: Box::new(source),
                }
            })?;
        Ok(RunSummary {
            best_fitness: archived.best_fitness,
            genomes: archived
                .genomes
                .into_iter()
                .map(|(g, file)| (g, file.genome))
                .collect(),
            archived: Some(Archived {
                reevaluation: archived.reevaluation,
            }),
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
            match summary.genomes.get(&genome.generation) {
                Some(found) => Ok(Some(found.clone())),
                None if summary.archived.is_some() => Err(ArchiveError::Unreadable {
                    run: genome.run,
                    source: Box::new(runs::archive::ArchivedRunError::NotArchived {
                        dir: self.dir(&genome.run),
                        generation: genome.generation,
                    }),
                }),
                None => Ok(None),
            }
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
    ) -> Result<Option<Vec<ReevaluatedGeneration>>, ArchiveError> {
        if run_dir::is_archived(&self.dir(run)) {
            return self.with_run(run, |summary| {
                Ok(summary
                    .archived
                    .as_ref()
                    .and_then(|archived| archived.reevaluation.clone()))
            });
        }
        runs::reevaluation::read(&self.dir(run)).map_err(|source| ArchiveError::Unreadable {
            run: *run,
            source: Box::new(source),
        })
    }
}
