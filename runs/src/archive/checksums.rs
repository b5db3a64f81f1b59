//! `SHA256SUMS`: the sha256 of every other file of an archived run, in the format of
//! `sha256sum` (so `sha256sum -c SHA256SUMS` checks it from outside).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use msgs::checksum_file::hex_sha256;

use super::error::ArchivedRunError;

/// The checksum file of an archived run.
pub const CHECKSUM_FILE: &str = "SHA256SUMS";

/// The text of the checksum file of `files` (name → bytes): one line
/// `<sha256>  <name>` per file, in name order.
pub fn checksum_text(files: &BTreeMap<String, Vec<u8>>) -> String {
    let mut text = String::new();
    for (name, bytes) in files {
        writeln!(text, "{}  {name}", hex_sha256(bytes)).expect("writing to a String cannot fail");
    }
    text
}

/// Whether `name` may be the name of a file of an archive: a plain file name, not the
/// checksum file's.
fn is_file_name(name: &str) -> bool {
    !name.is_empty()
        && name != "."
        && name != ".."
        && name != CHECKSUM_FILE
        && !name.contains(['/', '\\', '\0'])
}

/// Parses the checksum file at `path` (its `text`): every line `<64 hex>  <name>`,
/// names in strictly increasing order. Returns name → checksum.
pub fn parse_checksums(
    path: &Path,
    text: &str,
) -> Result<BTreeMap<String, String>, ArchivedRunError> {
    let mut sums = BTreeMap::new();
    let mut last: Option<&str> = None;
    for (i, line) in text.lines().enumerate() {
        let bad =
            |reason: &str| ArchivedRunError::malformed(path, format!("line {}: {reason}", i + 1));
        let (sum, name) = line
            .split_once("  ")
            .ok_or_else(|| bad("not `<sha256>  <file>`"))?;
        if sum.len() != 64 || !sum.bytes().all(|b| matches!(b, b'0'..=b'9' | b'a'..=b'f')) {
            return Err(bad("the checksum is not 64 lowercase hex digits"));
        }
        if !is_file_name(name) {
            return Err(bad(&format!("{name:?} is not a file of the archive")));
        }
        if last.is_some_and(|l| l >= name) {
            return Err(bad("the files are not in order, or one is listed twice"));
        }
        last = Some(name);
        sums.insert(name.to_owned(), sum.to_owned());
    }
    if !text.is_empty() && !text.ends_with('\n') {
        return Err(ArchivedRunError::malformed(
            path,
            "the last line is cut off",
        ));
    }
    Ok(sums)
}

/// Reads every file the checksum file of `dir` lists and checks it against its
/// checksum: name → bytes. Files it does not list are not read.
pub fn read_verified(dir: &Path) -> Result<BTreeMap<String, Vec<u8>>, ArchivedRunError> {
    let checksums = dir.join(CHECKSUM_FILE);
    let text = std::fs::read(&checksums).map_err(|e| ArchivedRunError::io(&checksums, e))?;
    let text = String::from_utf8(text)
        .map_err(|_| ArchivedRunError::malformed(&checksums, "not UTF-8"))?;
    let mut files = BTreeMap::new();
    for (name, sum) in parse_checksums(&checksums, &text)? {
        let path = dir.join(&name);
        let bytes = std::fs::read(&path).map_err(|e| ArchivedRunError::io(&path, e))?;
        if hex_sha256(&bytes) != sum {
            return Err(ArchivedRunError::Checksum { path, checksums });
        }
        files.insert(name, bytes);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_of_a_known_text() {
        // sha256("abc"), FIPS 180-2's example.
        assert_eq!(
            hex_sha256(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn the_checksum_file_round_trips_and_bad_lines_are_refused() {
        let files = BTreeMap::from([
            ("a.txt".to_owned(), b"abc".to_vec()),
            ("b.json".to_owned(), Vec::new()),
        ]);
        let text = checksum_text(&files);
        assert!(text.starts_with("ba7816bf"), "{text}");
        let sums = parse_checksums(Path::new("S"), &text).unwrap();
        assert_eq!(sums.len(), 2);
        assert_eq!(sums["a.txt"], hex_sha256(b"abc"));
        let sum = hex_sha256(b"");
        for bad in [
            format!("{sum} a\n"),
            format!("{}  a\n", &sum[1..]),
            format!("{}  a\n", sum.to_uppercase()),
            format!("{sum}  ../a\n"),
            format!("{sum}  {CHECKSUM_FILE}\n"),
            format!("{sum}  b\n{sum}  a\n"),
            format!("{sum}  a\n{sum}  a\n"),
            format!("{sum}  a"),
        ] {
            let error = parse_checksums(Path::new("S"), &bad).unwrap_err();
            assert!(error.to_string().starts_with("S: "), "{bad}: {error}");
        }
    }

    #[test]
    fn a_changed_byte_is_an_error_naming_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let files = BTreeMap::from([("g.json".to_owned(), b"[1.5]".to_vec())]);
        std::fs::write(dir.path().join("g.json"), b"[1.5]").unwrap();
        std::fs::write(dir.path().join(CHECKSUM_FILE), checksum_text(&files)).unwrap();
        assert_eq!(read_verified(dir.path()).unwrap(), files);
        std::fs::write(dir.path().join("g.json"), b"[1.6]").unwrap();
        let error = read_verified(dir.path()).unwrap_err();
        assert!(
            matches!(error, ArchivedRunError::Checksum { .. }),
            "{error}"
        );
        assert!(error.to_string().contains("g.json"), "{error}");
        std::fs::remove_file(dir.path().join("g.json")).unwrap();
        assert!(
            read_verified(dir.path())
                .unwrap_err()
                .to_string()
                .contains("g.json")
        );
    }
}
