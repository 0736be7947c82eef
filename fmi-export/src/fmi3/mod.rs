//! FMI 3.0 co-simulation export from the same model cores: the same [`crate::Model`] trait, the
//! same variable table (value references, units, start values, direct dependencies), the same
//! [`crate::instance::Instance`] with its FMU-state registry, and the same lifecycle states, behind
//! the 75 C functions of `fmi3Functions.h`, generated into a cdylib by [`crate::export_fmi3!`].
//!
//! What FMI 3.0 adds over the FMI 2.0 layer, and how this layer answers it:
//! - types: the table's Real, Integer, Boolean and String variables are Float64, Int32, Boolean and
//!   String; the getters and setters of the other types accept an empty list and name the variable a
//!   value reference really is otherwise; `time` is the independent variable (see [`description`]);
//! - `fmi3EnterInitializationMode` carries the experiment (no `fmi2SetupExperiment`);
//! - `fmi3DoStep` reports `lastSuccessfulTime`, `terminateSimulation` (true after a step the model
//!   could not do: fmi3Discard, then only reading, terminating, restoring a state or resetting),
//!   `earlyReturn` and `eventHandlingNeeded` (always false: no early return, no event mode);
//! - `fmi3GetNumberOfVariableDependencies` / `fmi3GetVariableDependencies` from the table's
//!   declared direct inputs, the same as `<ModelStructure>`;
//! - what is not supported (Model Exchange, Scheduled Execution, event and configuration mode,
//!   clocks, derivatives) returns fmi3Error (the instantiate functions NULL) with the reason logged.

pub mod abi;
pub mod adapter;
pub mod description;
pub mod lifecycle;

/// Generate the 75 `#[no_mangle] extern "C"` FMI 3.0 functions for `$model` (a type that
/// implements [`crate::Model`]). Use once, in the cdylib crate of the FMI 3.0 FMU (a crate may not
/// hold both the FMI 2.0 and the FMI 3.0 functions: an FMU's binary is of one version).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        const _: () = {
            use $crate::fmi3::abi::*;
            use $crate::fmi3::adapter as a;
            type Fmu = $model;

            static DESCRIPTION: ::std::sync::OnceLock<$crate::Described<Fmu>> =
                ::std::sync::OnceLock::new();
            fn description() -> &'static $crate::Described<Fmu> {
                DESCRIPTION.get_or_init($crate::Described::new)
            }
            fn identifier() -> &'static str {
                <Fmu as $crate::Model>::info().model_identifier
            }

            const NO_EVENT_MODE: &str =
                "this FMU has no event mode (hasEventMode=\"false\"): it enters Step Mode on fmi3ExitInitializationMode";
            const NO_CONFIGURATION: &str =
                "this FMU has no structural parameters, so no Configuration Mode";
            const NO_CLOCKS: &str = "this FMU has no clocks";
            const CO_SIMULATION_ONLY: &str =
                "Model Exchange function; this FMU supports co-simulation only";

            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
                a::get_version()
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                logging_on: fmi3Boolean,
                n_categories: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                unsafe { a::set_debug_logging::<Fmu>(instance, logging_on, n_categories, categories) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _instance_name: fmi3String,
                _instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                unsafe {
                    a::instantiate_unsupported(
                        "fmi3InstantiateModelExchange",
                        identifier(),
                        instance_environment,
                        log_message,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instance_name: fmi3String,
                instantiation_token: fmi3String,
                resource_path: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required_intermediate_variables: *const fmi3ValueReference,
                _n_required_intermediate_variables: usize,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                unsafe {
                    a::instantiate_co_simulation::<Fmu>(
                        description,
                        instance_name,
                        instantiation_token,
                        resource_path,
                        logging_on,
                        event_mode_used,
                        instance_environment,
                        log_message,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _instance_name: fmi3String,
                _instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock_preemption: fmi3LockPreemptionCallback,
                _unlock_preemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                unsafe {
                    a::instantiate_unsupported(
                        "fmi3InstantiateScheduledExecution",
                        identifier(),
                        instance_environment,
                        log_message,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
                unsafe { a::free_instance::<Fmu>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                tolerance_defined: fmi3Boolean,
                tolerance: fmi3Float64,
                start_time: fmi3Float64,
                stop_time_defined: fmi3Boolean,
                stop_time: fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    a::enter_initialization_mode::<Fmu>(
                        instance,
                        tolerance_defined,
                        tolerance,
                        start_time,
                        stop_time_defined,
                        stop_time,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { a::exit_initialization_mode::<Fmu>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3EnterEventMode", NO_EVENT_MODE) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
                unsafe { a::terminate::<Fmu>(instance) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
                unsafe { a::reset::<Fmu>(instance) }
            }

            $crate::export_fmi3!(@getter fmi3GetFloat64, fmi3Float64, get_float64);
            $crate::export_fmi3!(@getter fmi3GetInt32, fmi3Int32, get_int32);
            $crate::export_fmi3!(@getter fmi3GetBoolean, fmi3Boolean, get_boolean);
            $crate::export_fmi3!(@getter fmi3GetString, fmi3String, get_string);
            $crate::export_fmi3!(@setter fmi3SetFloat64, fmi3Float64, set_float64);
            $crate::export_fmi3!(@setter fmi3SetInt32, fmi3Int32, set_int32);
            $crate::export_fmi3!(@setter fmi3SetBoolean, fmi3Boolean, set_boolean);
            $crate::export_fmi3!(@setter fmi3SetString, fmi3String, set_string);

            $crate::export_fmi3!(@absent_get fmi3GetFloat32, fmi3Float32, "Float32");
            $crate::export_fmi3!(@absent_get fmi3GetInt8, fmi3Int8, "Int8");
            $crate::export_fmi3!(@absent_get fmi3GetUInt8, fmi3UInt8, "UInt8");
            $crate::export_fmi3!(@absent_get fmi3GetInt16, fmi3Int16, "Int16");
            $crate::export_fmi3!(@absent_get fmi3GetUInt16, fmi3UInt16, "UInt16");
            $crate::export_fmi3!(@absent_get fmi3GetUInt32, fmi3UInt32, "UInt32");
            $crate::export_fmi3!(@absent_get fmi3GetInt64, fmi3Int64, "Int64");
            $crate::export_fmi3!(@absent_get fmi3GetUInt64, fmi3UInt64, "UInt64");
            $crate::export_fmi3!(@absent_set fmi3SetFloat32, fmi3Float32, "Float32");
            $crate::export_fmi3!(@absent_set fmi3SetInt8, fmi3Int8, "Int8");
            $crate::export_fmi3!(@absent_set fmi3SetUInt8, fmi3UInt8, "UInt8");
            $crate::export_fmi3!(@absent_set fmi3SetInt16, fmi3Int16, "Int16");
            $crate::export_fmi3!(@absent_set fmi3SetUInt16, fmi3UInt16, "UInt16");
            $crate::export_fmi3!(@absent_set fmi3SetUInt32, fmi3UInt32, "UInt32");
            $crate::export_fmi3!(@absent_set fmi3SetInt64, fmi3Int64, "Int64");
            $crate::export_fmi3!(@absent_set fmi3SetUInt64, fmi3UInt64, "UInt64");

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _value_sizes: *mut usize,
                _values: *mut fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe { a::access_absent_type::<Fmu>(instance, "fmi3GetBinary", "Binary", vr, nvr) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _value_sizes: *const usize,
                _values: *const fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe { a::access_absent_type::<Fmu>(instance, "fmi3SetBinary", "Binary", vr, nvr) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *mut fmi3Clock,
            ) -> fmi3Status {
                unsafe { a::access_absent_type::<Fmu>(instance, "fmi3GetClock", "Clock", vr, nvr) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _values: *const fmi3Clock,
            ) -> fmi3Status {
                unsafe { a::access_absent_type::<Fmu>(instance, "fmi3SetClock", "Clock", vr, nvr) }
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                instance: fmi3Instance,
                value_reference: fmi3ValueReference,
                n_dependencies: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    a::get_number_of_variable_dependencies::<Fmu>(
                        instance,
                        value_reference,
                        n_dependencies,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                instance: fmi3Instance,
                dependent: fmi3ValueReference,
                element_indices_of_dependent: *mut usize,
                independents: *mut fmi3ValueReference,
                element_indices_of_independents: *mut usize,
                dependency_kinds: *mut fmi3DependencyKind,
                n_dependencies: usize,
            ) -> fmi3Status {
                unsafe {
                    a::get_variable_dependencies::<Fmu>(
                        instance,
                        dependent,
                        element_indices_of_dependent,
                        independents,
                        element_indices_of_independents,
                        dependency_kinds,
                        n_dependencies,
                    )
                }
            }

            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { a::get_fmu_state::<Fmu>(instance, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
            ) -> fmi3Status {
                unsafe { a::set_fmu_state::<Fmu>(instance, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { a::free_fmu_state::<Fmu>(instance, state) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                unsafe { a::serialized_fmu_state_size::<Fmu>(instance, state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                state: fmi3FMUState,
                serialized_state: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                unsafe { a::serialize_fmu_state::<Fmu>(instance, state, serialized_state, size) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                serialized_state: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { a::deserialize_fmu_state::<Fmu>(instance, serialized_state, size, state) }
            }

            $crate::export_fmi3!(@derivative fmi3GetDirectionalDerivative,
                "this FMU declares providesDirectionalDerivatives=\"false\"");
            $crate::export_fmi3!(@derivative fmi3GetAdjointDerivative,
                "this FMU declares providesAdjointDerivatives=\"false\"");

            $crate::export_fmi3!(@unsupported fmi3EnterConfigurationMode, NO_CONFIGURATION);
            $crate::export_fmi3!(@unsupported fmi3ExitConfigurationMode, NO_CONFIGURATION);
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *mut fmi3Float64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3GetIntervalDecimal", NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3GetIntervalFraction", NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3GetShiftDecimal", NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3GetShiftFraction", NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3SetIntervalDecimal", NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3SetIntervalFraction", NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3SetShiftDecimal", NO_CLOCKS) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3SetShiftFraction", NO_CLOCKS) }
            }
            $crate::export_fmi3!(@unsupported fmi3EvaluateDiscreteStates, NO_EVENT_MODE);
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                _discrete_states_need_update: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
                _nominals_of_continuous_states_changed: *mut fmi3Boolean,
                _values_of_continuous_states_changed: *mut fmi3Boolean,
                _next_event_time_defined: *mut fmi3Boolean,
                _next_event_time: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3UpdateDiscreteStates", NO_EVENT_MODE) }
            }

            $crate::export_fmi3!(@unsupported fmi3EnterContinuousTimeMode, CO_SIMULATION_ONLY);
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
                _enter_event_mode: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                unsafe {
                    a::unsupported::<Fmu>(instance, "fmi3CompletedIntegratorStep", CO_SIMULATION_ONLY)
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetTime(
                instance: fmi3Instance,
                _time: fmi3Float64,
            ) -> fmi3Status {
                unsafe { a::unsupported::<Fmu>(instance, "fmi3SetTime", CO_SIMULATION_ONLY) }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                _continuous_states: *const fmi3Float64,
                _n_continuous_states: usize,
            ) -> fmi3Status {
                unsafe {
                    a::unsupported::<Fmu>(instance, "fmi3SetContinuousStates", CO_SIMULATION_ONLY)
                }
            }
            $crate::export_fmi3!(@model_exchange_array fmi3GetContinuousStateDerivatives);
            $crate::export_fmi3!(@model_exchange_array fmi3GetEventIndicators);
            $crate::export_fmi3!(@model_exchange_array fmi3GetContinuousStates);
            $crate::export_fmi3!(@model_exchange_array fmi3GetNominalsOfContinuousStates);
            $crate::export_fmi3!(@model_exchange_count fmi3GetNumberOfEventIndicators);
            $crate::export_fmi3!(@model_exchange_count fmi3GetNumberOfContinuousStates);

            $crate::export_fmi3!(@unsupported fmi3EnterStepMode, NO_EVENT_MODE);
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                instance: fmi3Instance,
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _orders: *const fmi3Int32,
                _values: *mut fmi3Float64,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe {
                    a::unsupported::<Fmu>(
                        instance,
                        "fmi3GetOutputDerivatives",
                        "this FMU declares maxOutputDerivativeOrder=\"0\"",
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                current_communication_point: fmi3Float64,
                communication_step_size: fmi3Float64,
                _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    a::do_step::<Fmu>(
                        instance,
                        current_communication_point,
                        communication_step_size,
                        event_handling_needed,
                        terminate_simulation,
                        early_return,
                        last_successful_time,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                instance: fmi3Instance,
                _clock_reference: fmi3ValueReference,
                _activation_time: fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    a::unsupported::<Fmu>(
                        instance,
                        "fmi3ActivateModelPartition",
                        "Scheduled Execution function; this FMU supports co-simulation only",
                    )
                }
            }
        };
    };
    (@getter $name:ident, $ty:ty, $body:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $ty,
            n_values: usize,
        ) -> fmi3Status {
            unsafe { a::$body::<Fmu>(instance, vr, nvr, values, n_values) }
        }
    };
    (@setter $name:ident, $ty:ty, $body:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $ty,
            n_values: usize,
        ) -> fmi3Status {
            unsafe { a::$body::<Fmu>(instance, vr, nvr, values, n_values) }
        }
    };
    (@absent_get $name:ident, $ty:ty, $type_name:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *mut $ty,
            _n_values: usize,
        ) -> fmi3Status {
            unsafe { a::access_absent_type::<Fmu>(instance, stringify!($name), $type_name, vr, nvr) }
        }
    };
    (@absent_set $name:ident, $ty:ty, $type_name:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *const $ty,
            _n_values: usize,
        ) -> fmi3Status {
            unsafe { a::access_absent_type::<Fmu>(instance, stringify!($name), $type_name, vr, nvr) }
        }
    };
    (@derivative $name:ident, $reason:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            _unknowns: *const fmi3ValueReference,
            _n_unknowns: usize,
            _knowns: *const fmi3ValueReference,
            _n_knowns: usize,
            _seed: *const fmi3Float64,
            _n_seed: usize,
            _sensitivity: *mut fmi3Float64,
            _n_sensitivity: usize,
        ) -> fmi3Status {
            unsafe { a::unsupported::<Fmu>(instance, stringify!($name), $reason) }
        }
    };
    (@unsupported $name:ident, $reason:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance) -> fmi3Status {
            unsafe { a::unsupported::<Fmu>(instance, stringify!($name), $reason) }
        }
    };
    (@model_exchange_array $name:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance,
            _values: *mut fmi3Float64,
            _n: usize,
        ) -> fmi3Status {
            unsafe { a::unsupported::<Fmu>(instance, stringify!($name), CO_SIMULATION_ONLY) }
        }
    };
    (@model_exchange_count $name:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, _n: *mut usize) -> fmi3Status {
            unsafe { a::unsupported::<Fmu>(instance, stringify!($name), CO_SIMULATION_ONLY) }
        }
    };
}
