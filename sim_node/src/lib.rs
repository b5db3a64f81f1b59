//! The foraging simulator: arena, foot-bots and objects (rapier2d), sensors and episodes.
#![deny(missing_docs)]

pub mod arena;
pub mod body;
pub mod episode;
pub mod locomotion;
pub mod node;
pub mod physics;
pub mod placement;
pub mod sensors;
pub mod slope;
pub mod trial;
pub mod worker;
