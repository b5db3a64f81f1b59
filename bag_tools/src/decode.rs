//! Messages of any type the stack records, by schema name: decoded, compared
//! field by field, published.

use msgs::{RosMessage, decode_cdr};

use super::error::BagToolError;

macro_rules! any_message {
    ($($variant:ident($ty:ty)),* $(,)?) => {
        /// A decoded message of one of the stack's recorded types.
        #[derive(Debug, Clone, PartialEq)]
        #[expect(
            clippy::large_enum_variant,
            reason = "a tool's message, decoded once and moved on: not worth a box each"
        )]
        pub enum AnyMessage {
            $(
                #[doc = concat!("`", stringify!($ty), "`.")]
                $variant($ty),
            )*
        }

        /// Schema names of the types [`AnyMessage`] holds.
        pub const KNOWN_TYPES: &[&str] = &[$(<$ty as RosMessage>::TYPE_NAME),*];

        impl AnyMessage {
            /// Decodes `cdr` as the type called `type_name`.
            pub fn decode(type_name: &str, cdr: &[u8]) -> Result<AnyMessage, BagToolError> {
                $(
                    if type_name == <$ty as RosMessage>::TYPE_NAME {
                        return decode_cdr::<$ty>(cdr)
                            .map(AnyMessage::$variant)
                            .map_err(|e| BagToolError::Message(format!("{type_name}: {e}")));
                    }
                )*
                Err(BagToolError::Message(format!(
                    "messages of type {type_name} are not known to this tool (it knows {})",
                    KNOWN_TYPES.join(", ")
                )))
            }

            /// The message as a JSON value, fields in definition order (non-finite
            /// floats become `null`).
            pub fn to_json(&self) -> serde_json::Value {
                match self {
                    $(AnyMessage::$variant(m) => serde_json::to_value(m).unwrap_or_default(),)*
                }
            }

            /// The schema name of the message's type.
            pub fn type_name(&self) -> &'static str {
                match self {
                    $(AnyMessage::$variant(_) => <$ty as RosMessage>::TYPE_NAME,)*
                }
            }
        }
    };
}

for_each_recorded_type!(any_message);

/// The first field where `a` and `b` differ, as a path (`transforms[0].transform.x`)
/// and both values; `None` if they are equal.
pub fn first_difference(
    a: &serde_json::Value,
    b: &serde_json::Value,
) -> Option<(String, String, String)> {
    use serde_json::Value;
    match (a, b) {
        (Value::Object(x), Value::Object(y)) => {
            for (key, va) in x {
                let vb = y.get(key).unwrap_or(&Value::Null);
                if let Some((path, l, r)) = first_difference(va, vb) {
                    return Some((join(key, &path), l, r));
                }
            }
            None
        }
        (Value::Array(x), Value::Array(y)) => {
            for (i, (va, vb)) in x.iter().zip(y).enumerate() {
                if let Some((path, l, r)) = first_difference(va, vb) {
                    return Some((join(&format!("[{i}]"), &path), l, r));
                }
            }
            (x.len() != y.len()).then(|| {
                (
                    ".len()".to_owned(),
                    x.len().to_string(),
                    y.len().to_string(),
                )
            })
        }
        _ if a == b => None,
        _ => Some((String::new(), a.to_string(), b.to_string())),
    }
}

fn join(head: &str, tail: &str) -> String {
    if tail.is_empty() || tail.starts_with('[') || tail.starts_with('.') {
        format!("{head}{tail}")
    } else {
        format!("{head}.{tail}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn the_first_differing_field_is_named_with_both_values() {
        let a = json!({"header": {"stamp": 1}, "transforms": [{"x": 1.0}, {"x": 2.0}]});
        let b = json!({"header": {"stamp": 1}, "transforms": [{"x": 1.0}, {"x": 2.5}]});
        assert_eq!(
            first_difference(&a, &b),
            Some(("transforms[1].x".into(), "2.0".into(), "2.5".into()))
        );
        assert_eq!(first_difference(&a, &a), None);
    }

    #[test]
    fn unknown_types_are_refused_by_name() {
        let error = AnyMessage::decode("std_msgs/msg/String", &[]).unwrap_err();
        assert!(error.to_string().contains("std_msgs/msg/String"));
    }
}
