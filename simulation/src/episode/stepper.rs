//! [`Episode`]: the tick-by-tick stepper shared by the in-process runner and the nodes.

use controller::WheelSpeeds;
use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use thiserror::Error;

use super::scenario::{Scenario, ScenarioError};
use crate::arena::{Area, Floor};
use crate::body::{OBJECT_RADIUS, Point, Pose, ROBOT_RADIUS};
use crate::locomotion::drive_target;
use crate::physics::ArenaPhysics;
use crate::placement::{Disc, Region, random_free_spot};
use crate::sensors::{LIDAR_RAYS, Scene, SensorReadings, lidar_scan, sense};
use crate::slope::SlideRest;

/// Why an episode could not start or go on.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum EpisodeError {
    /// The scenario is not simulable. Its reason is this error's message, not a
    /// cause behind it, so that it is said once.
    #[error("invalid scenario: {0}")]
    Scenario(ScenarioError),
    /// No free spot was found for an initial pose (too many bodies for the area).
    #[error(
        "no free spot for {what} {index} in the {area} after many tries: too many bodies for the arena"
    )]
    NoRoom {
        /// "robot" or "object".
        what: &'static str,
        /// Which one.
        index: usize,
        /// The area it had to go in.
        area: &'static str,
    },
    /// A constructed layout does not fit the scenario or the arena.
    #[error("bad layout: {0}")]
    BadLayout(String),
    /// The number of commands differs from the number of robots.
    #[error("got {got} wheel commands for {robots} robots")]
    CommandCount {
        /// Commands given.
        got: usize,
        /// Robots in the episode.
        robots: usize,
    },
    /// The episode has already simulated all its ticks.
    #[error("the episode is over ({0} ticks)")]
    Finished(u32),
}

impl From<ScenarioError> for EpisodeError {
    fn from(error: ScenarioError) -> Self {
        Self::Scenario(error)
    }
}

/// Where every body starts: robots' poses and objects' centres.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Layout {
    /// One pose per robot.
    pub robots: Vec<Pose>,
    /// One centre per object.
    pub objects: Vec<Point>,
}

impl Layout {
    /// The random initial layout of MODEL.md §2–3: objects uniformly over free spots of the
    /// initial area, then robots uniformly over free spots of the whole arena, headings
    /// uniform in [0, 2π).
    pub fn random(scenario: &Scenario, rng: &mut ChaCha8Rng) -> Result<Layout, EpisodeError> {
        let mut occupied = Vec::with_capacity(scenario.robots + scenario.objects);
        let mut layout = Layout::default();
        let object_region = Region::area(scenario.initial_area, OBJECT_RADIUS);
        for index in 0..scenario.objects {
            let at = random_free_spot(rng, object_region, OBJECT_RADIUS, &occupied).ok_or(
                EpisodeError::NoRoom {
                    what: "object",
                    index,
                    area: scenario.initial_area.name(),
                },
            )?;
            occupied.push(Disc {
                centre: at,
                radius: OBJECT_RADIUS,
            });
            layout.objects.push(at);
        }
        let robot_region = Region::whole_arena(ROBOT_RADIUS);
        for index in 0..scenario.robots {
            let at = random_free_spot(rng, robot_region, ROBOT_RADIUS, &occupied).ok_or(
                EpisodeError::NoRoom {
                    what: "robot",
                    index,
                    area: "arena",
                },
            )?;
            let heading = rng.random_range(0.0..std::f64::consts::TAU);
            occupied.push(Disc {
                centre: at,
                radius: ROBOT_RADIUS,
            });
            layout.robots.push(Pose {
                x: at.x,
                y: at.y,
                heading,
            });
        }
        Ok(layout)
    }

    fn discs(&self) -> impl Iterator<Item = Disc> + '_ {
        let robots = self.robots.iter().map(|p| Disc {
            centre: Point { x: p.x, y: p.y },
            radius: ROBOT_RADIUS,
        });
        robots.chain(self.objects.iter().map(|&centre| Disc {
            centre,
            radius: OBJECT_RADIUS,
        }))
    }

    /// Checks counts, that every centre lies inside the arena, and that no centre lies
    /// inside another body. Bodies may overlap each other and the walls by less than
    /// that, as bodies in contact do (2–16 mm in ARGoS): ARGoS accepts such poses and
    /// its contact model leaves overlaps below its collision slop alone (MODEL.md §3).
    pub fn check(&self, scenario: &Scenario) -> Result<(), EpisodeError> {
        if self.robots.len() != scenario.robots || self.objects.len() != scenario.objects {
            return Err(EpisodeError::BadLayout(format!(
                "{} robots and {} objects for a scenario of {} and {}",
                self.robots.len(),
                self.objects.len(),
                scenario.robots,
                scenario.objects
            )));
        }
        let discs: Vec<Disc> = self.discs().collect();
        for (i, a) in discs.iter().enumerate() {
            if !Region::whole_arena(0.0).contains(a.centre) {
                return Err(EpisodeError::BadLayout(format!(
                    "body {i} at {:?} has its centre outside the arena's walls",
                    a.centre
                )));
            }
            for (j, b) in discs.iter().enumerate().skip(i + 1) {
                let apart = libm::hypot(a.centre.x - b.centre.x, a.centre.y - b.centre.y);
                if apart < a.radius.max(b.radius) {
                    return Err(EpisodeError::BadLayout(format!(
                        "bodies {i} at {:?} and {j} at {:?} are {apart:.4} m apart: a centre \
                         lies inside the other body",
                        a.centre, b.centre
                    )));
                }
            }
        }
        Ok(())
    }
}

/// What one tick did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TickReport {
    /// The tick just completed (1 for the first step).
    pub tick: u32,
    /// Objects delivered during this tick.
    pub delivered: u32,
}

/// One episode being simulated: reset by [`Episode::new`] with a seed, then advanced a
/// tick at a time by [`Episode::step`] with one wheel command per robot.
///
/// Tick order (MODEL.md §5): apply commands → physics sub-steps → deliveries and respawns →
/// sense. Tick 0's readings (of the initial state) are available right after `new`.
pub struct Episode {
    scenario: Scenario,
    seed: u64,
    trial: u64,
    physics: ArenaPhysics,
    rng: ChaCha8Rng,
    tick: u32,
    deliveries: u32,
    poses: Vec<Pose>,
    /// Centres of the objects now in the arena (parked ones excluded), for the sensors.
    object_centres: Vec<Point>,
    /// Every robot's gripper-disc centre, refreshed with the poses.
    gripper_centres: Vec<Point>,
    readings: Vec<SensorReadings>,
    /// Every robot's 72 LiDAR ray ranges, cast with its readings, if asked for
    /// ([`Episode::with_scans`]); empty otherwise.
    scans: Vec<[f64; LIDAR_RAYS]>,
    /// Scratch space for placement, reused every tick.
    occupied: Vec<Disc>,
    /// Which objects were on the slope after the last tick (for [`SlideRest::Cache`]).
    on_slope: Vec<bool>,
}

impl Episode {
    /// Resets a new episode of `scenario` with `seed`: objects uniformly in the initial
    /// area, then robots uniformly over the whole arena with uniform headings, no body
    /// overlapping another (MODEL.md §2–3); then senses tick 0.
    pub fn new(scenario: &Scenario, seed: u64) -> Result<Episode, EpisodeError> {
        scenario.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let layout = Layout::random(scenario, &mut rng)?;
        Episode::start(scenario, seed, rng, &layout)
    }

    /// A new episode of `scenario` from a constructed `layout` (for tests and demos);
    /// `seed` drives only the respawns. The layout must fit the scenario's robot and
    /// object counts ([`Layout::check`] says what else it must do).
    pub fn with_layout(
        scenario: &Scenario,
        seed: u64,
        layout: &Layout,
    ) -> Result<Episode, EpisodeError> {
        scenario.validate()?;
        layout.check(scenario)?;
        Episode::start(scenario, seed, ChaCha8Rng::seed_from_u64(seed), layout)
    }

    fn start(
        scenario: &Scenario,
        seed: u64,
        rng: ChaCha8Rng,
        layout: &Layout,
    ) -> Result<Episode, EpisodeError> {
        let mut physics = ArenaPhysics::new(
            scenario.setting.physics,
            scenario.tick_seconds(),
            scenario.floor,
        );
        for at in &layout.objects {
            physics.add_object(*at);
        }
        for pose in &layout.robots {
            physics.add_robot(*pose);
        }
        let mut episode = Episode {
            scenario: *scenario,
            seed,
            trial: seed,
            physics,
            rng,
            tick: 0,
            deliveries: 0,
            poses: Vec::with_capacity(scenario.robots),
            object_centres: Vec::with_capacity(scenario.objects),
            gripper_centres: Vec::with_capacity(scenario.robots),
            readings: vec![SensorReadings::default(); scenario.robots],
            scans: Vec::new(),
            occupied: Vec::with_capacity(scenario.robots + scenario.objects),
            on_slope: vec![false; scenario.objects],
        };
        episode.note_objects_on_slope();
        episode.read_robot_poses();
        episode.observe();
        Ok(episode)
    }

    /// The scenario being simulated.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The seed the episode was reset with.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The trial id its messages carry (`FootBotSensors.trial`): the seed, unless
    /// [`Episode::with_trial`] set another. It names the trial on a shared DDS domain
    /// and changes nothing simulated.
    pub fn trial(&self) -> u64 {
        self.trial
    }

    /// The episode with its messages carrying trial id `trial` ([`Episode::trial`]).
    pub fn with_trial(mut self, trial: u64) -> Episode {
        self.trial = trial;
        self
    }

    /// The episode casting every robot's 72 LiDAR rays with its readings at each tick
    /// and keeping them for [`Episode::lidar_scan`]: for a trial that sends every scan
    /// (`/footbot_<i>/scan`), which then costs no second LiDAR pass. The readings are
    /// the same bits either way.
    pub fn with_scans(mut self) -> Episode {
        self.scans = vec![[f64::INFINITY; LIDAR_RAYS]; self.poses.len()];
        self.observe();
        self
    }

    /// Ticks simulated so far (0 right after reset).
    pub fn tick(&self) -> u32 {
        self.tick
    }

    /// Whether all the scenario's ticks have been simulated.
    pub fn is_finished(&self) -> bool {
        self.tick >= self.scenario.setting.ticks
    }

    /// Objects delivered to the goal area so far (the fitness, C_target or F_D).
    pub fn deliveries(&self) -> u32 {
        self.deliveries
    }

    /// Every robot's pose now.
    pub fn robot_poses(&self) -> &[Pose] {
        &self.poses
    }

    /// Object `object`'s centre, or `None` while it waits for a free spot to respawn.
    pub fn object(&self, object: usize) -> Option<Point> {
        self.physics
            .object_is_active(object)
            .then(|| self.physics.object_position(object))
    }

    /// Number of objects (waiting ones included).
    pub fn object_count(&self) -> usize {
        self.physics.object_count()
    }

    /// What robot `robot` senses now (after the last tick, or at reset).
    pub fn sensors(&self, robot: usize) -> &SensorReadings {
        &self.readings[robot]
    }

    /// Every robot's readings now, in robot order.
    pub fn all_sensors(&self) -> &[SensorReadings] {
        &self.readings
    }

    /// The 72 LiDAR ray ranges of robot `robot` now (metres from the body surface,
    /// infinity when nothing is within range), for a `sensor_msgs/LaserScan`.
    /// Cast with the readings if the episode keeps its scans ([`Episode::with_scans`]),
    /// else cast now (the LiDAR alone).
    pub fn lidar_scan(&self, robot: usize) -> [f64; LIDAR_RAYS] {
        if let Some(scan) = self.scans.get(robot) {
            return *scan;
        }
        let scene = Scene {
            robots: &self.poses,
            grippers: &self.gripper_centres,
            objects: &self.object_centres,
        };
        lidar_scan(&scene, robot)
    }

    /// Advances one tick with one command per robot (in robot order): commands are
    /// clamped to [0, 1] m/s and set with each robot's heading at the tick's start.
    pub fn step(&mut self, commands: &[WheelSpeeds]) -> Result<TickReport, EpisodeError> {
        if commands.len() != self.poses.len() {
            return Err(EpisodeError::CommandCount {
                got: commands.len(),
                robots: self.poses.len(),
            });
        }
        if self.is_finished() {
            return Err(EpisodeError::Finished(self.scenario.setting.ticks));
        }
        for (robot, (pose, command)) in self.poses.iter().zip(commands).enumerate() {
            let target = drive_target(
                *pose,
                *command,
                self.scenario.floor,
                self.scenario.setting.slope_speed_rule,
            );
            self.physics.set_drive(robot, target);
        }
        self.physics.step_tick();
        self.tick += 1;
        self.read_robot_poses();
        let delivered = match self.scenario.floor {
            Floor::Areas if self.scenario.setting.slide_rest == SlideRest::Cache => {
                self.rest_slid_objects_in_the_cache();
                let delivered = self.deliver_and_respawn();
                self.note_objects_on_slope();
                delivered
            }
            Floor::Areas => self.deliver_and_respawn(),
            Floor::Flat => 0,
        };
        self.deliveries += delivered;
        self.observe();
        Ok(TickReport {
            tick: self.tick,
            delivered,
        })
    }

    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn read_robot_poses(&mut self) {
        self.poses.clear();
        self.poses
            .extend((0..self.physics.robot_count()).map(|r| self.physics.robot_pose(r)));
        self.gripper_centres.clear();
        self.gripper_centres
            .extend(self.poses.iter().map(Pose::gripper_centre));
    }

    /// Counts objects in the goal area and moves them (and any still waiting) to free
    /// spots of the initial area; an object with no free spot waits for the next tick.
    #[cfg_attr(feature = "stage-profile", inline(never))]
    fn deliver_and_respawn(&mut self) -> u32 {
        let mut delivered = 0;
        let region = Region::area(self.scenario.initial_area, OBJECT_RADIUS);
        for object in 0..self.physics.object_count() {
            let active = self.physics.object_is_active(object);
            if active {
                if Area::at(self.physics.object_position(object).y) != self.scenario.goal_area {
                    continue;
                }
                delivered += 1;
                self.physics.park_object(object);
            }
            self.collect_occupied();
            match random_free_spot(&mut self.rng, region, OBJECT_RADIUS, &self.occupied) {
                Some(at) => self.physics.place_object(object, at),
                None => self.physics.park_object(object),
            }
        }
        delivered
    }

    /// Moves every object that has just slid from the slope into the cache to a
    /// uniformly random free spot of the cache ([`SlideRest::Cache`]).
    fn rest_slid_objects_in_the_cache(&mut self) {
        let region = Region::area(Area::Cache, OBJECT_RADIUS);
        for object in 0..self.physics.object_count() {
            if !self.on_slope[object]
                || !self.physics.object_is_active(object)
                || Area::at(self.physics.object_position(object).y) != Area::Cache
            {
                continue;
            }
            self.collect_occupied();
            if let Some(at) = random_free_spot(&mut self.rng, region, OBJECT_RADIUS, &self.occupied)
            {
                self.physics.place_object(object, at);
            }
        }
    }

    fn note_objects_on_slope(&mut self) {
        for object in 0..self.physics.object_count() {
            self.on_slope[object] = self.physics.object_is_active(object)
                && Area::at(self.physics.object_position(object).y) == Area::Slope;
        }
    }

    fn collect_occupied(&mut self) {
        self.occupied.clear();
        self.occupied.extend(self.poses.iter().map(|p| Disc {
            centre: Point { x: p.x, y: p.y },
            radius: ROBOT_RADIUS,
        }));
        for object in 0..self.physics.object_count() {
            if self.physics.object_is_active(object) {
                self.occupied.push(Disc {
                    centre: self.physics.object_position(object),
                    radius: OBJECT_RADIUS,
                });
            }
        }
    }

    /// Refreshes object centres and every robot's sensor readings.
    fn observe(&mut self) {
        self.object_centres.clear();
        for object in 0..self.physics.object_count() {
            if self.physics.object_is_active(object) {
                self.object_centres
                    .push(self.physics.object_position(object));
            }
        }
        let scene = Scene {
            robots: &self.poses,
            grippers: &self.gripper_centres,
            objects: &self.object_centres,
        };
        if self.scans.is_empty() {
            for (robot, readings) in self.readings.iter_mut().enumerate() {
                sense(&scene, robot, readings, None);
            }
        } else {
            for (robot, (readings, scan)) in
                self.readings.iter_mut().zip(&mut self.scans).enumerate()
            {
                sense(&scene, robot, readings, Some(scan));
            }
        }
    }

    /// The physics world, for tests and benchmarks that look inside.
    pub fn physics(&self) -> &ArenaPhysics {
        &self.physics
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeping_the_scans_changes_no_reading_and_no_scan() {
        let scenario = Scenario::full_task(6);
        let mut plain = Episode::new(&scenario, 5).unwrap();
        let mut kept = Episode::new(&scenario, 5).unwrap().with_scans();
        let speeds: Vec<WheelSpeeds> = (0..6)
            .map(|i| WheelSpeeds {
                left: 0.15 * i as f64,
                right: 0.9 - 0.1 * i as f64,
            })
            .collect();
        for _ in 0..80 {
            for robot in 0..6 {
                assert_eq!(plain.sensors(robot), kept.sensors(robot));
                assert_eq!(
                    plain.lidar_scan(robot).map(f64::to_bits),
                    kept.lidar_scan(robot).map(f64::to_bits)
                );
            }
            plain.step(&speeds).unwrap();
            kept.step(&speeds).unwrap();
        }
    }
}
