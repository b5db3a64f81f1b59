//! The DDS worker pool: a generation's episodes handed in batches to any number of
//! `sim_node` workers (`sim_node --worker`), which may join, leave or die at any
//! time, under the rules of [`evolution::distributed`].
//!
//! [`WorkerPool`]: one DDS participant on a thread of its own that runs the
//! [`Dispatcher`]; [`DdsEvaluator`]: a run's [`Evaluator`] on top of it;
//! [`DdsWorkers`]: the runner's [`Workers`] over DDS.

use std::sync::{Arc, mpsc};
use std::thread::{self, JoinHandle};
use std::time::{Duration, Instant};

use msgs::foraging_msgs::EpisodeTask;
use msgs::ros::ros2_client::ReadError;
use msgs::ros::{LogLevel, RosArgs, RosError, RosNode, RunningNode, ticker};
use msgs::topics;
use simulation::episode::EvolutionSetting;
use tokio::sync::mpsc as async_mpsc;

use evolution::distributed::{
    DispatchConfig, Dispatcher, DistributedError, JobId, ResultsRejection,
};
use evolution::ea::{EvaluationError, EvaluationRequest, Evaluator, RunIdentity};
use evolution::evaluation::{EvaluatorSetupError, Workers, check_over_dds, evolution_setting};
use evolution::experiment::Experiment;

/// `sim_node` workers over DDS, on the `ROS_DOMAIN_ID` domain: each run gets a
/// [`DdsEvaluator`] through a participant of its own (`evolution_node evolve
/// --workers dds`).
#[derive(Debug, Clone, Copy, Default)]
pub struct DdsWorkers {
    /// Timing and sizes of dispatching.
    pub dispatch: DispatchConfig,
}

impl Workers for DdsWorkers {
    /// Refuses an experiment whose reading of the model the batch message cannot
    /// carry ([`check_over_dds`]) before any DDS participant starts.
    fn evaluator(
        &self,
        experiment: &Experiment,
        identity: &RunIdentity,
    ) -> Result<Box<dyn Evaluator + Send + Sync>, EvaluatorSetupError> {
        check_over_dds(experiment)?;
        let pool = WorkerPool::connect(WorkerPoolOptions {
            dispatch: self.dispatch,
            ..WorkerPoolOptions::default()
        })?;
        Ok(Box::new(pool.evaluator(evolution_setting(
            experiment.simulation(),
            identity,
        ))))
    }
}

/// How often the dispatcher looks at the clock when no message comes.
const POLL_PERIOD: Duration = Duration::from_millis(20);

/// How to reach the workers.
#[derive(Debug, Clone)]
pub struct WorkerPoolOptions {
    /// DDS domain; `None`: `ROS_DOMAIN_ID` (default 0).
    pub domain_id: Option<u16>,
    /// Name of the evolution node's ROS node.
    pub node_name: String,
    /// Timing and batch sizes.
    pub dispatch: DispatchConfig,
}

impl Default for WorkerPoolOptions {
    fn default() -> Self {
        Self {
            domain_id: None,
            node_name: "evolution_node".into(),
            dispatch: DispatchConfig::default(),
        }
    }
}

type Reply = mpsc::Sender<Result<Vec<f64>, DistributedError>>;

struct Job {
    setting: EvolutionSetting,
    tasks: Vec<EpisodeTask>,
    genomes: Vec<Vec<f64>>,
    reply: Reply,
}

/// The DDS thread and the way to it; dropping the last handle stops the thread,
/// which disposes of the participant (peers see the node leave).
struct Connection {
    jobs: Option<async_mpsc::UnboundedSender<Job>>,
    thread: Option<JoinHandle<()>>,
}

impl Drop for Connection {
    fn drop(&mut self) {
        self.jobs = None;
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

/// The `sim_node` workers on a DDS domain, reached through one participant on a
/// thread of its own. Any number of [`DdsEvaluator`]s (runs evaluated at the same
/// time) share it; the participant leaves when the pool and its evaluators are
/// all dropped.
#[derive(Clone)]
pub struct WorkerPool {
    connection: Arc<Connection>,
}

impl WorkerPool {
    /// Joins the DDS domain and starts dispatching (workers are found as they
    /// announce themselves; none need be there yet).
    pub fn connect(options: WorkerPoolOptions) -> Result<WorkerPool, DistributedError> {
        let (jobs, incoming) = async_mpsc::unbounded_channel();
        let (ready, started) = mpsc::channel();
        let thread = thread::Builder::new()
            .name("dds-evaluator".into())
            .spawn(move || dispatch_thread(options, incoming, ready))
            .map_err(|source| DistributedError::Start {
                what: "the DDS thread",
                source: Arc::new(source),
            })?;
        let connection = Connection {
            jobs: Some(jobs),
            thread: Some(thread),
        };
        started.recv().map_err(|_| DistributedError::Stopped)??;
        Ok(WorkerPool {
            connection: Arc::new(connection),
        })
    }

    /// The evaluator of a run whose episodes are all simulated in `setting`.
    pub fn evaluator(&self, setting: EvolutionSetting) -> DdsEvaluator {
        DdsEvaluator {
            connection: Arc::clone(&self.connection),
            setting,
        }
    }
}

/// Evaluates a run's generations on the workers of a [`WorkerPool`]; the fitness
/// equals the in-process evaluator's, whichever workers ran which episodes.
#[derive(Clone)]
pub struct DdsEvaluator {
    connection: Arc<Connection>,
    setting: EvolutionSetting,
}

impl DdsEvaluator {
    /// The setting every episode is simulated in.
    pub fn setting(&self) -> &EvolutionSetting {
        &self.setting
    }
}

impl Evaluator for DdsEvaluator {
    fn evaluate(&self, requests: &[EvaluationRequest<'_>]) -> Result<Vec<f64>, EvaluationError> {
        let backend = |e: DistributedError| EvaluationError::Backend(Box::new(e));
        if let Some(first) = requests.first()
            && let Some(odd) = requests
                .iter()
                .find(|r| r.genome.len() != first.genome.len())
        {
            return Err(backend(DistributedError::GenomeLength {
                index: odd.index,
                expected: first.genome.len(),
                got: odd.genome.len(),
            }));
        }
        let (reply, answer) = mpsc::channel();
        let job = Job {
            setting: self.setting,
            tasks: requests
                .iter()
                .map(|r| EpisodeTask {
                    index: r.index,
                    seed: r.seed,
                })
                .collect(),
            genomes: requests.iter().map(|r| r.genome.to_vec()).collect(),
            reply,
        };
        let jobs = self.connection.jobs.as_ref().expect("set until dropped");
        jobs.send(job)
            .map_err(|_| backend(DistributedError::Stopped))?;
        answer
            .recv()
            .map_err(|_| backend(DistributedError::Stopped))?
            .map_err(backend)
    }
}

/// Samples of the workers' topics that could not be read, counted and logged:
/// a peer's malformed CDR must not stop the evaluation.
#[derive(Default)]
struct Unreadable {
    count: u64,
}

impl Unreadable {
    fn note(&mut self, node: &RosNode, what: &str, error: &ReadError) {
        self.count += 1;
        node.log(
            LogLevel::Warn,
            &format!("unreadable {what} ignored ({} so far): {error}", self.count),
        );
    }
}

/// A batch-id prefix unlikely to be another evolution node's.
fn session_id() -> u32 {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.subsec_nanos() ^ (d.as_secs() as u32))
        .unwrap_or(0);
    nanos.rotate_left(16) ^ std::process::id()
}

fn dispatch_thread(
    options: WorkerPoolOptions,
    incoming: async_mpsc::UnboundedReceiver<Job>,
    ready: mpsc::Sender<Result<(), DistributedError>>,
) {
    // The evolution node handles SIGINT / SIGTERM itself: this thread's node runs
    // until the evaluators are gone, with no signal handling of its own.
    let mut running = match RunningNode::start_on(
        options.domain_id,
        &options.node_name,
        "/",
        &RosArgs::default(),
    ) {
        Ok(running) => running,
        Err(e) => {
            let _ = ready.send(Err(DistributedError::dds(e)));
            return;
        }
    };
    let endpoints = (|| {
        let node = running.node_mut();
        Ok::<_, msgs::ros::RosError>((
            topics::BATCHES.publisher(node)?,
            topics::WORKERS.subscription(node)?,
            topics::RESULTS.subscription(node)?,
        ))
    })();
    let (batches, statuses, results) = match endpoints {
        Ok(endpoints) => endpoints,
        Err(e) => {
            let _ = ready.send(Err(DistributedError::dds(e)));
            return;
        }
    };
    let _ = ready.send(Ok(()));
    let mut dispatcher = Dispatcher::new(options.dispatch, session_id());
    let node = running.node();
    running.block_on(async {
        let mut incoming = incoming;
        let mut replies: std::collections::BTreeMap<JobId, Reply> = Default::default();
        let start = Instant::now();
        let mut unreadable = Unreadable::default();
        let mut ticker = ticker(POLL_PERIOD);
        loop {
            tokio::select! {
                job = incoming.recv() => match job {
                    Some(job) => {
                        let id = dispatcher.submit(job.setting, job.tasks, job.genomes, start.elapsed());
                        replies.insert(id, job.reply);
                    }
                    None => break,
                },
                received = statuses.async_take() => match received {
                    Ok((status, _)) => dispatcher.on_status(&status, start.elapsed()),
                    Err(e) => unreadable.note(node, "heartbeat", &e),
                },
                received = results.async_take() => match received {
                    Ok((done, _)) => match dispatcher.on_results(&done) {
                        Ok(()) => {}
                        // Repeats after a resend are part of the protocol.
                        Err(rejection @ ResultsRejection::UnknownBatch { .. }) => {
                            node.log(LogLevel::Debug, &format!("ignored: {rejection}"));
                        }
                        Err(rejection) => node.log(
                            LogLevel::Warn,
                            &format!("ignored: {rejection} ({} suspect results so far)", dispatcher.rejected().suspect()),
                        ),
                    },
                    Err(e) => unreadable.note(node, "results", &e),
                },
                _ = ticker.tick() => {}
            }
            let sent = dispatcher.poll(start.elapsed());
            for event in dispatcher.take_events() {
                node.log(LogLevel::Warn, &event.to_string());
            }
            for batch in sent {
                if let Err(e) = batches.publish(batch) {
                    let error = DistributedError::dds(RosError::write("a batch", e));
                    for (_, reply) in std::mem::take(&mut replies) {
                        let _ = reply.send(Err(error.clone()));
                    }
                }
            }
            for (id, outcome) in dispatcher.take_finished() {
                if let Some(reply) = replies.remove(&id) {
                    let _ = reply.send(outcome);
                }
            }
        }
    });
    drop((batches, statuses, results));
    drop(running);
}
