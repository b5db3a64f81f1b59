//! Command-line overrides, `--set key.path=value`, applied to the TOML tree of an
//! experiment file before it is validated.

use std::fmt;
use std::str::FromStr;

use thiserror::Error;
use toml::{Table, Value};

/// One `key.path=value` override. The value is read as a TOML value (`48`, `0.3`,
/// `true`, `[2, 4]`, `"text"`); anything that is not one is taken as a bare string.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    path: Vec<String>,
    value: Value,
}

/// A malformed override.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum OverrideError {
    /// No `=` between key and value.
    #[error("override `{0}` is not of the form key.path=value")]
    MissingEquals(String),
    /// An empty key segment or one with characters a bare TOML key cannot hold.
    #[error(
        "override `{0}` has an invalid key (segments of letters, digits, `_` and `-`, joined by `.`)"
    )]
    InvalidKey(String),
    /// The path runs through a value that is not a table.
    #[error("override key `{key}`: `{parent}` is not a table")]
    NotATable {
        /// The override's whole key.
        key: String,
        /// The part of it that names a non-table value.
        parent: String,
    },
}

impl Override {
    /// The dotted key, e.g. `ea.population`.
    pub fn key(&self) -> String {
        self.path.join(".")
    }

    /// The value that will be set.
    pub fn value(&self) -> &Value {
        &self.value
    }

    /// Sets the value in `tree`, creating missing tables along the path. Whether the
    /// key is a field of the experiment is decided when the tree is deserialised.
    pub(super) fn apply(&self, tree: &mut Table) -> Result<(), OverrideError> {
        let (last, parents) = self
            .path
            .split_last()
            .expect("a key has one segment at least");
        let mut table = tree;
        for (depth, segment) in parents.iter().enumerate() {
            let entry = table
                .entry(segment.clone())
                .or_insert_with(|| Value::Table(Table::new()));
            table = match entry {
                Value::Table(inner) => inner,
                _ => {
                    return Err(OverrideError::NotATable {
                        key: self.key(),
                        parent: self.path[..=depth].join("."),
                    });
                }
            };
        }
        table.insert(last.clone(), self.value.clone());
        Ok(())
    }
}

impl FromStr for Override {
    type Err = OverrideError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let (key, raw_value) = text
            .split_once('=')
            .ok_or_else(|| OverrideError::MissingEquals(text.to_owned()))?;
        let bare = |s: &str| {
            !s.is_empty()
                && s.chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        };
        let path: Vec<String> = key.trim().split('.').map(str::to_owned).collect();
        if !path.iter().all(|segment| bare(segment)) {
            return Err(OverrideError::InvalidKey(text.to_owned()));
        }
        Ok(Self {
            path,
            value: parse_value(raw_value.trim()),
        })
    }
}

impl fmt::Display for Override {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}={}", self.key(), self.value)
    }
}

/// `text` as a TOML value if it is one, else as a string.
fn parse_value(text: &str) -> Value {
    match toml::from_str::<Table>(&format!("value = {text}")) {
        Ok(mut table) if table.len() == 1 => table.remove("value").expect("the one key"),
        _ => Value::String(text.to_owned()),
    }
}

/// A key of an experiment file that holds a number, or a list of numbers.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NumericKey {
    /// Its dotted path, as `--set` takes it (`ea.population`).
    pub key: String,
    /// Whether it holds a list (`post_evaluation.budgets`).
    pub list: bool,
}

/// Every key of the TOML document `resolved` (an experiment with its defaults written
/// out, [`Experiment::to_toml_string`](super::Experiment::to_toml_string)) that holds a
/// number or a list of numbers: what a `--set` can give any number to, for tests
/// and fuzzing of the readers' ranges.
pub fn numeric_keys(resolved: &Table) -> Vec<NumericKey> {
    fn walk(prefix: &str, table: &Table, out: &mut Vec<NumericKey>) {
        for (name, value) in table {
            let key = match prefix {
                "" => name.clone(),
                _ => format!("{prefix}.{name}"),
            };
            let number = |v: &Value| matches!(v, Value::Integer(_) | Value::Float(_));
            match value {
                Value::Table(inner) => walk(&key, inner, out),
                Value::Array(items) if items.iter().all(number) => {
                    out.push(NumericKey { key, list: true })
                }
                v if number(v) => out.push(NumericKey { key, list: false }),
                _ => {}
            }
        }
    }
    let mut out = Vec::new();
    walk("", resolved, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(text: &str) -> Override {
        text.parse().unwrap()
    }

    #[test]
    fn values_are_read_as_toml() {
        assert_eq!(set("ea.population=48").value(), &Value::Integer(48));
        assert_eq!(set("ea.mutation_sigma=0.5").value(), &Value::Float(0.5));
        assert_eq!(set("x=-1").value(), &Value::Integer(-1));
        assert_eq!(
            set("post_evaluation.team_sizes=[2, 4]").value(),
            &Value::Array(vec![Value::Integer(2), Value::Integer(4)])
        );
        assert_eq!(set("name=\"a b\"").value(), &Value::String("a b".into()));
        assert_eq!(
            set("output_dir=runs/x").value(),
            &Value::String("runs/x".into())
        );
        assert_eq!(set("name=").value(), &Value::String(String::new()));
        // A value smuggling a second key is not TOML for one value: kept as text.
        assert_eq!(set("a=1\nb = 2").value(), &Value::String("1\nb = 2".into()));
        assert_eq!(set(" runs = 3 ").key(), "runs");
    }

    #[test]
    fn malformed_overrides_are_refused() {
        assert_eq!(
            "runs".parse::<Override>(),
            Err(OverrideError::MissingEquals("runs".into()))
        );
        for bad in ["=3", "ea..population=3", "ea.pop ulation=3", ".runs=3"] {
            assert_eq!(
                bad.parse::<Override>(),
                Err(OverrideError::InvalidKey(bad.into()))
            );
        }
    }

    #[test]
    fn apply_replaces_and_creates() {
        let mut tree: Table = toml::from_str("runs = 5\n[ea]\npopulation = 96\n").unwrap();
        set("runs=3").apply(&mut tree).unwrap();
        set("ea.population=48").apply(&mut tree).unwrap();
        set("simulation.substeps_per_tick=5")
            .apply(&mut tree)
            .unwrap();
        let expected: Table = toml::from_str(
            "runs = 3\n[ea]\npopulation = 48\n[simulation]\nsubsteps_per_tick = 5\n",
        )
        .unwrap();
        assert_eq!(tree, expected);
    }

    #[test]
    fn apply_through_a_value_is_an_error_naming_it() {
        let mut tree: Table = toml::from_str("runs = 5\n").unwrap();
        assert_eq!(
            set("runs.count=3").apply(&mut tree),
            Err(OverrideError::NotATable {
                key: "runs.count".into(),
                parent: "runs".into()
            })
        );
    }
}
