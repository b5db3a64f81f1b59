//! A full disk, for real: a small tmpfs mounted by the test in a private mount
//! namespace (`unshare -m`). The evolution node, the post-evaluation's bag writer, the
//! post-evaluation's trial table and the report stop with the system's reason (`No
//! space left on device`) naming the file, exit 1 without a panic, and what they wrote
//! before stays readable: the runs resume on a disk with space to the bytes of an
//! uninterrupted run, a cut-off bag reads up to its last whole chunk, and results
//! rewritten on a full disk stay as they were, byte for byte.
//!
//! Where mount namespaces are not permitted (not root, or a container without
//! CAP_SYS_ADMIN) each test fails, saying why: it cannot run, so it does not pass.

use std::path::Path;
use std::process::Command;

use crate::support::{
    WITH_BAGS, assert_same_run_dirs, bags_under, evolution_node, files_under, run_to_end, workspace,
};

const BIN: &str = env!("CARGO_BIN_EXE_evolution_node");

/// Checks that this process may mount a tmpfs in a mount namespace of its own, which
/// every test here needs; fails the test naming why if not (a test that cannot run
/// never passes: CI and `scripts/test` run as root, where `unshare -m` works).
fn require_mount_namespaces() {
    let probe = Command::new("unshare")
        .args(["-m", "--propagation", "private", "sh", "-c"])
        .arg("d=$(mktemp -d) && mount -t tmpfs -o size=64k tmpfs \"$d\" && umount \"$d\" && rmdir \"$d\"")
        .output();
    match probe {
        Ok(output) if output.status.success() => {}
        Ok(output) => panic!(
            "not run: cannot mount a tmpfs in a private mount namespace here (unshare -m: {}: {}); \
             the disk-full tests need root (or CAP_SYS_ADMIN)",
            output.status,
            String::from_utf8_lossy(&output.stderr).trim()
        ),
        Err(error) => panic!("not run: cannot run unshare (util-linux): {error}"),
    }
}

/// The tmpfs a command meets.
enum Disk<'a> {
    /// Empty, of this size (e.g. `192k`).
    Empty(&'a str),
    /// Holding what the directory held, and full to the last page.
    FullOfWhatWasThere,
}

/// Runs `evolution_node <args>` in `dir` inside a private mount namespace with a tmpfs
/// (as `disk` says) mounted on `dir/<mount>` (which must exist); before the namespace
/// ends, copies the tmpfs's content to `dir/<saved>` on the real disk. Returns the exit
/// code and standard error of `evolution_node`.
fn run_on_a_full_disk(
    dir: &Path,
    mount: &str,
    disk: Disk,
    saved: &str,
    args: &str,
) -> (i32, String) {
    let setup = match disk {
        Disk::Empty(size) => format!("mount -t tmpfs -o size={size} tmpfs {mount}\n"),
        Disk::FullOfWhatWasThere => format!(
            "rm -rf .before\n\
             cp -a {mount} .before\n\
             mount -t tmpfs -o size=16m tmpfs {mount}\n\
             cp -a .before/. {mount}/\n\
             dd if=/dev/zero of={mount}/.filler bs=4k 2>/dev/null || true\n"
        ),
    };
    let script = format!(
        "set -e\n\
         {setup}\
         set +e\n\
         \"$BIN\" {args} 2>stderr.txt >/dev/null\n\
         echo $? >status.txt\n\
         rm -f {mount}/.filler\n\
         cp -a {mount} {saved}\n"
    );
    let namespace = Command::new("unshare")
        .args(["-m", "--propagation", "private", "sh", "-c", &script])
        .current_dir(dir)
        .env("BIN", BIN)
        .output()
        .unwrap();
    assert!(
        namespace.status.success(),
        "the namespace's script failed: {}",
        String::from_utf8_lossy(&namespace.stderr)
    );
    let status = std::fs::read_to_string(dir.join("status.txt")).unwrap();
    let stderr = std::fs::read_to_string(dir.join("stderr.txt")).unwrap();
    (status.trim().parse().unwrap(), stderr)
}

/// Exit 1 with the system's reason naming a file among `files`, and no panic.
fn assert_stopped_by_the_full_disk(code: i32, stderr: &str, files: &[&str]) {
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("No space left on device"), "{stderr}");
    assert!(
        files.iter().any(|file| stderr.contains(file)),
        "no file among {files:?} named: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn a_full_disk_stops_the_evolution_with_the_reason_and_the_runs_resume_where_there_is_space() {
    require_mount_namespaces();
    let (reference, _) = workspace("full-reference");
    run_to_end(reference.path(), &["--threads", "2"]);

    let (full, _) = workspace("full");
    std::fs::create_dir(full.path().join("out")).unwrap();
    // 4 runs of 12 generations write ≈ 1 MB; 192 KiB fills in the middle.
    let (code, stderr) = run_on_a_full_disk(
        full.path(),
        "out",
        Disk::Empty("192k"),
        "saved",
        "evolve tiny.toml --threads 2",
    );
    assert_stopped_by_the_full_disk(
        code,
        &stderr,
        &[
            "generations.jsonl",
            "checkpoint.json",
            "config.toml",
            "log.mcap",
            "stats.csv",
            "run.lock",
        ],
    );

    // What was written reads back: every checkpoint, and at least one run is partial.
    std::fs::remove_dir(full.path().join("out")).unwrap();
    std::fs::rename(full.path().join("saved"), full.path().join("out")).unwrap();
    let status = evolution_node(full.path(), &["status", "tiny.toml"]);
    let text = String::from_utf8_lossy(&status.stdout);
    assert!(
        status.status.success(),
        "{}",
        String::from_utf8_lossy(&status.stderr)
    );
    assert!(text.contains("partial"), "{text}");
    // On a disk with space the runs resume to the uninterrupted bytes.
    run_to_end(full.path(), &["--threads", "2", "--resume"]);
    assert_same_run_dirs(reference.path(), full.path());
}

#[test]
fn a_full_disk_stops_the_bag_writer_with_the_reason_and_leaves_only_whole_bags() {
    require_mount_namespaces();
    let run = ["run", "bags.toml", "--threads", "2", "--record", "all"];
    let reference = tempfile::Builder::new()
        .prefix("bags-reference")
        .tempdir()
        .unwrap();
    std::fs::write(reference.path().join("bags.toml"), WITH_BAGS).unwrap();
    let output = evolution_node(reference.path(), &run);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let bags = "out/post_evaluation/bags";
    let reference_bags = bags_under(&reference.path().join(bags));
    assert_eq!(reference_bags.len(), 8, "{reference_bags:?}");

    let full = tempfile::Builder::new()
        .prefix("bags-full")
        .tempdir()
        .unwrap();
    std::fs::write(full.path().join("bags.toml"), WITH_BAGS).unwrap();
    let evolved = evolution_node(full.path(), &["evolve", "bags.toml", "--threads", "2"]);
    assert!(
        evolved.status.success(),
        "{}",
        String::from_utf8_lossy(&evolved.stderr)
    );
    std::fs::create_dir_all(full.path().join(bags)).unwrap();
    // Room for a bag and a half: the second bag's writer meets the full disk.
    let size = std::fs::metadata(reference.path().join(bags).join(&reference_bags[0]))
        .unwrap()
        .len()
        * 3
        / 2;
    let (code, stderr) = run_on_a_full_disk(
        full.path(),
        bags,
        Disk::Empty(&format!("{}k", size.div_ceil(4096) * 4)),
        "saved-bags",
        "run bags.toml --threads 1 --record all",
    );
    assert_stopped_by_the_full_disk(code, &stderr, &[".mcap"]);

    // Every bag under its name is whole: the one whose writer met the full disk was
    // written under a temporary name, which is removed on the error (a kill would
    // leave it, for the next post-evaluation to sweep), so none is cut off.
    let saved = full.path().join("saved-bags");
    let written = bags_under(&saved);
    assert!(
        !written.is_empty(),
        "no bag was written before the disk was full"
    );
    for bag in &written {
        let output = evolution_node(
            full.path(),
            &["bag", "info", saved.join(bag).to_str().unwrap()],
        );
        let text = String::from_utf8_lossy(&output.stdout);
        assert!(
            output.status.success() && text.contains("state:     complete"),
            "{}: {text}{}",
            bag.display(),
            String::from_utf8_lossy(&output.stderr)
        );
    }
    let left: Vec<_> = files_under(&saved)
        .into_iter()
        .filter(|p| p.to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "temporaries left: {left:?}");

    // With space again the same command finishes with the reference's bags.
    std::fs::remove_dir_all(full.path().join(bags)).unwrap();
    let output = evolution_node(full.path(), &run);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let trials = "out/post_evaluation/trials.csv";
    assert_eq!(
        std::fs::read(full.path().join(trials)).unwrap(),
        std::fs::read(reference.path().join(trials)).unwrap()
    );
    assert_eq!(bags_under(&full.path().join(bags)), reference_bags);
    for bag in &reference_bags {
        assert!(
            std::fs::read(full.path().join(bags).join(bag)).unwrap()
                == std::fs::read(reference.path().join(bags).join(bag)).unwrap(),
            "{} differs",
            bag.display()
        );
    }
}

/// Every file under `dir`, relative to it, with its bytes, sorted.
fn tree(dir: &Path) -> Vec<(std::path::PathBuf, Vec<u8>)> {
    files_under(dir)
        .into_iter()
        .map(|path| {
            let bytes = std::fs::read(dir.join(&path)).unwrap();
            (path, bytes)
        })
        .collect()
}

#[test]
fn a_full_disk_stops_post_evaluation_and_report_with_the_reason_and_the_old_results_stay_whole() {
    require_mount_namespaces();
    let dir = tempfile::Builder::new()
        .prefix("results-full")
        .tempdir()
        .unwrap();
    std::fs::write(dir.path().join("bags.toml"), WITH_BAGS).unwrap();
    let output = evolution_node(
        dir.path(),
        &["run", "bags.toml", "--threads", "2", "--record", "none"],
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let results = tree(&dir.path().join("out"));
    // Each command rewrites the results on a disk that holds them and nothing more: it
    // stops at its first write, naming the file, and leaves every file as it was (no
    // torn table, figure or report, no temporary file).
    for (command, files) in [
        ("post-evaluate bags.toml --record none", &["trials.csv"][..]),
        (
            "report bags.toml",
            &[".svg", ".png", "summary.csv", "report.md"][..],
        ),
    ] {
        let saved = format!("saved-{}", command.split(' ').next().unwrap());
        let (code, stderr) =
            run_on_a_full_disk(dir.path(), "out", Disk::FullOfWhatWasThere, &saved, command);
        assert_stopped_by_the_full_disk(code, &stderr, files);
        let after = tree(&dir.path().join(&saved));
        let names = |t: &[(std::path::PathBuf, Vec<u8>)]| -> Vec<_> {
            t.iter().map(|(path, _)| path.clone()).collect()
        };
        assert_eq!(names(&after), names(&results), "{command}");
        for ((path, bytes), (_, before)) in after.iter().zip(&results) {
            assert!(bytes == before, "{command}: {} changed", path.display());
        }
    }
    // With space, both write the same results again.
    for command in [
        &["post-evaluate", "bags.toml", "--record", "none"][..],
        &["report", "bags.toml"][..],
    ] {
        let output = evolution_node(dir.path(), command);
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
    }
    assert!(tree(&dir.path().join("out")) == results);
}
