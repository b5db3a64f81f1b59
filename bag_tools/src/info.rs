//! `bag info`: what a bag holds, and whether it is whole.

use std::fmt;
use std::path::{Path, PathBuf};

use msgs::bag::{BagReader, BagScan, Durability, SOFTWARE_METADATA, TopicQos};
use simulation::trial::{TRIAL_METADATA, TrialMetadata};

use super::error::BagToolError;

/// What `bag info` reports of one bag.
#[derive(Debug, Clone)]
pub struct BagInfo {
    /// The file.
    pub path: PathBuf,
    /// Its size, bytes.
    pub size: u64,
    /// The record-by-record reading of it.
    pub scan: BagScan,
    /// The trial it records, if it is a trial bag with readable metadata.
    pub trial: Option<TrialMetadata>,
}

/// Reads the bag at `path` for `bag info`.
pub fn info(path: &Path) -> Result<BagInfo, BagToolError> {
    let reader = open(path)?;
    let scan = reader.scan().map_err(|source| BagToolError::NotABag {
        path: path.to_owned(),
        source,
    })?;
    let trial = scan
        .metadata_named(TRIAL_METADATA)
        .map(TrialMetadata::from_entries)
        .transpose()
        .map_err(|source| BagToolError::Metadata {
            path: path.to_owned(),
            source,
        })?;
    Ok(BagInfo {
        path: path.to_owned(),
        size: reader.bytes().len() as u64,
        scan,
        trial,
    })
}

/// The scan of the bag `reader` (read from `path`) for a command that takes its
/// messages: a damaged bag is refused, one cut short is read up to its last
/// complete chunk.
pub fn scan_intact(path: &Path, reader: &BagReader) -> Result<BagScan, BagToolError> {
    let scan = reader.scan().map_err(|source| BagToolError::NotABag {
        path: path.to_owned(),
        source,
    })?;
    if scan.corrupt {
        return Err(BagToolError::Corrupt {
            path: path.to_owned(),
            problem: scan.problem.clone().unwrap_or_default(),
        });
    }
    Ok(scan)
}

/// Opens the bag at `path`.
pub fn open(path: &Path) -> Result<BagReader, BagToolError> {
    BagReader::open(path).map_err(|e| match e {
        msgs::bag::BagError::Io(source) => BagToolError::Read {
            path: path.to_owned(),
            source,
        },
        source => BagToolError::NotABag {
            path: path.to_owned(),
            source,
        },
    })
}

impl fmt::Display for BagInfo {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let scan = &self.scan;
        writeln!(f, "bag:       {}", self.path.display())?;
        writeln!(
            f,
            "size:      {} bytes ({} chunks)",
            self.size, scan.chunk_count
        )?;
        if scan.complete {
            writeln!(f, "state:     complete")?;
        } else if scan.corrupt {
            writeln!(
                f,
                "state:     CORRUPT: {}; {} messages read before it",
                scan.problem.as_deref().unwrap_or("damaged"),
                scan.message_count
            )?;
        } else {
            writeln!(
                f,
                "state:     INCOMPLETE: {}; {} messages recovered",
                scan.problem.as_deref().unwrap_or("unfinished"),
                scan.message_count
            )?;
        }
        match scan.time_range {
            Some((start, end)) => writeln!(
                f,
                "duration:  {:.3} s (log time {:.3} s to {:.3} s)",
                (end - start) as f64 * 1e-9,
                start as f64 * 1e-9,
                end as f64 * 1e-9
            )?,
            None => writeln!(f, "duration:  no messages")?,
        }
        writeln!(f, "messages:  {}", scan.message_count)?;
        writeln!(f, "topics:")?;
        let width = scan.topics.iter().map(|t| t.topic.len()).max().unwrap_or(0);
        for topic in &scan.topics {
            let latched = topic
                .offered_qos_profiles
                .as_deref()
                .and_then(TopicQos::from_offered_qos_profiles_yaml)
                .is_some_and(|q| q.durability == Durability::TransientLocal);
            writeln!(
                f,
                "  {:width$}  {:>6} msgs  {}{}",
                topic.topic,
                topic.message_count,
                topic.type_name,
                if latched { "  (transient local)" } else { "" }
            )?;
        }
        match &self.trial {
            Some(trial) => {
                let s = &trial.scenario;
                writeln!(f, "trial:")?;
                writeln!(
                    f,
                    "  scenario: {} robots, {} objects, {} → {}, {} ticks of {} s, {} physics sub-steps ({}, {} solver iterations)",
                    s.robots,
                    s.objects,
                    s.initial_area.name(),
                    s.goal_area.name(),
                    s.setting.ticks,
                    s.tick_seconds(),
                    s.setting.physics.substeps,
                    simulation::trial::ENGINE,
                    s.setting.physics.solver_iterations
                )?;
                writeln!(f, "  seed:     {}", trial.seed)?;
                if trial.genomes.is_empty() {
                    writeln!(f, "  genomes:  not recorded (resim needs --genome)")?;
                } else {
                    let roles: Vec<&str> = trial.roles.iter().map(|r| r.name()).collect();
                    writeln!(
                        f,
                        "  genomes:  {} embedded; robots: {}",
                        trial.genomes.len(),
                        roles.join(", ")
                    )?;
                }
                for (key, value) in &trial.labels {
                    writeln!(f, "  {key}: {value}")?;
                }
                writeln!(f, "  written by {}", trial.software_version)?;
            }
            None => {
                let names: Vec<&str> = scan
                    .metadata
                    .iter()
                    .map(|m| m.name.as_str())
                    .filter(|n| *n != SOFTWARE_METADATA)
                    .collect();
                if !names.is_empty() {
                    writeln!(f, "metadata:  {}", names.join(", "))?;
                }
            }
        }
        if let Some(software) = scan.metadata_named(SOFTWARE_METADATA) {
            let get = |k: &str| software.get(k).map_or("?", String::as_str);
            writeln!(f, "software:  {} {}", get("name"), get("version"))?;
        }
        Ok(())
    }
}
