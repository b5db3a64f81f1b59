//! What the simulator accepts from a robot's command topics. Anyone on the DDS
//! domain can publish on `footbot_<i>/cmd_wheels`, so every command is checked
//! before the episode sees it: it must belong to the simulator's trial (another
//! trial on the same domain publishes on the same topics), its stamp must be the
//! tick it is acted on (lockstep) or not after it (free-run), its frame, if any,
//! must be the robot's own, and its speeds are clamped to the foot-bot's range
//! ([`clamp_command`]: [0, 1] m/s, NaN → 0). A rejected or clamped command is
//! counted in [`CommandCounts`], which the node logs at the end of the trial and
//! records in its bag; nothing is logged per command, so a flood costs no more
//! than reading it. In lockstep, a second writer answering for one robot in the
//! trial ends it ([`CommandGate`]): two controllers would take turns driving it.

use std::fmt;

use controller::WheelSpeeds;
use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::WheelVelocities;
use msgs::ros::ros2_client::{Gid, MessageInfo, ReadError};

use super::base_link;
use simulation::locomotion::clamp_command;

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
    /// It answers another trial's readings: a trial sharing the DDS domain.
    ForeignTrial,
}

/// A command the episode may act on.
#[derive(Debug, Clone, PartialEq)]
pub struct Admitted {
    /// The command with its speeds in the foot-bot's range.
    pub command: WheelVelocities,
    /// Whether a speed had to be changed (NaN, ±∞, negative or above the limit).
    pub clamped: bool,
}

/// The checks one command passes or fails: for robot `robot` of trial `trial`,
/// at the tick stamped `now`; `exact` asks for a stamp of exactly that tick
/// (lockstep), else any stamp not after it is taken (free-run, where the latest
/// command holds).
pub fn check(
    command: WheelVelocities,
    robot: usize,
    trial: u64,
    now: Time,
    exact: bool,
) -> Result<Admitted, Rejection> {
    if command.trial != trial {
        return Err(Rejection::ForeignTrial);
    }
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
    /// Rejected: an answer to another trial's readings.
    pub foreign_trial: u64,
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
            Err(Rejection::ForeignTrial) => {
                self.foreign_trial += 1;
                None
            }
        }
    }

    /// Whether a command was clamped or rejected for a reason no well-behaved
    /// controller gives (stale commands are: lockstep's resent readings are
    /// answered twice; so are another trial's, which say nothing of this one and
    /// are kept out of its bag, so that it is the same as alone).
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
            ("foreign_trial", self.foreign_trial),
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
            "commands clamped {}, rejected: stale {}, early {}, foreign frame {}, foreign trial {}, undecodable {}",
            self.clamped,
            self.stale,
            self.early,
            self.foreign_frame,
            self.foreign_trial,
            self.undecodable
        )
    }
}

/// Lockstep: a second controller answered robot `robot`'s readings of this trial.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error(
    "two controllers answer footbot_{robot} in trial {trial}: another trial with trial id {trial} \
     shares this DDS domain (give each trial its own --trial-id, to sim_node and its controllers, \
     or its own ROS_DOMAIN_ID)"
)]
pub struct SecondWriter {
    /// The robot answered twice.
    pub robot: usize,
    /// The trial id both answer.
    pub trial: u64,
}

/// Why a sample read from a command topic stops the trial.
#[derive(Debug, thiserror::Error)]
pub enum GateError {
    /// DDS failed to read.
    #[error(transparent)]
    Read(ReadError),
    /// Two controllers drive one robot.
    #[error(transparent)]
    SecondWriter(#[from] SecondWriter),
}

/// What the simulator admits of its robots' commands: those of its own trial, checked
/// and counted ([`check`], [`CommandCounts`]), and in lockstep from one writer per
/// robot: the writer of its first answer in the trial. Commands stamped for no tick
/// yet simulated or framed for another robot answer no reading; they are only counted,
/// whoever writes them.
#[derive(Debug, Clone)]
pub struct CommandGate {
    trial: u64,
    /// The commands clamped or rejected so far.
    pub counts: CommandCounts,
    /// Lockstep: each robot's writer, once known.
    writers: Option<Vec<Option<Gid>>>,
}

impl CommandGate {
    /// The gate of trial `trial` with `robots` robots; `one_writer_per_robot` in
    /// lockstep (in free-run a teleop `cmd_vel` or a restarted controller may take over).
    pub fn new(trial: u64, robots: usize, one_writer_per_robot: bool) -> CommandGate {
        CommandGate {
            trial,
            counts: CommandCounts::default(),
            writers: one_writer_per_robot.then(|| vec![None; robots]),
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
    ) -> Result<Option<WheelVelocities>, GateError> {
        match received {
            Ok((command, info)) => {
                let checked = check(command, robot, self.trial, now, exact);
                // An answer to one of this trial's readings (this tick's or an earlier
                // one's): its writer must be the robot's controller.
                if matches!(checked, Ok(_) | Err(Rejection::Stale)) {
                    self.note_writer(robot, info.publisher_gid())?;
                }
                Ok(self.counts.admit(checked))
            }
            Err(ReadError::Deserialization { .. }) => {
                self.counts.undecodable += 1;
                Ok(None)
            }
            Err(error) => Err(GateError::Read(error)),
        }
    }

    fn note_writer(&mut self, robot: usize, writer: Gid) -> Result<(), SecondWriter> {
        let Some(slot) = self.writers.as_mut().and_then(|w| w.get_mut(robot)) else {
            return Ok(());
        };
        match slot {
            None => {
                *slot = Some(writer);
                Ok(())
            }
            Some(first) if *first == writer => Ok(()),
            Some(_) => Err(SecondWriter {
                robot,
                trial: self.trial,
            }),
        }
    }
}

/// Name of the bag's metadata record of [`CommandCounts`], written when
/// [`CommandCounts::any_bad`].
pub const COMMAND_CHECKS_METADATA: &str = "command_checks";

#[cfg(test)]
mod tests {
    use super::*;
    use msgs::std_msgs::Header;

    const TRIAL: u64 = 3;

    fn at(tick_tenths: u32) -> Time {
        msgs::ros::stamp_of_tick(tick_tenths, 10)
    }

    fn command(tick: u32, frame: &str, left: f64, right: f64) -> WheelVelocities {
        WheelVelocities {
            header: Header {
                stamp: at(tick),
                frame_id: frame.into(),
            },
            trial: TRIAL,
            left,
            right,
        }
    }

    #[test]
    fn a_controllers_command_passes_unchanged() {
        let good = command(7, "footbot_2/base_link", 0.25, 1.0);
        assert_eq!(
            check(good.clone(), 2, TRIAL, at(7), true),
            Ok(Admitted {
                command: good,
                clamped: false
            })
        );
        // No frame (e.g. `ros2 topic pub`) is taken as the topic's robot.
        assert!(check(command(7, "", 0.0, 0.5), 0, TRIAL, at(7), true).is_ok());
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
                TRIAL,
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
            check(command(9, own, 0.5, 0.5), 1, TRIAL, now, true),
            Err(Rejection::Stale)
        );
        assert_eq!(
            check(command(11, own, 0.5, 0.5), 1, TRIAL, now, true),
            Err(Rejection::Early)
        );
        for frame in ["footbot_0/base_link", "footbot_99/base_link", "arena"] {
            assert_eq!(
                check(command(10, frame, 0.5, 0.5), 1, TRIAL, now, true),
                Err(Rejection::ForeignFrame),
                "{frame}"
            );
        }
        // Free-run takes any earlier stamp, never a later one.
        assert!(check(command(0, own, 0.5, 0.5), 1, TRIAL, now, false).is_ok());
        assert_eq!(
            check(command(11, own, 0.5, 0.5), 1, TRIAL, now, false),
            Err(Rejection::Early)
        );
        // A stamp with out-of-range nanoseconds is compared by its value:
        // 0 s + 1.5·10⁹ ns is after tick 10 (1 s), though its `sec` is before.
        let mut odd = command(0, own, 0.5, 0.5);
        odd.header.stamp = Time {
            sec: 0,
            nanosec: 1_500_000_000,
        };
        assert_eq!(check(odd, 1, TRIAL, now, true), Err(Rejection::Early));
    }

    #[test]
    fn counts_sort_each_command_by_its_fate() {
        let mut counts = CommandCounts::default();
        let now = at(4);
        let own = "footbot_0/base_link";
        let fates = [
            check(command(4, own, 0.5, 0.5), 0, TRIAL, now, true),
            check(command(4, own, f64::NAN, 0.5), 0, TRIAL, now, true),
            check(command(3, own, 0.5, 0.5), 0, TRIAL, now, true),
            check(command(5, own, 0.5, 0.5), 0, TRIAL, now, true),
            check(
                command(4, "footbot_1/base_link", 0.5, 0.5),
                0,
                TRIAL,
                now,
                true,
            ),
            check(command(4, own, 0.5, 0.5), 0, TRIAL + 1, now, true),
        ];
        let acted: Vec<bool> = fates
            .into_iter()
            .map(|fate| counts.admit(fate).is_some())
            .collect();
        assert_eq!(acted, [true, true, false, false, false, false]);
        assert_eq!(
            counts,
            CommandCounts {
                clamped: 1,
                stale: 1,
                early: 1,
                foreign_frame: 1,
                foreign_trial: 1,
                undecodable: 0
            }
        );
        assert!(counts.any_bad());
        for quiet in [
            CommandCounts {
                stale: 5,
                ..CommandCounts::default()
            },
            CommandCounts {
                foreign_trial: 5,
                ..CommandCounts::default()
            },
        ] {
            assert!(!quiet.any_bad(), "{quiet}");
        }
        assert_eq!(counts.entries()["foreign_frame"], "1");
        assert_eq!(
            counts.to_string(),
            "commands clamped 1, rejected: stale 1, early 1, foreign frame 1, foreign trial 1, undecodable 0"
        );
    }

    #[test]
    fn another_trials_answer_is_rejected_whatever_its_stamp_and_frame() {
        let mut foreign = command(7, "footbot_2/base_link", 0.25, 1.0);
        foreign.trial = TRIAL + 1;
        assert_eq!(
            check(foreign.clone(), 2, TRIAL, at(7), true),
            Err(Rejection::ForeignTrial)
        );
        assert_eq!(
            check(foreign, 2, TRIAL, at(7), false),
            Err(Rejection::ForeignTrial)
        );
    }

    fn from(
        writer: u8,
        command: WheelVelocities,
    ) -> Result<(WheelVelocities, MessageInfo), ReadError> {
        Ok((
            command,
            MessageInfo::new(None, None, 0, Gid::from([writer; 16]), None),
        ))
    }

    #[test]
    fn in_lockstep_a_second_writer_of_the_trial_ends_it_and_other_trials_writers_do_not() {
        let own = "footbot_1/base_link";
        let mut gate = CommandGate::new(TRIAL, 2, true);
        let acted = gate.receive(from(1, command(0, own, 0.5, 0.5)), 1, at(0), true);
        assert!(matches!(acted, Ok(Some(_))));
        // Another trial's controller of the same robot: counted, not fatal.
        let mut foreign = command(0, own, 0.9, 0.9);
        foreign.trial = TRIAL + 1;
        assert!(matches!(
            gate.receive(from(2, foreign), 1, at(0), true),
            Ok(None)
        ));
        assert_eq!(gate.counts.foreign_trial, 1);
        // The first writer again (a stale answer to a resent reading): fine.
        assert!(matches!(
            gate.receive(from(1, command(0, own, 0.5, 0.5)), 1, at(1), true),
            Ok(None)
        ));
        // A second writer answering this trial, even late: fatal, naming robot and trial.
        let second = gate.receive(from(3, command(0, own, 0.5, 0.5)), 1, at(1), true);
        match second {
            Err(GateError::SecondWriter(e)) => {
                assert_eq!(
                    e,
                    SecondWriter {
                        robot: 1,
                        trial: TRIAL
                    }
                );
                assert!(e.to_string().contains("--trial-id"), "{e}");
            }
            other => panic!("expected a second writer, got {other:?}"),
        }
        // Free-run lets another writer take over (teleop, a restarted controller).
        let mut free = CommandGate::new(TRIAL, 2, false);
        for writer in [1, 3] {
            assert!(matches!(
                free.receive(from(writer, command(0, own, 0.5, 0.5)), 1, at(0), false),
                Ok(Some(_))
            ));
        }
    }
}
