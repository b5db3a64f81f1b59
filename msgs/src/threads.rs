//! Thread counts asked for on the command line (`--threads N` of `evolution_node`
//! and of a `sim_node --worker`), capped at a sane multiple of the cores.
//!
//! Episodes are CPU-bound: threads beyond the cores only share them. A count far
//! beyond (`--threads 100000`) spent 20 s spawning threads, silently, before any
//! work. So a count above [`THREADS_PER_CORE`] × the available cores is lowered to
//! that, and the caller says so.

/// Threads per available core a thread pool may have at most: room for
/// oversubscription (a core's worth of I/O waits, hyper-threads the count misses)
/// without thousands of idle threads.
pub const THREADS_PER_CORE: usize = 4;

/// A thread count as it will be used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ThreadCount {
    /// The threads to start.
    pub threads: usize,
    /// The count asked for, if it was lowered to `threads`.
    pub lowered_from: Option<usize>,
}

impl ThreadCount {
    /// `requested` threads on a machine of `cores` cores: at most
    /// [`THREADS_PER_CORE`] × `cores` (and at least 1).
    pub fn capped(requested: usize, cores: usize) -> Self {
        let most = THREADS_PER_CORE * cores.max(1);
        if requested > most {
            Self {
                threads: most,
                lowered_from: Some(requested),
            }
        } else {
            Self {
                threads: requested.max(1),
                lowered_from: None,
            }
        }
    }

    /// `requested` threads on this machine ([`std::thread::available_parallelism`],
    /// 1 if unknown).
    pub fn for_this_machine(requested: usize) -> Self {
        let cores = std::thread::available_parallelism().map_or(1, usize::from);
        Self::capped(requested, cores)
    }

    /// The warning to print when the count was lowered, or `None`.
    pub fn warning(&self) -> Option<String> {
        self.lowered_from.map(|asked| {
            format!(
                "--threads {asked} is more than {THREADS_PER_CORE} threads per core: using {} ({} cores here; episodes are CPU-bound, more threads only share them)",
                self.threads,
                self.threads / THREADS_PER_CORE
            )
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_count_above_four_per_core_is_lowered_and_said() {
        let lowered = ThreadCount::capped(100_000, 2);
        assert_eq!(
            lowered,
            ThreadCount {
                threads: 8,
                lowered_from: Some(100_000)
            }
        );
        assert_eq!(
            lowered.warning().unwrap(),
            "--threads 100000 is more than 4 threads per core: using 8 (2 cores here; episodes are CPU-bound, more threads only share them)"
        );
        let kept = ThreadCount::capped(8, 2);
        assert_eq!((kept.threads, kept.warning()), (8, None));
        assert_eq!(ThreadCount::capped(0, 2).threads, 1);
        assert_eq!(
            ThreadCount::for_this_machine(usize::MAX).lowered_from,
            Some(usize::MAX)
        );
    }
}
