//! [`TrialMetadata`]: what a trial's bag carries so that `bag resim` can re-run it.

use std::collections::BTreeMap;
use std::str::FromStr;

use controller::Behaviour;
use controller::network::GENOME_LENGTH;

use crate::arena::{Area, Floor};
use crate::episode::{Scenario, SimulationSetting, behaviour_of_areas};
use crate::physics::PhysicsParams;
use crate::slope::{SlideRest, SlopeSpeedRule};

/// Name of the bag's metadata record describing its trial.
pub const TRIAL_METADATA: &str = "trial";

/// The software that wrote a bag, e.g. `foraging 0.1.0 (commit 5052858a1b2c)`
/// ([`msgs::software`]; the bag's `software` record has it in parts too).
pub fn software_version() -> String {
    msgs::software()
}

/// The physics engine the metadata's `engine` names: ARGoS's dynamics2d as
/// `physics` computes it, the only one (older bags may name the first pass's `rapier`).
pub const ENGINE: &str = "dynamics2d";

/// Keys this module writes itself; a label may not use them.
const RESERVED: [&str; 21] = [
    "software_version",
    "seed",
    "trial_id",
    "robots",
    "objects",
    "ticks",
    "initial_area",
    "goal_area",
    "substeps",
    "tick_seconds",
    "solver_iterations",
    "engine",
    "floor",
    "slide_rest",
    "slope_speed_rule",
    "slide_speed",
    "body_friction",
    "wall_friction",
    "genomes",
    "robot_genomes",
    "roles",
];

/// The label of a bag recorded from a constructed scene (`foraging-episode --scene`),
/// naming the scene file: its bodies start where the scene puts them, not where the
/// seed would, so the metadata alone cannot re-run it.
pub const SCENE_LABEL: &str = "scene";

/// A trial's identity and everything needed to re-run it.
#[derive(Debug, Clone, PartialEq)]
pub struct TrialMetadata {
    /// What was simulated.
    pub scenario: Scenario,
    /// The episode's seed.
    pub seed: u64,
    /// The trial id its messages carry (`FootBotSensors.trial`): the seed unless the
    /// simulator was given another (`--trial-id`).
    pub trial_id: u64,
    /// The distinct genomes of the team (empty when the recorder did not know
    /// them, e.g. a DDS recording whose controllers run elsewhere).
    pub genomes: Vec<Vec<f64>>,
    /// For each robot, the index of its genome in `genomes` (empty as `genomes`).
    pub robot_genomes: Vec<usize>,
    /// For each robot, the behaviour its genome was evolved for (may be empty).
    pub roles: Vec<Behaviour>,
    /// Free labels: the trial's identity (S, strategy, budget, run, trial, where
    /// the genomes come from), shown by `bag info`.
    pub labels: BTreeMap<String, String>,
    /// [`software_version`] of the writer.
    pub software_version: String,
}

/// Why a bag's trial metadata cannot be used.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MetadataError {
    /// A key is missing.
    #[error("the trial metadata has no `{0}`")]
    Missing(&'static str),
    /// The bag was simulated by a physics engine this version does not have: the first
    /// pass's rapier2d world, removed after the commit tagged `first-pass-rapier-physics`.
    #[error(
        "the trial was simulated with the {0:?} physics engine, which this version does not have \
         (only \"{ENGINE}\"; the first pass's rapier2d engine is in the commit tagged \
         first-pass-rapier-physics, docs/MODEL.md)"
    )]
    Engine(String),
    /// A value does not parse.
    #[error("the trial metadata's `{key}` is not valid: {value:?}")]
    Bad {
        /// The key.
        key: &'static str,
        /// Its value (cut to 80 characters).
        value: String,
    },
}

impl TrialMetadata {
    /// Metadata of `scenario` and `seed` with no genomes and no labels.
    pub fn new(scenario: &Scenario, seed: u64) -> TrialMetadata {
        TrialMetadata {
            scenario: *scenario,
            seed,
            trial_id: seed,
            genomes: Vec::new(),
            robot_genomes: Vec::new(),
            roles: Vec::new(),
            labels: BTreeMap::new(),
            software_version: software_version(),
        }
    }

    /// The metadata of a trial whose messages carry trial id `trial_id`.
    pub fn with_trial(mut self, trial_id: u64) -> TrialMetadata {
        self.trial_id = trial_id;
        self
    }

    /// The team: each robot's genome (the same slice for robots that share one).
    pub fn with_team(mut self, robots: &[(&[f64; GENOME_LENGTH], Behaviour)]) -> TrialMetadata {
        self.genomes.clear();
        self.robot_genomes.clear();
        self.roles.clear();
        for (genes, role) in robots {
            let index = match self
                .genomes
                .iter()
                .position(|g| g.as_slice() == genes.as_slice())
            {
                Some(index) => index,
                None => {
                    self.genomes.push(genes.to_vec());
                    self.genomes.len() - 1
                }
            };
            self.robot_genomes.push(index);
            self.roles.push(*role);
        }
        self
    }

    /// Adds the label `key` = `value` (reserved keys are prefixed with `label.`).
    pub fn label(mut self, key: &str, value: impl ToString) -> TrialMetadata {
        let key = if RESERVED.contains(&key) || key.starts_with("genome_") {
            format!("label.{key}")
        } else {
            key.to_owned()
        };
        self.labels.insert(key, value.to_string());
        self
    }

    /// Robot `i`'s genome, if the bag has the team's.
    pub fn robot_genome(&self, robot: usize) -> Option<&[f64]> {
        self.genomes
            .get(*self.robot_genomes.get(robot)?)
            .map(Vec::as_slice)
    }

    /// The metadata record's entries. Floats are written in their shortest
    /// round-tripping form, so they read back bit for bit. The model's readings added
    /// after the first bags (slope speed rule, slide speed, contact frictions) and the
    /// trial id are written only when not the default, so a default trial's bag keeps
    /// its bytes.
    pub fn to_entries(&self) -> BTreeMap<String, String> {
        let s = &self.scenario;
        let mut entries = self.labels.clone();
        let mut put = |k: &str, v: String| {
            entries.insert(k.to_owned(), v);
        };
        put("software_version", self.software_version.clone());
        put("seed", self.seed.to_string());
        if self.trial_id != self.seed {
            put("trial_id", self.trial_id.to_string());
        }
        put("robots", s.robots.to_string());
        put("objects", s.objects.to_string());
        put("ticks", s.setting.ticks.to_string());
        put("initial_area", s.initial_area.name().to_owned());
        put("goal_area", s.goal_area.name().to_owned());
        put("substeps", s.setting.physics.substeps.to_string());
        put("tick_seconds", format!("{:?}", s.tick_seconds()));
        put(
            "solver_iterations",
            s.setting.physics.solver_iterations.to_string(),
        );
        put("engine", ENGINE.to_owned());
        put(
            "slide_rest",
            match s.setting.slide_rest {
                SlideRest::Edge => "edge",
                SlideRest::Cache => "cache",
            }
            .to_owned(),
        );
        if !s.setting.slope_speed_rule.is_sign() {
            put(
                "slope_speed_rule",
                s.setting.slope_speed_rule.name().to_owned(),
            );
        }
        let default = PhysicsParams::default();
        let readings = [
            (
                "slide_speed",
                s.setting.physics.slide_speed,
                default.slide_speed,
            ),
            (
                "body_friction",
                s.setting.physics.body_friction,
                default.body_friction,
            ),
            (
                "wall_friction",
                s.setting.physics.wall_friction,
                default.wall_friction,
            ),
        ];
        for (key, value, default) in readings {
            if value.to_bits() != default.to_bits() {
                put(key, format!("{value:?}"));
            }
        }
        put(
            "floor",
            match s.floor {
                Floor::Areas => "areas",
                Floor::Flat => "flat",
            }
            .to_owned(),
        );
        put("genomes", self.genomes.len().to_string());
        for (k, genes) in self.genomes.iter().enumerate() {
            let text: Vec<String> = genes.iter().map(|g| format!("{g:?}")).collect();
            put(&format!("genome_{k}"), text.join(","));
        }
        put("robot_genomes", join(&self.robot_genomes));
        let roles: Vec<&str> = self.roles.iter().map(|r| r.name()).collect();
        put("roles", roles.join(","));
        entries
    }

    /// Reads back [`TrialMetadata::to_entries`].
    pub fn from_entries(
        entries: &BTreeMap<String, String>,
    ) -> Result<TrialMetadata, MetadataError> {
        let get = |key: &'static str| entries.get(key).ok_or(MetadataError::Missing(key));
        let bad = |key: &'static str, value: &str| MetadataError::Bad {
            key,
            value: value.chars().take(80).collect(),
        };
        fn parse<T: FromStr>(
            key: &'static str,
            value: &str,
            bad: impl Fn(&'static str, &str) -> MetadataError,
        ) -> Result<T, MetadataError> {
            value.parse().map_err(|_| bad(key, value))
        }
        let area = |key: &'static str| -> Result<Area, MetadataError> {
            let value = get(key)?;
            Area::ALL
                .into_iter()
                .find(|a| a.name() == value)
                .ok_or_else(|| bad(key, value))
        };
        let mut setting = SimulationSetting::new(
            ticks_per_second(get("tick_seconds")?).ok_or_else(|| {
                bad(
                    "tick_seconds",
                    get("tick_seconds").map_or("", String::as_str),
                )
            })?,
            parse("ticks", get("ticks")?, bad)?,
            parse("substeps", get("substeps")?, bad)?,
        );
        setting.physics.solver_iterations =
            parse("solver_iterations", get("solver_iterations")?, bad)?;
        let engine = get("engine")?;
        if engine != ENGINE {
            return Err(MetadataError::Engine(engine.chars().take(80).collect()));
        }
        // Bags written before slide_rest existed simulated the default.
        setting.slide_rest = match entries.get("slide_rest").map(String::as_str) {
            None | Some("edge") => SlideRest::Edge,
            Some("cache") => SlideRest::Cache,
            Some(other) => return Err(bad("slide_rest", other)),
        };
        // Nor had they the later readings: absent means the default.
        setting.slope_speed_rule = match entries.get("slope_speed_rule").map(String::as_str) {
            None | Some("sign") => SlopeSpeedRule::Sign,
            Some("continuous") => SlopeSpeedRule::Continuous,
            Some(other) => return Err(bad("slope_speed_rule", other)),
        };
        for (key, field) in [
            ("slide_speed", &mut setting.physics.slide_speed),
            ("body_friction", &mut setting.physics.body_friction),
            ("wall_friction", &mut setting.physics.wall_friction),
        ] {
            if let Some(value) = entries.get(key) {
                *field = parse(key, value, bad)?;
            }
        }
        let floor = match get("floor")?.as_str() {
            "areas" => Floor::Areas,
            "flat" => Floor::Flat,
            other => return Err(bad("floor", other)),
        };
        let (initial, goal) = (area("initial_area")?, area("goal_area")?);
        let behaviour = behaviour_of_areas(initial, goal)
            .ok_or_else(|| bad("goal_area", get("goal_area").map_or("", String::as_str)))?;
        let scenario = Scenario::new(behaviour, parse("robots", get("robots")?, bad)?, &setting)
            .with_arena(parse("objects", get("objects")?, bad)?, floor);
        let count: usize = parse("genomes", get("genomes")?, bad)?;
        // Each genome has an entry of its own: a larger count is an error below, not
        // an allocation.
        let mut genomes = Vec::with_capacity(count.min(entries.len()));
        for k in 0..count {
            let key = format!("genome_{k}");
            let text = entries
                .get(&key)
                .ok_or(MetadataError::Missing("genome_<k>"))?;
            let genes: Result<Vec<f64>, _> = text.split(',').map(str::parse).collect();
            match genes {
                Ok(g) if g.len() == GENOME_LENGTH => genomes.push(g),
                _ => return Err(bad("genome_<k>", text)),
            }
        }
        let list = |key: &'static str| -> Vec<&str> {
            entries
                .get(key)
                .map(|v| v.split(',').filter(|s| !s.is_empty()).collect())
                .unwrap_or_default()
        };
        let robot_genomes: Vec<usize> = list("robot_genomes")
            .into_iter()
            .map(|v| match v.parse::<usize>() {
                Ok(i) if i < genomes.len() => Ok(i),
                _ => Err(bad("robot_genomes", v)),
            })
            .collect::<Result<_, _>>()?;
        if !genomes.is_empty() && robot_genomes.len() != scenario.robots {
            return Err(bad("robot_genomes", get("robot_genomes")?));
        }
        let roles = list("roles")
            .into_iter()
            .map(|v| v.parse().map_err(|_| bad("roles", v)))
            .collect::<Result<_, _>>()?;
        let labels = entries
            .iter()
            .filter(|(k, _)| !RESERVED.contains(&k.as_str()) && !k.starts_with("genome_"))
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect();
        let seed = parse("seed", get("seed")?, bad)?;
        let trial_id = match entries.get("trial_id") {
            Some(value) => parse("trial_id", value, bad)?,
            None => seed,
        };
        Ok(TrialMetadata {
            scenario,
            seed,
            trial_id,
            genomes,
            robot_genomes,
            roles,
            labels,
            software_version: get("software_version")?.clone(),
        })
    }
}

/// The tick rate whose tick lasts `tick_seconds` (as written: the shortest
/// round-trip form of 1 / rate), or `None` if no whole rate gives that length.
fn ticks_per_second(tick_seconds: &str) -> Option<u32> {
    let seconds: f64 = tick_seconds.parse().ok()?;
    let rate = (1.0 / seconds).round();
    if !(1.0..=f64::from(u32::MAX)).contains(&rate) {
        return None;
    }
    let rate = rate as u32;
    (SimulationSetting::new(rate, 0, 1).tick_seconds().to_bits() == seconds.to_bits())
        .then_some(rate)
}

fn join(values: &[usize]) -> String {
    let text: Vec<String> = values.iter().map(usize::to_string).collect();
    text.join(",")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metadata_reads_back_bit_for_bit() {
        let genes_a = [0.1f64; GENOME_LENGTH];
        let mut genes_b = [-1.0 / 3.0; GENOME_LENGTH];
        genes_b[7] = f64::MIN_POSITIVE;
        let mut setting = SimulationSetting::new(8, 42, 3);
        setting.slide_rest = SlideRest::Cache;
        setting.slope_speed_rule = SlopeSpeedRule::Continuous;
        setting.physics.slide_speed = 0.3;
        setting.physics.body_friction = 0.1 + 0.2;
        setting.physics.wall_friction = 0.0;
        let scenario = Scenario::new(Behaviour::Collector, 4, &setting);
        assert_eq!(scenario.tick_seconds(), 0.125);
        let metadata = TrialMetadata::new(&scenario, 0xDEAD_BEEF_0123)
            .with_trial(u64::MAX)
            .with_team(&[
                (&genes_a, Behaviour::Dropper),
                (&genes_a, Behaviour::Dropper),
                (&genes_b, Behaviour::Collector),
                (&genes_b, Behaviour::Collector),
            ])
            .label("strategy", "specialists")
            .label("seed", "shadowed");
        assert_eq!(metadata.genomes.len(), 2);
        let back = TrialMetadata::from_entries(&metadata.to_entries()).unwrap();
        assert_eq!(back, metadata);
        assert_eq!(back.robot_genome(3).unwrap()[7], f64::MIN_POSITIVE);
        assert_eq!(back.labels["label.seed"], "shadowed");
    }

    #[test]
    fn a_default_trial_writes_none_of_the_later_readings() {
        // Bags of the default model keep their bytes: no entry for what was added
        // after them, and reading such a bag gives the default back.
        let scenario = Scenario::full_task(2);
        let entries = TrialMetadata::new(&scenario, 1).to_entries();
        for key in [
            "trial_id",
            "slope_speed_rule",
            "slide_speed",
            "body_friction",
            "wall_friction",
        ] {
            assert!(!entries.contains_key(key), "{key}");
        }
        let back = TrialMetadata::from_entries(&entries).unwrap();
        assert_eq!((back.scenario, back.trial_id), (scenario, 1));
        let mut slow = scenario;
        slow.setting.physics.slide_speed = 0.25;
        let entries = TrialMetadata::new(&slow, 1).to_entries();
        assert_eq!(entries["slide_speed"], "0.25");
        let mut entries = entries;
        entries.insert("wall_friction".into(), "slippery".into());
        assert_eq!(
            TrialMetadata::from_entries(&entries),
            Err(MetadataError::Bad {
                key: "wall_friction",
                value: "slippery".into()
            })
        );
    }

    #[test]
    fn a_huge_genome_count_is_an_error_not_an_allocation() {
        // Before, `Vec::with_capacity(count)` of a bag's claimed count panicked
        // ("capacity overflow") on a corrupt or hostile bag.
        let mut entries = TrialMetadata::new(&Scenario::full_task(2), 1).to_entries();
        entries.insert("genomes".into(), usize::MAX.to_string());
        assert_eq!(
            TrialMetadata::from_entries(&entries),
            Err(MetadataError::Missing("genome_<k>"))
        );
    }

    #[test]
    fn broken_metadata_is_named() {
        let mut entries = TrialMetadata::new(&Scenario::full_task(2), 1).to_entries();
        entries.insert("goal_area".into(), "moon".into());
        assert_eq!(
            TrialMetadata::from_entries(&entries),
            Err(MetadataError::Bad {
                key: "goal_area",
                value: "moon".into()
            })
        );
        // Areas no behaviour's task joins.
        entries.insert("goal_area".into(), "source".into());
        assert_eq!(
            TrialMetadata::from_entries(&entries),
            Err(MetadataError::Bad {
                key: "goal_area",
                value: "source".into()
            })
        );
        // A tick length no whole tick rate gives.
        entries.insert("goal_area".into(), "target".into());
        entries.insert("tick_seconds".into(), "0.3".into());
        assert_eq!(
            TrialMetadata::from_entries(&entries),
            Err(MetadataError::Bad {
                key: "tick_seconds",
                value: "0.3".into()
            })
        );
        entries.insert("tick_seconds".into(), "0.1".into());
        assert!(TrialMetadata::from_entries(&entries).is_ok());
        entries.remove("seed");
        assert_eq!(
            TrialMetadata::from_entries(&entries),
            Err(MetadataError::Missing("seed"))
        );
    }

    #[test]
    fn a_bag_of_the_removed_rapier_engine_says_where_that_engine_is() {
        let mut entries = TrialMetadata::new(&Scenario::full_task(2), 1).to_entries();
        assert_eq!(entries["engine"], "dynamics2d");
        entries.insert("engine".into(), "rapier".into());
        let error = TrialMetadata::from_entries(&entries).unwrap_err();
        assert_eq!(error, MetadataError::Engine("rapier".into()));
        let message = error.to_string();
        assert!(
            message.contains("\"rapier\"") && message.contains("first-pass-rapier-physics"),
            "{message}"
        );
    }
}
