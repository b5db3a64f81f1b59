//! The node crates are colcon packages: the real `colcon` (with `colcon-ros-cargo`
//! and `cargo-ament-build`, which `scripts/test` installs) identifies them as
//! `ament_cargo` packages and builds one into an install tree that ament's own
//! Python index (`ament_index_python`) finds, with the executable where `ros2 run`
//! looks for it. No ROS installation is needed for the Rust packages.

use std::path::{Path, PathBuf};
use std::process::Command;

use integration_tests::{test_python, without_the_test_package_environment};

/// The repository's root.
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

/// `colcon` of the test virtual environment, with `cargo ament-build` on PATH.
fn colcon() -> Command {
    let python = test_python("colcon_ros_cargo");
    let bin = python.parent().unwrap().to_owned();
    let tools = root().join("target/cargo-tools/bin");
    assert!(
        tools.join("cargo-ament-build").is_file(),
        "no cargo-ament-build in {}: run scripts/test, which installs it",
        tools.display()
    );
    let path = std::env::var_os("PATH").unwrap_or_default();
    let mut paths = vec![tools, bin.clone()];
    paths.extend(std::env::split_paths(&path));
    let mut command = Command::new(bin.join("colcon"));
    command.env("PATH", std::env::join_paths(paths).unwrap());
    without_the_test_package_environment(&mut command);
    command
}

/// Debian's Python with `python3-ament-index` (`scripts/test` installs it).
fn ament_python() -> PathBuf {
    let python = PathBuf::from(
        std::env::var_os("FORAGING_AMENT_PYTHON").unwrap_or_else(|| "/usr/bin/python3".into()),
    );
    let found = Command::new(&python)
        .args(["-c", "import ament_index_python"])
        .status()
        .is_ok_and(|s| s.success());
    assert!(
        found,
        "no ament_index_python for {}: run scripts/test, which installs python3-ament-index",
        python.display()
    );
    python
}

#[test]
fn colcon_sees_three_ament_cargo_packages_and_the_interface_package() {
    let dir = tempfile::tempdir().unwrap();
    let output = colcon()
        .current_dir(dir.path())
        .args(["--log-base", "log", "list", "--base-paths"])
        .arg(root())
        .output()
        .expect("running colcon list");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stdout}{stderr}");
    let packages: Vec<(&str, &str)> = stdout
        .lines()
        .filter_map(|l| {
            let cells: Vec<&str> = l.split('\t').collect();
            // `(ros.ament_cargo)` or `(ament_cargo)`, depending on which colcon
            // extension identified it first.
            (cells.len() == 3).then(|| {
                (
                    cells[0],
                    cells[2].trim_start_matches("(ros.").trim_start_matches('('),
                )
            })
        })
        .collect();
    let mut expected = vec![
        ("controller_node", "ament_cargo)"),
        ("evolution_node", "ament_cargo)"),
        ("foraging_msgs", "ament_cmake)"),
        ("sim_node", "ament_cargo)"),
    ];
    expected.sort();
    let mut found = packages.clone();
    found.sort();
    // tests/ has a COLCON_IGNORE: the integration tests are no package; so has every
    // library crate (controller/, simulation/, evolution/, …), built as the nodes'
    // dependencies.
    assert_eq!(found, expected, "{stdout}");
}

#[test]
fn colcon_build_installs_controller_node_where_ros2_run_finds_it() {
    // Build directory under target/: later runs are incremental. Cargo's
    // intermediate artifacts go to the workspace's own build directory (cargo's
    // `build.build-dir`), where the workspace's build has just compiled the same
    // dependencies with the same features (controller_node's Cargo.toml asks for
    // them, and `security` is the workspace's too: a secured robot's build), so
    // cargo links the package and compiles nothing else. Only the installed
    // binary is colcon's.
    let build = root().join("target/colcon");
    std::fs::create_dir_all(&build).unwrap();
    let install = tempfile::tempdir().unwrap();
    // colcon-ros-cargo writes .cargo/config.toml into the working directory.
    let status = colcon()
        .current_dir(&build)
        .args(["--log-base"])
        .arg(build.join("log"))
        .args(["build", "--base-paths"])
        .arg(root().join("controller_node"))
        .arg("--build-base")
        .arg(build.join("build"))
        .arg("--install-base")
        .arg(install.path())
        // colcon passes each of these to cargo (a leading space: not colcon's own options)
        .args(["--cargo-args", " --offline", " --features", " security"])
        .env("CARGO_BUILD_BUILD_DIR", root().join("target"))
        .status()
        .expect("running colcon build");
    assert!(status.success(), "colcon build failed");
    let prefix = install.path().join("controller_node");
    let executable = prefix.join("lib/controller_node/controller_node");
    let help = Command::new(&executable)
        .arg("--help")
        .output()
        .unwrap_or_else(|e| panic!("running {}: {e}", executable.display()));
    assert!(help.status.success());
    assert!(String::from_utf8_lossy(&help.stdout).contains("--lidar-from-scan"));
    assert!(prefix.join("share/controller_node/package.xml").is_file());
    // What `ros2 run controller_node controller_node` does: ask the ament index for
    // the package's prefix, then look in lib/<package>/.
    let script = "\
import sys
from ament_index_python.packages import get_package_prefix, get_packages_with_prefixes
print(get_package_prefix('controller_node'))
print('controller_node' in get_packages_with_prefixes())
";
    let output = Command::new(ament_python())
        .args(["-c", script])
        .env("AMENT_PREFIX_PATH", &prefix)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let mut lines = stdout.lines();
    assert_eq!(
        Path::new(lines.next().unwrap()).canonicalize().unwrap(),
        prefix.canonicalize().unwrap()
    );
    assert_eq!(lines.next(), Some("True"));
}
