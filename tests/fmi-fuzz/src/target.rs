//! One FMU under fuzzing, from its packaged archive: the shared library extracted to a private
//! folder and bound as its FMI version says (FMI 2.0 through the kit's FFI loader, FMI 3.0 through
//! [`fmi_testkit::fmi3::Api3`]), and what its modelDescription.xml declares (the FMI version, the
//! variables with their ranges and starts, the GUID or instantiation token, FMI 3.0's `time`, the
//! default step and the largest communication step it supports), read from the archive, not from
//! the crate that built it.

use crate::driver::Functions;
use crate::fmi2::Fmi2;
use crate::fmi3::Fmi3;
use anyhow::{Context, Result, anyhow, bail};
use fmi_export::variables::ScalarType;
use fmi_export::{Causality, Variability};
use fmi_testkit::fmi3::Api3;
use fmi_testkit::layout::{Layout, Variable};
use fmi_testkit::{Api, Fmu};
use quick_xml::XmlVersion;
use quick_xml::events::{BytesStart, Event};
use std::io::Read;
use std::path::{Path, PathBuf};

/// The platform folder of the shared library inside an FMI 2.0 archive.
const PLATFORM2: &str = "linux64";

/// The platform tuple folder of the shared library inside an FMI 3.0 archive.
const PLATFORM3: &str = "x86_64-linux";

/// The FMI version of an FMU (its modelDescription's `fmiVersion`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    /// FMI 2.0.
    Fmi2,
    /// FMI 3.0.
    Fmi3,
}

/// What the fuzzer knows of one FMU besides its variables.
#[derive(Clone, Debug)]
pub struct Declared {
    /// The FMI version.
    pub version: Version,
    /// FMI 3.0's independent variable `time` (its value reference); `None` in FMI 2.0.
    pub time_vr: Option<u32>,
    /// The default communication step (`DefaultExperiment stepSize`), s.
    pub step_s: f64,
    /// The largest communication step the FMU declares it supports (fmi-export's
    /// `StepSizeLimits maxCommunicationStepSize` vendor annotation), s; `None` if it declares none.
    pub max_step_s: Option<f64>,
}

/// An FMU loaded for fuzzing: its functions, variables and declarations.
pub struct Target {
    /// The archive it came from.
    pub archive: PathBuf,
    /// The variables (FMI 3.0's `time` excepted) and identity.
    pub layout: Layout,
    /// Version, time variable and step sizes.
    pub declared: Declared,
    /// The functions of its version.
    functions: Box<dyn Functions>,
    /// The folder the library was extracted to; removed on drop (after the library is unloaded,
    /// since `functions` is dropped first).
    _folder: tempfile::TempDir,
}

impl Target {
    /// Extracts `binaries/<platform>/<modelIdentifier>.so` of `archive` (`linux64` in FMI 2.0,
    /// `x86_64-linux` in FMI 3.0), loads it, and reads the archive's modelDescription.xml.
    pub fn open(archive: &Path) -> Result<Target> {
        let (layout, declared) = describe(archive)?;
        let file = std::fs::File::open(archive)
            .with_context(|| format!("opening {}", archive.display()))?;
        let mut zip = zip::ZipArchive::new(file)
            .with_context(|| format!("{} is not a zip archive", archive.display()))?;
        let platform = match declared.version {
            Version::Fmi2 => PLATFORM2,
            Version::Fmi3 => PLATFORM3,
        };
        let binary = format!("binaries/{platform}/{}.so", layout.model_identifier);
        let bytes = read_entry(&mut zip, &binary).with_context(|| archive.display().to_string())?;
        let folder = tempfile::Builder::new()
            .prefix("fmi-fuzz-")
            .tempdir()
            .context("creating the extraction folder")?;
        let library = folder
            .path()
            .join(format!("{}.so", layout.model_identifier));
        std::fs::write(&library, bytes)
            .with_context(|| format!("writing {}", library.display()))?;
        let functions: Box<dyn Functions> = match declared.version {
            Version::Fmi2 => Box::new(Fmi2 {
                fmu: Fmu {
                    api: Api::load(&library),
                    layout: layout.clone(),
                },
            }),
            Version::Fmi3 => {
                let resources = folder.path().join("resources");
                std::fs::create_dir_all(&resources)
                    .with_context(|| format!("creating {}", resources.display()))?;
                Box::new(Fmi3 {
                    api: Api3::try_load(&library).map_err(|e| anyhow!(e))?,
                    token: layout.guid.clone(),
                    resources: format!("{}/", resources.display()),
                })
            }
        };
        Ok(Target {
            archive: archive.to_path_buf(),
            layout,
            declared,
            functions,
            _folder: folder,
        })
    }

    /// The FMU's name in the campaign (see [`label`]).
    pub fn label(&self) -> String {
        label(&self.layout, &self.declared)
    }

    /// The functions of the FMU's FMI version.
    pub fn functions(&self) -> &dyn Functions {
        &*self.functions
    }
}

/// The FMU's name in a campaign, which also seeds its sequences: the model identifier for FMI
/// 2.0 (so that its sequences are those of the campaigns before FMI 3.0 was fuzzed), and
/// `fmi3/<modelIdentifier>` for FMI 3.0 (the archive's place in dist).
pub fn label(layout: &Layout, declared: &Declared) -> String {
    match declared.version {
        Version::Fmi2 => layout.model_identifier.clone(),
        Version::Fmi3 => format!("fmi3/{}", layout.model_identifier),
    }
}

/// What `archive`'s modelDescription.xml declares, without loading its library.
pub fn describe(archive: &Path) -> Result<(Layout, Declared)> {
    let file =
        std::fs::File::open(archive).with_context(|| format!("opening {}", archive.display()))?;
    let mut zip = zip::ZipArchive::new(file)
        .with_context(|| format!("{} is not a zip archive", archive.display()))?;
    let xml = read_entry(&mut zip, "modelDescription.xml")
        .with_context(|| archive.display().to_string())?;
    let xml = String::from_utf8(xml)
        .map_err(|_| anyhow!("{}: modelDescription.xml is not UTF-8", archive.display()))?;
    parse_description(&xml).with_context(|| format!("{}: modelDescription.xml", archive.display()))
}

/// The `fmiVersion` of a modelDescription.xml: the attribute of its root element.
fn version_of(xml: &str) -> Result<Version> {
    let mut reader = quick_xml::Reader::from_str(xml);
    loop {
        match reader.read_event().context("XML syntax")? {
            Event::Start(s) | Event::Empty(s) => {
                let attrs = attributes(&s)?;
                return match find(&attrs, "fmiVersion") {
                    Some(v) if v.starts_with("2.") => Ok(Version::Fmi2),
                    Some(v) if v.starts_with("3.") => Ok(Version::Fmi3),
                    Some(v) => bail!("fmiVersion \"{v}\" is neither 2.0 nor 3.0"),
                    None => bail!("the root element has no fmiVersion"),
                };
            }
            Event::Eof => bail!("no root element"),
            _ => {}
        }
    }
}

fn read_entry<R: Read + std::io::Seek>(
    zip: &mut zip::ZipArchive<R>,
    name: &str,
) -> Result<Vec<u8>> {
    let mut entry = zip
        .by_name(name)
        .map_err(|e| anyhow!("no {name} in the archive: {e}"))?;
    let mut bytes = Vec::new();
    entry
        .read_to_end(&mut bytes)
        .with_context(|| format!("reading {name}"))?;
    Ok(bytes)
}

/// The attributes of one element as (name, value).
fn attributes(start: &BytesStart<'_>) -> Result<Vec<(String, String)>> {
    start
        .attributes()
        .map(|a| {
            let a = a?;
            let key = a.key.as_ref().to_string();
            let value = a.normalized_value(XmlVersion::Implicit1_0)?.into_owned();
            Ok((key, value))
        })
        .collect()
}

fn find<'a>(attributes: &'a [(String, String)], name: &str) -> Option<&'a str> {
    attributes
        .iter()
        .find(|(k, _)| k == name)
        .map(|(_, v)| v.as_str())
}

fn number(attributes: &[(String, String)], name: &str) -> Result<Option<f64>> {
    find(attributes, name)
        .map(|text| match text {
            "true" => Ok(1.0),
            "false" => Ok(0.0),
            _ => text
                .parse::<f64>()
                .map_err(|_| anyhow!("{name}=\"{text}\" is not a number")),
        })
        .transpose()
}

/// A causality; `None` for FMI 3.0's `independent` (the variable `time`).
fn causality(text: &str) -> Result<Option<Causality>> {
    Ok(Some(match text {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        "independent" => return Ok(None),
        other => bail!("unknown causality \"{other}\""),
    }))
}

fn variability(text: &str) -> Result<Variability> {
    Ok(match text {
        "constant" => Variability::Constant,
        "fixed" => Variability::Fixed,
        "tunable" => Variability::Tunable,
        "discrete" => Variability::Discrete,
        "continuous" => Variability::Continuous,
        other => bail!("unknown variability \"{other}\""),
    })
}

fn scalar_type(element: &str) -> Option<ScalarType> {
    match element {
        "Real" => Some(ScalarType::Real),
        "Integer" => Some(ScalarType::Integer),
        "Boolean" => Some(ScalarType::Boolean),
        "String" => Some(ScalarType::String),
        _ => None,
    }
}

/// The table's type of an FMI 3.0 variable element (the types the export layer writes).
fn scalar_type3(element: &str) -> Option<ScalarType> {
    match element {
        "Float64" => Some(ScalarType::Real),
        "Int32" => Some(ScalarType::Integer),
        "Boolean" => Some(ScalarType::Boolean),
        "String" => Some(ScalarType::String),
        _ => None,
    }
}

/// A ScalarVariable being read: its own attributes until its type element is seen.
struct Pending {
    name: String,
    vr: u32,
    causality: Causality,
    variability: Variability,
}

/// The layout and declarations of an FMI 2.0 or FMI 3.0 modelDescription.xml.
pub fn parse_description(xml: &str) -> Result<(Layout, Declared)> {
    match version_of(xml)? {
        Version::Fmi2 => parse_description2(xml),
        Version::Fmi3 => parse_description3(xml),
    }
}

/// The layout and declarations of an FMI 3.0 modelDescription.xml: each variable is one element
/// named by its type, with its attributes; `time` is the variable of causality `independent`.
fn parse_description3(xml: &str) -> Result<(Layout, Declared)> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut model_identifier = None;
    let mut token = None;
    let mut step_s = None;
    let mut max_step_s = None;
    let mut time_vr = None;
    let mut variables: Vec<Variable> = Vec::new();
    let mut in_variables = false;
    loop {
        let event = reader.read_event().context("XML syntax")?;
        let start = match &event {
            Event::Start(s) | Event::Empty(s) => s,
            Event::End(e) if e.name().as_ref() == "ModelVariables" => {
                in_variables = false;
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let attrs = attributes(start)?;
        let name = start.name();
        match name.as_ref() {
            "fmiModelDescription" => token = find(&attrs, "instantiationToken").map(str::to_string),
            "CoSimulation" => {
                model_identifier = find(&attrs, "modelIdentifier").map(str::to_string)
            }
            "DefaultExperiment" => step_s = number(&attrs, "stepSize")?,
            "StepSizeLimits" => max_step_s = number(&attrs, "maxCommunicationStepSize")?,
            "ModelVariables" => in_variables = matches!(event, Event::Start(_)),
            element if in_variables => {
                let Some(ty) = scalar_type3(element) else {
                    continue;
                };
                let vname = find(&attrs, "name").unwrap_or_default().to_string();
                let vr: u32 = find(&attrs, "valueReference")
                    .and_then(|v| v.parse().ok())
                    .ok_or_else(|| anyhow!("variable \"{vname}\" has no valueReference"))?;
                let Some(causality) = causality(find(&attrs, "causality").unwrap_or("local"))?
                else {
                    time_vr = Some(vr);
                    continue;
                };
                // FMI 3.0: continuous is the default of Float64 variables, discrete of the others.
                let default_variability = if ty == ScalarType::Real {
                    "continuous"
                } else {
                    "discrete"
                };
                variables.push(Variable {
                    name: vname,
                    vr,
                    causality,
                    variability: variability(
                        find(&attrs, "variability").unwrap_or(default_variability),
                    )?,
                    ty,
                    min: number(&attrs, "min")?,
                    max: number(&attrs, "max")?,
                    start: if ty == ScalarType::String {
                        None
                    } else {
                        number(&attrs, "start")?
                    },
                });
            }
            _ => {}
        }
    }
    variables.sort_by_key(|v| v.vr);
    Ok((
        Layout {
            model_identifier: model_identifier
                .ok_or_else(|| anyhow!("no CoSimulation modelIdentifier"))?,
            guid: token.ok_or_else(|| anyhow!("no instantiationToken"))?,
            variables,
        },
        Declared {
            version: Version::Fmi3,
            time_vr: Some(time_vr.ok_or_else(|| anyhow!("no independent variable (time)"))?),
            step_s: step_s.unwrap_or(1e-3),
            max_step_s,
        },
    ))
}

/// The layout and declarations of an FMI 2.0 modelDescription.xml.
fn parse_description2(xml: &str) -> Result<(Layout, Declared)> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut model_identifier = None;
    let mut guid = None;
    let mut step_s = None;
    let mut max_step_s = None;
    let mut variables: Vec<Variable> = Vec::new();
    let mut pending: Option<Pending> = None;
    loop {
        let event = reader.read_event().context("XML syntax")?;
        let start = match &event {
            Event::Start(s) | Event::Empty(s) => s,
            Event::End(e) if e.name().as_ref() == "ScalarVariable" => {
                if let Some(p) = pending.take() {
                    bail!("ScalarVariable \"{}\" has no type element", p.name);
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let attrs = attributes(start)?;
        let name = start.name();
        match name.as_ref() {
            "fmiModelDescription" => guid = find(&attrs, "guid").map(str::to_string),
            "CoSimulation" => {
                model_identifier = find(&attrs, "modelIdentifier").map(str::to_string)
            }
            "DefaultExperiment" => step_s = number(&attrs, "stepSize")?,
            "StepSizeLimits" => max_step_s = number(&attrs, "maxCommunicationStepSize")?,
            "ScalarVariable" => {
                let vname = find(&attrs, "name").unwrap_or_default().to_string();
                let vr = find(&attrs, "valueReference")
                    .and_then(|v| v.parse().ok())
                    .ok_or_else(|| anyhow!("ScalarVariable \"{vname}\" has no valueReference"))?;
                pending = Some(Pending {
                    causality: causality(find(&attrs, "causality").unwrap_or("local"))?
                        .ok_or_else(|| {
                            anyhow!("ScalarVariable \"{vname}\": an independent variable")
                        })?,
                    variability: variability(find(&attrs, "variability").unwrap_or("continuous"))?,
                    name: vname,
                    vr,
                });
            }
            element => {
                if let (Some(ty), Some(p)) = (scalar_type(element), pending.take()) {
                    let var = Variable {
                        name: p.name,
                        vr: p.vr,
                        causality: p.causality,
                        variability: p.variability,
                        ty,
                        min: number(&attrs, "min")?,
                        max: number(&attrs, "max")?,
                        start: number(&attrs, "start")?,
                    };
                    variables.push(var);
                }
            }
        }
    }
    variables.sort_by_key(|v| v.vr);
    Ok((
        Layout {
            model_identifier: model_identifier
                .ok_or_else(|| anyhow!("no CoSimulation modelIdentifier"))?,
            guid: guid.ok_or_else(|| anyhow!("no guid"))?,
            variables,
        },
        Declared {
            version: Version::Fmi2,
            time_vr: None,
            step_s: step_s.unwrap_or(1e-3),
            max_step_s,
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The checked-in descriptions of an FMU, FMI 2.0 and FMI 3.0.
    fn descriptions(id: &str) -> (String, String) {
        // CARGO_MANIFEST_DIR as cargo test sets it when running, so that a binary built in
        // another checkout reads this one's files.
        let crate_dir = std::env::var_os("CARGO_MANIFEST_DIR")
            .map_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")), PathBuf::from);
        let root = crate_dir.join("../../modelDescription");
        let read = |p: PathBuf| {
            std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
        };
        (
            read(root.join(id).join("modelDescription.xml")),
            read(root.join(id).join("fmi3/modelDescription.xml")),
        )
    }

    /// Both versions' descriptions of each FMU give the fuzzer the same variables (the FMI 3.0
    /// `time` aside, at the value reference after the table), token and steps.
    #[test]
    fn an_fmu_reads_the_same_in_both_versions() {
        for id in [
            "SpinePlant",
            "NeuroFuzzyController",
            "PidController",
            "TransportDelay",
        ] {
            let (xml2, xml3) = descriptions(id);
            let (layout2, declared2) = parse_description(&xml2).unwrap();
            let (layout3, declared3) = parse_description(&xml3).unwrap();
            assert_eq!(declared2.version, Version::Fmi2, "{id}");
            assert_eq!(declared3.version, Version::Fmi3, "{id}");
            assert_eq!(declared2.time_vr, None, "{id}");
            assert_eq!(
                declared3.time_vr,
                Some(layout3.variables.len() as u32),
                "{id}"
            );
            assert_eq!(layout3.variables, layout2.variables, "{id}");
            assert_eq!(layout3.model_identifier, layout2.model_identifier, "{id}");
            assert_eq!(layout3.guid, layout2.guid, "{id}");
            assert_eq!(declared3.step_s, declared2.step_s, "{id}");
            assert!(declared2.max_step_s.is_some(), "{id}");
            assert_eq!(declared3.max_step_s, declared2.max_step_s, "{id}");
        }
    }

    #[test]
    fn a_version_other_than_2_or_3_is_refused() {
        let e = parse_description("<fmiModelDescription fmiVersion=\"1.0\"/>").unwrap_err();
        assert!(e.to_string().contains("\"1.0\""), "{e}");
    }
}
