//! Every number of an experiment file at any value: the input picks up to four
//! numeric keys of `experiments/small.toml` (every one, found by `numeric_keys`) and, for each, a value (an integer, a
//! float's bits, an edge such as 2⁶⁴, −0, ∞ or NaN, or for a list a list of those),
//! given as `--set KEY=VALUE` overrides. Reading must give a validated experiment
//! or an error, never a panic; an accepted one must stay within the documented
//! bounds (population, team sizes) so that nothing later allocates without limit.
#![no_main]

use std::sync::OnceLock;

use evolution::experiment::{
    Experiment, MAX_POPULATION, MAX_RUNS, MAX_TEAM_SIZE, NumericKey, Override, numeric_keys,
};
use libfuzzer_sys::fuzz_target;

const SMALL: &str = include_str!("../../experiments/small.toml");

/// Every numeric key of the small preset, with the numbers it leaves out set
/// (`numeric_keys`, as the unit test of every edge finds them).
fn keys() -> &'static [NumericKey] {
    static KEYS: OnceLock<Vec<NumericKey>> = OnceLock::new();
    KEYS.get_or_init(|| {
        let present: Vec<Override> = [
            "simulation.slide_speed=0.4",
            "simulation.body_friction=0.5",
            "simulation.wall_friction=0.1",
        ]
        .iter()
        .map(|s| s.parse().unwrap())
        .collect();
        let resolved = Experiment::from_toml_str(SMALL, &present).unwrap();
        numeric_keys(&toml::from_str(&resolved.to_toml_string().unwrap()).unwrap())
    })
}

/// Values at the edges of every numeric type TOML and the reader know.
const EDGES: [&str; 16] = [
    "0", "1", "-1", "2", "4294967295", "4294967296", "9223372036854775807",
    "18446744073709551616", "-9223372036854775808", "0.0", "-0.0", "1e300", "1e-300",
    "inf", "-inf", "nan",
];

/// One value from `bytes` (consumed from the front).
fn value(bytes: &mut &[u8]) -> String {
    let Some((&kind, rest)) = bytes.split_first() else {
        return "0".into();
    };
    *bytes = rest;
    let mut word = [0u8; 8];
    let n = bytes.len().min(8);
    word[..n].copy_from_slice(&bytes[..n]);
    *bytes = &bytes[n..];
    let raw = u64::from_le_bytes(word);
    match kind % 4 {
        0 => EDGES[raw as usize % EDGES.len()].into(),
        1 => (raw as i64).to_string(),
        2 => (raw % 100_000).to_string(),
        _ => {
            let x = f64::from_bits(raw);
            if x.is_finite() { format!("{x:?}") } else { EDGES[13 + (raw as usize % 3)].into() }
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut bytes = data;
    let mut overrides = Vec::new();
    while overrides.len() < 4 {
        let Some((&pick, rest)) = bytes.split_first() else { break };
        bytes = rest;
        let keys = keys();
        let NumericKey { key, list } = &keys[pick as usize % keys.len()];
        let text = if *list {
            let count = bytes.first().map_or(0, |c| c % 9);
            bytes = bytes.get(1..).unwrap_or_default();
            let items: Vec<String> = (0..count).map(|_| value(&mut bytes)).collect();
            format!("{key}=[{}]", items.join(", "))
        } else {
            format!("{key}={}", value(&mut bytes))
        };
        if let Ok(o) = text.parse::<Override>() {
            overrides.push(o);
        }
    }
    if let Ok(experiment) = Experiment::from_toml_str(SMALL, &overrides) {
        assert!(experiment.ea().population <= MAX_POPULATION);
        assert!(experiment.runs() <= MAX_RUNS);
        let sizes = experiment
            .evolution()
            .iter()
            .flat_map(|plan| plan.team_sizes())
            .chain(experiment.post_evaluation().into_iter().flat_map(|p| p.team_sizes()));
        for &size in sizes {
            assert!((1..=MAX_TEAM_SIZE).contains(&size), "team size {size} accepted");
        }
    }
});
