//! The arena's bodies in rapier2d: foot-bots driven by force-limited velocity motors,
//! objects held by force-limited ground friction, and the four walls.
//!
//! This is how ARGoS's dynamics2d engine models a top-down world, rebuilt on rapier2d:
//! a foot-bot's wheels do not push on the floor; a "control" constraint drives the body
//! towards the velocity the wheels ask for, with at most [`ROBOT_MAX_DRIVE_FORCE`]
//! (and [`ROBOT_MAX_DRIVE_TORQUE`]); an object is dragged towards its resting velocity
//! (zero on flat ground, [`OBJECT_SLIDE_VELOCITY`] on the slope) with at most
//! [`OBJECT_MAX_FRICTION_FORCE`]. Both are applied as capped impulses before every
//! physics sub-step; rapier solves the contacts.

mod drive;
mod world;

pub use drive::{DriveTarget, capped_impulse};
pub use world::{ArenaPhysics, PhysicsParams};

/// Most force a foot-bot's drive exerts to reach the commanded velocity, newtons
/// (ARGoS dynamics2d foot-bot model: `FOOTBOT_MAX_FORCE = 15`). It is why a robot can
/// push an object readily but cannot shove another robot that holds its ground.
pub const ROBOT_MAX_DRIVE_FORCE: f64 = 15.0;
/// Most torque a foot-bot's drive exerts to reach the commanded turn rate, N·m
/// (ARGoS dynamics2d foot-bot model: `FOOTBOT_MAX_TORQUE = 150`).
pub const ROBOT_MAX_DRIVE_TORQUE: f64 = 150.0;
/// Most force the floor's friction exerts on an object, newtons (SPEC §2, ARGoS
/// dynamics2d: 1.49 N): a pushed object stops almost at once when let go.
pub const OBJECT_MAX_FRICTION_FORCE: f64 = 1.49;
/// Most torque the floor's friction exerts on an object, N·m **[decision]**: that of
/// kinetic friction on a uniform disc, (2/3)·F·r.
pub const OBJECT_MAX_FRICTION_TORQUE: f64 =
    2.0 / 3.0 * OBJECT_MAX_FRICTION_FORCE * crate::body::OBJECT_RADIUS;
/// Velocity an object on the slope slides at by itself, m/s along y
/// **[SPEC §2 decision: a steady 0.5 m/s along −y]**.
pub const OBJECT_SLIDE_VELOCITY: f64 = -0.5;
/// Coulomb friction coefficient between any two bodies in contact **[decision]**
/// (rapier's default; ARGoS's chipmunk shapes use similar values).
pub const CONTACT_FRICTION: f64 = 0.5;
/// Thickness of the wall colliders, metres: thick enough that nothing tunnels through.
pub const WALL_THICKNESS: f64 = 0.2;
