//! A worker's batches: those waiting, the one running, the results of the last
//! ones finished. Pure bookkeeping, so that the node loop only moves messages.

use std::collections::VecDeque;

use msgs::foraging_msgs::{EvaluationBatch, EvaluationResults, WorkerStatus};

use super::admission::BatchRejection;
use super::evaluate::{BatchFailure, failed};

/// Results kept to answer a batch sent again (the evolution node resends a batch
/// whose results it has not seen while the worker reports itself idle).
const FINISHED_KEPT: usize = 32;

/// Batches that may wait on one worker; more are refused, so a peer that floods a
/// worker with batches cannot grow its memory. An evolution node sends a worker
/// at most its `batches_in_flight` (2 by default) at a time.
pub const MAX_WAITING: usize = 16;

/// What became of a batch that arrived.
#[derive(Debug, Clone, PartialEq)]
pub enum Arrival {
    /// Queued, to be evaluated.
    Queued,
    /// Addressed to another worker.
    NotMine,
    /// Already waiting or running: nothing to do.
    AlreadyHeld,
    /// Already evaluated: these results are to be published again.
    AlreadyFinished(EvaluationResults),
    /// Refused, as [`MAX_WAITING`] batches wait already: these results, saying
    /// so, are to be published.
    Refused(EvaluationResults),
}

/// The batches of one worker.
#[derive(Debug, Clone)]
pub struct BatchQueue {
    name: String,
    waiting: VecDeque<EvaluationBatch>,
    running: Option<u64>,
    finished: VecDeque<EvaluationResults>,
}

impl BatchQueue {
    /// An empty queue of the worker `name`.
    pub fn new(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            waiting: VecDeque::new(),
            running: None,
            finished: VecDeque::new(),
        }
    }

    /// The worker's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Takes in a batch read from the batches topic.
    pub fn receive(&mut self, batch: EvaluationBatch) -> Arrival {
        if batch.worker != self.name {
            return Arrival::NotMine;
        }
        let id = batch.batch_id;
        if self.running == Some(id) || self.waiting.iter().any(|b| b.batch_id == id) {
            return Arrival::AlreadyHeld;
        }
        if let Some(results) = self.finished.iter().find(|r| r.batch_id == id) {
            return Arrival::AlreadyFinished(results.clone());
        }
        if self.waiting.len() >= MAX_WAITING {
            let full = BatchFailure::Refused(BatchRejection::QueueFull {
                batch_id: id,
                waiting: self.waiting.len(),
            });
            return Arrival::Refused(failed(id, &self.name, &full));
        }
        self.waiting.push_back(batch);
        Arrival::Queued
    }

    /// If nothing is running, the next batch to evaluate, now running.
    pub fn start_next(&mut self) -> Option<EvaluationBatch> {
        if self.running.is_some() {
            return None;
        }
        let batch = self.waiting.pop_front()?;
        self.running = Some(batch.batch_id);
        Some(batch)
    }

    /// Records the running batch's results.
    pub fn finish(&mut self, results: &EvaluationResults) {
        if self.running == Some(results.batch_id) {
            self.running = None;
        }
        if self.finished.len() == FINISHED_KEPT {
            self.finished.pop_front();
        }
        self.finished.push_back(results.clone());
    }

    /// The heartbeat: busy with the running batch, or idle (nothing waiting either).
    pub fn status(&self, threads: u32) -> WorkerStatus {
        let (state, batch_id) = match self.running {
            Some(id) => (WorkerStatus::STATE_BUSY, id),
            None => (WorkerStatus::STATE_IDLE, 0),
        };
        WorkerStatus {
            worker: self.name.clone(),
            state,
            batch_id,
            threads,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn batch(worker: &str, batch_id: u64) -> EvaluationBatch {
        EvaluationBatch {
            worker: worker.into(),
            batch_id,
            ..EvaluationBatch::default()
        }
    }

    fn results(batch_id: u64) -> EvaluationResults {
        EvaluationResults {
            worker: "w".into(),
            batch_id,
            indices: vec![3],
            fitness: vec![2.0],
            error: String::new(),
            error_kind: EvaluationResults::ERROR_NONE,
        }
    }

    #[test]
    fn batches_run_one_at_a_time_in_arrival_order() {
        let mut queue = BatchQueue::new("w");
        assert_eq!(queue.receive(batch("w", 1)), Arrival::Queued);
        assert_eq!(queue.receive(batch("w", 2)), Arrival::Queued);
        assert_eq!(queue.status(2).state, WorkerStatus::STATE_IDLE);
        assert_eq!(queue.start_next().unwrap().batch_id, 1);
        assert_eq!(queue.start_next(), None);
        assert_eq!(
            queue.status(2),
            WorkerStatus {
                worker: "w".into(),
                state: WorkerStatus::STATE_BUSY,
                batch_id: 1,
                threads: 2
            }
        );
        queue.finish(&results(1));
        assert_eq!(queue.start_next().unwrap().batch_id, 2);
        queue.finish(&results(2));
        assert_eq!(queue.start_next(), None);
        assert_eq!(queue.status(2).state, WorkerStatus::STATE_IDLE);
    }

    #[test]
    fn others_batches_and_repeats_are_not_queued_again() {
        let mut queue = BatchQueue::new("w");
        assert_eq!(queue.receive(batch("v", 1)), Arrival::NotMine);
        assert_eq!(queue.receive(batch("w", 1)), Arrival::Queued);
        assert_eq!(queue.receive(batch("w", 1)), Arrival::AlreadyHeld);
        queue.start_next();
        assert_eq!(queue.receive(batch("w", 1)), Arrival::AlreadyHeld);
        queue.finish(&results(1));
        assert_eq!(
            queue.receive(batch("w", 1)),
            Arrival::AlreadyFinished(results(1))
        );
        assert_eq!(queue.start_next(), None);
    }

    #[test]
    fn a_flood_of_batches_is_refused_beyond_the_waiting_limit() {
        let mut queue = BatchQueue::new("w");
        for id in 0..MAX_WAITING as u64 {
            assert_eq!(queue.receive(batch("w", id)), Arrival::Queued);
        }
        match queue.receive(batch("w", 99)) {
            Arrival::Refused(results) => {
                assert_eq!((results.batch_id, results.worker.as_str()), (99, "w"));
                assert!(results.error.contains("already wait"), "{}", results.error);
                assert!(results.fitness.is_empty());
            }
            other => panic!("expected a refusal, got {other:?}"),
        }
        // Once one starts, there is room again.
        queue.start_next();
        assert_eq!(queue.receive(batch("w", 100)), Arrival::Queued);
    }

    #[test]
    fn only_the_latest_results_are_kept() {
        let mut queue = BatchQueue::new("w");
        for id in 0..FINISHED_KEPT as u64 + 1 {
            queue.receive(batch("w", id));
            queue.start_next();
            queue.finish(&results(id));
        }
        // Batch 0 was forgotten when batch FINISHED_KEPT finished: it runs again.
        assert_eq!(queue.receive(batch("w", 0)), Arrival::Queued);
        assert!(matches!(
            queue.receive(batch("w", 1)),
            Arrival::AlreadyFinished(_)
        ));
    }
}
