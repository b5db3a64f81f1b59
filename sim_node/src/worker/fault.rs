//! A test hook for the distributed-evolution fault tests: the worker misbehaves as
//! a hung or lying worker would, so that the evolution node's handling of it is
//! tested across processes (`tests/tests/worker_faults.rs`).
//!
//! `FORAGING_WORKER_FAULT=<fault>` arms it; the faults are
//! * `hang`: the first batch is never finished, while the heartbeats go on (busy);
//! * `slow-first`: the first batch starts [`SLOW_FIRST_DELAY`] late, so that a test
//!   can stop the process (SIGSTOP) while it surely holds that batch;
//! * `nan-fitness`: every batch's results carry NaN as their first fitness;
//! * `short-fitness`: every batch's results carry one fitness fewer than indices;
//! * `foreign-results`: batches addressed to other workers are answered too, with
//!   a fitness of 0 for each of their individuals, under this worker's name;
//! * `episode-failed`: every batch fails as a failed episode would.
//!
//! Unset (always, outside tests), each hook costs one look at a cached value. An
//! unknown fault is refused when the worker starts ([`check`]). The variable is
//! read once.

use std::sync::OnceLock;

use msgs::foraging_msgs::{EvaluationBatch, EvaluationResults};

/// The environment variable that arms the hook.
pub const WORKER_FAULT_VARIABLE: &str = "FORAGING_WORKER_FAULT";

/// A way a worker misbehaves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fault {
    /// The first batch never finishes.
    Hang,
    /// The first batch starts late.
    SlowFirst,
    /// A NaN fitness in every result.
    NanFitness,
    /// One fitness fewer than indices.
    ShortFitness,
    /// Results for other workers' batches.
    ForeignResults,
    /// Every batch fails as a failed episode.
    EpisodeFailed,
}

impl Fault {
    /// Every fault with its name in the variable, in the order the module lists them.
    pub const ALL: [(&'static str, Fault); 6] = [
        ("hang", Fault::Hang),
        ("slow-first", Fault::SlowFirst),
        ("nan-fitness", Fault::NanFitness),
        ("short-fitness", Fault::ShortFitness),
        ("foreign-results", Fault::ForeignResults),
        ("episode-failed", Fault::EpisodeFailed),
    ];

    /// The fault named `name`, as in the variable.
    pub fn named(name: &str) -> Option<Fault> {
        Fault::ALL
            .iter()
            .find(|(known, _)| *known == name)
            .map(|&(_, fault)| fault)
    }

    /// The names of every fault, comma-separated (for an error message).
    pub fn names() -> String {
        Fault::ALL.map(|(name, _)| name).join(", ")
    }
}

/// The variable's value, read once: `Ok(None)` unset, `Err` naming an unknown fault.
fn armed() -> &'static Result<Option<Fault>, String> {
    static ARMED: OnceLock<Result<Option<Fault>, String>> = OnceLock::new();
    ARMED.get_or_init(|| match std::env::var(WORKER_FAULT_VARIABLE) {
        Err(_) => Ok(None),
        Ok(value) => Fault::named(&value).map(Some).ok_or(value),
    })
}

/// The armed fault, if any.
fn fault() -> Option<Fault> {
    armed().clone().ok().flatten()
}

/// The armed fault (for the worker's log), or an error naming an unknown one.
pub fn check() -> Result<Option<Fault>, String> {
    armed().clone()
}

/// How late `slow-first` starts the first batch.
pub const SLOW_FIRST_DELAY: std::time::Duration = std::time::Duration::from_secs(3);

/// Called before a batch is evaluated: with `hang`, the first batch blocks its
/// thread for good; with `slow-first`, it waits [`SLOW_FIRST_DELAY`] first.
pub fn before_batch() {
    static STARTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
    match fault() {
        Some(Fault::Hang) => loop {
            std::thread::park();
        },
        Some(Fault::SlowFirst) if !STARTED.swap(true, std::sync::atomic::Ordering::Relaxed) => {
            std::thread::sleep(SLOW_FIRST_DELAY);
        }
        _ => {}
    }
}

/// The results a misbehaving worker sends instead of `results`.
pub fn tamper(mut results: EvaluationResults) -> EvaluationResults {
    match fault() {
        Some(Fault::NanFitness) if !results.fitness.is_empty() => results.fitness[0] = f64::NAN,
        Some(Fault::ShortFitness) => {
            results.fitness.pop();
        }
        Some(Fault::EpisodeFailed) => {
            results.indices.clear();
            results.fitness.clear();
            results.error = format!("{WORKER_FAULT_VARIABLE}=episode-failed: episode failed");
            results.error_kind = EvaluationResults::ERROR_EPISODE_FAILED;
        }
        _ => {}
    }
    results
}

/// With `foreign-results`, the forged results of another worker's `batch`,
/// signed by `worker`.
pub fn forged(batch: &EvaluationBatch, worker: &str) -> Option<EvaluationResults> {
    (fault() == Some(Fault::ForeignResults)).then(|| EvaluationResults {
        worker: worker.to_owned(),
        batch_id: batch.batch_id,
        indices: batch.tasks.iter().map(|t| t.index).collect(),
        fitness: vec![0.0; batch.tasks.len()],
        ..EvaluationResults::default()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_fault_has_its_name() {
        for (name, fault) in [
            ("hang", Fault::Hang),
            ("slow-first", Fault::SlowFirst),
            ("nan-fitness", Fault::NanFitness),
            ("short-fitness", Fault::ShortFitness),
            ("foreign-results", Fault::ForeignResults),
            ("episode-failed", Fault::EpisodeFailed),
        ] {
            assert_eq!(Fault::named(name), Some(fault));
        }
        assert_eq!(Fault::named("Hang"), None);
        assert_eq!(Fault::named(""), None);
        assert_eq!(
            Fault::names(),
            "hang, slow-first, nan-fitness, short-fitness, foreign-results, episode-failed"
        );
    }

    #[test]
    fn unarmed_nothing_changes() {
        // The tests run without the variable.
        assert_eq!(check(), Ok(None));
        let results = EvaluationResults {
            indices: vec![1, 2],
            fitness: vec![3.0, 4.0],
            ..EvaluationResults::default()
        };
        assert_eq!(tamper(results.clone()), results);
        assert_eq!(forged(&EvaluationBatch::default(), "w"), None);
    }
}
