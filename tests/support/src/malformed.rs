//! The battery of malformed and hostile FMUs a loader must refuse: paths out of the archive
//! (zip-slip, absolute, backslashes, symbolic links), a library named from outside the archive,
//! broken zips, zip bombs in the description and in `resources/`, sizes that lie, bounds passed
//! (depth, attribute, token, entry, total, count), and descriptions that parse but break FMI 2.0
//! (NaN start, shared value references, ModelStructure index out of range), with the reason each
//! must be refused for. Built on the toy FMU (a real library) so that only the defect differs
//! from an FMU that loads.

use std::path::{Path, PathBuf};

use crate::raw_zip::{RawEntry, raw_zip, write_raw_zip};
use crate::{ToyUnits, toy_library, toy_model_description};

/// One malformed FMU and what its refusal must say.
#[derive(Debug, Clone)]
pub struct Case {
    /// Short name (the file stem of the archive).
    pub name: String,
    /// The archive (or, for a few, an unpacked FMU folder).
    pub path: PathBuf,
    /// A piece of the one-line error that says why it is refused.
    pub reason: String,
}

/// The names of the files the escaping entries of the battery would write: none may appear
/// anywhere after an attempt.
pub const ESCAPES: [&str; 4] = [
    "escaped-zip-slip.txt",
    "escaped-absolute.txt",
    "escaped-backslash.txt",
    "escaped-through-link.txt",
];

/// The file of the battery's folder that lists its cases ([`write_manifest`]).
const MANIFEST: &str = "cases.tsv";

/// Writes the list of `cases` into their folder `dir`, one tab-separated line per case, so that
/// another process can run them ([`read_manifest`]).
pub fn write_manifest(dir: &Path, cases: &[Case]) {
    let text: String = cases
        .iter()
        .map(|c| format!("{}\t{}\t{}\n", c.name, c.path.display(), c.reason))
        .collect();
    std::fs::write(dir.join(MANIFEST), text).expect("write the manifest");
}

/// The cases [`write_manifest`] listed in `dir`.
pub fn read_manifest(dir: &Path) -> Vec<Case> {
    let text = std::fs::read_to_string(dir.join(MANIFEST)).expect("read the manifest");
    text.lines()
        .map(|line| {
            let mut fields = line.splitn(3, '\t');
            let mut next = || fields.next().expect("three fields").to_string();
            Case {
                name: next(),
                path: PathBuf::from(next()),
                reason: next(),
            }
        })
        .collect()
}

/// The toy FMU's description.
fn description() -> String {
    toy_model_description("toy", &ToyUnits::default())
}

fn library() -> Vec<u8> {
    std::fs::read(toy_library(false)).expect("read the toy library")
}

/// The entries of an FMU that loads, with `md` as its description.
fn fmu_entries(md: &str) -> Vec<RawEntry> {
    vec![
        RawEntry::deflated("modelDescription.xml", md.as_bytes()),
        RawEntry::deflated("binaries/linux64/toy.so", &library()),
    ]
}

/// A deflate entry that declares `size` bytes behind `compressed` bytes of filler that is never
/// meant to be read (an archive whose central directory alone must make it refused).
fn declared(name: &str, size: u32, compressed: usize) -> RawEntry {
    RawEntry {
        data: vec![0; compressed],
        size,
        ..RawEntry::deflated(name, b"")
    }
}

fn with_vendor_annotation(md: &str, annotation: &str) -> String {
    md.replace(
        "  <ModelVariables>",
        &format!(
            "  <VendorAnnotations><Tool name=\"x\">{annotation}</Tool></VendorAnnotations>\n  <ModelVariables>"
        ),
    )
}

/// A valid toy FMU archive (the control: it loads).
pub fn valid(dir: &Path) -> PathBuf {
    let path = dir.join("valid.fmu");
    write_raw_zip(&path, &fmu_entries(&description()));
    path
}

/// Writes every malformed FMU into `dir` (an empty folder) and returns them with their reasons.
pub fn battery(dir: &Path) -> Vec<Case> {
    let md = description();
    let mut cases = Vec::new();
    // Paths out of the archive.
    let mut entries = fmu_entries(&md);
    entries.push(RawEntry::stored("../../escaped-zip-slip.txt", b"x"));
    add(
        &mut cases,
        dir,
        "zip-slip",
        entries,
        "would be extracted outside",
    );
    let mut entries = fmu_entries(&md);
    let absolute = dir.join("escaped-absolute.txt");
    entries.push(RawEntry::stored(&absolute.display().to_string(), b"x"));
    add(
        &mut cases,
        dir,
        "absolute-entry",
        entries,
        "would be extracted outside",
    );
    let mut entries = fmu_entries(&md);
    entries.push(RawEntry::stored("..\\..\\escaped-backslash.txt", b"x"));
    add(
        &mut cases,
        dir,
        "backslash-slip",
        entries,
        "would be extracted outside",
    );
    let mut entries = fmu_entries(&md);
    entries.push(RawEntry::symlink("resources/escaped-link", "/etc"));
    entries.push(RawEntry::stored(
        "resources/escaped-link/escaped-through-link.txt",
        b"x",
    ));
    add(&mut cases, dir, "symlink", entries, "is a symbolic link");

    // A library named from outside the archive.
    let outside = toy_library(false);
    let outside_stem = outside.with_extension("");
    let absolute_id = md.replace(
        "modelIdentifier=\"toy\"",
        &format!("modelIdentifier=\"{}\"", outside_stem.display()),
    );
    add(
        &mut cases,
        dir,
        "absolute-identifier",
        vec![RawEntry::deflated(
            "modelDescription.xml",
            absolute_id.as_bytes(),
        )],
        "attribute `modelIdentifier`",
    );
    let dotdot_id = md.replace("modelIdentifier=\"toy\"", "modelIdentifier=\"../toy\"");
    add(
        &mut cases,
        dir,
        "dotdot-identifier",
        vec![
            RawEntry::deflated("modelDescription.xml", dotdot_id.as_bytes()),
            RawEntry::stored("binaries/linux64/readme.txt", b"the platform folder exists"),
            RawEntry::deflated("binaries/toy.so", &library()),
        ],
        "attribute `modelIdentifier`",
    );
    let empty_id = md.replace("modelIdentifier=\"toy\"", "modelIdentifier=\"\"");
    add(
        &mut cases,
        dir,
        "empty-identifier",
        fmu_entries(&empty_id),
        "attribute `modelIdentifier`",
    );

    // Broken zips.
    std::fs::write(dir.join("not-a-zip.fmu"), "just text").expect("write");
    cases_push(&mut cases, dir, "not-a-zip", "not a zip archive");
    std::fs::write(dir.join("empty-file.fmu"), "").expect("write");
    cases_push(&mut cases, dir, "empty-file", "not a zip archive");
    let whole = raw_zip(&fmu_entries(&md));
    std::fs::write(dir.join("truncated.fmu"), &whole[..whole.len() / 2]).expect("write");
    cases_push(&mut cases, dir, "truncated", "not a zip archive");
    let mut entries = fmu_entries(&md);
    entries[0] = RawEntry {
        crc32: entries[0].crc32 ^ 1,
        ..RawEntry::stored("modelDescription.xml", md.as_bytes())
    };
    add(&mut cases, dir, "wrong-checksum", entries, "checksum");
    let mut entries = fmu_entries(&md);
    entries[0].size = 100;
    add(&mut cases, dir, "size-understated", entries, "declared");
    let mut entries = fmu_entries(&md);
    // The same path spelled another way (an identical name the zip reader itself would merge).
    entries.push(RawEntry::deflated("./modelDescription.xml", md.as_bytes()));
    add(
        &mut cases,
        dir,
        "duplicate-entry",
        entries,
        "two entries of that name",
    );
    add(
        &mut cases,
        dir,
        "no-description",
        vec![RawEntry::deflated("binaries/linux64/toy.so", &library())],
        "has no modelDescription.xml",
    );

    // Zip bombs and bounds.
    let (head, tail) = md.split_at(md.find("<ModelVariables>").expect("toy layout"));
    add(
        &mut cases,
        dir,
        "bomb-description",
        vec![
            RawEntry::padded(
                "modelDescription.xml",
                head.as_bytes(),
                b' ',
                1024,
                tail.as_bytes(),
            ),
            RawEntry::deflated("binaries/linux64/toy.so", &library()),
        ],
        "MAX_COMPRESSION_RATIO",
    );
    let mut entries = fmu_entries(&md);
    entries.push(RawEntry::zeros("resources/bomb.bin", 1024));
    add(
        &mut cases,
        dir,
        "bomb-resources",
        entries,
        "MAX_COMPRESSION_RATIO",
    );
    let marker = "description=\"";
    let (head, tail) = md.split_at(md.find("generationTool=").expect("toy layout"));
    let head = format!("{head}{marker}");
    let tail = format!("\" {tail}");
    add(
        &mut cases,
        dir,
        "huge-attribute",
        vec![
            RawEntry::padded(
                "modelDescription.xml",
                head.as_bytes(),
                b'x',
                100,
                tail.as_bytes(),
            ),
            RawEntry::deflated("binaries/linux64/toy.so", &library()),
        ],
        "MAX_COMPRESSION_RATIO",
    );
    // Stored, so that the ratio is 1: these reach the XML reader.
    let long_attribute = md.replacen(
        "generationTool=",
        &format!("description=\"{}\" generationTool=", "x".repeat(9 << 20)),
        1,
    );
    add(
        &mut cases,
        dir,
        "long-attribute",
        vec![
            RawEntry::stored("modelDescription.xml", long_attribute.as_bytes()),
            RawEntry::deflated("binaries/linux64/toy.so", &library()),
        ],
        "MAX_XML_ATTRIBUTE_BYTES",
    );
    let long_text = with_vendor_annotation(&md, &"t".repeat(20 << 20));
    add(
        &mut cases,
        dir,
        "long-text",
        vec![
            RawEntry::stored("modelDescription.xml", long_text.as_bytes()),
            RawEntry::deflated("binaries/linux64/toy.so", &library()),
        ],
        "MAX_XML_TOKEN_BYTES",
    );
    let depth = 200_000;
    let deep = with_vendor_annotation(
        &md,
        &format!("{}{}", "<a>".repeat(depth), "</a>".repeat(depth)),
    );
    let mut entries = fmu_entries(&deep);
    // Stored: deflated, it compresses 578:1 and the ratio bound refuses it first.
    entries[0] = RawEntry::stored("modelDescription.xml", deep.as_bytes());
    add(&mut cases, dir, "deep-xml", entries, "MAX_XML_DEPTH");
    let mut entries = fmu_entries(&md);
    entries[0] = declared("modelDescription.xml", 600 << 20, 4 << 20);
    add(
        &mut cases,
        dir,
        "oversized-description",
        entries,
        "MAX_MODEL_DESCRIPTION_BYTES",
    );
    let mut entries = fmu_entries(&md);
    entries.push(declared("resources/big.bin", 3 << 30, 16 << 20));
    add(
        &mut cases,
        dir,
        "oversized-entry",
        entries,
        "MAX_ENTRY_BYTES",
    );
    let mut entries = fmu_entries(&md);
    for i in 0..3 {
        entries.push(declared(
            &format!("resources/part{i}.bin"),
            3 << 29,
            8 << 20,
        ));
    }
    add(
        &mut cases,
        dir,
        "oversized-total",
        entries,
        "MAX_UNPACKED_BYTES",
    );
    let too_many = dir.join("too-many-entries.fmu");
    write_many_entries(&too_many, &md, 100_001);
    cases.push(Case {
        name: "too-many-entries".into(),
        path: too_many,
        reason: "MAX_ENTRIES".into(),
    });

    // XML that is not well formed.
    let broken = md.replace("</ModelVariables>", "");
    add(
        &mut cases,
        dir,
        "syntax",
        fmu_entries(&broken),
        "XML syntax error",
    );
    let laughs = md.replacen(
        "<fmiModelDescription",
        "<!DOCTYPE fmiModelDescription [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\"><!ENTITY c \"&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;\">]>\n<fmiModelDescription description=\"&c;\"",
        1,
    );
    add(
        &mut cases,
        dir,
        "entity-expansion",
        fmu_entries(&laughs),
        "XML syntax error",
    );
    let mut not_utf8 = md.clone().into_bytes();
    let at = md.find("modelName=\"Toy\"").expect("toy layout") + "modelName=\"".len();
    not_utf8[at] = 0xFF;
    add(
        &mut cases,
        dir,
        "not-utf8",
        vec![
            RawEntry::deflated("modelDescription.xml", &not_utf8),
            RawEntry::deflated("binaries/linux64/toy.so", &library()),
        ],
        "XML syntax error",
    );

    // Well-formed descriptions that break FMI 2.0.
    let nan = md.replace(
        "name=\"k\" valueReference=\"2\" causality=\"parameter\" variability=\"tunable\"><Real start=\"1\"/>",
        "name=\"k\" valueReference=\"2\" causality=\"parameter\" variability=\"tunable\"><Real start=\"NaN\"/>",
    );
    add(
        &mut cases,
        dir,
        "nan-start",
        fmu_entries(&nan),
        "variable `k` (line 13): start = NaN",
    );
    let shared = md.replace(
        "name=\"y\" valueReference=\"1\"",
        "name=\"y\" valueReference=\"0\"",
    );
    add(
        &mut cases,
        dir,
        "shared-value-reference",
        fmu_entries(&shared),
        "variables `u` (input) and `y` (output) share Real value reference 0",
    );
    let out_of_range = md.replace("<Unknown index=\"7\"/>", "<Unknown index=\"99\"/>");
    add(
        &mut cases,
        dir,
        "structure-index-out-of-range",
        fmu_entries(&out_of_range),
        "index 99 is not the index of a variable (allowed: 1 to 9)",
    );
    let v1 = md.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"");
    add(
        &mut cases,
        dir,
        "fmi1",
        fmu_entries(&v1),
        "attribute `fmiVersion` = \"1.0\" is invalid (allowed: 2.0, 3.0)",
    );
    // An FMI 2.0 description that only claims 3.0: read as FMI 3.0, it misses what 3.0 needs.
    let v3 = md.replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
    add(
        &mut cases,
        dir,
        "fmi3-claimed",
        fmu_entries(&v3),
        "<fmiModelDescription> has no required attribute `instantiationToken`",
    );
    // FMI 3.0 descriptions meet the same guards.
    let md3 = crate::toy3_model_description("toy3", &crate::ToyUnits::default());
    let fmi3_entries = |md: &str| {
        vec![
            RawEntry::deflated("modelDescription.xml", md.as_bytes()),
            RawEntry::deflated(
                "binaries/x86_64-linux/toy3.so",
                &std::fs::read(crate::toy3_library()).expect("read library"),
            ),
        ]
    };
    let absolute3 = md3.replace(
        "modelIdentifier=\"toy3\"",
        &format!("modelIdentifier=\"{}\"", outside_stem.display()),
    );
    add(
        &mut cases,
        dir,
        "fmi3-absolute-identifier",
        fmi3_entries(&absolute3),
        "<CoSimulation> attribute `modelIdentifier`",
    );
    let shared3 = md3.replace(
        "name=\"y\" valueReference=\"1\"",
        "name=\"y\" valueReference=\"0\"",
    );
    add(
        &mut cases,
        dir,
        "fmi3-shared-value-reference",
        fmi3_entries(&shared3),
        "variables `u` (input) and `y` (output) share value reference 0: FMI 3.0 value references are unique",
    );
    let nested3 = md3.replace(
        "  <ModelVariables>",
        &format!(
            "  <Annotations>{}{}</Annotations>\n  <ModelVariables>",
            "<a>".repeat(100_000),
            "</a>".repeat(100_000)
        ),
    );
    add(
        &mut cases,
        dir,
        "fmi3-deep-nesting",
        fmi3_entries(&nested3),
        "elements are nested more than 256 deep (MAX_XML_DEPTH)",
    );

    // An unpacked FMU whose binary is a link to a library outside it.
    let folder = dir.join("linked-binary");
    std::fs::create_dir_all(folder.join("binaries/linux64")).expect("folder");
    std::fs::write(folder.join("modelDescription.xml"), &md).expect("write");
    std::os::unix::fs::symlink(&outside, folder.join("binaries/linux64/toy.so")).expect("link");
    cases.push(Case {
        name: "linked-binary".into(),
        path: folder,
        reason: "outside the FMU".into(),
    });
    cases
}

fn add(
    cases: &mut Vec<Case>,
    dir: &Path,
    name: &'static str,
    entries: Vec<RawEntry>,
    reason: &'static str,
) {
    let path = dir.join(format!("{name}.fmu"));
    write_raw_zip(&path, &entries);
    cases.push(Case {
        name: name.into(),
        path,
        reason: reason.into(),
    });
}

fn cases_push(cases: &mut Vec<Case>, dir: &Path, name: &'static str, reason: &'static str) {
    cases.push(Case {
        name: name.into(),
        path: dir.join(format!("{name}.fmu")),
        reason: reason.into(),
    });
}

/// An FMU with `count` entries in all (the description, the binary and empty files); zip64, since
/// the plain end record counts at most 65 535.
fn write_many_entries(path: &Path, md: &str, count: usize) {
    use std::io::Write;
    let file = std::fs::File::create(path).expect("create zip");
    let mut zip = zip::ZipWriter::new(std::io::BufWriter::new(file));
    let deflated = zip::write::SimpleFileOptions::default();
    let stored = deflated.compression_method(zip::CompressionMethod::Stored);
    zip.start_file("modelDescription.xml", deflated)
        .expect("zip entry");
    zip.write_all(md.as_bytes()).expect("zip write");
    zip.start_file("binaries/linux64/toy.so", deflated)
        .expect("zip entry");
    zip.write_all(&library()).expect("zip write");
    for i in 2..count {
        zip.start_file(format!("resources/{i}"), stored)
            .expect("zip entry");
    }
    zip.finish().expect("zip finish");
}

/// SplitMix64: the mutations' random numbers, reproducible from the seed alone.
struct Mix(u64);

impl Mix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// A random entry name: empty, dots, separators, control characters, very long, non-ASCII.
fn random_name(mix: &mut Mix) -> String {
    let pieces = [
        "",
        ".",
        "..",
        "/",
        "\\",
        "resources",
        "binaries",
        "linux64",
        "toy.so",
        "a",
        "\u{7f}",
        "\u{1}",
        "ü",
        "\u{202e}",
        "modelDescription.xml",
        "C:",
        "~",
        " ",
    ];
    let mut name: String = (0..1 + mix.below(6))
        .map(|_| pieces[mix.below(pieces.len())])
        .collect::<Vec<_>>()
        .join(if mix.below(2) == 0 { "/" } else { "" });
    if mix.below(8) == 0 {
        name.push_str(&"x".repeat(1 + mix.below(5000)));
    }
    name
}

/// `count` randomly mutated copies of the valid toy FMU in `dir`, from `seed`: the archive
/// truncated or with bits flipped, the description with bytes flipped, XML nested to a random
/// depth, attributes of random length or many extra variables, entries with random names, and
/// entries whose declared sizes lie. Each either loads (a mutation may leave it valid) or must be
/// refused cleanly.
pub fn mutated(dir: &Path, seed: u64, count: usize) -> Vec<Case> {
    let md = description();
    let valid = raw_zip(&fmu_entries(&md));
    let mut mix = Mix(seed);
    let mut cases = Vec::new();
    for k in 0..count {
        let kind = mix.below(8);
        let (what, bytes) = match kind {
            0 => {
                let at = mix.below(valid.len());
                (format!("truncated-at-{at}"), valid[..at].to_vec())
            }
            1 => {
                let mut b = valid.clone();
                let flips = 1 + mix.below(8);
                for _ in 0..flips {
                    let bit = mix.below(b.len() * 8);
                    b[bit / 8] ^= 1 << (bit % 8);
                }
                (format!("archive-{flips}-bit-flips"), b)
            }
            2 => {
                let mut text = md.clone().into_bytes();
                let flips = 1 + mix.below(6);
                for _ in 0..flips {
                    let at = mix.below(text.len());
                    text[at] ^= 1 << mix.below(8);
                }
                let mut entries = fmu_entries("");
                entries[0] = RawEntry::deflated("modelDescription.xml", &text);
                (format!("description-{flips}-bit-flips"), raw_zip(&entries))
            }
            3 => {
                let depth = 1 + mix.below(300_000);
                let deep = with_vendor_annotation(
                    &md,
                    &format!("{}{}", "<a>".repeat(depth), "</a>".repeat(depth)),
                );
                (format!("depth-{depth}"), raw_zip(&fmu_entries(&deep)))
            }
            4 => {
                let len = mix.below(2_000_000);
                let long = with_vendor_annotation(&md, &format!("<a b=\"{}\"/>", "y".repeat(len)));
                (
                    format!("attribute-{len}-bytes"),
                    raw_zip(&fmu_entries(&long)),
                )
            }
            5 => {
                let n = mix.below(20_000);
                let extra: String = (0..n)
                    .map(|i| {
                        format!(
                            "<ScalarVariable name=\"extra{i}\" valueReference=\"{}\" causality=\"local\"><Real/></ScalarVariable>\n",
                            1000 + i
                        )
                    })
                    .collect();
                let many = md.replacen(
                    "  </ModelVariables>",
                    &format!("{extra}  </ModelVariables>"),
                    1,
                );
                (format!("variables-{n}-extra"), raw_zip(&fmu_entries(&many)))
            }
            6 => {
                let mut entries = fmu_entries(&md);
                let names = 1 + mix.below(4);
                for _ in 0..names {
                    let name = random_name(&mut mix);
                    entries.push(RawEntry::stored(&name, b"x"));
                }
                (format!("{names}-random-entry-names"), raw_zip(&entries))
            }
            _ => {
                let mut entries = fmu_entries(&md);
                let which = mix.below(entries.len());
                let size = mix.next() as u32;
                entries[which].size = size;
                (
                    format!("entry-{which}-declares-{size}-bytes"),
                    raw_zip(&entries),
                )
            }
        };
        let name = format!("mutation-{k:03}-{what}");
        let path = dir.join(format!("{name}.fmu"));
        std::fs::write(&path, bytes).expect("write a mutated FMU");
        cases.push(Case {
            name,
            path,
            reason: String::new(),
        });
    }
    cases
}
