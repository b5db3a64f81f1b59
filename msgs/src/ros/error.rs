//! Errors of the node plumbing. Each DDS failure keeps ros2-client's error as
//! its source, so a caller can tell, say, an undecodable sample
//! ([`RosError::is_undecodable`]) from a closed reader, and `{:#}` (anyhow) or
//! [`error_chain`] print the whole story.

use ros2_client::{CreateError, NodeCreateError, ReadError, WriteError};

/// What can go wrong setting up or running a node.
#[derive(Debug, thiserror::Error)]
pub enum RosError {
    /// A malformed `--ros-args` section.
    #[error("ROS arguments: {0}")]
    Arguments(String),
    /// `ROS_DOMAIN_ID` is not a number in 0..=232.
    #[error("ROS_DOMAIN_ID `{0}` is not a domain id in 0..=232")]
    DomainId(String),
    /// An invalid node, namespace or topic name.
    #[error("invalid ROS name: {0}")]
    Name(String),
    /// The node's async runtime could not be started.
    #[error("cannot start the async runtime")]
    Runtime(#[source] std::io::Error),
    /// The SIGINT / SIGTERM handlers could not be installed.
    #[error("cannot wait for signals")]
    Signals(#[source] std::io::Error),
    /// The DDS participant could not be created.
    #[error("DDS: cannot join domain {domain_id}")]
    Participant {
        /// The domain.
        domain_id: u16,
        /// ros2-client's reason.
        #[source]
        source: CreateError,
    },
    /// DDS Security was asked for and cannot be set up (see [`super::security`]).
    #[error("DDS Security")]
    Security(#[from] super::security::SecurityError),
    /// The secured DDS participant could not be created: RustDDS refused the
    /// enclave's files (a bad certificate, key, signature or document, or
    /// permissions that do not grant the domain).
    #[error(
        "DDS Security: cannot join domain {domain_id} with enclave {enclave} ({directory}); \
         check its files (docs/SECURITY.md)"
    )]
    SecuredParticipant {
        /// The domain.
        domain_id: u16,
        /// The enclave's name.
        enclave: String,
        /// The enclave's directory.
        directory: String,
        /// ros2-client's (RustDDS's) reason.
        #[source]
        source: CreateError,
    },
    /// The ROS node could not be created in the participant.
    #[error("DDS: cannot create the node {name}")]
    Node {
        /// The node's fully qualified name.
        name: String,
        /// ros2-client's reason.
        #[source]
        source: NodeCreateError,
    },
    /// A topic, publisher or subscription could not be created.
    #[error("DDS: cannot create the {what} of {topic}")]
    Endpoint {
        /// `topic`, `publisher` or `subscription`.
        what: &'static str,
        /// The topic's full name.
        topic: String,
        /// ros2-client's reason.
        #[source]
        source: CreateError,
    },
    /// A sample could not be read.
    #[error("DDS: cannot read {what}")]
    Read {
        /// What was being read (a topic, or a kind of message).
        what: String,
        /// ros2-client's reason.
        #[source]
        source: ReadError,
    },
    /// A sample could not be published.
    #[error("DDS: cannot publish {what}")]
    Write {
        /// What was being published.
        what: String,
        /// ros2-client's reason (without the sample).
        #[source]
        source: WriteError<()>,
    },
}

impl RosError {
    /// The failure to read `what`.
    pub fn read(what: impl Into<String>, source: ReadError) -> RosError {
        RosError::Read {
            what: what.into(),
            source,
        }
    }

    /// The failure to publish `what` (the unsent sample is dropped).
    pub fn write<D>(what: impl Into<String>, source: WriteError<D>) -> RosError {
        RosError::Write {
            what: what.into(),
            source: source.forget_data(),
        }
    }

    /// Whether this is a sample whose CDR could not be decoded: a peer's bad
    /// data, after which the reader goes on with the next sample.
    pub fn is_undecodable(&self) -> bool {
        matches!(
            self,
            RosError::Read {
                source: ReadError::Deserialization { .. },
                ..
            }
        )
    }
}

/// `error` and its sources on one line, `: `-separated (as anyhow's `{:#}`):
/// for logs and messages that carry an error as text.
pub fn error_chain(error: &dyn std::error::Error) -> String {
    let mut text = error.to_string();
    let mut source = error.source();
    while let Some(cause) = source {
        text.push_str(": ");
        text.push_str(&cause.to_string());
        source = cause.source();
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dds_failure_keeps_its_reason() {
        let error = RosError::read(
            "commands",
            ReadError::Deserialization {
                reason: "truncated".into(),
            },
        );
        assert!(error.is_undecodable());
        assert_eq!(
            error_chain(&error),
            "DDS: cannot read commands: read deserialization error: truncated"
        );
        let closed = RosError::read("commands", ReadError::Closed);
        assert!(!closed.is_undecodable());
        let write = RosError::write("a command", WriteError::WouldBlock { data: 7_u32 });
        assert_eq!(
            error_chain(&write),
            "DDS: cannot publish a command: write would block / timed out"
        );
    }
}
