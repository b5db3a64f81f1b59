//! Free-run: ticks at a real-time factor with each robot's latest command, as a
//! robot's hardware would (zero before its first command). A command is a
//! `WheelVelocities` on `cmd_wheels` or a `Twist` on `cmd_vel` (converted with
//! the foot-bot's wheel distance); when both arrive during one tick, the
//! `Twist` wins (a teleop operator overrides the controller). Each is checked
//! first (see [`super::commands`]): stamped after the tick or in another robot's
//! frame, it is dropped; its speeds are clamped to the foot-bot's range.

use std::time::Duration;

use controller::drive::DifferentialDrive;
use msgs::builtin_interfaces::Time;
use msgs::foraging_msgs::WheelVelocities;
use msgs::geometry_msgs::Twist;
use msgs::ros::ticker;
use msgs::std_msgs::Header;

use super::base_link;
use super::commands::TAKES_PER_WAKE;
use super::error::SimNodeError;
use super::simulation::Simulation;

/// Runs the episode to its end, one tick every tick length / `real_time_factor`
/// (the scenario's tick length).
pub async fn run(sim: &mut Simulation, real_time_factor: f64) -> Result<(), SimNodeError> {
    let robots = sim.episode.scenario().robots;
    let mut latest = vec![WheelVelocities::default(); robots];
    let tick_seconds = sim.episode.scenario().tick_seconds();
    let period = Duration::from_secs_f64(tick_seconds / real_time_factor);
    let mut ticker = ticker(period);
    sim.publish_state(true)?;
    ticker.tick().await; // The first tick of an interval completes at once.
    while !sim.episode.is_finished() {
        ticker.tick().await;
        let stamp = sim.stamp();
        for (i, (robot, command)) in sim.topics.robots.iter().zip(latest.iter_mut()).enumerate() {
            let trial = sim.episode.trial();
            let gate = &mut sim.commands;
            for _ in 0..TAKES_PER_WAKE {
                let Some(received) = robot.commands.take().transpose() else {
                    break;
                };
                if let Some(admitted) = gate.receive(received, i, stamp, false)? {
                    *command = admitted;
                }
            }
            if let Some(velocity) = &robot.velocity {
                for _ in 0..TAKES_PER_WAKE {
                    let Some(received) = velocity.take().transpose() else {
                        break;
                    };
                    let received = received
                        .map(|(twist, info)| (wheel_command(&twist, stamp, i, trial), info));
                    if let Some(admitted) = gate.receive(received, i, stamp, false)? {
                        *command = admitted;
                    }
                }
            }
        }
        sim.step(&latest)?;
        if !sim.episode.is_finished() {
            sim.publish_state(true)?;
        }
    }
    Ok(())
}

/// The foot-bot's wheel command for `twist`, stamped with the tick it is
/// acted on, of trial `trial` (a Twist carries no trial: it is taken as one's own).
pub fn wheel_command(twist: &Twist, stamp: Time, robot: usize, trial: u64) -> WheelVelocities {
    let speeds = DifferentialDrive::FOOT_BOT.wheel_speeds(twist);
    WheelVelocities {
        header: Header {
            stamp,
            frame_id: base_link(robot),
        },
        trial,
        left: speeds.left,
        right: speeds.right,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use msgs::geometry_msgs::Vector3;

    #[test]
    fn a_twist_becomes_the_foot_bots_wheel_speeds() {
        // 0.2 m/s forward, turning left at 1 rad/s: wheels 0.2 ± 0.07 m/s.
        let twist = Twist {
            linear: Vector3 {
                x: 0.2,
                y: 0.0,
                z: 0.0,
            },
            angular: Vector3 {
                x: 0.0,
                y: 0.0,
                z: 1.0,
            },
        };
        let command = wheel_command(&twist, Time { sec: 3, nanosec: 0 }, 1, 5);
        assert!((command.right - 0.27).abs() < 1e-15 && (command.left - 0.13).abs() < 1e-15);
        assert_eq!(command.header.frame_id, "footbot_1/base_link");
        assert_eq!(command.header.stamp.sec, 3);
    }
}
