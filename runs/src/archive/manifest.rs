//! `archive.json`: what an archived run is (the experiment, the run, its generations)
//! and which best genomes it holds.

use std::path::Path;

use controller::Behaviour;
use serde::{Deserialize, Serialize};

use super::error::ArchivedRunError;
use evolution::ea::RunKey;

/// The `format` tag of an archive manifest.
const FORMAT: &str = "foraging-run-archive";
/// The version this build writes and reads.
const VERSION: u32 = 1;

/// The content of `archive.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    format: String,
    version: u32,
    /// The experiment's name.
    pub experiment: String,
    /// The run's behaviour.
    pub behaviour: Behaviour,
    /// Its S*.
    pub team_size: u32,
    /// Its number, from 0.
    pub run: u32,
    /// E*: the generations it evolved, all of them.
    pub generations: u32,
    /// The generations whose best genomes are archived, as `best-g<generation>.json`
    /// ([`genome_file_name`]), increasing.
    pub genomes: Vec<u32>,
}

/// The file name of the best genome of `generation` in an archive.
pub fn genome_file_name(generation: u32) -> String {
    format!("best-g{generation}.json")
}

impl Manifest {
    /// The manifest of run `key` of experiment `experiment`, `generations` long,
    /// with the best genomes of `genomes`.
    pub fn new(experiment: &str, key: RunKey, generations: u32, genomes: Vec<u32>) -> Self {
        Self {
            format: FORMAT.to_owned(),
            version: VERSION,
            experiment: experiment.to_owned(),
            behaviour: key.behaviour,
            team_size: key.team_size,
            run: key.run,
            generations,
            genomes,
        }
    }

    /// The run it is of.
    pub fn key(&self) -> RunKey {
        RunKey {
            behaviour: self.behaviour,
            team_size: self.team_size,
            run: self.run,
        }
    }

    /// The file's bytes: pretty JSON and a newline.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut text =
            serde_json::to_string_pretty(self).expect("a manifest of plain fields serialises");
        text.push('\n');
        text.into_bytes()
    }

    /// Parses the manifest read from `path` (named in errors).
    pub fn parse(path: &Path, bytes: &[u8]) -> Result<Self, ArchivedRunError> {
        let manifest: Self = serde_json::from_slice(bytes).map_err(|e| {
            ArchivedRunError::malformed(path, format!("not an archive manifest ({e})"))
        })?;
        if manifest.format != FORMAT || manifest.version != VERSION {
            return Err(ArchivedRunError::malformed(
                path,
                format!(
                    "format {:?} version {}, expected {FORMAT:?} version {VERSION}",
                    manifest.format, manifest.version
                ),
            ));
        }
        if !manifest.genomes.windows(2).all(|w| w[0] < w[1])
            || manifest
                .genomes
                .iter()
                .any(|&g| g == 0 || g > manifest.generations)
        {
            return Err(ArchivedRunError::malformed(
                path,
                "the archived genomes must be increasing generations of the run",
            ));
        }
        Ok(manifest)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key() -> RunKey {
        RunKey {
            behaviour: Behaviour::Collector,
            team_size: 4,
            run: 2,
        }
    }

    #[test]
    fn a_manifest_reads_back_and_bad_ones_are_refused() {
        let manifest = Manifest::new("exp", key(), 10, vec![5, 10]);
        let bytes = manifest.to_bytes();
        let path = Path::new("archive.json");
        assert_eq!(Manifest::parse(path, &bytes).unwrap(), manifest);
        assert_eq!(manifest.key(), key());
        let text = String::from_utf8(bytes).unwrap();
        for bad in [
            text.replace("\"version\": 1", "\"version\": 2"),
            text.replace("foraging-run-archive", "other"),
            text.replace("\"run\": 2", "\"run\": 2, \"extra\": 0"),
            Manifest::new("exp", key(), 10, vec![10, 5])
                .to_bytes()
                .iter()
                .map(|&b| b as char)
                .collect(),
            Manifest::new("exp", key(), 10, vec![11])
                .to_bytes()
                .iter()
                .map(|&b| b as char)
                .collect(),
            text[..text.len() / 2].to_owned(),
        ] {
            let error = Manifest::parse(path, bad.as_bytes()).unwrap_err();
            assert!(error.to_string().starts_with("archive.json: "), "{error}");
        }
    }
}
