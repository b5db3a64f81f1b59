//! A team directory: one genome file per robot of a team, `robot_<i>.genome` for
//! i = 0..S-1, as `evolution_node extract-team` writes it; robot i runs
//! `robot_<i>.genome`. Which robots are droppers and which collectors is decided
//! when the directory is written ([`Behaviour::specialist_team`](crate::Behaviour::specialist_team)).

use std::path::{Path, PathBuf};

use thiserror::Error;

/// The file of robot `robot` in a team directory.
pub fn file_name(robot: usize) -> String {
    format!("robot_{robot}.genome")
}

/// Why a directory is not a team directory.
#[derive(Debug, Error)]
pub enum TeamDirError {
    /// The directory cannot be listed.
    #[error("cannot read team directory {}", dir.display())]
    Read {
        /// The directory.
        dir: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// No robot's file is there.
    #[error("{} holds no robot_<i>.genome (write it with evolution_node extract-team)", dir.display())]
    Empty {
        /// The directory.
        dir: PathBuf,
    },
    /// A file is named like a robot's but not as [`file_name`] names one (a leading
    /// zero, `robot_01.genome`): which robot it is for is not certain.
    #[error(
        "{} holds {name}, which is not a robot's file name: robot i's is robot_<i>.genome, i without leading zeros (robot_{}.genome); rename it",
        dir.display(),
        robot
    )]
    NotARobotFile {
        /// The directory.
        dir: PathBuf,
        /// The file's name.
        name: String,
        /// The robot its number reads as.
        robot: usize,
    },
    /// The files are not robot 0 to S-1.
    #[error("{} has {count} genome files but no {}", dir.display(), file_name(*robot))]
    Missing {
        /// The directory.
        dir: PathBuf,
        /// The robots' files found.
        count: usize,
        /// The first robot below `count` without its file.
        robot: usize,
    },
}

/// The robots' files of the team directory `dir`, robot 0 first: every
/// `robot_<i>.genome` there, which must be robots 0 to S-1.
pub fn genome_files(dir: &Path) -> Result<Vec<PathBuf>, TeamDirError> {
    let read = |source| TeamDirError::Read {
        dir: dir.to_owned(),
        source,
    };
    let mut count = 0;
    for entry in std::fs::read_dir(dir).map_err(read)? {
        let name = entry.map_err(read)?.file_name();
        let name = name.to_string_lossy();
        let robot = name
            .strip_prefix("robot_")
            .and_then(|rest| rest.strip_suffix(".genome"))
            .and_then(|i| i.parse::<usize>().ok());
        if let Some(robot) = robot {
            if name != file_name(robot) {
                return Err(TeamDirError::NotARobotFile {
                    dir: dir.to_owned(),
                    name: name.into_owned(),
                    robot,
                });
            }
            count += 1;
        }
    }
    if count == 0 {
        return Err(TeamDirError::Empty {
            dir: dir.to_owned(),
        });
    }
    (0..count)
        .map(|robot| {
            let path = dir.join(file_name(robot));
            if path.is_file() {
                Ok(path)
            } else {
                Err(TeamDirError::Missing {
                    dir: dir.to_owned(),
                    count,
                    robot,
                })
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_files_are_robot_0_to_s_minus_1_in_order() {
        let dir = tempfile::tempdir().unwrap();
        for robot in [2, 0, 1] {
            std::fs::write(dir.path().join(file_name(robot)), "").unwrap();
        }
        std::fs::write(dir.path().join("notes.txt"), "").unwrap();
        let files = genome_files(dir.path()).unwrap();
        let names: Vec<_> = files
            .iter()
            .map(|f| f.file_name().unwrap().to_string_lossy().into_owned())
            .collect();
        assert_eq!(
            names,
            ["robot_0.genome", "robot_1.genome", "robot_2.genome"]
        );
    }

    #[test]
    fn an_empty_directory_or_a_gap_is_an_error_saying_which() {
        let dir = tempfile::tempdir().unwrap();
        let error = genome_files(dir.path()).unwrap_err();
        assert!(
            error.to_string().contains("holds no robot_<i>.genome"),
            "{error}"
        );
        std::fs::write(dir.path().join(file_name(0)), "").unwrap();
        std::fs::write(dir.path().join(file_name(2)), "").unwrap();
        let error = genome_files(dir.path()).unwrap_err();
        assert!(
            error
                .to_string()
                .ends_with("has 2 genome files but no robot_1.genome"),
            "{error}"
        );
        let error = genome_files(&dir.path().join("absent")).unwrap_err();
        assert!(matches!(error, TeamDirError::Read { .. }), "{error}");
    }

    #[test]
    fn a_file_named_with_a_leading_zero_is_named_in_the_error() {
        let dir = tempfile::tempdir().unwrap();
        for name in ["robot_0.genome", "robot_1.genome", "robot_01.genome"] {
            std::fs::write(dir.path().join(name), "").unwrap();
        }
        let error = genome_files(dir.path()).unwrap_err();
        assert!(
            matches!(error, TeamDirError::NotARobotFile { robot: 1, .. }),
            "{error}"
        );
        let text = error.to_string();
        assert!(
            text.ends_with(
                "holds robot_01.genome, which is not a robot's file name: robot i's is robot_<i>.genome, i without leading zeros (robot_1.genome); rename it"
            ),
            "{text}"
        );
        assert!(!text.contains("robot_2"), "{text}");
    }
}
