//! Bags as a user meets them, through the `evolution_node bag` command line: the
//! committed reference bag, post-evaluation bags, bags whose writer was killed
//! with `kill -9`, independent readers (Python, JavaScript), drawings, and clear
//! errors on bad files. No DDS here (see `bag_play.rs`).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use integration_tests::{assert_python_reads_bag, binary, test_python};

/// The committed reference bag (`scripts/make-reference-bag` regenerates it).
fn reference_bag() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../bags/reference/s2-specialists.mcap")
}

fn bag(args: &[&str]) -> Output {
    Command::new(binary("evolution_node"))
        .arg("bag")
        .args(args)
        .output()
        .expect("running evolution_node bag")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// `bag info` of `path`: its stdout, which must succeed.
fn info(path: &Path) -> String {
    let out = bag(&["info", path.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "bag info failed: {}",
        text(&out.stderr)
    );
    text(&out.stdout)
}

fn resim(path: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["resim", path.to_str().unwrap()];
    args.extend_from_slice(extra);
    bag(&args)
}

/// Decodes every message of `path` with the JavaScript stack Foxglove uses
/// (installed by `scripts/test` with `npm ci --prefix tests`).
fn assert_javascript_reads_bag(path: &Path) {
    let tests = Path::new(env!("CARGO_MANIFEST_DIR"));
    assert!(
        tests.join("node_modules/@mcap/core").is_dir(),
        "no tests/node_modules: run scripts/test, which installs the npm packages (npm ci --prefix tests)"
    );
    let out = Command::new("node")
        .arg(tests.join("js/read_bag.mjs"))
        .arg(path)
        .output()
        .expect("running node (Node.js 20+ is needed for the JavaScript readers)");
    assert!(
        out.status.success(),
        "the JavaScript readers refused {}:\n{}{}",
        path.display(),
        text(&out.stdout),
        text(&out.stderr)
    );
    assert!(text(&out.stdout).contains("ok: "), "{}", text(&out.stdout));
}

/// The number in `label N` of `text`.
fn number_after(text: &str, label: &str) -> u64 {
    let rest = &text[text
        .find(label)
        .unwrap_or_else(|| panic!("no {label:?} in {text}"))
        + label.len()..];
    rest.trim_start()
        .split(|c: char| !c.is_ascii_digit())
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no number after {label:?} in {text}"))
}

#[test]
fn the_reference_bag_is_complete_and_resimulates_identically() {
    let path = reference_bag();
    let report = info(&path);
    assert!(report.contains("state:     complete"), "{report}");
    assert!(
        report.contains("/arena/markers") && report.contains("(transient local)"),
        "{report}"
    );
    assert!(
        report.contains("genomes:  2 embedded; robots: dropper, collector"),
        "{report}"
    );
    let out = resim(&path, &[]);
    let said = text(&out.stdout);
    assert!(
        out.status.success() && said.starts_with("identical: "),
        "the reference bag no longer re-simulates (physics changed? run scripts/make-reference-bag): {said}{}",
        text(&out.stderr)
    );
    assert_eq!(
        number_after(&said, "identical:"),
        number_after(&report, "messages:")
    );
}

#[test]
fn resim_reports_the_first_difference_when_the_physics_changes() {
    // Fewer physics sub-steps per tick: the same controllers, other trajectories.
    let out = resim(&reference_bag(), &["--substeps", "3"]);
    let said = text(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{said}{}", text(&out.stderr));
    assert!(said.starts_with("first difference at message "), "{said}");
    assert!(
        said.contains("(tick ") && said.contains(": recorded ") && said.contains(", re-simulated "),
        "{said}"
    );
    // The markers and tick 0 are the same: the difference comes after tick 0.
    assert!(number_after(&said, "(tick") >= 1, "{said}");
}

#[test]
fn independent_readers_decode_every_message_of_the_reference_bag() {
    assert_python_reads_bag(&reference_bag());
    assert_javascript_reads_bag(&reference_bag());
}

#[test]
fn render_draws_an_animation_and_a_frame_strip() {
    let dir = tempfile::tempdir().unwrap();
    let stem = dir.path().join("trial");
    let out = bag(&[
        "render",
        reference_bag().to_str().unwrap(),
        "-o",
        stem.to_str().unwrap(),
        "--every",
        "10",
        "--strip-frames",
        "3",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let gif = std::fs::read(dir.path().join("trial.gif")).unwrap();
    let png = std::fs::read(dir.path().join("trial-strip.png")).unwrap();
    assert!(gif.starts_with(b"GIF89a"), "not a GIF");
    assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"), "not a PNG");
    // 50 ticks, a frame every 10 from tick 0, and the last: 0, 10, ..., 50.
    assert!(
        text(&out.stdout).contains("(6 frames)"),
        "{}",
        text(&out.stdout)
    );
    // Three panels side by side: the strip is three panels wide (width in the IHDR).
    let width = u32::from_be_bytes(png[16..20].try_into().unwrap());
    let height = u32::from_be_bytes(png[20..24].try_into().unwrap());
    assert!(
        width > height / 2 && width < 3 * height,
        "{width} × {height}"
    );
}

#[test]
fn missing_and_damaged_files_get_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("nope.mcap");
    let out = bag(&["info", missing.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(
        err.contains("cannot read") && err.contains("nope.mcap"),
        "{err}"
    );
    let junk = dir.path().join("junk.mcap");
    std::fs::write(&junk, b"this is not a bag at all").unwrap();
    for command in ["info", "resim", "render", "play"] {
        let out = bag(&[command, junk.to_str().unwrap()]);
        let err = text(&out.stderr);
        assert!(!out.status.success(), "{command} accepted junk");
        assert!(err.contains("is not an MCAP bag"), "{command}: {err}");
        assert!(!err.contains("panicked"), "{command}: {err}");
    }
}

/// Polls until `path` has at least `bytes` bytes (the writer is busy), at most 60 s.
/// Python's `mcap` with `validate_crcs=True`, the reference: "ok N"
/// (messages read) or "error …" for the bag at `path`.
fn python_mcap_reads(path: &Path) -> String {
    let out = Command::new(test_python("mcap"))
        .args([
            "-c",
            "import io, sys\n\
             from mcap.reader import make_reader\n\
             try:\n\
             \x20   r = make_reader(open(sys.argv[1], 'rb'), validate_crcs=True)\n\
             \x20   print('ok', sum(1 for _ in r.iter_messages()))\n\
             except Exception as e:\n\
             \x20   print('error', type(e).__name__, e)\n",
        ])
        .arg(path)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out.stderr));
    text(&out.stdout)
}

/// The reference bag with one flipped bit inside chunk 1 (in its LZ4 data, in
/// its frame's content checksum), or chunk 1's CRC set to 0xdeadbeef: Python's
/// `mcap` (validate_crcs) fails each, and `bag info` says CORRUPT naming chunk 1 and
/// its offset, exit 1; `resim` refuses it.
#[test]
fn a_flipped_bit_is_corrupt_for_python_s_mcap_and_for_bag_info_alike() {
    let good = std::fs::read(reference_bag()).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flipped.mcap");
    assert!(python_mcap_reads(&reference_bag()).starts_with("ok "));
    // Chunk 1, walked by the records' lengths from the leading magic.
    let mut chunks = Vec::new();
    let mut offset = 8;
    while chunks.len() < 2 {
        let length = u64::from_le_bytes(good[offset + 1..offset + 9].try_into().unwrap()) as usize;
        if good[offset] == 0x06 {
            chunks.push((offset, offset + 9 + length));
        }
        offset += 9 + length;
    }
    let (start, end) = chunks[1];
    let crc = start + 9 + 24;
    for (what, at, bytes) in [
        ("LZ4 data", (start + end) / 2, None),
        ("content checksum", end - 1, None),
        ("CRC", crc, Some(0xdead_beef_u32.to_le_bytes())),
    ] {
        let mut bad = good.clone();
        match bytes {
            Some(bytes) => bad[at..at + 4].copy_from_slice(&bytes),
            None => bad[at] ^= 0x01,
        }
        std::fs::write(&path, &bad).unwrap();
        let python = python_mcap_reads(&path);
        assert!(python.starts_with("error "), "{what}: python read {python}");
        let out = bag(&["info", path.to_str().unwrap()]);
        let said = text(&out.stdout);
        assert_eq!(out.status.code(), Some(1), "{what}: {said}");
        assert!(
            said.contains(&format!(
                "state:     CORRUPT: chunk 1 (at byte {start} of the file) is corrupt"
            )),
            "{what}: {said}"
        );
        let out = resim(&path, &[]);
        assert_eq!(out.status.code(), Some(1), "{what}");
        assert!(text(&out.stderr).contains("is corrupt"), "{what}");
    }
}

fn wait_for_size(path: &Path, bytes: u64) {
    let start = Instant::now();
    while std::fs::metadata(path).map_or(0, |m| m.len()) < bytes {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{} did not grow",
            path.display()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// The temporary file `<prefix><random>.tmp` in `dir`, once it is there.
fn wait_for_temporary(dir: &Path, prefix: &str) -> PathBuf {
    let start = Instant::now();
    loop {
        let found = std::fs::read_dir(dir).ok().and_then(|entries| {
            entries.filter_map(Result::ok).map(|e| e.path()).find(|p| {
                let name = p.file_name().unwrap_or_default().to_string_lossy();
                name.starts_with(prefix) && name.ends_with(".tmp")
            })
        });
        if let Some(path) = found {
            return path;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "no {prefix}….tmp in {}",
            dir.display()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// `kill -9` of `child`, as a crash would.
fn kill_9(child: &mut std::process::Child) {
    let status = Command::new("kill")
        .args(["-9", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let _ = child.wait();
}

#[test]
fn a_trial_bag_whose_writer_is_killed_mid_trial_is_read_to_its_last_chunk() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("killed.mcap");
    let genomes = Path::new(env!("CARGO_MANIFEST_DIR")).join("../bags/reference");
    // A trial far too long to end by itself.
    let mut writer = Command::new(binary("foraging-episode"))
        .arg("--dropper")
        .arg(genomes.join("dropper.json"))
        .arg("--collector")
        .arg(genomes.join("collector.json"))
        .args(["--robots", "2", "--seconds", "100000", "--bag"])
        .arg(&path)
        .spawn()
        .unwrap();
    wait_for_size(&path, 400_000);
    kill_9(&mut writer);
    let report = info(&path);
    assert!(report.contains("state:     INCOMPLETE"), "{report}");
    let recovered = number_after(&report, "; ");
    assert!(recovered > 100, "{report}");
    assert_eq!(recovered, number_after(&report, "messages:"));
    // The metadata survived (written and flushed first), and what was recovered is
    // the trial as it ran: the re-simulation agrees with every recovered message.
    assert!(report.contains("seed:     0"), "{report}");
    let out = resim(&path, &[]);
    let said = text(&out.stdout);
    assert!(out.status.success(), "{said}{}", text(&out.stderr));
    assert!(
        said.starts_with(&format!(
            "identical: {recovered} messages (the bag is incomplete"
        )),
        "{said}"
    );
}

/// A tiny experiment in `dir`: 2 s episodes, 2 sub-steps; post-evaluation of S = 2
/// at budgets 2 and 4, 2 trials; `generations` for generalists (half for specialists).
fn tiny_experiment(dir: &Path, generations: u32) -> PathBuf {
    let path = dir.join("tiny.toml");
    let output = dir.join("out");
    std::fs::write(
        &path,
        format!(
            r#"name = "tiny"
seed = 3
output_dir = {output:?}
runs = 1
[ea]
population = 6
[simulation]
substeps_per_tick = 2
episode_seconds = 2
[behaviours.generalist]
team_sizes = [2]
generations = {generations}
[behaviours.dropper]
team_sizes = [1]
generations = {half}
[behaviours.collector]
team_sizes = [1]
generations = {half}
[post_evaluation]
team_sizes = [2]
budgets = [2, 4]
trials = 2
"#,
            half = generations / 2
        ),
    )
    .unwrap();
    path
}

fn evolution_node(args: &[&str]) -> Output {
    Command::new(binary("evolution_node"))
        .args(args)
        .output()
        .expect("running evolution_node")
}

#[test]
fn post_evaluation_records_every_trial_to_a_bag_of_its_own() {
    let dir = tempfile::tempdir().unwrap();
    let experiment = tiny_experiment(dir.path(), 4);
    let out = evolution_node(&["run", experiment.to_str().unwrap(), "--record", "all"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("trial bags:"),
        "{}",
        text(&out.stdout)
    );
    let bags = dir.path().join("out/post_evaluation/bags");
    for strategy in ["generalist", "specialist"] {
        for budget in [2, 4] {
            for trial in 0..2 {
                let path = bags.join(format!("S2/{strategy}/E{budget}/run0-trial{trial}.mcap"));
                assert!(path.is_file(), "{} missing", path.display());
            }
        }
    }
    let one = bags.join("S2/specialist/E4/run0-trial1.mcap");
    let report = info(&one);
    for label in [
        "S: 2",
        "strategy: specialist",
        "budget: 4",
        "run: 0",
        "trial: 1",
        "experiment: tiny",
    ] {
        assert!(report.contains(label), "{label:?} not in {report}");
    }
    assert!(report.contains("robots: dropper, collector"), "{report}");
    assert!(
        report.contains("20 ticks of 0.1 s, 2 physics sub-steps"),
        "{report}"
    );
    // The trial table's C_target is the bag's final status.
    let table = std::fs::read_to_string(dir.path().join("out/post_evaluation/trials.csv")).unwrap();
    assert!(table.lines().count() == 1 + 8, "{table}");
    let out = resim(&one, &[]);
    assert!(
        text(&out.stdout).starts_with("identical: "),
        "{}",
        text(&out.stdout)
    );
    assert_python_reads_bag(&one);
    assert_javascript_reads_bag(&one);

    // `--record none` writes none, and the same trial table.
    std::fs::remove_dir_all(&bags).unwrap();
    let out = evolution_node(&[
        "post-evaluate",
        experiment.to_str().unwrap(),
        "--record",
        "none",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(!bags.exists());
    let again = std::fs::read_to_string(dir.path().join("out/post_evaluation/trials.csv")).unwrap();
    assert_eq!(again, table);

    // `--record failures`: a bag for exactly the trials with C_target = 0.
    let out = evolution_node(&[
        "post-evaluate",
        experiment.to_str().unwrap(),
        "--record",
        "failures",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let mut header = Vec::new();
    for (k, row) in table.lines().enumerate() {
        let cells: Vec<&str> = row.split(',').collect();
        if k == 0 {
            header = cells.iter().map(|c| c.to_string()).collect();
            continue;
        }
        let cell = |name: &str| cells[header.iter().position(|h| h == name).unwrap()];
        let path = bags.join(format!(
            "S{}/{}/E{}/run{}-trial{}.mcap",
            cell("S"),
            cell("strategy"),
            cell("budget"),
            cell("run"),
            cell("trial")
        ));
        assert_eq!(
            path.is_file(),
            cell("c_target") == "0",
            "{}: {row}",
            path.display()
        );
    }
    std::fs::remove_dir_all(&bags).ok();

    // The default, `--record first`: a bag for exactly the first trial of every
    // team, the same trial table, and the way to the rest said.
    let out = evolution_node(&["post-evaluate", experiment.to_str().unwrap()]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stdout).contains("`--record all` records every trial"),
        "{}",
        text(&out.stdout)
    );
    let again = std::fs::read_to_string(dir.path().join("out/post_evaluation/trials.csv")).unwrap();
    assert_eq!(again, table);
    let mut recorded = 0;
    for strategy in ["generalist", "specialist"] {
        for budget in [2, 4] {
            for trial in 0..2 {
                let path = bags.join(format!("S2/{strategy}/E{budget}/run0-trial{trial}.mcap"));
                assert_eq!(path.is_file(), trial == 0, "{}", path.display());
                recorded += usize::from(path.is_file());
            }
        }
    }
    assert_eq!(recorded, 4);
    std::fs::remove_dir_all(&bags).ok();

    // A post-evaluation killed mid-run (trials made long to catch one being
    // written) leaves the bags it finished whole, and the one it was writing in
    // its temporary (renamed over the bag only once whole), readable up to its
    // last chunk; the next post-evaluation removes it.
    let mut writer = Command::new(binary("evolution_node"))
        .args([
            "post-evaluate",
            experiment.to_str().unwrap(),
            "--record",
            "all",
            "--set",
            "simulation.episode_seconds=20000",
        ])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let folder = bags.join("S2/generalist/E2");
    let first = wait_for_temporary(&folder, ".run0-trial0.mcap.");
    wait_for_size(&first, 300_000);
    kill_9(&mut writer);
    assert!(!folder.join("run0-trial0.mcap").exists());
    let report = info(&first);
    assert!(report.contains("state:     INCOMPLETE"), "{report}");
    assert!(number_after(&report, "messages:") > 100, "{report}");
    assert!(report.contains("strategy: generalist"), "{report}");
}

#[test]
fn an_evolution_killed_mid_run_leaves_a_complete_log() {
    let dir = tempfile::tempdir().unwrap();
    let experiment = tiny_experiment(dir.path(), 100_000);
    let mut writer = Command::new(binary("evolution_node"))
        .args([
            "evolve",
            experiment.to_str().unwrap(),
            "--only",
            "generalist",
        ])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let log = dir.path().join("out/evolution/generalist-s2-run0/log.mcap");
    wait_for_size(&log, 1);
    // Let it log a few more generations, then crash it.
    std::thread::sleep(Duration::from_millis(1500));
    kill_9(&mut writer);
    // The log is replaced whole at each snapshot: what is there is complete.
    let report = info(&log);
    assert!(report.contains("state:     complete"), "{report}");
    assert!(report.contains("/evolution/generation"), "{report}");
    assert!(number_after(&report, "messages:") >= 1, "{report}");
    assert!(report.contains("metadata:  experiment, run"), "{report}");
    assert!(report.contains("software:  foraging "), "{report}");
}

/// `evolution_node bag info BAG | head -3`: output into a pipe closed by its
/// reader ends the program quietly with success, as `cat` does, where it used to
/// panic ("failed printing to stdout: Broken pipe", exit 101).
#[test]
fn output_into_a_closed_pipe_is_not_a_panic() {
    let mut child = Command::new(binary("evolution_node"))
        .args(["bag", "info"])
        .arg(reference_bag())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The reader leaves before reading a byte.
    drop(child.stdout.take());
    let output = child.wait_with_output().unwrap();
    assert!(
        output.status.success(),
        "{}: {}",
        output.status,
        text(&output.stderr)
    );
    assert!(!text(&output.stderr).contains("panicked"));
}
