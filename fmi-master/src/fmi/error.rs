//! Errors of FMU loading and calling. Each message names what was wrong, where, and what is allowed.

use std::path::PathBuf;

use super::{FmiVersion, Status};

/// Everything that can go wrong while loading or driving an FMU.
#[derive(Debug, thiserror::Error)]
pub enum FmiError {
    /// A file could not be read or written.
    #[error("{path}: {error}")]
    Io {
        /// The file or folder concerned.
        path: PathBuf,
        /// The operating system's reason (shown in the message, not chained).
        error: std::io::Error,
    },
    /// The file is not a readable zip archive.
    #[error("{path}: not an FMU (not a zip archive: {reason})")]
    NotAZip {
        /// The archive.
        path: PathBuf,
        /// The zip reader's reason.
        reason: String,
    },
    /// An archive entry would be written outside the extraction folder.
    #[error(
        "{archive}: entry \"{entry}\" would be extracted outside the archive's folder (absolute paths and `..` are not allowed)"
    )]
    UnsafeEntry {
        /// The archive.
        archive: PathBuf,
        /// The entry's name as stored.
        entry: String,
    },
    /// An archive entry passes a bound of [`limits`](super::limits) (its size, the total size
    /// with it, its compression ratio).
    #[error("{archive}: entry \"{entry}\" {message}")]
    ArchiveLimit {
        /// The archive.
        archive: PathBuf,
        /// The entry's name as stored.
        entry: String,
        /// Which bound, and by what.
        message: String,
    },
    /// An archive entry cannot be read as stored (corrupt data, a wrong checksum, more data than
    /// declared, a name used twice).
    #[error("{archive}: entry \"{entry}\" cannot be read: {reason}")]
    CorruptEntry {
        /// The archive.
        archive: PathBuf,
        /// The entry's name as stored.
        entry: String,
        /// What is wrong with it.
        reason: String,
    },
    /// An archive entry is a symbolic link (never extracted: it could point anywhere).
    #[error(
        "{archive}: entry \"{entry}\" is a symbolic link (not allowed: a link could point outside the archive's folder)"
    )]
    SymbolicLink {
        /// The archive.
        archive: PathBuf,
        /// The entry's name as stored.
        entry: String,
    },
    /// A file the FMI standard requires is not in the archive.
    #[error("{archive}: not an FMU: it has no {entry}")]
    MissingEntry {
        /// The archive.
        archive: PathBuf,
        /// The missing entry, e.g. `modelDescription.xml`.
        entry: String,
    },
    /// The XML text is not well formed.
    #[error("{file}: XML syntax error at line {line}: {message}")]
    XmlSyntax {
        /// The XML file.
        file: String,
        /// 1-based line.
        line: usize,
        /// The parser's message.
        message: String,
    },
    /// The XML document passes a bound of [`limits`](super::limits) (nesting depth, attribute
    /// or token length).
    #[error("{file}: line {line}: {message}")]
    XmlLimit {
        /// The XML file.
        file: String,
        /// 1-based line where the bound was passed.
        line: usize,
        /// Which bound, and by what.
        message: String,
    },
    /// The description is well formed but breaks rules of its standard, FMI 2.0 or 3.0 (value
    /// references, ModelStructure indices, start values); every violation found is listed.
    #[error("{file}: {} against {standard}:\n{}", plural(problems.len()), problems.join(";\n"))]
    InvalidDescription {
        /// The XML file.
        file: String,
        /// The standard broken: `FMI 2.0` or `FMI 3.0`.
        standard: &'static str,
        /// One line per violation, naming the variable or element.
        problems: Vec<String>,
    },
    /// A required attribute is absent.
    #[error("{file}: line {line}: <{element}> has no required attribute `{attribute}`")]
    MissingAttribute {
        /// The XML file.
        file: String,
        /// The element.
        element: String,
        /// 1-based line of the element.
        line: usize,
        /// The missing attribute.
        attribute: String,
    },
    /// An attribute has a value outside what is allowed.
    #[error("{0}")]
    InvalidAttribute(Box<InvalidAttribute>),
    /// A required element is absent or an element is structurally wrong.
    #[error("{file}: {message}")]
    InvalidStructure {
        /// The XML file.
        file: String,
        /// What is wrong, naming the element.
        message: String,
    },
    /// The shared library could not be opened.
    #[error("{path}: cannot load the FMU's binary: {reason}")]
    Library {
        /// The shared library.
        path: PathBuf,
        /// The dynamic loader's reason.
        reason: String,
    },
    /// The shared library lacks a function every co-simulation FMU of its standard must export.
    #[error("{path}: the binary does not export the {standard} function `{symbol}`")]
    MissingSymbol {
        /// The shared library.
        path: PathBuf,
        /// `FMI 2.0` or `FMI 3.0`.
        standard: &'static str,
        /// The missing function.
        symbol: String,
    },
    /// No variable of that name or value reference exists.
    #[error("{model}: no variable {what}")]
    UnknownVariable {
        /// The model name.
        model: String,
        /// The name or value reference looked for.
        what: String,
    },
    /// The variable exists but has another type than the call needs.
    #[error("{model}: variable `{name}` is {actual}, not {expected}")]
    WrongType {
        /// The model name.
        model: String,
        /// The variable.
        name: String,
        /// Its declared type.
        actual: String,
        /// The type the call needs.
        expected: String,
    },
    /// `fmi2Instantiate` / `fmi3InstantiateCoSimulation` returned NULL.
    #[error("{instance}: {function} failed{reason}")]
    InstantiateFailed {
        /// The instance name.
        instance: String,
        /// The function called.
        function: &'static str,
        /// ": <last logged message>" or empty.
        reason: String,
    },
    /// An FMI function returned fmi2Error, fmi2Fatal (or another status the caller cannot accept;
    /// the status is named in the function's standard: `fmi3Error` for an `fmi3` function).
    #[error("{instance}: {function} returned {}{reason}", status_of(function, *status))]
    Call {
        /// The instance name.
        instance: String,
        /// The FMI function called.
        function: &'static str,
        /// Its status.
        status: Status,
        /// ": <last logged message>" or empty.
        reason: String,
    },
    /// The FMU is not usable for what is asked (e.g. model exchange only, wrong FMI version).
    #[error("{path}: {message}")]
    Unsupported {
        /// The FMU.
        path: PathBuf,
        /// Why, and what is supported.
        message: String,
    },
}

fn status_of(function: &str, status: Status) -> &'static str {
    let version = if function.starts_with("fmi3") {
        FmiVersion::Fmi3
    } else {
        FmiVersion::Fmi2
    };
    status.name_in(version)
}

fn plural(count: usize) -> String {
    if count == 1 {
        "1 violation".into()
    } else {
        format!("{count} violations")
    }
}

/// Details of [`FmiError::InvalidAttribute`].
#[derive(Debug, thiserror::Error)]
#[error(
    "{file}: line {line}: <{element}> attribute `{attribute}` = \"{value}\" is invalid (allowed: {allowed})"
)]
pub struct InvalidAttribute {
    /// The XML file.
    pub file: String,
    /// The element.
    pub element: String,
    /// 1-based line of the element.
    pub line: usize,
    /// The attribute.
    pub attribute: String,
    /// Its value as written.
    pub value: String,
    /// What would be accepted.
    pub allowed: String,
}
