//! A node's main loop skeleton, written once for every node of the stack: the
//! async runtime, the [`RosNode`] with its spinner, the node's work raced
//! against SIGINT / SIGTERM, the wake policy of periodic work, the drop order
//! that lets peers see the node leave, and the exit status of a node binary.

use std::fmt::Display;
use std::future::Future;
use std::process::ExitCode;
use std::time::Duration;

use tokio::time::{Interval, MissedTickBehavior};

use super::{RosArgs, RosError, RosNode, Shutdown, shutdown_signal};

/// A [`RosNode`] with its spinner running on a current-thread async runtime.
///
/// Dropping it stops the runtime (and with it the spinner and any task left on
/// it) first, then disposes of the node's participant, so peers see the node
/// leave at once. Readers and writers made on the node are best dropped before
/// it.
///
/// A node keeps only its own logic:
///
/// ```no_run
/// # use msgs::ros::{Ended, RosArgs, RosError, RosNode, RunningNode};
/// # async fn work(_: &mut RosNode) -> u32 { 0 }
/// # fn main() -> Result<(), RosError> {
/// let (own, ros) = RosArgs::split(std::env::args_os())?;
/// // clap parses RosArgs::clap_args(own, &ros) ...
/// let mut running = RunningNode::start("my_node", "/", &ros)?;
/// let ended = running.until_shutdown(async |node| work(node).await)?;
/// drop(running); // stops the spinner, then disposes of the participant
/// match ended {
///     Ended::Done(answer) => println!("{answer}"),
///     Ended::Signalled(signal) => std::process::exit(signal.exit_code().into()),
/// }
/// # Ok(()) }
/// ```
pub struct RunningNode {
    // Field order is drop order: the runtime (which holds the spinner) before the
    // node, whose participant must outlive it.
    runtime: tokio::runtime::Runtime,
    node: RosNode,
}

/// How [`RunningNode::until_shutdown`]'s work ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ended<T> {
    /// The work finished with this.
    Done(T),
    /// A signal stopped the work first (the work's future was dropped at one of
    /// its awaits).
    Signalled(Shutdown),
}

impl RunningNode {
    /// Starts the node `default_name` in `default_namespace` on the domain of
    /// `ROS_DOMAIN_ID` (see [`RosNode::new`]) and its spinner.
    pub fn start(
        default_name: &str,
        default_namespace: &str,
        ros_args: &RosArgs,
    ) -> Result<RunningNode, RosError> {
        Self::start_on(None, default_name, default_namespace, ros_args)
    }

    /// [`RunningNode::start`] on `domain_id`, or on `ROS_DOMAIN_ID`'s when `None`.
    pub fn start_on(
        domain_id: Option<u16>,
        default_name: &str,
        default_namespace: &str,
        ros_args: &RosArgs,
    ) -> Result<RunningNode, RosError> {
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .map_err(RosError::Runtime)?;
        let mut node = match domain_id {
            Some(domain_id) => {
                RosNode::on_domain(domain_id, default_name, default_namespace, ros_args)
            }
            None => RosNode::new(default_name, default_namespace, ros_args),
        }?;
        runtime.spawn(node.spinner()?);
        Ok(RunningNode { runtime, node })
    }

    /// The node, to log with.
    pub fn node(&self) -> &RosNode {
        &self.node
    }

    /// The node, to make readers and writers on.
    pub fn node_mut(&mut self) -> &mut RosNode {
        &mut self.node
    }

    /// Runs `work` on the node until it finishes or SIGINT / SIGTERM arrives,
    /// whichever comes first. A node whose loop must still say goodbye after the
    /// signal (a last message) does so after [`Ended::Signalled`]. Fails only if
    /// the signal handlers cannot be installed.
    pub fn until_shutdown<T>(
        &mut self,
        work: impl AsyncFnOnce(&mut RosNode) -> T,
    ) -> Result<Ended<T>, RosError> {
        let node = &mut self.node;
        self.runtime.block_on(async {
            tokio::select! {
                done = work(node) => Ok(Ended::Done(done)),
                signal = shutdown_signal() => signal.map(Ended::Signalled).map_err(RosError::Signals),
            }
        })
    }

    /// Runs `work` to its end on the node's runtime, with no signal handling:
    /// for a node that lives on a thread of a program which handles its signals
    /// itself.
    pub fn block_on<F: Future>(&self, work: F) -> F::Output {
        self.runtime.block_on(work)
    }
}

/// How long a node keeps its writers after publishing its last samples.
///
/// A reliable sample lost on the way (a full socket buffer on a busy host) is
/// sent again only while its writer lives: RustDDS heartbeats a reader that is
/// behind every 100 ms, and the reader asks for what it misses. A writer
/// dropped at once takes its unrepaired samples with it, so a recorder waiting
/// for the episode's end would wait forever. ros2-client's publishers do not
/// offer DDS's wait for acknowledgements, so the node waits this long instead,
/// with its publishers alive: five rounds of repair.
pub const LAST_SAMPLES_GRACE: Duration = Duration::from_millis(500);

/// Waits [`LAST_SAMPLES_GRACE`], inside the node's runtime (its spinner and the
/// DDS threads keep serving repairs meanwhile).
pub async fn let_last_samples_arrive() {
    tokio::time::sleep(LAST_SAMPLES_GRACE).await;
}

/// The timer of a node loop's periodic work (heartbeats, polls, free-running
/// ticks): it fires at once, then every `period`; a tick missed while the node
/// was busy is delayed, not made up in a burst. Use it inside the node's runtime.
pub fn ticker(period: Duration) -> Interval {
    let mut ticker = tokio::time::interval(period);
    ticker.set_missed_tick_behavior(MissedTickBehavior::Delay);
    ticker
}

/// A node binary's exit status: `result`'s, or, for an error, failure after
/// `program: error` (the whole chain, as anyhow's `{:#}`) on stderr.
pub fn exit_status<E: Display>(program: &str, result: Result<ExitCode, E>) -> ExitCode {
    match result {
        Ok(code) => code,
        Err(error) => {
            eprintln!("{program}: {error:#}");
            ExitCode::FAILURE
        }
    }
}
