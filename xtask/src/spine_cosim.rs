//! The `spine-cosim` command line of the harness, built in release.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Result, ensure};

use crate::{process, workspace};

/// Builds `spine-cosim` with the release profile and returns its path.
pub fn build() -> Result<PathBuf> {
    let mut build = workspace::cargo();
    build.args([
        "build",
        "--release",
        "--package",
        "harness",
        "--bin",
        "spine-cosim",
    ]);
    process::run(&mut build)?;
    let binary = workspace::target_dir()?.join("release/spine-cosim");
    ensure!(
        binary.is_file(),
        "`cargo build --release --package harness --bin spine-cosim` left no {}",
        binary.display()
    );
    Ok(binary)
}

/// Whether `binary <name> --help` succeeds (clap answers 0 for a subcommand it knows).
pub fn has_subcommand(binary: &Path, name: &str) -> bool {
    Command::new(binary)
        .args([name, "--help"])
        .output()
        .is_ok_and(|o| o.status.success())
}
