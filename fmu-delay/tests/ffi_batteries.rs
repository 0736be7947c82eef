//! The FFI test kit's batteries on the built TransportDelay library: bad calls and illegal sequences,
//! NaN and infinite values, instances in threads, FMU-state round trips (the history included), the
//! exported symbols.

use fmi_testkit::battery::Scenario;

/// 300 steps of 1 ms with every input oscillating by up to 0.6 around 0, and a 2.5 ms delay (so
/// the output changes within the run and the saved states hold a history).
fn scenario() -> Scenario {
    let delay = fmu().vr("delay");
    Scenario::around_start(fmu(), 1e-3, 300, vec![(delay, 2.5e-3)], |_| 0.6)
}

fmi_testkit::ffi_batteries!(
    "transport_delay_fmu",
    transport_delay_fmu::TransportDelay,
    scenario()
);
