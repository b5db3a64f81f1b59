//! The statistics wiring against hand-worked samples, and the report end to end.

use controller::Behaviour;
use runs::runner::SilentProgress;

use super::*;
use crate::pipeline::{post_evaluate_and_report, report_from_trial_table};
use evolution::statistics::Summary;
use fixtures::{full_archive, tiny_experiment};
use postevaluation::{ArchiveError, RunKey, Strategy, Trial, TrialRecord, trial_seed};

/// S = 2, one run of 3 trials, budgets 10, 20, 30.
fn three_budget_experiment() -> Experiment {
    let text = r#"
name = "hand"
seed = 1
output_dir = "unused"
runs = 1
[behaviours.generalist]
team_sizes = [2]
generations = 30
[behaviours.dropper]
team_sizes = [1]
generations = 15
[behaviours.collector]
team_sizes = [1]
generations = 15
[post_evaluation]
team_sizes = [2]
budgets = [10, 20, 30]
trials = 3
"#;
    Experiment::from_toml_str(text, &[]).unwrap()
}

fn records(cells: &[(Strategy, u32, [u32; 3])]) -> Vec<TrialRecord> {
    cells
        .iter()
        .flat_map(|&(strategy, budget, values)| {
            values
                .into_iter()
                .enumerate()
                .map(move |(trial, c_target)| TrialRecord {
                    trial: Trial {
                        team_size: 2,
                        strategy,
                        budget,
                        run: 0,
                        trial: trial as u32,
                        seed: trial_seed(1, 2, 0, trial as u32),
                    },
                    c_target,
                })
        })
        .collect()
}

/// The hand-made table: generalists lead at Ẽ = 10, the specialists at 20 and 30.
fn hand_made_records() -> Vec<TrialRecord> {
    records(&[
        (Strategy::Generalist, 10, [3, 4, 5]),
        (Strategy::Specialist, 10, [0, 1, 2]),
        (Strategy::Generalist, 20, [2, 2, 2]),
        (Strategy::Specialist, 20, [2, 3, 4]),
        (Strategy::Generalist, 30, [1, 2, 3]),
        (Strategy::Specialist, 30, [5, 6, 7]),
    ])
}

#[test]
fn statistics_of_a_hand_made_table() {
    let analyses = analyse(&three_budget_experiment(), &hand_made_records()).unwrap();
    assert_eq!(analyses.len(), 1);
    let a = &analyses[0];
    assert_eq!(a.team_size, 2);
    assert_eq!(a.budgets(), [10, 20, 30]);
    let [c10, c20, c30] = [a.comparisons[0], a.comparisons[1], a.comparisons[2]];
    // Medians and numpy-linear quartiles of 3 values: index 0.5 and 1.5.
    assert_eq!(
        (c10.generalist.median, c10.generalist.q1, c10.generalist.q3),
        (4.0, 3.5, 4.5)
    );
    assert_eq!(
        (c10.specialist.median, c10.specialist.q1, c10.specialist.q3),
        (1.0, 0.5, 1.5)
    );
    // Ẽ = 10 and 30: no ties, n = 3 ≤ 8, exact: every generalist above (U1 = 9)
    // or below (U1 = 0) every specialist, U = 9, p = 2 · 1/C(6, 3) = 0.1.
    assert_eq!((c10.u, c30.u), (9.0, 0.0));
    assert!((c10.p - 0.1).abs() < 1e-12 && (c30.p - 0.1).abs() < 1e-12);
    // Ẽ = 20: four tied 2s (ranks 1–4, 2.5 each), U1 = 7.5 − 6 = 1.5, U = 7.5;
    // σ² = 9/12 · (7 − (4³ − 4)/30) = 3.75, z = (7.5 − 4.5 − 0.5)/σ, p = erfc(z/√2):
    // 0.19670560245894692 in Python's math.erfc.
    assert_eq!(c20.u, 1.5);
    assert!(
        (c20.p - 0.196_705_602_458_946_92).abs() < 1e-12,
        "{}",
        c20.p
    );
    // Holm over 3 budgets: sorted 0.1 (Ẽ 10), 0.1 (Ẽ 30), 0.197 times 3, 2, 1:
    // 0.3, 0.2, 0.197; running maximum 0.3 for all three.
    for c in [c10, c20, c30] {
        assert!((c.p_holm - 0.3).abs() < 1e-12, "{}", c.p_holm);
    }
    // Specialists' median ≥ generalists' at 20 (3 ≥ 2) and 30 (6 ≥ 2), not at 10.
    assert_eq!(a.break_even, Some(20));
    assert!(!a.break_even_is_a_tie());

    let csv = summary_csv(&analyses);
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(SUMMARY_HEADER));
    let row: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        row[..9],
        ["2", "10", "4", "3.5", "4.5", "1", "0.5", "1.5", "9"]
    );
    assert_eq!(lines.count(), 2);
}

#[test]
fn a_missing_trial_is_an_error_naming_the_cell() {
    let mut table = hand_made_records();
    table.retain(|r| {
        let t = r.trial;
        !(t.strategy == Strategy::Specialist && t.budget == 20 && t.trial == 2)
    });
    match analyse(&three_budget_experiment(), &table) {
        Err(ReportError::Samples {
            team_size: 2,
            strategy: Strategy::Specialist,
            budget: 20,
            expected: 3,
            found: 2,
        }) => {}
        other => panic!("expected the specialist cell Ẽ = 20 to be short, got {other:?}"),
    }
}

#[test]
fn evolved_fitness_is_mean_and_std_over_runs() {
    let experiment = tiny_experiment(std::path::Path::new("unused"));
    let evolved = evolved_fitness(&experiment, &full_archive(&experiment)).unwrap();
    // Generalists S* 2, 4; droppers 1, 2; collectors 1, 2, in the experiment's order.
    let order: Vec<(Behaviour, u32)> = evolved.iter().map(|e| (e.behaviour, e.team_size)).collect();
    assert_eq!(
        order,
        [
            (Behaviour::Generalist, 2),
            (Behaviour::Generalist, 4),
            (Behaviour::Dropper, 1),
            (Behaviour::Dropper, 2),
            (Behaviour::Collector, 1),
            (Behaviour::Collector, 2)
        ]
    );
    // Best fitness r + g for runs 0 and 1: mean g + 0.5, population std 0.5.
    let generalists = &evolved[0];
    assert_eq!(generalists.mean, [1.5, 2.5, 3.5, 4.5]);
    assert_eq!(generalists.std, [0.5; 4]);
    assert_eq!(generalists.final_best, [4.0, 5.0]);
    assert_eq!(
        (generalists.final_mean(), generalists.final_std()),
        (4.5, 0.5)
    );
    assert_eq!(evolved[2].mean, [1.5, 2.5]);
}

#[test]
fn a_run_short_of_its_generations_is_named() {
    let experiment = tiny_experiment(std::path::Path::new("unused"));
    let mut archive = full_archive(&experiment);
    let short = RunKey {
        behaviour: Behaviour::Dropper,
        team_size: 2,
        run: 1,
    };
    archive.runs.get_mut(&short).unwrap().truncate(1);
    match evolved_fitness(&experiment, &archive) {
        Err(ReportError::Archive(ArchiveError::MissingGeneration {
            run,
            generation: 2,
            logged: 1,
        })) => assert_eq!(run, short),
        other => panic!("expected {short} to be short, got {other:?}"),
    }
}

#[test]
fn paper_reference_values() {
    assert_eq!(paper_final_fitness(Behaviour::Collector, 3), Some(63.2));
    assert_eq!(paper_final_fitness(Behaviour::Generalist, 3), None);
    assert_eq!(paper_break_even(6), Some(100));
    assert_eq!(paper_break_even(10), None);
}

#[test]
fn pipeline_writes_everything_and_the_same_bytes_twice() {
    let dir = tempfile::tempdir().unwrap();
    let experiment = tiny_experiment(dir.path());
    let archive = full_archive(&experiment);
    let paths = post_evaluate_and_report(
        &experiment,
        &archive,
        &SilentProgress,
        &postevaluation::TrialBags::none(),
    )
    .unwrap();
    assert_eq!(paths, OutputDir::of(&experiment));
    let files = [
        paths.trial_table(),
        paths.summary(),
        paths.report(),
        paths.figures().join("fitness.png"),
        paths.figures().join("budget.svg"),
        paths.figures().join("trajectories.png"),
        paths.figures().join("significance.png"),
    ];
    let first: Vec<Vec<u8>> = files.iter().map(|f| std::fs::read(f).unwrap()).collect();
    let report = String::from_utf8(first[2].clone()).unwrap();
    assert!(
        report.contains("| generalist | 2 | 4 | 4.5 ± 0.5 | 8.4 |"),
        "{report}"
    );
    assert!(report.contains("| 2 | "), "{report}");
    assert!(
        report.contains(&format!(
            "Generated by `evolution_node` of {} ",
            msgs::software()
        )),
        "the report names the software: {report}"
    );
    assert!(report.contains("![Robots' y over time](figures/trajectories.png)"));
    // The trajectory figure shows S = 4: both trials are run 0, trial 0, largest budget.
    assert!(
        report.contains("generalists (S = 4, Ẽ = 4, run 0, trial 0"),
        "{report}"
    );

    // Rebuilt from the trial table on disk: the same report and summary.
    report_from_trial_table(&experiment, &archive).unwrap();
    let second: Vec<Vec<u8>> = files.iter().map(|f| std::fs::read(f).unwrap()).collect();
    assert_eq!(first, second);
}

#[test]
fn a_break_even_of_equal_medians_is_called_a_tie() {
    let medians = |g: f64, s: f64| {
        let summary = |m: f64| Summary {
            median: m,
            q1: 0.0,
            q3: m,
        };
        (summary(g), summary(s))
    };
    let analysis = |pairs: &[(u32, f64, f64)], break_even| TeamSizeAnalysis {
        team_size: 6,
        comparisons: pairs
            .iter()
            .map(|&(budget, g, s)| {
                let (generalist, specialist) = medians(g, s);
                Comparison {
                    budget,
                    generalist,
                    specialist,
                    u: 0.0,
                    p: 1.0,
                    p_holm: 1.0,
                }
            })
            .collect(),
        break_even,
    };
    // Zeros everywhere: the rule gives the first budget, but nothing is ahead.
    assert!(analysis(&[(10, 0.0, 0.0), (20, 0.0, 0.0)], Some(10)).break_even_is_a_tie());
    // Ahead at one budget from the break-even on: a real crossing.
    assert!(
        !analysis(&[(10, 1.0, 0.0), (20, 1.0, 1.0), (30, 1.0, 2.0)], Some(20))
            .break_even_is_a_tie()
    );
    // A tie before the break-even does not count.
    assert!(analysis(&[(10, 1.0, 0.0), (20, 2.0, 2.0)], Some(20)).break_even_is_a_tie());
    assert!(!analysis(&[(10, 1.0, 0.0)], None).break_even_is_a_tie());
}
