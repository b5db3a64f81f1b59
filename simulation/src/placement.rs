//! Random free spots: initial poses of robots and objects, and respawns (MODEL.md §2–3).

use rand::RngExt;
use rand_chacha::ChaCha8Rng;

use crate::arena::{ARENA_LENGTH, ARENA_WIDTH, Area};
use crate::body::Point;

/// How many random spots to try before giving up on a placement at this tick.
pub const PLACEMENT_ATTEMPTS: u32 = 200;

/// A disc already in the arena that a new one must not overlap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Centre.
    pub centre: Point,
    /// Radius, metres.
    pub radius: f64,
}

/// Where a new disc's centre may go: uniform over x and y ranges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    x: (f64, f64),
    y: (f64, f64),
}

impl Region {
    /// Anywhere with the body fully inside the arena.
    pub fn whole_arena(radius: f64) -> Region {
        Region {
            x: (radius, ARENA_WIDTH - radius),
            y: (radius, ARENA_LENGTH - radius),
        }
    }

    /// Centre inside `area` and body inside the arena's walls.
    pub fn area(area: Area, radius: f64) -> Region {
        let (lo, hi) = area.y_range();
        Region {
            x: (radius, ARENA_WIDTH - radius),
            y: (lo.max(radius), hi.min(ARENA_LENGTH - radius)),
        }
    }

    fn sample(&self, rng: &mut ChaCha8Rng) -> Point {
        Point {
            x: rng.random_range(self.x.0..self.x.1),
            y: rng.random_range(self.y.0..self.y.1),
        }
    }

    /// Whether `p` lies in the region (boundaries included).
    pub fn contains(&self, p: Point) -> bool {
        (self.x.0..=self.x.1).contains(&p.x) && (self.y.0..=self.y.1).contains(&p.y)
    }
}

/// A uniformly random spot of `region` for a disc of `radius` that overlaps none of
/// `occupied`, or `None` after [`PLACEMENT_ATTEMPTS`] tries.
pub fn random_free_spot(
    rng: &mut ChaCha8Rng,
    region: Region,
    radius: f64,
    occupied: &[Disc],
) -> Option<Point> {
    (0..PLACEMENT_ATTEMPTS)
        .map(|_| region.sample(rng))
        .find(|p| {
            occupied.iter().all(|d| {
                let (dx, dy) = (p.x - d.centre.x, p.y - d.centre.y);
                dx * dx + dy * dy >= (radius + d.radius) * (radius + d.radius)
            })
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn spots_are_free_and_inside_the_region() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let region = Region::area(Area::Source, 0.05);
        let mut placed = Vec::new();
        for _ in 0..10 {
            let p = random_free_spot(&mut rng, region, 0.05, &placed).expect("room for 10 objects");
            assert!(region.contains(p) && p.y >= 5.0);
            placed.push(Disc {
                centre: p,
                radius: 0.05,
            });
        }
    }

    #[test]
    fn a_full_region_gives_none() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let blocker = Disc {
            centre: Point { x: 1.0, y: 5.5 },
            radius: 10.0,
        };
        assert_eq!(
            random_free_spot(&mut rng, Region::area(Area::Source, 0.05), 0.05, &[blocker]),
            None
        );
    }
}
