//! The worker's ROS 2 node: heartbeats, batches in, results out, with the episodes
//! computed on a thread of their own so the heartbeat never waits for them.

use std::convert::Infallible;
use std::sync::mpsc;
use std::thread;

use msgs::foraging_msgs::{EvaluationBatch, EvaluationResults, WorkerStatus};
use msgs::ros::ros2_client::{Publisher, ReadError, Subscription};
use msgs::ros::{Ended, LogLevel, RosArgs, RosError, RosNode, RunningNode, ticker};
use msgs::topics;
use tokio::sync::mpsc as async_mpsc;

use super::error::WorkerError;
use super::evaluate::evaluate_batch;
use super::fault;
use super::protocol::HEARTBEAT_PERIOD;
use super::queue::{Arrival, BatchQueue};

/// How a worker runs.
#[derive(Debug, Clone)]
pub struct WorkerOptions {
    /// The worker's name, unique among the workers of one evolution (batches are
    /// addressed by it); also its ROS node name unless `-r __node:=` renames it.
    pub name: String,
    /// Episodes evaluated in parallel (threads of its rayon pool).
    pub threads: usize,
    /// The `--ros-args` section of the command line.
    pub ros_args: RosArgs,
}

/// A name unique on this machine and, with the host name, across machines:
/// `sim_worker_<host>_<pid>`, in the characters ROS names allow.
pub fn default_worker_name() -> String {
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname").unwrap_or_default();
    let host: String = host
        .trim()
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    format!("sim_worker_{host}_{}", std::process::id())
}

/// Runs a worker until SIGINT or SIGTERM, then announces that it leaves.
pub fn run_worker(options: WorkerOptions) -> Result<(), WorkerError> {
    let armed_fault = fault::check().map_err(WorkerError::UnknownFault)?;
    let count = msgs::threads::ThreadCount::for_this_machine(options.threads);
    let threads = count.threads;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(|i| format!("episodes-{i}"))
        .build()
        .map_err(WorkerError::Threads)?;
    let mut running = RunningNode::start(&options.name, "/", &options.ros_args)?;
    if let Some(warning) = count.warning() {
        running.node().log(LogLevel::Warn, &warning);
    }
    if let Some(armed) = armed_fault {
        running.node().log(
            LogLevel::Warn,
            &format!("test hook {}: {armed:?}", fault::WORKER_FAULT_VARIABLE),
        );
    }

    // Episodes run on their own thread: batches go there, results come back.
    let (to_compute, batches) = mpsc::channel::<EvaluationBatch>();
    let (computed, results) = async_mpsc::unbounded_channel::<EvaluationResults>();
    let name = options.name.clone();
    let compute = thread::Builder::new()
        .name("batches".into())
        .spawn(move || {
            for batch in batches {
                fault::before_batch();
                let outcome = fault::tamper(pool.install(|| evaluate_batch(&batch, &name)));
                if computed.send(outcome).is_err() {
                    break;
                }
            }
        })
        .map_err(|source| WorkerError::Start {
            what: "the batch thread",
            source,
        })?;

    let outcome = Worker::new(
        running.node_mut(),
        &options.name,
        threads as u32,
        to_compute,
        results,
    )
    .and_then(|mut worker| {
        let ended = running.until_shutdown(async |node| worker.serve(node).await)?;
        match ended {
            Ended::Done(Err(error)) => Err(error),
            Ended::Signalled(_) => worker.leave(running.node()),
        }
    });
    drop(running);
    // An episode still running ends with the process; don't wait for it.
    drop(compute);
    outcome
}

/// The worker's side of the protocol: its endpoints, its queue of batches and
/// the channels to and from the batch thread.
struct Worker<'a> {
    name: &'a str,
    threads: u32,
    heartbeats: Publisher<WorkerStatus>,
    results_out: Publisher<EvaluationResults>,
    batches_in: Subscription<EvaluationBatch>,
    queue: BatchQueue,
    to_compute: mpsc::Sender<EvaluationBatch>,
    results: async_mpsc::UnboundedReceiver<EvaluationResults>,
}

impl<'a> Worker<'a> {
    fn new(
        node: &mut RosNode,
        name: &'a str,
        threads: u32,
        to_compute: mpsc::Sender<EvaluationBatch>,
        results: async_mpsc::UnboundedReceiver<EvaluationResults>,
    ) -> Result<Worker<'a>, WorkerError> {
        Ok(Worker {
            name,
            threads,
            heartbeats: topics::WORKERS.publisher(node)?,
            results_out: topics::RESULTS.publisher(node)?,
            batches_in: topics::BATCHES.subscription(node)?,
            queue: BatchQueue::new(name),
            to_compute,
            results,
        })
    }

    /// The node loop: answers batches and heartbeats until DDS fails (or a
    /// shutdown signal drops it).
    async fn serve(&mut self, node: &RosNode) -> Result<Infallible, WorkerError> {
        let (name, threads) = (self.name, self.threads);
        let mut undecodable = 0u64;
        let mut ticker = ticker(HEARTBEAT_PERIOD);
        node.log(
            LogLevel::Info,
            &format!("worker {name} ready with {threads} threads"),
        );
        loop {
            tokio::select! {
                _ = ticker.tick() => {
                    publish(&self.heartbeats, self.queue.status(threads), "heartbeat")?;
                }
                received = self.batches_in.async_take() => {
                    let batch = match received {
                        Ok((batch, _)) => batch,
                        Err(ReadError::Deserialization { reason }) => {
                            undecodable += 1;
                            node.log(
                                LogLevel::Warn,
                                &format!("undecodable batch ignored ({undecodable} so far): {reason}"),
                            );
                            continue;
                        }
                        Err(e) => return Err(RosError::read("batches", e).into()),
                    };
                    let forged = fault::forged(&batch, name);
                    match self.queue.receive(batch) {
                        Arrival::NotMine => {
                            if let Some(forged) = forged {
                                publish(&self.results_out, forged, "results")?;
                            }
                        }
                        Arrival::AlreadyFinished(done) => publish(&self.results_out, done, "results")?,
                        Arrival::Refused(refusal) => {
                            node.log(LogLevel::Warn, &refusal.error);
                            publish(&self.results_out, refusal, "results")?;
                        }
                        Arrival::Queued | Arrival::AlreadyHeld => {}
                    }
                }
                Some(done) = self.results.recv() => {
                    self.queue.finish(&done);
                    if !done.error.is_empty() {
                        node.log(LogLevel::Error, &format!("batch {}: {}", done.batch_id, done.error));
                    }
                    publish(&self.results_out, done, "results")?;
                }
            }
            if let Some(batch) = self.queue.start_next() {
                node.log(
                    LogLevel::Debug,
                    &format!("batch {}: {} episodes", batch.batch_id, batch.tasks.len()),
                );
                publish(&self.heartbeats, self.queue.status(threads), "heartbeat")?;
                self.to_compute
                    .send(batch)
                    .map_err(|_| WorkerError::ComputeStopped)?;
            }
        }
    }

    /// Announces that the worker leaves (after a shutdown signal).
    fn leave(&self, node: &RosNode) -> Result<(), WorkerError> {
        let mut leaving = self.queue.status(self.threads);
        leaving.state = WorkerStatus::STATE_LEAVING;
        publish(&self.heartbeats, leaving, "heartbeat")?;
        node.log(LogLevel::Info, &format!("worker {} leaves", self.name));
        Ok(())
    }
}

fn publish<T: msgs::ros::ros2_client::Message + std::fmt::Debug>(
    publisher: &Publisher<T>,
    message: T,
    what: &str,
) -> Result<(), WorkerError> {
    publisher
        .publish(message)
        .map_err(|e| RosError::write(what, e).into())
}
