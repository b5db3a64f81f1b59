//! Input files read with a size limit: a genome file, an experiment or a scene
//! named by mistake (`--genome /dev/urandom`, a bag, a disk image) is refused after
//! its first bytes past the limit instead of being read whole into memory.
//!
//! The limit is checked against the bytes actually read, not the file's reported
//! length, so devices, pipes and sparse files are bounded too.

use std::fs::File;
use std::io::{self, Read};
use std::path::Path;

/// The bytes of `path`, at most `limit` of them; a longer file is an
/// [`io::ErrorKind::FileTooLarge`] error that says the limit and what it is for
/// (`what`, e.g. "a genome file"), after `limit + 1` bytes were read.
///
/// # Errors
/// The operating system's error opening or reading `path`, or the limit's.
pub fn read(path: &Path, limit: u64, what: &str) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    File::open(path)?
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(io::Error::new(
            io::ErrorKind::FileTooLarge,
            format!(
                "more than {} bytes, the most {what} may hold: not {what}",
                limit
            ),
        ));
    }
    Ok(bytes)
}

/// As [`read`], as UTF-8 text ([`io::ErrorKind::InvalidData`] if it is not).
///
/// # Errors
/// As [`read`], or the file is not UTF-8.
pub fn read_to_string(path: &Path, limit: u64, what: &str) -> io::Result<String> {
    String::from_utf8(read(path, limit, what)?).map_err(|_| {
        io::Error::new(
            io::ErrorKind::InvalidData,
            format!("not UTF-8 text, so not {what}"),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_up_to_the_limit_is_read_whole_and_one_byte_more_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("f");
        std::fs::write(&path, [7u8; 10]).unwrap();
        assert_eq!(read(&path, 10, "a test file").unwrap(), [7u8; 10]);
        let error = read(&path, 9, "a test file").unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::FileTooLarge);
        assert_eq!(
            error.to_string(),
            "more than 9 bytes, the most a test file may hold: not a test file"
        );
    }

    #[test]
    fn an_endless_device_is_refused_after_the_limit() {
        let error = read(Path::new("/dev/zero"), 1 << 20, "a genome file").unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::FileTooLarge);
    }

    #[test]
    fn a_sparse_file_is_bounded_by_what_is_read_not_its_length() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sparse");
        File::create(&path).unwrap().set_len(1 << 32).unwrap();
        assert!(read(&path, 4096, "a scene").is_err());
    }

    #[test]
    fn text_that_is_not_utf8_is_refused_naming_what_it_is_not() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("b");
        std::fs::write(&path, [0xff, 0xfe]).unwrap();
        let error = read_to_string(&path, 10, "an experiment file").unwrap_err();
        assert_eq!(
            error.to_string(),
            "not UTF-8 text, so not an experiment file"
        );
    }
}
