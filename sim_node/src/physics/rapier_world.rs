//! [`RapierWorld`]: the first pass's physics, one rapier2d world that owns the arena's
//! bodies and steps itself. Drives and floor friction are capped impulses applied before
//! each rapier step (outside its contact solver), and every contact has friction 0.5.
//! Kept only to compare against ([`super::Engine::Rapier`]): ARGoS's reference scenes
//! show where it differs (robots freeze against walls, cannot shove each other).

use rapier2d::prelude::*;

use super::drive::{capped_angular_impulse, capped_impulse};
use super::{
    DriveTarget, OBJECT_MAX_FRICTION_FORCE, PhysicsParams, ROBOT_MAX_DRIVE_FORCE,
    ROBOT_MAX_DRIVE_TORQUE,
};
use crate::arena::{ARENA_LENGTH, ARENA_WIDTH, Area, Floor};
use crate::body::{OBJECT_MASS, OBJECT_RADIUS, Point, Pose, ROBOT_MASS, ROBOT_RADIUS};

/// The first pass's floor-friction torque on an object: that of kinetic friction on a
/// uniform disc, (2/3)·F·r (ARGoS has 1.49 N·m).
const OBJECT_MAX_FRICTION_TORQUE: f64 = 2.0 / 3.0 * OBJECT_MAX_FRICTION_FORCE * OBJECT_RADIUS;
/// The first pass's Coulomb friction for every pair (rapier's default).
const CONTACT_FRICTION: f64 = 0.5;
/// Thickness of the wall colliders, metres: thick enough that nothing tunnels through.
const WALL_THICKNESS: f64 = 0.2;

/// Where the bodies of one episode live: a rapier2d world with the four walls, the
/// foot-bots and the objects, stepped one control tick at a time.
pub(super) struct RapierWorld {
    floor: Floor,
    world: PhysicsWorld,
    params: PhysicsParams,
    substep_dt: f64,
    robots: Vec<RigidBodyHandle>,
    drives: Vec<DriveTarget>,
    objects: Vec<RigidBodyHandle>,
    robot_inertia: f64,
    object_inertia: f64,
}

fn vector(x: f64, y: f64) -> Vector {
    Vector::new(x as Real, y as Real)
}

impl RapierWorld {
    /// An empty arena stepped in control ticks of `tick_seconds`: four walls, no
    /// robots, no objects.
    pub fn new(params: PhysicsParams, tick_seconds: f64, floor: Floor) -> RapierWorld {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        let substep_dt = tick_seconds / f64::from(params.substeps.max(1));
        world.integration_parameters.dt = substep_dt as Real;
        world.integration_parameters.num_solver_iterations = params.solver_iterations.max(1);

        let walls = world.insert_body(RigidBodyBuilder::fixed());
        let half = (WALL_THICKNESS / 2.0) as Real;
        let (w, l) = (ARENA_WIDTH as Real, ARENA_LENGTH as Real);
        // Each wall's inner face lies on the arena's boundary.
        let slabs = [
            (w / 2.0, -half, w / 2.0 + 2.0 * half, half),
            (w / 2.0, l + half, w / 2.0 + 2.0 * half, half),
            (-half, l / 2.0, half, l / 2.0 + 2.0 * half),
            (w + half, l / 2.0, half, l / 2.0 + 2.0 * half),
        ];
        for (cx, cy, hx, hy) in slabs {
            let collider = ColliderBuilder::cuboid(hx, hy)
                .translation(Vector::new(cx, cy))
                .friction(CONTACT_FRICTION as Real)
                .restitution(0.0);
            world.insert_collider(collider, Some(walls));
        }
        RapierWorld {
            floor,
            world,
            params,
            substep_dt,
            robots: Vec::new(),
            drives: Vec::new(),
            objects: Vec::new(),
            robot_inertia: ROBOT_MASS * ROBOT_RADIUS * ROBOT_RADIUS / 2.0,
            object_inertia: OBJECT_MASS * OBJECT_RADIUS * OBJECT_RADIUS / 2.0,
        }
    }

    fn insert_disc(
        &mut self,
        x: f64,
        y: f64,
        heading: f64,
        radius: f64,
        mass: f64,
    ) -> RigidBodyHandle {
        let body = RigidBodyBuilder::dynamic()
            .translation(vector(x, y))
            .rotation(heading as Real);
        let collider = ColliderBuilder::ball(radius as Real)
            .mass(mass as Real)
            .friction(CONTACT_FRICTION as Real)
            .restitution(0.0);
        self.world.insert(body, collider).0
    }

    /// Adds a foot-bot at `pose`, at rest; returns its index.
    pub fn add_robot(&mut self, pose: Pose) -> usize {
        let handle = self.insert_disc(pose.x, pose.y, pose.heading, ROBOT_RADIUS, ROBOT_MASS);
        self.robots.push(handle);
        self.drives.push(DriveTarget::default());
        self.robots.len() - 1
    }

    /// Adds an object at `at`, at rest; returns its index.
    pub fn add_object(&mut self, at: Point) -> usize {
        let handle = self.insert_disc(at.x, at.y, 0.0, OBJECT_RADIUS, OBJECT_MASS);
        self.objects.push(handle);
        self.objects.len() - 1
    }

    /// Number of robots.
    pub fn robot_count(&self) -> usize {
        self.robots.len()
    }

    /// Number of objects (parked ones included).
    pub fn object_count(&self) -> usize {
        self.objects.len()
    }

    /// Sets the velocity robot `robot`'s drive aims at until the next call.
    pub fn set_drive(&mut self, robot: usize, target: DriveTarget) {
        self.drives[robot] = target;
    }

    /// Robot `robot`'s pose now.
    pub fn robot_pose(&self, robot: usize) -> Pose {
        let body = &self.world.bodies[self.robots[robot]];
        let t = body.translation();
        Pose {
            x: f64::from(t.x),
            y: f64::from(t.y),
            heading: f64::from(body.rotation().angle()),
        }
    }

    /// Robot `robot`'s linear velocity (m/s) and angular velocity (rad/s) now.
    pub fn robot_velocity(&self, robot: usize) -> ([f64; 2], f64) {
        let body = &self.world.bodies[self.robots[robot]];
        let v = body.linvel();
        ([f64::from(v.x), f64::from(v.y)], f64::from(body.angvel()))
    }

    /// Object `object`'s centre now (meaningless while it is parked).
    pub fn object_position(&self, object: usize) -> Point {
        let t = self.world.bodies[self.objects[object]].translation();
        Point {
            x: f64::from(t.x),
            y: f64::from(t.y),
        }
    }

    /// Object `object`'s linear velocity, m/s.
    pub fn object_velocity(&self, object: usize) -> [f64; 2] {
        let v = self.world.bodies[self.objects[object]].linvel();
        [f64::from(v.x), f64::from(v.y)]
    }

    /// Whether object `object` takes part in the physics (false while parked).
    pub fn object_is_active(&self, object: usize) -> bool {
        self.world.bodies[self.objects[object]].is_enabled()
    }

    /// Takes object `object` out of the world (delivered, waiting for a free spot).
    pub fn park_object(&mut self, object: usize) {
        self.world.bodies[self.objects[object]].set_enabled(false);
    }

    /// Puts object `object` at `at`, at rest, taking part in the physics.
    pub fn place_object(&mut self, object: usize, at: Point) {
        let body = &mut self.world.bodies[self.objects[object]];
        body.set_enabled(true);
        body.set_position(Pose2::new(vector(at.x, at.y), 0.0), true);
        body.set_linvel(Vector::ZERO, true);
        body.set_angvel(0.0, true);
    }

    /// Advances the world by one control tick: `substeps` rapier steps, each preceded by
    /// the drives' and the floor friction's capped impulses.
    pub fn step_tick(&mut self) {
        for _ in 0..self.params.substeps.max(1) {
            self.apply_drives();
            self.apply_floor_friction();
            self.world.step();
        }
    }

    fn apply_drives(&mut self) {
        let dt = self.substep_dt;
        for (handle, target) in self.robots.iter().zip(&self.drives) {
            // Read through `Index`: `IndexMut` marks a body as modified by the user, which
            // costs rapier work at the next step even if nothing changed.
            let body = &self.world.bodies[*handle];
            let v = body.linvel();
            let j = capped_impulse(
                ROBOT_MASS,
                [f64::from(v.x), f64::from(v.y)],
                [target.vx, target.vy],
                ROBOT_MAX_DRIVE_FORCE,
                dt,
            );
            let jw = capped_angular_impulse(
                self.robot_inertia,
                f64::from(body.angvel()),
                target.omega,
                ROBOT_MAX_DRIVE_TORQUE,
                dt,
            );
            if j != [0.0, 0.0] || jw != 0.0 {
                let body = &mut self.world.bodies[*handle];
                body.apply_impulse(vector(j[0], j[1]), true);
                body.apply_torque_impulse(jw as Real, true);
            }
        }
    }

    fn apply_floor_friction(&mut self) {
        let dt = self.substep_dt;
        for handle in &self.objects {
            let body = &self.world.bodies[*handle];
            if !body.is_enabled() {
                continue;
            }
            let y = f64::from(body.translation().y);
            let target_vy = if self.floor == Floor::Areas && Area::at(y) == Area::Slope {
                -self.params.slide_speed
            } else {
                0.0
            };
            let v = body.linvel();
            let (vx, vy) = (f64::from(v.x), f64::from(v.y));
            let omega = f64::from(body.angvel());
            if vx == 0.0 && vy == target_vy && omega == 0.0 {
                continue;
            }
            let j = capped_impulse(
                OBJECT_MASS,
                [vx, vy],
                [0.0, target_vy],
                OBJECT_MAX_FRICTION_FORCE,
                dt,
            );
            let jw = capped_angular_impulse(
                self.object_inertia,
                omega,
                0.0,
                OBJECT_MAX_FRICTION_TORQUE,
                dt,
            );
            let body = &mut self.world.bodies[*handle];
            body.apply_impulse(vector(j[0], j[1]), true);
            body.apply_torque_impulse(jw as Real, true);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settle(physics: &mut RapierWorld, ticks: u32) {
        for _ in 0..ticks {
            physics.step_tick();
        }
    }

    #[test]
    fn a_driven_robot_on_open_floor_moves_at_the_commanded_speed() {
        let mut physics = RapierWorld::new(PhysicsParams::first_pass(), 0.1, Floor::Areas);
        physics.add_robot(Pose {
            x: 1.0,
            y: 1.0,
            heading: std::f64::consts::FRAC_PI_2,
        });
        physics.set_drive(
            0,
            DriveTarget {
                vx: 0.0,
                vy: 0.5,
                omega: 0.0,
            },
        );
        // 1.6 kg to 0.5 m/s needs 0.8 N·s; 15 N × 0.01 s = 0.15 N·s per sub-step, so it
        // reaches full speed within the first tick (6 sub-steps) and then holds it.
        settle(&mut physics, 1);
        let p0 = physics.robot_pose(0);
        settle(&mut physics, 10);
        let p1 = physics.robot_pose(0);
        assert!(
            (p1.y - p0.y - 0.5).abs() < 1e-3,
            "moved {} in 1 s",
            p1.y - p0.y
        );
        assert!((p1.x - 1.0).abs() < 1e-4);
    }

    #[test]
    fn an_object_released_on_flat_ground_stops_almost_at_once() {
        let mut physics = RapierWorld::new(PhysicsParams::first_pass(), 0.1, Floor::Areas);
        physics.add_object(Point { x: 1.0, y: 5.5 });
        // Give it 0.5 m/s. Friction removes at most 1.49 N × 0.01 s / 0.1 kg = 0.149 m/s
        // per sub-step before rapier integrates, so the sub-steps run at 0.351, 0.202 and
        // 0.053 m/s, then 0: it slides 0.01 s × 0.606 m/s = 6.06 mm and stops within
        // 0.04 s (the continuous-time figure would be 0.5²/(2 × 14.9) = 8.4 mm).
        let handle = physics.objects[0];
        physics.world.bodies[handle].set_linvel(Vector::new(0.5, 0.0), true);
        settle(&mut physics, 1);
        let p = physics.object_position(0);
        assert_eq!(physics.object_velocity(0), [0.0, 0.0]);
        assert!((p.x - 1.0 - 0.00606).abs() < 1e-5, "slid to x = {}", p.x);
    }
}
