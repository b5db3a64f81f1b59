//! [`ArenaPhysics`]: the world of one episode — walls, foot-bots and objects — stepped
//! one control tick at a time by the chosen [`Engine`].

use glam::DVec2;

use super::disc::Disc;
use super::disc_world::DiscWorld;
use super::rapier_world::RapierWorld;
use super::servo::Servo;
use super::{
    BODY_FRICTION, BODY_WALL_FRICTION, DriveTarget, OBJECT_MAX_FRICTION_FORCE,
    OBJECT_MAX_FRICTION_TORQUE, OBJECT_MOMENT_OF_INERTIA, OBJECT_SLIDE_VELOCITY,
    ROBOT_DYNAMIC_MASS, ROBOT_MAX_DRIVE_FORCE, ROBOT_MAX_DRIVE_TORQUE, ROBOT_MOMENT_OF_INERTIA,
    SOLVER_ITERATIONS, SUBSTEPS_PER_TICK,
};
use crate::arena::{Area, Floor};
use crate::body::{OBJECT_MASS, OBJECT_RADIUS, Point, Pose, ROBOT_RADIUS};

/// Which physics computes the contacts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Engine {
    /// ARGoS's dynamics2d as Chipmunk 6.0.2 steps it: drives and floor friction are
    /// force-limited velocity servos solved with the contacts by sequential impulses,
    /// friction per material and multiplied, overlaps within 0.1 m left alone.
    #[default]
    Dynamics2d,
    /// The first pass's rapier2d world (drives as impulses outside the solver, friction
    /// 0.5 for every pair), kept to measure what the change did.
    Rapier,
}

/// How the physics is stepped within a control tick (whose length is the
/// simulation setting's,
/// [`SimulationSetting::tick_seconds`](crate::episode::SimulationSetting::tick_seconds)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PhysicsParams {
    /// Physics sub-steps per tick (default [`SUBSTEPS_PER_TICK`], ARGoS dynamics2d's 10).
    pub substeps: u32,
    /// Solver passes in each sub-step (ARGoS dynamics2d: 10).
    pub solver_iterations: usize,
    /// Which physics.
    pub engine: Engine,
    /// Speed an object on the slope slides down at by itself, m/s along −y
    /// (default 0.5, [`OBJECT_SLIDE_VELOCITY`]; a reading the paper leaves open).
    pub slide_speed: f64,
    /// Friction coefficient of a contact between two bodies: robot–robot,
    /// robot–object, object–object (default [`BODY_FRICTION`], ARGoS's 0.7 × 0.7;
    /// [`Engine::Dynamics2d`] only).
    pub body_friction: f64,
    /// Friction coefficient of a contact between a body and a wall (default
    /// [`BODY_WALL_FRICTION`], ARGoS's 0.7 × 0.1; [`Engine::Dynamics2d`] only).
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
    /// A contact friction other than ARGoS's asked of the rapier engine, whose
    /// contacts all have friction 0.5.
    #[error(
        "{name} applies to the dynamics2d engine only (rapier's contacts all have friction 0.5)"
    )]
    FrictionWithRapier {
        /// The parameter.
        name: &'static str,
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
        engine: Engine::Dynamics2d,
        slide_speed: -OBJECT_SLIDE_VELOCITY,
        body_friction: BODY_FRICTION,
        wall_friction: BODY_WALL_FRICTION,
    };

    /// Checks the slide speed and the contact frictions: finite and non-negative, and
    /// the frictions ARGoS's unless the engine is [`Engine::Dynamics2d`].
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
        if self.engine == Engine::Rapier {
            if self.body_friction != BODY_FRICTION {
                return Err(PhysicsError::FrictionWithRapier {
                    name: "body_friction",
                });
            }
            if self.wall_friction != BODY_WALL_FRICTION {
                return Err(PhysicsError::FrictionWithRapier {
                    name: "wall_friction",
                });
            }
        }
        Ok(())
    }

    /// The first pass's physics exactly: rapier2d, 10 sub-steps, 1 solver iteration.
    pub fn first_pass() -> PhysicsParams {
        PhysicsParams {
            solver_iterations: 1,
            engine: Engine::Rapier,
            ..PhysicsParams::default()
        }
    }
}

/// Where the bodies of one episode live: the four walls, the foot-bots and the objects,
/// stepped one control tick at a time.
pub struct ArenaPhysics {
    params: PhysicsParams,
    world: World,
}

enum World {
    Discs(Box<DiscBodies>),
    Rapier(Box<RapierWorld>),
}

/// The [`Engine::Dynamics2d`] world with the arena's bookkeeping: which disc is which.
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

macro_rules! dispatch {
    ($self:expr, $discs:ident => $d:expr, $rapier:ident => $r:expr) => {
        match &$self.world {
            World::Discs($discs) => $d,
            World::Rapier($rapier) => $r,
        }
    };
}

macro_rules! dispatch_mut {
    ($self:expr, $discs:ident => $d:expr, $rapier:ident => $r:expr) => {
        match &mut $self.world {
            World::Discs($discs) => $d,
            World::Rapier($rapier) => $r,
        }
    };
}

impl ArenaPhysics {
    /// An empty arena on `floor`, stepped in control ticks of `tick_seconds`: four
    /// walls, no robots, no objects.
    pub fn new(params: PhysicsParams, tick_seconds: f64, floor: Floor) -> ArenaPhysics {
        let world = match params.engine {
            Engine::Dynamics2d => {
                let dt = tick_seconds / f64::from(params.substeps.max(1));
                let ground = match floor {
                    Floor::Areas => areas_ground_velocity,
                    Floor::Flat => flat_ground_velocity,
                };
                World::Discs(Box::new(DiscBodies {
                    world: DiscWorld::new(
                        dt,
                        params.solver_iterations.max(1),
                        ground,
                        params.slide_speed,
                        (params.body_friction, params.wall_friction),
                    ),
                    robots: Vec::new(),
                    objects: Vec::new(),
                }))
            }
            Engine::Rapier => {
                World::Rapier(Box::new(RapierWorld::new(params, tick_seconds, floor)))
            }
        };
        ArenaPhysics { params, world }
    }

    /// The parameters this world steps with.
    pub fn params(&self) -> PhysicsParams {
        self.params
    }

    /// Adds a foot-bot at `pose`, at rest; returns its index.
    pub fn add_robot(&mut self, pose: Pose) -> usize {
        dispatch_mut!(self, d => {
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
        }, r => r.add_robot(pose))
    }

    /// Adds an object at `at`, at rest; returns its index.
    pub fn add_object(&mut self, at: Point) -> usize {
        dispatch_mut!(self, d => {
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
        }, r => r.add_object(at))
    }

    /// Number of robots.
    pub fn robot_count(&self) -> usize {
        dispatch!(self, d => d.robots.len(), r => r.robot_count())
    }

    /// Number of objects (parked ones included).
    pub fn object_count(&self) -> usize {
        dispatch!(self, d => d.objects.len(), r => r.object_count())
    }

    /// Sets the velocity robot `robot`'s drive aims at until the next call (ARGoS sets
    /// its control body's velocity once per tick).
    pub fn set_drive(&mut self, robot: usize, target: DriveTarget) {
        dispatch_mut!(self, d => {
            let servo = &mut d.world.servos[d.robots[robot]];
            servo.target_v = DVec2::new(target.vx, target.vy);
            servo.target_w = target.omega;
        }, r => r.set_drive(robot, target))
    }

    /// Robot `robot`'s pose now (heading in (−π, π]).
    pub fn robot_pose(&self, robot: usize) -> Pose {
        dispatch!(self, d => {
            let disc = &d.world.discs[d.robots[robot]];
            Pose { x: disc.p.x, y: disc.p.y, heading: disc.a }
        }, r => r.robot_pose(robot))
    }

    /// Robot `robot`'s linear velocity (m/s) and angular velocity (rad/s) now.
    pub fn robot_velocity(&self, robot: usize) -> ([f64; 2], f64) {
        dispatch!(self, d => {
            let disc = &d.world.discs[d.robots[robot]];
            ([disc.v.x, disc.v.y], disc.w)
        }, r => r.robot_velocity(robot))
    }

    /// Object `object`'s centre now (meaningless while it is parked).
    pub fn object_position(&self, object: usize) -> Point {
        dispatch!(self, d => {
            let p = d.world.discs[d.objects[object]].p;
            Point { x: p.x, y: p.y }
        }, r => r.object_position(object))
    }

    /// Object `object`'s linear velocity, m/s.
    pub fn object_velocity(&self, object: usize) -> [f64; 2] {
        dispatch!(self, d => {
            let v = d.world.discs[d.objects[object]].v;
            [v.x, v.y]
        }, r => r.object_velocity(object))
    }

    /// Whether object `object` takes part in the physics (false while parked).
    pub fn object_is_active(&self, object: usize) -> bool {
        dispatch!(self, d => d.world.discs[d.objects[object]].enabled, r => r.object_is_active(object))
    }

    /// Takes object `object` out of the world (delivered, waiting for a free spot).
    pub fn park_object(&mut self, object: usize) {
        dispatch_mut!(self, d => d.world.disable(d.objects[object]), r => r.park_object(object))
    }

    /// Puts object `object` at `at`, at rest, taking part in the physics.
    pub fn place_object(&mut self, object: usize, at: Point) {
        dispatch_mut!(self, d => d.world.place(d.objects[object], DVec2::new(at.x, at.y)),
            r => r.place_object(object, at))
    }

    /// Advances the world by one control tick of `substeps` sub-steps.
    pub fn step_tick(&mut self) {
        let substeps = self.params.substeps.max(1);
        dispatch_mut!(self, d => {
            for _ in 0..substeps {
                d.world.step();
            }
        }, r => r.step_tick())
    }
}
