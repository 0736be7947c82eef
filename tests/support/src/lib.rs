//! What the workspace's Rust tests share: FMUs built from the tiny C model `toy_fmu.c` and its
//! FMI 3.0 twin `toy_fmu3.c` (compiled with the system C compiler `cc`) and systems of them, zip archives with chosen entries, the
//! packaged FMUs of `cargo xtask dist` ([`dist`]), the Python venv with the FMUs pythonfmu builds
//! ([`python`]), and one rule for what is missing ([`require`]: a skip, or a failure under
//! `SPINE_REQUIRE_ALL=1`); hostile archives ([`raw_zip`], [`malformed`]) and measured child
//! processes ([`measured`]) for the loader's tests.

pub mod dist;
pub mod malformed;
pub mod measured;
pub mod python;
pub mod raw_zip;
pub mod require;

pub use require::{missing, repo_root, required};

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use fmi_master::ssp::{Component, Connection, Endpoint, System, Wiring};

/// Units used by the toy FMU's variables.
#[derive(Clone, Debug, Default)]
pub struct ToyUnits {
    /// Unit of `u` (None: no unit attribute).
    pub u: Option<&'static str>,
    /// Unit of `y`.
    pub y: Option<&'static str>,
}

fn unit_attr(unit: Option<&str>) -> String {
    unit.map(|u| format!(" unit=\"{u}\"")).unwrap_or_default()
}

/// The modelDescription.xml of the toy FMU with model identifier `id`.
pub fn toy_model_description(id: &str, units: &ToyUnits) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Toy" guid="{{toy-guid}}" generationTool="test-support" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="{id}" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0"{u}/></ScalarVariable>
    <ScalarVariable name="y" valueReference="1" causality="output" initial="calculated"><Real{y}/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="tunable"><Real start="1"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="3" causality="parameter" variability="tunable"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="fail_at" valueReference="4" causality="parameter" variability="fixed"><Real start="1e300"/></ScalarVariable>
    <ScalarVariable name="fail_status" valueReference="5" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="6" causality="output" variability="discrete" initial="calculated"><Integer/></ScalarVariable>
    <ScalarVariable name="enabled" valueReference="7" causality="input" variability="discrete"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="8" causality="parameter" variability="fixed"><String start="toy"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2"/><Unknown index="7"/></Outputs></ModelStructure>
</fmiModelDescription>
"#,
        u = unit_attr(units.u),
        y = unit_attr(units.y),
    )
}

fn scratch() -> &'static Path {
    static DIR: OnceLock<tempfile::TempDir> = OnceLock::new();
    DIR.get_or_init(|| tempfile::tempdir().expect("temporary folder"))
        .path()
}

/// Compiles the toy model into a shared library (`omit_do_step`: leave fmi2DoStep out).
pub fn toy_library(omit_do_step: bool) -> PathBuf {
    static FULL: OnceLock<PathBuf> = OnceLock::new();
    static PARTIAL: OnceLock<PathBuf> = OnceLock::new();
    let cell = if omit_do_step { &PARTIAL } else { &FULL };
    cell.get_or_init(|| {
        let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/toy_fmu.c");
        let output = scratch().join(if omit_do_step {
            "toy_partial.so"
        } else {
            "toy.so"
        });
        let mut command = Command::new("cc");
        command.args(["-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-o"]);
        command.arg(&output).arg(&source).arg("-lm");
        if omit_do_step {
            command.arg("-DOMIT_DO_STEP");
        }
        let status = command.status().expect("the C compiler `cc` runs");
        assert!(status.success(), "compiling {} failed", source.display());
        output
    })
    .clone()
}

/// The modelDescription.xml of the FMI 3.0 toy FMU (`toy_fmu3.c`) with model identifier `id`:
/// the variables of [`toy_model_description`] with the same value references, the two
/// parameters of FMI 3.0's step outcomes (`return_early_at`, `terminate_at`), and the independent
/// variable FMI 3.0 requires (`time`). The text is `toy_fmu3.xml` (which the Python suite reads
/// too) with `{id}`, `{u}` and `{y}` filled in.
pub fn toy3_model_description(id: &str, units: &ToyUnits) -> String {
    include_str!("toy_fmu3.xml")
        .replace("{id}", id)
        .replace("{u}", &unit_attr(units.u))
        .replace("{y}", &unit_attr(units.y))
}

/// Compiles the FMI 3.0 toy model (`toy_fmu3.c`) into a shared library.
pub fn toy3_library() -> PathBuf {
    static LIBRARY: OnceLock<PathBuf> = OnceLock::new();
    LIBRARY
        .get_or_init(|| {
            let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/toy_fmu3.c");
            let output = scratch().join("toy3.so");
            let status = Command::new("cc")
                .args(["-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-o"])
                .arg(&output)
                .arg(&source)
                .arg("-lm")
                .status()
                .expect("the C compiler `cc` runs");
            assert!(status.success(), "compiling {} failed", source.display());
            output
        })
        .clone()
}

/// Builds an FMI 3.0 toy FMU archive named `<file_stem>.fmu` with model identifier `id`
/// (`binaries/x86_64-linux/<id>.so`).
pub fn toy3_fmu(file_stem: &str, id: &str, units: &ToyUnits) -> PathBuf {
    toy3_fmu_with(file_stem, id, &toy3_model_description(id, units))
}

/// Builds an FMI 3.0 toy FMU archive with the given modelDescription text.
pub fn toy3_fmu_with(file_stem: &str, id: &str, model_description: &str) -> PathBuf {
    let library = std::fs::read(toy3_library()).expect("read library");
    let path = scratch().join(format!("{file_stem}.fmu"));
    let binary = format!("binaries/x86_64-linux/{id}.so");
    write_zip(
        &path,
        &[
            ("modelDescription.xml", model_description.as_bytes()),
            (binary.as_str(), &library),
        ],
    );
    path
}

/// Writes a zip archive at `path` with the given (name, contents) entries, names stored as given.
/// The archive is written under a unique temporary name and renamed into place, so tests running in
/// parallel that build the same archive never read one half-written.
pub fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let partial = path.with_extension(format!("partial-{}-{n}", std::process::id()));
    write_zip_to(&partial, entries);
    std::fs::rename(&partial, path).expect("rename zip into place");
}

fn write_zip_to(path: &Path, entries: &[(&str, &[u8])]) {
    let file = std::fs::File::create(path).expect("create zip");
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default();
    for (name, bytes) in entries {
        zip.start_file(*name, options).expect("zip entry");
        zip.write_all(bytes).expect("zip write");
    }
    zip.finish().expect("zip finish");
}

/// Builds a toy FMU archive named `<file_stem>.fmu` with model identifier `id`.
pub fn toy_fmu(file_stem: &str, id: &str, units: &ToyUnits) -> PathBuf {
    toy_fmu_with(file_stem, id, &toy_model_description(id, units), false)
}

/// Builds a toy FMU archive with the given modelDescription text.
pub fn toy_fmu_with(
    file_stem: &str,
    id: &str,
    model_description: &str,
    omit_do_step: bool,
) -> PathBuf {
    let library = std::fs::read(toy_library(omit_do_step)).expect("read library");
    let path = scratch().join(format!("{file_stem}.fmu"));
    let binary = format!("binaries/linux64/{id}.so");
    write_zip(
        &path,
        &[
            ("modelDescription.xml", model_description.as_bytes()),
            (binary.as_str(), &library),
        ],
    );
    path
}

/// A fresh scratch path (not created) with the given file name.
pub fn scratch_path(name: &str) -> PathBuf {
    scratch().join(name)
}

/// Which FMI standard each toy of [`toy_loop_system_of`] follows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ToyStandard {
    /// `toy_fmu.c`, FMI 2.0.
    Fmi2,
    /// `toy_fmu3.c`, FMI 3.0.
    Fmi3,
}

fn toy_of(standard: ToyStandard, file_stem: &str, units: &ToyUnits) -> PathBuf {
    match standard {
        ToyStandard::Fmi2 => toy_fmu(file_stem, "toy", units),
        ToyStandard::Fmi3 => toy3_fmu(file_stem, "toy3", units),
    }
}

/// Two toy FMUs in a loop whose connections convert units: `source.y` (m) → `gain.u` (mm) and
/// `gain.y` → `source.u` (no units). The archives are named `<stem>_m.fmu` and `<stem>_mm.fmu`.
pub fn toy_loop_system(stem: &str) -> System {
    toy_loop_system_of(stem, ToyStandard::Fmi2, ToyStandard::Fmi2)
}

/// [`toy_loop_system`] with the source and the gain of the given standards (FMI 2.0, 3.0, or
/// one of each).
pub fn toy_loop_system_of(stem: &str, source: ToyStandard, gain: ToyStandard) -> System {
    let source = toy_of(
        source,
        &format!("{stem}_m"),
        &ToyUnits {
            u: None,
            y: Some("m"),
        },
    );
    let gain = toy_of(
        gain,
        &format!("{stem}_mm"),
        &ToyUnits {
            u: Some("mm"),
            y: None,
        },
    );
    let endpoint = |s: &str| Endpoint::parse(s).expect("a valid endpoint");
    System {
        name: stem.into(),
        components: vec![
            Component {
                name: "source".into(),
                source,
            },
            Component {
                name: "gain".into(),
                source: gain,
            },
        ],
        wiring: Wiring::Explicit(vec![
            Connection {
                start: endpoint("source.y"),
                end: endpoint("gain.u"),
            },
            Connection {
                start: endpoint("gain.y"),
                end: endpoint("source.u"),
            },
        ]),
        parameters: vec![],
    }
}
