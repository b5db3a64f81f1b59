//! RIHS01 type hashes (REP 2011, "type description distribution").
//!
//! From ROS 2 Iron on, every interface type has a hash of its *type description*:
//! its name and fields (names, kinds, array and string bounds, nested type
//! names), and those of every type it refers to, directly or not. rmw
//! implementations announce it in each endpoint's DDS user data
//! (`typehash=RIHS01_<hex>;`), and rosbag2 (Jazzy) stores it in each MCAP
//! channel's `topic_type_hash` metadata. Default values, constants and
//! comments are not part of it.
//!
//! The hash is `RIHS01_` followed by the lowercase hex SHA-256 of a JSON text:
//! `{"type_description": D, "referenced_type_descriptions": [D, ...]}`, the
//! referenced types sorted by name, each `D` being
//! `{"type_name": "pkg/msg/Name", "fields": [{"name": ..., "type": {"type_id": ..,
//! "capacity": .., "string_capacity": .., "nested_type_name": ..}}, ...]}`,
//! written as Python's `json.dumps` does with `", "` and `": "` separators
//! (what `rosidl_generator_type_description` hashes).
//!
//! [`type_hash`] computes it from a type's `ros2msg` schema
//! ([`RosMessage::SCHEMA`]), which holds the definition of the type and of
//! every type it depends on.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::{RosMessage, SCHEMA_SEPARATOR};

/// Prefix of a version-1 hash.
pub const RIHS01_PREFIX: &str = "RIHS01_";

/// Why a schema has no type description.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TypeHashError {
    /// A field line that is not `type name [default]` or `TYPE NAME=value`.
    #[error("{type_name}: malformed field line `{line}`")]
    Malformed {
        /// The type whose definition holds the line.
        type_name: String,
        /// The line.
        line: String,
    },
    /// A field refers to a type the schema does not define.
    #[error("{type_name}: no definition of {missing} in the schema")]
    Missing {
        /// The type that refers to it.
        type_name: String,
        /// The type not defined.
        missing: String,
    },
}

/// The RIHS01 hash of `T`, e.g. `RIHS01_f49fb3ae…` for `std_msgs/msg/Header`.
///
/// # Panics
/// If `T::SCHEMA` is malformed or incomplete, which this crate's tests rule out
/// for each of its types; use [`rihs01`] for schemas from elsewhere.
pub fn type_hash<T: RosMessage>() -> String {
    rihs01(T::TYPE_NAME, T::SCHEMA)
        .unwrap_or_else(|e| panic!("the schema of {} is broken: {e}", T::TYPE_NAME))
}

/// The RIHS01 hash of the type `type_name` (`pkg/kind/Name`) whose `ros2msg`
/// schema is `schema` (its definition, then each dependency after a separator
/// line and a `MSG: pkg/Name` line).
pub fn rihs01(type_name: &str, schema: &str) -> Result<String, TypeHashError> {
    let text = hashed_json(type_name, schema)?;
    Ok(format!(
        "{RIHS01_PREFIX}{}",
        crate::checksum_file::hex_sha256(text.as_bytes())
    ))
}

/// The JSON text whose SHA-256 is the hash (see the module documentation).
pub fn hashed_json(type_name: &str, schema: &str) -> Result<String, TypeHashError> {
    let definitions = split_schema(type_name, schema);
    let mut descriptions = BTreeMap::new();
    let mut pending = vec![type_name.to_owned()];
    while let Some(name) = pending.pop() {
        if descriptions.contains_key(&name) {
            continue;
        }
        let Some(text) = definitions.get(name.as_str()) else {
            return Err(TypeHashError::Missing {
                type_name: type_name.to_owned(),
                missing: name,
            });
        };
        let fields = parse_fields(&name, text)?;
        pending.extend(fields.iter().filter_map(|f| f.nested.clone()));
        descriptions.insert(name, fields);
    }
    let own = descriptions
        .remove(type_name)
        .unwrap_or_else(|| unreachable!("the type itself was described first"));
    let mut json = String::from("{\"type_description\": ");
    write_description(&mut json, type_name, &own);
    json.push_str(", \"referenced_type_descriptions\": [");
    // BTreeMap order: sorted by type name, as REP 2011 asks.
    for (i, (name, fields)) in descriptions.iter().enumerate() {
        if i > 0 {
            json.push_str(", ");
        }
        write_description(&mut json, name, fields);
    }
    json.push_str("]}");
    Ok(json)
}

/// The definitions of a schema by full type name (`pkg/msg/Name` for the
/// dependencies).
fn split_schema(type_name: &str, schema: &str) -> BTreeMap<String, String> {
    let mut definitions = BTreeMap::new();
    let mut current = type_name.to_owned();
    let mut text = String::new();
    let mut lines = schema.lines();
    while let Some(line) = lines.next() {
        if line == SCHEMA_SEPARATOR {
            definitions.insert(std::mem::take(&mut current), std::mem::take(&mut text));
            let header = lines.next().unwrap_or_default();
            let name = header.strip_prefix("MSG: ").unwrap_or(header).trim();
            current = full_name(name, "");
        } else {
            text.push_str(line);
            text.push('\n');
        }
    }
    definitions.insert(current, text);
    definitions
}

/// `pkg/Name` → `pkg/msg/Name`; `pkg/kind/Name` unchanged; `Name` → in `package`.
fn full_name(name: &str, package: &str) -> String {
    match name.split('/').count() {
        1 => format!("{package}/msg/{name}"),
        2 => name.replacen('/', "/msg/", 1),
        _ => name.to_owned(),
    }
}

/// One field of a type description.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Field {
    name: String,
    type_id: u8,
    capacity: u64,
    string_capacity: u64,
    nested: Option<String>,
}

/// `type_description_interfaces/msg/FieldType` ids.
mod field_type {
    pub const NESTED_TYPE: u8 = 1;
    pub const INT8: u8 = 2;
    pub const UINT8: u8 = 3;
    pub const INT16: u8 = 4;
    pub const UINT16: u8 = 5;
    pub const INT32: u8 = 6;
    pub const UINT32: u8 = 7;
    pub const INT64: u8 = 8;
    pub const UINT64: u8 = 9;
    pub const FLOAT: u8 = 10;
    pub const DOUBLE: u8 = 11;
    pub const BOOLEAN: u8 = 15;
    pub const BYTE: u8 = 16;
    pub const STRING: u8 = 17;
    pub const WSTRING: u8 = 18;
    pub const BOUNDED_STRING: u8 = 21;
    pub const BOUNDED_WSTRING: u8 = 22;
    /// Added to an element type's id for a fixed-size array.
    pub const ARRAY: u8 = 48;
    /// … for a bounded sequence.
    pub const BOUNDED_SEQUENCE: u8 = 96;
    /// … for an unbounded sequence.
    pub const UNBOUNDED_SEQUENCE: u8 = 144;
}

/// The fields of the definition `text` of `type_name`; a type without fields
/// gets rosidl's placeholder `uint8 structure_needs_at_least_one_member`.
fn parse_fields(type_name: &str, text: &str) -> Result<Vec<Field>, TypeHashError> {
    let package = type_name.split('/').next().unwrap_or_default();
    let malformed = |line: &str| TypeHashError::Malformed {
        type_name: type_name.to_owned(),
        line: line.to_owned(),
    };
    let mut fields = Vec::new();
    for raw in text.lines() {
        let line = raw.split('#').next().unwrap_or_default().trim();
        if line.is_empty() {
            continue;
        }
        let Some((type_text, rest)) = line.split_once(char::is_whitespace) else {
            return Err(malformed(raw));
        };
        let rest = rest.trim_start();
        if rest.contains('=') {
            continue; // a constant
        }
        let name = rest
            .split_whitespace()
            .next()
            .ok_or_else(|| malformed(raw))?;
        fields.push(parse_type(type_text, package, name).ok_or_else(|| malformed(raw))?);
    }
    if fields.is_empty() {
        fields.push(Field {
            name: "structure_needs_at_least_one_member".to_owned(),
            type_id: field_type::UINT8,
            capacity: 0,
            string_capacity: 0,
            nested: None,
        });
    }
    Ok(fields)
}

/// A field of type `type_text` (e.g. `float64[24]`, `string<=8`,
/// `geometry_msgs/Pose[]`) named `name`, in a definition of `package`.
fn parse_type(type_text: &str, package: &str, name: &str) -> Option<Field> {
    let (element, offset, capacity) = match type_text.split_once('[') {
        None => (type_text, 0, 0),
        Some((element, bound)) => {
            let bound = bound.strip_suffix(']')?;
            if bound.is_empty() {
                (element, field_type::UNBOUNDED_SEQUENCE, 0)
            } else if let Some(max) = bound.strip_prefix("<=") {
                (element, field_type::BOUNDED_SEQUENCE, max.parse().ok()?)
            } else {
                (element, field_type::ARRAY, bound.parse().ok()?)
            }
        }
    };
    let (base, string_capacity) = match element.split_once("<=") {
        Some((base, max)) => (base, max.parse().ok()?),
        None => (element, 0),
    };
    let mut nested = None;
    let id = match (base, string_capacity) {
        ("bool", 0) => field_type::BOOLEAN,
        ("byte", 0) => field_type::BYTE,
        // rosidl maps a .msg `char` to uint8.
        ("char" | "uint8", 0) => field_type::UINT8,
        ("int8", 0) => field_type::INT8,
        ("int16", 0) => field_type::INT16,
        ("uint16", 0) => field_type::UINT16,
        ("int32", 0) => field_type::INT32,
        ("uint32", 0) => field_type::UINT32,
        ("int64", 0) => field_type::INT64,
        ("uint64", 0) => field_type::UINT64,
        ("float32", 0) => field_type::FLOAT,
        ("float64", 0) => field_type::DOUBLE,
        ("string", 0) => field_type::STRING,
        ("wstring", 0) => field_type::WSTRING,
        ("string", _) => field_type::BOUNDED_STRING,
        ("wstring", _) => field_type::BOUNDED_WSTRING,
        (_, 0) if !base.is_empty() => {
            nested = Some(full_name(base, package));
            field_type::NESTED_TYPE
        }
        _ => return None,
    };
    Some(Field {
        name: name.to_owned(),
        type_id: id + offset,
        capacity,
        string_capacity,
        nested,
    })
}

fn write_description(json: &mut String, type_name: &str, fields: &[Field]) {
    json.push_str("{\"type_name\": ");
    write_string(json, type_name);
    json.push_str(", \"fields\": [");
    for (i, field) in fields.iter().enumerate() {
        if i > 0 {
            json.push_str(", ");
        }
        json.push_str("{\"name\": ");
        write_string(json, &field.name);
        let _ = write!(
            json,
            ", \"type\": {{\"type_id\": {}, \"capacity\": {}, \"string_capacity\": {}, \
             \"nested_type_name\": ",
            field.type_id, field.capacity, field.string_capacity
        );
        write_string(json, field.nested.as_deref().unwrap_or(""));
        json.push_str("}}");
    }
    json.push_str("]}");
}

/// A JSON string as Python's `json.dumps(ensure_ascii=True)` writes it.
fn write_string(json: &mut String, text: &str) {
    json.push('"');
    for c in text.chars() {
        match c {
            '"' => json.push_str("\\\""),
            '\\' => json.push_str("\\\\"),
            '\n' => json.push_str("\\n"),
            c if c.is_ascii() && !c.is_ascii_control() => json.push(c),
            c => {
                let mut units = [0u16; 2];
                for unit in c.encode_utf16(&mut units) {
                    let _ = write!(json, "\\u{unit:04x}");
                }
            }
        }
    }
    json.push('"');
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::builtin_interfaces::Time;
    use crate::std_msgs::Header;

    #[test]
    fn the_hashed_text_of_time_is_rosidls() {
        // Written out by hand from REP 2011's description of the hashed form.
        let expected = "{\"type_description\": {\"type_name\": \"builtin_interfaces/msg/Time\", \
            \"fields\": [{\"name\": \"sec\", \"type\": {\"type_id\": 6, \"capacity\": 0, \
            \"string_capacity\": 0, \"nested_type_name\": \"\"}}, {\"name\": \"nanosec\", \
            \"type\": {\"type_id\": 7, \"capacity\": 0, \"string_capacity\": 0, \
            \"nested_type_name\": \"\"}}]}, \"referenced_type_descriptions\": []}";
        assert_eq!(
            hashed_json(Time::TYPE_NAME, Time::SCHEMA).unwrap(),
            expected
        );
    }

    #[test]
    fn a_header_refers_to_time() {
        let json = hashed_json(Header::TYPE_NAME, Header::SCHEMA).unwrap();
        assert!(json.contains(
            "{\"name\": \"stamp\", \"type\": {\"type_id\": 1, \"capacity\": 0, \
             \"string_capacity\": 0, \"nested_type_name\": \"builtin_interfaces/msg/Time\"}}"
        ));
        assert!(json.ends_with(
            "\"referenced_type_descriptions\": [{\"type_name\": \"builtin_interfaces/msg/Time\", \
             \"fields\": [{\"name\": \"sec\", \"type\": {\"type_id\": 6, \"capacity\": 0, \
             \"string_capacity\": 0, \"nested_type_name\": \"\"}}, {\"name\": \"nanosec\", \
             \"type\": {\"type_id\": 7, \"capacity\": 0, \"string_capacity\": 0, \
             \"nested_type_name\": \"\"}}]}]}"
        ));
        let hash = type_hash::<Header>();
        assert!(
            hash.starts_with(RIHS01_PREFIX) && hash.len() == 7 + 64,
            "{hash}"
        );
    }

    #[test]
    fn arrays_sequences_bounds_and_constants() {
        let schema = "uint8 RED=1\nfloat64[24] light  # lux\nstring<=8[<=3] tags\n\
                      bool[] flags\ngeometry_msgs/Point p\n\
                      ================================================================================\n\
                      MSG: geometry_msgs/Point\nfloat64 x\n";
        let json = hashed_json("x_msgs/msg/T", schema).unwrap();
        assert!(
            json.contains("{\"name\": \"light\", \"type\": {\"type_id\": 59, \"capacity\": 24,")
        );
        // Bounded string (21) in a bounded sequence (+96), 3 of at most 8 characters.
        assert!(json.contains(
            "{\"name\": \"tags\", \"type\": {\"type_id\": 117, \"capacity\": 3, \"string_capacity\": 8,"
        ));
        assert!(
            json.contains("{\"name\": \"flags\", \"type\": {\"type_id\": 159, \"capacity\": 0,")
        );
        assert!(json.contains("\"nested_type_name\": \"geometry_msgs/msg/Point\""));
        // Constants are left out.
        assert!(!json.contains("RED"));
        // A relative type name is in the definition's own package: x_msgs/msg/Point,
        // which this schema does not define.
        let relative = schema.replace("geometry_msgs/Point p", "Point p 0");
        assert_eq!(
            rihs01("x_msgs/msg/T", &relative),
            Err(TypeHashError::Missing {
                type_name: "x_msgs/msg/T".into(),
                missing: "x_msgs/msg/Point".into()
            })
        );
    }

    #[test]
    fn an_empty_type_gets_the_placeholder_member() {
        let json = hashed_json("x_msgs/msg/Empty", "# nothing\n").unwrap();
        assert!(json.contains(
            "\"name\": \"structure_needs_at_least_one_member\", \"type\": {\"type_id\": 3,"
        ));
    }

    #[test]
    fn malformed_lines_are_errors() {
        for schema in [
            "float64\n",
            "float64[x] a\n",
            "string<=[2] a\n",
            "float64[3 a\n",
        ] {
            assert!(
                matches!(
                    rihs01("x/msg/T", schema),
                    Err(TypeHashError::Malformed { .. })
                ),
                "{schema:?}"
            );
        }
    }
}
