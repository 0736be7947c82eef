//! FMI 2.0 co-simulation export layer: the 34 C entry points of an FMI 2.0 co-simulation FMU (the 25
//! common functions and the 9 co-simulation functions of `fmi2Functions.h`) as one generic adapter over
//! the Rust trait [`Model`], generated into a cdylib by [`export_fmi2!`].
//!
//! What the adapter does, so that a model does not have to:
//! - the state machine: every call is checked against one declarative table ([`lifecycle::Call::allowed`],
//!   the standard's allowed-state mask) by one guard; a call in the wrong state returns fmi2Error,
//!   logs why, and after fmi2Error only what the standard allows is accepted (getters, `fmi2Reset`,
//!   `fmi2FreeInstance`, the FMU-state functions);
//! - null, alignment and identity checks of every pointer; `catch_unwind` around every body, so no panic
//!   crosses the C boundary (a panic becomes fmi2Error with the panic message logged);
//! - logging through the importer's logger, filtered by the standard categories (see [`logging`]);
//! - value-reference dispatch from the variable table ([`variables`]) and the rules of which variable may
//!   be set in which state; NaN is rejected for every Real, out-of-range values for parameters;
//! - `fmi2Instantiate` returns NULL for a wrong GUID or fmuType; `file:///` and `file:/` resource URIs;
//! - the communication time: `fmi2DoStep` checks `currentCommunicationPoint` against the instance's time
//!   with a relative tolerance ([`instance::TIME_RELATIVE_TOLERANCE`]);
//! - FMU states by value (a boxed clone of the model) and their serialisation (versioned, checked
//!   bytes, see [`fmu_state`]);
//! - the status functions: fmi2Terminated becomes true after a step returned fmi2Discard;
//! - `modelDescription.xml` and its GUID from the same table ([`Described`]), and the documentation's
//!   variable tables ([`documentation`]).
//!
//! One instance per `fmi2Instantiate`, boxed; no mutable globals (the only static is the immutable
//! description, built on first use), so instances in several threads do not interfere.
//!
//! # How a model exports itself
//! ```
//! use fmi_export::{Context, DefaultExperiment, Model, ModelError, ModelInfo, Variable, units};
//!
//! /// A first-order lag y' = (u - y) / tau.
//! #[derive(Clone)]
//! pub struct Lag { tau_s: f64, u: f64, y: f64 }
//!
//! impl Model for Lag {
//!     fn info() -> ModelInfo {
//!         ModelInfo {
//!             model_name: "Lag",
//!             model_identifier: "Lag", // = name of the .so inside the FMU
//!             description: "First-order lag",
//!             author: "me",
//!             version: "1.0",
//!             license: "MIT",
//!             default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 20.0, tolerance: None, step_size: Some(0.01) },
//!             can_handle_variable_communication_step_size: true,
//!             max_communication_step_size_s: 1e3,
//!         }
//!     }
//!     fn variables() -> Vec<Variable<Self>> {
//!         vec![
//!             Variable::real_parameter("tau", "Time constant", units::S, |m: &Lag| m.tau_s, |m, v| {
//!                 if v > 0.0 { m.tau_s = v; Ok(()) } else { Err(format!("must be > 0 s, got {v}")) }
//!             }).range(Some(1e-6), None),
//!             Variable::real_input("u", "Input", units::MM, |m: &Lag| m.u, |m, v| { m.u = v; Ok(()) }),
//!             Variable::real_output("y", "Output", units::MM, |m: &Lag| m.y),
//!         ]
//!     }
//!     fn new() -> Self { Lag { tau_s: 1.0, u: 0.0, y: 0.0 } }
//!     fn exit_initialization(&mut self, _ctx: &mut Context) -> Result<(), ModelError> { Ok(()) }
//!     fn do_step(&mut self, _t: f64, h: f64, _ctx: &mut Context) -> Result<(), ModelError> {
//!         self.y += (self.u - self.y) * (1.0 - (-h / self.tau_s).exp());
//!         Ok(())
//!     }
//!     fn write_state(&self, out: &mut Vec<u8>) {
//!         for x in [self.tau_s, self.u, self.y] { out.extend_from_slice(&x.to_le_bytes()) }
//!     }
//!     fn read_state(&mut self, bytes: &[u8]) -> Result<(), String> {
//!         let mut r = fmi_export::StateReader::new(bytes);
//!         let (tau_s, u, y) = (r.f64()?, r.f64()?, r.f64()?);
//!         r.finish()?;
//!         *self = Lag { tau_s, u, y };
//!         Ok(())
//!     }
//! }
//!
//! // In the cdylib crate (crate-type = ["cdylib", ...]), once:
//! fmi_export::export_fmi2!(Lag);
//! ```
//! Then: value references are the positions in `variables()`; start values are read from `new()`. Check
//! in the generated modelDescription with a test calling [`check_model_description_file`] (set
//! `UPDATE_MODEL_DESCRIPTION=1` to regenerate). [`Described::model_description_xml`] gives the text.
//!
//! Model calls return `Err(ModelError::discard(..))` when a step cannot be done (the adapter then
//! reports fmi2Terminated) and `Err(ModelError::error(..))` for anything else; the message is logged.
//! [`Context::warning`] logs a warning and makes the call return fmi2Warning.
//!
//! # C header
//! `include/fmi_export_fmi2.h` is generated by cbindgen from [`abi`] (one `fmiexport_fmi2XxxFn` pointer
//! type per exported function); a test compiles it with the official `fmi2Functions.h`, and the macro
//! binds every exported function to these types, so a signature that differs from the standard fails to
//! build.

pub mod abi;
pub mod adapter;
pub mod description;
pub mod documentation;
pub mod fmi3;
pub mod fmu_state;
pub mod instance;
pub mod lifecycle;
pub mod logging;
pub mod model;
mod state_calls;
pub mod state_reader;
pub mod status;
pub mod units;
pub mod variables;

pub use description::{
    Described, check_fmi3_description_is_the_fmi2_table, check_model_description_file,
    check_model_description3_file,
};
pub use model::{Context, DefaultExperiment, Experiment, Finiteness, Model, ModelError, ModelInfo};
pub use state_reader::StateReader;
pub use status::Status;
pub use variables::{Causality, DirectInputs, Initial, Variability, Variable};

/// Generate the 34 `#[no_mangle] extern "C"` FMI 2.0 co-simulation functions for `$model` (a type that
/// implements [`Model`]). Use once, in the cdylib crate of the FMU.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        const _: () = {
            use $crate::abi::*;
            use $crate::adapter as a;
            type Fmu = $model;

            static DESCRIPTION: ::std::sync::OnceLock<$crate::Described<Fmu>> =
                ::std::sync::OnceLock::new();
            fn description() -> &'static $crate::Described<Fmu> {
                DESCRIPTION.get_or_init($crate::Described::new)
            }

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                a::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                a::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String,
            ) -> fmi2Status {
                unsafe { a::set_debug_logging::<Fmu>(c, on, n, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                fmu_type: fmi2Type,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                unsafe {
                    a::instantiate::<Fmu>(
                        description,
                        name,
                        fmu_type,
                        guid,
                        resources,
                        functions,
                        visible,
                        logging_on,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { a::free_instance::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    a::setup_experiment::<Fmu>(c, tol_defined, tol, start, stop_defined, stop)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { a::enter_initialization_mode::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { a::exit_initialization_mode::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { a::terminate::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { a::reset::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { a::get_real::<Fmu>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { a::get_integer::<Fmu>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { a::get_boolean::<Fmu>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { a::get_string::<Fmu>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { a::set_real::<Fmu>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { a::set_integer::<Fmu>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { a::set_boolean::<Fmu>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                unsafe { a::set_string::<Fmu>(c, vr, n, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { a::get_fmu_state::<Fmu>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { a::set_fmu_state::<Fmu>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { a::free_fmu_state::<Fmu>(c, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { a::serialized_fmu_state_size::<Fmu>(c, s, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { a::serialize_fmu_state::<Fmu>(c, s, bytes, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { a::deserialize_fmu_state::<Fmu>(c, bytes, size, s) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { a::get_directional_derivative::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { a::set_real_input_derivatives::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _value: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { a::get_real_output_derivatives::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_set_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { a::do_step::<Fmu>(c, t, h, no_set_prior) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { a::cancel_step::<Fmu>(c) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { a::get_status::<Fmu>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { a::get_real_status::<Fmu>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { a::get_integer_status::<Fmu>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { a::get_boolean_status::<Fmu>(c, k, v) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { a::get_string_status::<Fmu>(c, k, v) }
            }

            // Every exported function has exactly the type of its `abi` pointer type (which the C test
            // checks against the official header): a differing signature does not compile.
            const _: [fmi2GetTypesPlatformFn; 2] = [fmi2GetTypesPlatform, fmi2GetVersion];
            const _: fmi2SetDebugLoggingFn = fmi2SetDebugLogging;
            const _: fmi2InstantiateFn = fmi2Instantiate;
            const _: fmi2FreeInstanceFn = fmi2FreeInstance;
            const _: fmi2SetupExperimentFn = fmi2SetupExperiment;
            const _: [fmi2ComponentFn; 5] = [
                fmi2EnterInitializationMode,
                fmi2ExitInitializationMode,
                fmi2Terminate,
                fmi2Reset,
                fmi2CancelStep,
            ];
            const _: fmi2GetRealFn = fmi2GetReal;
            const _: fmi2GetIntegerFn = fmi2GetInteger;
            const _: fmi2GetBooleanFn = fmi2GetBoolean;
            const _: fmi2GetStringFn = fmi2GetString;
            const _: fmi2SetRealFn = fmi2SetReal;
            const _: fmi2SetIntegerFn = fmi2SetInteger;
            const _: fmi2SetBooleanFn = fmi2SetBoolean;
            const _: fmi2SetStringFn = fmi2SetString;
            const _: fmi2GetFMUstateFn = fmi2GetFMUstate;
            const _: fmi2SetFMUstateFn = fmi2SetFMUstate;
            const _: fmi2FreeFMUstateFn = fmi2FreeFMUstate;
            const _: fmi2SerializedFMUstateSizeFn = fmi2SerializedFMUstateSize;
            const _: fmi2SerializeFMUstateFn = fmi2SerializeFMUstate;
            const _: fmi2DeSerializeFMUstateFn = fmi2DeSerializeFMUstate;
            const _: fmi2GetDirectionalDerivativeFn = fmi2GetDirectionalDerivative;
            const _: fmi2SetRealInputDerivativesFn = fmi2SetRealInputDerivatives;
            const _: fmi2GetRealOutputDerivativesFn = fmi2GetRealOutputDerivatives;
            const _: fmi2DoStepFn = fmi2DoStep;
            const _: fmi2GetStatusFn = fmi2GetStatus;
            const _: fmi2GetRealStatusFn = fmi2GetRealStatus;
            const _: fmi2GetIntegerStatusFn = fmi2GetIntegerStatus;
            const _: fmi2GetBooleanStatusFn = fmi2GetBooleanStatus;
            const _: fmi2GetStringStatusFn = fmi2GetStringStatus;
        };
    };
}
