//! SpinePlant FMU: the lumbar-spine plant core ([`fmu_plant`]) behind the FMI 2.0 co-simulation
//! interface of [`fmi_export`], model identifier `SpinePlant`.
//!
//! Inputs: `muscle.<Li_side>.activation` (1) and `load.<Li>.extra` (N). Outputs: `node.<Li>.x/.z/.theta`
//! and their rates, `muscle.<Li_side>.force/.length/.velocity`, `segment.<Li_Lj>.compression/.shear/
//! .moment/.follower_angle`. Parameters: every field of [`fmu_plant::PlantParams`], fixed, applied when
//! initialisation ends. See [`variables`] for the table and `documentation/_main.html` for the user's
//! view.

pub mod documentation;
pub mod model;
pub mod saved_state;
pub mod variables;

pub use model::SpinePlant;

fmi_export::export_fmi2!(SpinePlant);
