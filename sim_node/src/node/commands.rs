//! What the simulator accepts from a robot's command topics. Anyone on the DDS
//! domain can publish on `footbot_<i>/cmd_wheels`, so every command is checked
//! before the episode sees it: its stamp must be the tick it is acted on (lockstep)
//! or not after it (free-run), its frame, if any, must be the robot's own, and its
//! speeds are clamped to the foot-bot's range ([`clamp_command`]: [0, 1] m/s, NaN
//! → 0). A rejected or clamped command is counted in [`CommandCounts`], which the
//! node logs at the end of the trial and records in its bag; nothing is logged per
//! command, so a flood costs no more than reading it.

use std::fmt;

use controller_node::WheelSpeeds;
use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::WheelVelocities;
use msgs::ros::ros2_client::{MessageInfo, ReadError};

use super::base_link;
use crate::locomotion::clamp_command;

/// Commands read from one topic in a row before the node looks at its clock
/// again: a flood of stale commands cannot keep a tick from timing out.
pub const TAKES_PER_WAKE: usize = 1024;

/// Why a command was not acted on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rejection {
    /// Stamped for a tick already simulated (a late answer, or the answer to a
    /// resent reading: normal in lockstep).
    Stale,
    /// Stamped for a tick not yet simulated: no reading it could answer exists.
    Early,
    /// Its frame names another robot, or none the simulator has.
    ForeignFrame,
}

/// A command the episode may act on.
#[derive(Debug, Clone, PartialEq)]
pub struct Admitted {
    /// The command with its speeds in the foot-bot's range.
    pub command: WheelVelocities,
    /// Whether a speed had to be changed (NaN, ±∞, negative or above the limit).
    pub clamped: bool,
}

/// The checks one command passes or fails: for robot `robot`, at the tick
/// stamped `now`; `exact` asks for a stamp of exactly that tick (lockstep), else
/// any stamp not after it is taken (free-run, where the latest command holds).
pub fn check(
    command: WheelVelocities,
    robot: usize,
    now: Time,
    exact: bool,
) -> Result<Admitted, Rejection> {
    let stamp = command.header.stamp.as_nanos();
    let tick = now.as_nanos();
    if stamp > tick {
        return Err(Rejection::Early);
    }
    if exact && stamp < tick {
        return Err(Rejection::Stale);
    }
    let frame = &command.header.frame_id;
    if !frame.is_empty() && *frame != base_link(robot) {
        return Err(Rejection::ForeignFrame);
    }
    let speeds = WheelSpeeds {
        left: command.left,
        right: command.right,
    };
    let within = clamp_command(speeds);
    // NaN != NaN, so a NaN speed counts as clamped.
    let clamped = within.left != speeds.left || within.right != speeds.right;
    Ok(Admitted {
        command: WheelVelocities {
            left: within.left,
            right: within.right,
            ..command
        },
        clamped,
    })
}

/// The commands of one trial that were clamped or rejected, by reason.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct CommandCounts {
    /// Acted on after a speed was clamped.
    pub clamped: u64,
    /// Rejected: stamped for a past tick.
    pub stale: u64,
    /// Rejected: stamped for a future tick.
    pub early: u64,
    /// Rejected: the frame of another or an unknown robot.
    pub foreign_frame: u64,
    /// Rejected: the sample's CDR could not be decoded.
    pub undecodable: u64,
}

impl CommandCounts {
    /// Counts one command's fate; the command to act on, if any.
    pub fn admit(&mut self, checked: Result<Admitted, Rejection>) -> Option<WheelVelocities> {
        match checked {
            Ok(admitted) => {
                self.clamped += u64::from(admitted.clamped);
                Some(admitted.command)
            }
            Err(Rejection::Stale) => {
                self.stale += 1;
                None
            }
            Err(Rejection::Early) => {
                self.early += 1;
                None
            }
            Err(Rejection::ForeignFrame) => {
                self.foreign_frame += 1;
                None
            }
        }
    }

    /// One sample read from robot `robot`'s command topic at the tick stamped
    /// `now` (see [`check`]): the command to act on, if any. A sample whose CDR
    /// does not decode is counted and skipped (the reader has moved past it);
    /// any other read error is DDS failing, and returned.
    pub fn receive(
        &mut self,
        received: Result<(WheelVelocities, MessageInfo), ReadError>,
        robot: usize,
        now: Time,
        exact: bool,
    ) -> Result<Option<WheelVelocities>, ReadError> {
        match received {
            Ok((command, _)) => Ok(self.admit(check(command, robot, now, exact))),
            Err(ReadError::Deserialization { .. }) => {
                self.undecodable += 1;
                Ok(None)
            }
            Err(error) => Err(error),
        }
    }

    /// Whether a command was clamped or rejected for a reason no well-behaved
    /// controller gives (stale commands are: lockstep's resent readings are
    /// answered twice).
    pub fn any_bad(&self) -> bool {
        self.clamped + self.early + self.foreign_frame + self.undecodable > 0
    }

    /// The counts as the bag's `command_checks` metadata record.
    pub fn entries(&self) -> std::collections::BTreeMap<String, String> {
        [
            ("clamped", self.clamped),
            ("stale", self.stale),
            ("early", self.early),
            ("foreign_frame", self.foreign_frame),
            ("undecodable", self.undecodable),
        ]
        .into_iter()
        .map(|(key, count)| (key.to_owned(), count.to_string()))
        .collect()
    }
}

impl fmt::Display for CommandCounts {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "commands clamped {}, rejected: stale {}, early {}, foreign frame {}, undecodable {}",
            self.clamped, self.stale, self.early, self.foreign_frame, self.undecodable
        )
    }
}

/// Name of the bag's metadata record of [`CommandCounts`], written when
/// [`CommandCounts::any_bad`].
pub const COMMAND_CHECKS_METADATA: &str = "command_checks";

#[cfg(test)]
mod tests {
    use super::*;
    use msgs::std_msgs::Header;

    fn at(tick_tenths: u32) -> Time {
        msgs::ros::stamp_of_tick(tick_tenths, 10)
    }

    fn command(tick: u32, frame: &str, left: f64, right: f64) -> WheelVelocities {
        WheelVelocities {
            header: Header {
                stamp: at(tick),
                frame_id: frame.into(),
            },
            left,
            right,
        }
    }

    #[test]
    fn a_controllers_command_passes_unchanged() {
        let good = command(7, "footbot_2/base_link", 0.25, 1.0);
        assert_eq!(
            check(good.clone(), 2, at(7), true),
            Ok(Admitted {
                command: good,
                clamped: false
            })
        );
        // No frame (e.g. `ros2 topic pub`) is taken as the topic's robot.
        assert!(check(command(7, "", 0.0, 0.5), 0, at(7), true).is_ok());
    }

    #[test]
    fn speeds_out_of_range_are_clamped_and_nan_stops_the_wheel() {
        let cases = [
            (f64::NAN, 0.5, 0.0, 0.5),
            (f64::INFINITY, f64::NEG_INFINITY, 1.0, 0.0),
            (-0.3, 1e300, 0.0, 1.0),
            (0.2, f64::NAN, 0.2, 0.0),
        ];
        for (left, right, want_left, want_right) in cases {
            let admitted = check(
                command(3, "footbot_0/base_link", left, right),
                0,
                at(3),
                true,
            )
            .expect("admitted");
            assert!(admitted.clamped, "{left} {right}");
            assert_eq!(
                (admitted.command.left, admitted.command.right),
                (want_left, want_right)
            );
        }
    }

    #[test]
    fn stamps_of_other_ticks_and_other_robots_frames_are_rejected() {
        let now = at(10);
        let own = "footbot_1/base_link";
        assert_eq!(
            check(command(9, own, 0.5, 0.5), 1, now, true),
            Err(Rejection::Stale)
        );
        assert_eq!(
            check(command(11, own, 0.5, 0.5), 1, now, true),
            Err(Rejection::Early)
        );
        for frame in ["footbot_0/base_link", "footbot_99/base_link", "arena"] {
            assert_eq!(
                check(command(10, frame, 0.5, 0.5), 1, now, true),
                Err(Rejection::ForeignFrame),
                "{frame}"
            );
        }
        // Free-run takes any earlier stamp, never a later one.
        assert!(check(command(0, own, 0.5, 0.5), 1, now, false).is_ok());
        assert_eq!(
            check(command(11, own, 0.5, 0.5), 1, now, false),
            Err(Rejection::Early)
        );
        // A stamp with out-of-range nanoseconds is compared by its value:
        // 0 s + 1.5·10⁹ ns is after tick 10 (1 s), though its `sec` is before.
        let mut odd = command(0, own, 0.5, 0.5);
        odd.header.stamp = Time {
            sec: 0,
            nanosec: 1_500_000_000,
        };
        assert_eq!(check(odd, 1, now, true), Err(Rejection::Early));
    }

    #[test]
    fn counts_sort_each_command_by_its_fate() {
        let mut counts = CommandCounts::default();
        let now = at(4);
        let own = "footbot_0/base_link";
        let fates = [
            check(command(4, own, 0.5, 0.5), 0, now, true),
            check(command(4, own, f64::NAN, 0.5), 0, now, true),
            check(command(3, own, 0.5, 0.5), 0, now, true),
            check(command(5, own, 0.5, 0.5), 0, now, true),
            check(command(4, "footbot_1/base_link", 0.5, 0.5), 0, now, true),
        ];
        let acted: Vec<bool> = fates
            .into_iter()
            .map(|fate| counts.admit(fate).is_some())
            .collect();
        assert_eq!(acted, [true, true, false, false, false]);
        assert_eq!(
            counts,
            CommandCounts {
                clamped: 1,
                stale: 1,
                early: 1,
                foreign_frame: 1,
                undecodable: 0
            }
        );
        assert!(counts.any_bad());
        assert!(
            !CommandCounts {
                stale: 5,
                ..CommandCounts::default()
            }
            .any_bad()
        );
        assert_eq!(counts.entries()["foreign_frame"], "1");
        assert_eq!(
            counts.to_string(),
            "commands clamped 1, rejected: stale 1, early 1, foreign frame 1, undecodable 0"
        );
    }
}
