//! Runs the documentation as written: every shell block (```` ```sh ````) of
//! `README.md` and `docs/*.md`, in order, one shell per page (`bash -euo pipefail`),
//! in a scratch copy of the sources, then checks what the tutorial made.
//!
//! A block that cannot run here says so in its first line, visibly, with the reason:
//! `# not run by the docs test: <why>` (a real Slurm cluster, a GUI, the test suite
//! itself). Every other block runs; the test fails when one fails, when one did not
//! run to its end, when a page leaves a process running, and when a fence has no
//! language (a shell block must not hide as plain text).
//!
//! The pages run in a scratch copy of the sources (nothing they write reaches the
//! repository). The reader builds release binaries; to stay cheap this test differs
//! in exactly these ways, each visible in the script it prints on failure:
//! - `cargo build …` lines are not run, and `cargo run --release -p P [--bin B] -- …`
//!   runs `target/release/B …` (B defaults to P): the scratch copy's
//!   `target/release/` holds the test build's binaries (built once by [`binary`]),
//!   and nothing else puts them on `PATH`, so a bare `evolution_node` fails here as
//!   it does for a reader who has not put `target/release` on `PATH`;
//! - `experiments/small.toml` is [`TINY_SMALL`]: the same name, output directory,
//!   behaviours and team sizes, with a few generations and seconds;
//! - `HOME` is a directory of the scratch copy (blocks write `~/foraging_keystore`).
//!
//! Pages whose blocks start DDS participants (nodes, `bag play`, `bag record`) run
//! them on a domain of their own, where DDS tests may run (see
//! [`integration_tests::require_dds`]); elsewhere the test fails, saying why.
//!
//! Run it with `cargo test --workspace --test integration docs::`.

use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use integration_tests::{binary, domains, require_dds};

/// `experiments/small.toml` cut down: same shape, a fraction of the episodes.
const TINY_SMALL: &str = r#"# The docs test's stand-in for experiments/small.toml.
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
generations = 30

[behaviours.dropper]
team_sizes = [4]
generations = 15

[behaviours.collector]
team_sizes = [4]
generations = 15

[post_evaluation]
team_sizes = [8]
trials = 4
budgets = [2, 20, 30]
"#;

/// The first line of a block the test does not run, before its reason.
const NOT_RUN: &str = "# not run by the docs test:";

/// What a page's script runs that starts a DDS participant.
const DDS_COMMANDS: [&str; 6] = [
    "target/release/sim_node",
    "target/release/controller_node",
    "trial.sh",
    "distributed_evolution.sh",
    "bag play",
    "bag record",
];

/// A watchdog for a page that hangs (not a timing check: a page of this
/// documentation runs in well under a minute of CPU).
const HANG_LIMIT: Duration = Duration::from_secs(1200);

/// The binaries a reader's `cargo build --release` makes.
const BINARIES: [&str; 4] = [
    "evolution_node",
    "sim_node",
    "controller_node",
    "foraging-episode",
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// One shell block of a page.
#[derive(Debug, PartialEq)]
struct Block {
    /// The line of its opening fence (1-based).
    line: usize,
    /// Its lines.
    text: String,
    /// Why it is not run, when its first line says so.
    not_run: Option<String>,
}

/// The shell blocks of a Markdown text, in order; an error for a fence without a
/// language or a block not closed.
fn sh_blocks(markdown: &str) -> Result<Vec<Block>, String> {
    let mut blocks = Vec::new();
    let mut open: Option<(usize, bool, String)> = None;
    for (index, line) in markdown.lines().enumerate() {
        let number = index + 1;
        let fence = line.trim_start();
        match &mut open {
            None if fence.starts_with("```") => {
                let language = fence.trim_start_matches('`').trim();
                if language.is_empty() {
                    return Err(format!(
                        "line {number}: a fence without a language (sh, text, toml, …)"
                    ));
                }
                let shell = matches!(
                    language.split_whitespace().next(),
                    Some("sh" | "bash" | "shell" | "console")
                );
                open = Some((number, shell, String::new()));
            }
            None => {}
            Some(_) if fence == "```" => {
                let (line, shell, text) = open.take().expect("an open block");
                if shell {
                    let first = text.lines().next().unwrap_or("").trim_start();
                    let not_run = first
                        .strip_prefix(NOT_RUN)
                        .map(|reason| reason.trim().to_owned());
                    if not_run.as_ref().is_some_and(String::is_empty) {
                        return Err(format!("line {line}: `{NOT_RUN}` without a reason"));
                    }
                    blocks.push(Block {
                        line,
                        text,
                        not_run,
                    });
                }
            }
            Some((_, _, text)) => {
                text.push_str(line);
                text.push('\n');
            }
        }
    }
    match open {
        Some((line, _, _)) => Err(format!("line {line}: a block is not closed")),
        None => Ok(blocks),
    }
}

/// A command line as the test runs it (see the module comment).
fn substituted(line: &str) -> String {
    if line.trim_start().starts_with("cargo build ") {
        return format!("# (not run by the docs test) {line}");
    }
    let Some(at) = line.find("cargo run --release -p ") else {
        return line.to_owned();
    };
    let rest = &line[at + "cargo run --release -p ".len()..];
    let (package, rest) = rest.split_once(' ').unwrap_or((rest, ""));
    let (binary, rest) = match rest.strip_prefix("--bin ") {
        Some(rest) => rest.split_once(' ').unwrap_or((rest, "")),
        None => (package, rest),
    };
    let rest = rest.strip_prefix("--").unwrap_or(rest);
    format!("{}target/release/{binary}{rest}", &line[..at])
}

/// The page's blocks as one script: each block's commands, then a line that notes,
/// in the file `$DOCS_TEST_RAN`, that the block ran to its end.
fn script(blocks: &[Block]) -> String {
    let mut script = String::new();
    for block in blocks.iter().filter(|b| b.not_run.is_none()) {
        script.push_str(&format!("echo '== the block at line {}'\n", block.line));
        for line in block.text.lines() {
            script.push_str(&substituted(line));
            script.push('\n');
        }
        script.push_str(&format!("echo {} >> \"$DOCS_TEST_RAN\"\n", block.line));
    }
    script
}

/// A scratch copy of the sources to run pages in, so that nothing a page writes
/// reaches the repository: its files but `target/`, `bags/` (only the reference
/// bag), hidden entries and `node_modules/`, with `experiments/small.toml` made tiny,
/// the test build's binaries in `target/release/`, and an empty `HOME`.
fn scratch(name: &str) -> tempfile::TempDir {
    let dir = tempfile::Builder::new().prefix(name).tempdir().unwrap();
    copy_tree(&root(), dir.path(), &["target", "bags", "node_modules"]);
    copy_tree(
        &root().join("bags/reference"),
        &dir.path().join("bags/reference"),
        &[],
    );
    std::fs::write(dir.path().join("experiments/small.toml"), TINY_SMALL).unwrap();
    let release = dir.path().join("target/release");
    std::fs::create_dir_all(&release).unwrap();
    for name in BINARIES {
        let built = binary(name);
        assert!(built.exists(), "{} was not built", built.display());
        std::os::unix::fs::symlink(built, release.join(name)).unwrap();
    }
    std::fs::create_dir_all(dir.path().join("home")).unwrap();
    dir
}

/// Copies the tree `from` to `to` (files keep their modes, symbolic links stay
/// links), leaving out hidden entries and those named in `skip`.
fn copy_tree(from: &Path, to: &Path, skip: &[&str]) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let name = entry.file_name();
        let text = name.to_string_lossy();
        if text.starts_with('.') || skip.contains(&&*text) {
            continue;
        }
        let kind = entry.file_type().unwrap();
        let target = to.join(&name);
        if kind.is_dir() {
            copy_tree(&entry.path(), &target, skip);
        } else if kind.is_symlink() {
            let link = std::fs::read_link(entry.path()).unwrap();
            std::os::unix::fs::symlink(link, target).unwrap();
        } else {
            std::fs::copy(entry.path(), target).unwrap();
        }
    }
}

/// What a page's run printed.
struct Ran {
    stdout: String,
    /// How many blocks ran and how many say they are not run.
    counts: (usize, usize),
}

/// Runs the shell blocks of `page` (a path from the repository's top) in `dir`, on
/// DDS domain `domain`; fails naming the block that failed.
fn run_page(page: &str, dir: &Path, domain: u16) -> Ran {
    let markdown = std::fs::read_to_string(root().join(page)).unwrap();
    let blocks = sh_blocks(&markdown).unwrap_or_else(|e| panic!("{page}: {e}"));
    let script = script(&blocks);
    let marked = blocks.iter().filter(|b| b.not_run.is_some()).count();
    let to_run: Vec<usize> = blocks
        .iter()
        .filter(|b| b.not_run.is_none())
        .map(|b| b.line)
        .collect();
    let needs_dds = DDS_COMMANDS.iter().any(|command| script.contains(command));
    if needs_dds {
        require_dds(page);
    }

    let logs = tempfile::tempdir().unwrap();
    let ran_file = logs.path().join("ran");
    std::fs::write(&ran_file, "").unwrap();
    let (stdout_path, stderr_path) = (logs.path().join("stdout"), logs.path().join("stderr"));
    let mut child = Command::new("bash")
        .args(["-euo", "pipefail", "-c", &script])
        .current_dir(dir)
        .env("HOME", dir.join("home"))
        .env("ROS_DOMAIN_ID", domain.to_string())
        .env("DOCS_TEST_RAN", &ran_file)
        .env_remove("RAYON_NUM_THREADS")
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&stdout_path).unwrap())
        .stderr(std::fs::File::create(&stderr_path).unwrap())
        .process_group(0)
        .spawn()
        .expect("running bash");
    let group = child.id();
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break Some(status);
        }
        if start.elapsed() > HANG_LIMIT {
            break None;
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    // Whatever the page started and left running (the group outlives bash).
    let left_running = Command::new("kill")
        .args(["-0", "--", &format!("-{group}")])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    let _ = Command::new("kill")
        .args(["-KILL", "--", &format!("-{group}")])
        .stderr(Stdio::null())
        .status();
    let _ = child.wait();
    let stdout = std::fs::read_to_string(&stdout_path).unwrap();
    let stderr = std::fs::read_to_string(&stderr_path).unwrap();
    let ran: Vec<usize> = std::fs::read_to_string(&ran_file)
        .unwrap()
        .lines()
        .map(|l| l.parse().unwrap())
        .collect();
    let failed = to_run.iter().find(|line| !ran.contains(line));
    let context = || format!("--- script\n{script}\n--- stdout\n{stdout}\n--- stderr\n{stderr}");
    match status {
        None => panic!("{page}: still running after {HANG_LIMIT:?}\n{}", context()),
        Some(status) if !status.success() => panic!(
            "{page}: the block at line {} failed ({status})\n{}",
            failed.copied().unwrap_or(0),
            context()
        ),
        Some(_) => {}
    }
    if let Some(line) = failed {
        panic!(
            "{page}: the block at line {line} did not run to its end\n{}",
            context()
        );
    }
    assert!(
        !left_running,
        "{page}: its blocks left processes running (background them and stop them, \
         or let them end)\n{}",
        context()
    );
    eprintln!(
        "{page}: {} blocks ran, {marked} not run (marked), in {:.1} s",
        to_run.len(),
        start.elapsed().as_secs_f64()
    );
    Ran {
        stdout,
        counts: (to_run.len(), marked),
    }
}

/// The pages this test runs besides the tutorial: the README, then docs/*.md.
fn pages() -> Vec<String> {
    let mut pages: Vec<String> = std::fs::read_dir(root().join("docs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name.ends_with(".md") && name != "TUTORIAL.md")
        .map(|name| format!("docs/{name}"))
        .collect();
    pages.sort();
    pages.insert(0, "README.md".into());
    pages
}

#[test]
fn the_extraction_sees_every_shell_block_and_its_mark() {
    let blocks = sh_blocks(
        "text\n```sh\na\nb\n```\n```text\nc\n```\n```sh\n# not run by the docs test: no GUI\nd\n```\n",
    )
    .unwrap();
    assert_eq!(
        blocks,
        [
            Block {
                line: 2,
                text: "a\nb\n".into(),
                not_run: None
            },
            Block {
                line: 9,
                text: "# not run by the docs test: no GUI\nd\n".into(),
                not_run: Some("no GUI".into())
            },
        ]
    );
    assert!(
        sh_blocks("```\nls\n```\n")
            .unwrap_err()
            .contains("without a language")
    );
    assert!(sh_blocks("```sh\nls\n").unwrap_err().contains("not closed"));
    assert!(
        sh_blocks("```sh\n# not run by the docs test:\nls\n```\n")
            .unwrap_err()
            .contains("without a reason")
    );
    let script = script(&sh_blocks("```sh\ncargo build --release -p x\nls\n```\n").unwrap());
    assert_eq!(
        script,
        "echo '== the block at line 1'\n# (not run by the docs test) cargo build --release -p x\nls\necho 1 >> \"$DOCS_TEST_RAN\"\n"
    );
    assert_eq!(
        substituted("cargo run --release -p simulation --bin foraging-episode -- \\"),
        "target/release/foraging-episode \\"
    );
    assert_eq!(
        substituted("cargo run --release -p evolution_node -- run experiments/small.toml"),
        "target/release/evolution_node run experiments/small.toml"
    );
}

/// A failing block fails the page, naming it, and a block after it does not run;
/// a page that leaves a process running fails too.
#[test]
fn a_failing_block_or_a_process_left_running_fails_the_page() {
    let dir = tempfile::tempdir().unwrap();
    let page = dir.path().join("page.md");
    std::fs::write(
        &page,
        "```sh\ntrue\n```\n\n```sh\nno-such-command-of-the-docs-test --version\n```\n\n```sh\ntouch after\n```\n",
    )
    .unwrap();
    let relative = page.to_str().unwrap().to_owned();
    let run = std::panic::catch_unwind(|| run_page(&relative, dir.path(), domains::NONE));
    let message = *run.err().unwrap().downcast::<String>().unwrap();
    assert!(message.contains("the block at line 5 failed"), "{message}");
    assert!(message.contains("command not found"), "{message}");
    assert!(!dir.path().join("after").exists());

    std::fs::write(&page, "```sh\nsleep 600 &\n```\n").unwrap();
    let run = std::panic::catch_unwind(|| run_page(&relative, dir.path(), domains::NONE));
    let message = *run.err().unwrap().downcast::<String>().unwrap();
    assert!(message.contains("left processes running"), "{message}");
}

#[test]
fn every_shell_block_of_the_readme_and_docs_runs() {
    let dir = scratch("docs");
    let (mut ran, mut marked) = (0, 0);
    let (pages, domains) = (pages(), domains::DOCS_PAGES);
    assert!(
        pages.len() <= domains.len(),
        "more pages than domains::DOCS_PAGES: give it more"
    );
    for (page, domain) in pages.iter().zip(domains) {
        let result = run_page(page, dir.path(), domain);
        ran += result.counts.0;
        marked += result.counts.1;
    }
    eprintln!("README.md and docs/*.md but the tutorial: {ran} blocks ran, {marked} not run");
    assert!(ran > 0);
}

/// The launch scripts' help is their opening comment, on stdout, with exit code 0.
#[test]
fn the_launch_scripts_print_their_help_and_exit_0() {
    for (script, flag) in [("trial.sh", "--help"), ("distributed_evolution.sh", "-h")] {
        let path = root().join("launch_scripts").join(script);
        let output = Command::new(&path).arg(flag).output().unwrap();
        let stdout = String::from_utf8_lossy(&output.stdout);
        assert!(
            output.status.success(),
            "{script} {flag}: {:?}",
            output.status
        );
        let source = std::fs::read_to_string(&path).unwrap();
        let comment: String = source
            .lines()
            .skip(1)
            .take_while(|l| l.starts_with('#'))
            .map(|l| {
                let text = &l[1..];
                format!("{}\n", text.strip_prefix(' ').unwrap_or(text))
            })
            .collect();
        assert_eq!(stdout, comment, "{script} {flag}");
        assert!(!stdout.contains("set -euo"), "{stdout}");
    }
}

#[test]
fn every_command_of_the_tutorial_runs() {
    let dir = scratch("tutorial");
    let ran = run_page("docs/TUTORIAL.md", dir.path(), domains::DOCS_TUTORIAL);
    let stdout = ran.stdout;
    assert_eq!(ran.counts.1, 0, "every block of the tutorial runs");

    // What the tutorial says the commands show and make. The version string is
    // the binaries' own (they may be built at a later commit than this test when
    // commits land while it runs): this version, a commit, and in every file.
    let version = String::from_utf8(
        Command::new(binary("evolution_node"))
            .arg("--version")
            .output()
            .unwrap()
            .stdout,
    )
    .unwrap();
    let version = version
        .trim_end()
        .strip_prefix("evolution_node ")
        .unwrap()
        .to_owned();
    assert!(
        version.starts_with(&format!("{} (commit ", env!("CARGO_PKG_VERSION"))),
        "{version}"
    );
    let software = format!("foraging {version}");
    assert_eq!(
        msgs::software().split(" (").next(),
        Some(format!("foraging {}", env!("CARGO_PKG_VERSION")).as_str())
    );
    assert!(
        stdout.contains(&format!("evolution_node {version}\n")),
        "{stdout}"
    );
    let file = |name: &str| dir.path().join(name);
    let genome = std::fs::read_to_string(file("generalist.json")).unwrap();
    assert!(genome.contains(&format!("\"software\": \"{software}\"")));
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
    assert!(config.starts_with(&format!("# Resolved experiment, written by {software}\n")));
    let report = std::fs::read_to_string(file("bags/my-experiment/report.md")).unwrap();
    assert!(
        report.starts_with("# Experiment `my-experiment`: report\n"),
        "{report}"
    );
}

/// The paper's grid cost quoted anywhere in the README and docs/*.md (a figure of
/// 10 core-hours or more: the grid's total, not a run's or the post-evaluation's) is
/// the estimate `evolution_node slurm` prints for `experiments/paper.toml`; and the
/// README's BibTeX entry names this version.
#[test]
fn quoted_figures_are_the_tools_own() {
    let dir = tempfile::tempdir().unwrap();
    copy_tree(
        &root().join("experiments"),
        &dir.path().join("experiments"),
        &[],
    );
    let output = Command::new(binary("evolution_node"))
        .args(["slurm", "experiments/paper.toml"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}");
    let estimate = stdout
        .split("(≈ ")
        .nth(1)
        .and_then(|rest| rest.split(" core-hours").next())
        .unwrap_or_else(|| panic!("no estimate in {stdout}"))
        .to_owned();
    let mut quoted = 0;
    for page in pages().iter().chain([&"docs/TUTORIAL.md".to_owned()]) {
        let text = std::fs::read_to_string(root().join(page)).unwrap();
        let text = text.replace('\n', " ");
        let mut rest = text.as_str();
        while let Some(at) = rest.find(" core-hours") {
            let figure = rest[..at]
                .rsplit(|c: char| c.is_whitespace() || c == '*' || c == '(')
                .next()
                .unwrap_or("");
            rest = &rest[at + 1..];
            let value: f64 = match figure.split(['–', '-']).next().unwrap().parse() {
                Ok(value) => value,
                Err(_) => continue,
            };
            if value >= 10.0 {
                assert_eq!(
                    figure, estimate,
                    "{page} quotes {figure} core-hours; evolution_node slurm estimates {estimate}"
                );
                quoted += 1;
            }
        }
    }
    assert!(quoted >= 1, "CLUSTER.md quotes the grid's cost");

    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    let version = env!("CARGO_PKG_VERSION");
    assert!(
        readme.contains(&format!("version = {{{version}}},")),
        "the README's BibTeX entry does not name version {version}"
    );
    let cff = std::fs::read_to_string(root().join("CITATION.cff")).unwrap();
    assert!(cff.contains(&format!("\nversion: {version}\n")));
}
