//! Evolutionary runs on disk: each run's directory ([`run_dir`]: its journal,
//! checkpoint, log and statistics, written so that a kill at any moment loses at
//! most the generation under way), the runner that carries an experiment's runs out
//! side by side and resumably ([`runner`]), the compact archives of finished runs
//! ([`archive`]) and the re-evaluation of each generation's best genome on fresh
//! seeds ([`reevaluation`]). A library with no DDS.
pub mod archive;
pub mod reevaluation;
pub mod run_dir;
pub mod runner;
