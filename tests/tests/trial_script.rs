//! `evolution_node extract-team` and `launch_scripts/trial.sh`: a post-evaluation
//! team written as one genome file per robot (the specialist layout decided once, in
//! `Behaviour::specialist_team`), then run by the script as 1 + S processes over DDS
//! in lockstep, gives the trace that `foraging-episode --team` gives in process.
//! Run inside `../shared/netns`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use controller::{Behaviour, GenomeFile};
use integration_tests::{binary, domains, require_dds};

const DOMAIN: u16 = domains::TRIAL_SCRIPT;
const SEED: &str = "5";

/// The golden experiment (every behaviour, seconds to evolve), copied into `dir`.
fn golden_experiment(dir: &Path) -> PathBuf {
    let experiment = dir.join("tiny.toml");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("golden/tiny.toml"),
        &experiment,
    )
    .unwrap();
    experiment
}

/// The golden experiment, evolved in `dir`.
fn evolved(dir: &Path) -> PathBuf {
    let experiment = golden_experiment(dir);
    let status = Command::new(binary("evolution_node"))
        .current_dir(dir)
        .args(["evolve", "tiny.toml"])
        .stderr(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(status.success(), "evolve failed: {status}");
    experiment
}

/// `extract-team` of the golden experiment in `dir`: S robots of `strategy` at budget 4.
fn extract_team(dir: &Path, team_size: &str, strategy: &str, output: &str) -> Output {
    Command::new(binary("evolution_node"))
        .current_dir(dir)
        .args(["extract-team", "tiny.toml", "--budget", "4"])
        .args([
            "--team-size",
            team_size,
            "--strategy",
            strategy,
            "-o",
            output,
        ])
        .output()
        .unwrap()
}

fn trial_sh(dir: &Path, args: &[&str]) -> Output {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../launch_scripts/trial.sh");
    let bin_dir = binary("sim_node").parent().unwrap().to_owned();
    Command::new("bash")
        .arg(script)
        .args(args)
        .current_dir(dir)
        .env("BIN_DIR", bin_dir)
        .env("ROS_DOMAIN_ID", DOMAIN.to_string())
        .output()
        .unwrap()
}

/// `foraging-episode` with `team` flags, 4 s at the seed; its trace's bytes.
fn episode_trace(dir: &Path, team: &[&str], name: &str) -> Vec<u8> {
    let output = Command::new(binary("foraging-episode"))
        .current_dir(dir)
        .args(team)
        .args(["--seconds", "4", "--episode-seed", SEED, "--trace", name])
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "foraging-episode {team:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    std::fs::read(dir.join(name)).unwrap()
}

#[test]
fn an_extracted_specialist_team_runs_over_dds_as_in_process() {
    require_dds("an_extracted_specialist_team_runs_over_dds_as_in_process");
    let dir = tempfile::tempdir().unwrap();
    let dir = dir.path();
    evolved(dir);
    let extracted = extract_team(dir, "2", "specialist", "team");
    assert!(
        extracted.status.success(),
        "extract-team: {}",
        String::from_utf8_lossy(&extracted.stderr)
    );
    let roles: Vec<Behaviour> = (0..2)
        .map(|i| {
            GenomeFile::load(dir.join(format!("team/robot_{i}.genome")))
                .unwrap()
                .behaviour
        })
        .collect();
    assert_eq!(roles, [Behaviour::Dropper, Behaviour::Collector]);

    let team = episode_trace(dir, &["--team", "team"], "team.csv");
    let pair = episode_trace(
        dir,
        &[
            "--dropper",
            "team/robot_0.genome",
            "--collector",
            "team/robot_1.genome",
        ],
        "pair.csv",
    );
    assert!(team == pair, "--team and --dropper/--collector differ");
    let homogeneous = episode_trace(
        dir,
        &["--genome", "team/robot_0.genome", "--robots", "2"],
        "one.csv",
    );
    assert!(
        team != homogeneous,
        "the collector's genome changes nothing: the comparison would prove nothing"
    );

    let trial = trial_sh(
        dir,
        &[
            "--episode-seed",
            SEED,
            "team",
            "--",
            "--ticks",
            "40",
            "--trace",
            "dds.csv",
        ],
    );
    assert!(
        trial.status.success(),
        "trial.sh: {}",
        String::from_utf8_lossy(&trial.stderr)
    );
    assert!(String::from_utf8_lossy(&trial.stdout).starts_with("deliveries: "));
    assert!(
        std::fs::read(dir.join("dds.csv")).unwrap() == team,
        "trial.sh's trace differs from foraging-episode --team's"
    );
}

#[test]
fn bad_teams_are_refused_with_the_reason() {
    let dir = tempfile::tempdir().unwrap();
    let dir = dir.path();
    let genome = integration_tests::genome_file(dir, Behaviour::Dropper, 1);
    std::fs::create_dir(dir.join("gap")).unwrap();
    for i in [0, 2] {
        std::fs::copy(&genome, dir.join(format!("gap/robot_{i}.genome"))).unwrap();
    }
    std::fs::create_dir(dir.join("empty")).unwrap();
    std::fs::create_dir(dir.join("zero")).unwrap();
    for name in ["robot_0", "robot_1", "robot_01"] {
        std::fs::copy(&genome, dir.join(format!("zero/{name}.genome"))).unwrap();
    }
    for (args, reason) in [
        (&["gap"][..], "gap has 2 genome files but no robot_1.genome"),
        (&["empty"][..], "empty holds no robot_<i>.genome"),
        (
            &["zero"][..],
            "zero holds robot_01.genome, which is not a robot's file name",
        ),
        (&["--robots", "3", "gap"][..], "--robots is the number of"),
        (
            &["missing"][..],
            "no such team directory or genome file: missing",
        ),
        (&[][..], "give a team directory or a genome file"),
        (
            &["gap", "empty"][..],
            "give one team directory or one genome file",
        ),
    ] {
        let output = trial_sh(dir, args);
        assert_eq!(output.status.code(), Some(2), "trial.sh {args:?}");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(reason), "trial.sh {args:?}: {stderr}");
    }
    // An odd specialist team is refused before any run is read.
    golden_experiment(dir);
    let odd = extract_team(dir, "3", "specialist", "odd");
    assert!(!odd.status.success());
    assert!(String::from_utf8_lossy(&odd.stderr).contains("divisible by 2"));
}

/// The launch files (`trial.launch.py`, `distributed_evolution.launch.py`) start the
/// processes `trial.sh` and `distributed_evolution.sh` start: checked by
/// `launch_files.py` with a stand-in for ROS 2's `launch` package, which is not
/// installable here (robots from a team directory, the episode seed, a gap in the
/// team and no team refused, the worker pool).
#[test]
fn the_launch_files_start_the_trials_and_the_workers_processes() {
    let tests = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let output = Command::new(integration_tests::test_python("json"))
        .arg(tests.join("launch_files.py"))
        .arg(tests.join("../../launch_scripts"))
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "launch_files.py: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}
