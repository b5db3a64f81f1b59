//! What an episode simulates: which areas objects start in and go to, how many robots,
//! how long, and how finely the physics is stepped.

use controller_node::Behaviour;
use thiserror::Error;

use crate::arena::{Area, Floor};
use crate::body::OBJECT_COUNT;
use crate::physics::{PhysicsError, PhysicsParams};
use crate::slope::{SlideRest, SlopeSpeedRule};

/// Control ticks per second (SPEC §5: 10).
pub const TICKS_PER_SECOND: u32 = 10;
/// Length of one control tick, seconds.
pub const TICK_SECONDS: f64 = 1.0 / TICKS_PER_SECOND as f64;
/// Length of an episode, seconds (paper: T_eval = T_p-eval = 60 s).
pub const EPISODE_SECONDS: u32 = 60;

/// The area a behaviour's objects start (and respawn) in (SPEC §7).
pub fn initial_area(behaviour: Behaviour) -> Area {
    match behaviour {
        Behaviour::Generalist | Behaviour::Dropper => Area::Source,
        Behaviour::Collector => Area::Cache,
    }
}

/// The area whose objects count as a behaviour's deliveries (SPEC §7).
pub fn goal_area(behaviour: Behaviour) -> Area {
    match behaviour {
        Behaviour::Generalist | Behaviour::Collector => Area::Target,
        Behaviour::Dropper => Area::Cache,
    }
}

/// One episode's setting. The full task (post-evaluation, specialist teams) is the
/// generalist's: objects from the source to the target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scenario {
    /// Where objects start and respawn.
    pub initial_area: Area,
    /// Where objects count as delivered.
    pub goal_area: Area,
    /// Number of foot-bots.
    pub robots: usize,
    /// Number of objects (paper: M = 10).
    pub objects: usize,
    /// Control ticks to simulate (600 for 60 s).
    pub ticks: u32,
    /// The paper's areas with the slope's rules and deliveries, or a flat floor.
    pub floor: Floor,
    /// Where an object that slid off the slope comes to rest.
    pub slide_rest: SlideRest,
    /// How the slope's speed rule reads a robot's heading.
    pub slope_speed_rule: SlopeSpeedRule,
    /// How the physics is stepped.
    pub physics: PhysicsParams,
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
    /// Zero physics sub-steps per tick.
    #[error("physics sub-steps per tick must be at least 1")]
    NoSubsteps,
    /// The physics parameters cannot be simulated.
    #[error(transparent)]
    Physics(#[from] PhysicsError),
}

impl Scenario {
    /// The scenario a behaviour is evolved in with `robots` foot-bots (SPEC §7), 60 s,
    /// 10 objects, 10 physics sub-steps per tick.
    pub fn for_behaviour(behaviour: Behaviour, robots: usize) -> Scenario {
        Scenario {
            initial_area: initial_area(behaviour),
            goal_area: goal_area(behaviour),
            robots,
            objects: OBJECT_COUNT,
            ticks: EPISODE_SECONDS * TICKS_PER_SECOND,
            floor: Floor::Areas,
            slide_rest: SlideRest::Edge,
            slope_speed_rule: SlopeSpeedRule::Sign,
            physics: PhysicsParams::default(),
        }
    }

    /// The full foraging task (source → target) with `robots` foot-bots: what
    /// post-evaluation measures, for generalists and specialist teams alike.
    pub fn full_task(robots: usize) -> Scenario {
        Scenario::for_behaviour(Behaviour::Generalist, robots)
    }

    /// The same scenario with `substeps` physics sub-steps per tick.
    pub fn with_substeps(mut self, substeps: u32) -> Scenario {
        self.physics.substeps = substeps;
        self
    }

    /// Checks that the scenario can be simulated.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        if self.robots == 0 {
            return Err(ScenarioError::NoRobots);
        }
        if self.initial_area == self.goal_area {
            return Err(ScenarioError::GoalIsInitialArea(self.goal_area.name()));
        }
        if self.physics.substeps == 0 {
            return Err(ScenarioError::NoSubsteps);
        }
        self.physics.validate()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
        assert_eq!(Scenario::for_behaviour(Behaviour::Dropper, 2).ticks, 600);
    }

    #[test]
    fn bad_scenarios_are_refused() {
        assert_eq!(
            Scenario::full_task(0).validate(),
            Err(ScenarioError::NoRobots)
        );
        assert_eq!(
            Scenario::full_task(2).with_substeps(0).validate(),
            Err(ScenarioError::NoSubsteps)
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
            spoil(&mut s.physics);
            let error = s.validate().unwrap_err();
            assert!(
                matches!(error, ScenarioError::Physics(PhysicsError::NotFiniteNonNegative { name: n, .. }) if n == name),
                "{error:?}"
            );
            assert!(error.to_string().contains(name), "{error}");
        }
        // Zero is a reading like any other: no slide, frictionless contacts.
        let mut s = Scenario::full_task(2);
        s.physics.slide_speed = 0.0;
        s.physics.body_friction = 0.0;
        s.physics.wall_friction = 0.0;
        assert_eq!(s.validate(), Ok(()));
        // The rapier engine has its own friction: another value would be ignored.
        let mut s = Scenario::full_task(2);
        s.physics = PhysicsParams {
            body_friction: 0.3,
            ..PhysicsParams::first_pass()
        };
        assert_eq!(
            s.validate(),
            Err(ScenarioError::Physics(PhysicsError::FrictionWithRapier {
                name: "body_friction"
            }))
        );
        s.physics.slide_speed = 0.25;
        s.physics.body_friction = PhysicsParams::default().body_friction;
        assert_eq!(
            s.validate(),
            Ok(()),
            "the slide speed applies to rapier too"
        );
    }
}
