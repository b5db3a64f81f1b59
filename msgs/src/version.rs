//! The software version: one string that every binary prints for `--version` and
//! every artefact records (run configs, MCAP bags, genome files, reports).
//!
//! It is the workspace's crate version (all crates share it; see `CHANGELOG.md` for
//! what a version bump means) and the git commit the build was made from:
//! `0.1.0 (commit 5052858a1b2c)`. The commit is taken by `build.rs` from
//! `git rev-parse HEAD`, or from the environment variable `FORAGING_GIT_COMMIT` at
//! build time; a build from a source tarball without either says
//! `(commit unknown)`. Uncommitted changes are not marked, so the string, and every
//! file that records it, depends on the commit only: two builds of one commit
//! write the same bytes.

/// The name the software goes by in artefacts.
pub const SOFTWARE_NAME: &str = "foraging";

/// The crate version of the workspace, e.g. `0.1.0`.
pub const CRATE_VERSION: &str = env!("CARGO_PKG_VERSION");

/// The full git commit id the build was made from (40 hexadecimal digits), or
/// `unknown`, or what `FORAGING_GIT_COMMIT` said at build time.
pub const GIT_COMMIT: &str = env!("FORAGING_GIT_COMMIT");

/// `<crate version> (commit <first 12 digits of the commit>)`, e.g.
/// `0.1.0 (commit 5052858a1b2c)`: what `--version` prints after the binary's name.
pub const SOFTWARE_VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (commit ",
    env!("FORAGING_GIT_COMMIT_SHORT"),
    ")"
);

/// [`SOFTWARE_VERSION`], for code that prefers a function.
pub fn software_version() -> &'static str {
    SOFTWARE_VERSION
}

/// `foraging <SOFTWARE_VERSION>`: how artefacts name the software that wrote them.
pub fn software() -> String {
    format!("{SOFTWARE_NAME} {SOFTWARE_VERSION}")
}

/// The build script's commit lookup, to test it.
#[cfg(test)]
#[path = "../build/commit.rs"]
mod commit;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_version_names_the_crate_version_and_the_commit() {
        assert!(
            SOFTWARE_VERSION.starts_with(&format!("{CRATE_VERSION} (commit ")),
            "{SOFTWARE_VERSION}"
        );
        assert!(SOFTWARE_VERSION.ends_with(')'), "{SOFTWARE_VERSION}");
        assert_eq!(software(), format!("foraging {SOFTWARE_VERSION}"));
    }

    #[test]
    fn the_embedded_commit_is_the_checkout_s_head() {
        // Built from a git checkout: the commit is HEAD's, and its first 12 digits
        // are in the version string; built from a tarball: "unknown".
        let workspace = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap();
        match env!("FORAGING_GIT_COMMIT_SOURCE") {
            "git" => {
                let (head, watched) = commit::commit_of(workspace).expect("a checkout");
                assert_eq!(GIT_COMMIT, head);
                assert!(SOFTWARE_VERSION.contains(&head[..12]), "{SOFTWARE_VERSION}");
                assert!(watched.iter().any(|p| p.ends_with("HEAD")), "{watched:?}");
            }
            "none" => {
                assert_eq!(commit::commit_of(workspace), None);
                assert_eq!(GIT_COMMIT, commit::UNKNOWN_COMMIT);
                assert_eq!(
                    SOFTWARE_VERSION,
                    format!("{CRATE_VERSION} (commit unknown)")
                );
            }
            source => assert_eq!(source, "env", "FORAGING_GIT_COMMIT set by the packager"),
        }
    }

    #[test]
    fn a_directory_outside_any_checkout_has_no_commit() {
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(commit::commit_of(dir.path()), None);
    }

    #[test]
    fn a_subdirectory_of_a_checkout_does_not_take_its_commit() {
        // A source tarball unpacked inside another repository must say "unknown",
        // not that repository's commit: only the top of a work tree counts.
        let workspace = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .unwrap();
        assert_eq!(commit::commit_of(&workspace.join("msgs")), None);
    }

    #[test]
    fn commit_ids_are_forty_lower_case_hex_digits() {
        assert!(commit::is_commit_id(
            "5052858a1b2c5052858a1b2c5052858a1b2c0000"
        ));
        assert!(!commit::is_commit_id("5052858"));
        assert!(!commit::is_commit_id(
            "5052858A1B2C5052858A1B2C5052858A1B2C0000"
        ));
        assert!(!commit::is_commit_id(commit::UNKNOWN_COMMIT));
    }
}
