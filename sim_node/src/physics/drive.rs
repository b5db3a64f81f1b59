//! Force-limited velocity motors: the one mechanism behind a foot-bot's drive and an
//! object's floor friction.

/// The velocity a body is driven towards during a tick, and how hard.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriveTarget {
    /// Target velocity along x, m/s (world frame).
    pub vx: f64,
    /// Target velocity along y, m/s (world frame).
    pub vy: f64,
    /// Target angular velocity, rad/s, counter-clockwise.
    pub omega: f64,
}

/// The impulse that takes a body of `mass` from `velocity` towards `target`, capped so
/// that its magnitude never exceeds `max_force · dt` (a motor that can push with at most
/// `max_force`). Works for a 2-D linear velocity (vector cap) as ARGoS's pivot joint does.
#[inline]
pub fn capped_impulse(
    mass: f64,
    velocity: [f64; 2],
    target: [f64; 2],
    max_force: f64,
    dt: f64,
) -> [f64; 2] {
    let jx = mass * (target[0] - velocity[0]);
    let jy = mass * (target[1] - velocity[1]);
    let norm = (jx * jx + jy * jy).sqrt();
    let cap = max_force * dt;
    if norm <= cap {
        [jx, jy]
    } else {
        let scale = cap / norm;
        [jx * scale, jy * scale]
    }
}

/// The angular impulse that takes a body of moment of inertia `inertia` from `omega`
/// towards `target`, capped at `max_torque · dt`.
#[inline]
pub fn capped_angular_impulse(
    inertia: f64,
    omega: f64,
    target: f64,
    max_torque: f64,
    dt: f64,
) -> f64 {
    let j = inertia * (target - omega);
    let cap = max_torque * dt;
    j.clamp(-cap, cap)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_impulse_within_the_cap_reaches_the_target_at_once() {
        // 1.6 kg from rest to 0.5 m/s along x: 0.8 N·s, under the cap 15 N × 0.1 s = 1.5 N·s.
        assert_eq!(
            capped_impulse(1.6, [0.0, 0.0], [0.5, 0.0], 15.0, 0.1),
            [0.8, 0.0]
        );
    }

    #[test]
    fn an_impulse_beyond_the_cap_is_scaled_down_along_its_direction() {
        // Needed 1.6 × (3, 4) = (4.8, 6.4), |·| = 8; cap 15 × 0.01 = 0.15 → (0.09, 0.12).
        let j = capped_impulse(1.6, [0.0, 0.0], [3.0, 4.0], 15.0, 0.01);
        assert!(
            (j[0] - 0.09).abs() < 1e-12 && (j[1] - 0.12).abs() < 1e-12,
            "{j:?}"
        );
    }

    #[test]
    fn angular_impulse_is_clamped_both_ways() {
        assert_eq!(capped_angular_impulse(1.0, 0.0, 10.0, 2.0, 0.5), 1.0);
        assert_eq!(capped_angular_impulse(1.0, 0.0, -10.0, 2.0, 0.5), -1.0);
        assert_eq!(capped_angular_impulse(1.0, 1.0, 1.5, 2.0, 0.5), 0.5);
    }
}
