//! [`TrialRecorder`]: a trial's message stream into an MCAP bag.

use std::fs::File;
use std::io::{BufWriter, Seek, Write};
use std::path::Path;

use msgs::bag::{BagCompression, BagError, BagOptions, BagWriter, ChannelHandle};
use msgs::foraging_msgs::{EpisodeStatus, FootBotSensors, WheelVelocities};
use msgs::geometry_msgs::PoseArray;
use msgs::rosgraph_msgs::Clock;
use msgs::sensor_msgs::LaserScan;
use msgs::tf2_msgs::TFMessage;
use msgs::topics;
use msgs::visualization_msgs::MarkerArray;

use super::message::{TrialMessage, TrialSink};
use super::metadata::TrialMetadata;
use super::names::TopicNames;

/// The bag's chunk is closed and flushed after the status of every tick that is a
/// multiple of this (5 s of simulated time): a writer killed mid-trial leaves a
/// bag readable up to the last such tick. Fixed by the data, so the bytes stay a
/// pure function of the messages.
pub const FLUSH_EVERY_TICKS: u32 = 50;

/// How trial bags are written: LZ4 chunks of at most 1 MiB. Zstandard makes
/// files about a third smaller but costs more than the simulation itself
/// (BENCHMARKS.md, "Trial bags").
pub const TRIAL_BAG_OPTIONS: BagOptions = BagOptions {
    compression: BagCompression::Lz4,
    chunk_size: 1024 * 1024,
};

/// Records a trial's messages on their topics, with the QoS the simulator node
/// offers on each ([`msgs::topics`]; the arena markers transient local).
pub struct TrialRecorder<W: Write + Seek = BufWriter<File>> {
    bag: BagWriter<W>,
    channels: Channels,
}

/// The bag's channel of every topic of the trial.
struct Channels {
    markers: ChannelHandle<MarkerArray>,
    clock: ChannelHandle<Clock>,
    tf: ChannelHandle<TFMessage>,
    objects: ChannelHandle<PoseArray>,
    status: ChannelHandle<EpisodeStatus>,
    /// Robot `i`'s at index `i`.
    robots: Vec<RobotChannels>,
}

/// One robot's channels.
struct RobotChannels {
    sensors: ChannelHandle<FootBotSensors>,
    scan: ChannelHandle<LaserScan>,
    commands: ChannelHandle<WheelVelocities>,
}

impl TrialRecorder<BufWriter<File>> {
    /// Creates (or truncates) the bag at `path` for the topics `names`, with
    /// `metadata` (if any) as its first record, in [`TRIAL_BAG_OPTIONS`].
    pub fn create(
        path: &Path,
        names: TopicNames,
        metadata: Option<&TrialMetadata>,
    ) -> Result<Self, BagError> {
        Self::create_with(path, names, metadata, TRIAL_BAG_OPTIONS)
    }

    /// [`TrialRecorder::create`] with other chunk options.
    pub fn create_with(
        path: &Path,
        names: TopicNames,
        metadata: Option<&TrialMetadata>,
        options: BagOptions,
    ) -> Result<Self, BagError> {
        let file = BufWriter::new(File::create(path)?);
        Self::with_options(file, names, metadata, options)
    }
}

impl<W: Write + Seek> TrialRecorder<W> {
    /// A recorder writing to `writer`: the metadata, then every topic declared,
    /// in a fixed order; flushed, so even an empty trial's bag names its trial.
    pub fn new(
        writer: W,
        names: TopicNames,
        metadata: Option<&TrialMetadata>,
    ) -> Result<Self, BagError> {
        Self::with_options(writer, names, metadata, TRIAL_BAG_OPTIONS)
    }

    /// [`TrialRecorder::new`] with other chunk options.
    pub fn with_options(
        writer: W,
        names: TopicNames,
        metadata: Option<&TrialMetadata>,
        options: BagOptions,
    ) -> Result<Self, BagError> {
        let mut bag = BagWriter::new(writer, options)?;
        if let Some(metadata) = metadata {
            bag.add_metadata(super::metadata::TRIAL_METADATA, metadata.to_entries())?;
        }
        let markers = bag.declare(&names.markers, &topics::MARKERS)?;
        let clock = bag.declare(&names.clock, &topics::CLOCK)?;
        let tf = bag.declare(&names.tf, &topics::TF)?;
        let objects = bag.declare(&names.objects, &topics::OBJECTS)?;
        let status = bag.declare(&names.status, &topics::EPISODE_STATUS)?;
        let mut robots = Vec::with_capacity(names.robots.len());
        for (i, robot) in names.robots.iter().enumerate() {
            robots.push(RobotChannels {
                sensors: bag.declare(&robot.sensors, &topics::SENSORS.of(i))?,
                scan: bag.declare(&robot.scan, &topics::SCAN.of(i))?,
                commands: bag.declare(&robot.commands, &topics::CMD_WHEELS.of(i))?,
            });
        }
        bag.flush()?;
        let channels = Channels {
            markers,
            clock,
            tf,
            objects,
            status,
            robots,
        };
        Ok(TrialRecorder { bag, channels })
    }

    /// Records `message` at `time_ns`.
    pub fn record(&mut self, time_ns: u64, message: &TrialMessage) -> Result<(), BagError> {
        let channels = &self.channels;
        let bag = &mut self.bag;
        match message {
            TrialMessage::Markers(m) => bag.write_on(channels.markers, time_ns, m),
            TrialMessage::Sensors(i, m) => bag.write_on(channels.robot(*i)?.sensors, time_ns, m),
            TrialMessage::Clock(m) => bag.write_on(channels.clock, time_ns, m),
            TrialMessage::Tf(m) => bag.write_on(channels.tf, time_ns, m),
            TrialMessage::Objects(m) => bag.write_on(channels.objects, time_ns, m),
            TrialMessage::Scan(i, m) => bag.write_on(channels.robot(*i)?.scan, time_ns, m),
            TrialMessage::Command(i, m) => bag.write_on(channels.robot(*i)?.commands, time_ns, m),
            TrialMessage::Status(m) => {
                bag.write_on(channels.status, time_ns, m)?;
                if m.tick.is_multiple_of(FLUSH_EVERY_TICKS)
                    || m.state != EpisodeStatus::STATE_RUNNING
                {
                    bag.flush()?;
                }
                Ok(())
            }
        }
    }

    /// Writes a metadata record `name` (e.g. the simulator's counts of rejected
    /// commands, known only at the end).
    pub fn add_metadata(
        &mut self,
        name: &str,
        entries: std::collections::BTreeMap<String, String>,
    ) -> Result<(), BagError> {
        self.bag.add_metadata(name, entries)
    }

    /// Writes the summary and closes the bag; returns the writer.
    pub fn finish(self) -> Result<W, BagError> {
        self.bag.finish()
    }
}

impl<W: Write + Seek> TrialSink for TrialRecorder<W> {
    type Error = BagError;

    fn send(&mut self, time_ns: u64, message: TrialMessage) -> Result<(), BagError> {
        self.record(time_ns, &message)
    }
}

impl Channels {
    /// Robot `robot`'s channels, or the error that the bag has no such robot.
    fn robot(&self, robot: usize) -> Result<&RobotChannels, BagError> {
        self.robots.get(robot).ok_or_else(|| {
            BagError::Io(std::io::Error::other(format!(
                "robot {robot} is not one of the {} robots the bag was made for",
                self.robots.len()
            )))
        })
    }
}
