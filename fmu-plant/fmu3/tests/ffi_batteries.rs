//! The FFI test kit's batteries on the built FMI 3.0 SpinePlant library, through the kit's FMI 3.0
//! binding: illegal call sequences, NaN and infinite values, absurd steps, instances in threads,
//! FMU-state round trips, a state restored in another process; the scenario of the FMI 2.0 crate's
//! batteries.

#[path = "../../fmu/tests/common/mod.rs"]
mod common;

fmi_testkit::ffi_batteries3!(
    "spine_plant_fmu3",
    spine_plant_fmu3::SpinePlant,
    common::scenario(fmu(), 15)
);
