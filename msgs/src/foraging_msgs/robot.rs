//! What a robot senses and what it is told: the whole robot-side contract.

use serde::{Deserialize, Serialize};

use crate::std_msgs::Header;

/// `foraging_msgs/msg/FootBotSensors`: one foot-bot's readings at one tick, in
/// [0, 1], in the ANN's input order.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct FootBotSensors {
    /// Stamp: simulation time of the tick; frame: the robot's base_link.
    pub header: Header,
    /// The trial the readings belong to: the simulator's trial id (by default the
    /// episode seed; see `docs/ROS2.md`, "Two trials on one domain").
    pub trial: u64,
    /// Light ring, sensor i at 7.5° + 15°·i counter-clockwise from the front.
    pub light: [f64; FootBotSensors::LIGHT_LEN],
    /// Proximity ring, same angles as the light ring.
    pub proximity: [f64; FootBotSensors::PROXIMITY_LEN],
    /// Motor ground sensors: front-left, back-left, back-right, front-right.
    pub ground: [f64; FootBotSensors::GROUND_LEN],
    /// LiDAR sectors, sector k looking at 45°·k.
    pub lidar: [f64; FootBotSensors::LIDAR_LEN],
}

impl FootBotSensors {
    /// Size of `light` (`float64[24]`).
    pub const LIGHT_LEN: usize = 24;
    /// Size of `proximity` (`float64[24]`).
    pub const PROXIMITY_LEN: usize = 24;
    /// Size of `ground` (`float64[4]`).
    pub const GROUND_LEN: usize = 4;
    /// Size of `lidar` (`float64[8]`).
    pub const LIDAR_LEN: usize = 8;
}

/// `foraging_msgs/msg/WheelVelocities`: a controller's command to one foot-bot.
#[derive(Serialize, Deserialize, Clone, Debug, PartialEq, Default)]
pub struct WheelVelocities {
    /// Stamp: that of the [`FootBotSensors`] this command answers.
    pub header: Header,
    /// Trial: that of the [`FootBotSensors`] this command answers.
    pub trial: u64,
    /// Left wheel speed, m/s.
    pub left: f64,
    /// Right wheel speed, m/s.
    pub right: f64,
}

impl_ros_message!(FootBotSensors => foraging_msgs/FootBotSensors, deps: [
    std_msgs/Header, builtin_interfaces/Time,
]);
impl_ros_message!(WheelVelocities => foraging_msgs/WheelVelocities, deps: [
    std_msgs/Header, builtin_interfaces/Time,
]);
