//! The FFI test kit's batteries on the built FMI 3.0 PidController library, through the kit's FMI 3.0
//! binding: illegal call sequences, NaN and infinite values, absurd steps, instances in threads,
//! FMU-state round trips, a state restored in another process; the scenario of the FMI 2.0 crate's
//! batteries.

use fmi_testkit::battery::Scenario;

/// 300 steps of 1 ms with every node oscillating around its Table 2 target by up to 0.6 mm (and its
/// rate by up to 4.2 mm/s, the rate of that oscillation), which keeps every controller busy.
fn scenario() -> Scenario {
    let amplitude = |v: &fmi_testkit::layout::Variable| {
        if v.name.ends_with(".z_dot") { 4.2 } else { 0.6 }
    };
    Scenario::around_start(fmu(), 1e-3, 300, vec![], amplitude)
}

fmi_testkit::ffi_batteries3!(
    "pid_controller_fmu3",
    pid_controller_fmu3::PidControllerFmu,
    scenario()
);
