//! The FFI test kit's batteries on the built FMI 3.0 TransportDelay library, through the kit's FMI 3.0
//! binding: illegal call sequences, NaN and infinite values, absurd steps, instances in threads,
//! FMU-state round trips (the history included), a state restored in another process; the scenario
//! of the FMI 2.0 crate's batteries.

use fmi_testkit::Importer;
use fmi_testkit::battery::Scenario;

/// 300 steps of 1 ms with every input oscillating by up to 0.6 around 0, and a 2.5 ms delay (so
/// the output changes within the run and the saved states hold a history).
fn scenario() -> Scenario {
    let delay = fmu().layout().vr("delay");
    Scenario::around_start(fmu(), 1e-3, 300, vec![(delay, 2.5e-3)], |_| 0.6)
}

fmi_testkit::ffi_batteries3!(
    "transport_delay_fmu3",
    transport_delay_fmu3::TransportDelay,
    scenario()
);
