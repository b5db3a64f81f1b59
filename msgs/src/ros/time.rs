//! Simulation time of control ticks, as message stamps.

use crate::builtin_interfaces::Time;

const NANOS_PER_SEC: u64 = 1_000_000_000;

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

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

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
    }
}
