//! The loader's guards hold for FMI 3.0 descriptions as for FMI 2.0 ones: the modelIdentifier
//! is a plain file name, only a binary inside the FMU (under `binaries/x86_64-linux`) is
//! loaded, the streaming parser's bounds apply, and a description that breaks FMI 3.0's rules is
//! refused with every violation. Each test uses a real archive and the real FMI 3.0 toy library,
//! so only the defect differs from an FMU that loads.

use std::path::Path;

use fmi_master::fmi::{FmiError, Fmu};
use test_support::raw_zip::{RawEntry, write_raw_zip};
use test_support::{ToyUnits, scratch_path, toy_library, toy3_library, toy3_model_description};

fn md() -> String {
    toy3_model_description("toy3", &ToyUnits::default())
}

fn library() -> Vec<u8> {
    std::fs::read(toy3_library()).unwrap()
}

fn load_error(path: &Path) -> String {
    let err: FmiError = Fmu::load(path).expect_err("the FMU must be refused");
    err.to_string()
}

#[test]
fn an_fmi3_model_identifier_must_be_a_plain_file_name() {
    let outside = toy3_library().with_extension("");
    for (identifier, stem) in [
        (outside.display().to_string(), "fmi3-absolute"),
        ("../toy3".to_string(), "fmi3-dotdot"),
    ] {
        let crafted = md().replace(
            "modelIdentifier=\"toy3\"",
            &format!("modelIdentifier=\"{identifier}\""),
        );
        let path = scratch_path(&format!("{stem}.fmu"));
        write_raw_zip(
            &path,
            &[
                RawEntry::deflated("modelDescription.xml", crafted.as_bytes()),
                RawEntry::deflated("binaries/toy3.so", &library()),
            ],
        );
        let text = load_error(&path);
        assert!(
            text.contains(
                "modelDescription.xml: line 3: <CoSimulation> attribute `modelIdentifier`"
            ) && text.contains("(allowed: a plain file name"),
            "{identifier}: {text}"
        );
        let text = Fmu::read_model_description(&path).unwrap_err().to_string();
        assert!(text.contains("`modelIdentifier`"), "{text}");
    }
}

fn unpacked(name: &str) -> std::path::PathBuf {
    let folder = scratch_path(name);
    let _ = std::fs::remove_dir_all(&folder);
    std::fs::create_dir_all(folder.join("binaries/x86_64-linux")).unwrap();
    std::fs::write(folder.join("modelDescription.xml"), md()).unwrap();
    folder
}

#[test]
fn an_fmi3_binary_linked_outside_the_fmu_is_not_loaded() {
    let folder = unpacked("fmi3-linked-binary");
    let binary = folder.join("binaries/x86_64-linux/toy3.so");
    std::os::unix::fs::symlink(toy3_library(), &binary).unwrap();
    let text = load_error(&folder);
    assert!(
        text.contains("binaries/x86_64-linux/toy3.so resolves to")
            && text.ends_with("outside the FMU: only a binary inside the FMU is loaded"),
        "{text}"
    );
    std::fs::remove_file(&binary).unwrap();
    std::fs::copy(toy3_library(), &binary).unwrap();
    Fmu::load(&folder).expect("an unpacked FMI 3.0 FMU with its own binary loads");
}

#[test]
fn an_fmi3_fmu_is_loaded_from_its_own_platform_folder_only() {
    // The binary in FMI 2.0's folder: not where FMI 3.0 puts it, so not loaded.
    let path = scratch_path("fmi3-in-linux64.fmu");
    write_raw_zip(
        &path,
        &[
            RawEntry::deflated("modelDescription.xml", md().as_bytes()),
            RawEntry::deflated("binaries/linux64/toy3.so", &library()),
        ],
    );
    let text = load_error(&path);
    assert!(
        text.ends_with(
            "not an FMU: it has no binaries/x86_64-linux/toy3.so (this master runs x86_64-linux binaries of FMI 3.0)"
        ),
        "{text}"
    );
    // An FMI 2.0 binary under an FMI 3.0 description lacks FMI 3.0's functions.
    let path = scratch_path("fmi3-with-fmi2-binary.fmu");
    write_raw_zip(
        &path,
        &[
            RawEntry::deflated("modelDescription.xml", md().as_bytes()),
            RawEntry::deflated(
                "binaries/x86_64-linux/toy3.so",
                &std::fs::read(toy_library(false)).unwrap(),
            ),
        ],
    );
    let text = load_error(&path);
    assert!(
        text.ends_with("the binary does not export the FMI 3.0 function `fmi3GetVersion`"),
        "{text}"
    );
}

#[test]
fn a_deeply_nested_fmi3_annotation_is_refused_not_a_crash() {
    let depth = 200_000;
    let crafted = md().replace(
        "  <ModelVariables>",
        &format!(
            "  <Annotations><Annotation type=\"x\">{}{}</Annotation></Annotations>\n  <ModelVariables>",
            "<a>".repeat(depth),
            "</a>".repeat(depth)
        ),
    );
    let path = scratch_path("fmi3-deep.fmu");
    write_raw_zip(
        &path,
        &[
            RawEntry::stored("modelDescription.xml", crafted.as_bytes()),
            RawEntry::deflated("binaries/x86_64-linux/toy3.so", &library()),
        ],
    );
    let text = load_error(&path);
    assert!(
        text.contains(
            "fmi3-deep.fmu: modelDescription.xml: line 10: elements are nested more than 256 deep (MAX_XML_DEPTH)"
        ),
        "{text}"
    );
}

#[test]
fn a_description_that_breaks_fmi_3_is_refused_with_every_violation() {
    let crafted = md()
        .replace(
            r#"name="k" valueReference="2" causality="parameter" variability="tunable" start="1""#,
            r#"name="k" valueReference="2" causality="parameter" variability="tunable" start="NaN""#,
        )
        .replace(
            r#"name="c" valueReference="3""#,
            r#"name="c" valueReference="2""#,
        )
        .replace(
            r#"<Output valueReference="6" dependencies=""/>"#,
            r#"<Output valueReference="99" dependencies=""/><Output valueReference="4"/>"#,
        );
    let path = scratch_path("breaks-fmi3.fmu");
    write_raw_zip(
        &path,
        &[
            RawEntry::deflated("modelDescription.xml", crafted.as_bytes()),
            RawEntry::deflated("binaries/x86_64-linux/toy3.so", &library()),
        ],
    );
    let text = load_error(&path);
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines,
        [
            format!(
                "{}: modelDescription.xml: 4 violations against FMI 3.0:",
                path.display()
            )
            .as_str(),
            "variable `k` (line 13): start = NaN is not a finite number (a Real start value must be finite);",
            "variables `k` (parameter) and `c` (parameter) share value reference 2: FMI 3.0 value references are unique (another name for a variable is an <Alias>);",
            "<ModelStructure><Output> line 26: value reference 99 is not the value reference of a variable;",
            "<ModelStructure><Output> line 26: value reference 4 is `fail_at` (causality parameter); only outputs are listed there",
        ],
        "{text}"
    );
}

#[test]
fn fmi_versions_other_than_2_0_and_3_0_are_refused() {
    for (version, stem) in [("3.1", "fmi3-1"), ("4.0", "fmi4")] {
        let crafted = md().replace("fmiVersion=\"3.0\"", &format!("fmiVersion=\"{version}\""));
        let path = scratch_path(&format!("{stem}.fmu"));
        write_raw_zip(
            &path,
            &[
                RawEntry::deflated("modelDescription.xml", crafted.as_bytes()),
                RawEntry::deflated("binaries/x86_64-linux/toy3.so", &library()),
            ],
        );
        let text = load_error(&path);
        assert!(
            text.ends_with(&format!(
                "modelDescription.xml: line 2: <fmiModelDescription> attribute `fmiVersion` = \"{version}\" is invalid (allowed: 2.0, 3.0)"
            )),
            "{text}"
        );
    }
}
