//! Post-evaluation against a tiny experiment whose runs are held in memory
//! (`fixtures`), or evolved on disk.

use std::collections::BTreeMap;

use controller::Behaviour;
use runs::runner::SilentProgress;

use evolution::output_dir::OutputDir;
use fixtures::{full_archive, gene_code, tiny_experiment};
use postevaluation::*;

fn with_threads<T: Send>(threads: usize, job: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(job)
}

#[test]
fn trial_table_is_the_same_bytes_with_one_or_two_threads() {
    let dir = tempfile::tempdir().unwrap();
    let experiment = tiny_experiment(dir.path());
    let archive = full_archive(&experiment);
    let mut tables = Vec::new();
    for threads in [1, 2] {
        let records = with_threads(threads, || {
            post_evaluate(&experiment, &archive, &SilentProgress).unwrap()
        });
        let path = dir.path().join(format!("trials-{threads}.csv"));
        write_trials(&path, &records).unwrap();
        assert_eq!(read_trials(&path).unwrap(), records);
        tables.push(std::fs::read(&path).unwrap());
    }
    assert_eq!(tables[0], tables[1]);
    let text = String::from_utf8(tables.swap_remove(0)).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("S,strategy,budget,run,trial,seed,c_target")
    );
    // 2 team sizes × 2 strategies × 2 budgets × 2 runs × 3 trials.
    assert_eq!(lines.count(), 48);
    let first = format!("2,generalist,2,0,0,{},", trial_seed(7, 2, 0, 0));
    assert!(text.lines().nth(1).unwrap().starts_with(&first), "{text}");
}

#[test]
fn records_follow_the_plan_order() {
    let dir = tempfile::tempdir().unwrap();
    let experiment = tiny_experiment(dir.path());
    let plan = trial_plan(&experiment);
    // Trial's fields are declared in the table's sort order (S, strategy, budget,
    // run, trial), and the experiment lists S ascending: the plan is sorted.
    assert!(plan.is_sorted());
    let records = post_evaluate(&experiment, &full_archive(&experiment), &SilentProgress).unwrap();
    let trials: Vec<Trial> = records.iter().map(|r| r.trial).collect();
    assert_eq!(trials, plan);
}

#[test]
fn generalist_and_specialist_trial_k_of_run_r_share_the_seed() {
    let experiment = tiny_experiment(std::path::Path::new("unused"));
    // (S, budget, run, trial) → the strategies' seeds.
    type Cell = (u32, u32, u32, u32);
    let mut seeds: BTreeMap<Cell, Vec<(Strategy, u64)>> = BTreeMap::new();
    for t in trial_plan(&experiment) {
        seeds
            .entry((t.team_size, t.budget, t.run, t.trial))
            .or_default()
            .push((t.strategy, t.seed));
    }
    for ((team_size, _, run, trial), pair) in &seeds {
        let expected = trial_seed(7, *team_size, *run, *trial);
        assert_eq!(
            pair,
            &[
                (Strategy::Generalist, expected),
                (Strategy::Specialist, expected)
            ]
        );
    }
    // Different (S, run, trial) get different seeds: 2 S × 2 runs × 3 trials.
    let mut distinct: Vec<u64> = seeds.values().map(|pair| pair[0].1).collect();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), 12);
}

#[test]
fn specialist_team_is_droppers_then_collectors_of_the_same_run_at_half_the_budget() {
    let experiment = tiny_experiment(std::path::Path::new("unused"));
    let archive = full_archive(&experiment);
    // S = 4, Ẽ = 4, run 1: robots 0, 1 the best dropper of generation 2 of dropper
    // run 1 with S* = 2; robots 2, 3 the best collector of the same generation and run.
    let team = Team::load(
        &archive,
        TeamKey {
            team_size: 4,
            strategy: Strategy::Specialist,
            budget: 4,
            run: 1,
        },
        BestGenome::Generation,
    )
    .unwrap();
    let run = |behaviour| RunKey {
        behaviour,
        team_size: 2,
        run: 1,
    };
    let codes: Vec<f64> = team.networks.iter().map(|n| n.genes()[0]).collect();
    let dropper = gene_code(&run(Behaviour::Dropper), 2);
    let collector = gene_code(&run(Behaviour::Collector), 2);
    assert_eq!(codes, [dropper, dropper, collector, collector]);
    assert!(
        team.networks
            .iter()
            .all(|n| n.genes().iter().all(|&g| g == n.genes()[0]))
    );
    assert_eq!(
        team.roles().collect::<Vec<_>>(),
        [
            Behaviour::Dropper,
            Behaviour::Dropper,
            Behaviour::Collector,
            Behaviour::Collector
        ]
    );
    // The generalists of S = 4 at Ẽ = 4: generation 4 of generalist run 1, S* = 4.
    let team = Team::load(
        &archive,
        TeamKey {
            team_size: 4,
            strategy: Strategy::Generalist,
            budget: 4,
            run: 1,
        },
        BestGenome::Generation,
    )
    .unwrap();
    let generalist = gene_code(
        &RunKey {
            behaviour: Behaviour::Generalist,
            team_size: 4,
            run: 1,
        },
        4,
    );
    assert!(team.networks.iter().all(|n| n.genes()[0] == generalist));
    assert_eq!(team.networks.len(), 4);
}

#[test]
fn a_missing_run_is_named() {
    let experiment = tiny_experiment(std::path::Path::new("unused"));
    let mut archive = full_archive(&experiment);
    let gone = RunKey {
        behaviour: Behaviour::Collector,
        team_size: 1,
        run: 1,
    };
    archive.runs.remove(&gone);
    let error = post_evaluate(&experiment, &archive, &SilentProgress).unwrap_err();
    match &error {
        PostEvaluationError::Genome {
            strategy: Strategy::Specialist,
            team_size: 2,
            source: ArchiveError::MissingRun { run, .. },
            ..
        } => assert_eq!(*run, gone),
        other => panic!("expected the missing collector run, got {other:?}"),
    }
    let source = std::error::Error::source(&error).unwrap().to_string();
    assert!(
        source.starts_with("collector run 1 (S* = 1) is missing"),
        "{source}"
    );
}

#[test]
fn a_missing_generation_is_named() {
    let experiment = tiny_experiment(std::path::Path::new("unused"));
    let mut archive = full_archive(&experiment);
    let short = RunKey {
        behaviour: Behaviour::Generalist,
        team_size: 4,
        run: 0,
    };
    archive.runs.get_mut(&short).unwrap().truncate(3);
    let error = post_evaluate(&experiment, &archive, &SilentProgress).unwrap_err();
    match error {
        PostEvaluationError::Genome {
            source:
                ArchiveError::MissingGeneration {
                    run,
                    generation: 4,
                    logged: 3,
                },
            budget: 4,
            ..
        } => assert_eq!(run, short),
        other => panic!("expected generation 4 of {short} to be missing, got {other:?}"),
    }
}

#[test]
fn an_experiment_without_post_evaluation_is_refused() {
    let text = "name = \"x\"\nseed = 1\noutput_dir = \"o\"\nruns = 1\n[behaviours.generalist]\nteam_sizes = [2]\ngenerations = 1\n";
    let experiment = evolution::experiment::Experiment::from_toml_str(text, &[]).unwrap();
    assert!(trial_plan(&experiment).is_empty());
    let archive = full_archive(&experiment);
    assert!(matches!(
        post_evaluate(&experiment, &archive, &SilentProgress),
        Err(PostEvaluationError::NotConfigured(name)) if name == "x"
    ));
}

/// The tiny experiment evolved for real by the runner (population 4), on disk.
fn evolved_on_disk(dir: &std::path::Path) -> evolution::experiment::Experiment {
    let tiny = tiny_experiment(dir);
    let text = tiny.to_toml_string().unwrap();
    let population: evolution::experiment::Override = "ea.population=4".parse().unwrap();
    let experiment =
        evolution::experiment::Experiment::from_toml_str(&text, &[population]).unwrap();
    let runs: Vec<_> = experiment.evolution_runs().collect();
    runs::runner::evolve(
        &experiment,
        &runs,
        &evolution::evaluation::InProcess,
        false,
        &runs::runner::SilentProgress,
    )
    .unwrap();
    experiment
}

#[test]
fn disk_archive_reads_what_the_runner_wrote() {
    let dir = tempfile::tempdir().unwrap();
    let experiment = evolved_on_disk(dir.path());
    let archive = DiskArchive::new(&experiment);
    for run in experiment.evolution_runs() {
        let id = run.identity;
        let key = RunKey {
            behaviour: id.key.behaviour,
            team_size: id.key.team_size,
            run: id.key.run,
        };
        let run_dir = OutputDir::of(&experiment).run(id.key);
        let logged = runs::run_dir::read_generations(&run_dir).unwrap();
        let best: Vec<f64> = logged.iter().map(|r| r.best).collect();
        assert_eq!(archive.best_fitness(&key).unwrap(), best);
        // Every generation: those the budgets need come from the cache, the
        // others from the log again; both must be the log's best genome.
        for record in &logged {
            let genome = archive
                .best_genome(&GenomeRef {
                    run: key,
                    generation: record.generation,
                })
                .unwrap();
            assert_eq!(genome.genes().as_slice(), record.best_genome.as_slice());
        }
        let beyond = GenomeRef {
            run: key,
            generation: run.generations + 1,
        };
        assert!(matches!(
            archive.best_genome(&beyond),
            Err(ArchiveError::MissingGeneration { logged, .. }) if logged == run.generations
        ));
    }
    // The whole pipeline from disk, printing where its results are.
    let mut printed = Vec::new();
    report::pipeline::after_evolution(
        &experiment,
        RecordPolicy::All,
        &SilentProgress,
        &mut printed,
    )
    .unwrap();
    let printed = String::from_utf8(printed).unwrap();
    assert!(printed.starts_with("tiny: report in "), "{printed}");
    // Every trial recorded, each in its own bag, found by its identity.
    let bags = TrialBags::of(&experiment, RecordPolicy::All);
    assert!(
        printed.contains(&bags.dir.display().to_string()),
        "{printed}"
    );
    for trial in trial_plan(&experiment) {
        let path = trial_bag_path(&bags.dir, &trial);
        assert!(path.is_file(), "{} missing", path.display());
    }
    assert!(dir.path().join("report.md").is_file());
    assert_eq!(
        read_trials(&dir.path().join("post_evaluation/trials.csv"))
            .unwrap()
            .len(),
        48
    );
}

#[test]
fn a_run_directory_that_is_gone_is_named_with_its_path() {
    let dir = tempfile::tempdir().unwrap();
    let experiment = evolved_on_disk(dir.path());
    let gone = OutputDir::of(&experiment).run(RunKey {
        behaviour: Behaviour::Dropper,
        team_size: 2,
        run: 1,
    });
    std::fs::remove_dir_all(&gone).unwrap();
    let error =
        post_evaluate(&experiment, &DiskArchive::new(&experiment), &SilentProgress).unwrap_err();
    let source = std::error::Error::source(&error).unwrap().to_string();
    assert_eq!(
        source,
        format!(
            "dropper run 1 (S* = 2) is missing: no run directory {}",
            gone.display()
        )
    );
}

#[test]
fn best_so_far_teams_take_the_best_logged_generation_up_to_the_budgets() {
    // Generalist run 1 with S* = 4, generations 1–4 with best fitness 3, 8, 8, 5:
    // at Ẽ = 4 the generation's reading takes generation 4, the best-so-far reading
    // generation 2 (3 ties with it, and the earliest wins). Specialists at Ẽ = 4 use
    // generation 2 of runs whose fitness falls: generation 1 so far.
    let experiment = tiny_experiment(std::path::Path::new("unused"));
    let mut archive = full_archive(&experiment);
    let generalist = RunKey {
        behaviour: Behaviour::Generalist,
        team_size: 4,
        run: 1,
    };
    let fitness = [3.0, 8.0, 8.0, 5.0];
    archive.add_run(generalist, 4, |_, g| fitness[g as usize - 1]);
    for behaviour in [Behaviour::Dropper, Behaviour::Collector] {
        let run = RunKey {
            behaviour,
            team_size: 2,
            run: 1,
        };
        archive.add_run(run, 2, |_, g| f64::from(10 - g));
    }
    let code = |team: &Team| -> Vec<f64> { team.networks.iter().map(|n| n.genes()[0]).collect() };
    let at = |strategy, best| {
        Team::load(
            &archive,
            TeamKey {
                team_size: 4,
                strategy,
                budget: 4,
                run: 1,
            },
            best,
        )
        .unwrap()
    };
    let of_generation = at(Strategy::Generalist, BestGenome::Generation);
    assert_eq!(code(&of_generation), [gene_code(&generalist, 4); 4]);
    let so_far = at(Strategy::Generalist, BestGenome::SoFar);
    assert_eq!(code(&so_far), [gene_code(&generalist, 2); 4]);
    assert!(so_far.members.iter().all(|m| m.generation == 2));
    let specialists = at(Strategy::Specialist, BestGenome::SoFar);
    let run = |behaviour| RunKey {
        behaviour,
        team_size: 2,
        run: 1,
    };
    let dropper = gene_code(&run(Behaviour::Dropper), 1);
    let collector = gene_code(&run(Behaviour::Collector), 1);
    assert_eq!(code(&specialists), [dropper, dropper, collector, collector]);
}

#[test]
fn disk_archive_serves_the_best_so_far_genomes_from_its_cache_and_the_log() {
    // The runs on disk, read with the best-so-far reading: each team member's genome
    // is the log's best genome of the generation the reading picks from the log's
    // best fitness.
    let dir = tempfile::tempdir().unwrap();
    let experiment = evolved_on_disk(dir.path());
    let text = experiment.to_toml_string().unwrap().replace(
        "[post_evaluation]\n",
        "[post_evaluation]\nbest_genome = \"so_far\"\n",
    );
    let so_far = evolution::experiment::Experiment::from_toml_str(&text, &[]).unwrap();
    assert_eq!(
        so_far.post_evaluation().unwrap().best_genome(),
        BestGenome::SoFar
    );
    let archive = DiskArchive::new(&so_far);
    let post = so_far.post_evaluation().unwrap();
    for &budget in post.budgets() {
        for strategy in Strategy::ALL {
            let team = Team::load(
                &archive,
                TeamKey {
                    team_size: 2,
                    strategy,
                    budget,
                    run: 0,
                },
                BestGenome::SoFar,
            )
            .unwrap();
            for (member, network) in team.members.iter().zip(&team.networks) {
                let run_dir = OutputDir::of(&so_far).run(member.run);
                let logged = runs::run_dir::read_generations(&run_dir).unwrap();
                let best: Vec<f64> = logged.iter().map(|r| r.best).collect();
                let nominal = budget / strategy.subtasks();
                let picked = BestGenome::SoFar.generation(nominal, &best);
                assert_eq!(member.generation, picked);
                assert!(
                    best[..nominal as usize]
                        .iter()
                        .all(|&f| f <= best[picked as usize - 1])
                );
                let record = &logged[picked as usize - 1];
                assert_eq!(network.genes().as_slice(), record.best_genome.as_slice());
            }
        }
    }
}

#[test]
fn parts_run_side_by_side_but_not_beside_the_whole_nor_twice() {
    let tmp = tempfile::tempdir().unwrap();
    let experiment = tiny_experiment(tmp.path());
    let parts = parts(&experiment);
    let [a, b, ..] = parts[..] else {
        panic!("the fixture has fewer than two parts: {parts:?}")
    };
    let part_a = PostEvaluationLock::part(&experiment, a).unwrap();
    let part_b = PostEvaluationLock::part(&experiment, b).unwrap();
    let again = PostEvaluationLock::part(&experiment, a).unwrap_err();
    assert!(
        again
            .to_string()
            .contains(&format!("post-evaluating part {a})")),
        "{again}"
    );
    let whole = PostEvaluationLock::whole(&experiment).unwrap_err();
    assert!(
        matches!(whole, PostEvaluationError::Locked { .. }),
        "{whole}"
    );
    assert!(whole.to_string().contains(RESULTS_LOCK), "{whole}");
    drop((part_a, part_b));
    let whole = PostEvaluationLock::whole(&experiment).unwrap();
    let part = PostEvaluationLock::part(&experiment, b).unwrap_err();
    assert!(
        part.to_string()
            .contains("post-evaluating the whole plan or reporting"),
        "{part}"
    );
    assert!(PostEvaluationLock::whole(&experiment).is_err());
    drop(whole);
    PostEvaluationLock::part(&experiment, b).unwrap();
}
