//! Errors of the node plumbing.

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
    /// DDS refused to create an entity or to send or receive.
    #[error("DDS: {0}")]
    Dds(String),
}
