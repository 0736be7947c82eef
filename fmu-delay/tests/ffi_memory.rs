//! The FFI test kit's memory battery on the built TransportDelay library, alone in its test binary so
//! that no other test allocates meanwhile.

use fmi_testkit::Fmu;
use fmi_testkit::battery::{self, Scenario};
use transport_delay_fmu::TransportDelay;

#[test]
fn memory_stays_flat_over_many_instances_and_states() {
    let fmu = Fmu::load::<TransportDelay>("transport_delay_fmu");
    let scenario = Scenario::around_start(&fmu, 1e-3, 2, vec![], |_| 0.1);
    battery::memory_stays_flat(&fmu, &scenario);
}
