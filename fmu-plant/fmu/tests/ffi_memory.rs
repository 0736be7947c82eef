//! 10 000 instantiate/free cycles (and 1000 FMU-state cycles) do not grow the process's resident
//! memory. Alone in its test binary, so no other test allocates in the process meanwhile.

mod support;

use support::*;

/// Case 3 loads.
fn case_params(i: &Instance) {
    let p = fmu_plant::PlantParams::case(3).unwrap();
    let names = [
        "load.L1.P",
        "load.L2.P",
        "load.L3.P",
        "load.L4.P",
        "load.L5.P",
        "muscle.origin_distance",
    ];
    let mut values = p.loads_n.to_vec();
    values.push(p.origin_distance_mm);
    assert_eq!(i.set_reals(&names, &values), OK);
}

fn initialised() -> Instance {
    let i = instantiate();
    assert_eq!(i.setup(0.0), OK);
    case_params(&i);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), OK, "{:?}", i.messages());
    i
}

/// Resident set size in pages (/proc/self/statm, second field).
fn resident_pages() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    statm
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .expect("resident pages")
}

#[test]
fn ten_thousand_instantiate_free_cycles_do_not_grow_memory() {
    let cycle = || drop(instantiate());
    for _ in 0..200 {
        cycle(); // warm up allocator pools and the once-built description
    }
    let before = resident_pages();
    for _ in 0..10_000 {
        cycle();
    }
    let after = resident_pages();
    eprintln!("instantiate/free x 10000: resident pages {before} -> {after}");
    // One instance with its log and callbacks is ~1 KiB; a leak of it per cycle would add ~10 MB
    // (2500 pages of 4 KiB). 256 pages (1 MiB) leaves room for allocator noise.
    assert!(
        after <= before + 256,
        "resident pages grew from {before} to {after}"
    );

    // The same for FMU states and their serialisation on an initialised instance.
    let i = initialised();
    let states = || {
        let s = i.get_state();
        let b = i.serialize(s);
        let (st, d) = i.deserialize(&b);
        assert_eq!(st, OK);
        i.free_state(d);
        i.free_state(s);
    };
    for _ in 0..50 {
        states();
    }
    let before = resident_pages();
    for _ in 0..1000 {
        states();
    }
    let after = resident_pages();
    eprintln!("FMU-state cycles x 1000: resident pages {before} -> {after}");
    // A state is ~10 KiB (two copies of the plant state plus the JSON); leaking them would add ~20 MB.
    assert!(
        after <= before + 256,
        "resident pages grew from {before} to {after} over FMU-state cycles"
    );
}
