//! [`DiscWorld`]: the arena's discs and walls stepped as ARGoS's dynamics2d engine steps
//! them with Chipmunk 6.0.2 (`cpSpaceStep`), specialised to what the arena holds.

use glam::DVec2;

use super::contact::{Contact, Other, WALLS};
use super::disc::Disc;
use super::servo::Servo;
use super::{COLLISION_BIAS, COLLISION_PERSISTENCE, COLLISION_SLOP};
use crate::arena::{ARENA_LENGTH, ARENA_WIDTH};

/// How far inside the walls a disc's rim must stay for [`may_touch_a_wall`] to answer
/// no, metres: far above the rounding of [`Contact::with_wall`]'s distance (two
/// operations on lengths under 7 m, < 10⁻¹⁵ m), so a disc it passes over touches no
/// wall in that test either.
const WALL_MARGIN: f64 = 1e-9;

/// False only if `disc` is surely clear of all four walls: its centre lies more than
/// its radius (plus [`WALL_MARGIN`]) inside each, so that every distance
/// [`Contact::with_wall`] computes is positive. A cheap test before the four exact ones.
#[inline]
fn may_touch_a_wall(disc: &Disc) -> bool {
    let m = disc.radius + WALL_MARGIN;
    let p = disc.p;
    !(p.x > m && p.x < ARENA_WIDTH - m && p.y > m && p.y < ARENA_LENGTH - m)
}

/// The accumulated impulses of a pair's last contact, kept for warm-starting the pair
/// when it touches again within [`COLLISION_PERSISTENCE`] sub-steps.
#[derive(Debug, Clone, Copy, PartialEq)]
struct CachedImpulse {
    key: u32,
    stamp: u64,
    jn: f64,
    jt: f64,
}

/// Discs (each with its velocity servo) and the four walls.
#[derive(Debug, Clone)]
pub(super) struct DiscWorld {
    pub discs: Vec<Disc>,
    pub servos: Vec<Servo>,
    /// Which servos drive their body towards the ground's velocity (floor friction)
    /// rather than a commanded one (a drive).
    on_ground: Vec<bool>,
    /// The velocity of the ground under a point: zero, or the slope's slide.
    ground_velocity: fn(DVec2, f64) -> DVec2,
    /// The slope's slide speed, m/s down the slope (passed to `ground_velocity`).
    slide_speed: f64,
    /// Friction of a contact between two discs.
    body_friction: f64,
    /// Friction of a contact between a disc and a wall.
    wall_friction: f64,
    dt: f64,
    iterations: usize,
    bias_coef: f64,
    stamp: u64,
    contacts: Vec<Contact>,
    /// Scratch for sorting the contacts: each one's key and index, packed in a `u64`.
    contact_order: Vec<u64>,
    /// Scratch: the contacts being put in key order.
    sorted_contacts: Vec<Contact>,
    cache: Vec<CachedImpulse>,
    next_cache: Vec<CachedImpulse>,
    in_contact: Vec<bool>,
    /// The indices of the enabled discs in contact, ascending: the servos of the passes.
    touching: Vec<usize>,
    /// Disc indices sorted by y, for the sweep.
    by_y: Vec<usize>,
}

impl DiscWorld {
    /// An empty world stepped in sub-steps of `dt` seconds with `iterations` solver
    /// passes each, on a ground whose velocity under a point is
    /// `ground_velocity(point, slide_speed)`, with the contact friction of
    /// `friction`: (between discs, between a disc and a wall).
    pub fn new(
        dt: f64,
        iterations: usize,
        ground_velocity: fn(DVec2, f64) -> DVec2,
        slide_speed: f64,
        (body_friction, wall_friction): (f64, f64),
    ) -> DiscWorld {
        DiscWorld {
            discs: Vec::new(),
            servos: Vec::new(),
            on_ground: Vec::new(),
            ground_velocity,
            slide_speed,
            body_friction,
            wall_friction,
            dt,
            iterations,
            // Chipmunk's `cpSpaceStep`: biasCoef = 1 − collisionBias^dt.
            bias_coef: 1.0 - libm::pow(COLLISION_BIAS, dt),
            stamp: 0,
            contacts: Vec::new(),
            contact_order: Vec::new(),
            sorted_contacts: Vec::new(),
            cache: Vec::new(),
            next_cache: Vec::new(),
            in_contact: Vec::new(),
            touching: Vec::new(),
            by_y: Vec::new(),
        }
    }

    /// Adds a disc held by `servo`, towards the ground's velocity if `on_ground` (floor
    /// friction), else towards the velocity set on the servo (a drive); returns its index.
    pub fn add(&mut self, disc: Disc, mut servo: Servo, on_ground: bool) -> usize {
        servo.pre_step(self.dt);
        self.discs.push(disc);
        self.servos.push(servo);
        self.on_ground.push(on_ground);
        self.in_contact.push(false);
        self.discs.len() - 1
    }

    /// One `cpSpaceStep`: integrate positions, find contacts, pre-step, warm-start, then
    /// `iterations` passes over the contacts and the servos of the bodies they touch.
    /// A body that touches nothing feels only its servo, which one pass settles exactly;
    /// its further passes would change nothing, so they are skipped.
    pub fn step(&mut self) {
        self.stamp += 1;
        self.integrate_positions();
        self.find_contacts();
        self.pre_step_contacts();
        self.warm_start_contacts();
        self.start_servos();
        if !self.contacts.is_empty() {
            let with_bias = self.contacts.iter().any(Contact::has_bias);
            for _ in 0..self.iterations {
                self.solve_contacts(with_bias);
                self.solve_touching_servos();
            }
        }
        self.remember_impulses();
    }

    // The stages of a step, each its own function so that a profile can tell them
    // apart (feature `stage-profile` keeps them out of line).

    /// Chipmunk's position update, then the floor-friction servos' targets.
    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn integrate_positions(&mut self) {
        let dt = self.dt;
        for disc in self.discs.iter_mut().filter(|d| d.enabled) {
            disc.integrate_position(dt);
        }
        for ((disc, servo), on_ground) in
            self.discs.iter().zip(&mut self.servos).zip(&self.on_ground)
        {
            if *on_ground && disc.enabled {
                servo.target_v = (self.ground_velocity)(disc.p, self.slide_speed);
            }
        }
    }

    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn pre_step_contacts(&mut self) {
        for contact in &mut self.contacts {
            contact.pre_step(&self.discs, self.dt, COLLISION_SLOP, self.bias_coef);
        }
    }

    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn warm_start_contacts(&mut self) {
        for contact in &self.contacts {
            contact.warm_start(&mut self.discs);
        }
    }

    /// Warm-starts every servo with work to do, and settles those of bodies touching
    /// nothing in their one pass.
    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn start_servos(&mut self) {
        for (i, (disc, servo)) in self.discs.iter_mut().zip(&mut self.servos).enumerate() {
            if !disc.enabled || servo.is_idle(disc) {
                continue;
            }
            servo.warm_start(disc);
            if !self.in_contact[i] {
                servo.solve(disc);
            }
        }
    }

    /// One solver pass over the contacts.
    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn solve_contacts(&mut self, with_bias: bool) {
        for contact in &mut self.contacts {
            contact.solve(&mut self.discs, with_bias);
        }
    }

    /// One solver pass over the servos of the bodies in contact, in index order.
    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn solve_touching_servos(&mut self) {
        for &i in &self.touching {
            self.servos[i].solve(&mut self.discs[i]);
        }
    }

    /// Every overlapping pair, in a fixed order (by key: disc pairs by index, each
    /// disc's walls after its pairs), warm-started from the pair's cached impulses.
    /// Candidate pairs come from a sweep along y over the discs kept sorted by y.
    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn find_contacts(&mut self) {
        self.contacts.clear();
        self.in_contact.iter_mut().for_each(|c| *c = false);
        let n = self.discs.len();
        if self.by_y.len() != n {
            self.by_y = (0..n).collect();
        }
        let discs = &self.discs;
        // Insertion sort: the order barely changes between sub-steps.
        for i in 1..n {
            let mut k = i;
            while k > 0 && discs[self.by_y[k - 1]].p.y > discs[self.by_y[k]].p.y {
                self.by_y.swap(k - 1, k);
                k -= 1;
            }
        }
        let max_radius = discs.iter().map(|d| d.radius).fold(0.0, f64::max);
        for (k, &i) in self.by_y.iter().enumerate() {
            let di = &discs[i];
            if !di.enabled {
                continue;
            }
            let reach_y = di.p.y + di.radius + max_radius;
            for &j in &self.by_y[k + 1..] {
                let dj = &discs[j];
                if dj.p.y >= reach_y {
                    break;
                }
                if !dj.enabled || (dj.p.x - di.p.x).abs() >= di.radius + dj.radius {
                    continue;
                }
                let (a, b) = if i < j { (i, j) } else { (j, i) };
                if let Some(c) = Contact::between_discs(discs, a, b, self.body_friction) {
                    self.contacts.push(c);
                }
            }
            if may_touch_a_wall(di) {
                for wall in 0..WALLS.len() {
                    if let Some(c) = Contact::with_wall(di, i, wall, self.wall_friction) {
                        self.contacts.push(c);
                    }
                }
            }
        }
        self.sort_contacts();
        let mut cached = self.cache.iter().peekable();
        let oldest = self.stamp.saturating_sub(COLLISION_PERSISTENCE);
        // Contacts and cache are both sorted by key: one merge finds each pair's impulses.
        for contact in &mut self.contacts {
            while cached.next_if(|c| c.key < contact.key).is_some() {}
            if let Some(c) = cached.next_if(|c| c.key == contact.key)
                && c.stamp >= oldest
            {
                contact.jn_acc = c.jn;
                contact.jt_acc = c.jt;
            }
            self.in_contact[contact.a] = true;
            if let Other::Disc(b) = contact.b {
                self.in_contact[b] = true;
            }
        }
        self.touching.clear();
        self.touching.extend((0..n).filter(|&i| self.in_contact[i]));
    }

    /// Puts the contacts in key order (keys are unique, so the order is fully fixed):
    /// sorts their keys and indices, then moves each contact once, rather than moving
    /// the contacts themselves around in a sort.
    fn sort_contacts(&mut self) {
        if self.contacts.is_sorted_by_key(|c| c.key) {
            return;
        }
        self.contact_order.clear();
        self.contact_order.extend(
            self.contacts
                .iter()
                .enumerate()
                .map(|(i, c)| (u64::from(c.key) << 32) | i as u64),
        );
        self.contact_order.sort_unstable();
        self.sorted_contacts.clear();
        self.sorted_contacts.extend(
            self.contact_order
                .iter()
                .map(|&packed| self.contacts[(packed & 0xFFFF_FFFF) as usize]),
        );
        std::mem::swap(&mut self.contacts, &mut self.sorted_contacts);
    }

    /// The cache after this step: this step's contacts, and older pairs still within the
    /// persistence window, sorted by key.
    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn remember_impulses(&mut self) {
        let oldest = self.stamp.saturating_sub(COLLISION_PERSISTENCE);
        self.next_cache.clear();
        let mut old = self.cache.iter().filter(|c| c.stamp >= oldest).peekable();
        for contact in &self.contacts {
            while let Some(c) = old.next_if(|c| c.key < contact.key) {
                self.next_cache.push(*c);
            }
            old.next_if(|c| c.key == contact.key);
            self.next_cache.push(CachedImpulse {
                key: contact.key,
                stamp: self.stamp,
                jn: contact.jn_acc,
                jt: contact.jt_acc,
            });
        }
        self.next_cache.extend(old);
        std::mem::swap(&mut self.cache, &mut self.next_cache);
    }

    /// Takes disc `i` out of the world (its cached contacts age out on their own).
    pub fn disable(&mut self, i: usize) {
        self.discs[i].enabled = false;
        self.servos[i].reset();
    }

    /// Puts disc `i` at `p`, at rest, in the world.
    pub fn place(&mut self, i: usize, p: DVec2) {
        let disc = &mut self.discs[i];
        disc.enabled = true;
        disc.p = p;
        disc.a = 0.0;
        disc.v = DVec2::ZERO;
        disc.w = 0.0;
        disc.v_bias = DVec2::ZERO;
        disc.w_bias = 0.0;
        self.servos[i].reset();
        // A respawned object is a new body to its old partners (walls included).
        self.cache
            .retain(|c| (c.key >> 16) as usize != i && (c.key & 0xFFFF) as usize != i);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use proptest::prelude::*;

    proptest! {
        #[test]
        fn a_disc_the_wall_test_passes_over_touches_no_wall(
            x in -0.01..2.01f64, y in -0.01..6.01f64, robot in prop::bool::ANY,
        ) {
            let radius = if robot { 0.085036758 } else { 0.05 };
            let disc = Disc::new(DVec2::new(x, y), 0.0, radius, 1.0, 1.0);
            let touches = (0..WALLS.len()).any(|w| Contact::with_wall(&disc, 0, w, 0.07).is_some());
            prop_assert!(!touches || may_touch_a_wall(&disc));
        }

        #[test]
        fn a_disc_just_inside_a_wall_may_touch_it(
            along in 0.1..1.9f64, depth in -5e-10..1e-3f64, wall in 0..4usize,
        ) {
            // The rim `depth` into wall `wall` (negative: just clear of it).
            let r = 0.05;
            let p = match wall {
                0 => DVec2::new(r - depth, along),
                1 => DVec2::new(ARENA_WIDTH - r + depth, along),
                2 => DVec2::new(along, r - depth),
                _ => DVec2::new(along, ARENA_LENGTH - r + depth),
            };
            prop_assert!(may_touch_a_wall(&Disc::new(p, 0.0, r, 1.0, 1.0)));
        }
    }

    #[test]
    fn a_disc_in_the_open_is_clear_of_the_walls() {
        let clear = Disc::new(DVec2::new(1.0, 3.0), 0.0, 0.05, 0.1, 5e-4);
        assert!(!may_touch_a_wall(&clear));
    }
}
