//! Clean shutdown on SIGINT / SIGTERM.
//!
//! Without a handler the process dies at the signal and its DDS participant
//! vanishes silently; peers then believe it alive until its lease expires. A
//! node instead awaits [`shutdown_signal`] next to its work
//! ([`RunningNode::until_shutdown`](super::RunningNode::until_shutdown)),
//! returns from its async main, and drops its [`RosNode`](super::RosNode),
//! which tells every peer it has left.

use tokio::signal::unix::{SignalKind, signal};

/// The signal that asked the process to stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shutdown {
    /// SIGINT (Ctrl-C).
    Interrupt,
    /// SIGTERM (`kill`, process managers, `ros2 launch` on exit).
    Terminate,
}

impl Shutdown {
    /// Exit status of a process stopped by this signal (128 + its number).
    pub fn exit_code(self) -> u8 {
        match self {
            Shutdown::Interrupt => 130,
            Shutdown::Terminate => 143,
        }
    }
}

/// Resolves at the first SIGINT or SIGTERM. Call it inside a tokio runtime;
/// the handlers are installed when it is first polled.
pub async fn shutdown_signal() -> std::io::Result<Shutdown> {
    let mut interrupt = signal(SignalKind::interrupt())?;
    let mut terminate = signal(SignalKind::terminate())?;
    tokio::select! {
        _ = interrupt.recv() => Ok(Shutdown::Interrupt),
        _ = terminate.recv() => Ok(Shutdown::Terminate),
    }
}
