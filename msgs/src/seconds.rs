//! Seconds and speed factors asked for on the command line or as ROS parameters
//! (timeouts, waits, durations, `bag play --rate`, `real_time_factor`), checked
//! against sane bounds before they become a [`Duration`].
//!
//! [`Duration::from_secs_f64`] panics on a number of seconds beyond `u64::MAX`,
//! and a tiny speed factor turns an ordinary time into such a number
//! (`bag play --rate 1e-300`). Every such value passes through here first, so a
//! user gets a message, never a panic.

use std::time::Duration;

/// The longest wait, timeout or duration accepted: a year. Longer is a typo, and
/// a process that has to run longer is stopped by a signal instead.
pub const MAX_SECONDS: f64 = 366.0 * 24.0 * 3600.0;

/// The smallest speed factor accepted (a thousandth of real time).
pub const MIN_FACTOR: f64 = 1e-3;

/// The largest speed factor accepted (a thousand times real time).
pub const MAX_FACTOR: f64 = 1e3;

/// A number of seconds or a speed factor out of its range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SecondsError {
    /// Not a finite number of seconds in [0, [`MAX_SECONDS`]] (or (0, …] when zero
    /// is not allowed).
    #[error("{name} must be a number of seconds {}, at most {MAX_SECONDS} (a year), got {value:?}", if *.zero_allowed { ">= 0" } else { "> 0" })]
    Seconds {
        /// The flag or parameter.
        name: String,
        /// Its value.
        value: f64,
        /// Whether 0 is a valid value of it.
        zero_allowed: bool,
    },
    /// Not a finite factor in [[`MIN_FACTOR`], [`MAX_FACTOR`]].
    #[error("{name} must be a factor from {MIN_FACTOR} to {MAX_FACTOR}, got {value:?}")]
    Factor {
        /// The flag or parameter.
        name: String,
        /// Its value.
        value: f64,
    },
}

/// `value` seconds of the setting `name`, > 0 and at most [`MAX_SECONDS`].
pub fn positive(name: &str, value: f64) -> Result<Duration, SecondsError> {
    checked(name, value, false)
}

/// `value` seconds of the setting `name`, >= 0 and at most [`MAX_SECONDS`].
pub fn non_negative(name: &str, value: f64) -> Result<Duration, SecondsError> {
    checked(name, value, true)
}

/// The speed factor `value` of the setting `name`, from [`MIN_FACTOR`] to
/// [`MAX_FACTOR`]: any time in [0, [`MAX_SECONDS`]] divided by it is still a
/// valid [`Duration`].
pub fn factor(name: &str, value: f64) -> Result<f64, SecondsError> {
    if (MIN_FACTOR..=MAX_FACTOR).contains(&value) {
        Ok(value)
    } else {
        Err(SecondsError::Factor {
            name: name.to_owned(),
            value,
        })
    }
}

fn checked(name: &str, value: f64, zero_allowed: bool) -> Result<Duration, SecondsError> {
    let above_zero = value > 0.0 || (zero_allowed && value == 0.0);
    if above_zero && value <= MAX_SECONDS {
        Ok(Duration::from_secs_f64(value))
    } else {
        Err(SecondsError::Seconds {
            name: name.to_owned(),
            value,
            zero_allowed,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_tiny_negative_and_nan_seconds_are_refused_with_the_bound() {
        for value in [
            1e300,
            MAX_SECONDS * 1.000_001,
            -1.0,
            f64::NAN,
            f64::INFINITY,
        ] {
            let error = positive("--duration", value).unwrap_err();
            assert!(
                error.to_string().starts_with(
                    "--duration must be a number of seconds > 0, at most 31622400 (a year), got"
                ),
                "{error}"
            );
        }
        assert!(positive("--duration", 0.0).is_err());
        assert_eq!(non_negative("--wait", 0.0), Ok(Duration::ZERO));
        assert_eq!(
            positive("--duration", MAX_SECONDS),
            Ok(Duration::from_secs(31_622_400))
        );
        assert_eq!(positive("--duration", 2.5), Ok(Duration::from_millis(2500)));
    }

    #[test]
    fn factors_outside_a_thousandth_to_a_thousand_are_refused() {
        for value in [1e-300, 0.0, -1.0, 1e4, f64::NAN] {
            let error = factor("--rate", value).unwrap_err();
            assert!(
                error
                    .to_string()
                    .starts_with("--rate must be a factor from 0.001 to 1000, got"),
                "{error}"
            );
        }
        assert_eq!(factor("--rate", 2.0), Ok(2.0));
    }

    #[test]
    fn the_longest_time_over_the_smallest_factor_is_a_duration() {
        // The reason for the two bounds: no accepted pair can make from_secs_f64 panic.
        let slowest = Duration::from_secs_f64(MAX_SECONDS / MIN_FACTOR);
        assert!(slowest > Duration::from_secs(3_000_000_000));
    }
}
