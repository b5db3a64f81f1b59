//! What every node of the stack shares to be a ROS 2 node (feature `ros2`).
//!
//! * [`RosArgs`]: the `--ros-args` section of a command line (parameters,
//!   name and namespace remapping, log level), split from the program's flags;
//! * [`RosNode`]: the ros2-client node on the `ROS_DOMAIN_ID` domain, with
//!   rosout logging, typed topic helpers and its own spinner (ros2-client's
//!   would put a second type on `/clock`);
//! * [`RunningNode`]: the main loop skeleton every node shares — the async
//!   runtime and the spinner, the node's work raced against
//!   [`shutdown_signal`] (SIGINT / SIGTERM, so a node drops its participant and
//!   peers see it leave), the drop order; with [`ticker`], the wake policy of
//!   periodic work, and [`exit_status`], a node binary's exit;
//! * [`qos`]: the DDS profile of a [`crate::qos::Qos`], and the typed
//!   publishers and subscriptions of the registry's [`crate::topics`];
//! * [`security`]: DDS Security from an SROS2 keystore, as `ROS_SECURITY_*` and
//!   `--enclave` ask (compiled in by the `security` feature).
//!
//! A node's `main` is outlined at [`RunningNode`].

mod args;
mod error;
mod graph;
mod node;
pub mod qos;
mod running;
pub mod security;
mod shutdown;

/// The stamps of control ticks (defined with `builtin_interfaces/Time`, as bags
/// recorded without DDS need them too).
pub use crate::builtin_interfaces::{stamp_of_tick, tick_of_stamp};
pub use args::{LogLevel, ParamValue, RosArgs};
pub use error::{RosError, error_chain};
pub use node::{DOMAIN_ID_VARIABLE, MAX_DOMAIN_ID, RosNode, domain_id_from_env, parse_domain_id};
pub use running::{
    Ended, LAST_SAMPLES_GRACE, RunningNode, exit_status, let_last_samples_arrive, ticker,
};
pub use shutdown::{Shutdown, shutdown_signal};

/// The ros2-client crate at the version the stack uses.
pub use ros2_client;
