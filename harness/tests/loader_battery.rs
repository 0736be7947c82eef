//! The loader battery: every malformed FMU of `test_support::malformed` given to the real
//! `spine-cosim info` binary. Each must exit non-zero within [`TIME_LIMIT`] and
//! [`MEMORY_LIMIT_KIB`] of peak resident memory (the child's own `ru_maxrss`), with one line on
//! stderr naming the file and the reason; nothing may be written outside the child's temporary
//! folder (`TMPDIR`), which must be empty again afterwards (the extraction folder removed).
//! A valid FMU through the same measurement is the control.
//!
//! The peak memory is an upper bound: a process starts with the high-water mark of the process it
//! was forked from (Linux carries it over `fork` and `exec`), so the archives are written by
//! another process (this test run again as the writer, [`BATTERY_DIR`]) and this one stays small.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use test_support::malformed::{self, Case, ESCAPES};
use test_support::measured::{Measured, run_measured};

/// Wall time a refusal may take (from spawn to exit, debug build).
const TIME_LIMIT: Duration = Duration::from_secs(1);
/// Peak resident memory a refusal may take: 50 MB.
const MEMORY_LIMIT_KIB: u64 = 50_000_000 / 1024;
/// A hang is killed after this long (and fails the time limit).
const KILL_AFTER: Duration = Duration::from_secs(30);
/// Set in the child that writes the battery: the folder to write it into.
const BATTERY_DIR: &str = "SPINE_LOADER_BATTERY_DIR";
/// The test, run again as the writer.
const TEST_NAME: &str =
    "every_malformed_fmu_is_refused_quickly_in_little_memory_and_leaves_nothing";
/// Set in the child that writes the mutated FMUs: the folder to write them into.
const MUTATIONS_DIR: &str = "SPINE_LOADER_MUTATIONS_DIR";
/// The mutation test, run again as the writer.
const MUTATIONS_TEST_NAME: &str =
    "randomly_mutated_fmus_load_or_are_refused_cleanly_quickly_in_little_memory";
/// Mutated FMUs per run (each one `spine-cosim info`, tens of ms), and their seed.
const MUTATIONS: usize = 64;
const MUTATION_SEED: u64 = 20_261_216;

/// Writes the battery and the valid control FMU into `dir`, with a manifest of the cases.
fn write_the_battery(dir: &Path) {
    let cases = malformed::battery(dir);
    malformed::valid(dir);
    malformed::write_manifest(dir, &cases);
}

struct Sandbox {
    _root: tempfile::TempDir,
    root: PathBuf,
    archives: PathBuf,
    tmp: PathBuf,
    cwd: PathBuf,
}

impl Sandbox {
    fn new() -> Sandbox {
        let root_dir = tempfile::tempdir().expect("temporary folder");
        let root = root_dir.path().to_path_buf();
        let sandbox = Sandbox {
            archives: root.join("archives"),
            tmp: root.join("tmp"),
            cwd: root.join("cwd"),
            root,
            _root: root_dir,
        };
        for dir in [&sandbox.archives, &sandbox.tmp, &sandbox.cwd] {
            std::fs::create_dir_all(dir).expect("sandbox folder");
        }
        sandbox
    }

    fn info(&self, fmu: &Path) -> Measured {
        let mut command = Command::new(env!("CARGO_BIN_EXE_spine-cosim"));
        command
            .arg("info")
            .arg(fmu)
            .current_dir(&self.cwd)
            .env("TMPDIR", &self.tmp);
        run_measured(&mut command, KILL_AFTER).expect("spine-cosim runs")
    }
}

fn entries(dir: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .map(|entries| entries.flatten().map(|e| e.path()).collect())
        .unwrap_or_default()
}

/// Every path under `dir` whose file name is one of `names` (links not followed).
fn find_named(dir: &Path, names: &[String], found: &mut Vec<PathBuf>) {
    for path in entries(dir) {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if names.contains(&name) {
            found.push(path.clone());
        }
        let is_real_dir = std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_dir());
        if is_real_dir {
            find_named(&path, names, found);
        }
    }
}

/// What is wrong with the refusal of `case` (empty: nothing).
fn check(sandbox: &Sandbox, case: &Case, measured: &Measured) -> Vec<String> {
    let mut wrong = Vec::new();
    let stderr = measured.stderr.trim_end();
    if measured.status.success() {
        wrong.push("exited 0".to_string());
    }
    if measured.timed_out || measured.wall >= TIME_LIMIT {
        wrong.push(format!("took {:?}", measured.wall));
    }
    if measured.max_rss_kib >= MEMORY_LIMIT_KIB {
        wrong.push(format!("peak resident {} KiB", measured.max_rss_kib));
    }
    if stderr.lines().count() != 1 || !stderr.starts_with("spine-cosim: error: ") {
        wrong.push("stderr is not one `spine-cosim: error:` line".to_string());
    }
    if !stderr.contains(&case.path.display().to_string()) {
        wrong.push("the error does not name the file".to_string());
    }
    if !stderr.contains(&case.reason) {
        wrong.push(format!("the error does not say `{}`", case.reason));
    }
    let left = entries(&sandbox.tmp);
    if !left.is_empty() {
        wrong.push(format!("left in the temporary folder: {left:?}"));
    }
    let written = entries(&sandbox.cwd);
    if !written.is_empty() {
        wrong.push(format!("written in the working folder: {written:?}"));
    }
    let mut escaped = Vec::new();
    let names = ESCAPES.map(String::from);
    find_named(&sandbox.root, &names, &mut escaped);
    // Where the symbolic-link case's file would land if the link were followed.
    let through_link = Path::new("/etc/escaped-through-link.txt");
    if through_link.exists() {
        escaped.push(through_link.to_path_buf());
    }
    if !escaped.is_empty() {
        wrong.push(format!("written outside: {escaped:?}"));
    }
    wrong
}

#[test]
fn every_malformed_fmu_is_refused_quickly_in_little_memory_and_leaves_nothing() {
    if let Some(dir) = std::env::var_os(BATTERY_DIR) {
        write_the_battery(Path::new(&dir));
        return;
    }
    let sandbox = Sandbox::new();
    let writer = Command::new(std::env::current_exe().expect("this test binary"))
        .args(["--exact", TEST_NAME, "--quiet"])
        .env(BATTERY_DIR, &sandbox.archives)
        .output()
        .expect("the battery writer runs");
    assert!(writer.status.success(), "writing the battery: {writer:?}");
    let cases = malformed::read_manifest(&sandbox.archives);
    let valid = sandbox.archives.join("valid.fmu");

    let control = sandbox.info(&valid);
    assert!(
        control.status.success()
            && control
                .stdout
                .contains("binary: binaries/linux64/toy.so loaded"),
        "the control FMU loads: {control:?}"
    );
    assert!(entries(&sandbox.tmp).is_empty(), "the control cleans up");
    eprintln!(
        "{:<30} {:>8} {:>9}  error",
        "case (control: valid FMU)", "wall ms", "peak KiB"
    );
    eprintln!(
        "{:<30} {:>8.1} {:>9}  -",
        "valid",
        control.wall.as_secs_f64() * 1e3,
        control.max_rss_kib
    );

    let mut failures = Vec::new();
    for case in &cases {
        let measured = sandbox.info(&case.path);
        eprintln!(
            "{:<30} {:>8.1} {:>9}  {}",
            case.name,
            measured.wall.as_secs_f64() * 1e3,
            measured.max_rss_kib,
            measured.stderr.trim_end()
        );
        let wrong = check(&sandbox, case, &measured);
        if !wrong.is_empty() {
            failures.push(format!(
                "{}: {} (stderr: {})",
                case.name,
                wrong.join("; "),
                measured.stderr.trim_end()
            ));
        }
        for path in entries(&sandbox.tmp) {
            let _ = std::fs::remove_dir_all(&path);
        }
    }
    assert!(cases.len() >= 30, "the battery has {} cases", cases.len());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// What is wrong with how `spine-cosim info` handled a mutated FMU, which may load (a mutation
/// can leave it valid) or be refused: never a crash or a panic (exit 0 or 1 only), within the
/// time and memory limits, a refusal one `spine-cosim: error:` line naming the file, nothing
/// left in the temporary or the working folder.
fn check_mutated(sandbox: &Sandbox, case: &Case, measured: &Measured) -> Vec<String> {
    let mut wrong = Vec::new();
    match measured.status.code() {
        Some(0) | Some(1) => {}
        other => wrong.push(format!("ended with {other:?} ({})", measured.status)),
    }
    if measured.timed_out || measured.wall >= TIME_LIMIT {
        wrong.push(format!("took {:?}", measured.wall));
    }
    if measured.max_rss_kib >= MEMORY_LIMIT_KIB {
        wrong.push(format!("peak resident {} KiB", measured.max_rss_kib));
    }
    let stderr = measured.stderr.trim_end();
    if !measured.status.success() {
        if stderr.lines().count() != 1 || !stderr.starts_with("spine-cosim: error: ") {
            wrong.push("stderr is not one `spine-cosim: error:` line".to_string());
        }
        if !stderr.contains(&case.path.display().to_string()) {
            wrong.push("the error does not name the file".to_string());
        }
    }
    let left = entries(&sandbox.tmp);
    if !left.is_empty() {
        wrong.push(format!("left in the temporary folder: {left:?}"));
    }
    let written = entries(&sandbox.cwd);
    if !written.is_empty() {
        wrong.push(format!("written in the working folder: {written:?}"));
    }
    wrong
}

/// The loader's fuzzer: [`MUTATIONS`] copies of the valid toy FMU, each truncated, bit-flipped
/// (archive or description), nested deep, with long attributes, many variables, random entry
/// names or lying sizes (seeded, so every run sees the same ones), through `spine-cosim info`.
#[test]
fn randomly_mutated_fmus_load_or_are_refused_cleanly_quickly_in_little_memory() {
    if let Some(dir) = std::env::var_os(MUTATIONS_DIR) {
        let cases = malformed::mutated(Path::new(&dir), MUTATION_SEED, MUTATIONS);
        malformed::write_manifest(Path::new(&dir), &cases);
        return;
    }
    let sandbox = Sandbox::new();
    let writer = Command::new(std::env::current_exe().expect("this test binary"))
        .args(["--exact", MUTATIONS_TEST_NAME, "--quiet"])
        .env(MUTATIONS_DIR, &sandbox.archives)
        .output()
        .expect("the mutation writer runs");
    assert!(writer.status.success(), "writing the mutations: {writer:?}");
    let cases = malformed::read_manifest(&sandbox.archives);
    assert_eq!(cases.len(), MUTATIONS);
    let mut failures = Vec::new();
    let mut refused = 0;
    for case in &cases {
        let measured = sandbox.info(&case.path);
        refused += usize::from(!measured.status.success());
        let wrong = check_mutated(&sandbox, case, &measured);
        if !wrong.is_empty() {
            failures.push(format!(
                "{}: {} (stderr: {})",
                case.name,
                wrong.join("; "),
                measured.stderr.trim_end()
            ));
        }
        for path in entries(&sandbox.tmp) {
            let _ = std::fs::remove_dir_all(&path);
        }
    }
    eprintln!(
        "{refused} of {} mutated FMUs refused, the rest loaded",
        cases.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
