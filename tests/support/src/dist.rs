//! The packaged FMUs of `cargo xtask dist`: the folder (`$SPINE_DIST`, else `<repo>/dist`), one
//! archive by model identifier (FMI 2.0 in the folder, FMI 3.0 in its `fmi3/`), and `dist/manifest.json`, the list dist wrote. A missing one is a
//! skip or a failure as [`crate::require`] says.

use std::path::PathBuf;

use crate::require::{missing, repo_root};

/// The model identifiers of the FMUs this repository ships (the architecture page's
/// `dist/<Id>.fmu`); `cargo xtask dist` must package every one.
pub const SHIPPED_FMUS: [&str; 4] = [
    "SpinePlant",
    "NeuroFuzzyController",
    "PidController",
    "TransportDelay",
];

/// The folder of the packaged FMUs: `$SPINE_DIST`, else `<repo>/dist`.
pub fn dist_dir() -> PathBuf {
    std::env::var_os("SPINE_DIST").map_or_else(|| repo_root().join("dist"), PathBuf::from)
}

/// `<dist>/<model_id>.fmu`, or `None` (a failure when required) if it is not there.
pub fn fmu(model_id: &str) -> Option<PathBuf> {
    let path = dist_dir().join(format!("{model_id}.fmu"));
    if path.is_file() {
        Some(path)
    } else {
        missing(&format!(
            "{} not found (run `cargo xtask dist` or set SPINE_DIST)",
            path.display()
        ))
    }
}

/// `<dist>/fmi3/<model_id>.fmu`, the FMI 3.0 archive `cargo xtask dist` writes beside the FMI
/// 2.0 one, or `None` (a failure when required) if it is not there.
pub fn fmu3(model_id: &str) -> Option<PathBuf> {
    let path = dist_dir().join("fmi3").join(format!("{model_id}.fmu"));
    if path.is_file() {
        Some(path)
    } else {
        missing(&format!(
            "{} not found (run `cargo xtask dist` or set SPINE_DIST)",
            path.display()
        ))
    }
}

/// One FMU as `dist/manifest.json` lists it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Packaged {
    /// The FMI model identifier.
    pub id: String,
    /// The archive.
    pub path: PathBuf,
    /// The crate that builds it, relative to the repository root.
    pub crate_dir: String,
}

/// Every FMU of `dist/manifest.json`, in dist's order; `None` (a failure when required) if dist
/// has not run.
pub fn manifest() -> Option<Vec<Packaged>> {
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
    let field = |fmu: &serde_json::Value, name: &str| {
        fmu[name]
            .as_str()
            .unwrap_or_else(|| panic!("{}: an entry without \"{name}\": {fmu}", path.display()))
            .to_string()
    };
    Some(
        fmus.iter()
            .map(|fmu| Packaged {
                id: field(fmu, "id"),
                path: dist_dir().join(field(fmu, "file")),
                crate_dir: field(fmu, "crate_dir"),
            })
            .collect(),
    )
}
