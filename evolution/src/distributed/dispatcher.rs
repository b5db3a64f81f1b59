//! The evolution node's side of the worker protocol as a pure state machine: jobs
//! (generations) in, batches out, results in, fitness out. Time is a parameter
//! (`now`, the time since any fixed start), so every rule is tested without DDS.
//!
//! Rules:
//! * a worker is live while its heartbeats keep coming (within `liveness_timeout`)
//!   and it has not announced it leaves;
//! * each live worker holds at most `batches_in_flight` batches; a new batch is
//!   `threads × episodes_per_thread` episodes of the oldest job;
//! * a worker that dies or leaves gives its unfinished batches back: they go, as
//!   they were, to the next worker with room;
//! * a batch a worker holds while it reports itself idle (its results lost, or
//!   the batch never arrived) is sent to it again after `resend_after`;
//! * a batch a worker has held for `batch_timeout` (it is heard, but hung) goes
//!   to another worker; the late worker gets no new batch until it answers one;
//! * results are taken once per (batch, index): repeats and strays are ignored;
//! * only a worker a batch was sent to may answer it, and only a trusted one;
//! * results must be the whole batch, each of its individuals once, with a
//!   finite fitness ≥ 0 ([`ResultsRejection`]); malformed results are ignored,
//!   their batch goes to another worker and the worker that sent them is no
//!   longer trusted with batches (nor are results for a batch never sent to it);
//! * a batch whose episodes failed on a worker is tried again on a worker it
//!   has not failed on, up to `episode_attempts` failures, and then its job
//!   fails; so does it when no such worker is live for `discovery_timeout`;
//!   a bad request or a bad genome fails its job at once (the evolution
//!   node's fault, which no other worker would fix);
//! * a job with work left and no worker that can take it (live and not late)
//!   for `discovery_timeout` fails.
//!
//! What the operator should hear of (a worker lost, a batch late, an episode
//! retried, a worker distrusted) comes out as [`DispatchEvent`]s.

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::fmt;
use std::ops::Range;
use std::time::Duration;

use msgs::foraging_msgs::{EpisodeTask, EvaluationBatch, EvaluationResults, WorkerStatus};
use simulation::episode::EvolutionSetting;
use thiserror::Error;

use super::error::{DistributedError, FailureKind};

/// The timing and sizes of dispatching.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DispatchConfig {
    /// A worker unheard of for this long is taken for dead.
    pub liveness_timeout: Duration,
    /// A job fails after this long without any live worker.
    pub discovery_timeout: Duration,
    /// A held batch of an idle worker is sent again after this long.
    pub resend_after: Duration,
    /// Episodes per worker thread in a batch.
    pub episodes_per_thread: u32,
    /// Batches a worker may hold at once (more than one hides the round trip).
    pub batches_in_flight: usize,
    /// A batch held this long without results goes to another worker (its
    /// holder, heard but hung, gets no new batch until it answers one).
    pub batch_timeout: Duration,
    /// Failures of a batch's episodes (each on another worker) before its job
    /// fails.
    pub episode_attempts: u32,
}

/// The default [`DispatchConfig::batch_timeout`]: far longer than a batch of
/// the paper's episodes takes on one core.
pub const DEFAULT_BATCH_TIMEOUT: Duration = Duration::from_secs(600);

/// The default [`DispatchConfig::episode_attempts`].
pub const DEFAULT_EPISODE_ATTEMPTS: u32 = 3;

impl Default for DispatchConfig {
    fn default() -> Self {
        Self {
            liveness_timeout: Duration::from_secs(2),
            discovery_timeout: Duration::from_secs(30),
            resend_after: Duration::from_secs(1),
            episodes_per_thread: 4,
            batches_in_flight: 2,
            batch_timeout: DEFAULT_BATCH_TIMEOUT,
            episode_attempts: DEFAULT_EPISODE_ATTEMPTS,
        }
    }
}

/// Identifies a submitted job.
pub type JobId = u64;

/// Why results from a worker were not taken.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ResultsRejection {
    /// No batch of that id is outstanding: another evolution node's, one already
    /// complete (a repeat, after a resend), or never sent.
    #[error("results of batch {batch_id} from {worker}: no such batch is outstanding")]
    UnknownBatch {
        /// The sender's name.
        worker: String,
        /// The batch named.
        batch_id: u64,
    },
    /// The batch was never sent to the sender.
    #[error("results of batch {batch_id} from {worker}: the batch was never sent to it")]
    NotSent {
        /// The sender's name.
        worker: String,
        /// The batch named.
        batch_id: u64,
    },
    /// The sender is no longer trusted (it sent malformed results before).
    #[error("results of batch {batch_id} from {worker}: it is no longer trusted")]
    Distrusted {
        /// The sender's name.
        worker: String,
        /// The batch named.
        batch_id: u64,
    },
    /// The results do not match the batch they name.
    #[error("results of batch {batch_id} from {worker}: {problem}")]
    Malformed {
        /// The sender's name.
        worker: String,
        /// The batch named.
        batch_id: u64,
        /// What is wrong.
        problem: Malformation,
    },
}

/// What is wrong with results that name an outstanding batch.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Malformation {
    /// Not one fitness per index.
    #[error("{indices} indices but {fitness} fitness values")]
    CountMismatch {
        /// Indices sent.
        indices: usize,
        /// Fitness values sent.
        fitness: usize,
    },
    /// Not every individual of the batch, or others.
    #[error("{got} individuals, the batch has {expected}")]
    WrongIndividuals {
        /// Individuals of the batch.
        expected: usize,
        /// Indices sent.
        got: usize,
    },
    /// An index that is not one of the batch's individuals, or one sent twice.
    #[error("individual {index} is not in the batch or comes twice")]
    StrayIndividual {
        /// The index.
        index: u32,
    },
    /// A fitness that cannot be a count of deliveries.
    #[error("fitness {value} of individual {index} is not a finite number ≥ 0")]
    BadFitness {
        /// The individual.
        index: u32,
        /// The value sent.
        value: f64,
    },
}

/// Results the dispatcher did not take, by reason.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RejectedResults {
    /// Results of batches not outstanding.
    pub unknown_batch: u64,
    /// Results of a batch never sent to their sender.
    pub not_sent: u64,
    /// Results from a distrusted worker.
    pub distrusted: u64,
    /// Results that did not match their batch.
    pub malformed: u64,
}

impl RejectedResults {
    /// Rejections of results no honest worker sends (all but unknown batches,
    /// which repeats after a resend are).
    pub fn suspect(&self) -> u64 {
        self.not_sent + self.distrusted + self.malformed
    }
}

/// Something the dispatcher did that its operator should hear of.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DispatchEvent {
    /// A worker left, or was not heard for the liveness timeout: its batches
    /// go to other workers.
    WorkerLost {
        /// The worker.
        worker: String,
        /// Whether it announced that it leaves.
        leaving: bool,
        /// The batches it held.
        batches: Vec<u64>,
    },
    /// A worker held a batch for the batch timeout: the batch goes to another.
    BatchLate {
        /// The worker.
        worker: String,
        /// The batch.
        batch_id: u64,
    },
    /// A batch's episodes failed on a worker: it is tried again.
    EpisodeRetried {
        /// The worker it failed on.
        worker: String,
        /// The batch.
        batch_id: u64,
        /// Failures of this batch so far.
        failures: u32,
        /// The worker's reason.
        message: String,
    },
    /// A worker sent results that are not a batch's: it gets no more batches.
    WorkerDistrusted {
        /// The worker.
        worker: String,
        /// The batches it held, which go to other workers.
        batches: Vec<u64>,
    },
}

impl fmt::Display for DispatchEvent {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DispatchEvent::WorkerLost {
                worker,
                leaving,
                batches,
            } => {
                let why = if *leaving {
                    "left"
                } else {
                    "is no longer heard"
                };
                write!(f, "worker {worker} {why}; {}", back(batches))
            }
            DispatchEvent::BatchLate { worker, batch_id } => write!(
                f,
                "worker {worker} is late with batch {batch_id}: it goes to another worker"
            ),
            DispatchEvent::EpisodeRetried {
                worker,
                batch_id,
                failures,
                message,
            } => write!(
                f,
                "batch {batch_id} failed on worker {worker} (failure {failures}), it is tried again: {message}"
            ),
            DispatchEvent::WorkerDistrusted { worker, batches } => {
                write!(f, "worker {worker} is no longer trusted; {}", back(batches))
            }
        }
    }
}

/// "batches 1, 2 go to other workers", or that there were none.
fn back(batches: &[u64]) -> String {
    if batches.is_empty() {
        return "it held no batch".into();
    }
    let ids: Vec<String> = batches.iter().map(u64::to_string).collect();
    format!("its batches {} go to other workers", ids.join(", "))
}

#[derive(Debug)]
struct Job {
    setting: EvolutionSetting,
    tasks: Vec<EpisodeTask>,
    genomes: Vec<Vec<f64>>,
    batched: usize,
    fitness: Vec<Option<f64>>,
    missing: usize,
    submitted: Duration,
    failure: Option<DistributedError>,
}

#[derive(Debug)]
struct Batch {
    job: JobId,
    positions: Range<usize>,
    holder: Option<String>,
    /// Every worker it was sent to: only they may answer it.
    sent_to: BTreeSet<String>,
    /// The workers its episodes failed on.
    failed_on: BTreeSet<String>,
    /// Failures of its episodes so far.
    failures: u32,
    /// Since when no live worker it has not failed on is there to take it.
    stranded_since: Option<Duration>,
    /// The last failure: its worker, kind and reason.
    last_failure: Option<(String, FailureKind, String)>,
}

/// A batch a worker holds.
#[derive(Debug, Clone, Copy)]
struct Held {
    /// When it was first sent to the worker.
    since: Duration,
    /// When it was last sent to the worker.
    sent: Duration,
}

#[derive(Debug)]
struct Worker {
    threads: u32,
    last_heard: Duration,
    idle_at: Option<Duration>,
    leaving: bool,
    /// It held a batch for the batch timeout and has not answered one since.
    late: bool,
    /// Held batches.
    holding: BTreeMap<u64, Held>,
}

/// Hands a generation's episodes to workers and gathers their fitness.
#[derive(Debug)]
pub struct Dispatcher {
    config: DispatchConfig,
    session: u64,
    next_batch: u64,
    next_job: JobId,
    jobs: BTreeMap<JobId, Job>,
    batches: BTreeMap<u64, Batch>,
    returned: VecDeque<u64>,
    workers: BTreeMap<String, Worker>,
    distrusted: BTreeSet<String>,
    rejected: RejectedResults,
    events: Vec<DispatchEvent>,
    last_live: Duration,
}

impl Dispatcher {
    /// A dispatcher whose batch ids start at `session << 32`: choose `session`
    /// unique among the evolution nodes sharing the workers.
    pub fn new(config: DispatchConfig, session: u32) -> Self {
        Self {
            config,
            session: u64::from(session) << 32,
            next_batch: 0,
            next_job: 0,
            jobs: BTreeMap::new(),
            batches: BTreeMap::new(),
            returned: VecDeque::new(),
            workers: BTreeMap::new(),
            distrusted: BTreeSet::new(),
            rejected: RejectedResults::default(),
            events: Vec::new(),
            last_live: Duration::ZERO,
        }
    }

    /// The results not taken so far, by reason.
    pub fn rejected(&self) -> RejectedResults {
        self.rejected
    }

    /// Workers that sent malformed results and get no more batches.
    pub fn distrusted_workers(&self) -> Vec<&str> {
        self.distrusted.iter().map(String::as_str).collect()
    }

    /// Names of the workers currently live.
    pub fn live_workers(&self) -> Vec<&str> {
        self.workers.keys().map(String::as_str).collect()
    }

    /// What happened since the last call, for the operator's log.
    pub fn take_events(&mut self) -> Vec<DispatchEvent> {
        std::mem::take(&mut self.events)
    }

    /// Adds a job: `tasks[i]` is evaluated with `genomes[i]` in `setting`.
    pub fn submit(
        &mut self,
        setting: EvolutionSetting,
        tasks: Vec<EpisodeTask>,
        genomes: Vec<Vec<f64>>,
        now: Duration,
    ) -> JobId {
        debug_assert_eq!(tasks.len(), genomes.len());
        let id = self.next_job;
        self.next_job += 1;
        let n = tasks.len();
        self.jobs.insert(
            id,
            Job {
                setting,
                tasks,
                genomes,
                batched: 0,
                fitness: vec![None; n],
                missing: n,
                submitted: now,
                failure: None,
            },
        );
        id
    }

    /// Takes in a heartbeat (ignored from a distrusted worker).
    pub fn on_status(&mut self, status: &WorkerStatus, now: Duration) {
        if self.distrusted.contains(&status.worker) {
            return;
        }
        let worker = self
            .workers
            .entry(status.worker.clone())
            .or_insert_with(|| Worker {
                threads: 1,
                last_heard: now,
                idle_at: None,
                leaving: false,
                late: false,
                holding: BTreeMap::new(),
            });
        worker.threads = status.threads.max(1);
        worker.last_heard = now;
        worker.leaving = status.state == WorkerStatus::STATE_LEAVING;
        worker.idle_at = (status.state == WorkerStatus::STATE_IDLE).then_some(now);
    }

    /// Takes in results. Results of a batch not outstanding (repeats, strays,
    /// other sessions') are ignored; so are results from a worker the batch was
    /// never sent to or that is distrusted, and malformed ones, whose sender is
    /// then distrusted and whose batch is given back. Either way the reason is
    /// returned, for the caller to log. A failed episode gives the batch back,
    /// to be tried again, until the job fails after `episode_attempts`.
    pub fn on_results(&mut self, results: &EvaluationResults) -> Result<(), ResultsRejection> {
        let worker = results.worker.as_str();
        let batch_id = results.batch_id;
        if self.distrusted.contains(worker) {
            self.rejected.distrusted += 1;
            return Err(ResultsRejection::Distrusted {
                worker: worker.to_owned(),
                batch_id,
            });
        }
        let Some(batch) = self.batches.get(&batch_id) else {
            self.rejected.unknown_batch += 1;
            return Err(ResultsRejection::UnknownBatch {
                worker: worker.to_owned(),
                batch_id,
            });
        };
        if !batch.sent_to.contains(worker) {
            self.rejected.not_sent += 1;
            self.distrust(worker);
            return Err(ResultsRejection::NotSent {
                worker: worker.to_owned(),
                batch_id,
            });
        }
        let job_id = batch.job;
        let positions = batch.positions.clone();
        let Some(job) = self.jobs.get_mut(&job_id) else {
            return Ok(());
        };
        if !results.error.is_empty() {
            self.on_failure(results);
            return Ok(());
        }
        let tasks = &job.tasks[positions.clone()];
        if let Err(problem) = check_results(results, tasks) {
            self.rejected.malformed += 1;
            self.distrust(worker);
            return Err(ResultsRejection::Malformed {
                worker: worker.to_owned(),
                batch_id,
                problem,
            });
        }
        for (&index, &fitness) in results.indices.iter().zip(&results.fitness) {
            let Some(position) = positions.clone().find(|&p| job.tasks[p].index == index) else {
                continue;
            };
            if job.fitness[position].is_none() {
                job.fitness[position] = Some(fitness);
                job.missing -= 1;
            }
        }
        if let Some(sender) = self.workers.get_mut(worker) {
            sender.late = false;
        }
        self.release(batch_id);
        Ok(())
    }

    /// A worker's error for a batch it was sent: a bad request or genome fails
    /// the job; a failed episode (or an error of a kind unknown here) is tried
    /// again elsewhere, up to `episode_attempts` failures.
    fn on_failure(&mut self, results: &EvaluationResults) {
        let worker = results.worker.as_str();
        let batch_id = results.batch_id;
        let kind = FailureKind::of(results.error_kind);
        let batch = self.batches.get_mut(&batch_id).expect("checked");
        let holder = batch.holder.clone();
        let job = self.jobs.get_mut(&batch.job).expect("checked");
        if matches!(kind, FailureKind::BadRequest | FailureKind::BadGenome) {
            job.failure.get_or_insert(DistributedError::WorkerFailed {
                worker: worker.to_owned(),
                batch_id,
                kind,
                message: results.error.clone(),
            });
            return;
        }
        // A repeat of a failure already counted (its worker no longer holds the batch).
        if !batch.failed_on.insert(worker.to_owned()) && holder.as_deref() != Some(worker) {
            return;
        }
        batch.failures += 1;
        batch.last_failure = Some((worker.to_owned(), kind, results.error.clone()));
        let failures = batch.failures;
        if failures >= self.config.episode_attempts {
            job.failure
                .get_or_insert(DistributedError::AttemptsExhausted {
                    batch_id,
                    failures,
                    workers: batch.failed_on.iter().cloned().collect(),
                    worker: worker.to_owned(),
                    kind,
                    message: results.error.clone(),
                });
            return;
        }
        self.events.push(DispatchEvent::EpisodeRetried {
            worker: worker.to_owned(),
            batch_id,
            failures,
            message: results.error.clone(),
        });
        if holder.as_deref() == Some(worker) {
            self.unassign(batch_id);
        }
    }

    /// Takes a batch from its holder and puts it back in the queue.
    fn unassign(&mut self, batch_id: u64) {
        let Some(batch) = self.batches.get_mut(&batch_id) else {
            return;
        };
        if let Some(holder) = batch.holder.take()
            && let Some(worker) = self.workers.get_mut(&holder)
        {
            worker.holding.remove(&batch_id);
        }
        if !self.returned.contains(&batch_id) {
            self.returned.push_back(batch_id);
        }
    }

    /// Takes `name` out of the pool for good: its batches go back to the queue.
    fn distrust(&mut self, name: &str) {
        if !self.distrusted.insert(name.to_owned()) {
            return;
        }
        let batches = match self.workers.remove(name) {
            Some(worker) => self.give_back(worker),
            None => Vec::new(),
        };
        self.events.push(DispatchEvent::WorkerDistrusted {
            worker: name.to_owned(),
            batches,
        });
    }

    /// Puts a removed worker's batches back in the queue; their ids.
    fn give_back(&mut self, worker: Worker) -> Vec<u64> {
        let mut given = Vec::new();
        for batch_id in worker.holding.into_keys() {
            if let Some(batch) = self.batches.get_mut(&batch_id) {
                batch.holder = None;
                self.returned.push_back(batch_id);
                given.push(batch_id);
            }
        }
        given
    }

    /// The batches to publish now: to workers with room, and again to idle ones.
    pub fn poll(&mut self, now: Duration) -> Vec<EvaluationBatch> {
        self.expire(now);
        self.take_late(now);
        let mut out = Vec::new();
        self.resend(now, &mut out);
        self.assign(now, &mut out);
        if self.workers.values().any(|w| !w.late) {
            self.last_live = now;
        }
        self.fail_without_workers(now);
        self.fail_stranded(now);
        out
    }

    /// The jobs that are done: each one's fitness in its tasks' order, or why it failed.
    pub fn take_finished(&mut self) -> Vec<(JobId, Result<Vec<f64>, DistributedError>)> {
        let done: Vec<JobId> = self
            .jobs
            .iter()
            .filter(|(_, job)| job.missing == 0 || job.failure.is_some())
            .map(|(&id, _)| id)
            .collect();
        let mut finished = Vec::with_capacity(done.len());
        for id in done {
            let job = self.jobs.remove(&id).expect("listed above");
            let stale: Vec<u64> = self
                .batches
                .iter()
                .filter(|(_, b)| b.job == id)
                .map(|(&b, _)| b)
                .collect();
            for batch in stale {
                self.release(batch);
            }
            let outcome = match job.failure {
                Some(error) => Err(error),
                None => Ok(job
                    .fitness
                    .into_iter()
                    .map(|f| f.expect("complete"))
                    .collect()),
            };
            finished.push((id, outcome));
        }
        finished
    }

    /// Forgets a batch: done, or its job is.
    fn release(&mut self, batch_id: u64) {
        if let Some(batch) = self.batches.remove(&batch_id)
            && let Some(holder) = batch.holder
            && let Some(worker) = self.workers.get_mut(&holder)
        {
            worker.holding.remove(&batch_id);
        }
        self.returned.retain(|&b| b != batch_id);
    }

    /// Drops dead and leaving workers; their batches return to the queue.
    fn expire(&mut self, now: Duration) {
        let timeout = self.config.liveness_timeout;
        let gone: Vec<String> = self
            .workers
            .iter()
            .filter(|(_, w)| w.leaving || now.saturating_sub(w.last_heard) > timeout)
            .map(|(name, _)| name.clone())
            .collect();
        for name in gone {
            let worker = self.workers.remove(&name).expect("listed above");
            let leaving = worker.leaving;
            let batches = self.give_back(worker);
            self.events.push(DispatchEvent::WorkerLost {
                worker: name,
                leaving,
                batches,
            });
        }
    }

    /// Takes from their holders the batches held for the batch timeout.
    fn take_late(&mut self, now: Duration) {
        let timeout = self.config.batch_timeout;
        let mut late = Vec::new();
        for (name, worker) in &mut self.workers {
            for (&batch_id, held) in &worker.holding {
                if now.saturating_sub(held.since) >= timeout {
                    late.push((name.clone(), batch_id));
                }
            }
            if late.iter().any(|(n, _)| n == name) {
                worker.late = true;
            }
        }
        for (worker, batch_id) in late {
            self.unassign(batch_id);
            self.events
                .push(DispatchEvent::BatchLate { worker, batch_id });
        }
    }

    fn resend(&mut self, now: Duration, out: &mut Vec<EvaluationBatch>) {
        let after = self.config.resend_after;
        let mut again = Vec::new();
        for (name, worker) in &mut self.workers {
            let Some(idle_at) = worker.idle_at else {
                continue;
            };
            for (&batch_id, held) in &mut worker.holding {
                if idle_at >= held.sent + after {
                    held.sent = now;
                    again.push((name.clone(), batch_id));
                }
            }
        }
        for (name, batch_id) in again {
            out.push(self.message(batch_id, &name));
        }
    }

    /// Round-robin over workers with room: returned batches first, then new ones.
    fn assign(&mut self, now: Duration, out: &mut Vec<EvaluationBatch>) {
        loop {
            let mut assigned = false;
            let names: Vec<String> = self
                .workers
                .iter()
                .filter(|(_, w)| !w.late && w.holding.len() < self.config.batches_in_flight)
                .map(|(name, _)| name.clone())
                .collect();
            for name in names {
                let threads = self.workers[&name].threads;
                let Some(batch_id) = self.next_batch_for(&name, threads) else {
                    continue;
                };
                let batch = self.batches.get_mut(&batch_id).expect("exists");
                batch.holder = Some(name.clone());
                batch.sent_to.insert(name.clone());
                let worker = self.workers.get_mut(&name).expect("exists");
                worker.holding.insert(
                    batch_id,
                    Held {
                        since: now,
                        sent: now,
                    },
                );
                worker.idle_at = None;
                out.push(self.message(batch_id, &name));
                assigned = true;
            }
            if !assigned {
                return;
            }
        }
    }

    /// The batch for worker `name`: a returned one first, unless its episodes
    /// failed on `name`; else a new one of `threads × episodes_per_thread`
    /// episodes of the oldest job.
    fn next_batch_for(&mut self, name: &str, threads: u32) -> Option<u64> {
        let batches = &self.batches;
        let for_this = self
            .returned
            .iter()
            .position(|id| !batches[id].failed_on.contains(name));
        if let Some(at) = for_this {
            return self.returned.remove(at);
        }
        let size = (threads * self.config.episodes_per_thread).max(1) as usize;
        let (&job_id, job) = self
            .jobs
            .iter_mut()
            .find(|(_, j)| j.batched < j.tasks.len() && j.failure.is_none())?;
        let start = job.batched;
        let end = (start + size).min(job.tasks.len());
        job.batched = end;
        let batch_id = self.session | self.next_batch;
        self.next_batch += 1;
        self.batches.insert(
            batch_id,
            Batch {
                job: job_id,
                positions: start..end,
                holder: None,
                sent_to: BTreeSet::new(),
                failed_on: BTreeSet::new(),
                failures: 0,
                stranded_since: None,
                last_failure: None,
            },
        );
        Some(batch_id)
    }

    fn message(&self, batch_id: u64, worker: &str) -> EvaluationBatch {
        let batch = &self.batches[&batch_id];
        let job = &self.jobs[&batch.job];
        let mut message = EvaluationBatch {
            worker: worker.to_owned(),
            batch_id,
            genomes: job.genomes[batch.positions.clone()].concat(),
            tasks: job.tasks[batch.positions.clone()].to_vec(),
            ..EvaluationBatch::default()
        };
        job.setting.write_into(&mut message);
        message
    }

    /// Fails the jobs of returned batches that failed on every live worker for
    /// the discovery timeout.
    fn fail_stranded(&mut self, now: Duration) {
        let timeout = self.config.discovery_timeout;
        for id in &self.returned {
            let batch = self.batches.get_mut(id).expect("returned batches exist");
            let Some((worker, kind, message)) = &batch.last_failure else {
                continue;
            };
            let others = self
                .workers
                .iter()
                .any(|(name, w)| !w.late && !batch.failed_on.contains(name));
            if others {
                batch.stranded_since = None;
                continue;
            }
            let since = *batch.stranded_since.get_or_insert(now);
            if now.saturating_sub(since) >= timeout
                && let Some(job) = self.jobs.get_mut(&batch.job)
            {
                job.failure.get_or_insert(DistributedError::NoOtherWorker {
                    batch_id: *id,
                    failures: batch.failures,
                    workers: batch.failed_on.iter().cloned().collect(),
                    waited: timeout,
                    worker: worker.clone(),
                    kind: *kind,
                    message: message.clone(),
                });
            }
        }
    }

    fn fail_without_workers(&mut self, now: Duration) {
        if self.workers.values().any(|w| !w.late) {
            return;
        }
        let late: Vec<String> = self.workers.keys().cloned().collect();
        let timeout = self.config.discovery_timeout;
        let last_live = self.last_live;
        for job in self.jobs.values_mut() {
            let since = job.submitted.max(last_live);
            if job.failure.is_none() && job.missing > 0 && now.saturating_sub(since) >= timeout {
                job.failure = Some(DistributedError::NoWorkers {
                    waited: timeout,
                    late: late.clone(),
                });
            }
        }
    }
}

/// Whether `results` are whole and sound for a batch of `tasks`: one finite
/// fitness ≥ 0 for each of its individuals, each once.
pub fn check_results(
    results: &EvaluationResults,
    tasks: &[EpisodeTask],
) -> Result<(), Malformation> {
    let (indices, fitness) = (&results.indices, &results.fitness);
    if indices.len() != fitness.len() {
        return Err(Malformation::CountMismatch {
            indices: indices.len(),
            fitness: fitness.len(),
        });
    }
    if indices.len() != tasks.len() {
        return Err(Malformation::WrongIndividuals {
            expected: tasks.len(),
            got: indices.len(),
        });
    }
    let mut unanswered: BTreeSet<u32> = tasks.iter().map(|t| t.index).collect();
    for (&index, &value) in indices.iter().zip(fitness) {
        if !unanswered.remove(&index) {
            return Err(Malformation::StrayIndividual { index });
        }
        if !(value.is_finite() && value >= 0.0) {
            return Err(Malformation::BadFitness { index, value });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use controller::Behaviour;
    use proptest::prelude::*;

    const SETTING: EvolutionSetting = EvolutionSetting {
        behaviour: Behaviour::Generalist,
        team_size: 2,
        simulation: simulation::episode::SimulationSetting::PAPER,
    };

    fn ms(t: u64) -> Duration {
        Duration::from_millis(t)
    }

    fn config() -> DispatchConfig {
        DispatchConfig {
            liveness_timeout: ms(1000),
            discovery_timeout: ms(5000),
            resend_after: ms(500),
            episodes_per_thread: 2,
            batches_in_flight: 1,
            batch_timeout: ms(3000),
            episode_attempts: 3,
        }
    }

    /// A job of `n` individuals, index i with seed 100 + i and genome [i].
    fn submit(d: &mut Dispatcher, n: u32, now: Duration) -> JobId {
        let tasks = (0..n)
            .map(|index| EpisodeTask {
                index,
                seed: 100 + u64::from(index),
            })
            .collect();
        let genomes = (0..n).map(|i| vec![f64::from(i)]).collect();
        d.submit(SETTING, tasks, genomes, now)
    }

    fn status(worker: &str, state: u8, threads: u32) -> WorkerStatus {
        WorkerStatus {
            worker: worker.into(),
            state,
            batch_id: 0,
            threads,
        }
    }

    /// What a worker would answer: fitness = 10 × the genome's one gene.
    fn answer(batch: &EvaluationBatch) -> EvaluationResults {
        EvaluationResults {
            worker: batch.worker.clone(),
            batch_id: batch.batch_id,
            indices: batch.tasks.iter().map(|t| t.index).collect(),
            fitness: batch.genomes.iter().map(|g| 10.0 * g).collect(),
            error: String::new(),
            error_kind: EvaluationResults::ERROR_NONE,
        }
    }

    #[test]
    fn batches_are_cut_by_threads_and_fitness_comes_back_in_order() {
        let mut d = Dispatcher::new(config(), 7);
        let job = submit(&mut d, 5, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 2), ms(0));
        d.on_status(&status("b", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        // a: 2 threads × 2 episodes = tasks 0..4; b: 1 × 2 = tasks 4..5 (one left).
        assert_eq!(sent.len(), 2);
        assert_eq!((sent[0].worker.as_str(), sent[0].tasks.len()), ("a", 4));
        assert_eq!((sent[1].worker.as_str(), sent[1].tasks.len()), ("b", 1));
        assert_eq!(sent[0].batch_id, 7 << 32);
        assert_eq!(
            sent[1].tasks[0],
            EpisodeTask {
                index: 4,
                seed: 104
            }
        );
        assert_eq!(sent[0].genomes, vec![0.0, 1.0, 2.0, 3.0]);
        assert_eq!(
            (sent[0].behaviour.as_str(), sent[0].ticks),
            ("generalist", 600)
        );
        // Results in reverse order of sending still land by index.
        d.on_results(&answer(&sent[1])).unwrap();
        assert!(d.take_finished().is_empty());
        d.on_results(&answer(&sent[0])).unwrap();
        let finished = d.take_finished();
        assert_eq!(finished.len(), 1);
        assert_eq!(finished[0].0, job);
        assert_eq!(
            finished[0].1.as_ref().unwrap(),
            &vec![0.0, 10.0, 20.0, 30.0, 40.0]
        );
    }

    #[test]
    fn a_worker_holds_at_most_its_batches_in_flight() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 6, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        let first = d.poll(ms(0));
        assert_eq!(first.len(), 1);
        assert!(d.poll(ms(10)).is_empty());
        d.on_results(&answer(&first[0])).unwrap();
        let second = d.poll(ms(20));
        assert_eq!(second.len(), 1);
        assert_eq!(second[0].tasks[0].index, 2);
    }

    #[test]
    fn a_dead_workers_batch_goes_whole_to_another_and_counts_once() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 4, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        d.on_status(&status("b", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        let (to_a, to_b) = (&sent[0], &sent[1]);
        d.on_results(&answer(to_b)).unwrap();
        // b stays alive; a falls silent and is dead after 1 s.
        d.on_status(&status("b", WorkerStatus::STATE_IDLE, 1), ms(900));
        assert!(d.poll(ms(900)).is_empty());
        d.on_status(&status("b", WorkerStatus::STATE_IDLE, 1), ms(1100));
        let again = d.poll(ms(1100));
        assert_eq!(again.len(), 1);
        assert_eq!(again[0].worker, "b");
        assert_eq!(again[0].batch_id, to_a.batch_id);
        assert_eq!(again[0].tasks, to_a.tasks);
        assert_eq!(d.live_workers(), vec!["b"]);
        // a's late results and b's both arrive: each index counts once.
        d.on_results(&answer(to_a)).unwrap();
        let mut twice = answer(&again[0]);
        twice.fitness = vec![-1.0; 2];
        assert!(matches!(
            d.on_results(&twice),
            Err(ResultsRejection::UnknownBatch { .. })
        ));
        let finished = d.take_finished();
        assert_eq!(
            finished[0].1.as_ref().unwrap(),
            &vec![0.0, 10.0, 20.0, 30.0]
        );
    }

    #[test]
    fn a_leaving_worker_gives_its_batch_back_at_once() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_LEAVING, 1), ms(10));
        d.on_status(&status("b", WorkerStatus::STATE_IDLE, 1), ms(10));
        let again = d.poll(ms(10));
        assert_eq!(
            (again[0].worker.as_str(), again[0].batch_id),
            ("b", sent[0].batch_id)
        );
    }

    #[test]
    fn an_idle_worker_gets_its_held_batch_again_after_the_resend_delay() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(100));
        // Idle 300 ms after sending: too soon. Busy later: fine. Idle 600 ms after: resend.
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(400));
        assert!(d.poll(ms(400)).is_empty());
        d.on_status(&status("a", WorkerStatus::STATE_BUSY, 1), ms(550));
        assert!(d.poll(ms(650)).is_empty());
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(700));
        let again = d.poll(ms(700));
        assert_eq!(again, sent);
        // The next resend waits another 500 ms from this one.
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(900));
        assert!(d.poll(ms(900)).is_empty());
    }

    #[test]
    fn no_worker_within_the_discovery_timeout_fails_the_job() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(1000));
        assert!(d.poll(ms(5999)).is_empty());
        assert!(d.take_finished().is_empty());
        d.poll(ms(6000));
        let finished = d.take_finished();
        assert!(matches!(
            finished[0].1,
            Err(DistributedError::NoWorkers { waited, ref late }) if waited == ms(5000) && late.is_empty()
        ));
    }

    #[test]
    fn losing_the_last_worker_starts_the_discovery_timeout() {
        // A batch timeout that does not come into it.
        let late = ms(60_000);
        let mut d = Dispatcher::new(
            DispatchConfig {
                batch_timeout: late,
                ..config()
            },
            0,
        );
        submit(&mut d, 2, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        d.poll(ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_BUSY, 1), ms(4000));
        d.poll(ms(4000));
        // a dies after 4 s; the job fails 5 s after the last poll that saw it live.
        d.poll(ms(5100));
        d.poll(ms(8999));
        assert!(d.take_finished().is_empty());
        d.poll(ms(9000));
        assert!(matches!(
            d.take_finished()[0].1,
            Err(DistributedError::NoWorkers { .. })
        ));
    }

    #[test]
    fn a_workers_error_fails_the_job_with_its_reason() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        d.on_results(&EvaluationResults {
            worker: "a".into(),
            batch_id: sent[0].batch_id,
            error: "bad genome".into(),
            error_kind: EvaluationResults::ERROR_BAD_GENOME,
            ..EvaluationResults::default()
        })
        .unwrap();
        match &d.take_finished()[0].1 {
            Err(DistributedError::WorkerFailed {
                worker,
                kind,
                message,
                ..
            }) => {
                assert_eq!((worker.as_str(), message.as_str()), ("a", "bad genome"));
                assert_eq!(*kind, FailureKind::BadGenome);
            }
            other => panic!("expected a worker failure, got {other:?}"),
        }
    }

    #[test]
    fn results_of_unknown_batches_are_ignored() {
        let mut d = Dispatcher::new(config(), 1);
        submit(&mut d, 2, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        let mut stray = answer(&sent[0]);
        stray.batch_id = 2 << 32; // another session's batch
        assert_eq!(
            d.on_results(&stray),
            Err(ResultsRejection::UnknownBatch {
                worker: "a".into(),
                batch_id: 2 << 32
            })
        );
        assert!(d.take_finished().is_empty());
        assert_eq!(d.rejected().unknown_batch, 1);
    }

    #[test]
    fn malformed_results_are_refused_and_their_batch_goes_to_another_worker() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(0));
        d.on_status(&status("liar", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        let good = answer(&sent[0]);
        let garbage = [
            (
                EvaluationResults {
                    fitness: vec![0.0],
                    ..good.clone()
                },
                Malformation::CountMismatch {
                    indices: 2,
                    fitness: 1,
                },
            ),
            (
                EvaluationResults {
                    indices: vec![0],
                    fitness: vec![0.0],
                    ..good.clone()
                },
                Malformation::WrongIndividuals {
                    expected: 2,
                    got: 1,
                },
            ),
            (
                EvaluationResults {
                    indices: vec![0, 0],
                    ..good.clone()
                },
                Malformation::StrayIndividual { index: 0 },
            ),
            (
                EvaluationResults {
                    indices: vec![0, 9],
                    ..good.clone()
                },
                Malformation::StrayIndividual { index: 9 },
            ),
        ];
        for (results, problem) in &garbage {
            assert_eq!(check_results(results, &sent[0].tasks), Err(problem.clone()));
        }
        for value in [f64::NAN, f64::INFINITY, -1.0] {
            let mut bad = good.clone();
            bad.fitness[1] = value;
            assert!(matches!(
                check_results(&bad, &sent[0].tasks),
                Err(Malformation::BadFitness { index: 1, .. })
            ));
        }
        // A NaN fitness from the batch's holder: refused, the liar distrusted.
        let mut nan = good.clone();
        nan.fitness[0] = f64::NAN;
        assert!(matches!(
            d.on_results(&nan),
            Err(ResultsRejection::Malformed { .. })
        ));
        assert_eq!(d.rejected().malformed, 1);
        assert_eq!(d.distrusted_workers(), vec!["liar"]);
        d.on_status(&status("liar", WorkerStatus::STATE_IDLE, 1), ms(10));
        assert!(d.live_workers().is_empty());
        // An honest worker gets the batch, whole, and the job completes with its fitness.
        d.on_status(&status("honest", WorkerStatus::STATE_IDLE, 1), ms(20));
        let again = d.poll(ms(20));
        assert_eq!(again.len(), 1);
        assert_eq!(
            (again[0].worker.as_str(), again[0].batch_id),
            ("honest", sent[0].batch_id)
        );
        d.on_results(&answer(&again[0])).unwrap();
        assert_eq!(d.take_finished()[0].1.as_ref().unwrap(), &vec![0.0, 10.0]);
    }

    /// What a worker failing its episodes would answer.
    fn episode_failed(batch: &EvaluationBatch) -> EvaluationResults {
        EvaluationResults {
            worker: batch.worker.clone(),
            batch_id: batch.batch_id,
            error: "episode of individual 0: episode failed".into(),
            error_kind: EvaluationResults::ERROR_EPISODE_FAILED,
            ..EvaluationResults::default()
        }
    }

    #[test]
    fn a_batch_held_past_the_batch_timeout_goes_to_another_worker_and_counts_once() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 4, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        d.on_status(&status("b", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        let (to_a, to_b) = (&sent[0], &sent[1]);
        d.on_results(&answer(to_b)).unwrap();
        // a is heard throughout, busy, but never answers.
        for t in [1000, 2000, 2999] {
            d.on_status(&status("a", WorkerStatus::STATE_BUSY, 1), ms(t));
            d.on_status(&status("b", WorkerStatus::STATE_IDLE, 1), ms(t));
            assert!(d.poll(ms(t)).is_empty());
        }
        d.on_status(&status("a", WorkerStatus::STATE_BUSY, 1), ms(3000));
        let again = d.poll(ms(3000));
        assert_eq!(again.len(), 1);
        assert_eq!(
            (again[0].worker.as_str(), again[0].batch_id),
            ("b", to_a.batch_id)
        );
        assert_eq!(again[0].tasks, to_a.tasks);
        assert_eq!(
            d.take_events(),
            vec![DispatchEvent::BatchLate {
                worker: "a".into(),
                batch_id: to_a.batch_id
            }]
        );
        // The late worker's results still count (it was sent the batch), once.
        d.on_results(&answer(to_a)).unwrap();
        assert!(matches!(
            d.on_results(&answer(&again[0])),
            Err(ResultsRejection::UnknownBatch { .. })
        ));
        assert_eq!(
            d.take_finished()[0].1.as_ref().unwrap(),
            &vec![0.0, 10.0, 20.0, 30.0]
        );
    }

    #[test]
    fn a_late_worker_gets_no_new_batch_until_it_answers() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 4, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        let first = d.poll(ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_BUSY, 1), ms(3000));
        // Late: its batch is taken back, and neither it nor a new one is given to it.
        assert!(d.poll(ms(3000)).is_empty());
        d.on_results(&answer(&first[0])).unwrap();
        let next = d.poll(ms(3100));
        assert_eq!(next.len(), 1);
        assert_eq!(next[0].tasks[0].index, 2);
    }

    #[test]
    fn a_hung_worker_alone_fails_the_job_after_the_discovery_timeout_naming_it() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        d.poll(ms(0));
        // Late from 3 s on (last able at 2.9 s): 5 s later, with no other worker, the job fails.
        for t in (100..=7900).step_by(100) {
            d.on_status(&status("a", WorkerStatus::STATE_BUSY, 1), ms(t));
            d.poll(ms(t));
            if t < 7900 {
                assert!(d.take_finished().is_empty(), "failed early, at {t} ms");
            }
        }
        let finished = d.take_finished();
        match &finished[0].1 {
            Err(error @ DistributedError::NoWorkers { late, .. }) => {
                assert_eq!(late, &vec!["a".to_owned()]);
                assert!(
                    error.to_string().contains("late with a batch: a"),
                    "{error}"
                );
            }
            other => panic!("expected no workers, got {other:?}"),
        }
    }

    #[test]
    fn results_for_a_batch_never_sent_are_refused_and_their_sender_distrusted() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 4, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        d.on_status(&status("liar", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        let (to_a, to_liar) = (&sent[0], &sent[1]);
        // The liar answers a's batch (well formed, all zeros) under its own name.
        let mut forged = answer(to_a);
        forged.worker = "liar".into();
        forged.fitness = vec![0.0; 2];
        assert_eq!(
            d.on_results(&forged),
            Err(ResultsRejection::NotSent {
                worker: "liar".into(),
                batch_id: to_a.batch_id
            })
        );
        assert_eq!(d.distrusted_workers(), vec!["liar"]);
        assert_eq!(
            d.take_events(),
            vec![DispatchEvent::WorkerDistrusted {
                worker: "liar".into(),
                batches: vec![to_liar.batch_id]
            }]
        );
        // Even its answer to its own batch is refused now; the batch goes to a.
        assert!(matches!(
            d.on_results(&answer(to_liar)),
            Err(ResultsRejection::Distrusted { .. })
        ));
        assert_eq!(
            d.rejected(),
            RejectedResults {
                not_sent: 1,
                distrusted: 1,
                ..RejectedResults::default()
            }
        );
        d.on_results(&answer(to_a)).unwrap();
        let again = d.poll(ms(10));
        assert_eq!(
            (again[0].worker.as_str(), again[0].batch_id),
            ("a", to_liar.batch_id)
        );
        d.on_results(&answer(&again[0])).unwrap();
        assert_eq!(
            d.take_finished()[0].1.as_ref().unwrap(),
            &vec![0.0, 10.0, 20.0, 30.0]
        );
    }

    #[test]
    fn a_failed_episode_is_retried_on_another_worker() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        d.on_status(&status("b", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        assert_eq!(sent.len(), 1);
        assert_eq!(sent[0].worker, "a");
        d.on_results(&episode_failed(&sent[0])).unwrap();
        // A repeat of the same failure is not a second one.
        d.on_results(&episode_failed(&sent[0])).unwrap();
        let again = d.poll(ms(10));
        assert_eq!(
            (again[0].worker.as_str(), again[0].batch_id),
            ("b", sent[0].batch_id)
        );
        assert!(matches!(
            &d.take_events()[..],
            [DispatchEvent::EpisodeRetried { worker, failures: 1, .. }] if worker == "a"
        ));
        d.on_results(&answer(&again[0])).unwrap();
        assert_eq!(d.take_finished()[0].1.as_ref().unwrap(), &vec![0.0, 10.0]);
    }

    #[test]
    fn episode_failures_are_bounded_then_the_job_fails_naming_them() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(0));
        for worker in ["a", "b", "c"] {
            d.on_status(&status(worker, WorkerStatus::STATE_IDLE, 1), ms(0));
        }
        // Failed on a, then on b, then on c: the third failure is the last.
        for (t, worker) in [(0, "a"), (10, "b"), (20, "c")] {
            let sent = d.poll(ms(t));
            assert_eq!(sent.len(), 1, "at {t} ms");
            assert_eq!(sent[0].worker, worker);
            d.on_results(&episode_failed(&sent[0])).unwrap();
        }
        match &d.take_finished()[0].1 {
            Err(
                error @ DistributedError::AttemptsExhausted {
                    failures,
                    workers,
                    worker,
                    kind,
                    ..
                },
            ) => {
                assert_eq!(*failures, 3);
                assert_eq!(
                    workers,
                    &vec!["a".to_owned(), "b".to_owned(), "c".to_owned()]
                );
                assert_eq!((worker.as_str(), *kind), ("c", FailureKind::EpisodeFailed));
                assert!(
                    error.to_string().contains("failed 3 times (on a, b, c)"),
                    "{error}"
                );
            }
            other => panic!("expected the attempts to be exhausted, got {other:?}"),
        }
    }

    #[test]
    fn a_failed_batch_waits_for_another_worker_then_fails_its_job() {
        let mut d = Dispatcher::new(config(), 0);
        submit(&mut d, 2, ms(0));
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(0));
        let sent = d.poll(ms(0));
        d.on_results(&episode_failed(&sent[0])).unwrap();
        // Not again to a, which is heard throughout; no other worker comes.
        for t in (100..5100).step_by(100) {
            d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(t));
            assert!(d.poll(ms(t)).is_empty(), "sent again at {t} ms");
            assert!(d.take_finished().is_empty(), "failed early, at {t} ms");
        }
        d.on_status(&status("a", WorkerStatus::STATE_IDLE, 1), ms(5100));
        d.poll(ms(5100));
        match &d.take_finished()[0].1 {
            Err(
                error @ DistributedError::NoOtherWorker {
                    failures: 1,
                    workers,
                    ..
                },
            ) => {
                assert_eq!(workers, &vec!["a".to_owned()]);
                assert!(
                    error.to_string().contains("no other worker took it"),
                    "{error}"
                );
            }
            other => panic!("expected no other worker, got {other:?}"),
        }
    }

    proptest! {
        /// Whatever the workers, deaths, duplicates and order of delivery, a job's
        /// fitness is every task's own, once.
        #[test]
        fn any_schedule_gives_every_fitness_once(
            n in 1u32..40,
            threads in prop::collection::vec(1u32..4, 1..4),
            events in prop::collection::vec((0usize..4, any::<bool>(), any::<bool>()), 1..200),
        ) {
            let mut d = Dispatcher::new(DispatchConfig { batches_in_flight: 2, ..config() }, 3);
            submit(&mut d, n, ms(0));
            let mut now = 0;
            let mut in_flight: Vec<EvaluationBatch> = Vec::new();
            let mut dead = vec![false; threads.len()];
            let mut outcome = None;
            let mut step = 0;
            while outcome.is_none() {
                let (pick, deliver, kill) = events[step % events.len()];
                step += 1;
                now += 100;
                for (w, &t) in threads.iter().enumerate() {
                    // The last worker never dies, so the job can always finish.
                    if kill && pick == w && w + 1 < threads.len() {
                        dead[w] = true;
                    }
                    if !dead[w] {
                        d.on_status(&status(&format!("w{w}"), WorkerStatus::STATE_BUSY, t), ms(now));
                    }
                }
                in_flight.extend(d.poll(ms(now)));
                if !in_flight.is_empty() {
                    let batch = in_flight.remove(pick % in_flight.len());
                    let alive = !dead[batch.worker[1..].parse::<usize>().unwrap()];
                    if alive && (deliver || step % 5 == 0) {
                        // The second copy is a repeat, refused as not outstanding.
                        let _ = d.on_results(&answer(&batch));
                        prop_assert!(d.on_results(&answer(&batch)).is_err());
                    } else if alive {
                        in_flight.push(batch);
                    }
                }
                outcome = d.take_finished().pop();
                prop_assert!(step < 10_000, "no progress");
            }
            let expected: Vec<f64> = (0..n).map(|i| 10.0 * f64::from(i)).collect();
            prop_assert_eq!(outcome.unwrap().1.unwrap(), expected);
        }
    }
}
