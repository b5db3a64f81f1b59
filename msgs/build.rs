//! Embeds the git commit of the sources as `FORAGING_GIT_COMMIT` and
//! `FORAGING_GIT_COMMIT_SHORT` (see `src/version.rs`).
//!
//! In order: the environment variable `FORAGING_GIT_COMMIT` at build time (for
//! packagers building from a source tarball), else `git rev-parse HEAD` of the
//! workspace, else `unknown`. Rebuilt when HEAD moves, not when files are edited.

use std::path::Path;

#[path = "build/commit.rs"]
mod commit;

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-changed=build/commit.rs");
    println!("cargo::rerun-if-env-changed=FORAGING_GIT_COMMIT");
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let workspace = Path::new(&manifest)
        .parent()
        .expect("msgs lies in the workspace");
    // Where the commit came from (`env`, `git` or `none`), for the crate's tests.
    let (commit, source) = match std::env::var("FORAGING_GIT_COMMIT") {
        Ok(given) if !given.trim().is_empty() => (given.trim().to_owned(), "env"),
        _ => match commit::commit_of(workspace) {
            Some((commit, watched)) => {
                for path in watched {
                    println!("cargo::rerun-if-changed={}", path.display());
                }
                (commit, "git")
            }
            None => (commit::UNKNOWN_COMMIT.to_owned(), "none"),
        },
    };
    println!("cargo::rustc-env=FORAGING_GIT_COMMIT_SOURCE={source}");
    // The first 12 digits of a commit id (always 12, unlike `git rev-parse --short`,
    // which grows with the repository); anything else as it is.
    let short = if commit::is_commit_id(&commit) {
        &commit[..12]
    } else {
        &commit
    };
    println!("cargo::rustc-env=FORAGING_GIT_COMMIT={commit}");
    println!("cargo::rustc-env=FORAGING_GIT_COMMIT_SHORT={short}");
}
