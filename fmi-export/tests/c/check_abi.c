/* Compiled by tests/c_header.rs: the official FMI 2.0 declarations and the cbindgen header of
 * fmi-export in one translation unit. Every official function is assigned to the function-pointer type
 * generated from fmi-export's Rust ABI; with -Werror any difference in a signature is a compile error.
 * The callback struct is checked field by field against offsets measured in Rust (-D flags). */
#include <stddef.h>
#include "fmi2Functions.h"
#include "fmi_export_fmi2.h"

_Static_assert(sizeof(fmi2CallbackFunctions) == RUST_SIZE_CALLBACKS, "fmi2CallbackFunctions size");
_Static_assert(offsetof(fmi2CallbackFunctions, logger) == RUST_OFFSET_LOGGER, "logger offset");
_Static_assert(offsetof(fmi2CallbackFunctions, allocateMemory) == RUST_OFFSET_ALLOCATE, "allocateMemory offset");
_Static_assert(offsetof(fmi2CallbackFunctions, freeMemory) == RUST_OFFSET_FREE, "freeMemory offset");
_Static_assert(offsetof(fmi2CallbackFunctions, stepFinished) == RUST_OFFSET_STEP_FINISHED, "stepFinished offset");
_Static_assert(offsetof(fmi2CallbackFunctions, componentEnvironment) == RUST_OFFSET_ENVIRONMENT, "componentEnvironment offset");
_Static_assert(sizeof(fmi2Status) == sizeof(fmiexport_fmi2Status), "fmi2Status size");
_Static_assert(sizeof(fmi2Boolean) == sizeof(fmiexport_fmi2Boolean), "fmi2Boolean size");
_Static_assert(sizeof(fmi2ValueReference) == sizeof(fmiexport_fmi2ValueReference), "fmi2ValueReference size");

/* The logger type: official pointer type assigned to the Rust-derived one. */
static fmiexport_fmi2CallbackLogger check_logger_type(fmi2CallbackLogger l) { return l; }

static fmiexport_fmi2GetTypesPlatformFn check_GetTypesPlatform = fmi2GetTypesPlatform;
static fmiexport_fmi2GetVersionFn check_GetVersion = fmi2GetVersion;
static fmiexport_fmi2SetDebugLoggingFn check_SetDebugLogging = fmi2SetDebugLogging;
static fmiexport_fmi2InstantiateFn check_Instantiate = fmi2Instantiate;
static fmiexport_fmi2FreeInstanceFn check_FreeInstance = fmi2FreeInstance;
static fmiexport_fmi2SetupExperimentFn check_SetupExperiment = fmi2SetupExperiment;
static fmiexport_fmi2ComponentFn check_EnterInitializationMode = fmi2EnterInitializationMode;
static fmiexport_fmi2ComponentFn check_ExitInitializationMode = fmi2ExitInitializationMode;
static fmiexport_fmi2ComponentFn check_Terminate = fmi2Terminate;
static fmiexport_fmi2ComponentFn check_Reset = fmi2Reset;
static fmiexport_fmi2GetRealFn check_GetReal = fmi2GetReal;
static fmiexport_fmi2GetIntegerFn check_GetInteger = fmi2GetInteger;
static fmiexport_fmi2GetBooleanFn check_GetBoolean = fmi2GetBoolean;
static fmiexport_fmi2GetStringFn check_GetString = fmi2GetString;
static fmiexport_fmi2SetRealFn check_SetReal = fmi2SetReal;
static fmiexport_fmi2SetIntegerFn check_SetInteger = fmi2SetInteger;
static fmiexport_fmi2SetBooleanFn check_SetBoolean = fmi2SetBoolean;
static fmiexport_fmi2SetStringFn check_SetString = fmi2SetString;
static fmiexport_fmi2GetFMUstateFn check_GetFMUstate = fmi2GetFMUstate;
static fmiexport_fmi2SetFMUstateFn check_SetFMUstate = fmi2SetFMUstate;
static fmiexport_fmi2FreeFMUstateFn check_FreeFMUstate = fmi2FreeFMUstate;
static fmiexport_fmi2SerializedFMUstateSizeFn check_SerializedFMUstateSize = fmi2SerializedFMUstateSize;
static fmiexport_fmi2SerializeFMUstateFn check_SerializeFMUstate = fmi2SerializeFMUstate;
static fmiexport_fmi2DeSerializeFMUstateFn check_DeSerializeFMUstate = fmi2DeSerializeFMUstate;
static fmiexport_fmi2GetDirectionalDerivativeFn check_GetDirectionalDerivative = fmi2GetDirectionalDerivative;
static fmiexport_fmi2SetRealInputDerivativesFn check_SetRealInputDerivatives = fmi2SetRealInputDerivatives;
static fmiexport_fmi2GetRealOutputDerivativesFn check_GetRealOutputDerivatives = fmi2GetRealOutputDerivatives;
static fmiexport_fmi2DoStepFn check_DoStep = fmi2DoStep;
static fmiexport_fmi2ComponentFn check_CancelStep = fmi2CancelStep;
static fmiexport_fmi2GetStatusFn check_GetStatus = fmi2GetStatus;
static fmiexport_fmi2GetRealStatusFn check_GetRealStatus = fmi2GetRealStatus;
static fmiexport_fmi2GetIntegerStatusFn check_GetIntegerStatus = fmi2GetIntegerStatus;
static fmiexport_fmi2GetBooleanStatusFn check_GetBooleanStatus = fmi2GetBooleanStatus;
static fmiexport_fmi2GetStringStatusFn check_GetStringStatus = fmi2GetStringStatus;

/* 34 functions checked: count kept in one place for the reader. */
const void *const all_checked[] = {
    (const void *)&check_GetTypesPlatform, (const void *)&check_GetVersion,
    (const void *)&check_SetDebugLogging, (const void *)&check_Instantiate,
    (const void *)&check_FreeInstance, (const void *)&check_SetupExperiment,
    (const void *)&check_EnterInitializationMode, (const void *)&check_ExitInitializationMode,
    (const void *)&check_Terminate, (const void *)&check_Reset,
    (const void *)&check_GetReal, (const void *)&check_GetInteger,
    (const void *)&check_GetBoolean, (const void *)&check_GetString,
    (const void *)&check_SetReal, (const void *)&check_SetInteger,
    (const void *)&check_SetBoolean, (const void *)&check_SetString,
    (const void *)&check_GetFMUstate, (const void *)&check_SetFMUstate,
    (const void *)&check_FreeFMUstate, (const void *)&check_SerializedFMUstateSize,
    (const void *)&check_SerializeFMUstate, (const void *)&check_DeSerializeFMUstate,
    (const void *)&check_GetDirectionalDerivative, (const void *)&check_SetRealInputDerivatives,
    (const void *)&check_GetRealOutputDerivatives, (const void *)&check_DoStep,
    (const void *)&check_CancelStep, (const void *)&check_GetStatus,
    (const void *)&check_GetRealStatus, (const void *)&check_GetIntegerStatus,
    (const void *)&check_GetBooleanStatus, (const void *)&check_GetStringStatus,
    (const void *)&check_logger_type,
};
_Static_assert(sizeof(all_checked) / sizeof(all_checked[0]) == 34 + 1, "34 functions + the logger type");
