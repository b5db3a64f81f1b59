//! The experiment seed in TOML: any `u64`. A TOML integer ends at 2^63 − 1, so a
//! seed from 2^63 to 2^64 − 1 is written, and may be given, as a string of its
//! decimal digits (`seed = "18446744073709551615"`, `--set seed=18446744073709551615`).
//! Seeds below 2^63 are written as integers, so existing `config.toml` files keep
//! their bytes.

use serde::de::{self, Visitor};
use serde::{Deserializer, Serializer};

/// What a seed must be, for error messages.
const EXPECTED: &str = "an integer from 0 to 18446744073709551615 (from 2^63 on, as TOML integers end at 2^63 - 1, a string of its digits: \"18446744073709551615\")";

/// Writes `seed` as a TOML integer if it is one, else as the string of its digits.
pub(super) fn serialize<S: Serializer>(seed: &u64, serializer: S) -> Result<S::Ok, S::Error> {
    if i64::try_from(*seed).is_ok() {
        serializer.serialize_u64(*seed)
    } else {
        serializer.serialize_str(&seed.to_string())
    }
}

/// Reads a seed written as an integer or as the string of its decimal digits.
pub(super) fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<u64, D::Error> {
    deserializer.deserialize_any(SeedVisitor)
}

struct SeedVisitor;

impl Visitor<'_> for SeedVisitor {
    type Value = u64;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(EXPECTED)
    }

    fn visit_u64<E: de::Error>(self, value: u64) -> Result<u64, E> {
        Ok(value)
    }

    fn visit_i64<E: de::Error>(self, value: i64) -> Result<u64, E> {
        u64::try_from(value).map_err(|_| E::invalid_value(de::Unexpected::Signed(value), &self))
    }

    fn visit_str<E: de::Error>(self, value: &str) -> Result<u64, E> {
        // Digits only: no sign, no spaces, no `_` (as `u64::from_str` would allow a `+`).
        if value.is_empty() || !value.bytes().all(|b| b.is_ascii_digit()) {
            return Err(E::invalid_value(de::Unexpected::Str(value), &self));
        }
        value
            .parse()
            .map_err(|_| E::invalid_value(de::Unexpected::Str(value), &self))
    }
}
