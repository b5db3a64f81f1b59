//! [`Task`]: the foraging task an episode's objects follow, as command lines name it.

use clap::ValueEnum;
use controller::Behaviour;

/// The task (scenario) an episode runs: where objects start and where they are
/// delivered (MODEL.md §7). The full task is the one a generalist is evolved on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Task {
    /// The full foraging task, source → target (a generalist's evolution,
    /// post-evaluation of generalists and of specialist teams); also
    /// `generalist`.
    #[value(alias = "generalist")]
    Full,
    /// The dropper's subtask, source → cache.
    Dropper,
    /// The collector's subtask, cache → target.
    Collector,
}

impl Task {
    /// The behaviour whose evolution scenario this task is (what
    /// [`Scenario::new`](super::Scenario::new) takes).
    pub const fn behaviour(self) -> Behaviour {
        match self {
            Task::Full => Behaviour::Generalist,
            Task::Dropper => Behaviour::Dropper,
            Task::Collector => Behaviour::Collector,
        }
    }

    /// The task's name on the command line (`full`, `dropper`, `collector`).
    pub const fn name(self) -> &'static str {
        match self {
            Task::Full => "full",
            Task::Dropper => "dropper",
            Task::Collector => "collector",
        }
    }

    /// The task `behaviour` is evolved on.
    pub const fn of(behaviour: Behaviour) -> Task {
        match behaviour {
            Behaviour::Generalist => Task::Full,
            Behaviour::Dropper => Task::Dropper,
            Behaviour::Collector => Task::Collector,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generalist_names_the_full_task() {
        assert_eq!(Task::from_str("generalist", false), Ok(Task::Full));
        assert_eq!(Task::from_str("full", false), Ok(Task::Full));
        for behaviour in Behaviour::ALL {
            assert_eq!(Task::of(behaviour).behaviour(), behaviour);
        }
        for task in [Task::Full, Task::Dropper, Task::Collector] {
            assert_eq!(Task::from_str(task.name(), false), Ok(task));
        }
    }
}
