//! Runs `docs/TUTORIAL.md`: every command of its `sh` blocks, in order, in one
//! shell (`bash -euo pipefail`), in a scratch directory, then checks what they made.
//!
//! The tutorial's reader builds release binaries and runs `experiments/small.toml`;
//! to stay within about a minute of CPU this test differs in exactly two ways:
//! - `cargo build …` and `export PATH=…` lines are not run: the test build's
//!   binaries (built once by [`binary`]) are put first on `PATH` instead;
//! - the scratch directory's `experiments/` is the repository's, except that
//!   `small.toml` is [`TINY_SMALL`]: the same name, output directory, behaviours and
//!   team sizes, with a few generations and seconds.
//!
//! Run it with `cargo test -p integration_tests --test tutorial`.

use std::path::{Path, PathBuf};
use std::process::Command;

use integration_tests::binary;

/// `experiments/small.toml` cut down: same shape, a fraction of the episodes.
const TINY_SMALL: &str = r#"# The tutorial test's stand-in for experiments/small.toml.
name = "small"
seed = 2026
output_dir = "bags/small"
runs = 2

[ea]
population = 6

[simulation]
episode_seconds = 10
substeps_per_tick = 5

[behaviours.generalist]
team_sizes = [8]
generations = 4

[behaviours.dropper]
team_sizes = [4]
generations = 15

[behaviours.collector]
team_sizes = [4]
generations = 15

[post_evaluation]
team_sizes = [8]
trials = 2
budgets = [2, 4]
"#;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The `sh` blocks of a Markdown text, in order, each as its lines.
fn sh_blocks(markdown: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in markdown.lines() {
        match &mut current {
            None if line == "```sh" => current = Some(String::new()),
            None => {}
            Some(_) if line == "```" => blocks.extend(current.take()),
            Some(block) => {
                block.push_str(line);
                block.push('\n');
            }
        }
    }
    assert!(current.is_none(), "an sh block is not closed");
    blocks
}

/// The tutorial's commands as the test runs them (see the module comment).
fn script(markdown: &str) -> String {
    let mut script = String::new();
    for block in sh_blocks(markdown) {
        for line in block.lines() {
            if line.starts_with("cargo build ") || line.starts_with("export PATH=") {
                script.push_str("# (not run by the test) ");
            }
            script.push_str(line);
            script.push('\n');
        }
    }
    script
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        if entry.file_type().unwrap().is_file() {
            std::fs::copy(entry.path(), to.join(entry.file_name())).unwrap();
        }
    }
}

#[test]
fn the_extraction_sees_every_command_block() {
    let blocks = sh_blocks("text\n```sh\na\nb\n```\n```text\nc\n```\n```sh\nd\n```\n");
    assert_eq!(blocks, ["a\nb\n", "d\n"]);
    let script = script("```sh\ncargo build --release -p x\nexport PATH=\"y\"\nls\n```\n");
    assert_eq!(
        script,
        "# (not run by the test) cargo build --release -p x\n# (not run by the test) export PATH=\"y\"\nls\n"
    );
}

#[test]
fn every_command_of_the_tutorial_runs() {
    let tutorial = std::fs::read_to_string(root().join("docs/TUTORIAL.md")).unwrap();
    let script = script(&tutorial);
    assert!(script.contains("evolution_node run experiments/small.toml"));
    assert!(script.contains("evolution_node post-evaluate my-experiment.toml"));

    let dir = tempfile::Builder::new()
        .prefix("tutorial")
        .tempdir()
        .unwrap();
    copy_dir(&root().join("experiments"), &dir.path().join("experiments"));
    std::fs::write(dir.path().join("experiments/small.toml"), TINY_SMALL).unwrap();
    let bin_dir = binary("evolution_node").parent().unwrap().to_owned();
    assert!(bin_dir.join("foraging-episode").exists());
    let path = std::env::join_paths(
        std::iter::once(bin_dir).chain(std::env::split_paths(&std::env::var_os("PATH").unwrap())),
    )
    .unwrap();

    let output = Command::new("bash")
        .args(["-euo", "pipefail", "-c", &script])
        .current_dir(dir.path())
        .env("PATH", path)
        .env_remove("RAYON_NUM_THREADS")
        .output()
        .expect("running bash");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        output.status.success(),
        "the tutorial's commands failed:\n{script}\n--- stdout\n{stdout}\n--- stderr\n{stderr}"
    );

    // What the tutorial says the commands show and make.
    assert!(
        stdout.contains(&format!("evolution_node {}\n", msgs::SOFTWARE_VERSION)),
        "{stdout}"
    );
    let file = |name: &str| dir.path().join(name);
    let genome = std::fs::read_to_string(file("generalist.json")).unwrap();
    assert!(genome.contains(&format!("\"software\": \"{}\"", msgs::software())));
    for trace in ["generalist-trace.csv", "team-trace.csv"] {
        let text = std::fs::read_to_string(file(trace)).unwrap();
        assert!(
            text.starts_with("tick,time,entity,x,y,heading,left,right,deliveries\n"),
            "{trace}"
        );
    }
    assert!(stdout.contains("deliveries"), "{stdout}");
    for made in [
        "bags/small/report.md",
        "bags/small/figures/trajectories.png",
        "bags/small/post_evaluation/trials.csv",
        "bags/my-experiment/report.md",
        "bags/my-experiment/figures/trajectories.png",
        "bags/my-experiment/post_evaluation/summary.csv",
    ] {
        assert!(file(made).is_file(), "the tutorial did not make {made}");
    }
    let config =
        std::fs::read_to_string(file("bags/small/evolution/generalist-s8-run0/config.toml"))
            .unwrap();
    assert!(config.starts_with(&format!(
        "# Resolved experiment, written by {}\n",
        msgs::software()
    )));
    let report = std::fs::read_to_string(file("bags/my-experiment/report.md")).unwrap();
    assert!(
        report.starts_with("# Experiment `my-experiment`: report\n"),
        "{report}"
    );
}
