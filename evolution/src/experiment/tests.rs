//! The presets, the errors of bad configurations, and overrides.

use std::path::{Path, PathBuf};

use controller::Behaviour;

use super::*;
use crate::ea::EaParams;

fn preset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../experiments")
        .join(format!("{name}.toml"))
}

fn sets(texts: &[&str]) -> Vec<Override> {
    texts.iter().map(|t| t.parse().unwrap()).collect()
}

/// A valid small experiment to spoil, one field at a time.
const BASE: &str = r#"
name = "t"
seed = 7
output_dir = "out"
runs = 2
[behaviours.generalist]
team_sizes = [2, 4]
generations = 100
[behaviours.dropper]
team_sizes = [1, 2]
generations = 50
[behaviours.collector]
team_sizes = [1, 2]
generations = 50
[post_evaluation]
team_sizes = [2, 4]
budgets = [10, 100]
trials = 3
"#;

fn load(overrides: &[&str]) -> Result<Experiment, ExperimentError> {
    Experiment::from_toml_str(BASE, &sets(overrides))
}

/// The field an error names.
fn field_of(error: ExperimentError) -> String {
    match error {
        ExperimentError::Schema { field, .. } | ExperimentError::Invalid { field, .. } => field,
        other => panic!("expected an error naming a field, got {other:?}"),
    }
}

#[test]
fn paper_preset_is_the_papers_grid() {
    let paper = Experiment::load(&preset("paper"), &[]).unwrap();
    assert_eq!(paper.name(), "paper");
    assert_eq!(paper.runs(), 5);
    assert_eq!(paper.ea(), &EaParams::default());
    assert_eq!(paper.simulation(), &Simulation::default());
    assert_eq!(paper.simulation().episode_ticks(), 600);
    let plan = |b| paper.plan(b).unwrap();
    assert_eq!(plan(Behaviour::Generalist).team_sizes(), [2, 4, 6, 8]);
    assert_eq!(plan(Behaviour::Generalist).generations(), 5000);
    for specialist in [Behaviour::Dropper, Behaviour::Collector] {
        assert_eq!(plan(specialist).team_sizes(), [1, 2, 3, 4]);
        assert_eq!(plan(specialist).generations(), 2500);
    }
    let post = paper.post_evaluation().unwrap();
    assert_eq!(post.budgets(), PAPER_BUDGETS);
    assert_eq!(post.trials(), 20);
    assert_eq!(post.team_sizes(), [2, 4, 6, 8]);
    // 3 behaviours × 4 team sizes × 5 runs.
    assert_eq!(paper.evolution_runs().count(), 60);
}

#[test]
fn paper_preset_spells_out_only_defaults() {
    // The same experiment with every defaulted table removed.
    let minimal = r#"
name = "paper"
seed = 2026
output_dir = "bags/paper"
runs = 5
[behaviours.generalist]
team_sizes = [2, 4, 6, 8]
generations = 5000
[behaviours.dropper]
team_sizes = [1, 2, 3, 4]
generations = 2500
[behaviours.collector]
team_sizes = [1, 2, 3, 4]
generations = 2500
[post_evaluation]
"#;
    let paper = Experiment::load(&preset("paper"), &[]).unwrap();
    assert_eq!(Experiment::from_toml_str(minimal, &[]).unwrap(), paper);
}

#[test]
fn paper_budgets_are_spec_section_9s() {
    // 10..=90 by 10 (9), 100..=900 by 100 (9), 1000..=5000 by 500 (9).
    let expected: Vec<u32> = (1..10)
        .map(|k| 10 * k)
        .chain((1..10).map(|k| 100 * k))
        .chain((0..9).map(|k| 1000 + 500 * k))
        .collect();
    assert_eq!(PAPER_BUDGETS.to_vec(), expected);
}

#[test]
fn small_preset_validates_and_is_small() {
    let small = Experiment::load(&preset("small"), &[]).unwrap();
    let episodes: u32 = small
        .evolution_runs()
        .map(|r| r.generations * small.ea().population)
        .sum();
    // 2 runs × 48 individuals × (30 + 15 + 15) generations.
    assert_eq!(episodes, 2 * 48 * 60);
    assert!(small.post_evaluation().is_some());
}

#[test]
fn written_experiment_reads_back_equal() {
    for name in ["paper", "small"] {
        let experiment = Experiment::load(&preset(name), &[]).unwrap();
        let text = experiment.to_toml_string().unwrap();
        assert_eq!(
            Experiment::from_toml_str(&text, &[]).unwrap(),
            experiment,
            "{text}"
        );
    }
}

#[test]
fn evolution_runs_are_ordered_by_behaviour_team_size_run() {
    let experiment = load(&[]).unwrap();
    let runs: Vec<(Behaviour, u32, u32, u32)> = experiment
        .evolution_runs()
        .map(|r| {
            assert_eq!(r.identity.experiment_seed, 7);
            (
                r.identity.key.behaviour,
                r.identity.key.team_size,
                r.identity.key.run,
                r.generations,
            )
        })
        .collect();
    use Behaviour::*;
    assert_eq!(
        runs,
        [
            (Generalist, 2, 0, 100),
            (Generalist, 2, 1, 100),
            (Generalist, 4, 0, 100),
            (Generalist, 4, 1, 100),
            (Dropper, 1, 0, 50),
            (Dropper, 1, 1, 50),
            (Dropper, 2, 0, 50),
            (Dropper, 2, 1, 50),
            (Collector, 1, 0, 50),
            (Collector, 1, 1, 50),
            (Collector, 2, 0, 50),
            (Collector, 2, 1, 50),
        ]
    );
}

#[test]
fn overrides_change_fields() {
    let experiment = load(&[
        "ea.population=48",
        "runs=3",
        "simulation.substeps_per_tick=5",
        "behaviours.generalist.generations=200",
        "post_evaluation.budgets=[10, 20, 100, 200]",
        "behaviours.dropper.generations=100",
        "behaviours.collector.generations=100",
        "name=renamed run",
    ])
    .unwrap();
    assert_eq!(experiment.ea().population, 48);
    assert_eq!(experiment.runs(), 3);
    assert_eq!(experiment.simulation().substeps_per_tick, 5);
    assert_eq!(
        experiment
            .plan(Behaviour::Generalist)
            .unwrap()
            .generations(),
        200
    );
    assert_eq!(
        experiment.post_evaluation().unwrap().budgets(),
        [10, 20, 100, 200]
    );
    assert_eq!(experiment.name(), "renamed run");
    // Later overrides win.
    assert_eq!(load(&["runs=3", "runs=4"]).unwrap().runs(), 4);
}

#[test]
fn an_override_of_an_unknown_key_names_it() {
    assert_eq!(
        field_of(load(&["ea.populaton=48"]).unwrap_err()),
        "ea.populaton"
    );
    assert_eq!(field_of(load(&["run=3"]).unwrap_err()), "run");
    assert_eq!(
        field_of(load(&["behaviours.forager.generations=3"]).unwrap_err()),
        "behaviours.forager"
    );
    assert!(matches!(
        load(&["runs.x=3"]).unwrap_err(),
        ExperimentError::Override(OverrideError::NotATable { .. })
    ));
}

#[test]
fn an_override_of_the_wrong_type_names_the_field() {
    let error = load(&["ea.population=many"]).unwrap_err();
    assert!(error.to_string().starts_with("ea.population: "), "{error}");
    assert_eq!(field_of(error), "ea.population");
}

#[test]
fn unknown_fields_in_the_file_are_named() {
    let text = BASE.replace("runs = 2", "runs = 2\nrunz = 3");
    let error = Experiment::from_toml_str(&text, &[]).unwrap_err();
    assert_eq!(field_of(error), "runz");
    let text = format!("{BASE}\n[simulation]\nsubsteps = 3\n");
    let error = Experiment::from_toml_str(&text, &[]).unwrap_err();
    assert_eq!(field_of(error), "simulation.substeps");
}

#[test]
fn a_missing_field_is_named() {
    let text = BASE.replace("runs = 2\n", "");
    let error = Experiment::from_toml_str(&text, &[]).unwrap_err();
    assert!(
        error.to_string().contains("missing field `runs`"),
        "{error}"
    );
}

#[test]
fn a_syntax_error_is_reported() {
    let error = Experiment::from_toml_str("name = \n", &[]).unwrap_err();
    assert!(matches!(error, ExperimentError::Syntax(_)), "{error:?}");
    // Said once: the parser's message is the error's own, not also its cause.
    assert!(error.to_string().contains("line 1"), "{error}");
    assert!(std::error::Error::source(&error).is_none(), "{error:?}");
}

#[test]
fn a_file_named_by_mistake_is_refused_after_the_size_limit() {
    let error = Experiment::load(Path::new("/dev/zero"), &[]).unwrap_err();
    let ExperimentError::Read { source, .. } = &error else {
        panic!("{error:?}")
    };
    assert_eq!(source.kind(), std::io::ErrorKind::FileTooLarge);
    assert!(
        source.to_string().contains("not an experiment file"),
        "{source}"
    );
}

#[test]
fn each_invalid_value_names_its_field() {
    let cases = [
        ("runs=0", "runs"),
        ("name=\"\"", "name"),
        ("output_dir=\"\"", "output_dir"),
        ("ea.population=0", "ea.population"),
        ("ea.crossover_probability=1.5", "ea.crossover_probability"),
        (
            "simulation.ticks_per_second=0",
            "simulation.ticks_per_second",
        ),
        // S* of 0.
        (
            "behaviours.dropper.team_sizes=[0, 1, 2]",
            "behaviours.dropper.team_sizes",
        ),
        (
            "behaviours.dropper.team_sizes=[1, 1, 2]",
            "behaviours.dropper.team_sizes",
        ),
        (
            "behaviours.collector.team_sizes=[]",
            "behaviours.collector.team_sizes",
        ),
        (
            "behaviours.generalist.generations=0",
            "behaviours.generalist.generations",
        ),
        // An odd specialist team: S = 3 cannot be split into droppers and collectors.
        (
            "post_evaluation.team_sizes=[2, 3]",
            "post_evaluation.team_sizes",
        ),
        (
            "post_evaluation.team_sizes=[0]",
            "post_evaluation.team_sizes",
        ),
        // S = 6 needs generalists with S* = 6 and specialists with S* = 3.
        (
            "post_evaluation.team_sizes=[6]",
            "post_evaluation.team_sizes",
        ),
        ("post_evaluation.trials=0", "post_evaluation.trials"),
        // More budget than generations: generalists evolve 100.
        (
            "post_evaluation.budgets=[10, 110]",
            "post_evaluation.budgets",
        ),
        // Ẽ = 100 needs generation 50 of the specialists; they evolve 40.
        (
            "behaviours.dropper.generations=40",
            "post_evaluation.budgets",
        ),
        // Ẽ/2 must be a generation.
        ("post_evaluation.budgets=[15]", "post_evaluation.budgets"),
        (
            "post_evaluation.budgets=[20, 10]",
            "post_evaluation.budgets",
        ),
        ("post_evaluation.budgets=[]", "post_evaluation.budgets"),
    ];
    for (set, field) in cases {
        let error = load(&[set]).unwrap_err();
        let message = error.to_string();
        assert!(
            message.starts_with(&format!("{field}: ")),
            "{set}: {message}"
        );
        assert_eq!(field_of(error), field, "{set}");
    }
}

#[test]
fn post_evaluation_needs_both_strategies() {
    let text = BASE.replace(
        "[behaviours.collector]\nteam_sizes = [1, 2]\ngenerations = 50\n",
        "",
    );
    let error = Experiment::from_toml_str(&text, &[]).unwrap_err();
    assert_eq!(field_of(error), "post_evaluation");
}

#[test]
fn without_post_evaluation_one_behaviour_suffices() {
    let text = r#"
name = "g"
seed = 1
output_dir = "out"
runs = 1
[behaviours.generalist]
team_sizes = [8]
generations = 3
"#;
    let experiment = Experiment::from_toml_str(text, &[]).unwrap();
    assert!(experiment.post_evaluation().is_none());
    assert_eq!(experiment.evolution().len(), 1);
    let empty = text.replace(
        "[behaviours.generalist]\nteam_sizes = [8]\ngenerations = 3\n",
        "[behaviours]\n",
    );
    assert_eq!(
        field_of(Experiment::from_toml_str(&empty, &[]).unwrap_err()),
        "behaviours"
    );
}

#[test]
fn post_evaluation_table_alone_takes_the_papers_settings() {
    let text = BASE.replace("team_sizes = [2, 4]\nbudgets = [10, 100]\ntrials = 3\n", "");
    let text = text.replace("generations = 100", "generations = 5000");
    let text = text.replace("generations = 50", "generations = 2500");
    let text = text.replace("team_sizes = [2, 4]", "team_sizes = [2, 4, 6, 8]");
    let text = text.replace("team_sizes = [1, 2]", "team_sizes = [1, 2, 3, 4]");
    let post = Experiment::from_toml_str(&text, &[]).unwrap();
    let post = post.post_evaluation().unwrap();
    assert_eq!(post.budgets(), PAPER_BUDGETS);
    assert_eq!(post.trials(), PAPER_TRIALS);
    assert_eq!(post.team_sizes(), PAPER_POST_EVALUATION_TEAM_SIZES);
}

#[test]
fn a_missing_file_names_its_path() {
    let error = Experiment::load(Path::new("/nonexistent/x.toml"), &[]).unwrap_err();
    assert!(error.to_string().contains("/nonexistent/x.toml"), "{error}");
}

#[test]
fn slide_rest_is_read_set_validated_and_written_only_when_not_the_default() {
    use ::simulation::slope::SlideRest;
    let default = load(&[]).unwrap();
    assert_eq!(default.simulation().slide_rest, SlideRest::Edge);
    assert!(!default.to_toml_string().unwrap().contains("slide_rest"));
    let cache = load(&["simulation.slide_rest=\"cache\""]).unwrap();
    assert_eq!(cache.simulation().slide_rest, SlideRest::Cache);
    let written = cache.to_toml_string().unwrap();
    assert!(written.contains("slide_rest = \"cache\""), "{written}");
    let again = Experiment::from_toml_str(&written, &[]).unwrap();
    assert_eq!(again.simulation().slide_rest, SlideRest::Cache);
    let bad = load(&["simulation.slide_rest=\"somewhere\""]).unwrap_err();
    assert!(bad.to_string().contains("slide_rest"), "{bad}");
}

#[test]
fn the_models_open_choices_are_read_set_validated_and_written_only_when_not_the_default() {
    use ::simulation::episode::ModelChoices;
    use ::simulation::slope::SlopeSpeedRule;
    let default = load(&[]).unwrap();
    let written = default.to_toml_string().unwrap();
    for key in [
        "slope_speed_rule",
        "slide_speed",
        "body_friction",
        "wall_friction",
        "individual_mutation_probability",
        "best_genome",
    ] {
        assert!(
            !written.contains(key),
            "{key} written by default:\n{written}"
        );
    }
    assert_eq!(default.simulation().choices(), ModelChoices::default());
    assert_eq!(default.ea().individual_mutation_probability, 1.0);
    assert_eq!(
        default.post_evaluation().unwrap().best_genome(),
        BestGenome::Generation
    );

    let set = load(&[
        "simulation.slope_speed_rule=\"continuous\"",
        "simulation.slide_speed=0.25",
        "simulation.body_friction=0.3",
        "simulation.wall_friction=0",
        "ea.individual_mutation_probability=0.5",
        "post_evaluation.best_genome=\"so_far\"",
    ])
    .unwrap();
    let choices = set.simulation().choices();
    assert_eq!(choices.slope_speed_rule, SlopeSpeedRule::Continuous);
    assert_eq!(
        (
            choices.slide_speed,
            choices.body_friction,
            choices.wall_friction
        ),
        (0.25, 0.3, 0.0)
    );
    assert_eq!(set.ea().individual_mutation_probability, 0.5);
    assert_eq!(
        set.post_evaluation().unwrap().best_genome(),
        BestGenome::SoFar
    );
    let written = set.to_toml_string().unwrap();
    for line in [
        "slope_speed_rule = \"continuous\"",
        "slide_speed = 0.25",
        "body_friction = 0.3",
        "wall_friction = 0.0",
        "individual_mutation_probability = 0.5",
        "best_genome = \"so_far\"",
    ] {
        assert!(written.contains(line), "{line} missing:\n{written}");
    }
    assert_eq!(Experiment::from_toml_str(&written, &[]).unwrap(), set);

    let bad = [
        (
            "simulation.slope_speed_rule=\"diagonal\"",
            "simulation.slope_speed_rule",
        ),
        ("simulation.slide_speed=-0.5", "simulation.slide_speed"),
        ("simulation.body_friction=nan", "simulation.body_friction"),
        ("simulation.wall_friction=inf", "simulation.wall_friction"),
        (
            "ea.individual_mutation_probability=1.5",
            "ea.individual_mutation_probability",
        ),
        (
            "post_evaluation.best_genome=\"ever\"",
            "post_evaluation.best_genome",
        ),
    ];
    for (set, field) in bad {
        let error = load(&[set]).unwrap_err();
        let message = error.to_string();
        assert_eq!(field_of(error), field, "{set}: {message}");
    }
}

#[test]
fn every_u64_seed_is_read_from_the_file_and_from_set_and_written_back() {
    for seed in [1_u64 << 63, u64::MAX] {
        let in_file = Experiment::from_toml_str(
            &BASE.replace("seed = 7", &format!("seed = \"{seed}\"")),
            &[],
        )
        .unwrap();
        assert_eq!(in_file.seed(), seed);
        let set = load(&[&format!("seed={seed}")]).unwrap();
        assert_eq!(set, in_file);
        let quoted = load(&[&format!("seed=\"{seed}\"")]).unwrap();
        assert_eq!(quoted, in_file);
        // Written as the string TOML needs, and read back equal.
        let text = set.to_toml_string().unwrap();
        assert!(text.contains(&format!("seed = \"{seed}\"\n")), "{text}");
        assert_eq!(Experiment::from_toml_str(&text, &[]).unwrap(), set);
        assert!(
            set.evolution_runs()
                .all(|r| r.identity.experiment_seed == seed)
        );
    }
    // Below 2^63 an integer, as before (config.toml files keep their bytes), and a
    // string of digits is taken too.
    let below = load(&[&format!("seed={}", i64::MAX)]).unwrap();
    let text = below.to_toml_string().unwrap();
    assert!(text.contains(&format!("seed = {}\n", i64::MAX)), "{text}");
    assert_eq!(load(&["seed=\"7\""]).unwrap(), load(&[]).unwrap());
    let error =
        Experiment::from_toml_str(&BASE.replace("seed = 7", "seed = 9223372036854775808"), &[])
            .unwrap_err();
    assert!(matches!(error, ExperimentError::Syntax(_)), "{error}");
    assert!(
        error
            .to_string()
            .contains("write a seed from 2^63 to 2^64 - 1 as a string of its digits"),
        "{error}"
    );
    for bad in [
        "-1",
        "\"-1\"",
        "\"+7\"",
        "\" 7\"",
        "\"\"",
        "18446744073709551616",
        "1.5",
    ] {
        let error = load(&[&format!("seed={bad}")]).unwrap_err();
        let text = error.to_string();
        assert!(text.contains("18446744073709551615"), "{bad}: {text}");
        assert_eq!(field_of(error), "seed", "{bad}");
    }
}

#[test]
fn values_that_would_fail_only_at_run_time_are_refused_when_read() {
    let cases = [
        (
            "ea.genome_length=10",
            "ea.genome_length: must be 506, the weights and biases of the controller's fixed 60-8-2 network (MODEL.md §6); found 10",
        ),
        (
            "behaviours.dropper.team_sizes=[1, 2, 1000]",
            "behaviours.dropper.team_sizes: S* = 1000 is more than 100 robots",
        ),
        (
            "behaviours.generalist.team_sizes=[2, 4, 101]",
            "behaviours.generalist.team_sizes: S* = 101 is more than 100 robots",
        ),
    ];
    for (set, expected) in cases {
        let message = load(&[set]).unwrap_err().to_string();
        assert!(message.starts_with(expected), "{set}: {message}");
    }
    // S = 102 is refused for itself, before what it would need evolved.
    let message = load(&["post_evaluation.team_sizes=[2, 102]"])
        .unwrap_err()
        .to_string();
    assert!(
        message.starts_with("post_evaluation.team_sizes: S = 102 is more than 100 robots"),
        "{message}"
    );
    // The largest team is taken.
    load(&[
        "behaviours.generalist.team_sizes=[2, 4, 100]",
        "behaviours.dropper.team_sizes=[1, 2, 50]",
        "behaviours.collector.team_sizes=[1, 2, 50]",
        "post_evaluation.team_sizes=[2, 4, 100]",
    ])
    .unwrap();
}

#[test]
fn counts_past_their_maxima_are_refused_with_the_reason() {
    for (set, expected) in [
        (
            "ea.population=4294967295",
            "ea.population: 4294967295 is more than 65536 (a generation and its offspring of 506 genes each would need 34772.1 GB)",
        ),
        (
            "ea.population=1000000000",
            "ea.population: 1000000000 is more than 65536",
        ),
        (
            "ea.population=65537",
            "ea.population: 65537 is more than 65536",
        ),
        (
            "runs=4294967295",
            "runs: 4294967295 is more than 100 (evolve holds every run's lock file open at once",
        ),
        ("runs=101", "runs: 101 is more than 100"),
    ] {
        let message = load(&[set]).unwrap_err().to_string();
        assert!(message.starts_with(expected), "{set}: {message}");
    }
    load(&["ea.population=65536", "runs=100"]).unwrap();
}

/// Values at the edges of every numeric type TOML and the reader know.
const NUMBER_EDGES: [&str; 16] = [
    "0",
    "1",
    "-1",
    "2",
    "4294967295",
    "4294967296",
    "9223372036854775807",
    "-9223372036854775808",
    "18446744073709551616",
    "0.0",
    "-0.0",
    "1e300",
    "1e-300",
    "inf",
    "-inf",
    "nan",
];

#[test]
fn every_number_at_every_edge_is_validated_or_refused_never_a_panic() {
    // The small preset with the numbers it leaves out (defaults not written) set, so
    // that every numeric key of the file is found.
    let present = sets(&[
        "simulation.slide_speed=0.4",
        "simulation.body_friction=0.5",
        "simulation.wall_friction=0.1",
    ]);
    let small = std::fs::read_to_string(preset("small")).unwrap();
    let resolved = Experiment::from_toml_str(&small, &present).unwrap();
    let tree: toml::Table = toml::from_str(&resolved.to_toml_string().unwrap()).unwrap();
    let keys = numeric_keys(&tree);
    for expected in [
        "seed",
        "runs",
        "ea.population",
        "ea.mutation_sigma",
        "simulation.wall_friction",
        "behaviours.dropper.team_sizes",
        "post_evaluation.budgets",
    ] {
        assert!(
            keys.iter().any(|k| k.key == expected),
            "{expected}: {keys:?}"
        );
    }
    let (mut accepted, mut refused) = (0, 0);
    for NumericKey { key, list } in &keys {
        for edge in NUMBER_EDGES {
            let values = match list {
                true => vec![format!("[{edge}]"), format!("[2, {edge}]")],
                false => vec![edge.to_owned()],
            };
            for value in values {
                let Ok(set) = format!("{key}={value}").parse::<Override>() else {
                    refused += 1; // Not TOML (an integer beyond i64).
                    continue;
                };
                match Experiment::from_toml_str(&small, &[set]) {
                    Err(_) => refused += 1,
                    Ok(experiment) => {
                        accepted += 1;
                        assert!(
                            experiment.ea().population <= MAX_POPULATION,
                            "{key}={value}"
                        );
                        assert!(experiment.runs() <= MAX_RUNS, "{key}={value}");
                        let sizes = experiment
                            .evolution()
                            .iter()
                            .flat_map(|plan| plan.team_sizes())
                            .chain(
                                experiment
                                    .post_evaluation()
                                    .into_iter()
                                    .flat_map(|p| p.team_sizes()),
                            );
                        for &size in sizes {
                            assert!((1..=MAX_TEAM_SIZE).contains(&size), "{key}={value}");
                        }
                    }
                }
            }
        }
    }
    eprintln!(
        "{} numeric keys: {accepted} values accepted, {refused} refused",
        keys.len()
    );
    // Both happen: the edges are not all refused by the syntax alone.
    assert!(
        accepted > 0 && refused > accepted,
        "{accepted} accepted, {refused} refused"
    );
}
