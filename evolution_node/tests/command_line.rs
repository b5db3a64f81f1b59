//! The command line's manners: help, bad configurations, genome extraction.

use std::path::Path;
use std::process::Command;

use crate::support::evolution_node;
use controller::{Behaviour, GenomeFile};

const TINY: &str = r#"
name = "tiny"
seed = 8
output_dir = "out"
runs = 1
[ea]
population = 4
[simulation]
episode_seconds = 2
substeps_per_tick = 2
[behaviours.collector]
team_sizes = [1]
generations = 3
"#;

#[test]
fn help_explains_every_option() {
    let dir = tempfile::tempdir().unwrap();
    let output = evolution_node(dir.path(), &["evolve", "--help"]);
    let text = String::from_utf8_lossy(&output.stdout);
    for option in ["--set", "--resume", "--threads", "--only", "--workers"] {
        assert!(text.contains(option), "{option} missing from:\n{text}");
    }
    let output = evolution_node(dir.path(), &["slurm", "--help"]);
    let text = String::from_utf8_lossy(&output.stdout);
    for option in [
        "--partition",
        "--account",
        "--time",
        "--post-evaluation-time",
        "--cpus-per-task",
        "--mem",
        "--extra-sbatch",
        "--submit",
    ] {
        assert!(text.contains(option), "{option} missing from:\n{text}");
    }
    let output = evolution_node(dir.path(), &["extract-genome", "--help"]);
    let text = String::from_utf8_lossy(&output.stdout);
    for option in ["--generation", "--best-of-run", "--output"] {
        assert!(text.contains(option), "{option} missing from:\n{text}");
    }
}

#[test]
fn a_bad_config_names_the_field_and_fails() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("tiny.toml"), TINY).unwrap();
    let output = evolution_node(
        dir.path(),
        &[
            "evolve",
            "tiny.toml",
            "--set",
            "behaviours.collector.team_sizes=[0]",
        ],
    );
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("behaviours.collector.team_sizes"),
        "{stderr}"
    );
    let output = evolution_node(
        dir.path(),
        &["evolve", "tiny.toml", "--set", "ea.popsize=3"],
    );
    assert!(String::from_utf8_lossy(&output.stderr).contains("popsize"));
}

#[test]
fn unknown_workers_and_runs_are_refused_with_a_clear_message() {
    // `--workers dds` itself opens a DDS participant: tests/tests/distributed.rs covers
    // it inside the private network namespace.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("tiny.toml"), TINY).unwrap();
    let output = evolution_node(dir.path(), &["evolve", "tiny.toml", "--workers", "cloud"]);
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("cloud"));
    let output = evolution_node(dir.path(), &["evolve", "tiny.toml", "--only", "dropper"]);
    assert!(String::from_utf8_lossy(&output.stderr).contains("no such runs"));
}

#[test]
fn extract_genome_writes_the_generations_best_for_controller_node() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("tiny.toml"), TINY).unwrap();
    assert!(
        evolution_node(dir.path(), &["run", "tiny.toml"])
            .status
            .success()
    );
    let run = "out/evolution/collector-s1-run0";
    let output = evolution_node(
        dir.path(),
        &["extract-genome", run, "--generation", "2", "-o", "g2.json"],
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let file = GenomeFile::load(dir.path().join("g2.json")).unwrap();
    let records = runs::run_dir::read_generations(&dir.path().join(run)).unwrap();
    assert_eq!(file.behaviour, Behaviour::Collector);
    assert_eq!(
        (file.generation, file.team_size, file.run, file.seed),
        (2, 1, 0, 8)
    );
    assert_eq!(file.fitness, records[1].best);
    assert_eq!(file.genome.genes().to_vec(), records[1].best_genome);

    let output = evolution_node(
        dir.path(),
        &["extract-genome", run, "--best-of-run", "-o", "b.json"],
    );
    assert!(output.status.success());
    let best = GenomeFile::load(dir.path().join("b.json")).unwrap();
    let top = records.iter().map(|r| r.best).fold(f64::MIN, f64::max);
    assert_eq!(best.fitness, top);

    let output = evolution_node(
        dir.path(),
        &["extract-genome", run, "--generation", "9", "-o", "x.json"],
    );
    assert!(!output.status.success());
    assert!(String::from_utf8_lossy(&output.stderr).contains("no generation 9"));
}

#[test]
fn slurm_writes_an_array_task_per_run_and_says_clearly_when_sbatch_is_missing() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("tiny.toml"),
        TINY.replace("runs = 1", "runs = 3"),
    )
    .unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_evolution_node"))
        .current_dir(dir.path())
        .args([
            "slurm",
            "tiny.toml",
            "--submit",
            "--cpus-per-task",
            "2",
            "--partition",
            "short",
            "--extra-sbatch",
            "--qos=long",
        ])
        .env("PATH", dir.path().join("no-such-dir"))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success());
    assert!(
        stderr.contains("`sbatch` was not found on the PATH") && stderr.contains("submit.sh"),
        "{stderr}"
    );
    let slurm = dir.path().join("out/slurm");
    let evolve = std::fs::read_to_string(slurm.join("evolve.sbatch")).unwrap();
    for line in [
        "#SBATCH --array=0-2",
        "runs=(collector:1:0 collector:1:1 collector:1:2)",
        "#SBATCH --partition=short",
        "#SBATCH --qos=long",
        "#SBATCH --cpus-per-task=2",
        "#SBATCH --requeue",
        "#SBATCH --signal=B:USR1@",
        "--resume --threads 2 --only \"$run\"",
        "scontrol requeue",
    ] {
        assert!(evolve.contains(line), "{line} missing from:\n{evolve}");
    }
    // No post-evaluation: no such array; the report job writes the report.
    assert!(!slurm.join("post-evaluate.sbatch").exists());
    let report = std::fs::read_to_string(slurm.join("report.sbatch")).unwrap();
    assert!(
        report.contains("report") && report.contains("--merge-parts"),
        "{report}"
    );
    // submit.sh, which the error above tells the user to run, is executable.
    let mode = std::os::unix::fs::PermissionsExt::mode(
        &std::fs::metadata(slurm.join("submit.sh"))
            .unwrap()
            .permissions(),
    );
    assert_eq!(mode & 0o777, 0o755, "submit.sh has mode {mode:o}");
    // The jobs read the resolved experiment.
    let copy = std::fs::read_to_string(slurm.join("experiment.toml")).unwrap();
    assert!(copy.contains("runs = 3"), "{copy}");

    // `--only` takes a run, and refuses one the experiment does not have.
    let output = evolution_node(
        dir.path(),
        &["evolve", "tiny.toml", "--only", "collector:1:7"],
    );
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("--only collector:1:7"), "{stderr}");
    let output = evolution_node(
        dir.path(),
        &["evolve", "tiny.toml", "--only", "collector:1:2"],
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let status = evolution_node(dir.path(), &["status", "tiny.toml"]);
    let status = String::from_utf8_lossy(&status.stdout);
    assert!(
        status.contains("1 finished, 0 partial, 2 not started"),
        "{status}"
    );
    assert!(
        status.contains("finished     collector-s1-run2 (3/3 generations)"),
        "{status}"
    );
}

#[test]
fn a_seed_of_2_to_the_63_or_more_is_taken_by_set_and_file_and_reaches_the_genome_file() {
    for seed in [1_u64 << 63, u64::MAX] {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("tiny.toml"), TINY).unwrap();
        let set = format!("seed={seed}");
        let ok = |args: &[&str]| {
            let output = evolution_node(dir.path(), args);
            let said = String::from_utf8_lossy(&output.stderr).into_owned();
            assert!(output.status.success(), "{args:?}: {said}");
        };
        ok(&["evolve", "tiny.toml", "--set", &set]);
        // The same experiment written in the file, as the string TOML needs.
        std::fs::write(
            dir.path().join("file.toml"),
            TINY.replace("seed = 8", &format!("seed = \"{seed}\"")),
        )
        .unwrap();
        ok(&["status", "file.toml"]);
        ok(&["evolve", "file.toml", "--resume"]);
        let run = "out/evolution/collector-s1-run0";
        ok(&["extract-genome", run, "--generation", "3", "-o", "g.json"]);
        let file = GenomeFile::load(dir.path().join("g.json")).unwrap();
        assert_eq!(file.seed, seed);
        let config = std::fs::read_to_string(dir.path().join(run).join("config.toml")).unwrap();
        assert!(config.contains(&format!("seed = \"{seed}\"\n")), "{config}");
    }
}

#[test]
fn a_thread_count_far_beyond_the_cores_is_lowered_with_a_warning() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("tiny.toml"), TINY).unwrap();
    let started = std::time::Instant::now();
    let output = evolution_node(dir.path(), &["evolve", "tiny.toml", "--threads", "100000"]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    let cores = std::thread::available_parallelism().unwrap().get();
    assert!(
        stderr.contains(&format!(
            "warning: --threads 100000 is more than 4 threads per core: using {}",
            4 * cores
        )),
        "{stderr}"
    );
    assert!(
        stderr.contains(&format!("on {} threads", 4 * cores)),
        "{stderr}"
    );
    // Before: 20 s of spawning 100 000 threads.
    assert!(started.elapsed().as_secs() < 10, "{:?}", started.elapsed());
}

/// The bags of a post-evaluation under `dir`'s output directory `out`.
fn trial_bags(dir: &Path) -> Vec<String> {
    fn walk(path: &Path, found: &mut Vec<String>, root: &Path) {
        for entry in std::fs::read_dir(path).into_iter().flatten().flatten() {
            let path = entry.path();
            if path.is_dir() {
                walk(&path, found, root);
            } else if path.extension().is_some_and(|e| e == "mcap") {
                found.push(path.strip_prefix(root).unwrap().display().to_string());
            }
        }
    }
    let root = dir.join("out/post_evaluation/bags");
    let mut found = Vec::new();
    walk(&root, &mut found, &root);
    found.sort();
    found
}

/// A re-run of the post-evaluation with `--record failures` or `none` removes the
/// bags an earlier one recorded of the trials it does not record.
#[test]
fn a_post_evaluation_re_run_keeps_only_the_bags_its_policy_records() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("pe.toml"),
        r#"
name = "pe"
seed = 8
output_dir = "out"
runs = 1
[ea]
population = 4
[simulation]
episode_seconds = 2
substeps_per_tick = 2
[behaviours.generalist]
team_sizes = [2]
generations = 4
[behaviours.dropper]
team_sizes = [1]
generations = 2
[behaviours.collector]
team_sizes = [1]
generations = 2
[post_evaluation]
team_sizes = [2]
trials = 3
budgets = [2, 4]
"#,
    )
    .unwrap();
    let ok = |args: &[&str]| {
        let output = evolution_node(dir.path(), args);
        assert!(
            output.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
    };
    ok(&["run", "pe.toml", "--record", "all"]);
    assert_eq!(
        trial_bags(dir.path()).len(),
        12,
        "2 strategies × 2 budgets × 3 trials"
    );
    ok(&["post-evaluate", "pe.toml", "--record", "failures"]);
    let table = std::fs::read_to_string(dir.path().join("out/post_evaluation/trials.csv")).unwrap();
    let failures: Vec<String> = table
        .lines()
        .skip(1)
        .filter(|row| row.ends_with(",0"))
        .map(|row| {
            let f: Vec<&str> = row.split(',').collect();
            format!(
                "S{}/{}/E{}/run{}-trial{}.mcap",
                f[0], f[1], f[2], f[3], f[4]
            )
        })
        .collect();
    let mut failures = failures;
    failures.sort();
    assert_eq!(trial_bags(dir.path()), failures, "{table}");
    ok(&["post-evaluate", "pe.toml", "--record", "none"]);
    assert_eq!(trial_bags(dir.path()), Vec::<String>::new());
}
