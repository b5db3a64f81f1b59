//! The arena of the paper (MODEL.md §1): a 2 m × 6 m rectangle closed by walls, four areas
//! along y, the floor's grey levels and the three lights above the target.

/// Arena extent along x, metres (paper: 2 m wide).
pub const ARENA_WIDTH: f64 = 2.0;
/// Arena extent along y, metres (paper: 6 m long).
pub const ARENA_LENGTH: f64 = 6.0;
/// Wall height, metres (MODEL.md §1). Walls are seen by proximity sensors and the LiDAR.
pub const WALL_HEIGHT: f64 = 0.5;

/// What the floor of an episode is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Floor {
    /// The paper's arena: target, cache, slope and source, with the slope's rules
    /// (robots slowed uphill and sped up downhill, objects sliding down) and deliveries.
    Areas,
    /// A flat floor with no areas: no slope rules, no deliveries or respawns (the
    /// constructed scenes that hold the physics against ARGoS's).
    Flat,
}

/// One of the four areas along y (MODEL.md §1). Downhill is −y.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Area {
    /// y ∈ [0, 1): where objects must be delivered; the lights hang above it.
    Target,
    /// y ∈ [1, 2): where objects sliding down the slope come to rest.
    Cache,
    /// y ∈ [2, 5): falls from the source towards the cache.
    Slope,
    /// y ∈ [5, 6]: where objects start on the full task.
    Source,
}

impl Area {
    /// All areas, from the target (y = 0) to the source (y = 6).
    pub const ALL: [Area; 4] = [Area::Target, Area::Cache, Area::Slope, Area::Source];

    /// The area containing the point with this y coordinate (MODEL.md §1: an entity is in
    /// an area when its centre is). Values outside [0, 6] clamp to the nearest end area.
    pub fn at(y: f64) -> Area {
        if y < 1.0 {
            Area::Target
        } else if y < 2.0 {
            Area::Cache
        } else if y < 5.0 {
            Area::Slope
        } else {
            Area::Source
        }
    }

    /// The area's extent along y, `[start, end)` (the source includes y = 6).
    pub fn y_range(self) -> (f64, f64) {
        match self {
            Area::Target => (0.0, 1.0),
            Area::Cache => (1.0, 2.0),
            Area::Slope => (2.0, 5.0),
            Area::Source => (5.0, 6.0),
        }
    }

    /// Floor grey level read by the motor ground sensors **[SPEC decision]**:
    /// target 0, cache 1/3, slope 2/3, source 1.
    pub fn floor_grey(self) -> f64 {
        match self {
            Area::Target => 0.0,
            Area::Cache => 1.0 / 3.0,
            Area::Slope => 2.0 / 3.0,
            Area::Source => 1.0,
        }
    }

    /// Lower-case name as used in configs and files: `target`, `cache`, `slope`, `source`.
    pub fn name(self) -> &'static str {
        match self {
            Area::Target => "target",
            Area::Cache => "cache",
            Area::Slope => "slope",
            Area::Source => "source",
        }
    }
}

/// Grey level of the floor under the point (x, y): that of the area containing y.
pub fn floor_grey_at(y: f64) -> f64 {
    Area::at(y).floor_grey()
}

/// A light source hanging above the target (MODEL.md §1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Light {
    /// Position on the floor plane, metres.
    pub x: f64,
    /// Position on the floor plane, metres.
    pub y: f64,
    /// Height above the floor, metres.
    pub height: f64,
    /// Intensity: the light sensor divides the distance by it (ARGoS convention).
    pub intensity: f64,
}

/// Height of the lights above the floor, metres (MODEL.md §1).
pub const LIGHT_HEIGHT: f64 = 0.5;
/// Intensity of each light **[SPEC decision: so the gradient reaches the source]**.
pub const LIGHT_INTENSITY: f64 = 3.0;

/// The three lights at (0.5, 0.5), (1.0, 0.5), (1.5, 0.5), 0.5 m high, intensity 3.
pub const LIGHTS: [Light; 3] = [
    Light {
        x: 0.5,
        y: 0.5,
        height: LIGHT_HEIGHT,
        intensity: LIGHT_INTENSITY,
    },
    Light {
        x: 1.0,
        y: 0.5,
        height: LIGHT_HEIGHT,
        intensity: LIGHT_INTENSITY,
    },
    Light {
        x: 1.5,
        y: 0.5,
        height: LIGHT_HEIGHT,
        intensity: LIGHT_INTENSITY,
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn areas_split_the_arena_at_one_two_and_five_metres() {
        assert_eq!(Area::at(0.0), Area::Target);
        assert_eq!(Area::at(0.999), Area::Target);
        assert_eq!(Area::at(1.0), Area::Cache);
        assert_eq!(Area::at(1.999), Area::Cache);
        assert_eq!(Area::at(2.0), Area::Slope);
        assert_eq!(Area::at(4.999), Area::Slope);
        assert_eq!(Area::at(5.0), Area::Source);
        assert_eq!(Area::at(6.0), Area::Source);
    }

    #[test]
    fn floor_darkens_towards_the_target() {
        let greys: Vec<f64> = Area::ALL.iter().map(|a| a.floor_grey()).collect();
        assert_eq!(greys, vec![0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0]);
    }
}
