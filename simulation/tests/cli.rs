//! The `foraging-episode` command line, run as a real process.

use std::process::Command;

use controller::{Behaviour, Genome, GenomeFile};

fn genome_file(dir: &std::path::Path, behaviour: Behaviour) -> std::path::PathBuf {
    let genes: Vec<f64> = (0..506)
        .map(|i| ((i * 37) % 11) as f64 / 5.0 - 1.0)
        .collect();
    let file = GenomeFile {
        behaviour,
        team_size: 2,
        run: 0,
        generation: 1,
        fitness: 0.0,
        seed: 1,
        genome: Genome::from_genes(&genes).unwrap(),
    };
    let path = dir.join(format!("{behaviour}.json"));
    file.save(&path).unwrap();
    path
}

#[test]
fn an_episode_prints_its_deliveries_and_writes_a_full_trace() {
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist);
    let trace = dir.path().join("trace.csv");
    let output = Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
        .args([
            "--genome",
            genome.to_str().unwrap(),
            "--seconds",
            "3",
            "--seed",
            "5",
            "--trace",
        ])
        .arg(&trace)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let stdout = String::from_utf8(output.stdout).unwrap();
    assert!(
        stdout.contains("2 robots") && stdout.contains("deliveries to the target"),
        "{stdout}"
    );
    let csv = std::fs::read_to_string(&trace).unwrap();
    // Ticks 0..=30, each with 2 robots and 10 objects, plus the header.
    assert_eq!(csv.lines().count(), 1 + 31 * 12);
    assert!(
        csv.starts_with("tick,time,entity,x,y,heading,left,right,deliveries\n0,0.0,footbot_0,")
    );
}

#[test]
fn a_bad_genome_file_is_named_in_the_error() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("broken.json");
    std::fs::write(&bad, "{\"format\": \"foraging-genome\", \"version\": 1,").unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
        .args(["--genome", bad.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(!output.status.success());
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert!(stderr.contains("broken.json"), "{stderr}");
}

/// A dropper/collector team runs the full task, and the summary line says so.
#[test]
fn a_specialist_team_is_said_to_run_the_full_task() {
    let dir = tempfile::tempdir().unwrap();
    let (d, c) = (
        genome_file(dir.path(), Behaviour::Dropper),
        genome_file(dir.path(), Behaviour::Collector),
    );
    let output = Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
        .arg("--dropper")
        .arg(&d)
        .arg("--collector")
        .arg(&c)
        .args(["--robots", "2", "--seconds", "1"])
        .output()
        .unwrap();
    assert!(output.status.success());
    let stdout = String::from_utf8(output.stdout).unwrap();
    assert!(
        stdout.starts_with("2 robots (droppers and collectors), full task, seed 0, 1 s: "),
        "{stdout}"
    );
}

#[test]
fn a_specialist_team_needs_an_even_team_size() {
    let dir = tempfile::tempdir().unwrap();
    let (d, c) = (
        genome_file(dir.path(), Behaviour::Dropper),
        genome_file(dir.path(), Behaviour::Collector),
    );
    let output = Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
        .args([
            "--dropper",
            d.to_str().unwrap(),
            "--collector",
            c.to_str().unwrap(),
            "--robots",
            "3",
        ])
        .output()
        .unwrap();
    assert!(!output.status.success());
    assert!(
        String::from_utf8(output.stderr)
            .unwrap()
            .contains("even number of robots")
    );
}

/// `--episode-seed` names the episode seed (so that "seed" alone is the
/// experiment seed, as in experiment and genome files); `--seed` is its alias:
/// the same trace, and another seed gives another one.
#[test]
fn the_episode_seed_is_episode_seed_or_its_alias_seed() {
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist);
    let trace = |flag: &str, seed: &str| {
        let path = dir.path().join(format!("{flag}-{seed}.csv"));
        let output = Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
            .arg("--genome")
            .arg(&genome)
            .args(["--seconds", "2", flag, seed, "--trace"])
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        std::fs::read(path).unwrap()
    };
    let named = trace("--episode-seed", "5");
    assert_eq!(named, trace("--seed", "5"));
    assert_ne!(named, trace("--episode-seed", "6"));
}

/// Without `--episode-seed`, `foraging-episode` runs the episode seed that
/// `sim_node` and `launch_scripts/trial.sh` run by default (0).
#[test]
fn the_default_episode_seed_is_the_one_of_sim_node_and_trial_sh() {
    assert_eq!(simulation::episode::DEFAULT_EPISODE_SEED, 0);
    let trial_sh = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../launch_scripts/trial.sh"),
    )
    .unwrap();
    assert!(
        trial_sh.contains("\nseed=0\n"),
        "trial.sh's default seed is not 0"
    );
    let dir = tempfile::tempdir().unwrap();
    let genome = genome_file(dir.path(), Behaviour::Generalist);
    let trace = |seed: Option<&str>| {
        let path = dir.path().join(format!("{seed:?}.csv"));
        let output = Command::new(env!("CARGO_BIN_EXE_foraging-episode"))
            .arg("--genome")
            .arg(&genome)
            .args(["--seconds", "2"])
            .args(seed.map(|s| ["--episode-seed", s]).into_iter().flatten())
            .arg("--trace")
            .arg(&path)
            .output()
            .unwrap();
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        let stdout = String::from_utf8(output.stdout).unwrap();
        (std::fs::read(path).unwrap(), stdout)
    };
    let (default, said) = trace(None);
    assert!(said.contains(", seed 0,"), "{said}");
    assert_eq!(default, trace(Some("0")).0);
    assert_ne!(default, trace(Some("1")).0);
}
