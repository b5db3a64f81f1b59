//! Helpers shared by the cross-process tests in `tests/tests/`.
//!
//! The node binaries belong to other packages, so cargo does not build them for
//! this crate's tests: [`binary`] runs `cargo build` for them once per test
//! process (same profile and target directory as the running test, `--offline`
//! so it also works inside `netns`) and returns the path. Every DDS test must
//! run inside `../shared/netns` and use its own `ROS_DOMAIN_ID`.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::OnceLock;
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

use controller::network::GENOME_LENGTH;
use controller::{Behaviour, Genome, GenomeFile};

pub mod domains;

/// The directory of the running test's profile (`target/debug` or `target/release`).
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("the test executable's path");
    // target/<profile>/deps/<test>-<hash>
    exe.parent()
        .and_then(Path::parent)
        .expect("a test executable lives in target/<profile>/deps")
        .to_owned()
}

/// Path of the workspace binary `name` (`sim_node`, `controller_node`,
/// `evolution_node`), built first (once per test process) with
/// `cargo build --workspace --bins --offline`: the workspace's feature set, the one
/// `cargo test --workspace` builds with, so nothing is compiled twice.
pub fn binary(name: &str) -> PathBuf {
    static BUILT: OnceLock<()> = OnceLock::new();
    let dir = profile_dir();
    BUILT.get_or_init(|| {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut command = Command::new(cargo);
        without_the_test_package_environment(&mut command);
        command.current_dir(env!("CARGO_MANIFEST_DIR")).args([
            "build",
            "--offline",
            "--quiet",
            "--workspace",
            "--bins",
        ]);
        if dir.file_name().is_some_and(|n| n == "release") {
            command.arg("--release");
        }
        let status = command.status().expect("running cargo build");
        assert!(
            status.success(),
            "cargo build of the workspace binaries failed"
        );
    });
    dir.join(name)
}

/// Removes from `command`'s environment the variables `cargo test` sets for this test
/// process (`CARGO_MANIFEST_DIR`, `CARGO_PKG_NAME`, …), for a command that runs cargo
/// on the workspace (directly, or through colcon).
///
/// ring's build script watches several of them (`cargo:rerun-if-env-changed`), and
/// the target directory is shared with the test build: passed on, they would make
/// cargo build ring, and the DDS stack above it, again with this package's values,
/// and the next plain `cargo test` again with none.
pub fn without_the_test_package_environment(command: &mut Command) {
    for (name, _) in std::env::vars_os() {
        let Some(name) = name.to_str() else { continue };
        if name.starts_with("CARGO_PKG_")
            || name.starts_with("CARGO_MANIFEST_")
            || matches!(
                name,
                "CARGO_CRATE_NAME"
                    | "CARGO_BIN_NAME"
                    | "CARGO_PRIMARY_PACKAGE"
                    | "CARGO_TARGET_TMPDIR"
                    | "OUT_DIR"
            )
        {
            command.env_remove(name);
        }
    }
}

/// The Python interpreter with the test packages (`scripts/test` installs them into
/// `target/python-venv` and names it in `FORAGING_TEST_PYTHON`); fails, saying so,
/// when it cannot import `module`.
pub fn test_python(module: &str) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let python = std::env::var_os("FORAGING_TEST_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("target/python-venv/bin/python"));
    let installed = Command::new(&python)
        .args(["-c", &format!("import {module}")])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        installed,
        "no Python with {module} at {}: run scripts/test, which installs it",
        python.display()
    );
    python
}

/// Decodes every message of the bag at `path` with two independent Python readers
/// (`mcap-ros2-support` with the bag's own schemas, and `rosbags` as rosbag2 tools
/// would) and fails unless both read it, agree field by field and see the QoS.
pub fn assert_python_reads_bag(path: &Path) {
    let python = test_python("rosbags, mcap_ros2");
    let script =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../msgs/tests/read_bag_with_python.py");
    let output = Command::new(python)
        .arg(script)
        .arg(path)
        .output()
        .expect("running read_bag_with_python.py");
    assert!(
        output.status.success(),
        "the Python readers refused {}:\n{}{}",
        path.display(),
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
}

/// Every message of `bag` as (topic, log time, CDR bytes), in file order: what two
/// bags of one trial must hold alike.
pub fn messages_of(bag: &msgs::bag::BagReader) -> Vec<(String, u64, Vec<u8>)> {
    bag.messages()
        .unwrap()
        .map(|m| {
            let m = m.unwrap();
            (m.topic().to_owned(), m.log_time(), m.cdr().to_vec())
        })
        .collect()
}

/// A genome file of `behaviour` whose genes are a fixed function of `seed`
/// (smooth in [−1, 1]), written into `dir`.
pub fn genome_file(dir: &Path, behaviour: Behaviour, seed: u32) -> PathBuf {
    let genes: Vec<f64> = (0..GENOME_LENGTH)
        .map(|k| (k as f64 * 0.618 + f64::from(seed) * 1.7).sin())
        .collect();
    let file = GenomeFile {
        behaviour,
        team_size: 1,
        run: 0,
        generation: 1,
        fitness: 0.0,
        seed: u64::from(seed),
        genome: Genome::from_genes(&genes).expect("506 finite genes"),
    };
    let path = dir.join(format!("{}-{seed}.json", behaviour.name()));
    file.save(&path).expect("writing a genome file");
    path
}

/// An SROS2 keystore in `dir/keystore` with `enclaves`, for DDS `domain`, made
/// by `scripts/make-keystore` (openssl only); its path.
pub fn make_keystore(dir: &Path, domain: u16, enclaves: &[&str]) -> PathBuf {
    let keystore = dir.join("keystore");
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scripts/make-keystore");
    let output = Command::new(script)
        .args(["--domain", &domain.to_string()])
        .arg(&keystore)
        .args(enclaves)
        .output()
        .expect("running scripts/make-keystore");
    assert!(
        output.status.success(),
        "scripts/make-keystore failed:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    keystore
}

/// The environment that makes a node run secured, enforced, from `keystore`, as
/// ROS 2 users set it (`ROS_SECURITY_ENABLE=true`, `ROS_SECURITY_STRATEGY=Enforce`,
/// `ROS_SECURITY_KEYSTORE`); the enclave comes from `--ros-args --enclave` or
/// `ROS_SECURITY_ENCLAVE_OVERRIDE`.
pub fn secured(keystore: &Path) -> Vec<(&'static str, String)> {
    use msgs::ros::security::{ENABLE_VARIABLE, KEYSTORE_VARIABLE, STRATEGY_VARIABLE};
    vec![
        (ENABLE_VARIABLE, "true".into()),
        (STRATEGY_VARIABLE, "Enforce".into()),
        (KEYSTORE_VARIABLE, keystore.display().to_string()),
    ]
}

/// A child process killed (SIGKILL) and reaped when dropped, so a failing
/// test leaves no node behind.
pub struct Node {
    child: Child,
    stderr_lines: Option<Receiver<String>>,
}

impl Node {
    /// Starts `binary` with `args` on DDS domain `domain`; its stdout is
    /// captured, its stderr forwarded line by line to [`Node::stderr_lines`].
    pub fn start(binary: &Path, args: &[&str], domain: u16) -> Node {
        Node::start_with_env::<&str>(binary, args, domain, &[])
    }

    /// [`Node::start`] with the environment variables `env` set too (e.g. a fault
    /// hook's, or [`secured`]'s).
    pub fn start_with_env<V: AsRef<std::ffi::OsStr>>(
        binary: &Path,
        args: &[&str],
        domain: u16,
        env: &[(&str, V)],
    ) -> Node {
        let mut child = Command::new(binary)
            .args(args)
            .env("ROS_DOMAIN_ID", domain.to_string())
            .envs(env.iter().map(|(k, v)| (k, v)))
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap_or_else(|e| panic!("starting {}: {e}", binary.display()));
        let stderr = child.stderr.take().expect("piped stderr");
        let (send, receive) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stderr).lines().map_while(Result::ok) {
                eprintln!("  | {line}");
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        Node {
            child,
            stderr_lines: Some(receive),
        }
    }

    /// The lines the process writes to stderr, as they come.
    pub fn stderr_lines(&mut self) -> Receiver<String> {
        self.stderr_lines.take().expect("stderr taken once")
    }

    /// Process id.
    pub fn id(&self) -> u32 {
        self.child.id()
    }

    /// Waits at most `limit` for the process to exit; its exit status and
    /// stdout, or `None` if it is still running (it is then killed).
    pub fn wait(mut self, limit: Duration) -> Option<(std::process::ExitStatus, String)> {
        let start = std::time::Instant::now();
        loop {
            if let Some(status) = self.child.try_wait().expect("waiting for a node") {
                let mut out = String::new();
                if let Some(mut stdout) = self.child.stdout.take() {
                    std::io::Read::read_to_string(&mut stdout, &mut out).ok();
                }
                return Some((status, out));
            }
            if start.elapsed() > limit {
                return None;
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }

    /// Sends SIGTERM (a clean shutdown) and waits for the exit status.
    pub fn terminate(mut self) -> std::process::ExitStatus {
        let _ = Command::new("kill")
            .args(["-TERM", &self.child.id().to_string()])
            .status();
        self.child.wait().expect("reaping a node")
    }

    /// Kills the process at once (SIGKILL), as a crash would.
    pub fn kill(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

impl Drop for Node {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Starts robot `robot`'s `controller_node` on `domain` with `genome`, placed in
/// `/footbot_<robot>` by a ROS namespace remap (as a launch file does), with
/// `flags` before the ROS arguments.
pub fn controller(genome: &Path, robot: usize, flags: &[&str], domain: u16) -> Node {
    let namespace = format!("__ns:=/footbot_{robot}");
    let mut args = vec!["--genome", genome.to_str().expect("a UTF-8 path")];
    args.extend(flags);
    args.extend(["--ros-args", "-r", &namespace]);
    Node::start(&binary("controller_node"), &args, domain)
}

/// Starts `evolution_node bag record -o output` with `flags` on `domain`.
pub fn bag_record(output: &Path, flags: &[&str], domain: u16) -> Node {
    let mut args = vec![
        "bag",
        "record",
        "-o",
        output.to_str().expect("a UTF-8 path"),
    ];
    args.extend(flags);
    Node::start(&binary("evolution_node"), &args, domain)
}

/// Whether a line containing `what` comes on `lines`, each within `limit` of
/// the one before.
pub fn says(lines: &Receiver<String>, what: &str, limit: Duration) -> bool {
    std::iter::from_fn(|| lines.recv_timeout(limit).ok()).any(|line| line.contains(what))
}

/// The count `key` of a node's JSON line (`sim_node --json`), at any depth.
pub fn json_count(json: &str, key: &str) -> u64 {
    let at = json
        .find(&format!("\"{key}\":"))
        .unwrap_or_else(|| panic!("no {key} in {json}"));
    json[at + key.len() + 3..]
        .chars()
        .take_while(char::is_ascii_digit)
        .collect::<String>()
        .parse()
        .unwrap_or_else(|_| panic!("{key} in {json} is not a count"))
}

/// Whether DDS tests may run here: inside a loopback-only network namespace
/// (`../shared/netns`, whose only interface is `lo`), or anywhere when
/// `FORAGING_DDS_TESTS=1` (a user's own machine, as `scripts/test` sets it there).
/// Otherwise the reason they may not.
pub fn dds_refusal() -> Option<&'static str> {
    // /proc/net/dev lists the interfaces of the calling process's namespace
    // (unlike /sys/class/net, which shows those of the mount's).
    refusal(
        std::env::var("FORAGING_DDS_TESTS").ok().as_deref(),
        std::fs::read_to_string("/proc/net/dev").ok().as_deref(),
    )
}

/// [`dds_refusal`] given `FORAGING_DDS_TESTS` and the table of `/proc/net/dev`.
fn refusal(dds_tests: Option<&str>, net_dev: Option<&str>) -> Option<&'static str> {
    if dds_tests == Some("1") {
        return None;
    }
    let only_loopback = net_dev.is_some_and(|table| {
        table
            .lines()
            .skip(2)
            .filter_map(|line| line.split(':').next())
            .all(|name| name.trim() == "lo")
    });
    (!only_loopback).then_some(
        "not in a loopback-only network namespace, and FORAGING_DDS_TESTS is not 1: \
         this DDS test would multicast on this machine's network. Run the tests with \
         scripts/test (it runs them inside ../shared/netns where that exists, or else \
         with FORAGING_DDS_TESTS=1 and one ROS_DOMAIN_ID per test), or set \
         FORAGING_DDS_TESTS=1 yourself",
    )
}

/// The first line of every DDS test: fails the test `test`, saying why, where DDS
/// tests may not run ([`dds_refusal`]). A DDS test never passes without running.
pub fn require_dds(test: &str) {
    if let Some(reason) = dds_refusal() {
        panic!("{test}: not run: {reason}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEADER: &str = "Inter-|   Receive\n face |bytes    packets\n";

    #[test]
    fn dds_tests_run_only_on_loopback_alone_or_when_told_and_else_say_why() {
        let lo = format!("{HEADER}    lo: 0 0\n");
        let lan = format!("{HEADER}    lo: 0 0\n  eth0: 5 1\n");
        assert_eq!(refusal(None, Some(&lo)), None);
        assert_eq!(refusal(Some("1"), Some(&lan)), None);
        for (told, table) in [
            (None, Some(lan.as_str())),
            (Some("0"), Some(&lan)),
            (None, None),
        ] {
            let reason = refusal(told, table).unwrap();
            assert!(reason.contains("FORAGING_DDS_TESTS"), "{reason}");
        }
    }
}
