//! The arena's bodies and how they move: foot-bots driven by force-limited velocity
//! servos, objects held by force-limited floor friction, and the four walls — as ARGoS's
//! dynamics2d engine (Chipmunk 6.0.2) computes them.
//!
//! A foot-bot's wheels do not push on the floor: a servo (ARGoS's pivot and gear joints
//! to a "control body") drives the body towards the velocity the wheels ask for, with at
//! most [`ROBOT_MAX_DRIVE_FORCE`] and [`ROBOT_MAX_DRIVE_TORQUE`]; an object is held
//! towards the floor's velocity (zero, or [`OBJECT_SLIDE_VELOCITY`] on the slope) with at
//! most [`OBJECT_MAX_FRICTION_FORCE`] and [`OBJECT_MAX_FRICTION_TORQUE`]. The servos are
//! solved together with the contacts, by sequential impulses, in every sub-step.
//! `docs/MODEL.md` gives the source of every constant; F1–F16 are its ARGoS facts (§11).

mod contact;
mod disc;
mod disc_world;
mod drive;
mod servo;
mod world;

pub use drive::DriveTarget;
pub use world::{ArenaPhysics, PhysicsError, PhysicsParams};

/// Most force a foot-bot's drive exerts to reach the commanded velocity, newtons (ARGoS
/// foot-bot dynamics2d model: `FOOTBOT_MAX_FORCE = 15`; F5).
pub const ROBOT_MAX_DRIVE_FORCE: f64 = 15.0;
/// Most torque a foot-bot's drive exerts to reach the commanded turn rate, N·m (ARGoS:
/// `FOOTBOT_MAX_TORQUE = 150`; F5).
pub const ROBOT_MAX_DRIVE_TORQUE: f64 = 150.0;
/// Mass a foot-bot translates with, kg: the 1.6 kg body and its gripper, a second body of
/// a twentieth of that tied rigidly to it (ARGoS; F1, F10).
pub const ROBOT_DYNAMIC_MASS: f64 = crate::body::ROBOT_MASS * (1.0 + 1.0 / 20.0);
/// Moment of inertia a foot-bot turns with, kg·m²: body and gripper each get
/// `cpMomentForCircle(1.6, 0, 2R)` = 2·m·R² (ARGoS passes the diameter where Chipmunk
/// expects the radius; F9, F10).
pub const ROBOT_MOMENT_OF_INERTIA: f64 =
    2.0 * (2.0 * crate::body::ROBOT_MASS * crate::body::ROBOT_RADIUS * crate::body::ROBOT_RADIUS);
/// Moment of inertia of an object, kg·m²: `cpMomentForCircle(m, 0, 2r)` = 2·m·r² (F11).
pub const OBJECT_MOMENT_OF_INERTIA: f64 =
    2.0 * crate::body::OBJECT_MASS * crate::body::OBJECT_RADIUS * crate::body::OBJECT_RADIUS;
/// Most force the floor's friction exerts on an object, newtons (ARGoS dynamics2d
/// `cylinder_linear_friction` = 1.49; F12): a pushed object stops almost at once.
pub const OBJECT_MAX_FRICTION_FORCE: f64 = 1.49;
/// Most torque the floor's friction exerts on an object, N·m (ARGoS
/// `cylinder_angular_friction` = 1.49; F12).
pub const OBJECT_MAX_FRICTION_TORQUE: f64 = 1.49;
/// Velocity an object on the slope slides at by itself, m/s along y
/// **[MODEL.md §2 decision: a steady 0.5 m/s along −y]**: the floor-friction servo holds it
/// to this velocity instead of to rest. The default of [`PhysicsParams::slide_speed`]
/// (its magnitude), which an experiment may change.
pub const OBJECT_SLIDE_VELOCITY: f64 = -0.5;
/// Contact friction of a foot-bot's material (ARGoS foot-bot model `u = 0.7`; F8).
pub const FOOTBOT_FRICTION: f64 = 0.7;
/// Contact friction of an object's material (ARGoS cylinder model `u = 0.7`; F11).
pub const OBJECT_FRICTION: f64 = 0.7;
/// Contact friction of a wall's material (ARGoS static box `u = 0.1`; F13). Chipmunk
/// multiplies the two materials' values (F14): robot–wall 0.07, robot–robot 0.49.
pub const WALL_FRICTION: f64 = 0.1;
/// Contact friction of two touching bodies (robot–robot, robot–object, object–object),
/// the product of their materials' (F14): 0.7 × 0.7 as f64 computes it (0.48999…94).
/// The default of [`PhysicsParams::body_friction`].
pub const BODY_FRICTION: f64 = FOOTBOT_FRICTION * OBJECT_FRICTION;
/// Contact friction of a body (robot or object) touching a wall, the product of the
/// materials' (F14): 0.7 × 0.1 as f64 computes it (0.06999…99). The default of
/// [`PhysicsParams::wall_friction`].
pub const BODY_WALL_FRICTION: f64 = FOOTBOT_FRICTION * WALL_FRICTION;
/// Overlap Chipmunk tolerates before pushing bodies apart, metres (ARGoS sets
/// `collisionSlop = 0.1`; F15): the few millimetres of overlap made at impact persist.
pub const COLLISION_SLOP: f64 = 0.1;
/// Fraction of an overlap beyond the slop left after one second (Chipmunk's default
/// `collisionBias = 0.9^60`; F15).
pub const COLLISION_BIAS: f64 = 0.001_797_010_299_914_434;
/// Sub-steps for which a pair that stopped touching keeps its contact impulses for warm
/// starting (Chipmunk's default `collisionPersistence = 3`, `cpSpace.c`).
pub const COLLISION_PERSISTENCE: u64 = 3;
/// Solver passes per sub-step (ARGoS dynamics2d `iterations = 10`; F15, F16).
pub const SOLVER_ITERATIONS: usize = 10;
/// Physics sub-steps per control tick (MODEL.md §5; ARGoS dynamics2d's default, 10).
pub const SUBSTEPS_PER_TICK: u32 = 10;
