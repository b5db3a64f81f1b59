//! Contacts as Chipmunk 6.0.2 computes and solves them (`cpCollision.c`, `cpArbiter.c`):
//! one contact per touching pair, found only once the shapes overlap, solved by
//! sequential impulses with Coulomb friction, warm-started from the pair's previous
//! contact, and pushed apart only beyond the collision slop.

use glam::DVec2;

use super::disc::{Disc, perp};
use crate::arena::{ARENA_LENGTH, ARENA_WIDTH};

/// What a contact's second body is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Other {
    /// Another disc, by index.
    Disc(usize),
    /// One of the four static walls (infinite mass, at rest).
    Wall,
}

/// One of the four walls by the inward normal of its inner face (+x, −x, +y, −y) and the
/// face's offset along that normal: the free side is `n·p ≥ offset`.
pub(super) const WALLS: [(DVec2, f64); 4] = [
    (DVec2::new(1.0, 0.0), 0.0),
    (DVec2::new(-1.0, 0.0), -ARENA_WIDTH),
    (DVec2::new(0.0, 1.0), 0.0),
    (DVec2::new(0.0, -1.0), -ARENA_LENGTH),
];

/// A contact between disc `a` and `b`, with Chipmunk's solver state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Contact {
    /// Identifies the pair across sub-steps (sorted like the detection order).
    pub key: u32,
    /// First body.
    pub a: usize,
    /// Second body.
    pub b: Other,
    /// Unit normal from `a` towards `b`.
    n: DVec2,
    /// Contact point relative to `a`'s centre.
    r1: DVec2,
    /// Contact point relative to `b`'s centre (unused for a wall).
    r2: DVec2,
    /// Signed separation, metres (negative: overlap).
    dist: f64,
    /// The pair's friction coefficient (by default the product of the two materials').
    friction: f64,
    n_mass: f64,
    t_mass: f64,
    bias: f64,
    j_bias: f64,
    /// Accumulated normal impulse, N·s.
    pub jn_acc: f64,
    /// Accumulated tangent (friction) impulse, N·s.
    pub jt_acc: f64,
}

/// The cache key of the pair (a, b); walls come after every disc.
#[inline]
pub(super) fn key(a: usize, b: Other, wall: usize) -> u32 {
    let second = match b {
        Other::Disc(j) => j as u32,
        Other::Wall => 0xFFF0 + wall as u32,
    };
    ((a as u32) << 16) | second
}

impl Contact {
    /// Chipmunk's `circle2circleQuery`: the contact of two overlapping discs, if any
    /// (touching exactly is not a contact), with the pair's friction `friction`.
    #[inline]
    pub fn between_discs(discs: &[Disc], a: usize, b: usize, friction: f64) -> Option<Contact> {
        let (da, db) = (&discs[a], &discs[b]);
        let min_dist = da.radius + db.radius;
        let delta = db.p - da.p;
        let dist_sq = delta.dot(delta);
        if dist_sq >= min_dist * min_dist {
            return None;
        }
        let dist = dist_sq.sqrt();
        let (n, point) = if dist != 0.0 {
            (
                delta * (1.0 / dist),
                da.p + delta * (0.5 + (da.radius - 0.5 * min_dist) / dist),
            )
        } else {
            (DVec2::new(1.0, 0.0), da.p)
        };
        Some(Contact::new(
            key(a, Other::Disc(b), 0),
            a,
            Other::Disc(b),
            n,
            point - da.p,
            point - db.p,
            dist - min_dist,
            friction,
        ))
    }

    /// Chipmunk's `circle2poly` on the inner face of wall `wall`: the contact if the
    /// disc reaches into it, with the pair's friction `friction`.
    #[inline]
    pub fn with_wall(disc: &Disc, a: usize, wall: usize, friction: f64) -> Option<Contact> {
        let (inward, offset) = WALLS[wall];
        let dist = inward.dot(disc.p) - offset - disc.radius;
        if dist > 0.0 {
            return None;
        }
        // Normal from the disc into the wall; the point halfway into the overlap.
        let n = -inward;
        Some(Contact::new(
            key(a, Other::Wall, wall),
            a,
            Other::Wall,
            n,
            n * (disc.radius + dist / 2.0),
            DVec2::ZERO,
            dist,
            friction,
        ))
    }

    #[allow(clippy::too_many_arguments)]
    fn new(
        key: u32,
        a: usize,
        b: Other,
        n: DVec2,
        r1: DVec2,
        r2: DVec2,
        dist: f64,
        friction: f64,
    ) -> Contact {
        Contact {
            key,
            a,
            b,
            n,
            r1,
            r2,
            dist,
            friction,
            n_mass: 0.0,
            t_mass: 0.0,
            bias: 0.0,
            j_bias: 0.0,
            jn_acc: 0.0,
            jt_acc: 0.0,
        }
    }

    /// Chipmunk's `cpArbiterPreStep`: effective masses along the normal and the tangent,
    /// and the bias velocity that pushes apart an overlap deeper than `slop`.
    /// Restitution is 0 for every material (ARGoS), so there is no bounce term.
    pub fn pre_step(&mut self, discs: &[Disc], dt: f64, slop: f64, bias_coef: f64) {
        let a = &discs[self.a];
        let t = perp(self.n);
        let (mut kn, mut kt) = (
            a.m_inv + a.i_inv * sq(self.r1.perp_dot(self.n)),
            a.m_inv + a.i_inv * sq(self.r1.perp_dot(t)),
        );
        if let Other::Disc(b) = self.b {
            let b = &discs[b];
            kn += b.m_inv + b.i_inv * sq(self.r2.perp_dot(self.n));
            kt += b.m_inv + b.i_inv * sq(self.r2.perp_dot(t));
        }
        self.n_mass = 1.0 / kn;
        self.t_mass = 1.0 / kt;
        self.bias = -bias_coef * (self.dist + slop).min(0.0) / dt;
        self.j_bias = 0.0;
    }

    /// Chipmunk's `cpArbiterApplyCachedImpulse` (`dt_coef` = 1).
    pub fn warm_start(&self, discs: &mut [Disc]) {
        let j = rotate(self.n, self.jn_acc, self.jt_acc);
        self.apply(discs, j, false);
    }

    /// Whether this contact pushes its bodies apart (an overlap deeper than the slop).
    pub fn has_bias(&self) -> bool {
        self.bias != 0.0
    }

    /// Chipmunk's `cpArbiterApplyImpulse`: one solver pass over this contact.
    /// `with_bias` false skips the position-correction part, which is exact when no
    /// contact of the sub-step has a bias: every bias velocity then stays zero.
    #[inline]
    pub fn solve(&mut self, discs: &mut [Disc], with_bias: bool) {
        if with_bias {
            self.solve_bias(discs);
        }
        let vr = {
            let a = &discs[self.a];
            match self.b {
                Other::Disc(b) => discs[b].velocity_at(self.r2) - a.velocity_at(self.r1),
                Other::Wall => -a.velocity_at(self.r1),
            }
        };
        let vrn = vr.dot(self.n);
        let vrt = vr.dot(perp(self.n));

        let jn = -vrn * self.n_mass;
        let jn_old = self.jn_acc;
        self.jn_acc = (jn_old + jn).max(0.0);

        let jt_max = self.friction * self.jn_acc;
        let jt = -vrt * self.t_mass;
        let jt_old = self.jt_acc;
        self.jt_acc = clamp(jt_old + jt, -jt_max, jt_max);

        let j = rotate(self.n, self.jn_acc - jn_old, self.jt_acc - jt_old);
        self.apply(discs, j, false);
    }

    /// The bias part of `cpArbiterApplyImpulse` (it reads the bias velocities before the
    /// normal impulse changes any velocity, and applies its impulse to the bias
    /// velocities only, so it can run first).
    fn solve_bias(&mut self, discs: &mut [Disc]) {
        let vb = {
            let a = &discs[self.a];
            match self.b {
                Other::Disc(b) => discs[b].bias_velocity_at(self.r2) - a.bias_velocity_at(self.r1),
                Other::Wall => -a.bias_velocity_at(self.r1),
            }
        };
        let vbn = vb.dot(self.n);
        let jbn = (self.bias - vbn) * self.n_mass;
        let jbn_old = self.j_bias;
        self.j_bias = (jbn_old + jbn).max(0.0);
        let bias_impulse = self.n * (self.j_bias - jbn_old);
        if bias_impulse != DVec2::ZERO {
            self.apply(discs, bias_impulse, true);
        }
    }

    /// Chipmunk's `apply_impulses`/`apply_bias_impulses`: −j on `a`, +j on `b`.
    #[inline]
    fn apply(&self, discs: &mut [Disc], j: DVec2, bias: bool) {
        let a = &mut discs[self.a];
        if bias {
            a.apply_bias_impulse(-j, self.r1);
        } else {
            a.apply_impulse(-j, self.r1);
        }
        if let Other::Disc(b) = self.b {
            let b = &mut discs[b];
            if bias {
                b.apply_bias_impulse(j, self.r2);
            } else {
                b.apply_impulse(j, self.r2);
            }
        }
    }
}

/// `x.clamp(min, max)` without its check that `min ≤ max` (which the callers
/// guarantee): the same two comparisons in the same order, so the same bits.
#[inline]
pub(super) fn clamp(x: f64, min: f64, max: f64) -> f64 {
    let mut x = x;
    if x < min {
        x = min;
    }
    if x > max {
        x = max;
    }
    x
}

#[inline]
fn sq(x: f64) -> f64 {
    x * x
}

/// The impulse with components (normal, tangent) in the frame of normal `n`
/// (Chipmunk's `cpvrotate(n, cpv(jn, jt))`).
#[inline]
fn rotate(n: DVec2, jn: f64, jt: f64) -> DVec2 {
    DVec2::new(n.x * jn - n.y * jt, n.x * jt + n.y * jn)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn disc(x: f64, y: f64, r: f64, m: f64) -> Disc {
        Disc::new(DVec2::new(x, y), 0.0, r, m, m * r * r)
    }

    #[test]
    fn two_overlapping_discs_touch_halfway_into_the_overlap() {
        let discs = [disc(0.0, 0.0, 0.1, 1.0), disc(0.15, 0.0, 0.1, 1.0)];
        let c = Contact::between_discs(&discs, 0, 1, 0.49).unwrap();
        assert!((c.dist + 0.05).abs() < 1e-15);
        assert_eq!(c.n, DVec2::new(1.0, 0.0));
        // Point at x = 0.075: 0.1 − 0.025 from a's centre.
        assert!((c.r1.x - 0.075).abs() < 1e-15 && (c.r2.x + 0.075).abs() < 1e-15);
        assert!((c.friction - 0.49).abs() < 1e-15);
        let apart = [disc(0.0, 0.0, 0.1, 1.0), disc(0.2, 0.0, 0.1, 1.0)];
        assert!(
            Contact::between_discs(&apart, 0, 1, 0.49).is_none(),
            "touching is not a contact"
        );
    }

    #[test]
    fn a_head_on_impact_of_equal_masses_is_perfectly_inelastic() {
        // 1 kg at 1 m/s onto 1 kg at rest: both at 0.5 m/s after one pass.
        let mut discs = [disc(0.0, 0.0, 0.1, 1.0), disc(0.19, 0.0, 0.1, 1.0)];
        discs[0].v = DVec2::new(1.0, 0.0);
        let mut c = Contact::between_discs(&discs, 0, 1, 0.49).unwrap();
        c.pre_step(&discs, 0.01, 0.1, 0.06);
        c.solve(&mut discs, true);
        assert!((discs[0].v.x - 0.5).abs() < 1e-15 && (discs[1].v.x - 0.5).abs() < 1e-15);
        assert!((c.jn_acc - 0.5).abs() < 1e-15);
    }

    #[test]
    fn a_wall_stops_the_normal_velocity_and_its_friction_is_capped() {
        // A disc 1 cm into the west wall moving (−1, 1) m/s: the normal part stops, and
        // friction 0.07 (0.7 × 0.1) takes at most 0.07 × 1 N·s·(1/m) off the tangent part...
        // but the tangent mass includes rotation: j_t = −v_t·t_mass, clamped to 0.07.
        let mut d = [disc(0.09, 1.0, 0.1, 1.0)];
        d[0].v = DVec2::new(-1.0, 1.0);
        let mut c = Contact::with_wall(&d[0], 0, 0, 0.07).unwrap();
        assert!((c.dist + 0.01).abs() < 1e-15);
        c.pre_step(&d, 0.01, 0.1, 0.06);
        c.solve(&mut d, true);
        assert!(d[0].v.x.abs() < 1e-15, "{:?}", d[0].v);
        assert!((c.jn_acc - 1.0).abs() < 1e-15);
        assert!((c.jt_acc.abs() - 0.07).abs() < 1e-15, "{}", c.jt_acc);
        // 0.07 N·s slows the centre by 0.07 m/s and spins the disc.
        assert!((d[0].v.y - 0.93).abs() < 1e-12);
        assert!(d[0].w != 0.0);
    }

    #[test]
    fn overlaps_within_the_slop_are_not_pushed_apart() {
        let mut discs = [disc(0.0, 0.0, 0.1, 1.0), disc(0.15, 0.0, 0.1, 1.0)];
        let mut c = Contact::between_discs(&discs, 0, 1, 0.49).unwrap();
        c.pre_step(&discs, 0.01, 0.1, 0.06);
        c.solve(&mut discs, true);
        assert_eq!(discs[0].v_bias, DVec2::ZERO);
        // 0.25 m of overlap is beyond the 0.1 m slop: a bias pushes them apart.
        let mut deep = [disc(0.0, 0.0, 0.2, 1.0), disc(0.15, 0.0, 0.2, 1.0)];
        let mut c = Contact::between_discs(&deep, 0, 1, 0.49).unwrap();
        c.pre_step(&deep, 0.01, 0.1, 0.06);
        c.solve(&mut deep, true);
        assert!(deep[0].v_bias.x < 0.0 && deep[1].v_bias.x > 0.0);
    }
}
