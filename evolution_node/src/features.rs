//! What this build can do: the work that needs DDS is compiled in by the `ros2`
//! feature (on by default); a build without it says so instead of trying.

use thiserror::Error;

/// Work that needs DDS, asked of a build without the `ros2` feature.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
#[error(
    "{0} needs DDS, but this evolution_node was built without the ros2 feature: build it with its default features"
)]
pub struct WithoutRos2(
    /// The work asked for, as the command line names it (`--workers dds`).
    pub &'static str,
);
