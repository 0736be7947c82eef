//! The long campaigns that `reproduce` does not run but reports: the robustness envelope
//! (`cargo xtask envelope`, JSON files in `results/envelope/`) and the parameter studies
//! (`cargo xtask study`, `results/studies/report.md`), read back from their directories.
//!
//! Reading never fails the report: a file that is missing or not what the campaign writes
//! becomes one line naming the file and what is wrong, and the rest of the section is written.

use std::collections::BTreeMap;
use std::path::{Component, Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::envelope::Envelope;

/// One bound of the envelope: what is searched and how it is labelled in the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Bound {
    /// The key in the campaign's file names (`load`, `moment`, `stiffness`, `delay`).
    pub key: &'static str,
    /// What the bound is, as a heading.
    pub title: &'static str,
    /// Unit of the varied quantity.
    pub unit: &'static str,
}

/// The bounds of the campaign, in the report's order.
pub const BOUNDS: [Bound; 4] = [
    Bound {
        key: "load",
        title: "Largest extra L1 load held 0.5 s from 20 s with |e| < 2 mm",
        unit: "N",
    },
    Bound {
        key: "moment",
        title: "Largest L1 moment held 0.5 s from 20 s with |e| < 2 mm",
        unit: "N·mm",
    },
    Bound {
        key: "stiffness",
        title: "Lowest stiffness factor (EI, EA) with |e| < 0.01 mm at 20 s, no co-activation",
        unit: "1",
    },
    Bound {
        key: "delay",
        title: "Longest plant → controller delay with |e| < 0.01 mm at 20 s, no co-activation",
        unit: "s",
    },
];

/// The controllers of the campaign (FMU model identifiers), in the report's order.
pub const CONTROLLERS: [&str; 2] = ["NeuroFuzzyController", "PidController"];

/// The exchange orders of the campaign (`spine-cosim envelope --algorithm`), in the report's
/// order; Gauss-Seidel steps the plant first.
pub const ORDERS: [&str; 2] = ["jacobi", "gauss-seidel"];

/// The file of one bound, controller and order inside the campaign directory:
/// `<bound>-<controller>.json` for Jacobi, `<bound>-<controller>.<order>.json` otherwise.
pub fn bound_file(bound: &str, controller: &str, order: &str) -> String {
    if order == "jacobi" {
        format!("{bound}-{controller}.json")
    } else {
        format!("{bound}-{controller}.{order}.json")
    }
}

/// The file of a controller's pre-activation sweep inside the campaign directory.
pub fn preactivation_file(controller: &str) -> String {
    format!("preactivation-{controller}.json")
}

/// Where, on what and how long a campaign file was computed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// The commit of the tree the binary and the FMUs were built from (`git rev-parse HEAD`).
    pub commit: String,
    /// Whether the tree had no uncommitted changes when the file was computed (`None`: not
    /// recorded).
    pub tree_clean: Option<bool>,
    /// SHA-256 of each FMU file the runs loaded, by file name.
    pub fmus: BTreeMap<String, String>,
    /// Wall time of the whole file's runs, s.
    pub wall_s: f64,
    /// When the file's runs finished (UTC, RFC 3339).
    pub finished: String,
    /// Anything else about how the file was made (e.g. how a wall time was measured).
    #[serde(default)]
    pub note: Option<String>,
}

/// One (case, order) search as `spine-cosim envelope --json` prints it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaseSearch {
    /// Load case (1..=5).
    pub case: u8,
    /// `jacobi` or `gauss-seidel`.
    pub algorithm: String,
    /// True when the passing end of the range was its upper end (the bracket's values are the
    /// ones nearest the boundary either way).
    pub descending: bool,
    /// The bracket and every run.
    pub envelope: Envelope,
}

/// One campaign file: the searches of one bound with one controller and one order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoundRun {
    /// The bound's key (see [`BOUNDS`]).
    pub bound: String,
    /// The controller's model identifier.
    pub controller: String,
    /// The exchange order.
    pub order: String,
    /// The one command that repeats the searches of the five cases.
    pub command: String,
    /// Where and how it ran.
    pub provenance: Provenance,
    /// The searches, one per case.
    pub cases: Vec<CaseSearch>,
}

/// One run of the pre-activation sweep: every muscle starts at `lambda` × its static-inverse
/// activation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PreactivationRun {
    /// Load case (1..=5).
    pub case: u8,
    /// Fraction of the static inverse's activation each muscle starts at (0 = the paper).
    pub lambda: f64,
    /// Whether the loop converged (|e| < 0.01 mm at 20 s, no co-activation).
    pub passed: bool,
    /// The run's verdict line.
    pub detail: String,
    /// Peak |e| over the five nodes during the run, mm (absent when the run stopped).
    pub peak_error_mm: Option<f64>,
    /// Peak muscle force during the run, N (absent when the run stopped).
    pub peak_force_n: Option<f64>,
    /// The one command that repeats the run.
    pub command: String,
}

/// One controller's pre-activation sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PreactivationSweep {
    /// The controller's model identifier.
    pub controller: String,
    /// The exchange order.
    pub order: String,
    /// Where and how it ran.
    pub provenance: Provenance,
    /// The runs, by case then λ.
    pub runs: Vec<PreactivationRun>,
}

/// A campaign file as read: its contents, or one line saying why they cannot be used.
#[derive(Clone, Debug, PartialEq)]
pub struct Read<T> {
    /// The file name inside the campaign directory.
    pub file: String,
    /// The contents, or what is wrong with the file.
    pub contents: Result<T, String>,
}

/// Everything the report's envelope section shows, read from the campaign directory.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EnvelopeCampaign {
    /// The directory as given (shown in the report).
    pub dir: PathBuf,
    /// The directory as linked from the report's directory.
    pub link: String,
    /// Every (bound, controller, order) file, in the order of [`BOUNDS`], [`CONTROLLERS`],
    /// [`ORDERS`].
    pub bounds: Vec<Read<BoundRun>>,
    /// Every controller's pre-activation sweep, in the order of [`CONTROLLERS`].
    pub preactivation: Vec<Read<PreactivationSweep>>,
    /// Whether the campaign's figure (`envelope.png`) is there.
    pub figure: bool,
    /// What the campaign says about the paper's untested claims (`FINDINGS.md`), or why not.
    pub findings: Option<Result<String, String>>,
    /// The closed loop's linear stability checked against the brackets (`stability.md`), or why
    /// not.
    pub stability: Option<Result<String, String>>,
}

/// The shipped parameter studies' report section, read from their directory.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StudiesSection {
    /// The directory as given (shown in the report).
    pub dir: PathBuf,
    /// The section's Markdown with its links rebased onto the report's directory, or why not.
    pub markdown: Option<Result<String, String>>,
}

/// The campaigns' results for the report; empty (no section content) unless read.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Campaigns {
    /// The robustness envelope, when its directory was read.
    pub envelope: Option<EnvelopeCampaign>,
    /// The parameter studies, when their directory was read.
    pub studies: Option<StudiesSection>,
}

/// File name of the campaign's figure.
pub const ENVELOPE_FIGURE: &str = "envelope.png";
/// File name of the campaign's statement of what holds.
pub const FINDINGS_FILE: &str = "FINDINGS.md";
/// File name of the closed loop's linear stability analysis.
pub const STABILITY_FILE: &str = "stability.md";
/// The command that writes the stability analysis.
const STABILITY_PRODUCER: &str =
    "cargo run --release -p fmu-controller --example closed_loop_spectrum";
/// File name of the studies' report section.
pub const STUDIES_SECTION_FILE: &str = "report.md";

impl Campaigns {
    /// Reads both campaigns' directories; links are made relative to `report_dir`, where
    /// `report.md` is written.
    pub fn read(envelope_dir: &Path, studies_dir: &Path, report_dir: &Path) -> Campaigns {
        Campaigns {
            envelope: Some(EnvelopeCampaign::read(envelope_dir, report_dir)),
            studies: Some(StudiesSection::read(studies_dir, report_dir)),
        }
    }
}

impl EnvelopeCampaign {
    /// Reads every file the campaign writes into `dir`; links relative to `report_dir`.
    pub fn read(dir: &Path, report_dir: &Path) -> EnvelopeCampaign {
        let mut bounds = Vec::new();
        for b in BOUNDS {
            for c in CONTROLLERS {
                for o in ORDERS {
                    let file = bound_file(b.key, c, o);
                    let contents = read_json::<BoundRun>(&dir.join(&file)).and_then(|r| {
                        check_bound_run(&r, b.key, c, o)?;
                        Ok(r)
                    });
                    bounds.push(Read { file, contents });
                }
            }
        }
        let preactivation = CONTROLLERS
            .iter()
            .map(|c| {
                let file = preactivation_file(c);
                let contents = read_json::<PreactivationSweep>(&dir.join(&file)).and_then(|s| {
                    if s.controller != *c {
                        return Err(format!("holds controller `{}`, not {c}", s.controller));
                    }
                    Ok(s)
                });
                Read { file, contents }
            })
            .collect();
        let findings = Some(read_text(&dir.join(FINDINGS_FILE), ENVELOPE_PRODUCER));
        let stability = Some(read_text(&dir.join(STABILITY_FILE), STABILITY_PRODUCER));
        EnvelopeCampaign {
            dir: dir.to_path_buf(),
            link: relative_link(report_dir, dir),
            bounds,
            preactivation,
            figure: dir.join(ENVELOPE_FIGURE).is_file(),
            findings,
            stability,
        }
    }

    /// The file of `bound`, `controller` and `order`, as read.
    pub fn bound(&self, bound: &str, controller: &str, order: &str) -> Option<&Read<BoundRun>> {
        let file = bound_file(bound, controller, order);
        self.bounds.iter().find(|r| r.file == file)
    }
}

impl StudiesSection {
    /// Reads `report.md` of the studies' directory `dir`, rebasing its relative links onto
    /// `report_dir`.
    pub fn read(dir: &Path, report_dir: &Path) -> StudiesSection {
        let link = relative_link(report_dir, dir);
        let markdown = read_text(&dir.join(STUDIES_SECTION_FILE), STUDIES_PRODUCER)
            .map(|t| rebase_links(&t, &link));
        StudiesSection {
            dir: dir.to_path_buf(),
            markdown: Some(markdown),
        }
    }
}

/// The bound file's labels must be the ones its name says, and it must hold a search.
fn check_bound_run(r: &BoundRun, bound: &str, controller: &str, order: &str) -> Result<(), String> {
    if (r.bound.as_str(), r.controller.as_str(), r.order.as_str()) != (bound, controller, order) {
        return Err(format!(
            "holds bound `{}`, controller `{}`, order `{}`; its name says {bound}, {controller}, {order}",
            r.bound, r.controller, r.order
        ));
    }
    if r.cases.is_empty() {
        return Err("holds no search (`cases` is empty)".into());
    }
    if let Some(s) = r.cases.iter().find(|s| s.algorithm != order) {
        return Err(format!(
            "case {} was searched with `{}`, not {order}",
            s.case, s.algorithm
        ));
    }
    Ok(())
}

/// The command that writes the envelope campaign's files.
const ENVELOPE_PRODUCER: &str = "cargo xtask envelope";
/// The command that writes the studies' files.
const STUDIES_PRODUCER: &str = "cargo xtask study";

fn read_text(path: &Path, producer: &str) -> Result<String, String> {
    match std::fs::read_to_string(path) {
        Ok(t) => Ok(t),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            Err(format!("is missing (run `{producer}`)"))
        }
        Err(e) => Err(format!("cannot be read: {e}")),
    }
}

fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> Result<T, String> {
    let text = read_text(path, ENVELOPE_PRODUCER)?;
    serde_json::from_str(&text)
        .map_err(|e| format!("is not a campaign file of `{ENVELOPE_PRODUCER}`: {e}"))
}

/// `target` as a link from the directory `base`: relative when both resolve on one file system
/// tree, else absolute; `/`-separated, without a trailing slash (`.` for the same directory).
pub fn relative_link(base: &Path, target: &Path) -> String {
    let resolve = |p: &Path| {
        std::fs::canonicalize(p)
            .or_else(|_| std::path::absolute(p))
            .unwrap_or_else(|_| p.to_path_buf())
    };
    let (base, target) = (resolve(base), resolve(target));
    let b: Vec<Component> = base.components().collect();
    let t: Vec<Component> = target.components().collect();
    let common = b.iter().zip(&t).take_while(|(x, y)| x == y).count();
    let only_the_root = common <= 1 && b.len() > 1 && t.len() > 1;
    if common == 0 || only_the_root {
        return target.display().to_string();
    }
    let mut parts: Vec<String> = vec!["..".into(); b.len() - common];
    parts.extend(
        t[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    if parts.is_empty() {
        ".".into()
    } else {
        parts.join("/")
    }
}

/// Prefixes `prefix/` to the relative targets of Markdown links and images (`](file)`), leaving
/// absolute paths, URLs and in-page anchors alone.
pub(crate) fn rebase_links(markdown: &str, prefix: &str) -> String {
    if prefix == "." {
        return markdown.to_string();
    }
    let mut out = String::with_capacity(markdown.len());
    let mut rest = markdown;
    while let Some(i) = rest.find("](") {
        out.push_str(&rest[..i + 2]);
        rest = &rest[i + 2..];
        let absolute = rest.starts_with('/')
            || rest.starts_with('#')
            || rest
                .split(['/', ')'])
                .next()
                .is_some_and(|s| s.contains(':'));
        if !absolute {
            out.push_str(prefix);
            out.push('/');
        }
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn links_are_rebased_except_absolute_ones() {
        let md = "![a](a.png) [b](sub/b.csv) [c](https://x.org/c) [d](#d) [e](/e)";
        assert_eq!(
            rebase_links(md, "studies"),
            "![a](studies/a.png) [b](studies/sub/b.csv) [c](https://x.org/c) [d](#d) [e](/e)"
        );
        assert_eq!(rebase_links(md, "."), md);
    }

    #[test]
    fn relative_link_walks_up_and_down() {
        let root = std::env::temp_dir().join("campaign-link-test");
        let (a, b) = (root.join("results"), root.join("results/envelope"));
        assert_eq!(relative_link(&a, &b), "envelope");
        assert_eq!(relative_link(&b, &a), "..");
        assert_eq!(relative_link(&a, &a), ".");
        assert_eq!(relative_link(&root.join("out"), &b), "../results/envelope");
    }

    #[test]
    fn jacobi_files_keep_the_campaigns_first_names() {
        assert_eq!(
            bound_file("load", "PidController", "jacobi"),
            "load-PidController.json"
        );
        assert_eq!(
            bound_file("delay", "PidController", "gauss-seidel"),
            "delay-PidController.gauss-seidel.json"
        );
    }
}
