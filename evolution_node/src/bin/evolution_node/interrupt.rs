//! SIGINT (Ctrl-C), SIGTERM and SIGUSR1 for the experiment commands: never a
//! silent death. Every write of the library is atomic or journalled, so a signal
//! can end the process at once without tearing a file; what it must add is what
//! was kept and the command that goes on.
//!
//! - While runs evolve, the first signal stops every run after its current
//!   generation, checkpointed (SIGUSR1 is Slurm's warning before a time limit or
//!   preemption); `evolve` then exits with [`crate::cli::Stopped`]. A second
//!   SIGINT or SIGTERM ends the process at once (the runs resume from their last
//!   checkpoint).
//! - Otherwise a signal ends the process at once with the shell's code for death
//!   by it (128 + its number), after saying what the interrupted phase keeps
//!   ([`Interrupts::phase`]) and the command line to run again.
//!
//! The bag commands are not covered here: `bag play` and `bag record` stop on a
//! signal as their normal end, through the DDS node's own handling.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

use anyhow::{Context, Result};
use signal_hook::consts::{SIGINT, SIGTERM, SIGUSR1};
use signal_hook::iterator::Signals;

/// The signal state of one command.
#[derive(Clone)]
pub struct Interrupts {
    /// Set by the first signal while evolving: stop after the current generation.
    stop: Arc<AtomicBool>,
    evolving: Arc<AtomicBool>,
    /// What the current phase keeps if the process ends now, and how to go on.
    phase: Arc<Mutex<String>>,
}

impl Interrupts {
    /// Installs the handlers, for the rest of the process; `phase` says what is
    /// kept until [`Interrupts::phase`] says otherwise.
    pub fn install(phase: impl Into<String>) -> Result<Self> {
        let interrupts = Self {
            stop: Arc::new(AtomicBool::new(false)),
            evolving: Arc::new(AtomicBool::new(false)),
            phase: Arc::new(Mutex::new(phase.into())),
        };
        let mut signals = Signals::new([SIGINT, SIGTERM, SIGUSR1])
            .context("cannot install the signal handlers")?;
        let handler = interrupts.clone();
        std::thread::Builder::new()
            .name("signals".into())
            .spawn(move || {
                for signal in signals.forever() {
                    handler.on(signal);
                }
            })
            .context("cannot start the signal thread")?;
        Ok(interrupts)
    }

    /// From now on, a signal ends the process at once after saying `kept`: what
    /// the phase under way leaves on disk and how to go on.
    pub fn phase(&self, kept: impl Into<String>) {
        *self.phase.lock().unwrap_or_else(|e| e.into_inner()) = kept.into();
    }

    /// From now on until [`Interrupts::evolved`], the first signal stops the runs
    /// at their next generation boundary (see [`Interrupts::stop_flag`]).
    pub fn evolving(&self) {
        self.evolving.store(true, Ordering::SeqCst);
    }

    /// Evolution is over: signals end the process at once again.
    pub fn evolved(&self) {
        self.evolving.store(false, Ordering::SeqCst);
    }

    /// The flag the runs check after each generation.
    pub fn stop_flag(&self) -> &Arc<AtomicBool> {
        &self.stop
    }

    fn on(&self, signal: i32) {
        let name = match signal {
            SIGINT => "SIGINT (Ctrl-C)",
            SIGTERM => "SIGTERM",
            _ => "SIGUSR1",
        };
        if self.evolving.load(Ordering::SeqCst) {
            let first = !self.stop.swap(true, Ordering::SeqCst);
            if first {
                eprintln!(
                    "evolution_node: {name}: stopping every run after its current generation, \
                     checkpointed (a second Ctrl-C or SIGTERM stops at once)"
                );
                return;
            }
            if signal == SIGUSR1 {
                return;
            }
        }
        let kept = self.phase.lock().unwrap_or_else(|e| e.into_inner()).clone();
        eprintln!("evolution_node: stopped by {name}. {kept}");
        std::process::exit(128 + signal);
    }
}

/// This process's command line, quoted for a POSIX shell, with the flag `with`
/// added if it is not there (`--resume`, `--missing`): the command that goes on.
pub fn again(with: Option<&str>) -> String {
    let mut args: Vec<String> = std::env::args().collect();
    if let Some(flag) = with
        && !args.iter().any(|a| a == flag)
    {
        args.push(flag.into());
    }
    args.iter().map(|a| quoted(a)).collect::<Vec<_>>().join(" ")
}

/// `arg` quoted for a POSIX shell, if it needs quoting.
pub fn quoted(arg: &str) -> String {
    let plain = !arg.is_empty()
        && arg
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c));
    if plain {
        arg.to_owned()
    } else {
        format!("'{}'", arg.replace('\'', r"'\''"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arguments_are_quoted_for_a_shell_only_when_they_need_it() {
        assert_eq!(quoted("experiments/small.toml"), "experiments/small.toml");
        assert_eq!(quoted("ea.population=96"), "ea.population=96");
        assert_eq!(quoted("my runs/x.toml"), "'my runs/x.toml'");
        assert_eq!(quoted("it's"), r"'it'\''s'");
        assert_eq!(quoted(""), "''");
    }
}
