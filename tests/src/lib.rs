//! Cross-crate integration tests (see tests/ of this package) and the fmpy harness (tests/fmpy).
//!
//! This library holds what those tests share: where the packaged FMUs and the Python venv are,
//! and how a test reacts when they are missing. `cargo xtask test` sets
//! `SPINE_REQUIRE_PYTHON=1`, `SPINE_VENV`, `SPINE_DIST` and `FMI2_HEADERS_DIR`; with
//! `SPINE_REQUIRE_PYTHON=1` a missing piece fails the test, otherwise the test says what it
//! skipped and returns.

use std::path::PathBuf;

/// The repository root. Read at run time from `CARGO_MANIFEST_DIR` (set by `cargo test`), so a
/// test binary reused from a shared target directory looks at the checkout it runs in.
pub fn repo_root() -> PathBuf {
    let manifest_dir = std::env::var_os("CARGO_MANIFEST_DIR")
        .map_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")), PathBuf::from);
    manifest_dir
        .parent()
        .expect("the tests crate lives one level below the root")
        .to_path_buf()
}

/// Whether missing Python tooling or FMUs are failures (`SPINE_REQUIRE_PYTHON=1`).
pub fn python_required() -> bool {
    std::env::var("SPINE_REQUIRE_PYTHON").is_ok_and(|v| v == "1")
}

/// The directory of the packaged FMUs: `$SPINE_DIST`, else `<repo>/dist`.
pub fn dist_dir() -> PathBuf {
    std::env::var_os("SPINE_DIST").map_or_else(|| repo_root().join("dist"), PathBuf::from)
}

/// Reacts to a missing piece: panics (test fails) when required, else prints why it skips.
/// Returns `None` so callers can write `return missing(...)`-style early exits.
pub fn missing<T>(reason: &str) -> Option<T> {
    assert!(
        !python_required(),
        "{reason} (SPINE_REQUIRE_PYTHON=1: this is a failure, not a skip)"
    );
    eprintln!("SKIPPED: {reason}");
    None
}

/// One FMU as `cargo xtask dist` reported it in `dist/manifest.json`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DistEntry {
    /// Packaged at this path.
    Packaged(PathBuf),
    /// Not packaged because these inputs do not exist yet (transitional; printed loudly by dist).
    Skipped(Vec<String>),
}

/// Every FMU of `dist/manifest.json` as (model identifier, entry), in the table's order; `None`
/// (or a failure, when required) if dist has not run.
pub fn dist_manifest() -> Option<Vec<(String, DistEntry)>> {
    let path = dist_dir().join("manifest.json");
    let Ok(text) = std::fs::read_to_string(&path) else {
        return missing(&format!(
            "{} not found: run `cargo xtask dist`",
            path.display()
        ));
    };
    let json: serde_json::Value = serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("{} is not JSON: {e}", path.display()));
    let fmus = json["fmus"]
        .as_array()
        .unwrap_or_else(|| panic!("{} has no \"fmus\" list", path.display()));
    let entries = fmus
        .iter()
        .map(|fmu| {
            let id = fmu["id"].as_str().expect("manifest entry without id");
            let entry = match fmu["status"].as_str() {
                Some("packaged") => DistEntry::Packaged(
                    dist_dir().join(fmu["file"].as_str().expect("packaged entry without file")),
                ),
                Some("skipped") => DistEntry::Skipped(
                    fmu["missing"]
                        .as_array()
                        .into_iter()
                        .flatten()
                        .filter_map(|m| m.as_str().map(String::from))
                        .collect(),
                ),
                other => panic!("manifest entry {id} has status {other:?}"),
            };
            (id.to_string(), entry)
        })
        .collect();
    Some(entries)
}

/// The path of `dist/<model_id>.fmu`: `None` when dist skipped it (not ready, with a message),
/// and a failure when required but missing.
pub fn packaged_fmu(model_id: &str) -> Option<PathBuf> {
    let manifest = dist_manifest()?;
    let Some((_, entry)) = manifest.into_iter().find(|(id, _)| id == model_id) else {
        panic!("{model_id} is not in the FMU table of xtask/src/fmus.rs");
    };
    match entry {
        DistEntry::Skipped(lacks) => {
            eprintln!(
                "SKIPPED: cargo xtask dist did not package {model_id} (not ready): missing {}",
                lacks.join(" and ")
            );
            None
        }
        DistEntry::Packaged(path) if path.is_file() => Some(path),
        DistEntry::Packaged(path) => missing(&format!(
            "{} not found although dist/manifest.json lists it",
            path.display()
        )),
    }
}

/// The venv's interpreter (`$SPINE_VENV/bin/python`, else `<repo>/.venv/bin/python`), or `None`
/// (a failure when required) if it does not exist.
pub fn venv_python() -> Option<PathBuf> {
    let venv =
        std::env::var_os("SPINE_VENV").map_or_else(|| repo_root().join(".venv"), PathBuf::from);
    let python = venv.join("bin/python");
    if python.is_file() {
        Some(python)
    } else {
        missing(&format!(
            "{} not found: run `cargo xtask test` once to create the venv",
            python.display()
        ))
    }
}

/// The directory of the official FMI 2.0 headers (`$FMI2_HEADERS_DIR`, set by `cargo xtask
/// test` to fmpy's `c-code`), or `None` (a failure when required).
pub fn fmi2_headers_dir() -> Option<PathBuf> {
    match std::env::var_os("FMI2_HEADERS_DIR").map(PathBuf::from) {
        Some(dir) if dir.join("fmi2Functions.h").is_file() => Some(dir),
        Some(dir) => missing(&format!("{} has no fmi2Functions.h", dir.display())),
        None => missing("FMI2_HEADERS_DIR is not set"),
    }
}
