//! The wire contract of the foraging stack: message types, CDR, schemas and bags.
//!
//! Every message is a plain Rust struct whose fields follow its ROS 2 `.msg`
//! definition in order, so that serde with the `cdr-encoding` crate (what
//! `ros2-client` publishes with) produces exactly the bytes a C++ or Python ROS 2
//! node would. Modules are named after the ROS packages:
//!
//! * standard types: [`builtin_interfaces`], [`std_msgs`], [`rosgraph_msgs`],
//!   [`geometry_msgs`], [`sensor_msgs`], [`tf2_msgs`], [`visualization_msgs`]
//!   (definitions of ROS 2 Jazzy);
//! * our own interface package [`foraging_msgs`], whose `.msg` files next to
//!   this crate's `Cargo.toml` are the single source of truth (and build with
//!   colcon as a real ROS 2 package).
//!
//! [`RosMessage`] gives each type its ROS name and its `ros2msg` schema;
//! [`encode_cdr`] / [`decode_cdr`] convert to and from the serialized form stored
//! in bags; [`bag`] writes and reads MCAP files of the `ros2` profile;
//! [`type_hash`] computes each type's RIHS01 hash (REP 2011).
//!
//! [`topics`] is the registry of the stack's topics (name, message type and
//! [`qos`]) that nodes, bags and tests derive theirs from.
//!
//! [`atomic_file`] is the stack's one atomic file replacement, and [`kill_point`]
//! the test hook that kills the process in the middle of a write.
//!
//! [`version`] is the one place the software's version string comes from: every
//! binary's `--version` and every artefact the stack writes record it.
//!
//! With the feature `ros2`, every type also implements `ros2_client::Message`,
//! and [`ros`] holds the plumbing every node shares.

#[macro_use]
mod message;

pub mod atomic_file;
pub mod bag;
pub mod bounded_file;
mod cdr;

pub mod builtin_interfaces;
pub mod checksum_file;
pub mod foraging_msgs;
pub mod geometry_msgs;
pub mod kill_point;
pub mod qos;
#[cfg(feature = "ros2")]
pub mod ros;
pub mod rosgraph_msgs;
pub mod seconds;
pub mod sensor_msgs;
pub mod std_msgs;
pub mod tf2_msgs;
pub mod threads;
pub mod topics;
pub mod type_hash;
pub mod version;
pub mod visualization_msgs;

pub use cdr::{
    CDR_BE_HEADER, CDR_LE_HEADER, CdrError, decode_cdr, encode_cdr, encode_cdr_into, try_encode_cdr,
};
pub use message::{RosMessage, SCHEMA_SEPARATOR};
pub use version::{SOFTWARE_VERSION, software, software_version};
