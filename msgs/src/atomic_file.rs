//! Replacing a file so that a crash at any moment leaves its old content or its new,
//! never a mix: the one atomic write of the stack (genome files, checkpoints, run logs,
//! statistics tables).
//!
//! The new content goes to a temporary file in the same directory (a rename is atomic
//! only within one file system), which is synced, renamed over the target, and then
//! the directory is synced so that the rename itself survives a power cut. A bare
//! file name (`genome.json`) is a file of the current directory. On failure the
//! temporary file is removed and the target keeps its old content.

use std::ffi::OsString;
use std::fs::{self, File};
use std::io::{self, Write};
use std::path::Path;

use crate::kill_point;

/// The suffix of the temporary files written beside their targets.
const TEMPORARY_SUFFIX: &str = ".tmp";

/// Writes `bytes` to a temporary file beside `path`, syncs it, renames it over `path`
/// and syncs the directory.
///
/// Write points of the test hook [`kill_point`] (named after the file, e.g.
/// `before-rename@checkpoint.json`): `temp-half` (half the bytes in the temporary
/// file), `before-rename` (the temporary file complete and synced), `after-rename`
/// (renamed, the directory not yet synced).
pub fn write_atomically(path: &Path, bytes: &[u8]) -> io::Result<()> {
    let mut file = temporary_beside(path)?;
    let name = path.file_name().unwrap_or_default();
    if kill_point::arrived("temp-half", name) {
        file.write_all(&bytes[..bytes.len() / 2])?;
        file.as_file().sync_all()?;
        kill_point::kill();
    }
    file.write_all(bytes)?;
    persist(file, path)
}

/// A new, empty temporary file beside `path`, named as [`write_atomically`] names
/// its own (`.<name>.<random>.tmp`, so [`remove_temporaries`] sweeps it), for
/// content written piece by piece (a bag) and then put in place by [`persist`].
/// Dropped, it is removed; left by a kill, it is swept.
pub fn temporary_beside(path: &Path) -> io::Result<tempfile::NamedTempFile> {
    let directory = directory_of(path);
    let name = path
        .file_name()
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "the path names no file"))?;
    let prefix = temporary_prefix(name);
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(TEMPORARY_SUFFIX);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        // An ordinary file's permissions (less the umask), not a temporary file's 0600.
        builder.permissions(fs::Permissions::from_mode(0o644));
    }
    builder.tempfile_in(directory)
}

/// Syncs the whole temporary `file` (from [`temporary_beside`] of `path`), renames
/// it over `path` and syncs the directory. On an error the temporary file is
/// removed and `path` keeps its old content.
///
/// Write points of the test hook [`kill_point`]: `before-rename`, `after-rename`
/// (see [`write_atomically`]).
pub fn persist(file: tempfile::NamedTempFile, path: &Path) -> io::Result<()> {
    let name = path.file_name().unwrap_or_default();
    file.as_file().sync_all()?;
    kill_point::reached("before-rename", name);
    file.persist(path).map_err(|error| error.error)?;
    kill_point::reached("after-rename", name);
    File::open(directory_of(path))?.sync_all()
}

/// Removes the temporary files that [`write_atomically`] of `path` left behind when
/// its process was killed mid-write. Only safe while no other process writes `path`
/// (e.g. under the run directory's lock).
pub fn remove_temporaries(path: &Path) -> io::Result<()> {
    let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
        return Ok(());
    };
    remove_temporaries_in(directory_of(path), |target| target == name).map(drop)
}

/// Removes, in `dir`, the temporary files that [`write_atomically`] or
/// [`temporary_beside`] left of every file whose name `owned` accepts (and nothing
/// else: only names `.<name>.<random>.tmp` are looked at); returns how many. For
/// files whose names are not all known in advance (a post-evaluation's bags). A
/// missing `dir` holds none. Only safe while no other process writes those files.
pub fn remove_temporaries_in(dir: &Path, owned: impl Fn(&str) -> bool) -> io::Result<usize> {
    let entries = match fs::read_dir(dir) {
        Ok(entries) => entries,
        Err(error) if error.kind() == io::ErrorKind::NotFound => return Ok(0),
        Err(error) => return Err(error),
    };
    let mut removed = 0;
    for entry in entries {
        let entry = entry?;
        let file_name = entry.file_name();
        let target = file_name
            .to_str()
            .and_then(|n| n.strip_prefix('.'))
            .and_then(|n| n.strip_suffix(TEMPORARY_SUFFIX))
            .and_then(|n| n.rsplit_once('.'))
            .filter(|(_, random)| {
                !random.is_empty() && random.bytes().all(|b| b.is_ascii_alphanumeric())
            })
            .map(|(target, _)| target);
        if target.is_some_and(&owned) && entry.file_type()?.is_file() {
            fs::remove_file(entry.path())?;
            removed += 1;
        }
    }
    Ok(removed)
}

/// The directory holding `path`: its parent, or `.` for a bare file name.
fn directory_of(path: &Path) -> &Path {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    }
}

/// `.<name>.`: the start of the temporary files' names of the file `name`.
fn temporary_prefix(name: &std::ffi::OsStr) -> OsString {
    let mut prefix = OsString::from(".");
    prefix.push(name);
    prefix.push(".");
    prefix
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &Path) -> Vec<OsString> {
        let mut names: Vec<_> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        names.sort();
        names
    }

    #[test]
    fn replaces_the_content_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.json");
        write_atomically(&path, b"first").unwrap();
        write_atomically(&path, b"second").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"second");
        assert_eq!(names(dir.path()), vec![OsString::from("a.json")]);
    }

    #[cfg(unix)]
    #[test]
    fn the_file_gets_ordinary_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.json");
        write_atomically(&path, b"x").unwrap();
        let mode = fs::metadata(&path).unwrap().permissions().mode();
        // 0644 less any umask: readable by the owner and never executable.
        assert_eq!(mode & 0o400, 0o400, "{mode:o}");
        assert_eq!(mode & 0o111, 0, "{mode:o}");
    }

    /// A bare file name is a file of the current directory. (The test's process
    /// works in its own temporary directory; no other test here changes directory.)
    #[test]
    fn a_bare_file_name_is_written_in_the_current_directory() {
        let dir = tempfile::tempdir().unwrap();
        let name = format!("bare-{}.json", std::process::id());
        let child = std::process::Command::new(std::env::current_exe().unwrap())
            .current_dir(dir.path())
            .env("ATOMIC_FILE_BARE_NAME", &name)
            .args([
                "--exact",
                "atomic_file::tests::writes_the_bare_name_given_by_the_parent",
                "--ignored",
                "--nocapture",
            ])
            .output()
            .unwrap();
        assert!(
            child.status.success(),
            "{}",
            String::from_utf8_lossy(&child.stderr)
        );
        assert_eq!(fs::read(dir.path().join(&name)).unwrap(), b"bare");
        assert_eq!(names(dir.path()), vec![OsString::from(name)]);
    }

    /// The child of [`a_bare_file_name_is_written_in_the_current_directory`]: writes
    /// the bare name it is given. Ignored in a plain run (reported as such), since it
    /// checks nothing on its own; its parent runs it with `--ignored`.
    #[test]
    #[ignore = "the child process of a_bare_file_name_is_written_in_the_current_directory, which runs it"]
    fn writes_the_bare_name_given_by_the_parent() {
        let name = std::env::var("ATOMIC_FILE_BARE_NAME").expect(
            "run by a_bare_file_name_is_written_in_the_current_directory, which names the file",
        );
        write_atomically(Path::new(&name), b"bare").unwrap();
    }

    #[test]
    fn a_failed_write_keeps_the_old_content_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.json");
        write_atomically(&path, b"old").unwrap();
        // A directory in the way of the rename: the write fails after the temporary
        // file was written.
        let blocked = dir.path().join("b");
        fs::create_dir(&blocked).unwrap();
        fs::write(blocked.join("inside"), b"").unwrap();
        assert!(write_atomically(&blocked, b"new").is_err());
        assert_eq!(fs::read(&path).unwrap(), b"old");
        assert_eq!(
            names(dir.path()),
            vec![OsString::from("a.json"), OsString::from("b")]
        );
    }

    #[test]
    fn a_path_without_a_file_name_is_refused() {
        let error = write_atomically(Path::new("/"), b"x").unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::InvalidInput);
    }

    #[test]
    fn a_missing_directory_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        let error = write_atomically(&dir.path().join("no/such/a.json"), b"x").unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::NotFound);
    }

    #[test]
    fn leftover_temporaries_of_a_file_and_only_those_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.json");
        for name in [
            ".a.json.x1Y2z3.tmp",
            ".a.json.QQ.tmp",
            ".b.json.x.tmp",
            "a.json",
        ] {
            fs::write(dir.path().join(name), b"").unwrap();
        }
        remove_temporaries(&path).unwrap();
        assert_eq!(
            names(dir.path()),
            vec![OsString::from(".b.json.x.tmp"), OsString::from("a.json")]
        );
        remove_temporaries(&dir.path().join("gone/a.json")).unwrap();
        assert_eq!(
            remove_temporaries_in(&dir.path().join("gone"), |_| true).unwrap(),
            0
        );
    }

    #[test]
    fn temporaries_of_owned_names_and_only_those_are_swept_from_a_directory() {
        let dir = tempfile::tempdir().unwrap();
        let files = [
            ".run0-trial1.mcap.AbC123.tmp",
            ".run2-trial0.mcap.zz.tmp",
            ".run0-trial1.mcap.tmp",
            ".run0-trial1.mcap.a-b.tmp",
            "run0-trial1.mcap",
            ".notes.txt.x1Y2z3.tmp",
            "run0-trial1.mcap.x1Y2z3.tmp",
        ];
        for name in files {
            fs::write(dir.path().join(name), b"x").unwrap();
        }
        let removed = remove_temporaries_in(dir.path(), |name| name.ends_with(".mcap")).unwrap();
        assert_eq!(removed, 2);
        let mut kept: Vec<OsString> = files[2..].iter().map(OsString::from).collect();
        kept.sort();
        assert_eq!(names(dir.path()), kept);
    }

    #[test]
    fn a_temporary_persisted_replaces_its_target() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("b.mcap");
        fs::write(&path, b"old").unwrap();
        let mut file = temporary_beside(&path).unwrap();
        file.write_all(b"new").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"old");
        persist(file, &path).unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"new");
        assert_eq!(names(dir.path()), vec![OsString::from("b.mcap")]);
        drop(temporary_beside(&path).unwrap());
        assert_eq!(names(dir.path()), vec![OsString::from("b.mcap")]);
    }
}
