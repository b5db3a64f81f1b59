//! Compact archives of finished evolutionary runs: what post-evaluation and report
//! need of a run, small enough to commit, so that a campaign continues on another
//! machine from git alone and gives the bytes of an uninterrupted one.
//!
//! `evolution_node archive` writes, for every finished run of an experiment,
//! `<DIR>/<behaviour>-s<S*>-run<r>/` ([`default_archive_dir`]:
//! `docs/reproduction/archives/<experiment name>/`) holding
//!
//! | file | what |
//! |---|---|
//! | `archive.json` | the [`Manifest`]: experiment name, run, E*, the generations whose best genomes are archived |
//! | `config.toml` | the run's resolved experiment, as the run directory has it |
//! | `stats.csv` | as the run directory has it: every generation's logged best fitness, exactly |
//! | `best-g<g>.json` | the best genome of generation g as a genome file (docs/GENOME_FORMAT.md, without `software`), for every g the post-evaluation's budgets need ([`NeededGenomes`](evolution::experiment::NeededGenomes)) |
//! | `reevaluation.csv` | if the run was re-evaluated before it was archived |
//! | `SHA256SUMS` | the sha256 of every other file, as `sha256sum` writes them |
//!
//! The bytes depend on the run alone (not on the build that archives it), so
//! archiving a run again is a no-op, and an archive that differs is an error.
//! `evolution_node restore` copies the archives into the experiment's run
//! directories, where every command recognises them
//! ([`RunState::Archived`](crate::run_dir::RunState::Archived)):
//! the post-evaluation's `DiskArchive` reads them (one definition of
//! where a run's genomes come from), `evolve` counts them finished, `status` says
//! "archived". Every read checks every file against `SHA256SUMS` and the archive
//! against the experiment's configuration (as `evolve` checks a run directory's).
//! Not archived: the log's other statistics, the populations, and the best genomes of
//! the generations no budget needs, so `reevaluate` runs before `archive`.

mod checksums;
mod commands;
mod contents;
mod error;
mod manifest;
mod read;

pub use checksums::CHECKSUM_FILE;
pub use commands::{
    Archiving, Restoring, RunLine, archive_experiment, default_archive_dir, restore_experiment,
};
pub use contents::ArchiveContents;
pub use error::ArchivedRunError;
pub use manifest::{Manifest, genome_file_name};
pub use read::ArchivedRun;
