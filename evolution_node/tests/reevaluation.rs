//! `evolution_node reevaluate`: each generation's best genome on fresh episodes,
//! whatever the thread count, equal to the episodes run directly, drawn and
//! tabulated by `report`.

use std::path::Path;
use std::process::{Command, Output};

use controller::Behaviour;
use evolution::ea::{RunIdentity, RunKey};
use evolution::evaluation::evolution_setting;
use evolution::experiment::Experiment;
use runs::reevaluation::{self, REEVALUATION_FILE};
use runs::run_dir::read_generations;

const EXPERIMENT: &str = r#"
name = "reevaluated"
seed = 11
output_dir = "out"
runs = 2
[ea]
population = 6
[simulation]
episode_seconds = 20
[behaviours.generalist]
team_sizes = [2]
generations = 5
[behaviours.dropper]
team_sizes = [1]
generations = 3
[behaviours.collector]
team_sizes = [1]
generations = 3
[post_evaluation]
team_sizes = [2]
trials = 2
budgets = [2, 4]
"#;

fn evolution_node(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_evolution_node"))
        .current_dir(dir)
        .args(args)
        .output()
        .unwrap()
}

fn succeeded(output: &Output) -> String {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn table(dir: &Path, run: &str) -> String {
    std::fs::read_to_string(dir.join("out/evolution").join(run).join(REEVALUATION_FILE)).unwrap()
}

#[test]
fn reevaluation_is_the_best_genomes_on_fresh_seeds_and_the_report_shows_it() {
    let dir = tempfile::tempdir().unwrap();
    let dir = dir.path();
    std::fs::write(dir.join("e.toml"), EXPERIMENT).unwrap();
    succeeded(&evolution_node(dir, &["run", "e.toml", "--record", "none"]));
    let report_before = std::fs::read_to_string(dir.join("out/report.md")).unwrap();
    assert!(!report_before.contains("re-evaluated"));

    let args = ["reevaluate", "e.toml", "--every", "2", "--episodes", "3"];
    succeeded(&evolution_node(
        dir,
        &[&args[..], &["--threads", "1"]].concat(),
    ));
    let one_thread = table(dir, "generalist-s2-run1");
    succeeded(&evolution_node(
        dir,
        &[&args[..], &["--threads", "2"]].concat(),
    ));
    assert_eq!(table(dir, "generalist-s2-run1"), one_thread);

    // Every episode is the run's own setting, its generation's logged best genome,
    // and the re-evaluation seed.
    let experiment = Experiment::load(&dir.join("e.toml"), &[]).unwrap();
    let identity = RunIdentity {
        experiment_seed: 11,
        key: RunKey {
            behaviour: Behaviour::Generalist,
            team_size: 2,
            run: 1,
        },
    };
    let run_dir = dir.join("out/evolution/generalist-s2-run1");
    let rows = reevaluation::read(&run_dir).unwrap().unwrap();
    assert_eq!(
        rows.iter().map(|r| r.generation).collect::<Vec<_>>(),
        [1, 3, 5]
    );
    let logged = read_generations(&run_dir).unwrap();
    let setting = evolution_setting(experiment.simulation(), &identity);
    for row in &rows {
        let record = &logged[row.generation as usize - 1];
        assert_eq!(row.logged_best, record.best);
        let direct: Vec<f64> = (0..3)
            .map(|e| {
                setting
                    .fitness(
                        identity.reevaluation_seed(row.generation, e),
                        &record.best_genome,
                    )
                    .unwrap()
            })
            .collect();
        assert_eq!(row.fitness, direct, "generation {}", row.generation);
    }

    let said = succeeded(&evolution_node(dir, &["report", "e.toml"]));
    assert!(said.contains("report"), "{said}");
    let report = std::fs::read_to_string(dir.join("out/report.md")).unwrap();
    assert!(
        report.contains("### The logged best re-evaluated on fresh episodes"),
        "{report}"
    );
    for behaviour in ["generalist | 2", "dropper | 1", "collector | 1"] {
        assert!(
            report
                .lines()
                .any(|l| l.starts_with(&format!("| {behaviour} |")) && l.matches('|').count() == 6),
            "no re-evaluation row for {behaviour}:\n{report}"
        );
    }
    let figure = std::fs::read_to_string(dir.join("out/figures/fitness.svg")).unwrap();
    assert!(figure.contains("S* = 2, re-evaluated"), "legend missing");
}

#[test]
fn an_unfinished_run_is_refused_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let dir = dir.path();
    std::fs::write(dir.join("e.toml"), EXPERIMENT).unwrap();
    succeeded(&evolution_node(
        dir,
        &["evolve", "e.toml", "--only", "collector"],
    ));
    let output = evolution_node(
        dir,
        &[
            "reevaluate",
            "e.toml",
            "--only",
            "collector",
            "--set",
            "behaviours.collector.generations=4",
        ],
    );
    assert!(!output.status.success());
    let said = String::from_utf8_lossy(&output.stderr);
    assert!(
        said.contains("collector-s1-run0") && said.contains("3 of its 4 generations"),
        "{said}"
    );
    assert!(
        !dir.join("out/evolution/collector-s1-run0")
            .join(REEVALUATION_FILE)
            .exists()
    );
}
