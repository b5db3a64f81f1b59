//! What a foot-bot's drive aims at during a tick: the velocity its servo (`servo`)
//! drives the body towards.

/// The velocity a body is driven towards during a tick.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriveTarget {
    /// Target velocity along x, m/s (world frame).
    pub vx: f64,
    /// Target velocity along y, m/s (world frame).
    pub vy: f64,
    /// Target angular velocity, rad/s, counter-clockwise.
    pub omega: f64,
}
