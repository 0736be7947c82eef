//! Test support shared by the controller FMUs' tests: load the built cdylib with libloading, as an
//! importer does, and drive it through the raw FMI 2.0 functions.
#![allow(dead_code)]

use fmi_export::abi::*;
use libloading::Library;
use std::ffi::{CString, c_void};
use std::path::PathBuf;

/// fmi2OK .. fmi2Pending.
pub const OK: fmi2Status = 0;
/// fmi2Warning.
pub const WARNING: fmi2Status = 1;
/// fmi2Discard.
pub const DISCARD: fmi2Status = 2;
/// fmi2Error.
pub const ERROR: fmi2Status = 3;

/// The FMI functions of one loaded FMU library.
pub struct Fmu {
    _lib: Library,
    pub instantiate: fmi2InstantiateFn,
    pub free_instance: fmi2FreeInstanceFn,
    pub setup_experiment: fmi2SetupExperimentFn,
    pub enter_initialization_mode: fmi2ComponentFn,
    pub exit_initialization_mode: fmi2ComponentFn,
    pub terminate: fmi2ComponentFn,
    pub reset: fmi2ComponentFn,
    pub get_real: fmi2GetRealFn,
    pub set_real: fmi2SetRealFn,
    pub get_integer: fmi2GetIntegerFn,
    pub set_integer: fmi2SetIntegerFn,
    pub do_step: fmi2DoStepFn,
    pub get_fmu_state: fmi2GetFMUstateFn,
    pub set_fmu_state: fmi2SetFMUstateFn,
    pub free_fmu_state: fmi2FreeFMUstateFn,
    pub serialized_fmu_state_size: fmi2SerializedFMUstateSizeFn,
    pub serialize_fmu_state: fmi2SerializeFMUstateFn,
    pub deserialize_fmu_state: fmi2DeSerializeFMUstateFn,
}

/// The cdylib `lib<crate_name>.so` that cargo built next to this test executable.
pub fn library_path(crate_name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("test executable path");
    let deps = exe.parent().expect("deps folder");
    let file = format!("lib{crate_name}.so");
    [
        deps.join(&file),
        deps.parent().expect("profile folder").join(&file),
    ]
    .into_iter()
    .find(|p| p.exists())
    .unwrap_or_else(|| panic!("{file} not found next to {}", exe.display()))
}

impl Fmu {
    /// Loads the cdylib of crate `crate_name` (underscored) and binds the functions the tests use.
    pub fn load(crate_name: &str) -> Fmu {
        let path = library_path(crate_name);
        // SAFETY: loading our own cdylib, whose initialisers are Rust's (no global constructors of ours).
        let lib = unsafe { Library::new(&path) }
            .unwrap_or_else(|e| panic!("load {}: {e}", path.display()));
        macro_rules! sym {
            ($name:literal) => {
                // SAFETY: the symbol has exactly this type (the export macro binds it to the abi type).
                *unsafe { lib.get(concat!($name, "\0").as_bytes()) }.expect($name)
            };
        }
        Fmu {
            instantiate: sym!("fmi2Instantiate"),
            free_instance: sym!("fmi2FreeInstance"),
            setup_experiment: sym!("fmi2SetupExperiment"),
            enter_initialization_mode: sym!("fmi2EnterInitializationMode"),
            exit_initialization_mode: sym!("fmi2ExitInitializationMode"),
            terminate: sym!("fmi2Terminate"),
            reset: sym!("fmi2Reset"),
            get_real: sym!("fmi2GetReal"),
            set_real: sym!("fmi2SetReal"),
            get_integer: sym!("fmi2GetInteger"),
            set_integer: sym!("fmi2SetInteger"),
            do_step: sym!("fmi2DoStep"),
            get_fmu_state: sym!("fmi2GetFMUstate"),
            set_fmu_state: sym!("fmi2SetFMUstate"),
            free_fmu_state: sym!("fmi2FreeFMUstate"),
            serialized_fmu_state_size: sym!("fmi2SerializedFMUstateSize"),
            serialize_fmu_state: sym!("fmi2SerializeFMUstate"),
            deserialize_fmu_state: sym!("fmi2DeSerializeFMUstate"),
            _lib: lib,
        }
    }

    /// `fmi2Instantiate` as co-simulation with GUID `guid`, no logger; None if it returned NULL.
    pub fn instantiate_cs(
        &self,
        name: &str,
        guid: &str,
        fmu_type: fmi2Type,
    ) -> Option<Instance<'_>> {
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let callbacks = fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: std::ptr::null_mut(),
        };
        // SAFETY: valid NUL-terminated strings and callbacks for the duration of the call.
        let c = unsafe {
            (self.instantiate)(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
                0,
            )
        };
        (!c.is_null()).then_some(Instance { fmu: self, c })
    }
}

/// One instance; freed on drop.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub c: fmi2Component,
}

// SAFETY: the export layer supports driving an instance from any thread (one thread at a time).
unsafe impl Send for Instance<'_> {}

impl Instance<'_> {
    /// SetupExperiment(start 0), Enter- and ExitInitializationMode; the three statuses.
    pub fn initialise(&self) -> [fmi2Status; 3] {
        // SAFETY: `c` is a live instance of `fmu`.
        unsafe {
            [
                (self.fmu.setup_experiment)(self.c, 0, 0.0, 0.0, 0, 0.0),
                (self.fmu.enter_initialization_mode)(self.c),
                (self.fmu.exit_initialization_mode)(self.c),
            ]
        }
    }

    /// fmi2SetReal of one variable.
    pub fn set_real(&self, vr: u32, value: f64) -> fmi2Status {
        // SAFETY: one value reference and one value.
        unsafe { (self.fmu.set_real)(self.c, &vr, 1, &value) }
    }

    /// fmi2SetInteger of one variable.
    pub fn set_integer(&self, vr: u32, value: i32) -> fmi2Status {
        // SAFETY: one value reference and one value.
        unsafe { (self.fmu.set_integer)(self.c, &vr, 1, &value) }
    }

    /// fmi2GetReal of several variables.
    pub fn get_reals(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of equal length.
        let s = unsafe { (self.fmu.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// fmi2DoStep.
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { (self.fmu.do_step)(self.c, t, h, 1) }
    }

    /// fmi2Reset.
    pub fn reset(&self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { (self.fmu.reset)(self.c) }
    }

    /// fmi2Terminate.
    pub fn terminate(&self) -> fmi2Status {
        // SAFETY: live instance.
        unsafe { (self.fmu.terminate)(self.c) }
    }

    /// fmi2GetFMUstate into a fresh state.
    pub fn get_state(&self) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: out-pointer to a NULL state: the FMU allocates a new one.
        let status = unsafe { (self.fmu.get_fmu_state)(self.c, &mut s) };
        (status, s)
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        // SAFETY: a state of this FMU.
        unsafe { (self.fmu.set_fmu_state)(self.c, s) }
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&self, mut s: fmi2FMUstate) -> fmi2Status {
        // SAFETY: a state of this FMU.
        unsafe { (self.fmu.free_fmu_state)(self.c, &mut s) }
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize(&self, s: fmi2FMUstate) -> (fmi2Status, Vec<u8>) {
        let mut size = 0usize;
        // SAFETY: a state of this FMU and an out-pointer.
        let st = unsafe { (self.fmu.serialized_fmu_state_size)(self.c, s, &mut size) };
        if st != OK {
            return (st, Vec::new());
        }
        let mut bytes = vec![0u8; size];
        // SAFETY: buffer of the announced size.
        let st =
            unsafe { (self.fmu.serialize_fmu_state)(self.c, s, bytes.as_mut_ptr().cast(), size) };
        (st, bytes)
    }

    /// fmi2DeSerializeFMUstate into a fresh state.
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: buffer and out-pointer valid for the call.
        let st = unsafe {
            (self.fmu.deserialize_fmu_state)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
        };
        (st, s)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: freed exactly once.
        unsafe { (self.fmu.free_instance)(self.c) }
    }
}

/// fmi2CoSimulation.
pub const CO_SIMULATION: fmi2Type = 1;
/// fmi2ModelExchange.
pub const MODEL_EXCHANGE: fmi2Type = 0;

/// A null component pointer, for the bad-call tests.
pub fn null_component() -> *mut c_void {
    std::ptr::null_mut()
}
