//! `config.toml`: the resolved experiment, under one comment line naming the
//! software that started the run.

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
}
