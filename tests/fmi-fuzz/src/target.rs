//! One FMU under fuzzing, from its packaged archive: the shared library extracted to a private
//! folder and loaded through the kit's FFI loader, and what its modelDescription.xml declares (the
//! variables with their ranges and starts, the GUID, the default step and the largest communication
//! step it supports), read from the archive, not from the crate that built it.

use anyhow::{Context, Result, anyhow, bail};
use fmi_export::variables::ScalarType;
use fmi_export::{Causality, Variability};
use fmi_testkit::layout::{Layout, Variable};
use fmi_testkit::{Api, Fmu};
use quick_xml::XmlVersion;
use quick_xml::events::{BytesStart, Event};
use std::io::Read;
use std::path::{Path, PathBuf};

/// The platform folder of the shared library inside an FMU archive.
const PLATFORM: &str = "linux64";

/// What the fuzzer knows of one FMU besides its variables.
#[derive(Clone, Debug)]
pub struct Declared {
    /// The default communication step (`DefaultExperiment stepSize`), s.
    pub step_s: f64,
    /// The largest communication step the FMU declares it supports (fmi-export's
    /// `StepSizeLimits maxCommunicationStepSize` vendor annotation), s; `None` if it declares none.
    pub max_step_s: Option<f64>,
}

/// An FMU loaded for fuzzing: the kit's [`Fmu`] (functions and layout) and the declarations.
pub struct Target {
    /// The archive it came from.
    pub archive: PathBuf,
    /// Functions and variables.
    pub fmu: Fmu,
    /// Step sizes.
    pub declared: Declared,
    /// The folder the library was extracted to; removed on drop (after the library is unloaded,
    /// since `fmu` is dropped first).
    _folder: tempfile::TempDir,
}

impl Target {
    /// Extracts `binaries/linux64/<modelIdentifier>.so` of `archive`, loads it, and reads the
    /// archive's modelDescription.xml.
    pub fn open(archive: &Path) -> Result<Target> {
        let (layout, declared) = describe(archive)?;
        let file = std::fs::File::open(archive)
            .with_context(|| format!("opening {}", archive.display()))?;
        let mut zip = zip::ZipArchive::new(file)
            .with_context(|| format!("{} is not a zip archive", archive.display()))?;
        let binary = format!("binaries/{PLATFORM}/{}.so", layout.model_identifier);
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
        Ok(Target {
            archive: archive.to_path_buf(),
            fmu: Fmu {
                api: Api::load(&library),
                layout,
            },
            declared,
            _folder: folder,
        })
    }

    /// The model identifier.
    pub fn id(&self) -> &str {
        &self.fmu.layout.model_identifier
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

fn causality(text: &str) -> Result<Causality> {
    Ok(match text {
        "parameter" => Causality::Parameter,
        "calculatedParameter" => Causality::CalculatedParameter,
        "input" => Causality::Input,
        "output" => Causality::Output,
        "local" => Causality::Local,
        other => bail!("unknown causality \"{other}\""),
    })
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

/// A ScalarVariable being read: its own attributes until its type element is seen.
struct Pending {
    name: String,
    vr: u32,
    causality: Causality,
    variability: Variability,
}

/// The layout and declarations of an FMI 2.0 modelDescription.xml.
pub fn parse_description(xml: &str) -> Result<(Layout, Declared)> {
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
                    causality: causality(find(&attrs, "causality").unwrap_or("local"))?,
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
            step_s: step_s.unwrap_or(1e-3),
            max_step_s,
        },
    ))
}
