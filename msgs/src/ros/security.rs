//! DDS Security for a node, configured the ROS 2 way (docs/SECURITY.md).
//!
//! As rcl reads them:
//!
//! * `ROS_SECURITY_ENABLE=true` turns security on (any other value, or unset: off,
//!   whatever else is set);
//! * `ROS_SECURITY_STRATEGY=Enforce` makes a missing enclave an error; any other
//!   value is *permissive*: without an enclave the node runs unsecured, with a
//!   warning;
//! * `ROS_SECURITY_KEYSTORE` is an SROS2 keystore; the node's enclave is
//!   `ROS_SECURITY_ENCLAVE_OVERRIDE` if set, else `--ros-args --enclave NAME`
//!   (`-e`), else `/`; its files are in `<keystore>/enclaves/<NAME>/`
//!   ([`ENCLAVE_FILES`]).
//!
//! The DDS side is RustDDS's built-in plugins (authentication, access control,
//! AES-GCM cryptography), compiled in by the `security` feature. A binary built
//! without it refuses to start when security is enforced.

use std::path::{Path, PathBuf};

/// `true` turns DDS Security on.
pub const ENABLE_VARIABLE: &str = "ROS_SECURITY_ENABLE";
/// `Enforce` or (anything else) permissive.
pub const STRATEGY_VARIABLE: &str = "ROS_SECURITY_STRATEGY";
/// The SROS2 keystore's directory.
pub const KEYSTORE_VARIABLE: &str = "ROS_SECURITY_KEYSTORE";
/// An enclave that replaces the one of `--ros-args --enclave`.
pub const ENCLAVE_OVERRIDE_VARIABLE: &str = "ROS_SECURITY_ENCLAVE_OVERRIDE";

/// The files of an enclave's directory, under the names rmw_dds_common (and
/// RustDDS's `with_ros_default_names`) look for: the identity CA's certificate,
/// the participant's certificate and private key, the permissions CA's
/// certificate, and the governance and permissions documents signed by it.
pub const ENCLAVE_FILES: [&str; 6] = [
    "identity_ca.cert.pem",
    "cert.pem",
    "key.pem",
    "permissions_ca.cert.pem",
    "governance.p7s",
    "permissions.p7s",
];

/// Whether DDS Security was compiled into this binary (the `security` feature).
pub const SECURITY_BUILT: bool = cfg!(feature = "security");

/// What `ROS_SECURITY_STRATEGY` asks for when an enclave cannot be used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// Refuse to start.
    Enforce,
    /// Start unsecured, with a warning.
    Permissive,
}

/// A node's DDS Security, resolved from the environment and the command line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Security {
    /// Security is not asked for: open DDS, as without the feature.
    Off,
    /// Secured with the files of `directory`.
    Enclave {
        /// The enclave's name, e.g. `/footbot_0/controller_node`.
        name: String,
        /// `<keystore>/enclaves/<name>`, holding [`ENCLAVE_FILES`].
        directory: PathBuf,
    },
    /// Asked for, permissive, and not possible: open DDS; the node warns `reason`.
    Unsecured {
        /// Why the node is not secured.
        reason: String,
    },
}

/// Why a node asked to be secured cannot start.
#[derive(Debug, thiserror::Error)]
pub enum SecurityError {
    /// Enforced, without a keystore.
    #[error(
        "{ENABLE_VARIABLE}=true and {STRATEGY_VARIABLE}=Enforce, but {KEYSTORE_VARIABLE} is not set"
    )]
    NoKeystore,
    /// Not an enclave name.
    #[error(
        "`{0}` is not an enclave name: it must be absolute, like /footbot_0/controller_node \
         (parts of letters, digits and `_`, not starting with a digit)"
    )]
    EnclaveName(String),
    /// Enforced, and the enclave's directory or one of its files is missing.
    #[error(
        "enclave {enclave}: {path} is missing (create the enclave with \
         `ros2 security create_enclave {keystore} {enclave}` or scripts/make-keystore)"
    )]
    Missing {
        /// The enclave.
        enclave: String,
        /// The keystore.
        keystore: String,
        /// The directory or file.
        path: String,
        /// The system's reason.
        #[source]
        source: std::io::Error,
    },
    /// Enforced, in a binary built without the `security` feature.
    #[error(
        "{ENABLE_VARIABLE}=true and {STRATEGY_VARIABLE}=Enforce, but this binary was built \
         without DDS Security: rebuild it with `--features security`"
    )]
    NotBuilt,
}

impl Security {
    /// From the process's environment and `enclave_argument` (`--enclave`).
    pub fn from_env(enclave_argument: Option<&str>) -> Result<Security, SecurityError> {
        Self::resolve(|name| std::env::var(name).ok(), enclave_argument)
    }

    /// From the variables `lookup` gives and `enclave_argument`, as rcl decides,
    /// for this binary ([`SECURITY_BUILT`]).
    pub fn resolve(
        lookup: impl Fn(&str) -> Option<String>,
        enclave_argument: Option<&str>,
    ) -> Result<Security, SecurityError> {
        Self::resolve_for(SECURITY_BUILT, lookup, enclave_argument)
    }

    /// [`Security::resolve`] for a binary built with (`built`) or without the
    /// `security` feature.
    fn resolve_for(
        built: bool,
        lookup: impl Fn(&str) -> Option<String>,
        enclave_argument: Option<&str>,
    ) -> Result<Security, SecurityError> {
        if lookup(ENABLE_VARIABLE).as_deref() != Some("true") {
            return Ok(Security::Off);
        }
        let strategy = match lookup(STRATEGY_VARIABLE).as_deref() {
            Some("Enforce") => Strategy::Enforce,
            _ => Strategy::Permissive,
        };
        let unsecured = |reason: String| Ok(Security::Unsecured { reason });
        if !built {
            return match strategy {
                Strategy::Enforce => Err(SecurityError::NotBuilt),
                Strategy::Permissive => unsecured(
                    "this binary was built without DDS Security (`--features security`)".into(),
                ),
            };
        }
        let Some(keystore) = lookup(KEYSTORE_VARIABLE).filter(|k| !k.is_empty()) else {
            return match strategy {
                Strategy::Enforce => Err(SecurityError::NoKeystore),
                Strategy::Permissive => unsecured(format!("{KEYSTORE_VARIABLE} is not set")),
            };
        };
        let name = lookup(ENCLAVE_OVERRIDE_VARIABLE)
            .filter(|e| !e.is_empty())
            .or_else(|| enclave_argument.map(str::to_owned))
            .unwrap_or_else(|| "/".to_owned());
        let directory = enclave_directory(Path::new(&keystore), &name)?;
        match missing_file(&directory) {
            None => Ok(Security::Enclave { name, directory }),
            Some((path, source)) => match strategy {
                Strategy::Enforce => Err(SecurityError::Missing {
                    enclave: name,
                    keystore,
                    path: path.display().to_string(),
                    source,
                }),
                Strategy::Permissive => unsecured(format!(
                    "enclave {name}: {} is missing ({source})",
                    path.display()
                )),
            },
        }
    }
}

/// `<keystore>/enclaves/<name>` for a valid enclave name.
pub fn enclave_directory(keystore: &Path, name: &str) -> Result<PathBuf, SecurityError> {
    let bad = || SecurityError::EnclaveName(name.to_owned());
    let relative = name.strip_prefix('/').ok_or_else(bad)?;
    let mut directory = keystore.join("enclaves");
    if relative.is_empty() {
        return Ok(directory);
    }
    for part in relative.split('/') {
        let valid = part.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            && part.chars().next().is_some_and(|c| !c.is_ascii_digit());
        if !valid {
            return Err(bad());
        }
        directory.push(part);
    }
    Ok(directory)
}

/// The first of the enclave's directory and [`ENCLAVE_FILES`] that is not a
/// readable file (or directory), with the reason.
fn missing_file(directory: &Path) -> Option<(PathBuf, std::io::Error)> {
    if let Err(error) = std::fs::read_dir(directory) {
        return Some((directory.to_owned(), error));
    }
    ENCLAVE_FILES.iter().find_map(|file| {
        let path = directory.join(file);
        match std::fs::File::open(&path).and_then(|f| f.metadata()) {
            Ok(metadata) if metadata.is_file() => None,
            Ok(_) => Some((path, std::io::Error::other("not a file"))),
            Err(error) => Some((path, error)),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resolve(vars: &[(&str, &str)], argument: Option<&str>) -> Result<Security, SecurityError> {
        resolve_for(true, vars, argument)
    }

    fn resolve_for(
        built: bool,
        vars: &[(&str, &str)],
        argument: Option<&str>,
    ) -> Result<Security, SecurityError> {
        Security::resolve_for(
            built,
            |name| {
                vars.iter()
                    .find(|(n, _)| *n == name)
                    .map(|(_, v)| (*v).to_owned())
            },
            argument,
        )
    }

    /// A keystore with enclave `/a/b`, its files empty.
    fn keystore() -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        let enclave = dir.path().join("enclaves/a/b");
        std::fs::create_dir_all(&enclave).unwrap();
        for file in ENCLAVE_FILES {
            std::fs::write(enclave.join(file), "").unwrap();
        }
        dir
    }

    #[test]
    fn security_is_off_unless_enable_is_exactly_true() {
        for enable in [None, Some("false"), Some("TRUE"), Some("1")] {
            let mut vars = vec![
                (KEYSTORE_VARIABLE, "/nowhere"),
                (STRATEGY_VARIABLE, "Enforce"),
            ];
            if let Some(value) = enable {
                vars.push((ENABLE_VARIABLE, value));
            }
            assert_eq!(resolve(&vars, None).unwrap(), Security::Off, "{enable:?}");
        }
    }

    #[test]
    fn enclave_names_map_to_keystore_directories() {
        let keystore = Path::new("/ks");
        assert_eq!(
            enclave_directory(keystore, "/").unwrap(),
            Path::new("/ks/enclaves")
        );
        assert_eq!(
            enclave_directory(keystore, "/footbot_0/controller_node").unwrap(),
            Path::new("/ks/enclaves/footbot_0/controller_node")
        );
        for bad in ["", "sim", "/a//b", "/a/", "/../x", "/a/b.c", "/0a", "/a b"] {
            assert!(
                matches!(
                    enclave_directory(keystore, bad),
                    Err(SecurityError::EnclaveName(_))
                ),
                "{bad}"
            );
        }
    }

    #[test]
    fn the_override_wins_over_the_argument_and_the_files_must_be_there() {
        let dir = keystore();
        let ks = dir.path().to_str().unwrap();
        let enforce = [
            (ENABLE_VARIABLE, "true"),
            (STRATEGY_VARIABLE, "Enforce"),
            (KEYSTORE_VARIABLE, ks),
        ];
        let expected = Security::Enclave {
            name: "/a/b".into(),
            directory: dir.path().join("enclaves/a/b"),
        };
        assert_eq!(resolve(&enforce, Some("/a/b")).unwrap(), expected);
        let mut overridden = enforce.to_vec();
        overridden.push((ENCLAVE_OVERRIDE_VARIABLE, "/a/b"));
        assert_eq!(resolve(&overridden, Some("/elsewhere")).unwrap(), expected);

        // Enforce: a missing enclave, or one missing file, is an error naming it.
        let error = resolve(&enforce, Some("/a/c")).unwrap_err().to_string();
        assert!(error.contains("enclaves/a/c is missing"), "{error}");
        assert!(error.contains("create_enclave"), "{error}");
        std::fs::remove_file(dir.path().join("enclaves/a/b/permissions.p7s")).unwrap();
        let error = resolve(&enforce, Some("/a/b")).unwrap_err().to_string();
        assert!(error.contains("a/b/permissions.p7s is missing"), "{error}");
        let no_keystore = &enforce[..2];
        assert!(matches!(
            resolve(no_keystore, None),
            Err(SecurityError::NoKeystore)
        ));
        assert!(matches!(
            resolve(&enforce, Some("a/b")),
            Err(SecurityError::EnclaveName(_))
        ));

        // Permissive (any other strategy): unsecured, saying why.
        for strategy in ["Permissive", "enforce", ""] {
            let permissive = [
                (ENABLE_VARIABLE, "true"),
                (STRATEGY_VARIABLE, strategy),
                (KEYSTORE_VARIABLE, ks),
            ];
            match resolve(&permissive, Some("/a/b")).unwrap() {
                Security::Unsecured { reason } => {
                    assert!(reason.contains("permissions.p7s"), "{reason}")
                }
                other => panic!("{other:?}"),
            }
        }
        match resolve(&[(ENABLE_VARIABLE, "true")], None).unwrap() {
            Security::Unsecured { reason } => assert!(reason.contains(KEYSTORE_VARIABLE)),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_binary_without_security_refuses_enforced_security() {
        let dir = keystore();
        let ks = dir.path().to_str().unwrap();
        let enforce = [
            (ENABLE_VARIABLE, "true"),
            (STRATEGY_VARIABLE, "Enforce"),
            (KEYSTORE_VARIABLE, ks),
        ];
        let error = resolve_for(false, &enforce, Some("/a/b")).unwrap_err();
        assert!(matches!(error, SecurityError::NotBuilt), "{error}");
        assert!(error.to_string().contains("--features security"));
        match resolve_for(false, &enforce[..1], Some("/a/b")).unwrap() {
            Security::Unsecured { reason } => assert!(reason.contains("without DDS Security")),
            other => panic!("{other:?}"),
        }
    }
}
