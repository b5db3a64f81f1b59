//! A per-tick record of everything that moved: for checking the physics from outside,
//! for the appendix figure of robot trajectories, and for comparing two runs.

use std::io::{self, Write};

use controller::WheelSpeeds;

use super::stepper::Episode;
use crate::body::{Point, Pose};

/// One robot at one tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotRecord {
    /// Pose at the end of the tick (or at reset, for tick 0).
    pub pose: Pose,
    /// The command the robot's controller issued after sensing this state.
    pub command: WheelSpeeds,
}

/// One object at one tick: its centre, or `None` while it waits to respawn.
pub type ObjectRecord = Option<Point>;

/// Everything at one tick.
#[derive(Debug, Clone, PartialEq)]
pub struct TickRecord {
    /// Tick number (0 = initial state).
    pub tick: u32,
    /// Deliveries so far.
    pub deliveries: u32,
    /// Every robot, in robot order.
    pub robots: Vec<RobotRecord>,
    /// Every object, in object order.
    pub objects: Vec<ObjectRecord>,
}

impl TickRecord {
    /// The episode's state now, with the commands its controllers computed from it.
    pub fn of(episode: &Episode, commands: &[WheelSpeeds]) -> TickRecord {
        TickRecord {
            tick: episode.tick(),
            deliveries: episode.deliveries(),
            robots: episode
                .robot_poses()
                .iter()
                .zip(commands)
                .map(|(pose, command)| RobotRecord {
                    pose: *pose,
                    command: *command,
                })
                .collect(),
            objects: (0..episode.object_count())
                .map(|j| episode.object(j))
                .collect(),
        }
    }
}

/// A whole episode, tick by tick (ticks 0..=T).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Trace {
    /// One record per tick.
    pub ticks: Vec<TickRecord>,
}

impl Trace {
    /// Writes the trace as CSV, one row per entity per tick:
    /// `tick,time,entity,x,y,heading,left,right,deliveries`; robots are `footbot_<i>`,
    /// objects `object_<j>` (empty pose while waiting to respawn, empty heading and
    /// wheel columns always). Numbers are written in full precision (shortest
    /// round-tripping form), so the file identifies a run exactly.
    pub fn write_csv<W: Write>(&self, tick_seconds: f64, mut out: W) -> io::Result<()> {
        writeln!(out, "tick,time,entity,x,y,heading,left,right,deliveries")?;
        for record in &self.ticks {
            let time = f64::from(record.tick) * tick_seconds;
            for (i, robot) in record.robots.iter().enumerate() {
                let RobotRecord { pose, command } = robot;
                writeln!(
                    out,
                    "{},{time:?},footbot_{i},{:?},{:?},{:?},{:?},{:?},{}",
                    record.tick,
                    pose.x,
                    pose.y,
                    pose.heading,
                    command.left,
                    command.right,
                    record.deliveries
                )?;
            }
            for (j, object) in record.objects.iter().enumerate() {
                match object {
                    Some(p) => writeln!(
                        out,
                        "{},{time:?},object_{j},{:?},{:?},,,,{}",
                        record.tick, p.x, p.y, record.deliveries
                    )?,
                    None => writeln!(
                        out,
                        "{},{time:?},object_{j},,,,,,{}",
                        record.tick, record.deliveries
                    )?,
                }
            }
        }
        out.flush()
    }

    /// Writes the trace in the format of ARGoS's reference recordings
    /// (`tick,entity,x,y,heading`; robots `fb<i>`, objects `cyl<j>`, 9 decimals), so a
    /// scene's trajectories can be compared with ARGoS's line by line. Objects waiting
    /// to respawn are left out.
    pub fn write_argos_csv<W: Write>(&self, mut out: W) -> io::Result<()> {
        writeln!(out, "tick,entity,x,y,heading")?;
        for record in &self.ticks {
            for (i, robot) in record.robots.iter().enumerate() {
                let Pose { x, y, heading } = robot.pose;
                writeln!(out, "{},fb{i},{x:.9},{y:.9},{heading:.9}", record.tick)?;
            }
            for (j, object) in record.objects.iter().enumerate() {
                if let Some(p) = object {
                    writeln!(
                        out,
                        "{},cyl{j},{:.9},{:.9},0.000000000",
                        record.tick, p.x, p.y
                    )?;
                }
            }
        }
        out.flush()
    }
}
