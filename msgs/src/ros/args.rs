//! ROS 2 command-line arguments: `--ros-args -p name:=value -r __ns:=/x ...`.
//!
//! A ROS 2 process receives its own flags mixed with a ROS section, as `ros2 run`
//! and `ros2 launch` pass them:
//!
//! ```text
//! sim_node --mode lockstep --ros-args -p robots:=4 -r __ns:=/trial -r __node:=sim --
//! ```
//!
//! [`RosArgs::split`] separates the two. The program's own flags go to clap; each
//! parameter `-p name:=value` becomes the flag `--name=value` appended after them
//! ([`RosArgs::parameter_flags`]), so a parameter and a flag are one setting,
//! validated once by clap.

use std::ffi::OsString;

use super::RosError;

/// A parameter value as ROS 2 reads it on the command line (YAML scalar rules).
#[derive(Debug, Clone, PartialEq)]
pub enum ParamValue {
    /// `true` / `false`.
    Bool(bool),
    /// An integer, e.g. `4` or `-1`.
    Integer(i64),
    /// A real number, e.g. `0.5` or `1e3`.
    Double(f64),
    /// Anything else, e.g. `full` or `/tmp/a.mcap` (surrounding quotes removed).
    String(String),
}

impl ParamValue {
    /// Reads `text` as ROS 2 does a YAML scalar: bool, then integer, then real,
    /// else string.
    pub fn parse(text: &str) -> ParamValue {
        match text {
            "true" | "True" | "TRUE" => return ParamValue::Bool(true),
            "false" | "False" | "FALSE" => return ParamValue::Bool(false),
            _ => {}
        }
        if let Ok(integer) = text.parse::<i64>() {
            return ParamValue::Integer(integer);
        }
        let looks_numeric = text
            .chars()
            .all(|c| c.is_ascii_digit() || matches!(c, '.' | 'e' | 'E' | '+' | '-'));
        if looks_numeric && let Ok(real) = text.parse::<f64>() {
            return ParamValue::Double(real);
        }
        let unquoted = text
            .strip_prefix('"')
            .and_then(|t| t.strip_suffix('"'))
            .or_else(|| text.strip_prefix('\'').and_then(|t| t.strip_suffix('\'')))
            .unwrap_or(text);
        ParamValue::String(unquoted.to_owned())
    }

    /// The value as a command-line flag value (a real keeps every bit).
    pub fn to_flag_value(&self) -> String {
        match self {
            ParamValue::Bool(b) => b.to_string(),
            ParamValue::Integer(i) => i.to_string(),
            ParamValue::Double(d) => format!("{d:?}"),
            ParamValue::String(s) => s.clone(),
        }
    }
}

/// Severity threshold of `--log-level`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum LogLevel {
    /// Everything.
    Debug,
    /// Progress messages (the default).
    Info,
    /// Something unexpected, the node goes on.
    Warn,
    /// The node cannot do what was asked.
    Error,
    /// The node stops.
    Fatal,
}

impl LogLevel {
    /// Parses `debug`, `info`, `warn`, `error`, `fatal` (any case).
    pub fn parse(text: &str) -> Result<LogLevel, RosError> {
        match text.to_ascii_lowercase().as_str() {
            "debug" => Ok(LogLevel::Debug),
            "info" => Ok(LogLevel::Info),
            "warn" | "warning" => Ok(LogLevel::Warn),
            "error" => Ok(LogLevel::Error),
            "fatal" => Ok(LogLevel::Fatal),
            _ => Err(RosError::Arguments(format!("unknown log level `{text}`"))),
        }
    }
}

/// The ROS section of a command line, parsed.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RosArgs {
    /// `-r __node:=name` (or `__name`): the node's name.
    pub node_name: Option<String>,
    /// `-r __ns:=/ns`: the node's namespace.
    pub namespace: Option<String>,
    /// `-p name:=value`, in the order given.
    pub parameters: Vec<(String, ParamValue)>,
    /// `-r from:=to` topic remappings, in the order given.
    pub remappings: Vec<(String, String)>,
    /// `--log-level LEVEL`.
    pub log_level: Option<LogLevel>,
    /// `-e ENCLAVE` / `--enclave ENCLAVE`: the SROS2 enclave whose keystore
    /// directory the node's DDS Security uses (see [`super::security`]).
    pub enclave: Option<String>,
}

/// Parameters every ROS 2 launch may pass that our nodes have no use for.
const IGNORED_PARAMETERS: [&str; 1] = ["use_sim_time"];

impl RosArgs {
    /// Splits `args` (the whole command line, program name first) into the
    /// program's own arguments and the ROS sections (`--ros-args ... [--]`,
    /// possibly several).
    pub fn split<I, T>(args: I) -> Result<(Vec<OsString>, RosArgs), RosError>
    where
        I: IntoIterator<Item = T>,
        T: Into<OsString>,
    {
        let mut own = Vec::new();
        let mut ros = RosArgs::default();
        let mut args = args.into_iter().map(Into::into);
        while let Some(arg) = args.next() {
            if arg != "--ros-args" {
                own.push(arg);
                continue;
            }
            while let Some(arg) = args.next() {
                let arg = text(arg)?;
                match arg.as_str() {
                    "--" => break,
                    "--ros-args" => {}
                    "-p" | "--param" => ros.add_parameter(&text(value(&mut args, &arg)?)?)?,
                    "-r" | "--remap" => ros.add_remapping(&text(value(&mut args, &arg)?)?)?,
                    "--log-level" => {
                        let level = text(value(&mut args, &arg)?)?;
                        // `--log-level name:=level` sets one logger; we have one.
                        let level = level.rsplit(":=").next().unwrap_or_default();
                        ros.log_level = Some(LogLevel::parse(level)?);
                    }
                    "-e" | "--enclave" => ros.enclave = Some(text(value(&mut args, &arg)?)?),
                    "--enable-rosout-logs" | "--disable-stdout-logs" | "--enable-stdout-logs" => {}
                    other => {
                        return Err(RosError::Arguments(format!(
                            "unsupported ROS argument `{other}`"
                        )));
                    }
                }
            }
        }
        Ok((own, ros))
    }

    /// The parameters as clap flags: `-p real_time_factor:=2.0` is
    /// `--real-time-factor=2.0`, `-p json:=true` is `--json`, `-p json:=false`
    /// nothing.
    pub fn parameter_flags(&self) -> Vec<OsString> {
        let mut flags = Vec::new();
        for (name, value) in &self.parameters {
            let flag = format!("--{}", name.replace('_', "-"));
            match value {
                ParamValue::Bool(true) => flags.push(flag.into()),
                ParamValue::Bool(false) => {}
                // `--name=value`, so that a negative number is not read as a flag.
                other => flags.push(format!("{flag}={}", other.to_flag_value()).into()),
            }
        }
        flags
    }

    /// The program's own arguments followed by [`RosArgs::parameter_flags`]:
    /// what to hand to clap.
    pub fn clap_args(own: Vec<OsString>, ros: &RosArgs) -> Vec<OsString> {
        let mut all = own;
        all.extend(ros.parameter_flags());
        all
    }

    /// `topic` after the remappings (exact names; the last matching rule wins).
    pub fn remap<'a>(&'a self, topic: &'a str) -> &'a str {
        self.remappings
            .iter()
            .rev()
            .find(|(from, _)| from == topic)
            .map_or(topic, |(_, to)| to.as_str())
    }

    fn add_parameter(&mut self, rule: &str) -> Result<(), RosError> {
        let (name, value) = assignment(rule)?;
        if !IGNORED_PARAMETERS.contains(&name) {
            self.parameters
                .push((name.to_owned(), ParamValue::parse(value)));
        }
        Ok(())
    }

    fn add_remapping(&mut self, rule: &str) -> Result<(), RosError> {
        let (from, to) = assignment(rule)?;
        match from {
            "__node" | "__name" => self.node_name = Some(to.to_owned()),
            "__ns" => self.namespace = Some(to.to_owned()),
            _ => self.remappings.push((from.to_owned(), to.to_owned())),
        }
        Ok(())
    }
}

/// `name:=value` → (`name`, `value`).
fn assignment(rule: &str) -> Result<(&str, &str), RosError> {
    match rule.split_once(":=") {
        Some((name, value)) if !name.is_empty() => Ok((name, value)),
        _ => Err(RosError::Arguments(format!(
            "expected `name:=value`, got `{rule}`"
        ))),
    }
}

fn value(args: &mut impl Iterator<Item = OsString>, flag: &str) -> Result<OsString, RosError> {
    args.next()
        .ok_or_else(|| RosError::Arguments(format!("`{flag}` needs a value")))
}

fn text(arg: OsString) -> Result<String, RosError> {
    arg.into_string()
        .map_err(|arg| RosError::Arguments(format!("argument {arg:?} is not UTF-8")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn split(line: &str) -> (Vec<String>, RosArgs) {
        let (own, ros) = RosArgs::split(line.split_whitespace()).unwrap();
        let own = own.into_iter().map(|a| a.into_string().unwrap()).collect();
        (own, ros)
    }

    #[test]
    fn own_arguments_before_and_after_the_ros_section_stay_in_order() {
        let (own, ros) = split("sim --mode lockstep --ros-args -p robots:=4 -- --json");
        assert_eq!(own, ["sim", "--mode", "lockstep", "--json"]);
        assert_eq!(ros.parameters, [("robots".into(), ParamValue::Integer(4))]);
    }

    #[test]
    fn name_namespace_remap_and_log_level_are_read() {
        let (_, ros) = split(
            "c --ros-args -r __ns:=/footbot_1 -r __node:=brain -r sensors:=/x/s \
             --log-level warn --ros-args -r __name:=mind",
        );
        assert_eq!(ros.namespace.as_deref(), Some("/footbot_1"));
        // The later rule wins, as in rcl.
        assert_eq!(ros.node_name.as_deref(), Some("mind"));
        assert_eq!(ros.remap("sensors"), "/x/s");
        assert_eq!(ros.remap("cmd_wheels"), "cmd_wheels");
        assert_eq!(ros.log_level, Some(LogLevel::Warn));
        assert_eq!(ros.enclave, None);
    }

    #[test]
    fn the_enclave_is_read_in_both_spellings() {
        let (_, ros) = split("c --ros-args --enclave /trial/sim");
        assert_eq!(ros.enclave.as_deref(), Some("/trial/sim"));
        let (_, ros) = split("c --ros-args -e /a -e /footbot_0/controller");
        assert_eq!(ros.enclave.as_deref(), Some("/footbot_0/controller"));
        assert!(RosArgs::split("c --ros-args --enclave".split_whitespace()).is_err());
    }

    #[test]
    fn parameters_become_flags() {
        let (own, ros) = split(
            "sim --ros-args -p real_time_factor:=2.0 -p json:=true -p quiet:=false \
             -p behaviour:=full -p use_sim_time:=true",
        );
        let all: Vec<String> = RosArgs::clap_args(own.into_iter().map(Into::into).collect(), &ros)
            .into_iter()
            .map(|a| a.into_string().unwrap())
            .collect();
        assert_eq!(
            all,
            [
                "sim",
                "--real-time-factor=2.0",
                "--json",
                "--behaviour=full"
            ]
        );
    }

    #[test]
    fn values_follow_yaml_scalar_rules() {
        assert_eq!(ParamValue::parse("True"), ParamValue::Bool(true));
        assert_eq!(ParamValue::parse("-3"), ParamValue::Integer(-3));
        assert_eq!(ParamValue::parse("1e3"), ParamValue::Double(1000.0));
        assert_eq!(ParamValue::parse("'x y'"), ParamValue::String("x y".into()));
        // `inf`-like words are strings for us: only digits, signs, dots and exponents
        // make a number.
        assert_eq!(ParamValue::parse("info"), ParamValue::String("info".into()));
    }

    #[test]
    fn malformed_ros_arguments_are_errors() {
        for line in [
            "x --ros-args -p robots",
            "x --ros-args -p",
            "x --ros-args --params-file a.yaml",
            "x --ros-args --log-level loud",
            "x --ros-args -r :=y",
        ] {
            assert!(RosArgs::split(line.split_whitespace()).is_err(), "{line}");
        }
    }

    proptest! {
        #[test]
        fn a_real_parameter_keeps_every_bit(x in proptest::num::f64::NORMAL) {
            let value = ParamValue::parse(&ParamValue::Double(x).to_flag_value());
            prop_assert_eq!(value, ParamValue::Double(x));
        }

        #[test]
        fn without_ros_section_arguments_pass_unchanged(
            args in proptest::collection::vec("[a-z-]{1,8}", 0..6)
        ) {
            let (own, ros) = RosArgs::split(args.clone()).unwrap();
            let own: Vec<String> = own.into_iter().map(|a| a.into_string().unwrap()).collect();
            prop_assert_eq!(own, args);
            prop_assert_eq!(ros, RosArgs::default());
        }
    }
}
