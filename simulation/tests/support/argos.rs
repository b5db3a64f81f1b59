//! Holding a scene's trajectories against ARGoS's recorded ones (`tests/argos/`): shared
//! by the scene test and the physics benches.
#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use simulation::episode::Trace;
use simulation::physics::PhysicsParams;
use simulation::scene::Scene;

/// The reference scenes' folder.
pub fn reference_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/argos")
}

/// The names of ARGoS's reference scenes.
pub const SCENES: [&str; 5] = ["wall45", "push", "shove", "headon", "spin"];

/// One body's poses, tick by tick: (x, y, heading).
pub type Track = Vec<(f64, f64, f64)>;

/// Every body's track by ARGoS's entity name (`fb<i>`, `cyl<j>`).
pub type Tracks = BTreeMap<String, Track>;

/// Reads `NAME.argos.csv`.
pub fn argos_tracks(name: &str) -> Tracks {
    let path = reference_dir().join(format!("{name}.argos.csv"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    let mut tracks = Tracks::new();
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let tick: usize = f[0].parse().unwrap();
        let track = tracks.entry(f[1].to_string()).or_default();
        assert_eq!(track.len(), tick, "{name}: ticks of {} out of order", f[1]);
        track.push((
            f[2].parse().unwrap(),
            f[3].parse().unwrap(),
            f[4].parse().unwrap(),
        ));
    }
    tracks
}

/// Our trace as tracks under ARGoS's names.
pub fn our_tracks(trace: &Trace) -> Tracks {
    let mut tracks = Tracks::new();
    for record in &trace.ticks {
        for (i, r) in record.robots.iter().enumerate() {
            tracks
                .entry(format!("fb{i}"))
                .or_default()
                .push((r.pose.x, r.pose.y, r.pose.heading));
        }
        for (j, o) in record.objects.iter().enumerate() {
            let p = o.expect("objects never leave a flat scene");
            tracks
                .entry(format!("cyl{j}"))
                .or_default()
                .push((p.x, p.y, 0.0));
        }
    }
    tracks
}

/// Runs the scene file at `path` with `physics` (which replaces the file's own
/// sub-steps, so that settings can be compared).
pub fn run_scene(path: &Path, physics: PhysicsParams) -> Trace {
    let mut scene = Scene::read(path).unwrap();
    scene.substeps = None;
    scene.run(physics, 0).unwrap()
}

/// How far one body's track is from ARGoS's.
#[derive(Debug, Clone, Copy)]
pub struct Deviation {
    /// Distance between the final positions, metres.
    pub final_error: f64,
    /// The largest distance at any tick, metres.
    pub max_error: f64,
    /// ARGoS's path length, metres.
    pub argos_path: f64,
}

impl Deviation {
    /// The criterion: final position within max(5 cm, 10 % of ARGoS's path).
    pub fn tolerance(&self) -> f64 {
        (0.05f64).max(0.1 * self.argos_path)
    }

    /// Whether the final position is within [`Deviation::tolerance`].
    pub fn matches(&self) -> bool {
        self.final_error <= self.tolerance()
    }
}

fn distance(a: (f64, f64, f64), b: (f64, f64, f64)) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}

/// Each body's deviation from ARGoS in scene `name` run with `physics`.
pub fn deviations(name: &str, physics: PhysicsParams) -> BTreeMap<String, Deviation> {
    let argos = argos_tracks(name);
    let ours = our_tracks(&run_scene(
        &reference_dir().join(format!("{name}.toml")),
        physics,
    ));
    argos
        .iter()
        .map(|(entity, theirs)| {
            let mine = &ours[entity];
            assert_eq!(mine.len(), theirs.len(), "{name}/{entity}: tick count");
            let argos_path = theirs.windows(2).map(|w| distance(w[0], w[1])).sum();
            let max_error = mine
                .iter()
                .zip(theirs)
                .map(|(a, b)| distance(*a, *b))
                .fold(0.0, f64::max);
            let final_error = distance(*mine.last().unwrap(), *theirs.last().unwrap());
            (
                entity.clone(),
                Deviation {
                    final_error,
                    max_error,
                    argos_path,
                },
            )
        })
        .collect()
}
