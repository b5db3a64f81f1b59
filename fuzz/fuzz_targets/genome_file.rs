//! The genome file reader (`GenomeFile::load`) on arbitrary bytes: it must return a
//! file or an error, never panic, and a file it accepts must save and load again
//! to the same genome.
#![no_main]

use controller::genome::GenomeFile;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let dir = std::env::temp_dir().join(format!("genome-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("input.json");
    std::fs::write(&path, data).unwrap();
    if let Ok(file) = GenomeFile::load(&path) {
        let again = dir.join("again.json");
        if file.save(&again).is_ok() {
            let back = GenomeFile::load(&again).expect("a saved genome file loads");
            assert_eq!(back.genome, file.genome);
            assert_eq!(back.behaviour, file.behaviour);
        }
    }
});
