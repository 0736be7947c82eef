//! Where an FMU's shared library is, and the guarantee that it is inside the FMU: loading an FMU
//! never runs code from anywhere else.
//!
//! The modelIdentifier names the library (`binaries/linux64/<modelIdentifier>.so`, FMI 3.0:
//! `binaries/x86_64-linux/<modelIdentifier>.so`); it must be a
//! plain file name, checked before any path is built from it. The path is then resolved (symbolic
//! links followed) and must still lie inside the FMU's folder.

use std::path::{Path, PathBuf};

use super::{FmiError, FmiVersion, fmu::platform};

/// What a modelIdentifier may be, as said in error messages.
pub const PLAIN_FILE_NAME: &str =
    "a plain file name: not empty, no `/` or `\\`, no `..`, no `:`, no NUL or control character";

/// Whether `identifier` can name a file in the binaries folder and nothing else: not empty, no
/// path separator (`/`, `\`), no `..`, no drive or stream separator `:`, no NUL or other control
/// character. (An absolute path starts with a separator, so it is refused too.)
pub fn is_plain_file_name(identifier: &str) -> bool {
    !identifier.is_empty()
        && identifier != "."
        && !identifier.contains("..")
        && !identifier
            .chars()
            .any(|c| matches!(c, '/' | '\\' | ':') || c.is_control())
}

/// The shared library of the FMU of `version` unpacked in `root`
/// (`binaries/<platform>/<identifier>.so`), resolved and checked to be a file inside `root`.
/// `origin` (the archive or folder the user named) is used in errors.
pub fn binary_path(
    root: &Path,
    identifier: &str,
    version: FmiVersion,
    origin: &Path,
) -> Result<PathBuf, FmiError> {
    let platform = platform(version);
    let expected = format!("binaries/{platform}/{identifier}.so");
    if !is_plain_file_name(identifier) {
        return Err(FmiError::Unsupported {
            path: origin.to_path_buf(),
            message: format!(
                "modelIdentifier \"{}\" is not allowed (allowed: {PLAIN_FILE_NAME})",
                identifier.escape_debug()
            ),
        });
    }
    let missing = || FmiError::MissingEntry {
        archive: origin.to_path_buf(),
        entry: format!("{expected} (this master runs {platform} binaries of {version})"),
    };
    let candidate = root
        .join("binaries")
        .join(platform)
        .join(format!("{identifier}.so"));
    let resolved = match candidate.canonicalize() {
        Ok(resolved) => resolved,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Err(missing()),
        Err(error) => {
            return Err(FmiError::Io {
                path: candidate,
                error,
            });
        }
    };
    let root = root.canonicalize().map_err(|error| FmiError::Io {
        path: root.to_path_buf(),
        error,
    })?;
    if !resolved.starts_with(&root) {
        return Err(FmiError::Unsupported {
            path: origin.to_path_buf(),
            message: format!(
                "{expected} resolves to {}, outside the FMU: only a binary inside the FMU is loaded",
                resolved.display()
            ),
        });
    }
    if !resolved.is_file() {
        return Err(missing());
    }
    Ok(resolved)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_plain_file_names_are_identifiers() {
        for good in ["SpinePlant", "toy", "A_B_C", "model.v2", "x-1"] {
            assert!(is_plain_file_name(good), "{good:?} must be accepted");
        }
        for bad in [
            "",
            ".",
            "..",
            "../toy",
            "a/../b",
            "a..b",
            "/tmp/evil",
            "sub/toy",
            "..\\toy",
            "C:evil",
            "to\0y",
            "to\ny",
        ] {
            assert!(!is_plain_file_name(bad), "{bad:?} must be refused");
        }
    }
}
