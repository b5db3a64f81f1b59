//! The foraging simulator: arena, foot-bots and objects (ARGoS dynamics2d physics),
//! the four sensor kinds, episodes as a pure function of scenario + seed +
//! controllers, constructed scenes, and trial recordings. A plain library, with no
//! DDS: `sim_node` serves it over DDS, the EA runs it in process, and the
//! `foraging-episode` command line runs one episode or scene.

pub mod arena;
pub mod body;
pub mod episode;
pub mod locomotion;
pub mod physics;
pub mod placement;
pub mod scene;
pub mod sensors;
pub mod slope;
pub mod trial;
