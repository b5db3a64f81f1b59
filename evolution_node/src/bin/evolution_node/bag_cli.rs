//! `evolution_node bag …`: the bag command line (info, play, record, resim, render).

use std::path::PathBuf;

use anyhow::{Context, Result};
use bag_tools::{RenderOptions, ResimOptions, ResimOutcome};
use clap::{Args, Subcommand};
use evolution_node::bags::{PlayOptions, RecordOptions};

/// Look into, replay, re-simulate and draw MCAP recordings.
#[derive(Debug, Subcommand)]
pub enum BagCommand {
    /// Topics, types, message counts, duration, size, the recorded trial
    /// (scenario, seed, team, identity, software version) and whether the file is
    /// complete; for a file whose writer died, how many messages were recovered;
    /// for a damaged file (a CRC or checksum that does not match), which chunk at
    /// which offset, and exit status 1.
    Info {
        /// The bag (.mcap).
        bag: PathBuf,
    },
    /// Publishes the bag onto DDS with its recorded timing and QoS (transient local
    /// where recorded), `/clock` included: a subscriber on simulated time sees the
    /// trial as it happened.
    Play(PlayArgs),
    /// Subscribes to DDS topics and writes what arrives to a bag, logged at each
    /// message's own stamp.
    Record(RecordArgs),
    /// Re-runs the recorded trial from the bag's metadata and compares every
    /// re-simulated message with the recorded one; prints "identical" or the first
    /// difference (topic, tick, field, both values). Exits 1 on a difference.
    Resim(ResimArgs),
    /// Draws the trial: an animated GIF of the arena (areas, objects, robots
    /// coloured by role: generalist blue, dropper pink, collector orange) and a
    /// strip of frames as a PNG.
    Render(RenderArgs),
}

#[derive(Debug, Args)]
pub struct PlayArgs {
    /// The bag (.mcap).
    bag: PathBuf,
    /// Playback speed: 2 plays twice as fast as recorded.
    #[arg(long, default_value_t = 1.0)]
    rate: f64,
    /// Starts again at the end, until interrupted.
    #[arg(long = "loop")]
    repeat: bool,
    /// Plays only these topics (repeatable, or comma-separated).
    #[arg(long, value_delimiter = ',')]
    topics: Vec<String>,
    /// Waits at most this many seconds for subscribers before the first message:
    /// until every played topic has one, or until 1 s passes with no other topic
    /// matched after the first (a node that reads only some topics); then says
    /// which topics nobody reads. Subscribers are counted on the ROS graph, so a
    /// raw DDS reader is not seen and the whole wait passes.
    #[arg(long, value_name = "SECONDS", default_value_t = 0.0)]
    wait_for_subscribers: f64,
    /// DDS domain (default: ROS_DOMAIN_ID, else 0).
    #[arg(long)]
    domain: Option<u16>,
}

#[derive(Debug, Args)]
pub struct RecordArgs {
    /// The bag to write (.mcap).
    #[arg(short, long)]
    output: PathBuf,
    /// Topics to record (repeatable, or comma-separated); default: every topic of
    /// a trial with --robots robots.
    #[arg(long, value_delimiter = ',')]
    topics: Vec<String>,
    /// Robots whose topics the default means.
    #[arg(long, default_value_t = 2)]
    robots: usize,
    /// Stops after this many seconds (default: at Ctrl-C or SIGTERM).
    #[arg(long, value_name = "SECONDS")]
    duration: Option<f64>,
    /// Stops once /episode/status says the episode finished or aborted, or once
    /// every publisher of it has left without saying so (needs /episode/status
    /// among the topics).
    #[arg(long)]
    until_finished: bool,
    /// DDS domain (default: ROS_DOMAIN_ID, else 0).
    #[arg(long)]
    domain: Option<u16>,
}

#[derive(Debug, Args)]
pub struct ResimArgs {
    /// The bag (.mcap) of one trial.
    bag: PathBuf,
    /// Genome files, for a bag that does not carry its team's (a DDS recording):
    /// one for the whole team, or one per robot, in robot order.
    #[arg(long = "genome", value_name = "FILE")]
    genomes: Vec<PathBuf>,
    /// Re-simulates with this many physics sub-steps per tick instead of the
    /// recorded number ("what if"; the first difference shows where it tells).
    #[arg(long)]
    substeps: Option<u32>,
}

#[derive(Debug, Args)]
pub struct RenderArgs {
    /// The bag (.mcap) of one trial.
    bag: PathBuf,
    /// Output path without extension: writes <STEM>.gif and <STEM>-strip.png
    /// (default: beside the bag).
    #[arg(short, long, value_name = "STEM")]
    output: Option<PathBuf>,
    /// One animation frame every N ticks.
    #[arg(long, value_name = "N", default_value_t = 5)]
    every: usize,
    /// Simulated seconds per second of animation.
    #[arg(long, default_value_t = 4.0)]
    speed: f64,
    /// Frames in the strip, evenly spaced from start to end.
    #[arg(long, value_name = "N", default_value_t = 6)]
    strip_frames: usize,
    /// Pixels per metre of arena, from 10 to 500.
    #[arg(long, default_value_t = 60.0)]
    scale: f64,
}

/// `bag resim` found a difference (already printed): exit status 1.
#[derive(Debug, thiserror::Error)]
#[error("the re-simulation differs from the recording")]
pub struct Differs;

/// `bag info` found the bag corrupt (already printed): exit status 1.
#[derive(Debug, thiserror::Error)]
#[error("the bag is corrupt (see its state above)")]
pub struct Corrupt;

/// Carries out a `bag` command; [`Differs`] when `resim` found a difference,
/// [`Corrupt`] when `info` found the bag damaged.
pub fn execute(command: BagCommand) -> Result<()> {
    match command {
        BagCommand::Info { bag } => {
            let info = bag_tools::info(&bag)?;
            out!("{info}");
            if info.scan.corrupt {
                return Err(Corrupt.into());
            }
            Ok(())
        }
        BagCommand::Play(args) => play(args),
        BagCommand::Record(args) => record(args),
        BagCommand::Resim(args) => {
            let options = ResimOptions {
                genomes: args.genomes,
                substeps: args.substeps,
            };
            let outcome = bag_tools::resim(&args.bag, &options)?;
            outln!("{outcome}");
            match outcome {
                ResimOutcome::Identical { .. } => Ok(()),
                ResimOutcome::Different(_) => Err(Differs.into()),
            }
        }
        BagCommand::Render(args) => {
            let mut options = RenderOptions::beside(&args.bag);
            if let Some(stem) = args.output {
                options.stem = stem;
            }
            options.every = args.every;
            options.speed = args.speed;
            options.strip_frames = args.strip_frames;
            options.scale = args.scale;
            let out = bag_tools::render(&args.bag, &options)?;
            outln!(
                "{} ({} frames)\n{}",
                out.gif.display(),
                out.frames,
                out.strip.display()
            );
            Ok(())
        }
    }
}

/// `bag play`: the bag onto DDS.
fn play(args: PlayArgs) -> Result<()> {
    let options = PlayOptions {
        bag: args.bag.clone(),
        rate: args.rate,
        repeat: args.repeat,
        topics: args.topics,
        wait_for_subscribers: msgs::seconds::non_negative(
            "--wait-for-subscribers",
            args.wait_for_subscribers,
        )?,
        domain: args.domain,
    };
    let published = evolution_node::bags::play(&options)
        .with_context(|| format!("playing {}", args.bag.display()))?;
    outln!("published {published} messages");
    Ok(())
}

/// `bag record`: DDS topics into a bag.
fn record(args: RecordArgs) -> Result<()> {
    let options = RecordOptions {
        output: args.output.clone(),
        topics: args.topics,
        robots: args.robots,
        duration: args
            .duration
            .map(|d| msgs::seconds::positive("--duration", d))
            .transpose()?,
        until_finished: args.until_finished,
        domain: args.domain,
    };
    let written = evolution_node::bags::record(&options)?;
    outln!("{}: {written} messages", args.output.display());
    Ok(())
}
