//! `bag resim`: re-runs a recorded trial from its metadata and compares every
//! re-simulated message with the recorded one.

use std::fmt;
use std::path::{Path, PathBuf};

use controller::{GenomeFile, Network};
use msgs::RosMessage;
use msgs::bag::BagMessage;
use simulation::trial::{
    SCENE_LABEL, TRIAL_METADATA, TopicNames, TrialMessage, TrialMetadata, TrialSink, record_trial,
};

use super::decode::{AnyMessage, first_difference};
use super::error::BagToolError;
use super::info::{open, scan_intact};

/// How to re-run.
#[derive(Debug, Clone, Default)]
pub struct ResimOptions {
    /// Genome files for a bag that does not carry its team's (one for every
    /// robot, or one per robot); ignored if empty.
    pub genomes: Vec<PathBuf>,
    /// Re-runs with this many physics sub-steps per tick instead of the
    /// recorded number: "what if", and a check that resim sees a change.
    pub substeps: Option<u32>,
}

/// The first place where re-simulation and recording part.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Difference {
    /// Position of the message in the bag (0-based).
    pub index: usize,
    /// The topic.
    pub topic: String,
    /// The tick the message belongs to.
    pub tick: u64,
    /// What differs: a field path, or `topic`/`log time`/`message count`.
    pub field: String,
    /// The recorded value.
    pub recorded: String,
    /// The re-simulated value.
    pub resimulated: String,
}

/// What `bag resim` found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ResimOutcome {
    /// Every message equal, byte for byte.
    Identical {
        /// Messages compared.
        messages: usize,
        /// Whether the bag was incomplete (only its recovered part compared).
        incomplete: bool,
    },
    /// The first difference.
    Different(Difference),
}

impl fmt::Display for ResimOutcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ResimOutcome::Identical {
                messages,
                incomplete,
            } => {
                write!(f, "identical: {messages} messages")?;
                if *incomplete {
                    write!(
                        f,
                        " (the bag is incomplete: its recovered messages compared)"
                    )?;
                }
                Ok(())
            }
            ResimOutcome::Different(d) => write!(
                f,
                "first difference at message {} on {} (tick {}): {}: recorded {}, re-simulated {}",
                d.index, d.topic, d.tick, d.field, d.recorded, d.resimulated
            ),
        }
    }
}

/// Re-runs the trial of the bag at `path` and compares.
pub fn resim(path: &Path, options: &ResimOptions) -> Result<ResimOutcome, BagToolError> {
    let reader = open(path)?;
    let not_a_bag = |source| BagToolError::NotABag {
        path: path.to_owned(),
        source,
    };
    let scan = scan_intact(path, &reader)?;
    let entries = scan
        .metadata_named(TRIAL_METADATA)
        .ok_or_else(|| match &scan.problem {
            Some(problem) => BagToolError::TrialMetadataCut {
                path: path.to_owned(),
                problem: problem.clone(),
            },
            None => BagToolError::NotATrial {
                path: path.to_owned(),
            },
        })?;
    let mut metadata =
        TrialMetadata::from_entries(entries).map_err(|source| BagToolError::Metadata {
            path: path.to_owned(),
            source,
        })?;
    if let Some(scene) = metadata.labels.get(SCENE_LABEL) {
        return Err(BagToolError::SceneBag {
            path: path.to_owned(),
            scene: scene.clone(),
        });
    }
    same_definitions(path, &reader, &metadata.software_version)?;
    if let Some(substeps) = options.substeps {
        metadata.scenario.setting.physics.substeps = substeps;
    }
    let networks = team(path, &metadata, &options.genomes)?;
    let controllers: Vec<&Network> = networks.iter().collect();
    let (recorded, _) = reader.recover_messages().map_err(not_a_bag)?;
    if recorded.is_empty() {
        return Err(BagToolError::NoMessages {
            path: path.to_owned(),
            problem: scan
                .problem
                .clone()
                .unwrap_or_else(|| "the bag holds none".to_owned()),
        });
    }
    let namespace = recorded
        .iter()
        .find_map(|m| m.topic().strip_suffix("/clock").map(str::to_owned))
        .unwrap_or_default();
    let mut compare = Compare {
        names: TopicNames::new(
            if namespace.is_empty() {
                "/"
            } else {
                &namespace
            },
            metadata.scenario.robots,
        ),
        recorded: &recorded,
        next: 0,
        tick_ns: metadata.scenario.tick_seconds() * 1e9,
        complete: scan.complete,
        found: None,
        scratch: Vec::new(),
    };
    let result = record_trial(
        &metadata.scenario,
        metadata.seed,
        metadata.trial_id,
        &controllers,
        &mut compare,
    );
    if let Some(difference) = compare.found {
        return Ok(ResimOutcome::Different(difference));
    }
    let used_up = !scan.complete && compare.next == recorded.len();
    if !used_up {
        result?;
    }
    if let Some(extra) = recorded.get(compare.next) {
        return Ok(ResimOutcome::Different(Difference {
            index: compare.next,
            topic: extra.topic().to_owned(),
            tick: compare.tick(extra.log_time()),
            field: "message count".into(),
            recorded: format!("{} messages", recorded.len()),
            resimulated: format!("{} messages", compare.next),
        }));
    }
    Ok(ResimOutcome::Identical {
        messages: compare.next,
        incomplete: !scan.complete,
    })
}

/// The team's networks: the bag's genomes, or the files given.
fn team(
    path: &Path,
    metadata: &TrialMetadata,
    files: &[PathBuf],
) -> Result<Vec<Network>, BagToolError> {
    let robots = metadata.scenario.robots;
    if !files.is_empty() {
        let loaded: Vec<Network> = files
            .iter()
            .map(|f| {
                GenomeFile::load(f)
                    .map(|g| Network::new(&g.genome))
                    .map_err(|e| BagToolError::Genomes(format!("{}: {e}", f.display())))
            })
            .collect::<Result<_, _>>()?;
        return match loaded.len() {
            1 => Ok(vec![loaded[0].clone(); robots]),
            n if n == robots => Ok(loaded),
            n => Err(BagToolError::Genomes(format!(
                "{n} genome files for {robots} robots: give one for the whole team or one per robot"
            ))),
        };
    }
    (0..robots)
        .map(|i| {
            let genes = metadata
                .robot_genome(i)
                .ok_or_else(|| BagToolError::NoGenomes {
                    path: path.to_owned(),
                })?;
            Network::from_genes(genes).map_err(|e| BagToolError::Genomes(format!("robot {i}: {e}")))
        })
        .collect()
}

/// The sink that compares each re-simulated message with the next recorded one.
struct Compare<'a, 'b> {
    names: TopicNames,
    recorded: &'a [BagMessage<'b>],
    next: usize,
    tick_ns: f64,
    complete: bool,
    found: Option<Difference>,
    scratch: Vec<u8>,
}

/// Stops the re-simulation: a difference was found, or the recovered part of an
/// incomplete bag is used up.
#[derive(Debug)]
struct Stop;

impl fmt::Display for Stop {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("comparison stopped")
    }
}

impl Compare<'_, '_> {
    fn tick(&self, time_ns: u64) -> u64 {
        (time_ns as f64 / self.tick_ns).round() as u64
    }

    fn differ(
        &mut self,
        topic: &str,
        time_ns: u64,
        field: String,
        recorded: String,
        resimulated: String,
    ) -> Stop {
        self.found = Some(Difference {
            index: self.next,
            topic: topic.to_owned(),
            tick: self.tick(time_ns),
            field,
            recorded,
            resimulated,
        });
        Stop
    }
}

fn encode<T: RosMessage>(msg: &T, out: &mut Vec<u8>) -> &'static str {
    out.clear();
    // Our own types always encode.
    let _ = msgs::encode_cdr_into(msg, out);
    T::TYPE_NAME
}

impl TrialSink for Compare<'_, '_> {
    type Error = Stop;

    fn send(&mut self, time_ns: u64, message: TrialMessage) -> Result<(), Stop> {
        let names = &self.names;
        let robot = |i: usize| {
            names
                .robots
                .get(i)
                .cloned()
                .unwrap_or_else(|| TopicNames::new("/", i + 1).robots[i].clone())
        };
        let mut out = std::mem::take(&mut self.scratch);
        let (topic, type_name) = match &message {
            TrialMessage::Markers(m) => (names.markers.clone(), encode(m, &mut out)),
            TrialMessage::Sensors(i, m) => (robot(*i).sensors, encode(m, &mut out)),
            TrialMessage::Clock(m) => (names.clock.clone(), encode(m, &mut out)),
            TrialMessage::Tf(m) => (names.tf.clone(), encode(m, &mut out)),
            TrialMessage::Objects(m) => (names.objects.clone(), encode(m, &mut out)),
            TrialMessage::Scan(i, m) => (robot(*i).scan, encode(m, &mut out)),
            TrialMessage::Status(m) => (names.status.clone(), encode(m, &mut out)),
            TrialMessage::Command(i, m) => (robot(*i).commands, encode(m, &mut out)),
        };
        self.scratch = out;
        let Some(recorded) = self.recorded.get(self.next) else {
            if !self.complete {
                return Err(Stop);
            }
            let count = self.recorded.len();
            return Err(self.differ(
                &topic,
                time_ns,
                "message count".into(),
                format!("{count} messages"),
                "more".into(),
            ));
        };
        if recorded.topic() != topic {
            let r = recorded.topic().to_owned();
            return Err(self.differ(&topic, time_ns, "topic".into(), r, topic.clone()));
        }
        if recorded.log_time() != time_ns {
            let r = recorded.log_time().to_string();
            return Err(self.differ(
                &topic,
                time_ns,
                "log time (ns)".into(),
                r,
                time_ns.to_string(),
            ));
        }
        if recorded.cdr() != self.scratch.as_slice() {
            let ours = AnyMessage::decode(type_name, &self.scratch).map(|m| m.to_json());
            let theirs =
                AnyMessage::decode(recorded.schema_name(), recorded.cdr()).map(|m| m.to_json());
            let (field, r, s) = match (theirs, ours) {
                (Ok(a), Ok(b)) => first_difference(&a, &b).unwrap_or_else(|| {
                    (
                        "bytes (values print alike)".into(),
                        String::new(),
                        String::new(),
                    )
                }),
                _ => (
                    "bytes".into(),
                    format!("{} bytes", recorded.cdr().len()),
                    format!("{} bytes", self.scratch.len()),
                ),
            };
            return Err(self.differ(&topic, time_ns, field, r, s));
        }
        self.next += 1;
        Ok(())
    }
}

/// Refuses a bag whose messages of our own types (those a trial's stream has) follow
/// another definition than this version's: it would differ from the first message on,
/// which would read like a change of the physics.
fn same_definitions(
    path: &Path,
    reader: &msgs::bag::BagReader,
    software: &str,
) -> Result<(), BagToolError> {
    use msgs::foraging_msgs::{EpisodeStatus, FootBotSensors, WheelVelocities};
    use msgs::type_hash::type_hash;
    let ours = [
        (FootBotSensors::TYPE_NAME, type_hash::<FootBotSensors>()),
        (WheelVelocities::TYPE_NAME, type_hash::<WheelVelocities>()),
        (EpisodeStatus::TYPE_NAME, type_hash::<EpisodeStatus>()),
    ];
    // A torn bag has no summary to list its channels: its messages are compared.
    let Ok(topics) = reader.topics() else {
        return Ok(());
    };
    for topic in topics {
        let Some(recorded) = topic.topic_type_hash else {
            continue;
        };
        if let Some((_, hash)) = ours.iter().find(|(name, _)| *name == topic.type_name)
            && *hash != recorded
        {
            return Err(BagToolError::OtherDefinition {
                path: path.to_owned(),
                type_name: topic.type_name,
                recorded,
                ours: hash.clone(),
                software: software.to_owned(),
            });
        }
    }
    Ok(())
}
