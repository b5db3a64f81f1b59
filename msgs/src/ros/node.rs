//! One ROS 2 node over DDS: context on the right domain, name and namespace from
//! the command line, rosout logging, the background spinner.

use std::future::Future;

use ros2_client::{
    Context, ContextOptions, MessageTypeName, Name, Node, NodeName, NodeOptions, Publisher,
    QosProfile, RosoutRaw, Subscription,
};
use serde::Serialize;
use serde::de::DeserializeOwned;

use super::graph::Matches;
use super::security::Security;
use super::{LogLevel, RosArgs, RosError};
use crate::RosMessage;

/// Environment variable holding the DDS domain, as in every ROS 2 distribution.
pub const DOMAIN_ID_VARIABLE: &str = "ROS_DOMAIN_ID";

/// Highest domain id whose RTPS ports stay below 65536 with the default port
/// mapping (ROS 2 documents 0..=232 on Linux).
pub const MAX_DOMAIN_ID: u16 = 232;

/// Reads `ROS_DOMAIN_ID` (unset or empty: domain 0).
pub fn domain_id_from_env() -> Result<u16, RosError> {
    match std::env::var(DOMAIN_ID_VARIABLE) {
        Err(_) => Ok(0),
        Ok(text) => parse_domain_id(&text),
    }
}

/// Parses a domain id, `""` meaning 0.
pub fn parse_domain_id(text: &str) -> Result<u16, RosError> {
    let text = text.trim();
    if text.is_empty() {
        return Ok(0);
    }
    match text.parse::<u16>() {
        Ok(id) if id <= MAX_DOMAIN_ID => Ok(id),
        _ => Err(RosError::DomainId(text.to_owned())),
    }
}

/// A running ROS 2 node and the DDS participant it lives in.
///
/// Dropping it (after the async runtime that runs its spinner has stopped, see
/// [`RosNode::spinner`]) disposes of its readers and writers and the
/// participant, so peers see it leave at once.
pub struct RosNode {
    // Field order is drop order: the node before the context that owns the
    // DDS participant.
    node: Node,
    context: Context,
    remap: RosArgs,
    log_level: LogLevel,
    matches: Matches,
    security: Security,
}

impl RosNode {
    /// Creates the node `default_name` (unless `-r __node:=` renames it) in
    /// namespace `default_namespace` (unless `-r __ns:=`), on the domain of
    /// `ROS_DOMAIN_ID`, with rosout logging; secured when `ROS_SECURITY_ENABLE`
    /// asks for it (see [`super::security`]).
    pub fn new(
        default_name: &str,
        default_namespace: &str,
        ros_args: &RosArgs,
    ) -> Result<RosNode, RosError> {
        Self::on_domain(
            domain_id_from_env()?,
            default_name,
            default_namespace,
            ros_args,
        )
    }

    /// [`RosNode::new`] on an explicit domain.
    pub fn on_domain(
        domain_id: u16,
        default_name: &str,
        default_namespace: &str,
        ros_args: &RosArgs,
    ) -> Result<RosNode, RosError> {
        let name = ros_args.node_name.as_deref().unwrap_or(default_name);
        let namespace = ros_args.namespace.as_deref().unwrap_or(default_namespace);
        let namespace = if namespace.is_empty() { "/" } else { namespace };
        let node_name = NodeName::new(namespace, name)
            .map_err(|e| RosError::Name(format!("{namespace} {name}: {e}")))?;
        let security = Security::from_env(ros_args.enclave.as_deref())?;
        let context = participant(domain_id, &security)?;
        let full_name = node_name.fully_qualified_name();
        let node = context
            .new_node(node_name, NodeOptions::new().enable_rosout(true))
            .map_err(|source| RosError::Node {
                name: full_name,
                source,
            })?;
        let node = RosNode {
            node,
            context,
            remap: ros_args.clone(),
            log_level: ros_args.log_level.unwrap_or(LogLevel::Info),
            matches: Matches::default(),
            security,
        };
        match &node.security {
            Security::Off => {}
            Security::Enclave { name, directory } => node.log(
                LogLevel::Info,
                &format!("DDS Security: enclave {name} ({})", directory.display()),
            ),
            Security::Unsecured { reason } => node.log(
                LogLevel::Warn,
                &format!("DDS Security asked for but not used (permissive): {reason}"),
            ),
        }
        Ok(node)
    }

    /// Whether and how the node's participant is secured.
    pub fn security(&self) -> &Security {
        &self.security
    }

    /// The background task that keeps the node's view of the graph up to date
    /// (which remote readers and writers match its own, see
    /// [`RosNode::subscription_count`]): spawn it on the async runtime. It ends
    /// when the runtime shuts down.
    ///
    /// This is not ros2-client's `Spinner`, which would also subscribe to
    /// `/clock` with a wrong type (see the `graph` module); the node therefore
    /// offers no parameter services (its parameters come from the command line).
    pub fn spinner(&mut self) -> Result<impl Future<Output = ()> + Send + 'static, RosError> {
        Ok(self
            .matches
            .clone()
            .follow(self.context.domain_participant()))
    }

    /// Remote subscriptions matched with `publisher` (needs the
    /// [`RosNode::spinner`] running).
    pub fn subscription_count<T: Serialize>(&self, publisher: &Publisher<T>) -> usize {
        self.matches.readers_of(publisher.guid())
    }

    /// Remote publishers matched with `subscription` (needs the
    /// [`RosNode::spinner`] running).
    pub fn publisher_count<T: 'static>(&self, subscription: &Subscription<T>) -> usize {
        self.matches.writers_of(subscription.guid())
    }

    /// The ros2-client node, for anything not wrapped here.
    pub fn node(&self) -> &Node {
        &self.node
    }

    /// The DDS domain the node is on.
    pub fn domain_id(&self) -> u16 {
        self.context.domain_id()
    }

    /// Fully qualified name, e.g. `/footbot_0/controller_node`.
    pub fn fully_qualified_name(&self) -> String {
        self.node.fully_qualified_name()
    }

    /// The topic `name` (relative names resolve in the node's namespace, after
    /// the command line's remappings) of type `T`, on DDS as `rt/...` with type
    /// name `pkg::msg::dds_::Name_`.
    pub fn topic<T: RosMessage>(
        &self,
        name: &str,
        qos: &QosProfile,
    ) -> Result<ros2_client::dds::rustdds::Topic, RosError> {
        let name = self.remap.remap(name);
        let full = match (name.starts_with('/'), self.node.namespace()) {
            (true, _) => name.to_owned(),
            (false, "/" | "") => format!("/{name}"),
            (false, namespace) => format!("{namespace}/{name}"),
        };
        let parsed = Name::parse(&full).map_err(|e| RosError::Name(format!("{full}: {e}")))?;
        self.node
            .create_topic(&parsed, MessageTypeName::new(T::PACKAGE, T::NAME), qos)
            .map_err(|source| RosError::Endpoint {
                what: "topic",
                topic: full,
                source,
            })
    }

    /// A publisher of `T` on topic `name` (see [`RosNode::topic`]).
    pub fn publisher<T: RosMessage + Serialize>(
        &mut self,
        name: &str,
        qos: &QosProfile,
    ) -> Result<Publisher<T>, RosError> {
        let topic = self.topic::<T>(name, qos)?;
        self.node
            .create_publisher(&topic, Some(qos.clone()))
            .map_err(|source| RosError::Endpoint {
                what: "publisher",
                topic: name.to_owned(),
                source,
            })
    }

    /// A subscription to `T` on topic `name` (see [`RosNode::topic`]).
    pub fn subscription<T: RosMessage + DeserializeOwned + 'static>(
        &mut self,
        name: &str,
        qos: &QosProfile,
    ) -> Result<Subscription<T>, RosError> {
        let topic = self.topic::<T>(name, qos)?;
        self.node
            .create_subscription(&topic, Some(qos.clone()))
            .map_err(|source| RosError::Endpoint {
                what: "subscription",
                topic: name.to_owned(),
                source,
            })
    }

    /// Logs `message` to stderr and to `/rosout`, if `level` reaches the
    /// `--log-level` threshold.
    pub fn log(&self, level: LogLevel, message: &str) {
        if level < self.log_level {
            return;
        }
        let name = self.fully_qualified_name();
        eprintln!("[{level:?}] [{name}]: {message}");
        let level = match level {
            LogLevel::Debug => ros2_client::log::LogLevel::Debug,
            LogLevel::Info => ros2_client::log::LogLevel::Info,
            LogLevel::Warn => ros2_client::log::LogLevel::Warn,
            LogLevel::Error => ros2_client::log::LogLevel::Error,
            LogLevel::Fatal => ros2_client::log::LogLevel::Fatal,
        };
        let stamp = self.node.time_now_not_simulated().into();
        self.node
            .logging_handle()
            .rosout_raw(stamp, level, &name, message, file!(), "", line!());
    }
}

/// The DDS participant on `domain_id`, secured with the enclave's files when
/// `security` says so.
fn participant(domain_id: u16, security: &Security) -> Result<Context, RosError> {
    let options = ContextOptions::new().domain_id(domain_id);
    match security {
        Security::Off | Security::Unsecured { .. } => Context::with_options(options)
            .map_err(|source| RosError::Participant { domain_id, source }),
        // RustDDS's built-in plugins on the files' standard names. SROS2 keys are
        // not encrypted, and RustDDS reads no password.
        #[cfg(feature = "security")]
        Security::Enclave { name, directory } => Context::with_options(
            options.enable_security(directory, String::new()),
        )
        .map_err(|source| RosError::SecuredParticipant {
            domain_id,
            enclave: name.clone(),
            directory: directory.display().to_string(),
            source,
        }),
        // `Security::resolve` gives no enclave without the feature.
        #[cfg(not(feature = "security"))]
        Security::Enclave { .. } => Err(super::security::SecurityError::NotBuilt.into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn domain_ids_are_read_as_ros_does() {
        assert_eq!(parse_domain_id("").unwrap(), 0);
        assert_eq!(parse_domain_id(" 42 ").unwrap(), 42);
        assert_eq!(parse_domain_id("232").unwrap(), MAX_DOMAIN_ID);
        for bad in ["233", "-1", "seven", "70000"] {
            assert!(matches!(parse_domain_id(bad), Err(RosError::DomainId(_))));
        }
    }
}
