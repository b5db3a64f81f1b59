//! What a build without DDS says: the nodes, `--workers dds` and the bag tools
//! that talk DDS are compiled in by each crate's `ros2` feature (on by default);
//! a build without it refuses that work with one message, instead of trying.

use std::process::ExitCode;

use thiserror::Error;

/// Work that needs DDS, asked of a program built without the `ros2` feature.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
#[error(
    "{work} needs DDS, but this {program} was built without the ros2 feature: build it with its default features"
)]
pub struct WithoutRos2 {
    /// The program (`sim_node`, `evolution_node`).
    pub program: &'static str,
    /// The work asked for, as the command line names it (`--workers dds`, `bag
    /// play`, or the node itself).
    pub work: &'static str,
}

impl WithoutRos2 {
    /// A node binary built without the feature: it cannot run at all.
    pub fn node(program: &'static str) -> WithoutRos2 {
        WithoutRos2 {
            program,
            work: "a ROS 2 node",
        }
    }

    /// Says so on stderr (`program: message`); the exit status of a failure.
    pub fn exit(self) -> ExitCode {
        eprintln!("{}: {self}", self.program);
        ExitCode::FAILURE
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_message_names_the_work_and_the_program() {
        assert_eq!(
            WithoutRos2::node("sim_node").to_string(),
            "a ROS 2 node needs DDS, but this sim_node was built without the ros2 feature: \
             build it with its default features"
        );
        let dds = WithoutRos2 {
            program: "evolution_node",
            work: "--workers dds",
        };
        assert!(
            dds.to_string()
                .starts_with("--workers dds needs DDS, but this evolution_node")
        );
    }
}
