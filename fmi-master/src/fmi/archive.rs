//! Safe reading and extraction of a zip archive (FMU or SSP) into a private temporary folder.
//!
//! [`Archive::open`] checks every entry of the central directory before anything is read: names
//! (absolute paths, drive prefixes, `..` components, backslashes that would hide either, and the
//! same name twice), symbolic links, the number of entries, every entry's decompressed size, the
//! total, and the compression ratio, against the bounds of [`limits`](super::limits). Nothing can
//! land outside the folder, and no entry can decompress to more than its header declares (reading
//! stops there), so what the checks saw is what gets written. A single entry can be read without
//! extracting anything ([`Archive::entry`]), so that an FMU's description is read and checked
//! before the rest is unpacked.

use std::collections::HashSet;
use std::fs;
use std::io::{self, Read, Seek, SeekFrom};
use std::path::{Component, Path, PathBuf};

use super::FmiError;
use super::limits::{
    MAX_COMPRESSION_RATIO, MAX_ENTRIES, MAX_ENTRY_BYTES, MAX_UNPACKED_BYTES,
    RATIO_CHECKED_ABOVE_BYTES,
};

/// The relative path an entry name stands for, or `None` if it could leave the target folder.
pub fn safe_relative_path(entry: &str) -> Option<PathBuf> {
    if entry.is_empty() || entry.contains('\0') {
        return None;
    }
    // Treat backslashes as separators for the check, so `..\x` and `\x` are caught too.
    let normalised = entry.replace('\\', "/");
    if normalised.starts_with('/') {
        return None;
    }
    let mut relative = PathBuf::new();
    for part in normalised.split('/') {
        if part.is_empty() || part == "." {
            continue;
        }
        if part == ".." || part.contains(':') {
            return None;
        }
        relative.push(part);
    }
    // Belt and braces: only normal components may remain.
    if relative
        .components()
        .any(|c| !matches!(c, Component::Normal(_)))
    {
        return None;
    }
    Some(relative)
}

/// One checked entry of the central directory.
#[derive(Debug)]
struct Entry {
    index: usize,
    name: String,
    relative: PathBuf,
    is_dir: bool,
    /// Decompressed size (bytes) as declared; reading never yields more.
    size: u64,
}

/// A zip archive whose every entry has been checked (see the module documentation).
pub struct Archive {
    path: PathBuf,
    zip: zip::ZipArchive<io::BufReader<fs::File>>,
    entries: Vec<Entry>,
}

impl std::fmt::Debug for Archive {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Archive")
            .field("path", &self.path)
            .field("entries", &self.entries.len())
            .finish()
    }
}

/// The number of entries the end record of the zip archive `file` declares (the zip64 record's if
/// there is one), read without parsing the central directory; `None` if there is no end record
/// (then the zip reader says what is wrong).
fn declared_entry_count(file: &mut fs::File) -> io::Result<Option<u64>> {
    const END_RECORD: usize = 22;
    const END_SIGNATURE: [u8; 4] = [0x50, 0x4b, 0x05, 0x06];
    const ZIP64_LOCATOR: usize = 20;
    const ZIP64_LOCATOR_SIGNATURE: [u8; 4] = [0x50, 0x4b, 0x06, 0x07];
    const ZIP64_END_SIGNATURE: [u8; 4] = [0x50, 0x4b, 0x06, 0x06];
    let length = file.seek(SeekFrom::End(0))?;
    // The end record is the last thing but for a comment of at most 65 535 bytes.
    let tail_length = length.min((END_RECORD + ZIP64_LOCATOR + 0xFFFF) as u64);
    file.seek(SeekFrom::Start(length - tail_length))?;
    let mut tail = vec![0; tail_length as usize];
    file.read_exact(&mut tail)?;
    let Some(end) = (0..tail.len().saturating_sub(END_RECORD - 1))
        .rev()
        .find(|&i| tail[i..i + 4] == END_SIGNATURE)
    else {
        return Ok(None);
    };
    let count = u16::from_le_bytes([tail[end + 10], tail[end + 11]]);
    if count != u16::MAX || end < ZIP64_LOCATOR {
        return Ok(Some(u64::from(count)));
    }
    let locator = &tail[end - ZIP64_LOCATOR..end];
    if locator[..4] != ZIP64_LOCATOR_SIGNATURE {
        return Ok(Some(u64::from(count)));
    }
    let offset = u64::from_le_bytes(locator[8..16].try_into().expect("8 bytes"));
    let mut record = [0u8; 40];
    file.seek(SeekFrom::Start(offset))?;
    if file.read_exact(&mut record).is_err() || record[..4] != ZIP64_END_SIGNATURE {
        return Ok(Some(u64::from(count)));
    }
    Ok(Some(u64::from_le_bytes(
        record[32..40].try_into().expect("8 bytes"),
    )))
}

/// A reader that fails once more than `limit` bytes come out of `inner`.
struct Bounded<R> {
    inner: R,
    remaining: u64,
}

impl<R: Read> Read for Bounded<R> {
    fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(out)?;
        if n as u64 > self.remaining {
            return Err(io::Error::new(
                io::ErrorKind::InvalidData,
                "it decompresses to more bytes than its header declares",
            ));
        }
        self.remaining -= n as u64;
        Ok(n)
    }
}

impl Archive {
    /// Opens the zip archive at `path` and checks every entry; fails, naming the entry and the
    /// bound, if one is unsafe or too large.
    pub fn open(path: &Path) -> Result<Archive, FmiError> {
        let io_error = |source| FmiError::Io {
            path: path.to_path_buf(),
            error: source,
        };
        let mut file = fs::File::open(path).map_err(io_error)?;
        let too_many = |count: u64| FmiError::Unsupported {
            path: path.to_path_buf(),
            message: format!(
                "the archive has {count} entries, more than the {MAX_ENTRIES} allowed (MAX_ENTRIES)"
            ),
        };
        // Before the zip reader holds the whole central directory in memory.
        if let Some(count) = declared_entry_count(&mut file).map_err(io_error)?
            && count > MAX_ENTRIES as u64
        {
            return Err(too_many(count));
        }
        file.rewind().map_err(io_error)?;
        let not_a_zip = |e: zip::result::ZipError| FmiError::NotAZip {
            path: path.to_path_buf(),
            reason: e.to_string(),
        };
        let mut zip = zip::ZipArchive::new(io::BufReader::new(file)).map_err(not_a_zip)?;
        let too_large = |entry: &str, message: String| FmiError::ArchiveLimit {
            archive: path.to_path_buf(),
            entry: entry.to_string(),
            message,
        };
        if zip.len() > MAX_ENTRIES {
            return Err(too_many(zip.len() as u64));
        }
        let mut entries = Vec::with_capacity(zip.len());
        let mut seen = HashSet::with_capacity(zip.len());
        let mut total: u64 = 0;
        for index in 0..zip.len() {
            let entry = zip.by_index(index).map_err(not_a_zip)?;
            let name = String::from_utf8_lossy(entry.name_raw()).into_owned();
            let unsafe_entry = || FmiError::UnsafeEntry {
                archive: path.to_path_buf(),
                entry: name.clone(),
            };
            let relative = safe_relative_path(&name).ok_or_else(unsafe_entry)?;
            if entry.is_symlink() {
                return Err(FmiError::SymbolicLink {
                    archive: path.to_path_buf(),
                    entry: name,
                });
            }
            if !seen.insert(relative.clone()) {
                return Err(FmiError::CorruptEntry {
                    archive: path.to_path_buf(),
                    entry: name,
                    reason: "the archive has two entries of that name".into(),
                });
            }
            let size = entry.size();
            let compressed = entry.compressed_size();
            if size > MAX_ENTRY_BYTES {
                return Err(too_large(
                    &name,
                    format!(
                        "decompresses to {size} bytes, more than the {MAX_ENTRY_BYTES} allowed for one entry (MAX_ENTRY_BYTES)"
                    ),
                ));
            }
            if size > RATIO_CHECKED_ABOVE_BYTES
                && size > compressed.saturating_mul(MAX_COMPRESSION_RATIO)
            {
                return Err(too_large(
                    &name,
                    format!(
                        "decompresses from {compressed} to {size} bytes, a compression ratio above the {MAX_COMPRESSION_RATIO}:1 allowed (MAX_COMPRESSION_RATIO)"
                    ),
                ));
            }
            total = total.saturating_add(size);
            if total > MAX_UNPACKED_BYTES {
                return Err(too_large(
                    &name,
                    format!(
                        "with it the archive decompresses to more than the {MAX_UNPACKED_BYTES} bytes allowed in all (MAX_UNPACKED_BYTES)"
                    ),
                ));
            }
            let is_dir = entry.is_dir();
            drop(entry);
            entries.push(Entry {
                index,
                name,
                relative,
                is_dir,
                size,
            });
        }
        Ok(Archive {
            path: path.to_path_buf(),
            zip,
            entries,
        })
    }

    /// The archive's file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    fn find(&self, relative: &str) -> Option<&Entry> {
        let wanted = Path::new(relative);
        self.entries
            .iter()
            .find(|e| !e.is_dir && e.relative == wanted)
    }

    /// The declared decompressed size (bytes) of the file `relative` (e.g. `modelDescription.xml`),
    /// if the archive has it.
    pub fn size_of(&self, relative: &str) -> Option<u64> {
        self.find(relative).map(|e| e.size)
    }

    /// A reader of the file `relative`, if the archive has it; it yields at most the declared size
    /// (more is a read error), and a corrupt entry is a read error too.
    pub fn entry(&mut self, relative: &str) -> Result<Option<impl Read + '_>, FmiError> {
        let Some(entry) = self.find(relative) else {
            return Ok(None);
        };
        let (index, size) = (entry.index, entry.size);
        let reader = self.zip.by_index(index).map_err(|e| FmiError::NotAZip {
            path: self.path.clone(),
            reason: e.to_string(),
        })?;
        Ok(Some(Bounded {
            inner: reader,
            remaining: size,
        }))
    }

    /// Extracts every entry into a new private temporary folder and returns it (removed when
    /// dropped, also when extraction fails half-way).
    pub fn extract(mut self) -> Result<tempfile::TempDir, FmiError> {
        let folder = tempfile::Builder::new()
            .prefix("fmi-master-")
            .tempdir()
            .map_err(|source| FmiError::Io {
                path: std::env::temp_dir(),
                error: source,
            })?;
        for entry in &self.entries {
            let target = folder.path().join(&entry.relative);
            // Named by the archive and the entry: the extraction folder is gone when the error
            // is shown.
            let unwritable = |source: io::Error| FmiError::CorruptEntry {
                archive: self.path.clone(),
                entry: entry.name.clone(),
                reason: format!(
                    "it cannot be extracted ({source}): another entry uses its path, or a part \
                     of it, as a file and as a folder"
                ),
            };
            if entry.is_dir {
                fs::create_dir_all(&target).map_err(unwritable)?;
                continue;
            }
            if let Some(parent) = target.parent() {
                fs::create_dir_all(parent).map_err(unwritable)?;
            }
            let reader = self
                .zip
                .by_index(entry.index)
                .map_err(|e| FmiError::NotAZip {
                    path: self.path.clone(),
                    reason: e.to_string(),
                })?;
            let mut reader = Bounded {
                inner: reader,
                remaining: entry.size,
            };
            let mut out = fs::File::create(&target).map_err(unwritable)?;
            io::copy(&mut reader, &mut out).map_err(|e| FmiError::CorruptEntry {
                archive: self.path.clone(),
                entry: entry.name.clone(),
                reason: if e.raw_os_error().is_some() {
                    format!("extracting it failed: {e}")
                } else {
                    e.to_string()
                },
            })?;
        }
        Ok(folder)
    }
}

/// Opens, checks and extracts the zip archive `archive` into a new private temporary folder and
/// returns it (removed when dropped). Fails, without writing anything, if any entry is unsafe or
/// too large.
pub fn extract(archive: &Path) -> Result<tempfile::TempDir, FmiError> {
    Archive::open(archive)?.extract()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_paths_that_leave_the_folder() {
        for bad in [
            "../evil.so",
            "a/../../evil",
            "/etc/passwd",
            "\\windows\\x",
            "a\\..\\..\\x",
            "C:/x",
            "",
        ] {
            assert_eq!(safe_relative_path(bad), None, "{bad:?} must be rejected");
        }
        assert_eq!(
            safe_relative_path("binaries/linux64/x.so"),
            Some(PathBuf::from("binaries/linux64/x.so"))
        );
        assert_eq!(
            safe_relative_path("./resources//a.txt"),
            Some(PathBuf::from("resources/a.txt"))
        );
    }

    #[test]
    fn a_reader_stops_at_the_declared_size() {
        let mut within = Bounded {
            inner: &b"abc"[..],
            remaining: 3,
        };
        let mut out = Vec::new();
        within.read_to_end(&mut out).unwrap();
        assert_eq!(out, b"abc");
        let mut beyond = Bounded {
            inner: &b"abcd"[..],
            remaining: 3,
        };
        let err = beyond.read_to_end(&mut Vec::new()).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidData);
    }
}
