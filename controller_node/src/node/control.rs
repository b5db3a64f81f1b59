//! Readings in, wheel velocities (and/or a Twist) out.

use msgs::foraging_msgs::{FootBotSensors, WheelVelocities};
#[cfg(feature = "ros2")]
use msgs::qos::Qos;
#[cfg(feature = "ros2")]
use msgs::ros::ros2_client::{Publisher, Subscription};
#[cfg(feature = "ros2")]
use msgs::ros::{LogLevel, RosError, RosNode, error_chain};
#[cfg(feature = "ros2")]
use msgs::sensor_msgs::LaserScan;
use msgs::std_msgs::Header;
#[cfg(feature = "ros2")]
use msgs::topics;

use crate::drive::DifferentialDrive;
use crate::lidar::LidarFolding;
#[cfg(feature = "ros2")]
use crate::network::WheelSpeeds;
use crate::network::{INPUTS, Network, input_vector};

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

/// The network's input vector of one reading ([`input_vector`]).
pub fn inputs(sensors: &FootBotSensors) -> [f64; INPUTS] {
    input_vector(
        &sensors.light,
        &sensors.proximity,
        &sensors.ground,
        &sensors.lidar,
    )
}

/// The command answering `sensors`: the network's wheel speeds, stamped,
/// framed and of the trial of the reading it answers.
pub fn answer(network: &Network, sensors: &FootBotSensors) -> WheelVelocities {
    let speeds = network.activate(&inputs(sensors));
    WheelVelocities {
        header: Header {
            stamp: sensors.header.stamp,
            frame_id: sensors.header.frame_id.clone(),
        },
        trial: sensors.trial,
        left: speeds.left,
        right: speeds.right,
    }
}

/// The reading with its LiDAR inputs replaced by `sectors` (those of the
/// latest scan), if there are any.
pub fn with_lidar(mut reading: FootBotSensors, sectors: Option<[f64; 8]>) -> FootBotSensors {
    if let Some(sectors) = sectors {
        reading.lidar = sectors;
    }
    reading
}

/// Answers every reading on `sensors` with a command on `cmd_wheels` and/or
/// `cmd_vel` (see [`ControlOptions`]) until the future is dropped (at
/// shutdown) or DDS fails.
#[cfg(feature = "ros2")]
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
#[cfg(feature = "ros2")]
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

#[cfg(feature = "ros2")]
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
    use crate::genome::GENOME_LENGTH;
    use crate::genome::Genome;
    use msgs::builtin_interfaces::Time;

    /// Reading whose k-th input (in MODEL.md §6 order) is k.
    fn numbered() -> FootBotSensors {
        let mut s = FootBotSensors::default();
        for (k, v) in s.light.iter_mut().enumerate() {
            *v = k as f64;
        }
        for (k, v) in s.proximity.iter_mut().enumerate() {
            *v = (24 + k) as f64;
        }
        for (k, v) in s.ground.iter_mut().enumerate() {
            *v = (48 + k) as f64;
        }
        for (k, v) in s.lidar.iter_mut().enumerate() {
            *v = (52 + k) as f64;
        }
        s
    }

    #[test]
    fn inputs_are_light_proximity_ground_lidar() {
        let inputs = inputs(&numbered());
        for (k, value) in inputs.iter().enumerate() {
            assert_eq!(*value, k as f64);
        }
    }

    #[test]
    fn the_answer_carries_the_readings_stamp_and_the_networks_speeds() {
        // All genes zero: every unit sums to 0, sigmoid(0) = 0.5, so both wheels
        // turn at 0.5 m/s whatever the inputs.
        let network = Network::new(&Genome::from_genes(&[0.0; GENOME_LENGTH]).unwrap());
        let mut reading = numbered();
        reading.header.stamp = Time {
            sec: 3,
            nanosec: 400_000_000,
        };
        reading.header.frame_id = "footbot_1/base_link".into();
        let command = answer(&network, &reading);
        assert_eq!(command.header, reading.header);
        assert_eq!((command.left, command.right), (0.5, 0.5));
    }

    #[test]
    fn left_and_right_are_not_swapped() {
        // Output biases only: output 0 (v_r) gets +40 → 1.0, output 1 (v_l) −40 → ~0.
        let mut genes = [0.0; GENOME_LENGTH];
        genes[GENOME_LENGTH - 2] = 40.0;
        genes[GENOME_LENGTH - 1] = -40.0;
        let network = Network::new(&Genome::from_genes(&genes).unwrap());
        let command = answer(&network, &numbered());
        assert_eq!(command.right, 1.0);
        assert!(command.left < 1e-15);
    }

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

    #[test]
    fn the_answer_is_of_the_readings_trial() {
        let network = Network::new(&Genome::from_genes(&[0.0; GENOME_LENGTH]).unwrap());
        let mut reading = numbered();
        reading.trial = u64::MAX - 1;
        assert_eq!(answer(&network, &reading).trial, u64::MAX - 1);
    }
}
