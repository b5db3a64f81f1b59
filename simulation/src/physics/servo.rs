//! The velocity servo: ARGoS's drive and floor friction, as Chipmunk solves them.
//!
//! A pivot joint (2-D linear velocity) and a gear joint (angular velocity) between a
//! body and a reference moving at the target velocity, each with a force limit and
//! `maxBias` 0: no position correction, only the velocity error is closed, and the
//! linear impulse accumulated in a sub-step is clamped as a 2-D vector to
//! `max_force · dt` (Chipmunk's `cpvclamp`), not per axis. That vector clamp is what
//! makes a robot pressed against a wall slide along it at
//! v·sin θ − μ·v·cos θ (ARGoS scene `wall45`).

use glam::DVec2;

use super::contact::clamp;
use super::disc::Disc;

/// A force-limited velocity servo acting on one body, warm-started from the previous
/// sub-step like every Chipmunk constraint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Servo {
    /// Linear velocity the body is driven towards, m/s (world frame).
    pub target_v: DVec2,
    /// Angular velocity the body is driven towards, rad/s.
    pub target_w: f64,
    /// Most force, N.
    pub max_force: f64,
    /// Most torque, N·m.
    pub max_torque: f64,
    /// Linear impulse accumulated in the current (or last) sub-step, N·s.
    j_acc: DVec2,
    /// Angular impulse accumulated in the current (or last) sub-step, N·m·s.
    j_acc_w: f64,
    /// `max_force · dt` of the current sub-step.
    j_max: f64,
    /// `max_torque · dt` of the current sub-step.
    j_max_w: f64,
}

impl Servo {
    /// A servo at rest with these limits.
    pub fn new(max_force: f64, max_torque: f64) -> Servo {
        Servo {
            target_v: DVec2::ZERO,
            target_w: 0.0,
            max_force,
            max_torque,
            j_acc: DVec2::ZERO,
            j_acc_w: 0.0,
            j_max: 0.0,
            j_max_w: 0.0,
        }
    }

    /// Forgets the accumulated impulses (a body teleported or re-enabled).
    pub fn reset(&mut self) {
        self.j_acc = DVec2::ZERO;
        self.j_acc_w = 0.0;
    }

    /// Whether the servo has nothing to do: the body moves at the target and no
    /// impulse is cached.
    pub fn is_idle(&self, body: &Disc) -> bool {
        body.v == self.target_v
            && body.w == self.target_w
            && self.j_acc == DVec2::ZERO
            && self.j_acc_w == 0.0
    }

    /// Chipmunk's `preStep`: the impulse limits of a sub-step of `dt` seconds.
    pub fn pre_step(&mut self, dt: f64) {
        self.j_max = self.max_force * dt;
        self.j_max_w = self.max_torque * dt;
    }

    /// Chipmunk's `applyCachedImpulse` (`dt_coef` = 1: every sub-step has the same dt).
    pub fn warm_start(&self, body: &mut Disc) {
        body.v += self.j_acc * body.m_inv;
        body.w += self.j_acc_w * body.i_inv;
    }

    /// Chipmunk's `applyImpulse` of the pivot and the gear joint: one solver pass.
    pub fn solve(&mut self, body: &mut Disc) {
        // The reference body has infinite mass and the anchors sit at the centres, so
        // the pivot's mass tensor is the body's mass.
        let j = (self.target_v - body.v) * body.mass;
        let old = self.j_acc;
        self.j_acc = clamp_length(old + j, self.j_max);
        body.v += (self.j_acc - old) * body.m_inv;

        let jw = (self.target_w - body.w) * body.inertia;
        let old_w = self.j_acc_w;
        self.j_acc_w = clamp(old_w + jw, -self.j_max_w, self.j_max_w);
        body.w += (self.j_acc_w - old_w) * body.i_inv;
    }
}

/// `v` shortened to `max` if it is longer (Chipmunk's `cpvclamp`).
#[inline]
fn clamp_length(v: DVec2, max: f64) -> DVec2 {
    let squared = v.dot(v);
    if squared > max * max {
        v * (max / squared.sqrt())
    } else {
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body(mass: f64, inertia: f64) -> Disc {
        Disc::new(DVec2::new(1.0, 1.0), 0.0, 0.1, mass, inertia)
    }

    #[test]
    fn a_servo_within_its_limits_reaches_the_target_in_one_pass() {
        // 1.68 kg from rest to 0.05 m/s: 0.084 N·s, under 15 N × 0.01 s = 0.15 N·s.
        let mut b = body(1.68, 0.0463);
        let mut s = Servo::new(15.0, 150.0);
        s.target_v = DVec2::new(0.0, 0.05);
        s.pre_step(0.01);
        s.warm_start(&mut b);
        s.solve(&mut b);
        assert!((b.v.y - 0.05).abs() < 1e-15, "{:?}", b.v);
    }

    #[test]
    fn the_linear_limit_clamps_the_vector_not_each_axis() {
        // Needed 1.68 × (−1, 1) → |j| = 2.376 N·s; the cap 0.15 N·s keeps the direction:
        // each axis gets 0.15/√2 = 0.10607 N·s, i.e. 0.063135 m/s (a per-axis cap would
        // give 0.15 N·s on each, 0.0893 m/s).
        let mut b = body(1.68, 0.0463);
        let mut s = Servo::new(15.0, 150.0);
        s.target_v = DVec2::new(-1.0, 1.0);
        s.pre_step(0.01);
        s.solve(&mut b);
        let expected = 0.15 / 2f64.sqrt() / 1.68;
        assert!((b.v.x + expected).abs() < 1e-12 && (b.v.y - expected).abs() < 1e-12);
    }

    #[test]
    fn warm_starting_does_not_change_a_lone_servos_result() {
        // A cached impulse is applied first and then corrected inside the clamp, so a
        // body that only feels its servo ends where a cold start would take it.
        let mut cold = body(1.68, 0.0463);
        let mut s = Servo::new(15.0, 150.0);
        s.target_v = DVec2::new(1.0, 0.0);
        s.target_w = 7.0;
        s.pre_step(0.01);
        s.solve(&mut cold);
        let mut warm = body(1.68, 0.0463);
        s.warm_start(&mut warm);
        s.solve(&mut warm);
        assert!((warm.v - cold.v).length() < 1e-15 && (warm.w - cold.w).abs() < 1e-12);
        // 15 N for 0.01 s on 1.68 kg: 0.0893 m/s; 7 rad/s needs 0.32 N·m·s < 1.5: reached.
        assert!((cold.v.x - 0.15 / 1.68).abs() < 1e-15 && (cold.w - 7.0).abs() < 1e-12);
    }
}
