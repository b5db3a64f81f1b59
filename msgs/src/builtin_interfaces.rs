//! `builtin_interfaces`: time and duration.

use serde::{Deserialize, Serialize};

const NANOS_PER_SEC: u64 = 1_000_000_000;

/// `builtin_interfaces/msg/Time`: a point in time (simulation time here).
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default, PartialOrd, Ord)]
pub struct Time {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds past `sec`, below 10^9.
    pub nanosec: u32,
}

impl Time {
    /// The time `nanos` nanoseconds after zero (saturating at `i32::MAX` seconds).
    pub fn from_nanos(nanos: u64) -> Self {
        let sec = i32::try_from(nanos / NANOS_PER_SEC).unwrap_or(i32::MAX);
        // The remainder is below 10^9 and fits.
        let nanosec = (nanos % NANOS_PER_SEC) as u32;
        Self { sec, nanosec }
    }

    /// Nanoseconds since zero.
    pub fn as_nanos(&self) -> i64 {
        i64::from(self.sec) * NANOS_PER_SEC as i64 + i64::from(self.nanosec)
    }
}

/// `builtin_interfaces/msg/Duration`: a span of time.
#[derive(Serialize, Deserialize, Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Duration {
    /// Whole seconds.
    pub sec: i32,
    /// Nanoseconds past `sec`, below 10^9.
    pub nanosec: u32,
}

impl_ros_message!(Time => builtin_interfaces/Time, deps: []);
impl_ros_message!(Duration => builtin_interfaces/Duration, deps: []);

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    #[test]
    fn tick_times_convert_exactly() {
        // Tick 12 at 10 ticks/s is 1.2 s = 1 s + 200 000 000 ns.
        let t = Time::from_nanos(1_200_000_000);
        assert_eq!(
            t,
            Time {
                sec: 1,
                nanosec: 200_000_000
            }
        );
    }

    proptest! {
        #[test]
        fn nanos_round_trip(n in 0u64..(i32::MAX as u64 * NANOS_PER_SEC)) {
            prop_assert_eq!(Time::from_nanos(n).as_nanos(), n as i64);
        }
    }
}
