//! The reproduction report: data types for every experiment's results, the paper's claims checked
//! against them, `report.md` with its PNG figures, and `summary.json`.
//!
//! The `spine-cosim reproduce` subcommand fills a [`Reproduction`] from the co-simulation runs and
//! the static analyses, then calls [`write_report`]. Every output file is written under a
//! temporary name and renamed when complete.

pub mod campaign;
pub mod campaign_markdown;
pub mod cosim;
pub mod data;
pub mod decisions;
pub mod dynamics;
pub mod figures;
pub mod from_table;
pub mod io;
pub mod json;
pub mod markdown;
pub mod reference;
pub mod run;
pub mod schedule;
pub mod stats;
pub mod verdict;

use std::path::{Path, PathBuf};

pub use data::Reproduction;
pub use figures::FigureOutcome;
pub use verdict::{Status, Verdict};

/// What can go wrong while writing the report.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// A file or directory could not be written.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The path that failed.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The summary could not be serialised.
    #[error("cannot serialise summary.json: {0}")]
    Json(#[from] serde_json::Error),
}

/// File name of the Markdown report inside the output directory.
pub const REPORT_FILE: &str = "report.md";
/// File name of the JSON summary inside the output directory.
pub const SUMMARY_FILE: &str = "summary.json";

/// What [`write_report`] produced.
#[derive(Debug)]
pub struct WrittenReport {
    /// Path of `report.md`.
    pub report: PathBuf,
    /// Path of `summary.json`.
    pub summary: PathBuf,
    /// Each figure and whether it was drawn (a figure with no data is reported as such in the
    /// Markdown, not an error).
    pub figures: Vec<FigureOutcome>,
    /// The verdicts, in the order of `reference::CLAIMS`.
    pub verdicts: Vec<Verdict>,
}

/// Checks the claims, renders the figures, and writes `report.md`, `summary.json` and the PNGs
/// into `out_dir` (created if missing).
pub fn write_report(rep: &Reproduction, out_dir: &Path) -> Result<WrittenReport, ReportError> {
    std::fs::create_dir_all(out_dir).map_err(|source| ReportError::Io {
        path: out_dir.to_path_buf(),
        source,
    })?;
    let verdicts = verdict::all(rep);
    let figures = figures::render_all(rep, out_dir);
    let md = markdown::render(rep, &verdicts, &figures);
    let json = json::render(rep, &verdicts)?;
    let report = out_dir.join(REPORT_FILE);
    let summary = out_dir.join(SUMMARY_FILE);
    io::write_atomic(&summary, json.as_bytes())?;
    io::write_atomic(&report, md.as_bytes())?;
    Ok(WrittenReport {
        report,
        summary,
        figures,
        verdicts,
    })
}
