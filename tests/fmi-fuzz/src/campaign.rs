//! A campaign: sequences 0..N of every FMU, run in batches by worker processes (this binary
//! re-executed as `fmi-fuzz worker`), so that a crash ends only the worker, and a sequence that
//! runs past the time limit is a hang: the worker is killed and the next one continues after that
//! sequence. The parent never loads an FMU: it only reads the descriptions, to regenerate the call
//! lists of the findings.
//!
//! Worker protocol (stdout, one line each): `begin <i>`, then `pass <i> <operations>` or
//! `fail <i> <operation index> <what>`; a pass line ends with the number of operations, of
//! successful steps, and of calls returning fmi2OK, fmi2Warning, fmi2Discard and fmi2Error.

use crate::generate::Generator;
use crate::ops::Op;
use crate::target::{self, Declared};
use anyhow::{Context, Result, bail};
use fmi_testkit::layout::Layout;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde::Serialize;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// Environment variable of the fault injection the campaign's own tests use to check that a
/// crash and a hang are caught: `crash@<i>` aborts the worker at sequence i, `hang@<i>` makes it
/// sleep there.
pub const INJECT: &str = "FMI_FUZZ_INJECT";

/// What a campaign runs.
#[derive(Clone, Debug)]
pub struct Config {
    /// The FMU archives.
    pub fmus: Vec<PathBuf>,
    /// Sequences per FMU.
    pub sequences: u64,
    /// The campaign seed.
    pub seed: u64,
    /// The most CPU time one sequence may take before it counts as a hang.
    pub time_limit: Duration,
    /// The most wall time one sequence may take before it counts as a hang, whatever its CPU
    /// time (a worker blocked without using the CPU; on a loaded machine a sequence's wall time is
    /// many times its CPU time, so the CPU limit decides first).
    pub wall_limit: Duration,
    /// Sequences per worker process.
    pub batch: u64,
    /// Worker processes running at once.
    pub jobs: usize,
    /// Where the findings (seeds, call lists) and counts are written, as JSON.
    pub findings: PathBuf,
    /// Whether to draw a progress bar (on a terminal only).
    pub progress: bool,
}

/// What went wrong in one sequence.
#[derive(Clone, Debug, Serialize)]
pub struct Finding {
    /// The FMU's label: its model identifier, prefixed `fmi3/` for FMI 3.0.
    pub fmu: String,
    /// The archive.
    pub archive: PathBuf,
    /// The campaign seed.
    pub seed: u64,
    /// The sequence number (with the seed and the FMU, what regenerates it).
    pub sequence: u64,
    /// `violation`, `crash` or `hang`.
    pub kind: String,
    /// What happened.
    pub what: String,
    /// The operation it happened at (index into `calls`), when known.
    pub op: Option<usize>,
    /// The call list of the sequence.
    pub calls: Vec<String>,
    /// A shorter call list that still fails the same way, when shrinking found one.
    pub shrunk_calls: Option<Vec<String>>,
}

/// The counts of one FMU.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Counts {
    /// The FMU's label: its model identifier, prefixed `fmi3/` for FMI 3.0.
    pub fmu: String,
    /// Sequences run.
    pub sequences: u64,
    /// Operations executed (in sequences that passed).
    pub operations: u64,
    /// `fmi2DoStep` calls that returned fmi2OK or fmi2Warning.
    pub successful_steps: u64,
    /// Calls returning fmi2OK, fmi2Warning, fmi2Discard and fmi2Error.
    pub statuses: [u64; 4],
    /// Findings.
    pub findings: usize,
    /// Wall time of this FMU's sequences, s.
    pub wall_s: f64,
}

/// The result of a campaign, as written to the findings file.
#[derive(Debug, Serialize)]
pub struct Report {
    /// The campaign seed.
    pub seed: u64,
    /// Sequences per FMU.
    pub sequences_per_fmu: u64,
    /// Wall time, s.
    pub wall_s: f64,
    /// Per FMU.
    pub counts: Vec<Counts>,
    /// Every finding.
    pub findings: Vec<Finding>,
}

/// One FMU's description, for regenerating sequences in the parent.
struct Described {
    archive: PathBuf,
    layout: Layout,
    declared: Declared,
}

impl Described {
    fn generator(&self) -> Generator<'_> {
        Generator::new(&self.layout, &self.declared)
    }

    /// The FMU's name in the campaign (see [`target::label`]).
    fn label(&self) -> String {
        target::label(&self.layout, &self.declared)
    }

    fn calls(&self, seed: u64, index: u64, keep: Option<&[usize]>) -> Vec<String> {
        let ops = self.generator().sequence(seed, &self.label(), index);
        select(&ops, keep).iter().map(Op::to_string).collect()
    }
}

/// The operations of `ops` at the indices `keep` (all if `None`).
pub fn select(ops: &[Op], keep: Option<&[usize]>) -> Vec<Op> {
    match keep {
        None => ops.to_vec(),
        Some(keep) => keep.iter().filter_map(|&k| ops.get(k).cloned()).collect(),
    }
}

/// How one sequence ended in a worker.
#[derive(Clone, Debug, PartialEq)]
enum Outcome {
    Pass { numbers: [u64; 6] },
    Violation { op: usize, what: String },
    Crash(String),
    Hang,
}

/// Runs the campaign, writes the report, and fails if there was any finding.
pub fn run(config: &Config) -> Result<Report> {
    let started = Instant::now();
    let exe = std::env::current_exe().context("the fuzzer's own executable")?;
    let described: Vec<Described> = config
        .fmus
        .iter()
        .map(|archive| {
            let (layout, declared) = target::describe(archive)?;
            Ok(Described {
                archive: archive.clone(),
                layout,
                declared,
            })
        })
        .collect::<Result<_>>()?;
    let total = config.sequences * described.len() as u64;
    let bar = if config.progress {
        ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr())
    } else {
        ProgressBar::hidden()
    };
    bar.set_style(
        ProgressStyle::with_template(
            "{msg:20} [{elapsed_precise}] {wide_bar} {pos}/{len} sequences ({per_sec}, eta {eta})",
        )
        .expect("template"),
    );
    let mut counts = Vec::new();
    let mut findings = Vec::new();
    for d in &described {
        let id = d.label();
        bar.set_message(id.clone());
        let fmu_started = Instant::now();
        let (c, f) = run_fmu(config, &exe, d, &bar)?;
        counts.push(Counts {
            fmu: id,
            sequences: config.sequences,
            operations: c[0],
            successful_steps: c[1],
            statuses: [c[2], c[3], c[4], c[5]],
            findings: f.len(),
            wall_s: fmu_started.elapsed().as_secs_f64(),
        });
        findings.extend(f);
    }
    bar.finish_and_clear();
    for f in findings
        .iter_mut()
        .filter(|f| f.kind != "hang")
        .take(SHRUNK_FINDINGS)
    {
        let d = described
            .iter()
            .find(|d| d.archive == f.archive)
            .expect("described");
        f.shrunk_calls = shrink(config, &exe, d, f);
    }
    let report = Report {
        seed: config.seed,
        sequences_per_fmu: config.sequences,
        wall_s: started.elapsed().as_secs_f64(),
        counts,
        findings,
    };
    write_report(&config.findings, &report)?;
    Ok(report)
}

/// Writes `report` to `path` through a temporary file, so that a half-written report never
/// appears under the final name.
fn write_report(path: &Path, report: &Report) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let partial = path.with_extension("partial");
    let text = serde_json::to_string_pretty(report).expect("the report serialises");
    std::fs::write(&partial, text).with_context(|| format!("writing {}", partial.display()))?;
    std::fs::rename(&partial, path).with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

/// Runs the sequences of one FMU in batches over `config.jobs` workers: the operations executed
/// and the findings.
fn run_fmu(
    config: &Config,
    exe: &Path,
    d: &Described,
    bar: &ProgressBar,
) -> Result<([u64; 6], Vec<Finding>)> {
    let next = Arc::new(Mutex::new(0u64));
    let results: Arc<Mutex<([u64; 6], Vec<Finding>)>> = Arc::new(Mutex::new(([0; 6], Vec::new())));
    let errors: Arc<Mutex<Vec<String>>> = Arc::new(Mutex::new(Vec::new()));
    std::thread::scope(|scope| {
        for _ in 0..config.jobs.max(1) {
            let (next, results, errors) = (next.clone(), results.clone(), errors.clone());
            scope.spawn(move || {
                loop {
                    let first = {
                        let mut n = next.lock().expect("queue");
                        if *n >= config.sequences {
                            return;
                        }
                        let first = *n;
                        *n = (first + config.batch).min(config.sequences);
                        first
                    };
                    let end = (first + config.batch).min(config.sequences);
                    let mut on_outcome = |index: u64, outcome: Outcome| {
                        bar.inc(1);
                        let mut r = results.lock().expect("results");
                        let (kind, what, op) = match outcome {
                            Outcome::Pass { numbers } => {
                                for (total, n) in r.0.iter_mut().zip(numbers) {
                                    *total += n;
                                }
                                return;
                            }
                            Outcome::Violation { op, what } => ("violation", what, Some(op)),
                            Outcome::Crash(what) => ("crash", what, None),
                            Outcome::Hang => (
                                "hang",
                                format!(
                                    "the sequence took more than {:.1} s of CPU time or {:.1} s of wall time",
                                    config.time_limit.as_secs_f64(),
                                    config.wall_limit.as_secs_f64()
                                ),
                                None,
                            ),
                        };
                        bar.suspend(|| {
                            eprintln!(
                                "fmi-fuzz: {} sequence {index}: {kind}: {what}",
                                d.label()
                            )
                        });
                        r.1.push(Finding {
                            fmu: d.label(),
                            archive: d.archive.clone(),
                            seed: config.seed,
                            sequence: index,
                            kind: kind.into(),
                            what,
                            op,
                            calls: d.calls(config.seed, index, None),
                            shrunk_calls: None,
                        });
                    };
                    if let Err(e) =
                        run_range(config, exe, &d.archive, first, end, None, &mut on_outcome)
                    {
                        errors.lock().expect("errors").push(format!("{e:#}"));
                        return;
                    }
                }
            });
        }
    });
    let errors = errors.lock().expect("errors");
    if let Some(e) = errors.first() {
        bail!("{}: {e}", d.archive.display());
    }
    let r = results.lock().expect("results");
    Ok((r.0, r.1.clone()))
}

/// A running worker and the lines it prints.
struct Worker {
    child: Child,
    lines: Receiver<String>,
    stderr: Arc<Mutex<String>>,
}

impl Worker {
    fn spawn(
        config: &Config,
        exe: &Path,
        archive: &Path,
        first: u64,
        end: u64,
        keep: Option<&[usize]>,
    ) -> Result<Worker> {
        let mut command = Command::new(exe);
        command
            .arg("worker")
            .arg("--fmu")
            .arg(archive)
            .args(["--seed", &config.seed.to_string()])
            .args(["--first", &first.to_string()])
            .args(["--end", &end.to_string()]);
        if let Some(keep) = keep {
            let list: Vec<String> = keep.iter().map(usize::to_string).collect();
            command.args(["--keep", &list.join(",")]);
        }
        let mut child = command
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .with_context(|| format!("starting the worker {}", exe.display()))?;
        let stdout = child.stdout.take().expect("piped stdout");
        let mut stderr = child.stderr.take().expect("piped stderr");
        let (send, lines) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if send.send(line).is_err() {
                    break;
                }
            }
        });
        let kept = Arc::new(Mutex::new(String::new()));
        let sink = kept.clone();
        std::thread::spawn(move || {
            let mut text = String::new();
            let _ = std::io::Read::read_to_string(&mut stderr, &mut text);
            *sink.lock().expect("stderr") = text;
        });
        Ok(Worker {
            child,
            lines,
            stderr: kept,
        })
    }

    /// How the worker ended, for a crash report: its exit status and the end of its stderr.
    fn ended(mut self) -> String {
        let status = self
            .child
            .wait()
            .map_or_else(|e| format!("wait failed: {e}"), |s| s.to_string());
        // The stderr reader finishes when the pipe closes, which the exit does.
        std::thread::sleep(Duration::from_millis(50));
        let stderr = self.stderr.lock().expect("stderr").clone();
        let tail: String = stderr
            .lines()
            .rev()
            .take(5)
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect::<Vec<_>>()
            .join(" | ");
        format!("the worker process ended ({status}); stderr: {tail}")
    }

    fn kill(mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Runs sequences `first..end` (restarting the worker after a crash or a hang), calling
/// `on_outcome` for each.
fn run_range(
    config: &Config,
    exe: &Path,
    archive: &Path,
    first: u64,
    end: u64,
    keep: Option<&[usize]>,
    on_outcome: &mut dyn FnMut(u64, Outcome),
) -> Result<()> {
    let mut next = first;
    while next < end {
        let worker = Worker::spawn(config, exe, archive, next, end, keep)?;
        let mut current: Option<u64> = None;
        // The worker loads the FMU before its first sequence: that counts against the limits too.
        let pid = worker.child.id();
        let mut began = Instant::now();
        let mut cpu_at_begin = cpu_seconds(pid).unwrap_or(0.0);
        let poll = config.time_limit.min(Duration::from_secs(1));
        let ended = loop {
            match worker.lines.recv_timeout(poll) {
                Ok(line) => {
                    let mut words = line.splitn(4, ' ');
                    let numbers = |rest: Option<&str>| -> [u64; 6] {
                        let mut n = [0; 6];
                        for (slot, word) in n.iter_mut().zip(rest.unwrap_or_default().split(' ')) {
                            *slot = word.parse().unwrap_or(0);
                        }
                        n
                    };
                    let (word, index) = (words.next(), words.next().and_then(|i| i.parse().ok()));
                    match (word, index) {
                        (Some("begin"), Some(i)) => {
                            current = Some(i);
                            began = Instant::now();
                            cpu_at_begin = cpu_seconds(pid).unwrap_or(0.0);
                        }
                        (Some("pass"), Some(i)) => {
                            let rest = line.splitn(3, ' ').nth(2);
                            on_outcome(
                                i,
                                Outcome::Pass {
                                    numbers: numbers(rest),
                                },
                            );
                            current = None;
                            next = i + 1;
                        }
                        (Some("fail"), Some(i)) => {
                            let op = words.next().and_then(|n| n.parse().ok()).unwrap_or(0);
                            let what = words.next().unwrap_or_default().to_string();
                            on_outcome(i, Outcome::Violation { op, what });
                            current = None;
                            next = i + 1;
                        }
                        _ => bail!("the worker printed an unexpected line: {line}"),
                    }
                }
                Err(RecvTimeoutError::Timeout) => {
                    // CPU time of the worker since the sequence began (None: it has exited).
                    let cpu = cpu_seconds(pid).map(|c| c - cpu_at_begin);
                    let over_cpu = cpu.is_some_and(|c| c > config.time_limit.as_secs_f64());
                    if over_cpu || began.elapsed() > config.wall_limit {
                        break Some(Outcome::Hang);
                    }
                }
                Err(RecvTimeoutError::Disconnected) => break None,
            }
        };
        match (ended, current) {
            (Some(hang), Some(i)) => {
                worker.kill();
                on_outcome(i, hang);
                next = i + 1;
            }
            (Some(_), None) => {
                worker.kill();
                bail!(
                    "the worker for {} did not start a sequence within the limits",
                    archive.display()
                );
            }
            (None, Some(i)) => {
                on_outcome(i, Outcome::Crash(worker.ended()));
                next = i + 1;
            }
            (None, None) => {
                let how = worker.ended();
                if next < end {
                    bail!(
                        "the worker for {} stopped between sequences: {how}",
                        archive.display()
                    );
                }
            }
        }
    }
    Ok(())
}

/// The CPU time (user and system, s) process `pid` has used, from `/proc/<pid>/stat`; `None` if
/// it cannot be read (the process has ended).
fn cpu_seconds(pid: u32) -> Option<f64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    // The fields after the command name (which is in parentheses and may hold spaces): state is
    // field 3, utime and stime are fields 14 and 15, in clock ticks.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split(' ').collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    // SAFETY: sysconf has no preconditions.
    let per_second = unsafe { libc::sysconf(libc::_SC_CLK_TCK) };
    (per_second > 0).then(|| ticks / per_second as f64)
}

/// The most findings of a campaign that are shrunk (a hang is never: each replay would take the
/// time limit).
const SHRUNK_FINDINGS: usize = 5;

/// The most replays spent shrinking one finding.
const SHRINK_REPLAYS: usize = 150;

/// A shorter call list that fails the same way (same kind, at the same operation for a
/// violation), found by removing chunks of operations (halving the chunk down to one), each
/// candidate replayed in a worker; `None` if none is shorter.
fn shrink(config: &Config, exe: &Path, d: &Described, finding: &Finding) -> Option<Vec<String>> {
    let ops = d
        .generator()
        .sequence(config.seed, &d.label(), finding.sequence);
    let last = finding
        .op
        .unwrap_or(ops.len().saturating_sub(1))
        .min(ops.len().saturating_sub(1));
    let mut keep: Vec<usize> = (0..=last).collect();
    let target_kind = finding.kind.clone();
    let target_what = finding.what.clone();
    let mut replays = 0;
    let mut chunk = keep.len().div_ceil(2).max(1);
    while chunk >= 1 && replays < SHRINK_REPLAYS {
        let mut at = 0;
        let mut shrunk = false;
        while at < keep.len().saturating_sub(1) && replays < SHRINK_REPLAYS {
            // Never remove the failing call itself (the last one kept).
            let end = (at + chunk).min(keep.len() - 1);
            let candidate: Vec<usize> = keep[..at].iter().chain(&keep[end..]).copied().collect();
            replays += 1;
            let mut same = false;
            let mut check = |_: u64, outcome: Outcome| {
                same = match (&outcome, target_kind.as_str()) {
                    (Outcome::Violation { op, what }, "violation") => {
                        *op == candidate.len() - 1 && same_kind(what, &target_what)
                    }
                    (Outcome::Crash(_), "crash") | (Outcome::Hang, "hang") => true,
                    _ => false,
                };
            };
            let replay = run_range(
                config,
                exe,
                &d.archive,
                finding.sequence,
                finding.sequence + 1,
                Some(&candidate),
                &mut check,
            );
            if replay.is_ok() && same {
                keep = candidate;
                shrunk = true;
            } else {
                at += chunk;
            }
        }
        if !shrunk {
            if chunk == 1 {
                break;
            }
            chunk = chunk.div_ceil(2).max(1).min(chunk - 1);
        }
    }
    (keep.len() < ops.len()).then(|| d.calls(config.seed, finding.sequence, Some(&keep)))
}

/// Whether two violation messages are of the same kind: the same text up to the first number.
fn same_kind(a: &str, b: &str) -> bool {
    let head = |s: &str| -> String {
        s.chars()
            .take_while(|c| !c.is_ascii_digit())
            .collect::<String>()
    };
    head(a) == head(b)
}

/// The worker: runs sequences `first..end` of `archive` and prints the protocol lines.
pub fn worker(
    archive: &Path,
    seed: u64,
    first: u64,
    end: u64,
    keep: Option<&[usize]>,
) -> Result<()> {
    let target = target::Target::open(archive)?;
    let generator = Generator::new(&target.layout, &target.declared);
    let label = target.label();
    let inject = std::env::var(INJECT).ok();
    let mut out = std::io::stdout().lock();
    for index in first..end {
        writeln!(out, "begin {index}")?;
        out.flush()?;
        match inject.as_deref().and_then(|s| s.split_once('@')) {
            Some(("crash", i)) if i.parse() == Ok(index) => std::process::abort(),
            Some(("hang", i)) if i.parse() == Ok(index) => {
                std::thread::sleep(Duration::from_secs(3600))
            }
            _ => {}
        }
        let ops = select(&generator.sequence(seed, &label, index), keep);
        match crate::driver::run(&target, &ops) {
            Ok(stats) => {
                let [ok, warning, discard, error] = stats.statuses;
                writeln!(
                    out,
                    "pass {index} {} {} {ok} {warning} {discard} {error}",
                    ops.len(),
                    stats.steps
                )?
            }
            Err(v) => writeln!(out, "fail {index} {} {}", v.op, v.what.replace('\n', " "))?,
        }
        out.flush()?;
    }
    Ok(())
}
