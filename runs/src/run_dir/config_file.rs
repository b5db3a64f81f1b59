//! `config.toml`: the resolved experiment, under one comment line naming the
//! software that started the run, and the one check that a run directory is of an
//! experiment's configuration ([`check_config`]).

use std::path::Path;

use super::error::RunDirError;
use super::layout::CONFIG_FILE;

/// How the first line of a run's `config.toml` begins; the software follows.
pub const CONFIG_SOFTWARE_PREFIX: &str = "# Resolved experiment, written by ";

/// The text of `config.toml` for the resolved experiment `config` (its TOML):
/// `# Resolved experiment, written by foraging <version>` then `config`. The comment
/// changes nothing for a TOML reader.
pub fn config_file_text(config: &str) -> String {
    format!("{CONFIG_SOFTWARE_PREFIX}{}\n{config}", msgs::software())
}

/// The resolved experiment in the text of a `config.toml`: without the software
/// line, so a run started by another build of the software compares equal; files
/// without that line (written before it existed) are taken whole.
pub fn config_of_file_text(text: &str) -> &str {
    text.strip_prefix(CONFIG_SOFTWARE_PREFIX)
        .and_then(|rest| rest.split_once('\n'))
        .map_or(text, |(_, config)| config)
}

/// Whether the text of a `config.toml`, `stored`, is of the resolved experiment
/// `config`: the software line aside, equal (any build may resume a run).
pub fn is_of_config(stored: &str, config: &str) -> bool {
    config_of_file_text(stored) == config
}

/// The check `evolve`, `status` and `slurm` make of a started run directory `dir`:
/// its `config.toml` must be of the resolved experiment `config`
/// ([`is_of_config`]), or the error is [`RunDirError::ConfigMismatch`].
pub fn check_config(dir: &Path, config: &str) -> Result<(), RunDirError> {
    let path = dir.join(CONFIG_FILE);
    let stored = std::fs::read_to_string(&path).map_err(|e| RunDirError::io(&path, e))?;
    if is_of_config(&stored, config) {
        Ok(())
    } else {
        Err(RunDirError::ConfigMismatch {
            dir: dir.to_owned(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_file_names_the_software_and_reads_back_as_the_config() {
        let config = "name = \"x\"\nseed = 1\n";
        let text = config_file_text(config);
        assert_eq!(
            text.lines().next().unwrap(),
            format!("# Resolved experiment, written by {}", msgs::software())
        );
        assert_eq!(config_of_file_text(&text), config);
        // Another build of the software: the same experiment.
        let other = text.replace(msgs::SOFTWARE_VERSION, "9.9.9 (commit unknown)");
        assert_eq!(config_of_file_text(&other), config);
        // A file from before the software line.
        assert_eq!(config_of_file_text(config), config);
        // TOML readers skip the comment.
        let value: toml::Table = toml::from_str(&text).unwrap();
        assert_eq!(value["name"].as_str(), Some("x"));
    }

    #[test]
    fn a_directory_of_another_configuration_fails_the_check_naming_it() {
        let tmp = tempfile::tempdir().unwrap();
        let config = "name = \"x\"\nseed = 1\n";
        std::fs::write(tmp.path().join(CONFIG_FILE), config_file_text(config)).unwrap();
        check_config(tmp.path(), config).unwrap();
        let error = check_config(tmp.path(), "name = \"x\"\nseed = 2\n").unwrap_err();
        assert!(
            matches!(error, RunDirError::ConfigMismatch { .. }),
            "{error}"
        );
        assert_eq!(
            error.to_string(),
            format!(
                "{} was started with another configuration (its config.toml differs from this experiment's); choose another output_dir or restore the configuration",
                tmp.path().display()
            )
        );
    }
}
