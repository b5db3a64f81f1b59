//! [`ArenaPhysics`]: the world of one episode — walls, foot-bots and objects — stepped
//! one control tick at a time as ARGoS's dynamics2d steps it.

use glam::DVec2;

use super::disc::Disc;
use super::disc_world::DiscWorld;
use super::servo::Servo;
use super::{
    BODY_FRICTION, BODY_WALL_FRICTION, DriveTarget, OBJECT_MAX_FRICTION_FORCE,
    OBJECT_MAX_FRICTION_TORQUE, OBJECT_MOMENT_OF_INERTIA, OBJECT_SLIDE_VELOCITY,
    ROBOT_DYNAMIC_MASS, ROBOT_MAX_DRIVE_FORCE, ROBOT_MAX_DRIVE_TORQUE, ROBOT_MOMENT_OF_INERTIA,
    SOLVER_ITERATIONS, SUBSTEPS_PER_TICK,
};
use crate::arena::{Area, Floor};
use crate::body::{OBJECT_MASS, OBJECT_RADIUS, Point, Pose, ROBOT_RADIUS};

/// How the physics is stepped within a control tick (whose length is the
/// simulation setting's,
/// [`SimulationSetting::tick_seconds`](crate::episode::SimulationSetting::tick_seconds)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicsParams {
    /// Physics sub-steps per tick (default [`SUBSTEPS_PER_TICK`], ARGoS dynamics2d's 10).
    pub substeps: u32,
    /// Solver passes in each sub-step (ARGoS dynamics2d: 10).
    pub solver_iterations: usize,
    /// Speed an object on the slope slides down at by itself, m/s along −y
    /// (default 0.5, [`OBJECT_SLIDE_VELOCITY`]; a reading the paper leaves open).
    pub slide_speed: f64,
    /// Friction coefficient of a contact between two bodies: robot–robot,
    /// robot–object, object–object (default [`BODY_FRICTION`], ARGoS's 0.7 × 0.7).
    pub body_friction: f64,
    /// Friction coefficient of a contact between a body and a wall (default
    /// [`BODY_WALL_FRICTION`], ARGoS's 0.7 × 0.1).
    pub wall_friction: f64,
}

/// Physics parameters that cannot be simulated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PhysicsError {
    /// A speed or coefficient is negative, NaN or infinite.
    #[error("{name} must be a finite number ≥ 0, got {value}")]
    NotFiniteNonNegative {
        /// The parameter.
        name: &'static str,
        /// Its value.
        value: f64,
    },
}

impl Default for PhysicsParams {
    fn default() -> Self {
        PhysicsParams::DEFAULT
    }
}

impl PhysicsParams {
    /// ARGoS's dynamics2d as the paper ran it: 10 sub-steps of 10 solver passes, the
    /// default slide speed and ARGoS's contact frictions.
    pub const DEFAULT: PhysicsParams = PhysicsParams {
        substeps: SUBSTEPS_PER_TICK,
        solver_iterations: SOLVER_ITERATIONS,
        slide_speed: -OBJECT_SLIDE_VELOCITY,
        body_friction: BODY_FRICTION,
        wall_friction: BODY_WALL_FRICTION,
    };

    /// Checks the slide speed and the contact frictions: finite and non-negative.
    pub fn validate(&self) -> Result<(), PhysicsError> {
        let values = [
            ("slide_speed", self.slide_speed),
            ("body_friction", self.body_friction),
            ("wall_friction", self.wall_friction),
        ];
        for (name, value) in values {
            if !(value.is_finite() && value >= 0.0) {
                return Err(PhysicsError::NotFiniteNonNegative { name, value });
            }
        }
        Ok(())
    }
}

/// Where the bodies of one episode live: the four walls, the foot-bots and the objects,
/// stepped one control tick at a time.
pub struct ArenaPhysics {
    params: PhysicsParams,
    bodies: DiscBodies,
}

/// The disc world with the arena's bookkeeping: which disc is which.
struct DiscBodies {
    world: DiscWorld,
    robots: Vec<usize>,
    objects: Vec<usize>,
}

/// The floor's velocity under `p` on the paper's arena: the slope carries objects down
/// at `slide_speed`.
fn areas_ground_velocity(p: DVec2, slide_speed: f64) -> DVec2 {
    if Area::at(p.y) == Area::Slope {
        DVec2::new(0.0, -slide_speed)
    } else {
        DVec2::ZERO
    }
}

fn flat_ground_velocity(_: DVec2, _: f64) -> DVec2 {
    DVec2::ZERO
}

impl ArenaPhysics {
    /// An empty arena on `floor`, stepped in control ticks of `tick_seconds`: four
    /// walls, no robots, no objects.
    pub fn new(params: PhysicsParams, tick_seconds: f64, floor: Floor) -> ArenaPhysics {
        let dt = tick_seconds / f64::from(params.substeps.max(1));
        let ground = match floor {
            Floor::Areas => areas_ground_velocity,
            Floor::Flat => flat_ground_velocity,
        };
        let bodies = DiscBodies {
            world: DiscWorld::new(
                dt,
                params.solver_iterations.max(1),
                ground,
                params.slide_speed,
                (params.body_friction, params.wall_friction),
            ),
            robots: Vec::new(),
            objects: Vec::new(),
        };
        ArenaPhysics { params, bodies }
    }

    /// The parameters this world steps with.
    pub fn params(&self) -> PhysicsParams {
        self.params
    }

    /// Adds a foot-bot at `pose`, at rest; returns its index.
    pub fn add_robot(&mut self, pose: Pose) -> usize {
        let d = &mut self.bodies;
        let disc = Disc::new(
            DVec2::new(pose.x, pose.y),
            pose.heading,
            ROBOT_RADIUS,
            ROBOT_DYNAMIC_MASS,
            ROBOT_MOMENT_OF_INERTIA,
        );
        let servo = Servo::new(ROBOT_MAX_DRIVE_FORCE, ROBOT_MAX_DRIVE_TORQUE);
        let index = d.world.add(disc, servo, false);
        d.robots.push(index);
        d.robots.len() - 1
    }

    /// Adds an object at `at`, at rest; returns its index.
    pub fn add_object(&mut self, at: Point) -> usize {
        let d = &mut self.bodies;
        let disc = Disc::new(
            DVec2::new(at.x, at.y),
            0.0,
            OBJECT_RADIUS,
            OBJECT_MASS,
            OBJECT_MOMENT_OF_INERTIA,
        );
        let servo = Servo::new(OBJECT_MAX_FRICTION_FORCE, OBJECT_MAX_FRICTION_TORQUE);
        let index = d.world.add(disc, servo, true);
        d.objects.push(index);
        d.objects.len() - 1
    }

    /// Number of robots.
    pub fn robot_count(&self) -> usize {
        self.bodies.robots.len()
    }

    /// Number of objects (parked ones included).
    pub fn object_count(&self) -> usize {
        self.bodies.objects.len()
    }

    /// Sets the velocity robot `robot`'s drive aims at until the next call (ARGoS sets
    /// its control body's velocity once per tick).
    pub fn set_drive(&mut self, robot: usize, target: DriveTarget) {
        let d = &mut self.bodies;
        let servo = &mut d.world.servos[d.robots[robot]];
        servo.target_v = DVec2::new(target.vx, target.vy);
        servo.target_w = target.omega;
    }

    /// Robot `robot`'s pose now (heading in (−π, π]).
    pub fn robot_pose(&self, robot: usize) -> Pose {
        let d = &self.bodies;
        let disc = &d.world.discs[d.robots[robot]];
        Pose {
            x: disc.p.x,
            y: disc.p.y,
            heading: disc.a,
        }
    }

    /// Robot `robot`'s linear velocity (m/s) and angular velocity (rad/s) now.
    pub fn robot_velocity(&self, robot: usize) -> ([f64; 2], f64) {
        let d = &self.bodies;
        let disc = &d.world.discs[d.robots[robot]];
        ([disc.v.x, disc.v.y], disc.w)
    }

    /// Object `object`'s centre now (meaningless while it is parked).
    pub fn object_position(&self, object: usize) -> Point {
        let d = &self.bodies;
        let p = d.world.discs[d.objects[object]].p;
        Point { x: p.x, y: p.y }
    }

    /// Object `object`'s linear velocity, m/s.
    pub fn object_velocity(&self, object: usize) -> [f64; 2] {
        let d = &self.bodies;
        let v = d.world.discs[d.objects[object]].v;
        [v.x, v.y]
    }

    /// Whether object `object` takes part in the physics (false while parked).
    pub fn object_is_active(&self, object: usize) -> bool {
        let d = &self.bodies;
        d.world.discs[d.objects[object]].enabled
    }

    /// Takes object `object` out of the world (delivered, waiting for a free spot).
    pub fn park_object(&mut self, object: usize) {
        let d = &mut self.bodies;
        d.world.disable(d.objects[object]);
    }

    /// Puts object `object` at `at`, at rest, taking part in the physics.
    pub fn place_object(&mut self, object: usize, at: Point) {
        let d = &mut self.bodies;
        d.world.place(d.objects[object], DVec2::new(at.x, at.y));
    }

    /// Advances the world by one control tick of `substeps` sub-steps.
    pub fn step_tick(&mut self) {
        let substeps = self.params.substeps.max(1);
        for _ in 0..substeps {
            self.bodies.world.step();
        }
    }
}
