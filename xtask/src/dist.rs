//! `cargo xtask dist`: build the release cdylibs and package `dist/<Id>.fmu` (FMI 2.0) and
//! `dist/fmi3/<Id>.fmu` (FMI 3.0) for every FMU.

use std::fs::File;
use std::io::{BufWriter, Read, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail, ensure};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipArchive, ZipWriter};

use crate::fmus::{FMUS, FmuSpec};
use crate::{process, workspace};

/// The output directory, `<repo>/dist`.
pub fn dist_dir() -> PathBuf {
    workspace::root().join("dist")
}

/// The FMI version of an archive: where its description comes from and how its files are laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0: `binaries/linux64/`, `documentation/_main.html`.
    V2,
    /// FMI 3.0: `binaries/x86_64-linux/`, `documentation/index.html`.
    V3,
}

impl FmiVersion {
    /// The folder of the Linux x86-64 binary inside the archive.
    pub fn binary_dir(self) -> &'static str {
        match self {
            FmiVersion::V2 => "binaries/linux64",
            FmiVersion::V3 => "binaries/x86_64-linux",
        }
    }

    /// The `fmiVersion` attribute of the description.
    fn attribute(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }

    /// The documentation's entry page the standard names.
    fn documentation_entry(self) -> &'static str {
        match self {
            FmiVersion::V2 => "documentation/_main.html",
            FmiVersion::V3 => "documentation/index.html",
        }
    }
}

/// The FMI 3.0 archives' directory, `<repo>/dist/fmi3`.
pub fn dist3_dir() -> PathBuf {
    dist_dir().join("fmi3")
}

/// Builds and packages every FMU of the table, FMI 2.0 and 3.0, and writes `dist/manifest.json`;
/// returns the model identifiers packaged. An FMU whose model description or documentation is missing is an
/// error naming what is missing.
pub fn run() -> Result<Vec<&'static str>> {
    let dist = dist_dir();
    std::fs::create_dir_all(dist3_dir())
        .with_context(|| format!("creating {}", dist3_dir().display()))?;
    let lacking: Vec<String> = FMUS
        .iter()
        .filter_map(|fmu| {
            let missing = fmu.missing_inputs();
            (!missing.is_empty())
                .then(|| format!("{} is missing {}", fmu.id, missing.join(" and ")))
        })
        .collect();
    if !lacking.is_empty() {
        bail!("cannot package: {}", lacking.join("; "));
    }
    let mut build = workspace::cargo();
    build.args(["build", "--release"]);
    for fmu in FMUS {
        build.args(["--package", fmu.package]);
        if let Some(fmi3) = fmu.fmi3 {
            build.args(["--package", fmi3.package]);
        }
    }
    process::run(&mut build)?;
    let release = workspace::target_dir()?.join("release");
    for fmu in FMUS {
        let lib = release.join(fmu.lib_file);
        ensure!(
            lib.is_file(),
            "{} was not built: expected {} after `cargo build --release --package {}`",
            fmu.id,
            lib.display(),
            fmu.package
        );
        let archive = dist.join(format!("{}.fmu", fmu.id));
        package(fmu, &lib, &archive, FmiVersion::V2)?;
        println!("xtask: wrote {}", workspace::display(&archive));
        let Some(fmi3) = fmu.fmi3 else {
            continue;
        };
        let lib3 = release.join(fmi3.lib_file);
        ensure!(
            lib3.is_file(),
            "{} (FMI 3.0) was not built: expected {} after `cargo build --release --package {}`",
            fmu.id,
            lib3.display(),
            fmi3.package
        );
        let archive3 = dist3_dir().join(format!("{}.fmu", fmu.id));
        package(fmu, &lib3, &archive3, FmiVersion::V3)?;
        println!("xtask: wrote {}", workspace::display(&archive3));
    }
    write_manifest(&dist)?;
    Ok(FMUS.iter().map(|fmu| fmu.id).collect())
}

/// One file of an archive: its name inside the archive and where its bytes come from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    /// Name inside the archive, forward slashes only.
    pub name: String,
    /// The file on disk.
    pub source: PathBuf,
    /// Whether to mark the file executable (the shared library).
    pub executable: bool,
}

/// The entries of `<id>.fmu`: modelDescription.xml, the binary, and the documentation tree (for
/// FMI 3.0 with `_main.html` also as the entry page `index.html`).
pub fn entries(fmu: &FmuSpec, lib: &Path, version: FmiVersion) -> Result<Vec<Entry>> {
    let description = match version {
        FmiVersion::V2 => fmu.model_description(),
        FmiVersion::V3 => fmu.model_description3(),
    };
    check_model_description(fmu.id, &description, version)?;
    let mut entries = vec![
        Entry {
            name: "modelDescription.xml".into(),
            source: description,
            executable: false,
        },
        Entry {
            name: format!("{}/{}.so", version.binary_dir(), fmu.id),
            source: lib.to_path_buf(),
            executable: true,
        },
    ];
    let docs = fmu.documentation_dir();
    let mut files = Vec::new();
    collect_files(&docs, &docs, &mut files)?;
    files.sort();
    ensure!(
        files.iter().any(|(name, _)| name == "_main.html"),
        "{} has no _main.html",
        docs.display()
    );
    if version == FmiVersion::V3 && !files.iter().any(|(name, _)| name == "index.html") {
        entries.push(Entry {
            name: version.documentation_entry().into(),
            source: docs.join("_main.html"),
            executable: false,
        });
    }
    for (name, source) in files {
        entries.push(Entry {
            name: format!("documentation/{name}"),
            source,
            executable: false,
        });
    }
    Ok(entries)
}

/// The model description must be of `version` and name `id` as its co-simulation model identifier.
fn check_model_description(id: &str, path: &Path, version: FmiVersion) -> Result<()> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    ensure!(
        text.contains(&format!("fmiVersion=\"{}\"", version.attribute())),
        "{} does not declare fmiVersion=\"{}\"",
        path.display(),
        version.attribute()
    );
    ensure!(
        text.contains(&format!("modelIdentifier=\"{id}\"")),
        "{} does not declare modelIdentifier=\"{id}\" (the table of xtask/src/fmus.rs says {id})",
        path.display()
    );
    Ok(())
}

/// Every file below `dir`, as (path relative to `base` with forward slashes, absolute path).
fn collect_files(base: &Path, dir: &Path, out: &mut Vec<(String, PathBuf)>) -> Result<()> {
    let listing = std::fs::read_dir(dir).with_context(|| format!("listing {}", dir.display()))?;
    for item in listing {
        let path = item
            .with_context(|| format!("listing {}", dir.display()))?
            .path();
        if path.is_dir() {
            collect_files(base, &path, out)?;
            continue;
        }
        let relative = path.strip_prefix(base).expect("walked below base");
        let mut parts = Vec::new();
        for part in relative.components() {
            let part = part
                .as_os_str()
                .to_str()
                .with_context(|| format!("{} has a name that is not UTF-8", path.display()))?;
            ensure!(
                !part.contains('\\'),
                "{} has a backslash in its name; archive names use forward slashes only",
                path.display()
            );
            parts.push(part);
        }
        out.push((parts.join("/"), path));
    }
    Ok(())
}

/// Writes the archive of `fmu` to a temporary name beside `archive`, verifies it, and renames it
/// into place.
pub fn package(fmu: &FmuSpec, lib: &Path, archive: &Path, version: FmiVersion) -> Result<()> {
    let entries = entries(fmu, lib, version)?;
    let temporary = archive.with_extension("fmu.tmp");
    write_archive(&temporary, &entries)
        .and_then(|()| verify_archive(&temporary, fmu.id, &entries, version))
        .inspect_err(|_| {
            std::fs::remove_file(&temporary).ok();
        })
        .with_context(|| format!("packaging {}", archive.display()))?;
    std::fs::rename(&temporary, archive)
        .with_context(|| format!("renaming {} to {}", temporary.display(), archive.display()))
}

/// Writes `entries` as a zip archive with fixed timestamps (reproducible bytes): the shared
/// library stored as it is, everything else deflated. An importer then copies the library out
/// instead of inflating it (the larger part of loading an FMU: 1 MB of code against 50 kB of
/// XML), at about 0.6 MB more archive per FMU.
pub fn write_archive(path: &Path, entries: &[Entry]) -> Result<()> {
    let file = File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut zip = ZipWriter::new(BufWriter::new(file));
    for entry in entries {
        ensure!(
            !entry.name.contains('\\') && !entry.name.starts_with('/'),
            "archive name {:?} must be relative with forward slashes",
            entry.name
        );
        let options = SimpleFileOptions::default()
            .compression_method(if entry.executable {
                CompressionMethod::Stored
            } else {
                CompressionMethod::Deflated
            })
            .last_modified_time(DateTime::default())
            .unix_permissions(if entry.executable { 0o755 } else { 0o644 });
        zip.start_file(entry.name.as_str(), options)?;
        let bytes = std::fs::read(&entry.source)
            .with_context(|| format!("reading {}", entry.source.display()))?;
        zip.write_all(&bytes)?;
    }
    let mut writer = zip.finish()?;
    writer.flush()?;
    Ok(())
}

/// Reads the archive back: the same names in the same order, each byte-identical to its source,
/// and the FMI layout of `version` (modelDescription.xml at the root, the binary in
/// [`FmiVersion::binary_dir`], the documentation's entry page).
pub fn verify_archive(path: &Path, id: &str, entries: &[Entry], version: FmiVersion) -> Result<()> {
    let mut archive = ZipArchive::new(File::open(path)?)?;
    ensure!(
        archive.len() == entries.len(),
        "{} holds {} files, expected {}",
        path.display(),
        archive.len(),
        entries.len()
    );
    for (index, entry) in entries.iter().enumerate() {
        let mut file = archive.by_index(index)?;
        let name = file.name()?.into_owned();
        ensure!(
            name == entry.name,
            "entry {index} is {name:?}, expected {:?}",
            entry.name
        );
        let mut bytes = Vec::new();
        file.read_to_end(&mut bytes)?;
        ensure!(
            bytes == std::fs::read(&entry.source)?,
            "{} in the archive differs from {}",
            entry.name,
            entry.source.display()
        );
    }
    for required in [
        "modelDescription.xml".to_string(),
        format!("{}/{id}.so", version.binary_dir()),
        version.documentation_entry().to_string(),
    ] {
        ensure!(
            archive.index_for_name(&required).is_some(),
            "{} lacks {required}",
            path.display()
        );
    }
    Ok(())
}

/// Writes `dist/manifest.json`: every FMU of the table with its archive, package and crate
/// directory, under `fmus` (FMI 2.0) and `fmi3` (the Rust and Python tests read it).
fn write_manifest(dist: &Path) -> Result<()> {
    let fmus: Vec<serde_json::Value> = FMUS
        .iter()
        .map(|fmu| {
            serde_json::json!({
                "id": fmu.id,
                "file": format!("{}.fmu", fmu.id),
                "package": fmu.package,
                "crate_dir": fmu.crate_dir,
            })
        })
        .collect();
    let fmus3: Vec<serde_json::Value> = FMUS
        .iter()
        .filter_map(|fmu| {
            fmu.fmi3.map(|fmi3| {
                serde_json::json!({
                    "id": fmu.id,
                    "file": format!("fmi3/{}.fmu", fmu.id),
                    "package": fmi3.package,
                    "crate_dir": fmi3.crate_dir,
                })
            })
        })
        .collect();
    let text = serde_json::to_string_pretty(&serde_json::json!({ "fmus": fmus, "fmi3": fmus3 }))?;
    let path = dist.join("manifest.json");
    let temporary = dist.join("manifest.json.tmp");
    std::fs::write(&temporary, text + "\n")
        .with_context(|| format!("writing {}", temporary.display()))?;
    std::fs::rename(&temporary, &path).with_context(|| format!("writing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
        let path = dir.join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, bytes).unwrap();
        path
    }

    #[test]
    fn archive_round_trips_and_has_the_fmi_layout() {
        let dir = tempfile::tempdir().unwrap();
        let entries = vec![
            Entry {
                name: "modelDescription.xml".into(),
                source: file(dir.path(), "md.xml", b"<fmiModelDescription/>"),
                executable: false,
            },
            Entry {
                name: "binaries/linux64/M.so".into(),
                source: file(dir.path(), "libm.so", &[0x7f, b'E', b'L', b'F', 0, 1, 2]),
                executable: true,
            },
            Entry {
                name: "documentation/_main.html".into(),
                source: file(dir.path(), "docs/_main.html", b"<html></html>"),
                executable: false,
            },
        ];
        let archive = dir.path().join("M.fmu");
        write_archive(&archive, &entries).unwrap();
        verify_archive(&archive, "M", &entries, FmiVersion::V2).unwrap();
        // A different identifier's binary is not there: verification must say so.
        let error = verify_archive(&archive, "Other", &entries, FmiVersion::V2).unwrap_err();
        assert!(
            error.to_string().contains("binaries/linux64/Other.so"),
            "{error}"
        );
        // Same inputs, same bytes (fixed timestamps).
        let again = dir.path().join("M2.fmu");
        write_archive(&again, &entries).unwrap();
        assert_eq!(
            std::fs::read(&archive).unwrap(),
            std::fs::read(&again).unwrap()
        );
    }

    #[test]
    fn an_fmi3_archive_has_the_fmi3_layout() {
        let dir = tempfile::tempdir().unwrap();
        let entries = vec![
            Entry {
                name: "modelDescription.xml".into(),
                source: file(dir.path(), "md.xml", b"<fmiModelDescription/>"),
                executable: false,
            },
            Entry {
                name: "binaries/x86_64-linux/M.so".into(),
                source: file(dir.path(), "libm.so", &[0x7f, b'E', b'L', b'F']),
                executable: true,
            },
            Entry {
                name: "documentation/index.html".into(),
                source: file(dir.path(), "docs/_main.html", b"<html></html>"),
                executable: false,
            },
        ];
        let archive = dir.path().join("M.fmu");
        write_archive(&archive, &entries).unwrap();
        verify_archive(&archive, "M", &entries, FmiVersion::V3).unwrap();
        let error = verify_archive(&archive, "M", &entries, FmiVersion::V2).unwrap_err();
        assert!(
            error.to_string().contains("binaries/linux64/M.so"),
            "{error}"
        );
    }

    #[test]
    fn verification_catches_a_changed_source() {
        let dir = tempfile::tempdir().unwrap();
        let source = file(dir.path(), "a.txt", b"one");
        let entries = vec![Entry {
            name: "a.txt".into(),
            source: source.clone(),
            executable: false,
        }];
        let archive = dir.path().join("A.fmu");
        write_archive(&archive, &entries).unwrap();
        std::fs::write(&source, b"two").unwrap();
        let error = verify_archive(&archive, "A", &entries, FmiVersion::V2).unwrap_err();
        assert!(error.to_string().contains("differs"), "{error}");
    }

    #[test]
    fn backslash_names_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let entries = vec![Entry {
            name: "documentation\\_main.html".into(),
            source: file(dir.path(), "x.html", b"x"),
            executable: false,
        }];
        assert!(write_archive(&dir.path().join("B.fmu"), &entries).is_err());
    }

    #[test]
    fn documentation_tree_is_collected_with_forward_slashes() {
        let dir = tempfile::tempdir().unwrap();
        file(dir.path(), "_main.html", b"x");
        file(dir.path(), "figures/a/plot.png", b"y");
        let mut files = Vec::new();
        collect_files(dir.path(), dir.path(), &mut files).unwrap();
        files.sort();
        let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["_main.html", "figures/a/plot.png"]);
    }

    #[test]
    fn model_description_must_name_the_identifier() {
        let dir = tempfile::tempdir().unwrap();
        let path = file(
            dir.path(),
            "modelDescription.xml",
            br#"<fmiModelDescription fmiVersion="2.0"><CoSimulation modelIdentifier="A"/></fmiModelDescription>"#,
        );
        check_model_description("A", &path, FmiVersion::V2).unwrap();
        assert!(check_model_description("A", &path, FmiVersion::V3).is_err());
        let error = check_model_description("B", &path, FmiVersion::V2).unwrap_err();
        assert!(
            error.to_string().contains("modelIdentifier=\"B\""),
            "{error}"
        );
    }
}
