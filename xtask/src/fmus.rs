//! The one table of the FMUs this repository ships, and what packaging each needs.

use std::path::PathBuf;

use crate::workspace;

/// One FMU of the table: where its code, description and documentation live.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FmuSpec {
    /// The FMI model identifier, also the archive name (`dist/<id>.fmu`) and the binary's stem.
    pub id: &'static str,
    /// The cargo package of the cdylib.
    pub package: &'static str,
    /// The file name cargo gives the built library (`lib<package with _>.so`).
    pub lib_file: &'static str,
    /// The crate directory, relative to the repository root (holds `documentation/`).
    pub crate_dir: &'static str,
    /// The FMI 3.0 cdylib of the same model (`dist/fmi3/<id>.fmu`), if it has one.
    pub fmi3: Option<Fmi3Build>,
}

/// The FMI 3.0 build of an FMU: its own cdylib crate over the same model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Fmi3Build {
    /// The cargo package of the FMI 3.0 cdylib.
    pub package: &'static str,
    /// The file name cargo gives the built library.
    pub lib_file: &'static str,
    /// The crate directory, relative to the repository root.
    pub crate_dir: &'static str,
}

/// Every FMU packaged by `cargo xtask dist`, in packaging order.
pub const FMUS: &[FmuSpec] = &[
    FmuSpec {
        id: "SpinePlant",
        package: "spine-plant-fmu",
        lib_file: "libspine_plant_fmu.so",
        crate_dir: "fmu-plant/fmu",
        fmi3: Some(Fmi3Build {
            package: "spine-plant-fmu3",
            lib_file: "libspine_plant_fmu3.so",
            crate_dir: "fmu-plant/fmu3",
        }),
    },
    FmuSpec {
        id: "NeuroFuzzyController",
        package: "neuro-fuzzy-controller-fmu",
        lib_file: "libneuro_fuzzy_controller_fmu.so",
        crate_dir: "fmu-controller/fmu",
        fmi3: Some(Fmi3Build {
            package: "neuro-fuzzy-controller-fmu3",
            lib_file: "libneuro_fuzzy_controller_fmu3.so",
            crate_dir: "fmu-controller/fmu3",
        }),
    },
    FmuSpec {
        id: "PidController",
        package: "pid-controller-fmu",
        lib_file: "libpid_controller_fmu.so",
        crate_dir: "fmu-pid",
        fmi3: Some(Fmi3Build {
            package: "pid-controller-fmu3",
            lib_file: "libpid_controller_fmu3.so",
            crate_dir: "fmu-pid/fmu3",
        }),
    },
    FmuSpec {
        id: "TransportDelay",
        package: "transport-delay-fmu",
        lib_file: "libtransport_delay_fmu.so",
        crate_dir: "fmu-delay",
        fmi3: Some(Fmi3Build {
            package: "transport-delay-fmu3",
            lib_file: "libtransport_delay_fmu3.so",
            crate_dir: "fmu-delay/fmu3",
        }),
    },
];

impl FmuSpec {
    /// The checked-in, generated `modelDescription/<id>/modelDescription.xml`.
    pub fn model_description(&self) -> PathBuf {
        workspace::root()
            .join("modelDescription")
            .join(self.id)
            .join("modelDescription.xml")
    }

    /// The checked-in, generated FMI 3.0 `modelDescription/<id>/fmi3/modelDescription.xml`.
    pub fn model_description3(&self) -> PathBuf {
        workspace::root()
            .join("modelDescription")
            .join(self.id)
            .join("fmi3")
            .join("modelDescription.xml")
    }

    /// The `<crate_dir>/documentation/` directory, copied whole into the archive.
    pub fn documentation_dir(&self) -> PathBuf {
        workspace::root().join(self.crate_dir).join("documentation")
    }

    /// The documentation's entry page, which FMI 2.0 names `documentation/_main.html`.
    pub fn documentation_main(&self) -> PathBuf {
        self.documentation_dir().join("_main.html")
    }

    /// The inputs of packaging that do not exist (empty when the FMU can be packaged), as paths
    /// relative to the repository root.
    pub fn missing_inputs(&self) -> Vec<String> {
        [self.model_description(), self.documentation_main()]
            .into_iter()
            .chain(self.fmi3.map(|_| self.model_description3()))
            .filter(|path| !path.is_file())
            .map(|path| workspace::display(&path))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lib file name must be the one cargo derives from the package name, and the crate
    /// directory's manifest must name that package and build a cdylib.
    #[test]
    fn table_matches_the_workspace_manifests() {
        let builds = FMUS.iter().flat_map(|fmu| {
            std::iter::once((fmu.id, fmu.package, fmu.lib_file, fmu.crate_dir)).chain(
                fmu.fmi3
                    .map(|b| (fmu.id, b.package, b.lib_file, b.crate_dir)),
            )
        });
        for (id, package, lib_file, crate_dir) in builds {
            let expected = format!("lib{}.so", package.replace('-', "_"));
            assert_eq!(lib_file, expected, "lib file of {id}");
            let manifest_path = workspace::root().join(crate_dir).join("Cargo.toml");
            let manifest = std::fs::read_to_string(&manifest_path)
                .unwrap_or_else(|e| panic!("{}: {e}", manifest_path.display()));
            assert!(
                manifest.contains(&format!("name = \"{package}\"")),
                "{} does not declare package {package}",
                manifest_path.display(),
            );
            assert!(
                manifest.contains("\"cdylib\""),
                "{} does not build a cdylib",
                manifest_path.display()
            );
        }
    }

    #[test]
    fn identifiers_and_packages_are_unique() {
        for (i, a) in FMUS.iter().enumerate() {
            for b in &FMUS[i + 1..] {
                assert_ne!(a.id, b.id);
                assert_ne!(a.package, b.package);
            }
        }
    }
}
