//! The research-software basics a user checks before adopting the stack: every
//! binary says its version and commit, the citation file is valid Citation File
//! Format 1.2 and cites the paper, the license files are there, and the version
//! numbers in the repository agree.

use std::path::{Path, PathBuf};
use std::process::Command;

use integration_tests::{binary, test_python};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn read(path: &str) -> String {
    std::fs::read_to_string(root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn every_binary_prints_the_crate_version_and_the_commit() {
    for name in [
        "evolution_node",
        "sim_node",
        "controller_node",
        "foraging-episode",
    ] {
        let output = Command::new(binary(name))
            .arg("--version")
            .output()
            .unwrap_or_else(|e| panic!("running {name}: {e}"));
        assert!(output.status.success(), "{name} --version failed");
        let stdout = String::from_utf8(output.stdout).unwrap();
        assert_eq!(stdout, format!("{name} {}\n", msgs::SOFTWARE_VERSION));
        assert!(
            stdout.contains(&format!(" {} (commit ", env!("CARGO_PKG_VERSION"))),
            "{stdout}"
        );
    }
}

#[test]
fn the_citation_file_is_valid_cff_and_cites_the_paper() {
    // cffconvert (pinned in scripts/python-test-requirements.txt) checks the file
    // against the Citation File Format 1.2.0 schema; missing, the test fails.
    let python = test_python("cffconvert");
    let output = Command::new(python)
        .args([
            "-c",
            "from cffconvert.cli.cli import cli; cli()",
            "--validate",
            "-i",
        ])
        .arg(root().join("CITATION.cff"))
        .output()
        .expect("running cffconvert");
    let said = format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        output.status.success(),
        "cffconvert refused CITATION.cff:\n{said}"
    );
    assert!(
        said.contains("valid according to schema version 1.2.0"),
        "{said}"
    );

    let citation = read("CITATION.cff");
    assert!(citation.contains("\ncff-version: 1.2.0\n"));
    assert!(citation.contains("\nlicense: Apache-2.0\n"));
    let references = citation
        .split("\nreferences:\n")
        .nth(1)
        .expect("CITATION.cff has references");
    for expected in [
        "type: conference-paper",
        "The Evaluation Cost of Task Specialization in Evolutionary Multi-Robot Systems",
        "family-names: Leopardi",
        "family-names: Kaiser",
        "doi: 10.1145/3795101.3805286",
    ] {
        assert!(
            references.contains(expected),
            "references lack {expected:?}"
        );
    }
}

/// The value of the first line `key: value` or `key = "value"` of `text`.
fn field<'a>(text: &'a str, key: &str) -> &'a str {
    text.lines()
        .find_map(|line| {
            line.strip_prefix(key)
                .and_then(|rest| rest.strip_prefix(": ").or_else(|| rest.strip_prefix(" = ")))
        })
        .unwrap_or_else(|| panic!("no {key}"))
        .trim_matches('"')
}

#[test]
fn the_version_numbers_agree() {
    let workspace = read("Cargo.toml");
    let version = field(
        workspace.split("[workspace.package]").nth(1).unwrap(),
        "version",
    );
    assert_eq!(version, env!("CARGO_PKG_VERSION"));
    assert_eq!(version, msgs::version::CRATE_VERSION);
    assert_eq!(field(&read("CITATION.cff"), "version"), version);
    assert!(
        read("msgs/package.xml").contains(&format!("<version>{version}</version>")),
        "msgs/package.xml has another version than {version}"
    );
    assert!(
        read("CHANGELOG.md").contains(&format!("\n## [{version}] - ")),
        "CHANGELOG.md has no entry for {version}"
    );
}

#[test]
fn the_license_files_are_there() {
    let license = read("LICENSE");
    assert!(license.trim_start().starts_with("Apache License"));
    assert!(license.contains("Version 2.0, January 2004"));
    assert!(license.contains("END OF TERMS AND CONDITIONS"));
    assert!(read("Cargo.toml").contains("\nlicense = \"Apache-2.0\"\n"));
    // The embedded font's license, named beside it.
    let notice = read("NOTICE");
    assert!(notice.contains("report/assets/DejaVuSans.ttf"));
    assert!(notice.contains("report/assets/DejaVuSans-LICENSE.txt"));
    assert!(read("report/assets/DejaVuSans-LICENSE.txt").contains("License: bitstream-vera"));
}
