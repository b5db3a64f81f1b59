//! Result files with a checksum beside them: `<file>.sha256`, one line in
//! `sha256sum`'s format (`<hex>  <name>`), so that `sha256sum -c trials.csv.sha256`
//! checks it too. A flipped bit in a CSV table still parses; its checksum tells it
//! apart, and the readers of the stack refuse it.
//!
//! The file is written first and its checksum second, each atomically; a process
//! killed between the two renames leaves the new file beside the old checksum,
//! which reads as a mismatch (and writing the file again mends both).

use std::fmt::Write as _;
use std::io;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use crate::atomic_file::write_atomically;

/// How a file stood against its checksum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Checked {
    /// The checksum file is there and matches.
    Matches,
    /// There is no checksum file (a file written before checksums were).
    NoChecksum,
}

/// A file that does not match its checksum, or a checksum that cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum ChecksumError {
    /// Reading the file or its checksum failed.
    #[error("cannot read {}: {error}", path.display())]
    Io {
        /// The file that could not be read.
        path: PathBuf,
        /// What the operating system said.
        error: io::Error,
    },
    /// The checksum file is not one line of `<64 hex digits>  <name>`.
    #[error("{} is not a checksum line (<sha256 in hex>  <file name>)", path.display())]
    Malformed {
        /// The checksum file.
        path: PathBuf,
    },
    /// The file's SHA-256 differs from its checksum's.
    #[error(
        "{} does not match its checksum {}: its SHA-256 is {found}, the checksum says {expected} (a damaged file, one changed by hand, or a writer killed between the file and its checksum: write it again)",
        path.display(), checksum.display()
    )]
    Mismatch {
        /// The file.
        path: PathBuf,
        /// Its checksum file.
        checksum: PathBuf,
        /// The SHA-256 the checksum file holds.
        expected: String,
        /// The file's SHA-256.
        found: String,
    },
}

/// The checksum file of `path`: `path` with `.sha256` appended.
pub fn checksum_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".sha256");
    PathBuf::from(name)
}

/// Writes `bytes` to `path` atomically, then its checksum file.
///
/// # Errors
/// The error of either write.
pub fn write(path: &Path, bytes: &[u8]) -> io::Result<()> {
    write_atomically(path, bytes)?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let line = format!("{}  {name}\n", hex_sha256(bytes));
    write_atomically(&checksum_path(path), line.as_bytes())
}

/// The bytes of `path`, checked against its checksum file if there is one.
///
/// # Errors
/// [`ChecksumError`]: the file or its checksum cannot be read, or they differ.
pub fn read(path: &Path) -> Result<(Vec<u8>, Checked), ChecksumError> {
    let bytes = std::fs::read(path).map_err(|error| ChecksumError::Io {
        path: path.to_owned(),
        error,
    })?;
    let checked = check(path, &bytes)?;
    Ok((bytes, checked))
}

/// Checks the file `path` against its checksum file, if there is one.
///
/// # Errors
/// As [`read`].
pub fn verify(path: &Path) -> Result<Checked, ChecksumError> {
    read(path).map(|(_, checked)| checked)
}

fn check(path: &Path, bytes: &[u8]) -> Result<Checked, ChecksumError> {
    let checksum = checksum_path(path);
    let line = match std::fs::read_to_string(&checksum) {
        Ok(line) => line,
        Err(error) if error.kind() == io::ErrorKind::NotFound => return Ok(Checked::NoChecksum),
        Err(error) => {
            return Err(ChecksumError::Io {
                path: checksum,
                error,
            });
        }
    };
    let expected = line
        .split_once("  ")
        .map(|(hex, _)| hex)
        .filter(|hex| hex.len() == 64 && hex.bytes().all(|b| b.is_ascii_hexdigit()))
        .ok_or_else(|| ChecksumError::Malformed {
            path: checksum.clone(),
        })?
        .to_ascii_lowercase();
    let found = hex_sha256(bytes);
    if found == expected {
        Ok(Checked::Matches)
    } else {
        Err(ChecksumError::Mismatch {
            path: path.to_owned(),
            checksum,
            expected,
            found,
        })
    }
}

/// The SHA-256 of `bytes`, in lowercase hex (as `sha256sum` prints it).
pub fn hex_sha256(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// `bytes` in lowercase hex, two digits a byte (a digest as `sha256sum` prints it).
pub fn hex(bytes: &[u8]) -> String {
    bytes
        .iter()
        .fold(String::with_capacity(2 * bytes.len()), |mut hex, byte| {
            let _ = write!(hex, "{byte:02x}");
            hex
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_written_file_reads_back_checked_in_sha256sum_s_format() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("trials.csv");
        write(&path, b"S,strategy\n2,generalist\n").unwrap();
        assert_eq!(
            std::fs::read_to_string(dir.path().join("trials.csv.sha256")).unwrap(),
            format!(
                "{}  trials.csv\n",
                hex_sha256(b"S,strategy\n2,generalist\n")
            )
        );
        let (bytes, checked) = read(&path).unwrap();
        assert_eq!(
            (bytes.as_slice(), checked),
            (&b"S,strategy\n2,generalist\n"[..], Checked::Matches)
        );
    }

    #[test]
    fn a_flipped_bit_is_a_mismatch_naming_both_files() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("trials.csv");
        write(&path, b"S,strategy\n2,generalist\n").unwrap();
        let mut bytes = std::fs::read(&path).unwrap();
        bytes[13] ^= 0x01;
        std::fs::write(&path, &bytes).unwrap();
        let error = verify(&path).unwrap_err();
        assert!(matches!(error, ChecksumError::Mismatch { .. }), "{error}");
        let text = error.to_string();
        assert!(
            text.contains("trials.csv does not match its checksum"),
            "{text}"
        );
        assert!(text.contains("trials.csv.sha256"), "{text}");
    }

    #[test]
    fn no_checksum_file_is_said_and_a_malformed_one_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("old.csv");
        std::fs::write(&path, b"x\n").unwrap();
        assert_eq!(verify(&path).unwrap(), Checked::NoChecksum);
        std::fs::write(checksum_path(&path), b"not a checksum\n").unwrap();
        assert!(matches!(
            verify(&path),
            Err(ChecksumError::Malformed { .. })
        ));
    }
}
