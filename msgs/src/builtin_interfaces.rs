//! `builtin_interfaces`: time and duration, and the stamps of control ticks.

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

/// Stamp of control tick `tick` at `ticks_per_second` ticks per second: exact
/// nanoseconds, no floating point, so both ends of a topic agree on it.
pub fn stamp_of_tick(tick: u32, ticks_per_second: u32) -> Time {
    Time::from_nanos(u64::from(tick) * NANOS_PER_SEC / u64::from(ticks_per_second))
}

/// The tick whose stamp is `stamp`, if it is exactly one.
pub fn tick_of_stamp(stamp: Time, ticks_per_second: u32) -> Option<u32> {
    let nanos = u64::try_from(stamp.as_nanos()).ok()?;
    let scaled = nanos * u64::from(ticks_per_second);
    if !scaled.is_multiple_of(NANOS_PER_SEC) {
        return None;
    }
    u32::try_from(scaled / NANOS_PER_SEC).ok()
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

    #[test]
    fn tick_twelve_at_ten_hertz_is_one_point_two_seconds() {
        assert_eq!(
            stamp_of_tick(12, 10),
            Time {
                sec: 1,
                nanosec: 200_000_000
            }
        );
        // 0.25 s is no tick at 10 Hz.
        let between = Time {
            sec: 0,
            nanosec: 250_000_000,
        };
        assert_eq!(tick_of_stamp(between, 10), None);
    }

    proptest! {
        #[test]
        fn ticks_round_trip(tick in 0u32..10_000_000) {
            prop_assert_eq!(tick_of_stamp(stamp_of_tick(tick, 10), 10), Some(tick));
        }

        #[test]
        fn nanos_round_trip(n in 0u64..(i32::MAX as u64 * NANOS_PER_SEC)) {
            prop_assert_eq!(Time::from_nanos(n).as_nanos(), n as i64);
        }
    }
}
