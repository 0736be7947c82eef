//! The Python virtual environment of the test suite, `<repo>/.venv`, made from the pinned
//! `tests/fmpy/requirements.txt` and rebuilt only when that file (or the base Python) changes.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, Result, bail};

use crate::{process, workspace};

/// The modules every test, the reproduction script and the parameter studies import (Dask
/// distributed with its LocalCluster, SALib's Sobol' sampler and analyser, scipy for the band's
/// fit); checked after installing and before reusing a venv.
const IMPORT_CHECK: &str = "import fmpy, libcosimpy, pythonfmu, pythonfmu3, numpy, pytest, matplotlib; \
    from libcosimpy.CosimExecution import CosimExecution; \
    from fmpy.validation import validate_fmu; \
    import dask, distributed; from distributed import Client, LocalCluster; \
    from SALib.sample import sobol as _s; from SALib.analyze import sobol as _a; \
    from scipy.optimize import least_squares";

/// File inside the venv holding the fingerprint of what it was built from.
const STAMP: &str = "spine-requirements.stamp";

/// A ready virtual environment.
#[derive(Debug, Clone)]
pub struct Venv {
    /// `<repo>/.venv`.
    pub dir: PathBuf,
    /// Its interpreter, `<dir>/bin/python`.
    pub python: PathBuf,
    /// fmpy's copy of the official FMI headers (`<site-packages>/fmpy/c-code`).
    pub fmi2_headers: PathBuf,
    /// Whether an existing venv was reused (requirements unchanged).
    pub reused: bool,
}

/// The pinned requirements file.
pub fn requirements() -> PathBuf {
    workspace::root().join("tests/fmpy/requirements.txt")
}

/// The venv directory, `<repo>/.venv`.
pub fn venv_dir() -> PathBuf {
    workspace::root().join(".venv")
}

/// The base interpreter used to create the venv: `$SPINE_PYTHON`, else `python3`.
fn base_python() -> String {
    std::env::var("SPINE_PYTHON").unwrap_or_else(|_| "python3".into())
}

/// Creates or refreshes the venv and returns it.
pub fn ensure() -> Result<Venv> {
    let requirements = requirements();
    let text = std::fs::read_to_string(&requirements)
        .with_context(|| format!("reading {}", requirements.display()))?;
    let base = base_python();
    let base_version = python_version(Command::new(&base)).with_context(|| {
        format!("`{base} --version` failed: the tests need CPython 3.11 with the venv module")
    })?;
    let stamp = fingerprint(&text, &base_version);
    let dir = venv_dir();
    let python = dir.join("bin/python");
    let stamp_path = dir.join(STAMP);

    let current = std::fs::read_to_string(&stamp_path).ok();
    let reused = current.as_deref() == Some(stamp.as_str()) && imports_work(&python);
    if reused {
        println!(
            "xtask: venv {} is up to date with {}",
            workspace::display(&dir),
            workspace::display(&requirements)
        );
    } else {
        println!(
            "xtask: (re)creating {} from {} with {base} ({base_version})",
            workspace::display(&dir),
            workspace::display(&requirements)
        );
        std::fs::remove_file(&stamp_path).ok();
        let mut create = Command::new(&base);
        create.args(["-m", "venv", "--clear"]).arg(&dir);
        process::run(&mut create).context(
            "creating the venv failed: on Debian's python3 install the python3-venv package",
        )?;
        let mut install = Command::new(&python);
        install
            .args([
                "-m",
                "pip",
                "install",
                "--no-input",
                "--disable-pip-version-check",
            ])
            .args([
                "--require-virtualenv",
                "--only-binary=:all:",
                "--requirement",
            ])
            .arg(&requirements)
            .env("PIP_NO_INPUT", "1");
        process::run(&mut install)?;
        if !imports_work(&python) {
            bail!(
                "the venv's packages do not import: `{} -c \"{IMPORT_CHECK}\"` failed",
                python.display()
            );
        }
        std::fs::write(&stamp_path, &stamp)
            .with_context(|| format!("writing {}", stamp_path.display()))?;
    }
    let fmi2_headers = fmi2_headers(&python)?;
    Ok(Venv {
        dir,
        python,
        fmi2_headers,
        reused,
    })
}

/// `python --version` of an interpreter.
fn python_version(mut command: Command) -> Result<String> {
    let output = command.arg("--version").output()?;
    if !output.status.success() {
        bail!("exit status {}", output.status);
    }
    let mut text = String::from_utf8_lossy(&output.stdout).trim().to_string();
    if text.is_empty() {
        text = String::from_utf8_lossy(&output.stderr).trim().to_string();
    }
    Ok(text)
}

fn imports_work(python: &Path) -> bool {
    python.is_file()
        && Command::new(python)
            .args(["-c", IMPORT_CHECK])
            .output()
            .is_ok_and(|o| o.status.success())
}

/// fmpy ships the official FMI 2.0 headers in `fmpy/c-code`.
fn fmi2_headers(python: &Path) -> Result<PathBuf> {
    let output = Command::new(python)
        .args([
            "-c",
            "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))",
        ])
        .output()
        .context("asking the venv where fmpy lives")?;
    if !output.status.success() {
        bail!("could not locate fmpy in the venv");
    }
    let dir = PathBuf::from(String::from_utf8_lossy(&output.stdout).trim());
    if !dir.join("fmi2Functions.h").is_file() {
        bail!("{} has no fmi2Functions.h", dir.display());
    }
    Ok(dir)
}

/// What the venv was built from: the requirements' FNV-1a 64 hash and the base Python's version.
fn fingerprint(requirements: &str, python_version: &str) -> String {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in requirements.bytes() {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("requirements-fnv1a64={hash:016x}\npython={python_version}\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fingerprint_changes_with_the_requirements_and_the_python() {
        let a = fingerprint("fmpy==0.3.32\n", "Python 3.11.7");
        assert_eq!(a, fingerprint("fmpy==0.3.32\n", "Python 3.11.7"));
        assert_ne!(a, fingerprint("fmpy==0.3.31\n", "Python 3.11.7"));
        assert_ne!(a, fingerprint("fmpy==0.3.32\n", "Python 3.12.1"));
    }

    /// Every requirement is pinned exactly, so a fresh machine installs what we tested.
    #[test]
    fn requirements_are_pinned() {
        let text = std::fs::read_to_string(requirements()).unwrap();
        let mut names = Vec::new();
        for line in text.lines().map(str::trim) {
            if line.is_empty() || line.starts_with('#') {
                continue;
            }
            let (name, version) = line
                .split_once("==")
                .unwrap_or_else(|| panic!("requirement {line:?} is not pinned with =="));
            assert!(!version.is_empty() && !version.contains(['<', '>', '*', ',']));
            names.push(name.to_ascii_lowercase());
        }
        for needed in [
            "fmpy",
            "libcosimpy",
            "pythonfmu",
            "pythonfmu3",
            "numpy",
            "pytest",
            "matplotlib",
        ] {
            assert!(names.iter().any(|n| n == needed), "{needed} is not pinned");
        }
    }
}
