//! Constructed scenes: bodies at given poses with constant wheel commands and no
//! controllers, read from a scene file (the format of ARGoS's reference scenes,
//! `docs/SCENES.md`), so that anyone can hold this physics against another simulator.
//!
//! ```toml
//! ticks = 60          # control ticks of 0.1 s
//! substeps = 10       # optional; the simulator's default otherwise
//! areas = false       # optional, default false: a flat floor with no slope rules,
//!                     # no deliveries or respawns; true: the paper's arena (full task)
//! [[robot]]           # one table per robot, in order: footbot_0, footbot_1, …
//! x = 1.0             # m (arena frame: x across 0..2, y along 0..6)
//! y = 1.0
//! heading = 2.356194490   # rad, counter-clockwise from +x
//! left = 1.0          # m/s, held for the whole scene
//! right = 1.0
//! [[object]]          # one table per object: object_0, …
//! x = 1.0
//! y = 1.3
//! ```

use std::path::Path;

use controller::{Behaviour, WheelSpeeds};
use serde::Deserialize;
use thiserror::Error;

use crate::arena::Floor;
use crate::body::{Point, Pose};
use crate::episode::{
    Episode, EpisodeError, EpisodeResult, Layout, Scenario, SimulationSetting, TickRecord, Trace,
};
use crate::physics::PhysicsParams;
use crate::trial::{TrialError, TrialSink, record_episode};
use msgs::foraging_msgs::WheelVelocities;

/// A scene that cannot be read or run.
#[derive(Debug, Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("cannot read scene file {path}: {error}")]
    Read {
        /// The file.
        path: String,
        /// Why (in the message, so not also a source).
        error: std::io::Error,
    },
    /// The file is not a valid scene.
    #[error("scene file {path} is not valid: {message}")]
    Parse {
        /// The file.
        path: String,
        /// What is wrong, with the field.
        message: String,
    },
}

/// One robot of a scene: its initial pose and the wheel speeds it holds.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneRobot {
    /// Centre x, metres.
    pub x: f64,
    /// Centre y, metres.
    pub y: f64,
    /// Heading, radians counter-clockwise from +x.
    pub heading: f64,
    /// Left wheel speed, m/s, held for the whole scene.
    pub left: f64,
    /// Right wheel speed, m/s, held for the whole scene.
    pub right: f64,
}

/// One object of a scene: its initial centre.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneObject {
    /// Centre x, metres.
    pub x: f64,
    /// Centre y, metres.
    pub y: f64,
}

/// A constructed scene.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// Control ticks to simulate.
    pub ticks: u32,
    /// Physics sub-steps per tick (the simulator's default when absent).
    pub substeps: Option<u32>,
    /// The paper's areas (slope rules, deliveries to the target, respawns in the
    /// source) when true; a flat floor when false (the default).
    #[serde(default)]
    pub areas: bool,
    /// The robots, in order.
    #[serde(default)]
    pub robot: Vec<SceneRobot>,
    /// The objects, in order.
    #[serde(default)]
    pub object: Vec<SceneObject>,
}

impl Scene {
    /// The largest scene file read: 1 MiB, hundreds of times a real one (a file
    /// named by mistake is refused after that many bytes).
    pub const MAX_FILE_BYTES: u64 = 1 << 20;

    /// Reads a scene file.
    pub fn read(path: &Path) -> Result<Scene, SceneError> {
        let text = msgs::bounded_file::read_to_string(path, Self::MAX_FILE_BYTES, "a scene file")
            .map_err(|error| SceneError::Read {
            path: path.display().to_string(),
            error,
        })?;
        Scene::parse(&text).map_err(|message| SceneError::Parse {
            path: path.display().to_string(),
            message,
        })
    }

    /// Parses a scene from TOML text; the error names what is wrong.
    pub fn parse(text: &str) -> Result<Scene, String> {
        let scene: Scene = toml::from_str(text).map_err(|e| e.to_string())?;
        if scene.robot.is_empty() {
            return Err("a scene needs at least one [[robot]]".into());
        }
        if scene.ticks == 0 {
            return Err("ticks must be at least 1".into());
        }
        Ok(scene)
    }

    /// The scenario the scene runs in with `physics` (its sub-steps overridden by the
    /// scene's own when given): the full task's areas, the paper's tick rate, the
    /// scene's robots, objects, floor and ticks.
    pub fn scenario(&self, physics: PhysicsParams) -> Scenario {
        let mut setting = SimulationSetting::PAPER;
        setting.ticks = self.ticks;
        setting.physics = physics;
        if let Some(substeps) = self.substeps {
            setting.physics.substeps = substeps;
        }
        let floor = if self.areas {
            Floor::Areas
        } else {
            Floor::Flat
        };
        Scenario::new(Behaviour::Generalist, self.robot.len(), &setting)
            .with_arena(self.object.len(), floor)
    }

    /// The bodies' initial poses.
    pub fn layout(&self) -> Layout {
        Layout {
            robots: self
                .robot
                .iter()
                .map(|r| Pose {
                    x: r.x,
                    y: r.y,
                    heading: r.heading,
                })
                .collect(),
            objects: self
                .object
                .iter()
                .map(|o| Point { x: o.x, y: o.y })
                .collect(),
        }
    }

    /// Each robot's constant command.
    pub fn commands(&self) -> Vec<WheelSpeeds> {
        self.robot
            .iter()
            .map(|r| WheelSpeeds {
                left: r.left,
                right: r.right,
            })
            .collect()
    }

    /// Runs the scene with `physics` and returns every tick (tick 0 the initial state).
    /// Respawns (areas only) draw from `seed`.
    pub fn run(&self, physics: PhysicsParams, seed: u64) -> Result<Trace, EpisodeError> {
        let scenario = self.scenario(physics);
        let mut episode = Episode::with_layout(&scenario, seed, &self.layout())?;
        let commands = self.commands();
        let mut trace = Trace::default();
        while !episode.is_finished() {
            trace.ticks.push(TickRecord::of(&episode, &commands));
            episode.step(&commands)?;
        }
        trace.ticks.push(TickRecord::of(&episode, &commands));
        Ok(trace)
    }
}

impl Scene {
    /// Runs the scene with `physics` and sends its every message to `sink` as the
    /// lockstep simulator node publishes them (sensors, scans, poses, commands, status),
    /// each robot answering its sensors with its constant command: the scene as a trial,
    /// for a bag. Respawns (areas only) draw from `seed`.
    pub fn record<S>(
        &self,
        physics: PhysicsParams,
        seed: u64,
        sink: &mut S,
    ) -> Result<EpisodeResult, TrialError>
    where
        S: TrialSink,
        S::Error: std::fmt::Display,
    {
        let scenario = self.scenario(physics);
        let episode = Episode::with_layout(&scenario, seed, &self.layout())?;
        let commands = self.commands();
        record_episode(episode, sink, |sensors, out| {
            out.extend(
                sensors
                    .iter()
                    .zip(&commands)
                    .map(|(sensors, command)| WheelVelocities {
                        header: sensors.header.clone(),
                        trial: sensors.trial,
                        left: command.left,
                        right: command.right,
                    }),
            );
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_named_by_mistake_is_refused_after_the_size_limit_and_said_once() {
        let error = Scene::read(Path::new("/dev/zero")).unwrap_err();
        assert_eq!(
            error.to_string(),
            "cannot read scene file /dev/zero: more than 1048576 bytes, the most a scene file may hold: not a scene file"
        );
        assert!(std::error::Error::source(&error).is_none());
    }

    #[test]
    fn a_scene_file_in_the_reference_format_parses() {
        let scene = Scene::parse(
            "ticks = 20\nsubsteps = 10\nareas = false\n[[robot]]\nx = 1.0\ny = 1.0\n\
             heading = 1.5\nleft = 0.5\nright = 0.5\n[[object]]\nx = 1.0\ny = 1.3\n",
        )
        .unwrap();
        assert_eq!(scene.robot.len(), 1);
        assert_eq!(scene.object, vec![SceneObject { x: 1.0, y: 1.3 }]);
        assert_eq!(scene.scenario(PhysicsParams::default()).floor, Floor::Flat);
    }

    #[test]
    fn bad_scenes_say_what_is_wrong() {
        let unknown =
            Scene::parse("ticks = 2\nspeed = 3\n[[robot]]\nx=1\ny=1\nheading=0\nleft=0\nright=0\n");
        assert!(unknown.unwrap_err().contains("speed"));
        assert!(Scene::parse("ticks = 2\n").unwrap_err().contains("robot"));
        let missing = Scene::parse("ticks = 2\n[[robot]]\nx=1\ny=1\nheading=0\nleft=0\n");
        assert!(missing.unwrap_err().contains("right"));
    }

    #[test]
    fn running_a_scene_records_every_tick() {
        let scene = Scene::parse(
            "ticks = 5\n[[robot]]\nx = 1.0\ny = 1.0\nheading = 0.0\nleft = 1.0\nright = 1.0\n",
        )
        .unwrap();
        let trace = scene.run(PhysicsParams::default(), 0).unwrap();
        assert_eq!(trace.ticks.len(), 6);
        assert!(trace.ticks[5].robots[0].pose.x > 1.2);
    }
}
