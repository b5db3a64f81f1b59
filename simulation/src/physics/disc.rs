//! [`Disc`]: one rigid body of the arena (a foot-bot or an object) as Chipmunk holds it.

use glam::DVec2;

/// A dynamic disc: pose, velocity, the bias velocity of Chipmunk's position correction,
/// and mass properties.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Disc {
    /// Centre, metres.
    pub p: DVec2,
    /// Rotation, radians, kept in (−π, π].
    pub a: f64,
    /// Linear velocity, m/s.
    pub v: DVec2,
    /// Angular velocity, rad/s.
    pub w: f64,
    /// Bias velocity of the position correction, consumed at the next integration.
    pub v_bias: DVec2,
    /// Angular bias velocity, consumed at the next integration.
    pub w_bias: f64,
    /// Collision radius, metres.
    pub radius: f64,
    /// Mass, kg, and its inverse.
    pub mass: f64,
    /// 1 / mass.
    pub m_inv: f64,
    /// Moment of inertia, kg·m².
    pub inertia: f64,
    /// 1 / moment of inertia.
    pub i_inv: f64,
    /// False while the body is out of the world (a delivered object waiting to respawn).
    pub enabled: bool,
}

impl Disc {
    /// A disc at rest.
    pub fn new(p: DVec2, a: f64, radius: f64, mass: f64, inertia: f64) -> Disc {
        Disc {
            p,
            a,
            v: DVec2::ZERO,
            w: 0.0,
            v_bias: DVec2::ZERO,
            w_bias: 0.0,
            radius,
            mass,
            m_inv: 1.0 / mass,
            inertia,
            i_inv: 1.0 / inertia,
            enabled: true,
        }
    }

    /// Chipmunk's `cpBodyUpdatePosition`: moves by the velocity plus the bias velocity
    /// over `dt`, then forgets the bias.
    #[inline]
    pub fn integrate_position(&mut self, dt: f64) {
        self.p += (self.v + self.v_bias) * dt;
        self.a = wrap_angle(self.a + (self.w + self.w_bias) * dt);
        self.v_bias = DVec2::ZERO;
        self.w_bias = 0.0;
    }

    /// The velocity of the body's material point at offset `r` from its centre.
    #[inline]
    pub fn velocity_at(&self, r: DVec2) -> DVec2 {
        self.v + perp(r) * self.w
    }

    /// The bias velocity at offset `r`.
    #[inline]
    pub fn bias_velocity_at(&self, r: DVec2) -> DVec2 {
        self.v_bias + perp(r) * self.w_bias
    }

    /// Chipmunk's `apply_impulse`: impulse `j` at offset `r`.
    #[inline]
    pub fn apply_impulse(&mut self, j: DVec2, r: DVec2) {
        self.v += j * self.m_inv;
        self.w += self.i_inv * r.perp_dot(j);
    }

    /// Chipmunk's `apply_bias_impulse`: bias impulse `j` at offset `r`.
    #[inline]
    pub fn apply_bias_impulse(&mut self, j: DVec2, r: DVec2) {
        self.v_bias += j * self.m_inv;
        self.w_bias += self.i_inv * r.perp_dot(j);
    }
}

/// `v` turned a quarter counter-clockwise (Chipmunk's `cpvperp`).
#[inline]
pub(super) fn perp(v: DVec2) -> DVec2 {
    DVec2::new(-v.y, v.x)
}

/// `angle` brought into (−π, π] (one turn at most either way: a sub-step turns far less).
#[inline]
fn wrap_angle(angle: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if angle > PI {
        angle - TAU
    } else if angle <= -PI {
        angle + TAU
    } else {
        angle
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_move_by_velocity_plus_bias_and_the_bias_is_spent() {
        let mut d = Disc::new(DVec2::new(1.0, 2.0), 3.0, 0.1, 1.0, 1.0);
        d.v = DVec2::new(1.0, 0.0);
        d.v_bias = DVec2::new(0.0, 2.0);
        d.w = 20.0;
        d.integrate_position(0.01);
        assert!((d.p - DVec2::new(1.01, 2.02)).length() < 1e-15);
        // 3.2 rad wraps to 3.2 − 2π.
        assert!((d.a - (3.2 - std::f64::consts::TAU)).abs() < 1e-12);
        assert_eq!(d.v_bias, DVec2::ZERO);
    }

    #[test]
    fn an_off_centre_impulse_also_turns_the_body() {
        let mut d = Disc::new(DVec2::ZERO, 0.0, 0.1, 2.0, 0.5);
        // j = (0, 1) at r = (0.1, 0): Δv = (0, 0.5), Δω = 0.1 × 1 / 0.5 = 0.2.
        d.apply_impulse(DVec2::new(0.0, 1.0), DVec2::new(0.1, 0.0));
        assert_eq!(d.v, DVec2::new(0.0, 0.5));
        assert!((d.w - 0.2).abs() < 1e-15);
    }
}
