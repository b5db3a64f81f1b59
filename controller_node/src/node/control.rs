//! Readings in, wheel velocities (and/or a Twist) out, over DDS.

use controller::drive::DifferentialDrive;
use controller::lidar::LidarFolding;
use controller::network::{Network, WheelSpeeds};
use controller::{answer, with_lidar};

use msgs::qos::Qos;
use msgs::ros::ros2_client::{Publisher, Subscription};
use msgs::ros::{LogLevel, RosError, RosNode, error_chain};
use msgs::sensor_msgs::LaserScan;
use msgs::topics;

/// What the controller publishes, and where its LiDAR inputs come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlOptions {
    /// Publish `foraging_msgs/WheelVelocities` on `cmd_wheels` (what the
    /// simulator's lockstep waits for).
    pub wheels: bool,
    /// Publish `geometry_msgs/Twist` on `cmd_vel` (what robot drivers take),
    /// converted with `drive`.
    pub twist: bool,
    /// The robot's drive, for `cmd_vel`.
    pub drive: DifferentialDrive,
    /// Take the 8 LiDAR inputs from `sensor_msgs/LaserScan` on `scan`, folded
    /// thus, instead of from the readings' `lidar` field.
    pub lidar_from_scan: Option<LidarFolding>,
    /// The trial whose readings to answer ([`TrialFilter`]); `None`: the first heard.
    pub trial: Option<u64>,
}

impl Default for ControlOptions {
    /// `cmd_wheels` only, LiDAR from the readings: the simulator's protocol.
    fn default() -> Self {
        Self {
            wheels: true,
            twist: false,
            drive: DifferentialDrive::FOOT_BOT,
            lidar_from_scan: None,
            trial: None,
        }
    }
}

/// Which trial's readings a controller answers: the one it was given
/// (`--trial-id`), or else the first it hears. Another trial sharing the DDS domain
/// publishes on the same topics; its readings are counted and not answered.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct TrialFilter {
    served: Option<u64>,
    /// Readings of other trials ignored so far.
    pub foreign: u64,
}

/// What [`TrialFilter::admit`] says of one reading.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrialVerdict {
    /// Of the trial served: answer it.
    Answer,
    /// The first reading heard, with no trial given: its trial is served from now on.
    Latched,
    /// Of another trial: ignore it (counted in [`TrialFilter::foreign`]).
    Foreign,
}

impl TrialFilter {
    /// A filter serving `trial`, or the first trial heard.
    pub fn serving(trial: Option<u64>) -> TrialFilter {
        TrialFilter {
            served: trial,
            foreign: 0,
        }
    }

    /// The verdict on a reading of trial `trial`.
    pub fn admit(&mut self, trial: u64) -> TrialVerdict {
        match self.served {
            None => {
                self.served = Some(trial);
                TrialVerdict::Latched
            }
            Some(served) if served == trial => TrialVerdict::Answer,
            Some(_) => {
                self.foreign += 1;
                TrialVerdict::Foreign
            }
        }
    }

    /// Whether to say so after the `foreign`-th foreign reading: the 1st, 10th, 100th…
    pub fn worth_saying(foreign: u64) -> bool {
        foreign > 0 && 10u64.pow(foreign.ilog10()) == foreign
    }
}

/// Answers every reading on `sensors` with a command on `cmd_wheels` and/or
/// `cmd_vel` (see [`ControlOptions`]) until the future is dropped (at
/// shutdown) or DDS fails.
pub async fn run(
    node: &mut RosNode,
    network: &Network,
    options: &ControlOptions,
) -> Result<(), RosError> {
    let sensors = topics::SENSORS.own().subscription(node)?;
    let wheels = match options.wheels {
        true => Some(topics::CMD_WHEELS.own().publisher(node)?),
        false => None,
    };
    let twist = match options.twist {
        true => Some(topics::CMD_VEL.own().publisher(node)?),
        false => None,
    };
    let scans = match options.lidar_from_scan {
        Some(folding) => Some((
            topics::SCAN
                .own()
                .subscription_with(node, Qos::SENSOR_DATA)?,
            folding,
        )),
        None => None,
    };
    let mut latest_sectors = None;
    let mut undecodable = 0u64;
    let mut trials = TrialFilter::serving(options.trial);
    loop {
        let read = tokio::select! {
            reading = sensors.async_take() => reading
                .map(|(reading, _)| Some(reading))
                .map_err(|e| RosError::read("sensors", e)),
            scan = next_scan(&scans) => scan.map(|sectors| {
                latest_sectors = Some(sectors);
                None
            }),
        };
        let reading = match read {
            Ok(Some(reading)) => reading,
            Ok(None) => continue,
            // A peer's malformed sample: skipped, the reader has moved past it.
            Err(error) if error.is_undecodable() => {
                undecodable += 1;
                node.log(
                    LogLevel::Warn,
                    &format!("ignored ({undecodable} so far): {}", error_chain(&error)),
                );
                continue;
            }
            Err(error) => return Err(error),
        };
        match trials.admit(reading.trial) {
            TrialVerdict::Answer => {}
            TrialVerdict::Latched => node.log(
                LogLevel::Info,
                &format!(
                    "answering trial {}, the first heard (--trial-id chooses it)",
                    reading.trial
                ),
            ),
            TrialVerdict::Foreign => {
                if TrialFilter::worth_saying(trials.foreign) {
                    node.log(
                        LogLevel::Warn,
                        &format!(
                            "ignored {} readings of other trials (the latest of trial {}): \
                             another trial shares this DDS domain",
                            trials.foreign, reading.trial
                        ),
                    );
                }
                continue;
            }
        }
        let command = answer(network, &with_lidar(reading, latest_sectors));
        publish(&wheels, || command.clone())?;
        publish(&twist, || {
            options.drive.twist(WheelSpeeds {
                right: command.right,
                left: command.left,
            })
        })?;
    }
}

/// The sectors of the next scan, or never without a scan subscription.
async fn next_scan(
    scans: &Option<(Subscription<LaserScan>, LidarFolding)>,
) -> Result<[f64; 8], RosError> {
    match scans {
        Some((subscription, folding)) => {
            let (scan, _) = subscription
                .async_take()
                .await
                .map_err(|e| RosError::read("scans", e))?;
            Ok(folding.sectors(&scan))
        }
        None => std::future::pending().await,
    }
}

fn publish<T: serde::Serialize + std::fmt::Debug>(
    publisher: &Option<Publisher<T>>,
    message: impl FnOnce() -> T,
) -> Result<(), RosError> {
    match publisher {
        Some(publisher) => publisher
            .publish(message())
            .map_err(|e| RosError::write("a command", e)),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_controller_answers_one_trial_the_given_or_the_first_heard() {
        let mut given = TrialFilter::serving(Some(4));
        assert_eq!(given.admit(3), TrialVerdict::Foreign);
        assert_eq!(given.admit(4), TrialVerdict::Answer);
        assert_eq!(given.foreign, 1);
        let mut first = TrialFilter::serving(None);
        assert_eq!(first.admit(3), TrialVerdict::Latched);
        assert_eq!(first.admit(3), TrialVerdict::Answer);
        assert_eq!(first.admit(4), TrialVerdict::Foreign);
        let said: Vec<u64> = (0..=1000)
            .filter(|&n| TrialFilter::worth_saying(n))
            .collect();
        assert_eq!(said, [1, 10, 100, 1000]);
    }
}
