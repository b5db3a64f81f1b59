//! The foraging simulator: arena, foot-bots and objects (ARGoS dynamics2d physics),
//! sensors, episodes, and constructed scenes.

pub mod arena;
pub mod body;
pub mod command_line;
pub mod episode;
pub mod locomotion;
pub mod node;
pub mod physics;
pub mod placement;
pub mod scene;
pub mod sensors;
pub mod slope;
pub mod trial;
pub mod worker;
