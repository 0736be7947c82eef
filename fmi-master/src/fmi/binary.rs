//! The FMU's shared library: the FMI 2.0 and FMI 3.0 C types and the co-simulation functions,
//! resolved once at load time with libloading: every function FMI 2.0 requires, and of FMI 3.0
//! every function this master calls (see [`Functions3`]).

use std::ffi::{c_char, c_int, c_uint, c_void};
use std::path::{Path, PathBuf};

use super::{FmiError, FmiVersion};

/// `fmi2Component`: the FMU's instance handle.
pub type Component = *mut c_void;
/// `fmi2FMUstate`: an opaque saved state.
pub type FmuStatePtr = *mut c_void;
/// `fmi2ValueReference`.
pub type ValueReference = c_uint;
/// `fmi2Boolean` (0 or 1).
pub type Fmi2Boolean = c_int;
/// `fmi2Status` as returned over the C boundary.
pub type RawStatus = c_int;

/// `fmi2CallbackLogger`: variadic, printf-style.
pub type LoggerFn =
    unsafe extern "C" fn(*mut c_void, *const c_char, RawStatus, *const c_char, *const c_char, ...);

/// `fmi2CallbackFunctions`, passed to fmi2Instantiate.
#[repr(C)]
pub struct CallbackFunctions {
    /// Receives the FMU's log messages.
    pub logger: Option<LoggerFn>,
    /// calloc-like allocator.
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// free-like deallocator.
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// Asynchronous step completion (unused: NULL).
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, RawStatus)>,
    /// Passed back as the first argument of `logger`.
    pub component_environment: *mut c_void,
}

/// `fmi3Instance`: the FMU's instance handle.
pub type Instance3 = *mut c_void;
/// `fmi3Status` as returned over the C boundary.
pub type RawStatus3 = c_int;

/// `fmi3LogMessageCallback` (not variadic: the message comes formatted).
pub type LogMessage3Fn =
    unsafe extern "C" fn(*mut c_void, RawStatus3, *const c_char, *const c_char);

/// `fmi3IntermediateUpdateCallback` (this master passes NULL).
pub type IntermediateUpdate3Fn =
    unsafe extern "C" fn(*mut c_void, f64, bool, bool, bool, bool, *mut bool, *mut f64);

// fmi3GetBoolean writes C `bool`s; they are read as bytes (any non-zero byte is true), so that
// a value other than 0 or 1 written by an FMU never becomes an invalid Rust `bool`.
macro_rules! fmi_functions {
    ($(#[$doc:meta])* $name:ident, $header:literal {
        $($field:ident : $symbol:literal => fn($($arg:ty),*) $(-> $ret:ty)?;)*
    }) => {
        $(#[$doc])*
        #[allow(missing_docs)]
        pub struct $name {
            $(pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl $name {
            /// Names of all functions that are resolved.
            pub const SYMBOLS: &'static [&'static str] = &[$($symbol),*];

            fn resolve(library: &libloading::Library, path: &Path) -> Result<$name, FmiError> {
                Ok($name {
                    $($field: {
                        // SAFETY: the type is that of the official header for this symbol.
                        let symbol = unsafe {
                            library.get::<unsafe extern "C" fn($($arg),*) $(-> $ret)?>($symbol)
                        }
                        .map_err(|_| FmiError::MissingSymbol {
                            path: path.to_path_buf(),
                            standard: $header,
                            symbol: $symbol.to_string(),
                        })?;
                        *symbol
                    },)*
                })
            }
        }
    };
}

fmi_functions! {
    /// Every function of the FMI 2.0 common and co-simulation API, as raw pointers into the
    /// loaded library (valid while the [`Library`] that holds them is alive).
    Functions, "FMI 2.0" {
    get_types_platform: "fmi2GetTypesPlatform" => fn() -> *const c_char;
    get_version: "fmi2GetVersion" => fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging" => fn(Component, Fmi2Boolean, usize, *const *const c_char) -> RawStatus;
    instantiate: "fmi2Instantiate" => fn(*const c_char, c_int, *const c_char, *const c_char, *const CallbackFunctions, Fmi2Boolean, Fmi2Boolean) -> Component;
    free_instance: "fmi2FreeInstance" => fn(Component);
    setup_experiment: "fmi2SetupExperiment" => fn(Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> RawStatus;
    enter_initialization_mode: "fmi2EnterInitializationMode" => fn(Component) -> RawStatus;
    exit_initialization_mode: "fmi2ExitInitializationMode" => fn(Component) -> RawStatus;
    terminate: "fmi2Terminate" => fn(Component) -> RawStatus;
    reset: "fmi2Reset" => fn(Component) -> RawStatus;
    get_real: "fmi2GetReal" => fn(Component, *const ValueReference, usize, *mut f64) -> RawStatus;
    get_integer: "fmi2GetInteger" => fn(Component, *const ValueReference, usize, *mut c_int) -> RawStatus;
    get_boolean: "fmi2GetBoolean" => fn(Component, *const ValueReference, usize, *mut Fmi2Boolean) -> RawStatus;
    get_string: "fmi2GetString" => fn(Component, *const ValueReference, usize, *mut *const c_char) -> RawStatus;
    set_real: "fmi2SetReal" => fn(Component, *const ValueReference, usize, *const f64) -> RawStatus;
    set_integer: "fmi2SetInteger" => fn(Component, *const ValueReference, usize, *const c_int) -> RawStatus;
    set_boolean: "fmi2SetBoolean" => fn(Component, *const ValueReference, usize, *const Fmi2Boolean) -> RawStatus;
    set_string: "fmi2SetString" => fn(Component, *const ValueReference, usize, *const *const c_char) -> RawStatus;
    get_fmu_state: "fmi2GetFMUstate" => fn(Component, *mut FmuStatePtr) -> RawStatus;
    set_fmu_state: "fmi2SetFMUstate" => fn(Component, FmuStatePtr) -> RawStatus;
    free_fmu_state: "fmi2FreeFMUstate" => fn(Component, *mut FmuStatePtr) -> RawStatus;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => fn(Component, FmuStatePtr, *mut usize) -> RawStatus;
    serialize_fmu_state: "fmi2SerializeFMUstate" => fn(Component, FmuStatePtr, *mut c_char, usize) -> RawStatus;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => fn(Component, *const c_char, usize, *mut FmuStatePtr) -> RawStatus;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => fn(Component, *const ValueReference, usize, *const ValueReference, usize, *const f64, *mut f64) -> RawStatus;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => fn(Component, *const ValueReference, usize, *const c_int, *const f64) -> RawStatus;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => fn(Component, *const ValueReference, usize, *const c_int, *mut f64) -> RawStatus;
    do_step: "fmi2DoStep" => fn(Component, f64, f64, Fmi2Boolean) -> RawStatus;
    cancel_step: "fmi2CancelStep" => fn(Component) -> RawStatus;
    get_status: "fmi2GetStatus" => fn(Component, c_int, *mut RawStatus) -> RawStatus;
    get_real_status: "fmi2GetRealStatus" => fn(Component, c_int, *mut f64) -> RawStatus;
    get_integer_status: "fmi2GetIntegerStatus" => fn(Component, c_int, *mut c_int) -> RawStatus;
    get_boolean_status: "fmi2GetBooleanStatus" => fn(Component, c_int, *mut Fmi2Boolean) -> RawStatus;
    get_string_status: "fmi2GetStringStatus" => fn(Component, c_int, *mut *const c_char) -> RawStatus;
}}

fmi_functions! {
    /// The functions of the FMI 3.0 API this master calls on a co-simulation FMU (the standard
    /// makes an FMU export them all; one missing is an error naming it), as raw pointers into
    /// the loaded library (valid while the [`Library`] that holds them is alive). Event mode,
    /// clocks, the other types' getters and setters, directional derivatives and configuration
    /// mode are not used.
    Functions3, "FMI 3.0" {
    get_version: "fmi3GetVersion" => fn() -> *const c_char;
    set_debug_logging: "fmi3SetDebugLogging" => fn(Instance3, bool, usize, *const *const c_char) -> RawStatus3;
    instantiate_co_simulation: "fmi3InstantiateCoSimulation" => fn(*const c_char, *const c_char, *const c_char, bool, bool, bool, bool, *const ValueReference, usize, *mut c_void, Option<LogMessage3Fn>, Option<IntermediateUpdate3Fn>) -> Instance3;
    free_instance: "fmi3FreeInstance" => fn(Instance3);
    enter_initialization_mode: "fmi3EnterInitializationMode" => fn(Instance3, bool, f64, f64, bool, f64) -> RawStatus3;
    exit_initialization_mode: "fmi3ExitInitializationMode" => fn(Instance3) -> RawStatus3;
    terminate: "fmi3Terminate" => fn(Instance3) -> RawStatus3;
    reset: "fmi3Reset" => fn(Instance3) -> RawStatus3;
    get_float64: "fmi3GetFloat64" => fn(Instance3, *const ValueReference, usize, *mut f64, usize) -> RawStatus3;
    set_float64: "fmi3SetFloat64" => fn(Instance3, *const ValueReference, usize, *const f64, usize) -> RawStatus3;
    get_int32: "fmi3GetInt32" => fn(Instance3, *const ValueReference, usize, *mut i32, usize) -> RawStatus3;
    set_int32: "fmi3SetInt32" => fn(Instance3, *const ValueReference, usize, *const i32, usize) -> RawStatus3;
    get_boolean: "fmi3GetBoolean" => fn(Instance3, *const ValueReference, usize, *mut u8, usize) -> RawStatus3;
    set_boolean: "fmi3SetBoolean" => fn(Instance3, *const ValueReference, usize, *const bool, usize) -> RawStatus3;
    get_string: "fmi3GetString" => fn(Instance3, *const ValueReference, usize, *mut *const c_char, usize) -> RawStatus3;
    set_string: "fmi3SetString" => fn(Instance3, *const ValueReference, usize, *const *const c_char, usize) -> RawStatus3;
    get_fmu_state: "fmi3GetFMUState" => fn(Instance3, *mut FmuStatePtr) -> RawStatus3;
    set_fmu_state: "fmi3SetFMUState" => fn(Instance3, FmuStatePtr) -> RawStatus3;
    free_fmu_state: "fmi3FreeFMUState" => fn(Instance3, *mut FmuStatePtr) -> RawStatus3;
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize" => fn(Instance3, FmuStatePtr, *mut usize) -> RawStatus3;
    serialize_fmu_state: "fmi3SerializeFMUState" => fn(Instance3, FmuStatePtr, *mut u8, usize) -> RawStatus3;
    deserialize_fmu_state: "fmi3DeserializeFMUState" => fn(Instance3, *const u8, usize, *mut FmuStatePtr) -> RawStatus3;
    do_step: "fmi3DoStep" => fn(Instance3, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> RawStatus3;
}}

/// The resolved functions of one standard.
pub enum Api {
    /// An FMI 2.0 binary.
    Fmi2(Box<Functions>),
    /// An FMI 3.0 binary.
    Fmi3(Box<Functions3>),
}

impl Api {
    /// The standard whose functions these are.
    pub fn version(&self) -> FmiVersion {
        match self {
            Api::Fmi2(_) => FmiVersion::Fmi2,
            Api::Fmi3(_) => FmiVersion::Fmi3,
        }
    }

    /// The names of the functions resolved for `version`.
    pub fn symbols(version: FmiVersion) -> &'static [&'static str] {
        match version {
            FmiVersion::Fmi2 => Functions::SYMBOLS,
            FmiVersion::Fmi3 => Functions3::SYMBOLS,
        }
    }
}

/// An opened FMU shared library with its functions resolved.
pub struct Library {
    /// The resolved functions (pointers into `_library`).
    pub api: Api,
    /// Where the library was loaded from.
    pub path: PathBuf,
    // Declared last: dropped (unloaded) after nothing can use the pointers any more.
    _library: libloading::Library,
}

impl Library {
    /// Opens the shared library at `path` and resolves the co-simulation functions of `version`
    /// ([`Functions`], [`Functions3`]); a missing one is an error naming it.
    pub fn load(path: &Path, version: FmiVersion) -> Result<Library, FmiError> {
        if !path.is_file() {
            return Err(FmiError::Library {
                path: path.to_path_buf(),
                reason: "no such file".into(),
            });
        }
        // SAFETY: loading a shared library runs its initialisers; an FMU is trusted code by the
        // nature of co-simulation (the user asked us to run it).
        let library = unsafe { libloading::Library::new(path) }.map_err(|e| FmiError::Library {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
        let api = match version {
            FmiVersion::Fmi2 => Api::Fmi2(Box::new(Functions::resolve(&library, path)?)),
            FmiVersion::Fmi3 => Api::Fmi3(Box::new(Functions3::resolve(&library, path)?)),
        };
        Ok(Library {
            api,
            path: path.to_path_buf(),
            _library: library,
        })
    }
}

impl std::fmt::Debug for Library {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Library").field("path", &self.path).finish()
    }
}

/// Loads the shared library at `path` into the process with global symbol visibility and keeps
/// it loaded for the rest of the process.
///
/// Needed for FMUs that expect symbols of their host to be already present: pythonfmu's binaries
/// call the Python C API without linking libpython (they are made for Python hosts such as
/// fmpy), so a Rust master must preload `libpython3.X.so` first (or run under
/// `LD_PRELOAD=.../libpython3.X.so`).
pub fn preload_global(path: &Path) -> Result<(), FmiError> {
    use libloading::os::unix::{Library as UnixLibrary, RTLD_GLOBAL, RTLD_NOW};
    // SAFETY: as for `Library::load`: the user asked for this library to be run.
    let library =
        unsafe { UnixLibrary::open(Some(path), RTLD_NOW | RTLD_GLOBAL) }.map_err(|e| {
            FmiError::Library {
                path: path.to_path_buf(),
                reason: e.to_string(),
            }
        })?;
    // Deliberately never unloaded: FMUs loaded later may hold pointers into it.
    std::mem::forget(library);
    Ok(())
}
