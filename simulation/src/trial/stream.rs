//! The messages of a trial in the order the simulator sends them, as pure
//! functions of the episode: the lockstep node, the free-running node and an
//! in-process recording all call these, so their bags agree message for message.
//!
//! A lockstep trial of T ticks is: [`start`]; for each tick 0..T−1 [`state`] with
//! sensors, then [`commands`] (and the step); then [`state`] without sensors and
//! [`end`] at T.

use msgs::builtin_interfaces::Time;
use msgs::builtin_interfaces::stamp_of_tick;
use msgs::foraging_msgs::{EpisodeStatus, WheelVelocities};

use super::message::{TrialMessage, TrialSink};
use super::messages;
use crate::episode::Episode;

/// Stamp of the episode's current tick: tick × the scenario's tick length, exact
/// in nanoseconds ([`stamp_of_tick`] at the scenario's tick rate).
pub fn stamp(episode: &Episode) -> Time {
    let ticks_per_second = episode.scenario().setting.ticks_per_second;
    stamp_of_tick(episode.tick(), ticks_per_second.max(1))
}

/// Nanoseconds of a (non-negative) stamp.
pub fn stamp_nanos(stamp: Time) -> u64 {
    u64::try_from(stamp.as_nanos()).unwrap_or(0)
}

/// The start of a trial: the latched arena markers at time 0.
pub fn start<S: TrialSink>(sink: &mut S) -> Result<(), S::Error> {
    sink.send(0, TrialMessage::Markers(messages::arena_markers()))
}

/// The current tick's state: the robots' sensors first (if `with_sensors`, so
/// that controllers start computing while the rest goes out), then `/clock`,
/// `/tf`, `/objects`, every scan and the running status.
pub fn state<S: TrialSink>(
    episode: &Episode,
    with_sensors: bool,
    sink: &mut S,
) -> Result<(), S::Error> {
    let stamp = stamp(episode);
    let time = stamp_nanos(stamp);
    let robots = episode.scenario().robots;
    if with_sensors {
        for i in 0..robots {
            let msg = messages::sensors(i, episode.trial(), stamp, episode.sensors(i));
            sink.send(time, TrialMessage::Sensors(i, msg))?;
        }
    }
    sink.send(time, TrialMessage::Clock(messages::clock(stamp)))?;
    sink.send(
        time,
        TrialMessage::Tf(messages::transforms(stamp, episode.robot_poses())),
    )?;
    sink.send(
        time,
        TrialMessage::Objects(messages::objects(stamp, episode)),
    )?;
    let scan_seconds = episode.scenario().tick_seconds();
    for i in 0..robots {
        let rays = episode.lidar_scan(i);
        let scan = messages::scan(i, stamp, scan_seconds, &rays);
        sink.send(time, TrialMessage::Scan(i, scan))?;
    }
    let status = messages::status(stamp, episode, EpisodeStatus::STATE_RUNNING, String::new());
    sink.send(time, TrialMessage::Status(status))
}

/// The commands the simulator acts on at the current tick, robot by robot.
pub fn commands<S: TrialSink>(
    episode: &Episode,
    commands: &[WheelVelocities],
    sink: &mut S,
) -> Result<(), S::Error> {
    let time = stamp_nanos(stamp(episode));
    for (i, command) in commands.iter().enumerate() {
        sink.send(time, TrialMessage::Command(i, command.clone()))?;
    }
    Ok(())
}

/// The end of a trial: the status `state` (FINISHED, or ABORTED with `message`).
pub fn end<S: TrialSink>(
    episode: &Episode,
    state: u8,
    message: String,
    sink: &mut S,
) -> Result<(), S::Error> {
    let stamp = stamp(episode);
    let status = messages::status(stamp, episode, state, message);
    sink.send(stamp_nanos(stamp), TrialMessage::Status(status))
}
