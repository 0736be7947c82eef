//! A loaded FMU (FMI 2.0 or 3.0 co-simulation): its extracted folder, its model description and
//! its opened binary.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::archive::Archive;
use super::binary::{Api, Library};
use super::limits::MAX_MODEL_DESCRIPTION_BYTES;
use super::model_description::{CoSimulation, ModelDescription};
use super::{FmiError, FmiVersion, loading};

/// The platform folder this master loads FMI 2.0 binaries from.
pub const PLATFORM: &str = "linux64";

/// The platform folder this master loads FMI 3.0 binaries from (FMI 3.0's platform tuple).
pub const PLATFORM3: &str = "x86_64-linux";

/// The platform folder under `binaries/` for an FMU of `version`.
pub fn platform(version: FmiVersion) -> &'static str {
    match version {
        FmiVersion::Fmi2 => PLATFORM,
        FmiVersion::Fmi3 => PLATFORM3,
    }
}

pub(crate) struct FmuInner {
    pub(crate) description: ModelDescription,
    pub(crate) library: Library,
    pub(crate) path: PathBuf,
    pub(crate) resource_uri: String,
    /// What instantiation is given: the URI for FMI 2.0, the plain path for FMI 3.0.
    pub(crate) resource_location: String,
    // Dropped last: the library (above) is unloaded before its files are removed.
    _folder: Option<tempfile::TempDir>,
}

/// An FMI 2.0 or 3.0 co-simulation FMU, ready to be instantiated. Cheap to clone (shared); the extracted
/// files and the library stay alive as long as the FMU or any of its instances does.
#[derive(Clone)]
pub struct Fmu {
    pub(crate) inner: Arc<FmuInner>,
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.inner.path)
            .field("model", &self.inner.description.model_name)
            .finish()
    }
}

/// Percent-encodes a path as a `file://` URI (unreserved characters and `/` kept).
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for byte in path.to_string_lossy().bytes() {
        match byte {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'.' | b'_' | b'~' | b'/' => {
                uri.push(byte as char)
            }
            other => uri.push_str(&format!("%{other:02X}")),
        }
    }
    uri
}

const MODEL_DESCRIPTION: &str = "modelDescription.xml";

fn description_too_large(origin: &Path, size: u64) -> FmiError {
    FmiError::ArchiveLimit {
        archive: origin.to_path_buf(),
        entry: MODEL_DESCRIPTION.into(),
        message: format!(
            "decompresses to {size} bytes, more than the {MAX_MODEL_DESCRIPTION_BYTES} allowed for a model description (MAX_MODEL_DESCRIPTION_BYTES)"
        ),
    }
}

fn no_description(origin: &Path) -> FmiError {
    FmiError::MissingEntry {
        archive: origin.to_path_buf(),
        entry: MODEL_DESCRIPTION.into(),
    }
}

/// Reads, parses and checks `modelDescription.xml` of the checked `archive`, extracting nothing.
fn read_archived_description(archive: &mut Archive) -> Result<ModelDescription, FmiError> {
    let origin = archive.path().to_path_buf();
    let size = archive
        .size_of(MODEL_DESCRIPTION)
        .ok_or_else(|| no_description(&origin))?;
    if size > MAX_MODEL_DESCRIPTION_BYTES {
        return Err(description_too_large(&origin, size));
    }
    let reader = archive
        .entry(MODEL_DESCRIPTION)?
        .ok_or_else(|| no_description(&origin))?;
    ModelDescription::read(
        reader,
        &format!("{}: {MODEL_DESCRIPTION}", origin.display()),
    )
}

/// Reads, parses and checks `modelDescription.xml` in the unpacked FMU `root`.
fn read_unpacked_description(root: &Path) -> Result<ModelDescription, FmiError> {
    let file = root.join(MODEL_DESCRIPTION);
    let io_error = |source: std::io::Error| {
        if source.kind() == std::io::ErrorKind::NotFound {
            no_description(root)
        } else {
            FmiError::Io {
                path: file.clone(),
                error: source,
            }
        }
    };
    let size = std::fs::metadata(&file).map_err(io_error)?.len();
    if size > MAX_MODEL_DESCRIPTION_BYTES {
        return Err(description_too_large(root, size));
    }
    let reader = std::fs::File::open(&file).map_err(io_error)?;
    ModelDescription::read(reader, &format!("{}: {MODEL_DESCRIPTION}", root.display()))
}

impl Fmu {
    /// Loads an FMU from a `.fmu` archive, or from a folder with the FMU layout (an unpacked
    /// FMU). An archive is checked entry by entry, its modelDescription.xml read and checked, and
    /// only then extracted into a private temporary folder. The description must be FMI 2.0 or
    /// 3.0 co-simulation; the binary `binaries/linux64/<modelIdentifier>.so` (FMI 3.0:
    /// `binaries/x86_64-linux/`) must lie inside the FMU (symbolic links resolved) and is opened
    /// with the standard's functions resolved ([`binary::Functions`](super::binary::Functions),
    /// [`binary::Functions3`](super::binary::Functions3)).
    pub fn load(path: &Path) -> Result<Fmu, FmiError> {
        let metadata = std::fs::metadata(path).map_err(|source| FmiError::Io {
            path: path.to_path_buf(),
            error: source,
        })?;
        let (description, folder, root) = if metadata.is_dir() {
            (read_unpacked_description(path)?, None, path.to_path_buf())
        } else {
            let mut archive = Archive::open(path)?;
            let description = read_archived_description(&mut archive)?;
            Self::check_supported(&description, path)?;
            let folder = archive.extract()?;
            let root = folder.path().to_path_buf();
            (description, Some(folder), root)
        };
        let (version, co_simulation) = Self::check_supported(&description, path)?;
        let binary = loading::binary_path(&root, &co_simulation.model_identifier, version, path)?;
        let library = Library::load(&binary, version)?;
        // Absolute and without `..`, as FMI 3.0's resourcePath must be (an unpacked FMU may be
        // named by a relative path).
        let resources = root
            .canonicalize()
            .map_err(|error| FmiError::Io {
                path: root.clone(),
                error,
            })?
            .join("resources");
        let resource_uri = format!("{}/", file_uri(&resources));
        let resource_location = match version {
            FmiVersion::Fmi2 => resource_uri.clone(),
            FmiVersion::Fmi3 => format!("{}/", resources.display()),
        };
        Ok(Fmu {
            inner: Arc::new(FmuInner {
                description,
                library,
                path: path.to_path_buf(),
                resource_uri,
                resource_location,
                _folder: folder,
            }),
        })
    }

    fn check_supported<'a>(
        description: &'a ModelDescription,
        path: &Path,
    ) -> Result<(FmiVersion, &'a CoSimulation), FmiError> {
        let version = description.version;
        let co_simulation =
            description
                .co_simulation
                .as_ref()
                .ok_or_else(|| FmiError::Unsupported {
                    path: path.to_path_buf(),
                    message:
                        "the FMU has no <CoSimulation> interface (model exchange is not supported)"
                            .into(),
                })?;
        Ok((version, co_simulation))
    }

    /// The standard the FMU follows (FMI 2.0 or 3.0).
    pub fn fmi_version(&self) -> FmiVersion {
        self.inner.library.api.version()
    }

    /// Reads, parses and checks the model description of an archive or unpacked FMU, without
    /// extracting anything or loading the binary.
    pub fn read_model_description(path: &Path) -> Result<ModelDescription, FmiError> {
        if path.is_dir() {
            return read_unpacked_description(path);
        }
        read_archived_description(&mut Archive::open(path)?)
    }

    /// The parsed modelDescription.xml.
    pub fn description(&self) -> &ModelDescription {
        &self.inner.description
    }

    /// The co-simulation interface (always present in a loaded FMU).
    pub fn co_simulation(&self) -> &CoSimulation {
        self.inner
            .description
            .co_simulation
            .as_ref()
            .expect("Fmu::load checks the CoSimulation element")
    }

    /// The file or folder this FMU was loaded from.
    pub fn path(&self) -> &Path {
        &self.inner.path
    }

    /// The `file:` URI of the FMU's resources folder (ends in `/`): FMI 2.0's
    /// `fmuResourceLocation`.
    pub fn resource_uri(&self) -> &str {
        &self.inner.resource_uri
    }

    /// What instantiation is given as the resources folder: the URI for FMI 2.0, the plain path
    /// ending in `/` (FMI 3.0's `resourcePath`) for FMI 3.0.
    pub fn resource_location(&self) -> &str {
        &self.inner.resource_location
    }

    /// What `fmi2GetVersion` / `fmi3GetVersion` reports (should be "2.0" / "3.0").
    pub fn version(&self) -> String {
        let get_version = match &self.inner.library.api {
            Api::Fmi2(f) => f.get_version,
            Api::Fmi3(f) => f.get_version,
        };
        // SAFETY: a resolved FMI function without arguments returning a static string.
        let pointer = unsafe { get_version() };
        if pointer.is_null() {
            return String::new();
        }
        // SAFETY: the FMU returns a NUL-terminated static string.
        unsafe { std::ffi::CStr::from_ptr(pointer) }
            .to_string_lossy()
            .into_owned()
    }

    /// What `fmi2GetTypesPlatform` reports (should be "default"); empty for FMI 3.0, which has
    /// no such function.
    pub fn types_platform(&self) -> String {
        let Api::Fmi2(functions) = &self.inner.library.api else {
            return String::new();
        };
        // SAFETY: as for `version`.
        let pointer = unsafe { (functions.get_types_platform)() };
        if pointer.is_null() {
            return String::new();
        }
        // SAFETY: as for `version`.
        unsafe { std::ffi::CStr::from_ptr(pointer) }
            .to_string_lossy()
            .into_owned()
    }
}
