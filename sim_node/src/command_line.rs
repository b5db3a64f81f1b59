//! `sim_node`'s command line: one parser for the node's two jobs, chosen by
//! `--mode` — serving a trial over DDS (`lockstep`, the default, or
//! `free-run`), or evaluating the episodes of distributed evolution as a
//! simulation worker (`worker`; `--worker` says the same).
//!
//! The ROS section (`--ros-args ...`) is split off first
//! ([`RosArgs::split`](msgs::ros::RosArgs::split)); its parameters come back as
//! flags ([`RosArgs::clap_args`](msgs::ros::RosArgs::clap_args)), so
//! `-p mode:=worker` is `--mode=worker`.

use std::ffi::OsString;

use clap::error::ErrorKind;
use clap::parser::ValueSource;
use clap::{Args, CommandFactory, FromArgMatches, Parser, ValueEnum};

use crate::node::{Mode, SimArgs};
use crate::worker::WorkerArgs;

/// `sim_node --help`'s description of the modes.
const LONG_ABOUT: &str = "\
The foraging simulator as a ROS 2 node, in one of two modes (--mode):

  a trial (lockstep, the default, or free-run): serves one episode over DDS to one
  controller_node per robot, then prints the deliveries (--json: one JSON line) and
  exits non-zero if the episode could not be completed;

  a worker (worker, or --worker): a simulation worker of distributed evolution; it
  evaluates the batches of episodes that `evolution_node evolve --workers dds`
  addresses to it, until SIGINT or SIGTERM.

Every flag can also be given as a ROS parameter after --ros-args:
`-p real_time_factor:=2.0` is `--real-time-factor=2.0`, `-p mode:=worker` is
`--mode worker`.";

/// The command line of `sim_node` (flags and `-p` parameters alike).
#[derive(Debug, Clone, Parser)]
#[command(
    name = "sim_node",
    version = msgs::SOFTWARE_VERSION,
    about = "The foraging simulator as a ROS 2 node: one trial, or a simulation worker of distributed evolution",
    long_about = LONG_ABOUT
)]
pub struct SimNodeArgs {
    /// What the node does.
    #[arg(long, value_enum, default_value_t = NodeMode::Lockstep)]
    pub mode: NodeMode,
    /// Run as a simulation worker: the same as `--mode worker`.
    #[arg(long)]
    pub worker: bool,
    /// The flags of a trial.
    #[command(flatten, next_help_heading = "Trial (--mode lockstep, free-run)")]
    pub trial: SimArgs,
    /// The flags of a worker.
    #[command(flatten, next_help_heading = "Worker (--mode worker)")]
    pub worker_flags: WorkerArgs,
}

/// What `sim_node` does (`--mode`): a trial paced as [`Mode`] says, or a worker.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum NodeMode {
    /// A trial; each tick waits for every robot's command stamped with that tick's
    /// time: the in-process episode, bit for bit.
    Lockstep,
    /// A trial at --real-time-factor × real time with each robot's latest
    /// command, as a robot's hardware would.
    FreeRun,
    /// A simulation worker of distributed evolution.
    Worker,
}

/// What the command line asks `sim_node` to do.
#[derive(Debug, Clone)]
pub enum Role {
    /// Serve one trial, paced by `mode`.
    Trial {
        /// The pacing.
        mode: Mode,
        /// The trial's flags (validated by [`SimArgs::validate`]).
        args: SimArgs,
    },
    /// Serve as a worker.
    Worker(WorkerArgs),
}

impl SimNodeArgs {
    /// What `args` (the program's name, its own flags and the ROS parameters'
    /// flags, as [`RosArgs::clap_args`](msgs::ros::RosArgs::clap_args) gives
    /// them) ask for. A flag of the other mode's, or `--worker` beside a trial's
    /// `--mode`, is a usage error, as clap reports a bad flag.
    pub fn role_from<I, T>(args: I) -> Result<Role, clap::Error>
    where
        I: IntoIterator<Item = T>,
        T: Into<OsString> + Clone,
    {
        let mut command = Self::command();
        let matches = command.try_get_matches_from_mut(args)?;
        let parsed = Self::from_arg_matches(&matches).map_err(|e| e.format(&mut command))?;
        let given = |id: &str| matches.value_source(id) == Some(ValueSource::CommandLine);
        let mode = match (parsed.worker, parsed.mode) {
            (true, mode) if mode != NodeMode::Worker && given("mode") => {
                return Err(command.error(
                    ErrorKind::ArgumentConflict,
                    format!(
                        "--worker asks for a worker, --mode {} for a trial",
                        mode.name()
                    ),
                ));
            }
            (true, _) => NodeMode::Worker,
            (false, mode) => mode,
        };
        let (foreign, only_for) = match mode {
            NodeMode::Worker => (flags_of::<SimArgs>(), "a trial (--mode lockstep, free-run)"),
            _ => (flags_of::<WorkerArgs>(), "a worker (--mode worker)"),
        };
        if let Some((_, flag)) = foreign.iter().find(|(id, _)| given(id)) {
            return Err(command.error(
                ErrorKind::ArgumentConflict,
                format!(
                    "the argument '--{flag}' is for {only_for}, not --mode {}",
                    mode.name()
                ),
            ));
        }
        Ok(match mode {
            NodeMode::Lockstep => Role::Trial {
                mode: Mode::Lockstep,
                args: parsed.trial,
            },
            NodeMode::FreeRun => Role::Trial {
                mode: Mode::FreeRun,
                args: parsed.trial,
            },
            NodeMode::Worker => Role::Worker(parsed.worker_flags),
        })
    }
}

impl NodeMode {
    /// The mode as `--mode` spells it.
    pub fn name(self) -> String {
        self.to_possible_value()
            .map_or_else(String::new, |value| value.get_name().to_owned())
    }
}

/// The ids and long names of the flags of `A`.
fn flags_of<A: Args>() -> Vec<(String, String)> {
    A::augment_args(clap::Command::new("flags"))
        .get_arguments()
        .map(|arg| {
            let id = arg.get_id().to_string();
            let long = arg.get_long().map_or_else(|| id.clone(), str::to_owned);
            (id, long)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use msgs::ros::RosArgs;

    fn role(line: &str) -> Result<Role, clap::Error> {
        SimNodeArgs::role_from(line.split_whitespace())
    }

    fn is_worker(line: &str) -> bool {
        matches!(role(line).unwrap(), Role::Worker(_))
    }

    fn trial_mode(line: &str) -> Mode {
        match role(line).unwrap() {
            Role::Trial { mode, .. } => mode,
            Role::Worker(_) => panic!("{line}: a worker, not a trial"),
        }
    }

    #[test]
    fn a_trial_in_lockstep_is_the_default() {
        assert_eq!(trial_mode("sim_node"), Mode::Lockstep);
        assert_eq!(trial_mode("sim_node --robots 4 --json"), Mode::Lockstep);
        assert_eq!(trial_mode("sim_node --mode lockstep"), Mode::Lockstep);
        assert_eq!(trial_mode("sim_node --mode free-run"), Mode::FreeRun);
        assert_eq!(trial_mode("sim_node --mode=free-run"), Mode::FreeRun);
    }

    #[test]
    fn worker_mode_is_asked_by_flag_or_by_mode() {
        assert!(is_worker("sim_node --worker"));
        assert!(is_worker("sim_node --mode worker"));
        assert!(is_worker("sim_node --mode=worker"));
        assert!(is_worker("sim_node --worker --mode worker"));
        // A worker's name is not a mode.
        assert_eq!(trial_mode("sim_node --robots 3"), Mode::Lockstep);
        assert!(role("sim_node --name worker").is_err());
    }

    #[test]
    fn the_worker_flags_reach_the_worker() {
        let Role::Worker(flags) = role("sim_node --worker --name w3 --threads 2").unwrap() else {
            panic!("not a worker");
        };
        let options = flags.into_options(RosArgs::default());
        assert_eq!((options.name.as_str(), options.threads), ("w3", 2));
    }

    #[test]
    fn ros_parameters_choose_the_mode_and_set_the_options() {
        let (own, ros) = RosArgs::split([
            "sim_node",
            "--ros-args",
            "-p",
            "mode:=worker",
            "-p",
            "name:=w7",
            "-p",
            "threads:=3",
        ])
        .unwrap();
        let Role::Worker(flags) = SimNodeArgs::role_from(RosArgs::clap_args(own, &ros)).unwrap()
        else {
            panic!("not a worker");
        };
        let options = flags.into_options(ros);
        assert_eq!((options.name.as_str(), options.threads), ("w7", 3));
        let (own, ros) =
            RosArgs::split(["sim_node", "--ros-args", "-p", "mode:=free-run"]).unwrap();
        let role = SimNodeArgs::role_from(RosArgs::clap_args(own, &ros)).unwrap();
        assert!(matches!(
            role,
            Role::Trial {
                mode: Mode::FreeRun,
                ..
            }
        ));
    }

    #[test]
    fn a_bad_mode_is_a_clap_error_naming_the_modes() {
        let error = role("sim_node --mode sideways").unwrap_err();
        assert_eq!(error.kind(), ErrorKind::InvalidValue);
        let text = error.to_string();
        assert!(text.contains("sideways"), "{text}");
        assert!(text.contains("lockstep, free-run, worker"), "{text}");
    }

    #[test]
    fn flags_of_the_other_mode_are_usage_errors() {
        for (line, flag) in [
            ("sim_node --worker --robots 4", "--robots"),
            ("sim_node --mode worker --json", "--json"),
            ("sim_node --threads 2", "--threads"),
            ("sim_node --mode free-run --name w1", "--name"),
        ] {
            let error = role(line).unwrap_err();
            assert_eq!(error.kind(), ErrorKind::ArgumentConflict, "{line}");
            assert!(error.to_string().contains(flag), "{line}: {error}");
        }
        let error = role("sim_node --worker --mode free-run").unwrap_err();
        assert_eq!(error.kind(), ErrorKind::ArgumentConflict);
        assert!(error.to_string().contains("--mode free-run"), "{error}");
    }

    #[test]
    fn the_help_explains_both_modes() {
        let help = SimNodeArgs::command().render_long_help().to_string();
        for words in [
            "--mode",
            "lockstep",
            "free-run",
            "worker",
            "--worker",
            "Trial (--mode lockstep, free-run)",
            "Worker (--mode worker)",
            "--robots",
            "--threads",
            "--ros-args",
        ] {
            assert!(help.contains(words), "no {words:?} in\n{help}");
        }
    }
}
