//! Integrity (docs/RELIABILITY.md), with the binary: a flipped bit in an evolution log or a
//! trial bag stops every command that reads it with a clear error (C1); `bag
//! resim` of a bag with nothing readable is an error (S2); a re-run of
//! post-evaluate killed mid-bag leaves the complete bags (C2); temporaries left by
//! kills are swept by the command that owns them (C3); a deleted `log.mcap` is
//! reported by `status` and written again, byte for byte, by `--resume` (U6);
//! `status` and `slurm` refuse a directory evolved with another configuration, as
//! `run` does (S1).
//!
//! The damaged files are made here by flipping bytes of freshly written ones at
//! offsets computed from their records.

use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::Output;

use crate::support::{
    POST_EVALUATE_EVERY_TRIAL, WITH_BAGS, bags_under, evolution_node, files_under,
};

/// A directory with `bags.toml` ([`WITH_BAGS`]) evolved, post-evaluated with
/// every trial recorded, and reported.
fn evaluated(name: &str) -> tempfile::TempDir {
    let dir = tempfile::Builder::new().prefix(name).tempdir().unwrap();
    std::fs::write(dir.path().join("bags.toml"), WITH_BAGS).unwrap();
    succeeds(
        dir.path(),
        &["run", "bags.toml", "--threads", "2", "--record", "all"],
    );
    dir
}

fn text(output: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    )
}

fn succeeds(dir: &Path, args: &[&str]) -> String {
    let output = evolution_node(dir, args);
    assert!(output.status.success(), "{args:?}: {}", text(&output));
    text(&output)
}

/// Runs `args`, which must fail (exit 1, not a signal or panic); returns what it said.
fn fails(dir: &Path, args: &[&str]) -> String {
    let output = evolution_node(dir, args);
    assert_eq!(output.status.code(), Some(1), "{args:?}: {}", text(&output));
    text(&output)
}

/// The offsets of the chunk records of the MCAP file `bytes`, walked by their
/// lengths from the leading magic to the data end record.
fn chunk_offsets(bytes: &[u8]) -> Vec<(usize, usize)> {
    let mut chunks = Vec::new();
    let mut offset = 8;
    while offset + 9 <= bytes.len() {
        let opcode = bytes[offset];
        let length = u64::from_le_bytes(bytes[offset + 1..offset + 9].try_into().unwrap()) as usize;
        match opcode {
            0x06 => chunks.push((offset, offset + 9 + length)),
            0x0F => break,
            _ => {}
        }
        offset += 9 + length;
    }
    chunks
}

/// Flips a bit in the middle of the compressed bytes of chunk `index` of the file
/// at `path`; returns the chunk's offset.
fn flip_in_chunk(path: &Path, index: usize) -> usize {
    let mut bytes = std::fs::read(path).unwrap();
    let (start, end) = chunk_offsets(&bytes)[index];
    bytes[(start + end) / 2 + 20] ^= 0x04;
    std::fs::write(path, bytes).unwrap();
    start
}

fn read(path: &Path) -> Vec<u8> {
    std::fs::read(path).unwrap()
}

#[test]
fn a_flipped_bit_in_an_evolution_log_stops_extract_post_evaluate_and_report() {
    let dir = evaluated("integrity-log");
    let root = dir.path();
    let run = "out/evolution/generalist-s2-run0";
    let log = root.join(run).join("log.mcap");
    let trials = root.join("out/post_evaluation/trials.csv");
    let report = root.join("out/report.md");
    let (trials_before, report_before) = (read(&trials), read(&report));
    let offset = flip_in_chunk(&log, 0);
    let said = format!("chunk 0 (at byte {offset} of the file) is corrupt");

    let extract = fails(
        root,
        &["extract-genome", run, "--best-of-run", "-o", "g.json"],
    );
    assert!(
        extract.contains(&said) && extract.contains("log.mcap"),
        "{extract}"
    );
    assert!(!root.join("g.json").exists());
    for args in [
        &["post-evaluate", "bags.toml", "--record", "none"][..],
        &["report", "bags.toml"],
    ] {
        let error = fails(root, args);
        assert!(error.contains(&said), "{args:?}: {error}");
    }
    assert_eq!(read(&trials), trials_before, "trials.csv changed");
    assert_eq!(read(&report), report_before, "report.md changed");

    let info = fails(root, &["bag", "info", log.to_str().unwrap()]);
    assert!(
        info.contains("state:     CORRUPT: ") && info.contains(&said),
        "{info}"
    );
}

#[test]
fn a_flipped_bit_in_a_trial_bag_is_corrupt_and_resim_of_nothing_is_an_error() {
    let dir = evaluated("integrity-bag");
    let root = dir.path();
    let bags = root.join("out/post_evaluation/bags");
    let bag = bags.join(&bags_under(&bags)[0]);
    let good = read(&bag);
    let bag_arg = bag.to_str().unwrap();
    assert!(succeeds(root, &["bag", "info", bag_arg]).contains("state:     complete"));
    succeeds(root, &["bag", "resim", bag_arg]);

    let chunks = chunk_offsets(&good);
    assert!(chunks.len() >= 2, "{chunks:?}");
    let offset = flip_in_chunk(&bag, 1);
    let said = format!("chunk 1 (at byte {offset} of the file) is corrupt");
    let info = fails(root, &["bag", "info", bag_arg]);
    assert!(
        info.contains("state:     CORRUPT: ") && info.contains(&said),
        "{info}"
    );
    for command in ["resim", "render"] {
        let error = fails(root, &["bag", command, bag_arg]);
        assert!(error.contains(&said), "{command}: {error}");
        assert!(!error.contains("differs"), "{command}: {error}");
    }

    // Cut inside its second chunk: the first holds the declarations only, so not
    // one message can be read. A torn bag, not a corrupt one.
    std::fs::write(&bag, &good[..chunks[1].0 + 30]).unwrap();
    let info = succeeds(root, &["bag", "info", bag_arg]);
    assert!(
        info.contains("INCOMPLETE") && info.contains("0 messages recovered"),
        "{info}"
    );
    let resim = fails(root, &["bag", "resim", bag_arg]);
    assert!(resim.contains("no message could be read"), "{resim}");
    assert!(!resim.contains("identical"), "{resim}");

    // Cut inside its trial metadata record (U3). Before: "holds no trial metadata
    // record: it is not a trial recording (an evolution log?)" and "stopped
    // mid-chunk".
    let metadata = first_metadata_record(&good);
    std::fs::write(&bag, &good[..metadata + 40]).unwrap();
    let said = "the file ends inside a metadata record (its writer stopped writing it)";
    let info = succeeds(root, &["bag", "info", bag_arg]);
    assert!(info.contains("INCOMPLETE") && info.contains(said), "{info}");
    let resim = fails(root, &["bag", "resim", bag_arg]);
    assert!(
        resim.contains("no trial metadata record could be read") && resim.contains(said),
        "{resim}"
    );
    assert!(!resim.contains("evolution log"), "{resim}");
}

/// The offset of the first metadata record of the MCAP file `bytes`.
fn first_metadata_record(bytes: &[u8]) -> usize {
    let mut offset = 8;
    loop {
        let length = u64::from_le_bytes(bytes[offset + 1..offset + 9].try_into().unwrap());
        if bytes[offset] == 0x0C {
            return offset;
        }
        offset += 9 + length as usize;
    }
}

/// Every bag under `dir`, with its bytes.
fn bag_bytes(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    bags_under(dir)
        .into_iter()
        .map(|bag| {
            let bytes = read(&dir.join(&bag));
            (bag, bytes)
        })
        .collect()
}

/// The temporary files (`.<name>.<random>.tmp`) under `dir`.
fn temporaries(dir: &Path) -> Vec<PathBuf> {
    files_under(dir)
        .into_iter()
        .filter(|p| {
            let name = p.file_name().unwrap().to_string_lossy();
            name.starts_with('.') && name.ends_with(".tmp")
        })
        .collect()
}

#[test]
fn a_kill_during_a_re_run_of_post_evaluate_leaves_every_bag_whole_and_its_temporary_is_swept() {
    let dir = evaluated("integrity-rerun");
    let root = dir.path();
    let bags = root.join("out/post_evaluation/bags");
    let before = bag_bytes(&bags);
    assert_eq!(before.len(), 8);
    let killed = std::process::Command::new(env!("CARGO_BIN_EXE_evolution_node"))
        .current_dir(root)
        .args(POST_EVALUATE_EVERY_TRIAL)
        .env("FORAGING_KILL_AT", "before-rename@run0-trial1.mcap:1")
        .output()
        .unwrap();
    assert_eq!(killed.status.signal(), Some(9), "{}", text(&killed));
    assert_eq!(bag_bytes(&bags), before, "a bag changed");
    let left = temporaries(&bags);
    assert_eq!(left.len(), 1, "{left:?}");
    assert!(
        left[0]
            .file_name()
            .unwrap()
            .to_string_lossy()
            .starts_with(".run0-trial1.mcap."),
        "{left:?}"
    );
    succeeds(root, &POST_EVALUATE_EVERY_TRIAL);
    assert_eq!(temporaries(&bags), Vec::<PathBuf>::new());
    assert_eq!(bag_bytes(&bags), before, "the re-run's bags differ");
}

#[test]
fn temporaries_left_by_kills_are_swept_by_the_command_that_owns_them_and_nothing_else() {
    let dir = evaluated("integrity-sweep");
    let root = dir.path();
    let out = root.join("out");
    let report = read(&out.join("report.md"));
    // A real kill of `report` before its rename leaves a temporary report.
    let killed = std::process::Command::new(env!("CARGO_BIN_EXE_evolution_node"))
        .current_dir(root)
        .args(["report", "bags.toml"])
        .env("FORAGING_KILL_AT", "before-rename@report.md:1")
        .output()
        .unwrap();
    assert_eq!(killed.status.signal(), Some(9), "{}", text(&killed));
    assert_eq!(temporaries(&out).len(), 1, "{:?}", temporaries(&out));
    // And what other kills leave, planted, beside names that are not ours.
    let bag_dir = out.join("post_evaluation/bags/S2/generalist/E2");
    let ours = [
        out.join("figures/.fitness.png.Ab3dE1.tmp"),
        out.join("figures/.budget.svg.Q9.tmp"),
        out.join("post_evaluation/.summary.csv.x1Y2z3.tmp"),
        out.join(".report.md.a1.tmp"),
        out.join("post_evaluation/.trials.csv.ZZ9.tmp"),
        bag_dir.join(".run0-trial0.mcap.k3J9.tmp"),
    ];
    let not_ours = [
        out.join("figures/.notes.tmp"),
        out.join("figures/fitness.png.bak"),
        out.join(".report.md.tmp"),
        out.join("post_evaluation/.other.csv.x1.tmp"),
        bag_dir.join(".run0-trial0.mcap.tmp"),
        bag_dir.join(".mine.mcap.k3J9.tmp"),
    ];
    for path in ours.iter().chain(&not_ours) {
        std::fs::write(path, b"left").unwrap();
    }
    succeeds(root, &["report", "bags.toml"]);
    assert_eq!(read(&out.join("report.md")), report);
    for path in &ours[..4] {
        assert!(!path.exists(), "{} survived `report`", path.display());
    }
    // Ours of the post-evaluation (2) and the look-alikes named like temporaries (5).
    assert_eq!(temporaries(&out).len(), 2 + 5, "{:?}", temporaries(&out));
    succeeds(root, &["post-evaluate", "bags.toml", "--record", "none"]);
    for path in &ours {
        assert!(!path.exists(), "{} survived", path.display());
    }
    for path in &not_ours {
        assert!(path.exists(), "{} was removed", path.display());
    }
}

#[test]
fn a_deleted_log_is_reported_missing_and_resume_writes_it_again_byte_for_byte() {
    let dir = tempfile::Builder::new()
        .prefix("integrity-log-gone")
        .tempdir()
        .unwrap();
    let root = dir.path();
    std::fs::write(root.join("bags.toml"), WITH_BAGS).unwrap();
    succeeds(root, &["evolve", "bags.toml", "--threads", "2"]);
    let run = root.join("out/evolution/dropper-s1-run0");
    let (log, stats) = (read(&run.join("log.mcap")), read(&run.join("stats.csv")));
    std::fs::remove_file(run.join("log.mcap")).unwrap();

    let status = succeeds(root, &["status", "bags.toml"]);
    assert!(
        status.contains("dropper-s1-run0 (2/2 generations), but its log.mcap is missing"),
        "{status}"
    );
    assert!(!status.contains("complete: nothing missing"), "{status}");
    assert!(
        status.contains("run dropper-s1-run0: its log.mcap"),
        "{status}"
    );

    let refused = fails(root, &["evolve", "bags.toml"]);
    assert!(
        refused.contains("log.mcap is missing; pass --resume"),
        "{refused}"
    );
    let resumed = succeeds(root, &["evolve", "bags.toml", "--resume"]);
    assert!(
        resumed.contains("written again from its journal"),
        "{resumed}"
    );
    assert_eq!(read(&run.join("log.mcap")), log, "log.mcap differs");
    assert_eq!(read(&run.join("stats.csv")), stats);
    let status = succeeds(root, &["status", "bags.toml"]);
    assert!(!status.contains("log.mcap"), "{status}");

    // A journal that lost generations cannot give them back: refused.
    std::fs::remove_file(run.join("log.mcap")).unwrap();
    let journal = read(&run.join("generations.jsonl"));
    let first_line = journal.iter().position(|&b| b == b'\n').unwrap() + 1;
    std::fs::write(run.join("generations.jsonl"), &journal[..first_line]).unwrap();
    let refused = fails(root, &["evolve", "bags.toml", "--resume"]);
    assert!(
        refused.contains("its journal holds 1 of its 2 generations: it cannot be written again"),
        "{refused}"
    );
    assert!(!run.join("log.mcap").exists());
}

#[test]
fn status_and_slurm_refuse_a_directory_of_another_configuration_as_run_does() {
    let dir = tempfile::Builder::new()
        .prefix("integrity-other-config")
        .tempdir()
        .unwrap();
    let root = dir.path();
    std::fs::write(root.join("bags.toml"), WITH_BAGS).unwrap();
    succeeds(
        root,
        &["run", "bags.toml", "--threads", "2", "--record", "none"],
    );
    let status = succeeds(root, &["status", "bags.toml"]);
    assert!(status.contains("complete: nothing missing"), "{status}");

    // The generalists evolved 4 generations; this configuration asks for 8.
    let other = ["--set", "behaviours.generalist.generations=8"];
    let refusal = "out/evolution/generalist-s2-run0 was started with another configuration \
                   (its config.toml differs from this experiment's)";
    let by_run = fails(root, &[&["run", "bags.toml"][..], &other].concat());
    assert!(by_run.contains(refusal), "{by_run}");
    for command in [
        &["status", "bags.toml"][..],
        &["slurm", "bags.toml"],
        &["slurm", "bags.toml", "--submit"],
    ] {
        let said = fails(root, &[command, &other].concat());
        assert!(said.contains(refusal), "{command:?}: {said}");
        assert!(!said.contains("8/8 generations"), "{command:?}: {said}");
        assert!(!said.contains("nothing"), "{command:?}: {said}");
    }
    assert!(!root.join("out/slurm").exists(), "slurm wrote its scripts");
}

/// Runs `args`, which clap or the command refuses before any work (exit 1 or 2,
/// never 101, a panic); returns what it said.
fn refused(args: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let output = evolution_node(dir.path(), args);
    let code = output.status.code();
    assert!(
        matches!(code, Some(1 | 2)),
        "{args:?} exited {code:?}: {}",
        text(&output)
    );
    text(&output)
}

#[test]
fn huge_seconds_and_tiny_rates_are_refused_with_their_bound_not_a_panic() {
    let said = refused(&["evolve", "tiny.toml", "--batch-timeout", "1e300"]);
    assert!(
        said.contains(
            "--batch-timeout must be a number of seconds > 0, at most 31622400 (a year), got 1e300"
        ),
        "{said}"
    );
    let said = refused(&["evolve", "tiny.toml", "--discovery-timeout", "0"]);
    assert!(
        said.contains(
            "--discovery-timeout must be a number of seconds > 0, at most 31622400 (a year), got 0"
        ),
        "{said}"
    );
    // Checked before the bag is opened or a DDS participant is started.
    let said = refused(&["bag", "play", "none.mcap", "--rate", "1e-300"]);
    assert!(
        said.contains("--rate must be a factor from 0.001 to 1000, got 1e-300"),
        "{said}"
    );
    let said = refused(&[
        "bag",
        "play",
        "none.mcap",
        "--wait-for-subscribers",
        "1e300",
    ]);
    assert!(
        said.contains("--wait-for-subscribers must be a number of seconds >= 0, at most"),
        "{said}"
    );
    let said = refused(&["bag", "record", "-o", "out.mcap", "--duration", "1e300"]);
    assert!(
        said.contains("--duration must be a number of seconds > 0, at most"),
        "{said}"
    );
}

#[test]
fn a_flipped_bit_in_the_trial_table_stops_status_and_report_naming_its_checksum() {
    let dir = evaluated("integrity-table");
    let root = dir.path();
    let table = root.join("out/post_evaluation/trials.csv");
    let checksum = root.join("out/post_evaluation/trials.csv.sha256");
    let line = std::fs::read_to_string(&checksum).unwrap();
    assert!(
        line.ends_with("  trials.csv\n") && line.len() == 64 + 2 + 10 + 1,
        "{line:?}"
    );
    assert!(std::fs::read_to_string(root.join("out/post_evaluation/summary.csv.sha256")).is_ok());
    let report = read(&root.join("out/report.md"));
    // The last digit of the table: still a digit with its lowest bit flipped, so
    // the table still parses, with another C_target.
    let mut bytes = read(&table);
    let at = bytes.iter().rposition(u8::is_ascii_digit).unwrap();
    bytes[at] ^= 0x01;
    assert!(bytes[at].is_ascii_digit());
    std::fs::write(&table, &bytes).unwrap();
    for command in ["status", "report"] {
        let said = fails(root, &[command, "bags.toml"]);
        assert!(
            said.contains("out/post_evaluation/trials.csv does not match its checksum out/post_evaluation/trials.csv.sha256"),
            "{command}: {said}"
        );
    }
    assert_eq!(read(&root.join("out/report.md")), report);
}

#[test]
fn a_kill_during_bag_render_leaves_the_earlier_drawings_whole_and_the_next_render_sweeps_it() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path();
    let reference =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../bags/reference/s2-specialists.mcap");
    std::fs::copy(&reference, root.join("trial.mcap")).unwrap();
    let render = ["bag", "render", "trial.mcap", "--every", "10"];
    succeeds(root, &render);
    let drawings = || {
        [
            read(&root.join("trial.gif")),
            read(&root.join("trial-strip.png")),
        ]
    };
    let before = drawings();
    for point in ["before-rename@trial.gif:1", "temp-half@trial-strip.png:1"] {
        let killed = std::process::Command::new(env!("CARGO_BIN_EXE_evolution_node"))
            .current_dir(root)
            .args(render)
            .env("FORAGING_KILL_AT", point)
            .output()
            .unwrap();
        assert_eq!(
            killed.status.signal(),
            Some(9),
            "{point}: {}",
            text(&killed)
        );
        assert!(drawings() == before, "{point}: a drawing changed");
        assert_eq!(
            temporaries(root).len(),
            1,
            "{point}: {:?}",
            temporaries(root)
        );
        succeeds(root, &render);
        assert_eq!(temporaries(root), Vec::<PathBuf>::new(), "{point}");
        assert!(drawings() == before, "{point}: the re-render differs");
    }
}

#[test]
fn a_bag_of_an_older_message_definition_is_named_so_not_a_difference_of_the_physics() {
    // The reference bag as written before FootBotSensors and WheelVelocities had their
    // trial id (commit 41fcee55d525).
    let dir = tempfile::tempdir().unwrap();
    let old = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/before-trial-ids.mcap");
    let said = fails(dir.path(), &["bag", "resim", old.to_str().unwrap()]);
    assert!(
        said.contains("follows another definition than this version's")
            && said.contains("written by foraging 0.1.0 (commit 41fcee55d525)"),
        "{said}"
    );
    assert!(!said.contains("first difference"), "{said}");
}
