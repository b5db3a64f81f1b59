//! Byte identity across commits: a tiny experiment (tests/golden/tiny.toml, every
//! behaviour, post-evaluation with bags), a genome file extracted from it and an
//! episode trace driven by it are hashed and compared with tests/golden/bytes.sha256.
//!
//! A refactor must leave every digest alone; a change that means to alter outputs
//! re-blesses them with `FORAGING_BLESS=1 cargo test --workspace --test integration
//! golden_bytes::` and says in its commit which bytes changed and why. The software
//! version string (crate version and commit) is written into logs, bags, genome
//! files and reports; its commit is replaced by a fixed token before hashing, so the
//! digests do not move with every commit (the crate version still counts). Bags are
//! compared by what a reader sees in them (`bag_content`), not by their file bytes. Raster figures are left out: their text is drawn with the machine's
//! fonts. Lock files (a run directory's `run.lock`, the output directory's
//! `results.lock`, a part's `<part>.lock`: empty) are not outputs and are only checked
//! to be empty.
//!
//! With `FORAGING_GOLDEN_BIN_DIR=DIR` the binaries are taken from DIR instead of this
//! build: `scripts/check-cross-build` runs the test against a static musl build (another
//! libc and libm, another target), which must give the same digests.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use integration_tests::binary;
use sha2::{Digest, Sha256};

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("golden")
}

/// The binary `name`: from `FORAGING_GOLDEN_BIN_DIR` when set, else this build's.
fn program(name: &str) -> PathBuf {
    match std::env::var_os("FORAGING_GOLDEN_BIN_DIR") {
        Some(dir) => Path::new(&dir).join(name),
        None => binary(name),
    }
}

fn run(name: &str, args: &[&str], dir: &Path) {
    let output = Command::new(program(name))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("running {name}: {e}"));
    assert!(
        output.status.success(),
        "{name} {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
}

/// Every file under `dir` but raster figures, by path relative to `dir`.
fn files(dir: &Path, root: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            files(&path, root, out);
        } else if path.extension().is_some_and(|e| e == "lock") {
            // A lock (evolution_node's run directories and results): empty, not an output.
            assert_eq!(
                std::fs::metadata(&path).unwrap().len(),
                0,
                "{}",
                path.display()
            );
        } else if path.extension().is_none_or(|e| e != "png") {
            out.push(path.strip_prefix(root).unwrap().to_path_buf());
        }
    }
}

/// `bytes` with the commit of every software version string (`(commit <12 hex
/// digits>)`, as `msgs::SOFTWARE_VERSION` writes it) replaced by `(commit COMMIT)`:
/// the binaries under test may come from another build of another commit.
fn without_commits(bytes: &[u8]) -> Vec<u8> {
    const OPEN: &[u8] = b"(commit ";
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let rest = &bytes[i..];
        let id = rest.get(OPEN.len()..OPEN.len() + 13);
        if rest.starts_with(OPEN)
            && id.is_some_and(|id| id[..12].iter().all(u8::is_ascii_hexdigit) && id[12] == b')')
        {
            out.extend_from_slice(b"(commit COMMIT)");
            i += OPEN.len() + 13;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    out
}

/// What a reader of the bag at `path` sees, as bytes: every topic (name, type, QoS,
/// type hash, count), every message (topic, schema, times, sequence, CDR) and every
/// metadata record, each with commits masked. An MCAP file's own bytes cannot be
/// compared across commits: its data-section CRC covers the header, which names the
/// writing software's commit.
fn bag_content(path: &Path) -> Vec<u8> {
    let bag = msgs::bag::BagReader::open(path).unwrap();
    let mut out = format!(
        "{:?}\n{:?}\n",
        bag.topics().unwrap(),
        bag.statistics().unwrap()
    )
    .into_bytes();
    for message in bag.messages().unwrap() {
        let m = message.unwrap();
        out.extend_from_slice(
            format!(
                "{} {} {} {} {}\n",
                m.topic(),
                m.schema_name(),
                m.log_time(),
                m.publish_time(),
                m.sequence()
            )
            .as_bytes(),
        );
        out.extend_from_slice(m.cdr());
    }
    let mut metadata = bag.metadata().unwrap();
    for record in &mut metadata {
        // The `software` record's full commit id.
        if let Some(commit) = record.entries.get_mut("commit") {
            *commit = "COMMIT".to_owned();
        }
    }
    out.extend_from_slice(format!("{metadata:?}").as_bytes());
    without_commits(&out)
}

fn digests(root: &Path) -> BTreeMap<String, String> {
    let mut paths = Vec::new();
    files(root, root, &mut paths);
    paths
        .into_iter()
        .map(|path| {
            let file = root.join(&path);
            let bytes = if path.extension().is_some_and(|e| e == "mcap") {
                bag_content(&file)
            } else {
                without_commits(&std::fs::read(&file).unwrap())
            };
            let digest: String = Sha256::digest(&bytes)
                .iter()
                .map(|b| format!("{b:02x}"))
                .collect();
            (path.to_string_lossy().replace('\\', "/"), digest)
        })
        .collect()
}

#[test]
fn only_the_commit_of_a_version_string_is_masked() {
    let version = format!("x {} y", msgs::SOFTWARE_VERSION);
    let masked = String::from_utf8(without_commits(version.as_bytes())).unwrap();
    assert!(masked.contains("(commit COMMIT) y"), "{masked}");
    assert_eq!(
        without_commits(b"(commit 0123456789ab) (commit 0123) (commit 0123456789abc)"),
        b"(commit COMMIT) (commit 0123) (commit 0123456789abc)"
    );
}

#[test]
fn a_tiny_experiment_its_genome_and_a_trace_keep_their_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path();
    std::fs::copy(golden_dir().join("tiny.toml"), work.join("tiny.toml")).unwrap();
    // Every trial recorded (not the default, the first of each team): all 8 bags pinned.
    run(
        "evolution_node",
        &["run", "tiny.toml", "--record", "all"],
        work,
    );
    let out = work.join("out");
    run(
        "evolution_node",
        &[
            "extract-genome",
            "--best-of-run",
            "-o",
            "out/generalist.genome",
            "out/evolution/generalist-s2-run0",
        ],
        work,
    );
    run(
        "foraging-episode",
        &[
            "--genome",
            "out/generalist.genome",
            "--robots",
            "4",
            "--episode-seed",
            "3",
            "--trace",
            "out/trace.csv",
        ],
        work,
    );

    let found = digests(&out);
    let listing: String = found
        .iter()
        .map(|(path, digest)| format!("{digest}  {path}\n"))
        .collect();
    let golden = golden_dir().join("bytes.sha256");
    if std::env::var_os("FORAGING_BLESS").is_some() {
        std::fs::write(&golden, &listing).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&golden)
        .unwrap_or_else(|e| panic!("{}: {e} (bless with FORAGING_BLESS=1)", golden.display()));
    let differing: Vec<&str> = expected
        .lines()
        .chain(listing.lines())
        .filter(|line| {
            !(expected.lines().any(|l| l == *line) && listing.lines().any(|l| l == *line))
        })
        .collect();
    assert!(
        differing.is_empty(),
        "outputs differ from tests/golden/bytes.sha256 (expected vs found lines):\n{}",
        differing.join("\n")
    );
}
