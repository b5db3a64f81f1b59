//! Which git commit the sources are: shared by `build.rs` (which embeds it) and the
//! crate's tests (which check it), so it is plain `std` code.

use std::path::{Path, PathBuf};
use std::process::Command;

/// What the build embeds when the sources are not a git checkout of this workspace
/// (a source tarball, a vendored copy) and `FORAGING_GIT_COMMIT` is not set.
pub const UNKNOWN_COMMIT: &str = "unknown";

/// Runs `git <args>` in `dir`; its trimmed standard output, if it succeeded.
fn git(dir: &Path, args: &[&str]) -> Option<String> {
    let output = Command::new("git")
        .args(args)
        .current_dir(dir)
        .env_remove("GIT_DIR")
        .env_remove("GIT_WORK_TREE")
        .output()
        .ok()?;
    if !output.status.success() {
        return None;
    }
    let text = String::from_utf8(output.stdout).ok()?;
    Some(text.trim().to_owned())
}

/// Whether `text` is a full 40-digit lower-case hexadecimal commit id.
pub fn is_commit_id(text: &str) -> bool {
    text.len() == 40
        && text
            .bytes()
            .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
}

/// The commit `workspace` is checked out at, with the files whose change means a new
/// commit (HEAD, the branch's ref, packed-refs), or `None` when `workspace` is not
/// the top of a git work tree (so a tarball unpacked inside some other repository
/// does not take that repository's commit). Uncommitted changes are deliberately
/// ignored: the string must not change while tests edit files.
pub fn commit_of(workspace: &Path) -> Option<(String, Vec<PathBuf>)> {
    let top = git(workspace, &["rev-parse", "--show-toplevel"])?;
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    };
    if !same(Path::new(&top), workspace) {
        return None;
    }
    let commit = git(workspace, &["rev-parse", "HEAD"])?;
    if !is_commit_id(&commit) {
        return None;
    }
    let mut watched = Vec::new();
    let mut watch = |name: &str| {
        if let Some(path) = git(workspace, &["rev-parse", "--git-path", name]) {
            let path = workspace.join(path);
            if path.exists() {
                watched.push(path);
            }
        }
    };
    watch("HEAD");
    watch("packed-refs");
    if let Some(branch) = git(workspace, &["symbolic-ref", "-q", "HEAD"]) {
        watch(&branch);
    }
    Some((commit, watched))
}
