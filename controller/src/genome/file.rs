//! The genome file: one genome and what it is, as a versioned JSON document.
//!
//! # Format `foraging-genome`, version 2
//!
//! A UTF-8 JSON object with exactly these fields, written in this order, pretty
//! printed with two-space indents and one gene per line, then a newline:
//!
//! | field | JSON type | meaning |
//! |---|---|---|
//! | `format` | string | always `"foraging-genome"` |
//! | `version` | integer | `2` (this build also reads `1`) |
//! | `software` | string, optional | the software that wrote the file, e.g. `"foraging 0.1.0 (commit 5052858a1b2c)"` ([`msgs::software`]) |
//! | `behaviour` | string | `"generalist"`, `"dropper"` or `"collector"` (MODEL.md §7) |
//! | `team_size` | integer, at most [`MAX_TEAM_SIZE`] | S*, the number of robots the genome was evolved with |
//! | `run` | integer | the evolutionary run, as numbered by the experiment |
//! | `generation` | integer | the generation the genome was evaluated in (MODEL.md §8) |
//! | `fitness` | number | its fitness in that generation (deliveries in 60 s) |
//! | `seed` | integer | the experiment seed, 0 ..= 2^64 − 1 |
//! | `layout` | object | what the genes are; must equal the object below |
//! | `genes` | array of 506 numbers | the weights, in the layout of MODEL.md §6 |
//!
//! The `layout` object (the same in versions 1 and 2) is
//!
//! ```json
//! {
//!   "network": "60-8-2",
//!   "activation": "logistic",
//!   "inputs": ["light:24", "proximity:24", "ground:4", "lidar:8"],
//!   "outputs": ["v_r", "v_l"],
//!   "genes": ["hidden_weights:8x60", "hidden_biases:8", "output_weights:2x8", "output_biases:2"]
//! }
//! ```
//!
//! Numbers are written in the shortest form that reads back to the same `f64`, so a
//! file round-trips bit for bit, and the same genome file always has the same bytes.
//! JSON has no NaN or infinity, so neither can be a gene. Readers refuse unknown
//! fields. Version 1 is version 2 without `software` (which it must not have): this
//! build reads both and writes version 2. `docs/GENOME_FORMAT.md` has a complete
//! example.

use std::io;
use std::path::{Path, PathBuf};

use msgs::atomic_file::write_atomically;
use serde::{Deserialize, Serialize};
use serde_json::error::Category;
use thiserror::Error;

use super::behaviour::Behaviour;
use super::genes::{Genome, GenomeError};
use super::layout::{GROUND, HIDDEN, INPUTS, LIDAR, LIGHT, OUTPUTS, PROXIMITY};

/// Most robots in a team (S* of a genome file, S* and S of an experiment). Robots
/// start at random free spots of the whole arena, found by rejection sampling
/// (`simulation::placement`); measured with `foraging-episode --robots N` on the full
/// task and both subtasks, from about 190 robots some layouts find no spot (1 % of
/// 100 episode seeds at 195, 4 % at 200; none of 1 000 at 100 or 150), and one such
/// episode stops a run hours in. 100 is half that, and twelve times the paper's
/// largest team (8).
pub const MAX_TEAM_SIZE: u32 = 100;
/// A genome with what it is: the content of one genome file.
#[derive(Debug, Clone, PartialEq)]
pub struct GenomeFile {
    /// The behaviour the genome was evolved for.
    pub behaviour: Behaviour,
    /// S*: the number of robots of this behaviour it was evolved with (MODEL.md §7).
    pub team_size: u32,
    /// The evolutionary run it comes from.
    pub run: u32,
    /// The generation it was evaluated in (MODEL.md §8: generation 1 is the initial one).
    pub generation: u32,
    /// Its fitness in that generation: deliveries to the goal area in 60 s.
    pub fitness: f64,
    /// The experiment seed that every episode seed of the run derives from (MODEL.md §8).
    pub seed: u64,
    /// The genes.
    pub genome: Genome,
}

/// Why a genome file could not be read or written. Every message names the file.
///
/// The messages are complete: they include the text of any underlying I/O or JSON
/// error (JSON errors say the line and column), which is therefore not repeated as
/// an error source.
#[derive(Debug, Error)]
pub enum GenomeFileError {
    /// The file could not be read.
    #[error("cannot read genome file {}: {error}", path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        error: io::Error,
    },
    /// The file could not be written.
    #[error("cannot write genome file {}: {error}", path.display())]
    Write {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        error: io::Error,
    },
    /// The file ends before its JSON document does.
    #[error("genome file {} is truncated: {error}", path.display())]
    Truncated {
        /// The file.
        path: PathBuf,
        /// Where the JSON parser ran out of input.
        error: serde_json::Error,
    },
    /// The file is not JSON, or lacks a field, has an unknown one or one of the
    /// wrong type or value (a number out of range, an unknown behaviour, …).
    #[error("genome file {} is not a valid genome document: {error}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What the JSON parser found, and at which line and column.
        error: serde_json::Error,
    },
    /// The `format` field is not [`GenomeFile::FORMAT`].
    #[error(
        "genome file {}: format is {found:?}, expected {:?}",
        path.display(),
        GenomeFile::FORMAT
    )]
    WrongFormat {
        /// The file.
        path: PathBuf,
        /// The format tag it has.
        found: String,
    },
    /// The `version` field is one this build cannot read.
    #[error(
        "genome file {}: unknown version {found}; this build reads versions 1 and {}",
        path.display(),
        GenomeFile::VERSION
    )]
    UnknownVersion {
        /// The file.
        path: PathBuf,
        /// The version it has.
        found: u64,
    },
    /// The `layout` object describes another network than the 60-8-2 of MODEL.md §6.
    #[error(
        "genome file {}: layout {found} is not this controller's {}",
        path.display(),
        layout_json(&Layout::v1())
    )]
    WrongLayout {
        /// The file.
        path: PathBuf,
        /// The layout it has, as JSON.
        found: String,
    },
    /// `team_size` is more robots than any team may have ([`MAX_TEAM_SIZE`]).
    #[error(
        "genome file {}: team_size {found} is more than {MAX_TEAM_SIZE} robots (robots start at random free spots of the arena, and from about 190 some layouts find none)",
        path.display()
    )]
    TeamSize {
        /// The file.
        path: PathBuf,
        /// The team size it has.
        found: u32,
    },
    /// A gene is `null`, which is how JSON writers put NaN or infinity.
    #[error(
        "genome file {}: gene {index} is null (a NaN or infinite gene written as JSON); every gene must be a finite number",
        path.display()
    )]
    NullGene {
        /// The file.
        path: PathBuf,
        /// Position of the first null gene.
        index: usize,
    },
    /// The genes are not a genome: wrong number, or not finite.
    #[error("genome file {}: {error}", path.display())]
    Genome {
        /// The file.
        path: PathBuf,
        /// What is wrong with the genes.
        error: GenomeError,
    },
    /// Refused to save a NaN or infinite fitness, which JSON cannot hold.
    #[error(
        "cannot write genome file {}: fitness {value} is not a finite number",
        path.display()
    )]
    NonFiniteFitness {
        /// The file.
        path: PathBuf,
        /// The fitness.
        value: f64,
    },
}

impl GenomeFile {
    /// The `format` tag of every genome file.
    pub const FORMAT: &'static str = "foraging-genome";
    /// The format version this build writes; it reads this one and version 1.
    pub const VERSION: u64 = 2;
    /// The format versions this build reads.
    pub const VERSIONS_READ: [u64; 2] = [1, 2];
    /// The largest genome file read: 1 MiB, about 80 times a real one (13 kB). A
    /// file named by mistake (`--genome /dev/urandom`) is refused after that many
    /// bytes.
    pub const MAX_BYTES: u64 = 1 << 20;

    /// Reads and checks a genome file.
    ///
    /// # Errors
    /// A [`GenomeFileError`] naming the file: checked in the order read, then JSON
    /// syntax, then format tag, then version, then the other fields, then layout,
    /// then genes.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, GenomeFileError> {
        Self::load_with_software(path).map(|(file, _)| file)
    }

    /// Reads and checks a genome file as [`load`](Self::load) does, and also returns
    /// its `software` field: which software wrote it (`None` for version-1 files and
    /// version-2 files written without it).
    ///
    /// # Errors
    /// As [`load`](Self::load).
    pub fn load_with_software(
        path: impl AsRef<Path>,
    ) -> Result<(Self, Option<String>), GenomeFileError> {
        let path = path.as_ref();
        let bytes =
            msgs::bounded_file::read(path, Self::MAX_BYTES, "a genome file").map_err(|error| {
                GenomeFileError::Read {
                    path: path.to_owned(),
                    error,
                }
            })?;
        Self::from_json(&bytes, path)
    }

    /// Writes the genome file (version [`VERSION`](Self::VERSION), naming this build
    /// in `software`), replacing any file at `path`.
    ///
    /// The document goes to a temporary file in the same directory, is flushed to
    /// disk, then renamed over `path`: a crash leaves the old file or the new one,
    /// never half of one.
    ///
    /// # Errors
    /// [`GenomeFileError::NonFiniteFitness`] (nothing is written), or
    /// [`GenomeFileError::Write`].
    pub fn save(&self, path: impl AsRef<Path>) -> Result<(), GenomeFileError> {
        let path = path.as_ref();
        if !self.fitness.is_finite() {
            return Err(GenomeFileError::NonFiniteFitness {
                path: path.to_owned(),
                value: self.fitness,
            });
        }
        write_atomically(path, self.to_json().as_bytes()).map_err(|error| GenomeFileError::Write {
            path: path.to_owned(),
            error,
        })
    }

    /// The document's text. The fitness must be finite (`save` checks it).
    fn to_json(&self) -> String {
        self.document_text(Some(msgs::software()))
    }

    /// The document's text as [`save`](Self::save) writes it, but without the
    /// optional `software` field: its bytes depend on the fields alone, whichever
    /// build writes them (so that archived runs compare byte for byte). It reads
    /// back with [`load`](Self::load) and [`from_bytes`](Self::from_bytes).
    ///
    /// # Errors
    /// [`GenomeFileError::NonFiniteFitness`], naming `path` as the file meant.
    pub fn to_json_without_software(&self, path: &Path) -> Result<String, GenomeFileError> {
        if !self.fitness.is_finite() {
            return Err(GenomeFileError::NonFiniteFitness {
                path: path.to_owned(),
                value: self.fitness,
            });
        }
        Ok(self.document_text(None))
    }

    /// Parses and checks the bytes of a genome file as [`load`](Self::load) does;
    /// `path` is where they were read from, named in errors only.
    ///
    /// # Errors
    /// As [`load`](Self::load), except that nothing is read from disk.
    pub fn from_bytes(bytes: &[u8], path: &Path) -> Result<Self, GenomeFileError> {
        Self::from_json(bytes, path).map(|(file, _)| file)
    }

    /// The document's text with `software` (omitted when `None`).
    fn document_text(&self, software: Option<String>) -> String {
        let document = Document {
            format: Self::FORMAT.to_owned(),
            version: Self::VERSION,
            software,
            behaviour: self.behaviour,
            team_size: self.team_size,
            run: self.run,
            generation: self.generation,
            fitness: self.fitness,
            seed: self.seed,
            layout: Layout::v1(),
            genes: self.genome.genes().iter().copied().map(Some).collect(),
        };
        let mut text = serde_json::to_string_pretty(&document)
            .expect("a document of plain fields always serialises");
        text.push('\n');
        text
    }

    /// Parses and checks a document read from `path` (named in errors only); returns
    /// it with its `software` field.
    fn from_json(bytes: &[u8], path: &Path) -> Result<(Self, Option<String>), GenomeFileError> {
        let json_error = |error: serde_json::Error| match error.classify() {
            Category::Eof => GenomeFileError::Truncated {
                path: path.to_owned(),
                error,
            },
            _ => GenomeFileError::Invalid {
                path: path.to_owned(),
                error,
            },
        };

        // The format tag and version decide how to read the rest, so check them first.
        let header: Header = serde_json::from_slice(bytes).map_err(json_error)?;
        if header.format != Self::FORMAT {
            return Err(GenomeFileError::WrongFormat {
                path: path.to_owned(),
                found: header.format,
            });
        }
        if !Self::VERSIONS_READ.contains(&header.version) {
            return Err(GenomeFileError::UnknownVersion {
                path: path.to_owned(),
                found: header.version,
            });
        }

        let document: Document = serde_json::from_slice(bytes).map_err(json_error)?;
        if header.version == 1 && document.software.is_some() {
            return Err(json_error(serde::de::Error::custom(
                "unknown field `software` (a version-1 document has none; it came with version 2)",
            )));
        }
        if document.team_size > MAX_TEAM_SIZE {
            return Err(GenomeFileError::TeamSize {
                path: path.to_owned(),
                found: document.team_size,
            });
        }
        if document.layout != Layout::v1() {
            return Err(GenomeFileError::WrongLayout {
                path: path.to_owned(),
                found: layout_json(&document.layout),
            });
        }
        let genes = document
            .genes
            .iter()
            .enumerate()
            .map(|(index, gene)| {
                gene.ok_or_else(|| GenomeFileError::NullGene {
                    path: path.to_owned(),
                    index,
                })
            })
            .collect::<Result<Vec<f64>, _>>()?;
        let genome = Genome::from_genes(&genes).map_err(|error| GenomeFileError::Genome {
            path: path.to_owned(),
            error,
        })?;

        let file = Self {
            behaviour: document.behaviour,
            team_size: document.team_size,
            run: document.run,
            generation: document.generation,
            fitness: document.fitness,
            seed: document.seed,
            genome,
        };
        Ok((file, document.software))
    }
}

/// The fields read before the rest, whatever the version.
#[derive(Deserialize)]
struct Header {
    format: String,
    version: u64,
}

/// The document of version 2, field for field (the order is the written order);
/// version 1 is the same without `software`.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Document {
    format: String,
    version: u64,
    /// The software that wrote the file (optional; version 2 only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    software: Option<String>,
    behaviour: Behaviour,
    team_size: u32,
    run: u32,
    generation: u32,
    fitness: f64,
    seed: u64,
    layout: Layout,
    /// `None` stands for `null`, which a JSON writer puts for NaN or infinity.
    genes: Vec<Option<f64>>,
}

/// What the genes are (MODEL.md §6), spelt out in the file.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct Layout {
    network: String,
    activation: String,
    inputs: Vec<String>,
    outputs: Vec<String>,
    genes: Vec<String>,
}

impl Layout {
    /// The layout of [`crate::network::Network`].
    fn v1() -> Self {
        let group = |name: &str, len: usize| format!("{name}:{len}");
        Self {
            network: format!("{INPUTS}-{HIDDEN}-{OUTPUTS}"),
            activation: "logistic".to_owned(),
            inputs: vec![
                group("light", LIGHT.len()),
                group("proximity", PROXIMITY.len()),
                group("ground", GROUND.len()),
                group("lidar", LIDAR.len()),
            ],
            outputs: vec!["v_r".to_owned(), "v_l".to_owned()],
            genes: vec![
                format!("hidden_weights:{HIDDEN}x{INPUTS}"),
                group("hidden_biases", HIDDEN),
                format!("output_weights:{OUTPUTS}x{HIDDEN}"),
                group("output_biases", OUTPUTS),
            ],
        }
    }
}

fn layout_json(layout: &Layout) -> String {
    serde_json::to_string(layout).expect("a layout of strings always serialises")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::genome::GENOME_LENGTH;
    use proptest::prelude::*;
    use serde_json::{Value, json};
    use std::fs;

    fn example() -> GenomeFile {
        let genes: Vec<f64> = (0..GENOME_LENGTH).map(|i| i as f64 / 8.0 - 1.0).collect();
        GenomeFile {
            behaviour: Behaviour::Dropper,
            team_size: 3,
            run: 4,
            generation: 2500,
            fitness: 41.0,
            seed: 18_446_744_073_709_551_615,
            genome: Genome::from_genes(&genes).unwrap(),
        }
    }

    /// A valid document of [`example`] as a JSON value, to break field by field.
    fn example_value() -> Value {
        serde_json::from_str(&example().to_json()).unwrap()
    }

    #[test]
    fn a_document_without_software_depends_on_the_fields_alone_and_reads_back() {
        let path = Path::new("g.json");
        let text = example().to_json_without_software(path).unwrap();
        assert!(!text.contains("software"), "{text}");
        // The saved document with its software line taken out.
        let stamped = example().to_json();
        let line = stamped
            .lines()
            .find(|l| l.contains("\"software\""))
            .unwrap();
        assert_eq!(text, stamped.replace(&format!("{line}\n"), ""));
        let read = GenomeFile::from_bytes(text.as_bytes(), path).unwrap();
        assert_eq!(read, example());
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("g.json"), &text).unwrap();
        assert_eq!(
            GenomeFile::load(dir.path().join("g.json")).unwrap(),
            example()
        );
        let mut infinite = example();
        infinite.fitness = f64::INFINITY;
        assert!(matches!(
            infinite.to_json_without_software(path),
            Err(GenomeFileError::NonFiniteFitness { .. })
        ));
        assert!(matches!(
            GenomeFile::from_bytes(&text.as_bytes()[..text.len() / 2], path),
            Err(GenomeFileError::Truncated { .. })
        ));
    }

    /// Writes `contents` to `<temp dir>/<name>` and loads it.
    fn load_text(name: &str, contents: &str) -> (GenomeFileError, String) {
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join(name);
        fs::write(&path, contents).unwrap();
        let error = GenomeFile::load(&path).unwrap_err();
        let message = error.to_string();
        assert!(
            message.contains(&path.display().to_string()),
            "message does not name the file: {message}"
        );
        (error, message)
    }

    fn load_value(name: &str, value: &Value) -> (GenomeFileError, String) {
        load_text(name, &serde_json::to_string_pretty(value).unwrap())
    }

    #[test]
    fn saved_bytes_are_the_documented_format() {
        // Genes are i/8 − 1, so genes 0, 1, 2 are −1, −0.875, −0.75 and the last
        // (505) is 505/8 − 1 = 62.125: all exact in binary, so printed exactly.
        let text = example().to_json();
        let head = &r#"{
  "format": "foraging-genome",
  "version": 2,
  "software": "SOFTWARE",
  "behaviour": "dropper",
  "team_size": 3,
  "run": 4,
  "generation": 2500,
  "fitness": 41.0,
  "seed": 18446744073709551615,
  "layout": {
    "network": "60-8-2",
    "activation": "logistic",
    "inputs": [
      "light:24",
      "proximity:24",
      "ground:4",
      "lidar:8"
    ],
    "outputs": [
      "v_r",
      "v_l"
    ],
    "genes": [
      "hidden_weights:8x60",
      "hidden_biases:8",
      "output_weights:2x8",
      "output_biases:2"
    ]
  },
  "genes": [
    -1.0,
    -0.875,
    -0.75,
"#
        .replace("SOFTWARE", &msgs::software());
        assert!(text.starts_with(head), "{text}");
        assert!(text.ends_with("    62.125\n  ]\n}\n"), "{text}");
        // 31 lines of header and layout, one per gene, then "  ]" and "}".
        assert_eq!(text.lines().count(), 31 + GENOME_LENGTH + 2);
    }

    #[test]
    fn save_then_load_gives_the_same_file_and_leaves_no_temporary_file() {
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("best.genome.json");
        let file = example();
        file.save(&path).unwrap();
        // Saving again replaces the file in place.
        file.save(&path).unwrap();
        assert_eq!(GenomeFile::load(&path).unwrap(), file);
        let names: Vec<_> = fs::read_dir(directory.path())
            .unwrap()
            .map(|entry| entry.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("best.genome.json")]);
    }

    #[test]
    fn saving_to_a_path_that_names_no_file_is_a_write_error() {
        let error = example().save("").unwrap_err();
        assert!(
            matches!(&error, GenomeFileError::Write { error, .. } if error.kind() == io::ErrorKind::InvalidInput)
        );
    }

    #[test]
    fn wrong_number_of_genes_says_expected_and_got() {
        let mut value = example_value();
        value["genes"].as_array_mut().unwrap().pop();
        let (error, message) = load_value("short.json", &value);
        assert!(matches!(
            error,
            GenomeFileError::Genome {
                error: GenomeError::WrongLength {
                    expected: 506,
                    got: 505
                },
                ..
            }
        ));
        assert!(message.contains("expected 506, got 505"), "{message}");

        let mut value = example_value();
        value["genes"].as_array_mut().unwrap().push(json!(0.0));
        let (error, _) = load_value("long.json", &value);
        assert!(matches!(
            error,
            GenomeFileError::Genome {
                error: GenomeError::WrongLength { got: 507, .. },
                ..
            }
        ));
    }

    #[test]
    fn a_null_gene_is_named_by_index() {
        let mut value = example_value();
        value["genes"][17] = Value::Null;
        let (error, message) = load_value("null.json", &value);
        assert!(matches!(error, GenomeFileError::NullGene { index: 17, .. }));
        assert!(message.contains("gene 17 is null"), "{message}");
    }

    #[test]
    fn nan_and_infinite_literals_are_invalid_json_located_by_line() {
        // Gene 2 is on line 34: "genes" opens on line 31, gene 0 is on line 32.
        let text = example().to_json();
        for (literal, name) in [
            ("NaN", "nan.json"),
            ("Infinity", "inf.json"),
            ("1e999", "big.json"),
        ] {
            let broken = text.replacen("    -0.75,", &format!("    {literal},"), 1);
            let (error, message) = load_text(name, &broken);
            assert!(
                matches!(error, GenomeFileError::Invalid { .. }),
                "{message}"
            );
            assert!(message.contains("line 34"), "{message}");
        }
    }

    #[test]
    fn truncated_and_empty_files_are_truncated() {
        let text = example().to_json();
        let (error, message) = load_text("cut.json", &text[..text.len() / 2]);
        assert!(
            matches!(error, GenomeFileError::Truncated { .. }),
            "{message}"
        );
        assert!(message.contains("EOF while parsing"), "{message}");
        let (error, _) = load_text("empty.json", "");
        assert!(matches!(error, GenomeFileError::Truncated { .. }));
    }

    #[test]
    fn unknown_version_is_refused_before_the_other_fields() {
        // A version-3 document may have other fields: only the version is reported.
        let mut value = example_value();
        value["version"] = json!(3);
        value["something_new"] = json!(true);
        let (error, message) = load_value("v3.json", &value);
        assert!(matches!(
            error,
            GenomeFileError::UnknownVersion { found: 3, .. }
        ));
        assert!(message.contains("unknown version 3"), "{message}");
        for version in [0, 4] {
            let mut value = example_value();
            value["version"] = json!(version);
            let (error, _) = load_value("other.json", &value);
            assert!(matches!(error, GenomeFileError::UnknownVersion { .. }));
        }
    }

    #[test]
    fn a_saved_file_names_the_software_that_wrote_it() {
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("g.json");
        example().save(&path).unwrap();
        let (file, software) = GenomeFile::load_with_software(&path).unwrap();
        assert_eq!(file, example());
        assert_eq!(software, Some(msgs::software()));
        assert_eq!(example_value()["version"], json!(2));
        assert_eq!(example_value()["software"], json!(msgs::software()));
    }

    #[test]
    fn version_1_files_still_load_and_version_2_may_omit_the_software() {
        // A version-1 file is a version-2 one without `software`.
        let mut value = example_value();
        value.as_object_mut().unwrap().remove("software");
        for version in [1, 2] {
            value["version"] = json!(version);
            let directory = tempfile::tempdir().unwrap();
            let path = directory.path().join("old.json");
            fs::write(&path, serde_json::to_string_pretty(&value).unwrap()).unwrap();
            let (file, software) = GenomeFile::load_with_software(&path).unwrap();
            assert_eq!((file, software), (example(), None), "version {version}");
        }
    }

    #[test]
    fn a_version_1_file_written_before_version_2_still_loads() {
        // testdata/version-1.json: a best generalist of docs/reproduction, as the
        // software wrote it before version 2 existed. Saved again it becomes version
        // 2 with the same genes.
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/genome/testdata/version-1.json");
        let text = fs::read_to_string(&path).unwrap();
        assert!(text.contains("\"version\": 1,\n"));
        let (file, software) = GenomeFile::load_with_software(&path).unwrap();
        assert_eq!(software, None);
        assert_eq!(
            (file.behaviour, file.team_size, file.run, file.generation),
            (Behaviour::Generalist, 6, 0, 140)
        );
        let directory = tempfile::tempdir().unwrap();
        let again = directory.path().join("again.json");
        file.save(&again).unwrap();
        let (reloaded, software) = GenomeFile::load_with_software(&again).unwrap();
        assert_eq!((reloaded, software), (file, Some(msgs::software())));
    }

    #[test]
    fn a_version_1_file_with_software_is_invalid() {
        let mut value = example_value();
        value["version"] = json!(1);
        let (error, message) = load_value("v1_software.json", &value);
        assert!(
            matches!(error, GenomeFileError::Invalid { .. }),
            "{message}"
        );
        assert!(message.contains("software"), "{message}");
    }

    #[test]
    fn software_must_be_a_string() {
        let mut value = example_value();
        value["software"] = json!(7);
        let (error, message) = load_value("software.json", &value);
        assert!(
            matches!(error, GenomeFileError::Invalid { .. }),
            "{message}"
        );
    }

    #[test]
    fn wrong_format_tag_is_refused() {
        let mut value = example_value();
        value["format"] = json!("experiment");
        let (error, message) = load_value("other.json", &value);
        assert!(
            matches!(error, GenomeFileError::WrongFormat { ref found, .. } if found == "experiment")
        );
        assert!(message.contains("\"experiment\""), "{message}");
    }

    #[test]
    fn wrong_layout_is_refused() {
        let mut value = example_value();
        value["layout"]["network"] = json!("60-10-2");
        let (error, message) = load_value("layout.json", &value);
        assert!(matches!(error, GenomeFileError::WrongLayout { .. }));
        assert!(message.contains("60-10-2"), "{message}");
    }

    #[test]
    fn bad_fields_are_invalid_and_named() {
        // (file name, how to break the document, what the message must say)
        type Breakage = fn(&mut Value);
        let cases: [(&str, Breakage, &str); 5] = [
            (
                "behaviour.json",
                |v| v["behaviour"] = json!("forager"),
                "forager",
            ),
            (
                "missing.json",
                |v| drop(v.as_object_mut().unwrap().remove("seed")),
                "seed",
            ),
            ("unknown.json", |v| v["colour"] = json!("red"), "colour"),
            (
                "negative.json",
                |v| v["team_size"] = json!(-1),
                "`-1`, expected u32",
            ),
            ("string.json", |v| v["genes"][3] = json!("0.5"), "0.5"),
        ];
        for (name, breakage, expected) in cases {
            let mut value = example_value();
            breakage(&mut value);
            let (error, message) = load_value(name, &value);
            assert!(
                matches!(error, GenomeFileError::Invalid { .. }),
                "{message}"
            );
            assert!(message.contains(expected), "{message}");
            assert!(message.contains("line"), "{message}");
        }
    }

    #[test]
    fn a_file_past_the_size_limit_is_refused_after_the_limit() {
        let error = GenomeFile::load("/dev/urandom").unwrap_err();
        assert!(
            matches!(&error, GenomeFileError::Read { error, .. } if error.kind() == io::ErrorKind::FileTooLarge)
        );
        assert_eq!(
            error.to_string(),
            "cannot read genome file /dev/urandom: more than 1048576 bytes, the most a genome file may hold: not a genome file"
        );
    }

    #[test]
    fn missing_file_is_a_read_error() {
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("absent.json");
        let error = GenomeFile::load(&path).unwrap_err();
        assert!(
            matches!(&error, GenomeFileError::Read { error, .. } if error.kind() == io::ErrorKind::NotFound)
        );
        assert!(error.to_string().contains("absent.json"));
    }

    #[test]
    fn unwritable_place_is_a_write_error() {
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("no_such_directory").join("g.json");
        let error = example().save(&path).unwrap_err();
        assert!(matches!(error, GenomeFileError::Write { .. }));
        assert!(error.to_string().contains("g.json"));
    }

    #[test]
    fn non_finite_fitness_is_not_saved() {
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("nan_fitness.json");
        let mut file = example();
        file.fitness = f64::NAN;
        let error = file.save(&path).unwrap_err();
        assert!(matches!(error, GenomeFileError::NonFiniteFitness { .. }));
        assert!(error.to_string().contains("nan_fitness.json"));
        assert!(!path.exists());
    }

    #[test]
    fn the_example_in_the_format_document_loads() {
        // The example's "genes" array opens with 0.31, −0.39 and ends with the
        // output biases −0.609, −0.096 (genes 504, 505).
        let document = include_str!("../../../docs/GENOME_FORMAT.md");
        let example = document
            .split("<!-- example genome file: begin -->\n```json\n")
            .nth(1)
            .and_then(|rest| rest.split("```\n<!-- example genome file: end -->").next())
            .expect("docs/GENOME_FORMAT.md has the marked example");
        let (file, software) =
            GenomeFile::from_json(example.as_bytes(), Path::new("GENOME_FORMAT.md")).unwrap();
        assert_eq!(
            software.as_deref(),
            Some("foraging 0.1.0 (commit 5052858a1b2c)")
        );
        assert_eq!(file.behaviour, Behaviour::Generalist);
        assert_eq!((file.team_size, file.run, file.generation), (2, 1, 1000));
        assert_eq!((file.fitness, file.seed), (9.0, 42));
        let genes = file.genome.genes();
        assert_eq!((genes[0], genes[1]), (0.31, -0.39));
        assert_eq!((genes[504], genes[505]), (-0.609, -0.096));
    }

    fn finite() -> impl Strategy<Value = f64> {
        prop::num::f64::NORMAL | prop::num::f64::SUBNORMAL | prop::num::f64::ZERO
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]

        #[test]
        fn round_trip_is_bit_exact(
            genes in prop::collection::vec(finite(), GENOME_LENGTH),
            behaviour in prop::sample::select(Behaviour::ALL.to_vec()),
            team_size in 0..=MAX_TEAM_SIZE,
            run: u32,
            generation: u32,
            fitness in finite(),
            seed: u64,
        ) {
            let directory = tempfile::tempdir().unwrap();
            let path = directory.path().join("genome.json");
            let file = GenomeFile {
                behaviour, team_size, run, generation, fitness, seed,
                genome: Genome::from_genes(&genes).unwrap(),
            };
            file.save(&path).unwrap();
            let loaded = GenomeFile::load(&path).unwrap();
            let bits = |g: &GenomeFile| g.genome.genes().map(f64::to_bits);
            prop_assert_eq!(bits(&loaded), bits(&file));
            prop_assert_eq!(loaded.fitness.to_bits(), fitness.to_bits());
            prop_assert_eq!(
                (loaded.behaviour, loaded.team_size, loaded.run, loaded.generation, loaded.seed),
                (behaviour, team_size, run, generation, seed)
            );
            // Same content, same bytes.
            prop_assert_eq!(fs::read_to_string(&path).unwrap(), loaded.to_json());
        }
    }

    #[test]
    fn a_team_size_past_the_maximum_is_refused_before_the_genes() {
        for found in [101, u32::MAX] {
            let mut value = example_value();
            value["team_size"] = json!(found);
            let (error, message) = load_value("huge.json", &value);
            assert!(
                matches!(error, GenomeFileError::TeamSize { found: f, .. } if f == found),
                "{message}"
            );
            assert!(
                message.ends_with(&format!(
                    "huge.json: team_size {found} is more than 100 robots (robots start at random free spots of the arena, and from about 190 some layouts find none)"
                )),
                "{message}"
            );
        }
        let mut value = example_value();
        value["team_size"] = json!(MAX_TEAM_SIZE);
        let text = serde_json::to_string_pretty(&value).unwrap();
        GenomeFile::from_bytes(text.as_bytes(), Path::new("largest.json")).unwrap();
    }
}
