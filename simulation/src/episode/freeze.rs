//! The freeze metric: how much of its time a robot that is told to move stands
//! still — stuck against a wall or another body — over stretches long enough to matter.

use super::trace::{TickRecord, Trace};
use crate::arena::{ARENA_LENGTH, ARENA_WIDTH, Floor};
use crate::body::{OBJECT_RADIUS, Pose, ROBOT_RADIUS};
use crate::locomotion::drive_target;
use crate::physics::{FOOTBOT_FRICTION, WALL_FRICTION};
use crate::slope::SlopeSpeedRule;

/// A robot counts as told to move when its drive aims at least this fast, m/s (after the
/// slope's factors, so that a slow climb is not taken for a freeze).
pub const FREEZE_MIN_TARGET_SPEED: f64 = 0.1;
/// A robot counts as standing still in a tick when it moves less than this, metres.
pub const FREEZE_MAX_TICK_MOTION: f64 = 0.01;
/// Only stretches of at least this many consecutive still ticks count (2 s).
pub const FREEZE_MIN_TICKS: usize = 20;

/// A body counts as touching when the gap is below this, metres (overlaps persist).
const TOUCH_GAP: f64 = 0.002;

/// Frozen robot-ticks out of all robot-ticks of one or more episodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FreezeTime {
    /// Robot-ticks inside stretches of at least [`FREEZE_MIN_TICKS`] in which the robot
    /// was told to move but stood still.
    pub frozen: u64,
    /// Of those, the robot-ticks in which the robot was truly boxed in: with the parts
    /// of its drive's target velocity that push into what it touches taken away (and a
    /// wall's friction taken off what slides along it, as ARGoS's contacts do), less
    /// than [`FREEZE_MIN_TARGET_SPEED`] is left.
    pub boxed_in: u64,
    /// All robot-ticks.
    pub total: u64,
}

impl FreezeTime {
    /// The frozen share of the robots' time, in [0, 1].
    pub fn share(&self) -> f64 {
        if self.total == 0 {
            0.0
        } else {
            self.frozen as f64 / self.total as f64
        }
    }

    /// The share of the robots' time frozen without being boxed in, in [0, 1]: what
    /// the physics, not the controller, is to blame for.
    pub fn unexplained_share(&self) -> f64 {
        if self.total == 0 {
            0.0
        } else {
            (self.frozen - self.boxed_in) as f64 / self.total as f64
        }
    }

    /// Adds another episode's counts.
    pub fn add(&mut self, other: FreezeTime) {
        self.frozen += other.frozen;
        self.boxed_in += other.boxed_in;
        self.total += other.total;
    }
}

/// The freeze time of every robot of the episode `trace` on `floor`.
pub fn freeze_time(trace: &Trace, floor: Floor) -> FreezeTime {
    let robots = trace.ticks.first().map_or(0, |t| t.robots.len());
    let ticks = trace.ticks.len().saturating_sub(1);
    let mut time = FreezeTime {
        frozen: 0,
        boxed_in: 0,
        total: (robots * ticks) as u64,
    };
    for robot in 0..robots {
        // The current stretch of still ticks, and how many of them were boxed in.
        let (mut run, mut boxed) = (0, 0);
        let close = |run: &mut usize, boxed: &mut usize, time: &mut FreezeTime| {
            if *run >= FREEZE_MIN_TICKS {
                time.frozen += *run as u64;
                time.boxed_in += *boxed as u64;
            }
            (*run, *boxed) = (0, 0);
        };
        for step in trace.ticks.windows(2) {
            let (now, next) = (&step[0].robots[robot], &step[1].robots[robot]);
            let target = drive_target(now.pose, now.command, floor, SlopeSpeedRule::Sign);
            let told = target.vx.hypot(target.vy) >= FREEZE_MIN_TARGET_SPEED;
            let moved = (next.pose.x - now.pose.x).hypot(next.pose.y - now.pose.y);
            if told && moved < FREEZE_MAX_TICK_MOTION {
                run += 1;
                if free_speed(&step[0], robot, [target.vx, target.vy]) < FREEZE_MIN_TARGET_SPEED {
                    boxed += 1;
                }
            } else {
                close(&mut run, &mut boxed, &mut time);
            }
        }
        close(&mut run, &mut boxed, &mut time);
    }
    time
}

/// How fast robot `robot` could move towards velocity `target` given what it touches
/// at `record`: each push into a touched wall or body is taken away, and sliding along
/// a wall loses the wall's friction times the push (ARGoS: v_t − μ·v_n).
fn free_speed(record: &TickRecord, robot: usize, target: [f64; 2]) -> f64 {
    let Pose { x, y, .. } = record.robots[robot].pose;
    let mut v = target;
    let mut friction_loss = 0.0;
    let mut block = |normal: [f64; 2], mu: f64| {
        // `normal` points from the robot into what it touches.
        let push = v[0] * normal[0] + v[1] * normal[1];
        if push > 0.0 {
            v = [v[0] - push * normal[0], v[1] - push * normal[1]];
            friction_loss += mu * push;
        }
    };
    let wall_mu = FOOTBOT_FRICTION * WALL_FRICTION;
    if x - ROBOT_RADIUS < TOUCH_GAP {
        block([-1.0, 0.0], wall_mu);
    }
    if ARENA_WIDTH - x - ROBOT_RADIUS < TOUCH_GAP {
        block([1.0, 0.0], wall_mu);
    }
    if y - ROBOT_RADIUS < TOUCH_GAP {
        block([0.0, -1.0], wall_mu);
    }
    if ARENA_LENGTH - y - ROBOT_RADIUS < TOUCH_GAP {
        block([0.0, 1.0], wall_mu);
    }
    let others = record
        .robots
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != robot)
        .map(|(_, r)| ([r.pose.x, r.pose.y], ROBOT_RADIUS))
        .chain(
            record
                .objects
                .iter()
                .flatten()
                .map(|p| ([p.x, p.y], OBJECT_RADIUS)),
        );
    for (centre, radius) in others {
        let (dx, dy) = (centre[0] - x, centre[1] - y);
        let d = dx.hypot(dy);
        if d > 0.0 && d - ROBOT_RADIUS - radius < TOUCH_GAP {
            // Bodies can be pushed, so no friction loss is charged against them.
            block([dx / d, dy / d], 0.0);
        }
    }
    (v[0].hypot(v[1]) - friction_loss).max(0.0)
}

#[cfg(test)]
mod tests {
    use controller::WheelSpeeds;

    use super::*;
    use crate::body::Pose;
    use crate::episode::{RobotRecord, TickRecord};

    fn trace(moves: &[(f64, f64)]) -> Trace {
        // One robot heading +x on flat ground; each entry its x and commanded speed.
        Trace {
            ticks: moves
                .iter()
                .enumerate()
                .map(|(tick, &(x, speed))| TickRecord {
                    tick: tick as u32,
                    deliveries: 0,
                    robots: vec![RobotRecord {
                        pose: Pose {
                            x,
                            y: 1.5,
                            heading: 0.0,
                        },
                        command: WheelSpeeds {
                            left: speed,
                            right: speed,
                        },
                    }],
                    objects: vec![],
                })
                .collect(),
        }
    }

    #[test]
    fn only_long_stretches_of_standing_still_while_told_to_move_count() {
        // 10 moving ticks, 25 stuck ticks told to move at 1 m/s, 15 stuck ticks told to
        // move, 10 standing still on purpose: 25 of 60 robot-ticks frozen.
        let mut moves = Vec::new();
        let mut x = 0.5;
        for _ in 0..10 {
            moves.push((x, 1.0));
            x += 0.1;
        }
        for _ in 0..25 {
            moves.push((x, 1.0));
            x += 0.001;
        }
        moves.push((x, 1.0));
        x += 0.1;
        for _ in 0..15 {
            moves.push((x, 1.0));
        }
        for _ in 0..10 {
            moves.push((x, 0.0));
        }
        let time = freeze_time(&trace(&moves), Floor::Flat);
        assert_eq!(time.total, moves.len() as u64 - 1);
        assert_eq!(time.frozen, 25);
        assert_eq!(time.boxed_in, 0, "nothing touched: not boxed in");
    }

    #[test]
    fn a_robot_driving_head_on_into_a_wall_is_boxed_in_but_one_at_45_degrees_is_not() {
        let at_wall = |heading: f64| {
            let record = TickRecord {
                tick: 0,
                deliveries: 0,
                robots: vec![RobotRecord {
                    pose: Pose {
                        x: ROBOT_RADIUS - 0.003,
                        y: 1.5,
                        heading,
                    },
                    command: WheelSpeeds {
                        left: 1.0,
                        right: 1.0,
                    },
                }],
                objects: vec![],
            };
            let (s, c) = heading.sin_cos();
            free_speed(&record, 0, [c, s])
        };
        assert_eq!(at_wall(std::f64::consts::PI), 0.0);
        // 45°: 0.707 along the wall less 0.07 × 0.707 of friction.
        let slide = at_wall(3.0 * std::f64::consts::FRAC_PI_4);
        assert!(
            (slide - std::f64::consts::FRAC_1_SQRT_2 * 0.93).abs() < 1e-12,
            "{slide}"
        );
    }
}
