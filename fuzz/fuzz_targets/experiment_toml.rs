//! The experiment reader on arbitrary input: the text before the first NUL byte is
//! the experiment file, each later NUL-separated piece a `--set KEY=VALUE` override.
//! Reading must give a validated experiment or an error, never panic.
#![no_main]

use evolution::experiment::{Experiment, Override};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let mut pieces = text.split('\0');
    let toml = pieces.next().unwrap_or_default();
    let overrides: Vec<Override> = pieces.filter_map(|p| p.parse().ok()).collect();
    let _ = Experiment::from_toml_str(toml, &overrides);
});
