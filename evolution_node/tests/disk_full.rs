//! A full disk, for real: a small tmpfs mounted by the test in a private mount
//! namespace (`unshare -m`). The evolution node and the post-evaluation's bag writer
//! stop with the system's reason (`No space left on device`) naming the file, exit 1
//! without a panic, and what they wrote before stays readable: the runs resume on a
//! disk with space to the bytes of an uninterrupted run, and a cut-off bag reads up to
//! its last whole chunk.
//!
//! Skipped, saying why, where mount namespaces are not permitted (not root, or a
//! container without CAP_SYS_ADMIN).

mod support;

use std::path::Path;
use std::process::Command;

use support::{WITH_BAGS, assert_same_run_dirs, bags_under, evolution_node, run_to_end, workspace};

const BIN: &str = env!("CARGO_BIN_EXE_evolution_node");

/// Whether this process may mount a tmpfs in a mount namespace of its own; if not,
/// prints why.
fn mount_namespaces_allowed() -> bool {
    let probe = Command::new("unshare")
        .args(["-m", "--propagation", "private", "sh", "-c"])
        .arg("d=$(mktemp -d) && mount -t tmpfs -o size=64k tmpfs \"$d\" && umount \"$d\" && rmdir \"$d\"")
        .output();
    match probe {
        Ok(output) if output.status.success() => true,
        Ok(output) => {
            eprintln!(
                "SKIPPED: cannot mount a tmpfs in a private mount namespace here (unshare -m: {}): {}",
                output.status,
                String::from_utf8_lossy(&output.stderr).trim()
            );
            false
        }
        Err(error) => {
            eprintln!("SKIPPED: cannot run unshare: {error}");
            false
        }
    }
}

/// Runs `evolution_node <args>` in `dir` inside a private mount namespace with a tmpfs
/// of `size` mounted on `dir/<mount>` (which must exist); before the namespace ends,
/// copies the tmpfs's content to `dir/<saved>` on the real disk. Returns the exit code
/// and standard error of `evolution_node`.
fn run_on_a_full_disk(
    dir: &Path,
    mount: &str,
    size: &str,
    saved: &str,
    args: &str,
) -> (i32, String) {
    let script = format!(
        "set -e\n\
         mount -t tmpfs -o size={size} tmpfs {mount}\n\
         set +e\n\
         \"$BIN\" {args} 2>stderr.txt >/dev/null\n\
         echo $? >status.txt\n\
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
    if !mount_namespaces_allowed() {
        return;
    }
    let (reference, _) = workspace("full-reference");
    run_to_end(reference.path(), &["--threads", "2"]);

    let (full, _) = workspace("full");
    std::fs::create_dir(full.path().join("out")).unwrap();
    // 4 runs of 12 generations write ≈ 1 MB; 192 KiB fills in the middle.
    let (code, stderr) = run_on_a_full_disk(
        full.path(),
        "out",
        "192k",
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
fn a_full_disk_stops_the_bag_writer_with_the_reason_and_its_bag_reads_to_the_last_chunk() {
    if !mount_namespaces_allowed() {
        return;
    }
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
        &format!("{}k", size.div_ceil(4096) * 4),
        "saved-bags",
        "run bags.toml --threads 1 --record all",
    );
    assert_stopped_by_the_full_disk(code, &stderr, &[".mcap"]);

    // Every bag written reads: whole ones whole, the one cut off up to its last chunk
    // (or, cut off before its first bytes, as an empty one). With one thread the
    // trials run one after another, so exactly one bag is cut off: `run` post-evaluates
    // in the threads `--threads` asks for, not in one per core.
    let saved = full.path().join("saved-bags");
    let written = bags_under(&saved);
    assert!(
        !written.is_empty(),
        "no bag was written before the disk was full"
    );
    let mut cut_off = 0;
    for bag in &written {
        let output = evolution_node(
            full.path(),
            &["bag", "info", saved.join(bag).to_str().unwrap()],
        );
        let text = String::from_utf8_lossy(&output.stdout);
        assert!(
            output.status.success(),
            "{}: {}",
            bag.display(),
            String::from_utf8_lossy(&output.stderr)
        );
        if text.contains("INCOMPLETE") {
            assert!(text.contains("messages recovered"), "{text}");
            cut_off += 1;
        }
    }
    assert_eq!(cut_off, 1, "bags cut off, of {written:?}");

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
