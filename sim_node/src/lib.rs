//! The foraging simulator: arena, foot-bots and objects (ARGoS dynamics2d physics),
//! sensors, episodes, and constructed scenes.
//!
//! With the feature `ros2` (on by default), [`node`] and the [`worker`] run the
//! simulator as ROS 2 nodes over DDS; without it the crate is the in-process
//! simulator (and the batch conversions the evolution node shares) alone.

pub mod arena;
pub mod body;
#[cfg(feature = "ros2")]
pub mod command_line;
pub mod episode;
pub mod locomotion;
#[cfg(feature = "ros2")]
pub mod node;
pub mod physics;
pub mod placement;
pub mod scene;
pub mod sensors;
pub mod slope;
pub mod trial;
pub mod worker;
