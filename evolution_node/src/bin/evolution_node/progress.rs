//! The progress bars: one per evolutionary run (generation/total, best fitness,
//! evaluations per second, ETA), and one counting a post-evaluation's trials.

use std::collections::HashMap;
use std::sync::Mutex;
use std::time::Instant;

use evolution::ea::GenerationRecord;
use evolution::experiment::EvolutionRun;
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use postevaluation::TrialProgress;
use runs::runner::{Progress, RunOutcome};

/// The bars of an experiment's runs (drawn on stderr when it is a terminal).
pub struct Bars {
    multi: MultiProgress,
    bars: HashMap<String, Bar>,
    population: u32,
}

struct Bar {
    bar: ProgressBar,
    /// When this session's first generation of the run began, and generations done before it.
    since: Mutex<Option<(Instant, u64)>>,
}

fn key(run: &EvolutionRun) -> String {
    run.identity.key.dir_name()
}

impl Bars {
    /// A hidden bar per run, shown when the run starts.
    pub fn new(runs: &[EvolutionRun], population: u32) -> Self {
        let multi = MultiProgress::new();
        let style =
            ProgressStyle::with_template("{prefix:>22} [{bar:30}] {pos}/{len} {msg} ETA {eta}")
                .expect("a valid template")
                .progress_chars("=> ");
        let bars = runs
            .iter()
            .map(|run| {
                let bar = ProgressBar::hidden()
                    .with_style(style.clone())
                    .with_prefix(key(run));
                bar.set_length(u64::from(run.generations));
                (
                    key(run),
                    Bar {
                        bar,
                        since: Mutex::new(None),
                    },
                )
            })
            .collect();
        Self {
            multi,
            bars,
            population,
        }
    }

    /// Prints a line above the bars.
    pub fn note(&self, text: &str) {
        if self.multi.is_hidden() {
            eprintln!("{text}");
        } else {
            let _ = self.multi.println(text);
        }
    }
}

impl Progress for Bars {
    fn started(&self, run: &EvolutionRun, evaluated: u32) {
        let bar = &self.bars[&key(run)];
        bar.bar.set_position(u64::from(evaluated));
        bar.bar.reset_eta();
        *bar.since.lock().expect("no panic while locked") =
            Some((Instant::now(), u64::from(evaluated)));
        self.multi.add(bar.bar.clone());
        if evaluated > 0 {
            self.note(&format!(
                "{}: resumed after generation {evaluated}",
                key(run)
            ));
        }
    }

    fn generation(&self, run: &EvolutionRun, stats: &GenerationRecord) {
        let bar = &self.bars[&key(run)];
        let position = u64::from(stats.generation);
        let rate = bar
            .since
            .lock()
            .expect("no panic while locked")
            .map(|(start, done)| {
                (position - done) as f64 * f64::from(self.population)
                    / start.elapsed().as_secs_f64().max(1e-9)
            })
            .unwrap_or(0.0);
        bar.bar.set_position(position);
        bar.bar
            .set_message(format!("best {} · {rate:.0} eval/s", stats.best));
    }

    fn finished(&self, run: &EvolutionRun, outcome: RunOutcome) {
        let bar = &self.bars[&key(run)];
        match outcome {
            RunOutcome::AlreadyFinished => {
                self.note(&format!("{}: already finished, skipped", key(run)))
            }
            RunOutcome::Rebuilt => self.note(&format!(
                "{}: already finished; its missing log.mcap/stats.csv written again from its journal",
                key(run)
            )),
            RunOutcome::Evolved { .. } => {
                bar.bar.finish();
                self.note(&format!(
                    "{}: finished {} generations",
                    key(run),
                    run.generations
                ));
            }
            RunOutcome::Stopped => {
                bar.bar.abandon();
                self.note(&format!("{}: stopped, resumable with --resume", key(run)));
            }
        }
    }
}

/// A bar counting the trials of a post-evaluation, drawn on stderr (hidden when
/// stderr is not a terminal).
pub struct TrialBar(ProgressBar);

impl TrialBar {
    /// An empty bar, its length set when the trials are planned.
    pub fn new() -> Self {
        let bar = ProgressBar::new(0);
        if let Ok(style) =
            ProgressStyle::with_template("post-evaluation {bar:40} {pos}/{len} trials, {eta} left")
        {
            bar.set_style(style);
        }
        Self(bar)
    }
}

impl TrialProgress for TrialBar {
    fn planned(&self, trials: u64) {
        self.0.set_length(trials);
    }

    fn trial_done(&self) {
        self.0.inc(1);
    }

    fn finished(&self) {
        self.0.finish();
    }
}
