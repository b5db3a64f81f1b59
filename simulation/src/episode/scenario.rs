//! What an episode simulates: which areas objects start in and go to, how many robots
//! and objects, and the [`SimulationSetting`] (how long, at which tick rate, how finely
//! the physics is stepped).

use controller::Behaviour;
use thiserror::Error;

use super::setting::{SettingError, SimulationSetting};
use crate::arena::{Area, Floor};
use crate::body::OBJECT_COUNT;

/// The area a behaviour's objects start (and respawn) in (MODEL.md §7).
pub fn initial_area(behaviour: Behaviour) -> Area {
    match behaviour {
        Behaviour::Generalist | Behaviour::Dropper => Area::Source,
        Behaviour::Collector => Area::Cache,
    }
}

/// The area whose objects count as a behaviour's deliveries (MODEL.md §7).
pub fn goal_area(behaviour: Behaviour) -> Area {
    match behaviour {
        Behaviour::Generalist | Behaviour::Collector => Area::Target,
        Behaviour::Dropper => Area::Cache,
    }
}

/// The behaviour whose task moves objects from `initial` to `goal`, if any (the
/// inverse of [`initial_area`] and [`goal_area`]).
pub fn behaviour_of_areas(initial: Area, goal: Area) -> Option<Behaviour> {
    Behaviour::ALL
        .into_iter()
        .find(|&b| initial_area(b) == initial && goal_area(b) == goal)
}

/// One episode's task and setting: the behaviour's areas, the team, the arena's
/// objects and floor, and how it is simulated. The full task (post-evaluation,
/// specialist teams) is the generalist's: objects from the source to the target.
///
/// Built by [`Scenario::new`] alone (other crates cannot write it as a literal), so
/// every path — evolution, workers, nodes, post-evaluation, tools — derives its
/// scenario from a [`SimulationSetting`] the same way.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct Scenario {
    /// Where objects start and respawn.
    pub initial_area: Area,
    /// Where objects count as delivered.
    pub goal_area: Area,
    /// Number of foot-bots.
    pub robots: usize,
    /// Number of objects (paper: M = 10).
    pub objects: usize,
    /// The paper's areas with the slope's rules and deliveries, or a flat floor.
    pub floor: Floor,
    /// How the episode is simulated: tick rate, length, physics, open choices.
    pub setting: SimulationSetting,
}

/// A scenario that cannot be simulated.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ScenarioError {
    /// No robot at all.
    #[error("a scenario needs at least one robot")]
    NoRobots,
    /// Objects would start where they count as delivered.
    #[error("initial area and goal area are both the {0}")]
    GoalIsInitialArea(&'static str),
    /// The simulation setting cannot be simulated.
    #[error(transparent)]
    Setting(#[from] SettingError),
}

impl Scenario {
    /// The scenario `behaviour` is evolved in (MODEL.md §7: its initial and goal areas)
    /// with `robots` foot-bots and the paper's M = 10 objects on the paper's floor,
    /// simulated as `setting` says. The full task is [`Behaviour::Generalist`]'s.
    pub fn new(behaviour: Behaviour, robots: usize, setting: &SimulationSetting) -> Scenario {
        Scenario {
            initial_area: initial_area(behaviour),
            goal_area: goal_area(behaviour),
            robots,
            objects: OBJECT_COUNT,
            floor: Floor::Areas,
            setting: *setting,
        }
    }

    /// [`Scenario::new`] in the paper's setting ([`SimulationSetting::PAPER`]).
    pub fn for_behaviour(behaviour: Behaviour, robots: usize) -> Scenario {
        Scenario::new(behaviour, robots, &SimulationSetting::PAPER)
    }

    /// The full foraging task (source → target) with `robots` foot-bots in the
    /// paper's setting: what post-evaluation measures, for generalists and specialist
    /// teams alike.
    pub fn full_task(robots: usize) -> Scenario {
        Scenario::for_behaviour(Behaviour::Generalist, robots)
    }

    /// The same task in another arena: `objects` objects on `floor` (constructed
    /// scenes, docs/SCENES.md).
    pub fn with_arena(mut self, objects: usize, floor: Floor) -> Scenario {
        self.objects = objects;
        self.floor = floor;
        self
    }

    /// Length of one control tick, seconds ([`SimulationSetting::tick_seconds`]).
    pub fn tick_seconds(&self) -> f64 {
        self.setting.tick_seconds()
    }

    /// Checks that the scenario can be simulated.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        if self.robots == 0 {
            return Err(ScenarioError::NoRobots);
        }
        if self.initial_area == self.goal_area {
            return Err(ScenarioError::GoalIsInitialArea(self.goal_area.name()));
        }
        self.setting.validate()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{PhysicsError, PhysicsParams};

    #[test]
    fn a_scenario_without_robots_says_so_once() {
        let error = crate::episode::EpisodeError::from(ScenarioError::NoRobots);
        assert_eq!(
            error.to_string(),
            "invalid scenario: a scenario needs at least one robot"
        );
        // The reason is the message, not also a cause said again after it.
        assert!(std::error::Error::source(&error).is_none(), "{error:?}");
    }

    #[test]
    fn behaviours_have_the_papers_areas() {
        assert_eq!(
            (
                initial_area(Behaviour::Generalist),
                goal_area(Behaviour::Generalist)
            ),
            (Area::Source, Area::Target)
        );
        assert_eq!(
            (
                initial_area(Behaviour::Dropper),
                goal_area(Behaviour::Dropper)
            ),
            (Area::Source, Area::Cache)
        );
        assert_eq!(
            (
                initial_area(Behaviour::Collector),
                goal_area(Behaviour::Collector)
            ),
            (Area::Cache, Area::Target)
        );
        assert_eq!(
            Scenario::for_behaviour(Behaviour::Dropper, 2).setting.ticks,
            600
        );
        for behaviour in Behaviour::ALL {
            assert_eq!(
                behaviour_of_areas(initial_area(behaviour), goal_area(behaviour)),
                Some(behaviour)
            );
        }
        assert_eq!(behaviour_of_areas(Area::Target, Area::Source), None);
    }

    #[test]
    fn bad_scenarios_are_refused() {
        assert_eq!(
            Scenario::full_task(0).validate(),
            Err(ScenarioError::NoRobots)
        );
        assert_eq!(
            Scenario::new(
                Behaviour::Generalist,
                2,
                &SimulationSetting::new(10, 600, 0)
            )
            .validate(),
            Err(ScenarioError::Setting(SettingError::NoSubsteps))
        );
        let mut s = Scenario::full_task(2);
        s.goal_area = Area::Source;
        assert!(matches!(
            s.validate(),
            Err(ScenarioError::GoalIsInitialArea("source"))
        ));
    }

    #[test]
    fn bad_slide_speeds_and_frictions_are_refused_by_name() {
        type Spoil = fn(&mut PhysicsParams);
        let cases: [(&str, Spoil); 4] = [
            ("slide_speed", |p| p.slide_speed = -0.1),
            ("slide_speed", |p| p.slide_speed = f64::NAN),
            ("body_friction", |p| p.body_friction = f64::INFINITY),
            ("wall_friction", |p| p.wall_friction = -1.0),
        ];
        for (name, spoil) in cases {
            let mut s = Scenario::full_task(2);
            spoil(&mut s.setting.physics);
            let error = s.validate().unwrap_err();
            assert!(
                matches!(error, ScenarioError::Setting(SettingError::Physics(PhysicsError::NotFiniteNonNegative { name: n, .. })) if n == name),
                "{error:?}"
            );
            assert!(error.to_string().contains(name), "{error}");
        }
        // Zero is a reading like any other: no slide, frictionless contacts.
        let mut s = Scenario::full_task(2);
        s.setting.physics.slide_speed = 0.0;
        s.setting.physics.body_friction = 0.0;
        s.setting.physics.wall_friction = 0.0;
        assert_eq!(s.validate(), Ok(()));
    }
}
