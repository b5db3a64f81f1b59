//! A test hook for crash tests: the process kills itself with SIGKILL at a named write
//! point, as `kill -9` would at the worst moment.
//!
//! `FORAGING_KILL_AT=<point>:<n>` arms it: the n-th arrival (counted from 1, over the
//! whole process) at the write point named `<point>` kills the process. Write points
//! are named `<stage>@<file name>`; [`write_atomically`](crate::atomic_file::write_atomically)
//! has `temp-half`, `before-rename` and `after-rename`, the evolution journal
//! `line-half` and `after-line` (e.g. `FORAGING_KILL_AT=line-half@generations.jsonl:3`).
//! Unset (always, outside tests), a write point costs one look at a cached value.
//! The variable is read once, at the first write point.

use std::ffi::OsStr;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU64, Ordering};

/// The environment variable that arms the hook.
pub const KILL_AT_VARIABLE: &str = "FORAGING_KILL_AT";

/// The armed write point: a stage of a write of a file, and the arrival to kill at.
#[derive(Debug, PartialEq, Eq)]
struct Armed {
    stage: String,
    file: String,
    arrival: u64,
}

/// The armed point, read once from the environment.
fn armed() -> Option<&'static Armed> {
    static ARMED: OnceLock<Option<Armed>> = OnceLock::new();
    ARMED
        .get_or_init(|| parse(&std::env::var(KILL_AT_VARIABLE).ok()?))
        .as_ref()
}

/// `<stage>@<file>:<n>` with n ≥ 1, or nothing.
fn parse(value: &str) -> Option<Armed> {
    let (point, n) = value.rsplit_once(':')?;
    let (stage, file) = point.split_once('@')?;
    let arrival: u64 = n.parse().ok().filter(|&n| n >= 1)?;
    Some(Armed {
        stage: stage.to_owned(),
        file: file.to_owned(),
        arrival,
    })
}

/// Counts an arrival at the write point `stage@file` (`file` a file name, e.g.
/// `checkpoint.json`); true if it is the armed one, and the caller must then do its
/// partial write and [`kill`] the process.
pub fn arrived(stage: &str, file: &OsStr) -> bool {
    static ARRIVALS: AtomicU64 = AtomicU64::new(0);
    match armed() {
        Some(armed) if armed.stage == stage && file == armed.file.as_str() => {
            ARRIVALS.fetch_add(1, Ordering::SeqCst) + 1 == armed.arrival
        }
        _ => false,
    }
}

/// Kills the process at the write point `stage@file` if this arrival is the armed one.
pub fn reached(stage: &str, file: &OsStr) {
    if arrived(stage, file) {
        kill();
    }
}

/// Kills the process with SIGKILL: no destructor, no flush, no exit handler runs.
pub fn kill() -> ! {
    eprintln!("{KILL_AT_VARIABLE}: killing the process");
    // SAFETY: raise has no memory-safety preconditions.
    unsafe {
        libc::raise(libc::SIGKILL);
    }
    unreachable!("SIGKILL cannot be caught");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_variable_names_a_stage_a_file_and_an_arrival() {
        let armed = |stage: &str, file: &str, arrival| {
            Some(Armed {
                stage: stage.to_owned(),
                file: file.to_owned(),
                arrival,
            })
        };
        assert_eq!(
            parse("before-rename@checkpoint.json:3"),
            armed("before-rename", "checkpoint.json", 3)
        );
        assert_eq!(parse("a@b:c.json:12"), armed("a", "b:c.json", 12));
        for bad in ["", "x", "x@y", "x@y:", "x@y:0", "x@y:-1", "x@y:z", "x:1"] {
            assert_eq!(parse(bad), None, "{bad}");
        }
    }

    #[test]
    fn unarmed_points_never_kill() {
        // The test process has no FORAGING_KILL_AT (the test would die otherwise).
        assert!(std::env::var(KILL_AT_VARIABLE).is_err());
        for _ in 0..3 {
            assert!(!arrived("before-rename", OsStr::new("x")));
        }
    }
}
