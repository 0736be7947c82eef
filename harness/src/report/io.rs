//! Writing output files atomically: to a temporary name in the same directory, then a rename, so
//! that a half-written file never carries the final name.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use super::ReportError;

/// The temporary name used while `path` is being written: `.partial-<name>` in the same directory
/// (hidden, and keeping the extension, which the PNG encoder reads to choose the format).
pub fn partial_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(format!(".partial-{name}"))
}

/// Writes `bytes` to `path` atomically (temporary file, flush and sync, rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), ReportError> {
    let tmp = partial_path(path);
    let io = |source| ReportError::Io {
        path: tmp.clone(),
        source,
    };
    let mut f = fs::File::create(&tmp).map_err(io)?;
    f.write_all(bytes).map_err(io)?;
    f.sync_all().map_err(io)?;
    drop(f);
    rename(&tmp, path)
}

/// Renames a finished temporary file onto its final name.
pub fn rename(tmp: &Path, path: &Path) -> Result<(), ReportError> {
    fs::rename(tmp, path).map_err(|source| ReportError::Io {
        path: path.to_path_buf(),
        source,
    })
}
