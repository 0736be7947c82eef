/* Compiled by tests/c_header3.rs: the official FMI 3.0 declarations and the cbindgen header of
 * fmi-export's FMI 3.0 layer in one translation unit. Every official function is assigned to the
 * function-pointer type generated from fmi-export's Rust ABI, and every official callback type to the
 * generated one; with -Werror any difference in a signature is a compile error. */
#include <stddef.h>
#include "fmi3Functions.h"
#include "fmi_export_fmi3.h"

_Static_assert(sizeof(fmi3Status) == sizeof(fmiexport_fmi3Status), "fmi3Status size");
_Static_assert(sizeof(fmi3Boolean) == sizeof(fmiexport_fmi3Boolean), "fmi3Boolean size");
_Static_assert(sizeof(fmi3ValueReference) == sizeof(fmiexport_fmi3ValueReference), "fmi3ValueReference size");
_Static_assert(sizeof(fmi3DependencyKind) == sizeof(fmiexport_fmi3DependencyKind), "fmi3DependencyKind size");
_Static_assert(sizeof(fmi3IntervalQualifier) == sizeof(fmiexport_fmi3IntervalQualifier), "fmi3IntervalQualifier size");
_Static_assert(sizeof(fmi3Float64) == sizeof(fmiexport_fmi3Float64), "fmi3Float64 size");
_Static_assert(sizeof(fmi3Int32) == sizeof(fmiexport_fmi3Int32), "fmi3Int32 size");
_Static_assert(sizeof(fmi3Byte) == sizeof(fmiexport_fmi3Byte), "fmi3Byte size");
_Static_assert(sizeof(fmi3Clock) == sizeof(fmiexport_fmi3Clock), "fmi3Clock size");

/* The callback types: each official pointer type assigned to the Rust-derived one. */
static fmiexport_fmi3LogMessageCallback check_LogMessageCallback_type(fmi3LogMessageCallback f) { return f; }
static fmiexport_fmi3IntermediateUpdateCallback check_IntermediateUpdateCallback_type(fmi3IntermediateUpdateCallback f) { return f; }
static fmiexport_fmi3ClockUpdateCallback check_ClockUpdateCallback_type(fmi3ClockUpdateCallback f) { return f; }
static fmiexport_fmi3LockPreemptionCallback check_LockPreemptionCallback_type(fmi3LockPreemptionCallback f) { return f; }
static fmiexport_fmi3UnlockPreemptionCallback check_UnlockPreemptionCallback_type(fmi3UnlockPreemptionCallback f) { return f; }

static fmiexport_fmi3GetVersionFn check_GetVersion = fmi3GetVersion;
static fmiexport_fmi3SetDebugLoggingFn check_SetDebugLogging = fmi3SetDebugLogging;
static fmiexport_fmi3InstantiateModelExchangeFn check_InstantiateModelExchange = fmi3InstantiateModelExchange;
static fmiexport_fmi3InstantiateCoSimulationFn check_InstantiateCoSimulation = fmi3InstantiateCoSimulation;
static fmiexport_fmi3InstantiateScheduledExecutionFn check_InstantiateScheduledExecution = fmi3InstantiateScheduledExecution;
static fmiexport_fmi3FreeInstanceFn check_FreeInstance = fmi3FreeInstance;
static fmiexport_fmi3EnterInitializationModeFn check_EnterInitializationMode = fmi3EnterInitializationMode;
static fmiexport_fmi3ExitInitializationModeFn check_ExitInitializationMode = fmi3ExitInitializationMode;
static fmiexport_fmi3EnterEventModeFn check_EnterEventMode = fmi3EnterEventMode;
static fmiexport_fmi3TerminateFn check_Terminate = fmi3Terminate;
static fmiexport_fmi3ResetFn check_Reset = fmi3Reset;
static fmiexport_fmi3GetFloat32Fn check_GetFloat32 = fmi3GetFloat32;
static fmiexport_fmi3GetFloat64Fn check_GetFloat64 = fmi3GetFloat64;
static fmiexport_fmi3GetInt8Fn check_GetInt8 = fmi3GetInt8;
static fmiexport_fmi3GetUInt8Fn check_GetUInt8 = fmi3GetUInt8;
static fmiexport_fmi3GetInt16Fn check_GetInt16 = fmi3GetInt16;
static fmiexport_fmi3GetUInt16Fn check_GetUInt16 = fmi3GetUInt16;
static fmiexport_fmi3GetInt32Fn check_GetInt32 = fmi3GetInt32;
static fmiexport_fmi3GetUInt32Fn check_GetUInt32 = fmi3GetUInt32;
static fmiexport_fmi3GetInt64Fn check_GetInt64 = fmi3GetInt64;
static fmiexport_fmi3GetUInt64Fn check_GetUInt64 = fmi3GetUInt64;
static fmiexport_fmi3GetBooleanFn check_GetBoolean = fmi3GetBoolean;
static fmiexport_fmi3GetStringFn check_GetString = fmi3GetString;
static fmiexport_fmi3GetBinaryFn check_GetBinary = fmi3GetBinary;
static fmiexport_fmi3GetClockFn check_GetClock = fmi3GetClock;
static fmiexport_fmi3SetFloat32Fn check_SetFloat32 = fmi3SetFloat32;
static fmiexport_fmi3SetFloat64Fn check_SetFloat64 = fmi3SetFloat64;
static fmiexport_fmi3SetInt8Fn check_SetInt8 = fmi3SetInt8;
static fmiexport_fmi3SetUInt8Fn check_SetUInt8 = fmi3SetUInt8;
static fmiexport_fmi3SetInt16Fn check_SetInt16 = fmi3SetInt16;
static fmiexport_fmi3SetUInt16Fn check_SetUInt16 = fmi3SetUInt16;
static fmiexport_fmi3SetInt32Fn check_SetInt32 = fmi3SetInt32;
static fmiexport_fmi3SetUInt32Fn check_SetUInt32 = fmi3SetUInt32;
static fmiexport_fmi3SetInt64Fn check_SetInt64 = fmi3SetInt64;
static fmiexport_fmi3SetUInt64Fn check_SetUInt64 = fmi3SetUInt64;
static fmiexport_fmi3SetBooleanFn check_SetBoolean = fmi3SetBoolean;
static fmiexport_fmi3SetStringFn check_SetString = fmi3SetString;
static fmiexport_fmi3SetBinaryFn check_SetBinary = fmi3SetBinary;
static fmiexport_fmi3SetClockFn check_SetClock = fmi3SetClock;
static fmiexport_fmi3GetNumberOfVariableDependenciesFn check_GetNumberOfVariableDependencies = fmi3GetNumberOfVariableDependencies;
static fmiexport_fmi3GetVariableDependenciesFn check_GetVariableDependencies = fmi3GetVariableDependencies;
static fmiexport_fmi3GetFMUStateFn check_GetFMUState = fmi3GetFMUState;
static fmiexport_fmi3SetFMUStateFn check_SetFMUState = fmi3SetFMUState;
static fmiexport_fmi3FreeFMUStateFn check_FreeFMUState = fmi3FreeFMUState;
static fmiexport_fmi3SerializedFMUStateSizeFn check_SerializedFMUStateSize = fmi3SerializedFMUStateSize;
static fmiexport_fmi3SerializeFMUStateFn check_SerializeFMUState = fmi3SerializeFMUState;
static fmiexport_fmi3DeserializeFMUStateFn check_DeserializeFMUState = fmi3DeserializeFMUState;
static fmiexport_fmi3GetDirectionalDerivativeFn check_GetDirectionalDerivative = fmi3GetDirectionalDerivative;
static fmiexport_fmi3GetAdjointDerivativeFn check_GetAdjointDerivative = fmi3GetAdjointDerivative;
static fmiexport_fmi3EnterConfigurationModeFn check_EnterConfigurationMode = fmi3EnterConfigurationMode;
static fmiexport_fmi3ExitConfigurationModeFn check_ExitConfigurationMode = fmi3ExitConfigurationMode;
static fmiexport_fmi3GetIntervalDecimalFn check_GetIntervalDecimal = fmi3GetIntervalDecimal;
static fmiexport_fmi3GetIntervalFractionFn check_GetIntervalFraction = fmi3GetIntervalFraction;
static fmiexport_fmi3GetShiftDecimalFn check_GetShiftDecimal = fmi3GetShiftDecimal;
static fmiexport_fmi3GetShiftFractionFn check_GetShiftFraction = fmi3GetShiftFraction;
static fmiexport_fmi3SetIntervalDecimalFn check_SetIntervalDecimal = fmi3SetIntervalDecimal;
static fmiexport_fmi3SetIntervalFractionFn check_SetIntervalFraction = fmi3SetIntervalFraction;
static fmiexport_fmi3SetShiftDecimalFn check_SetShiftDecimal = fmi3SetShiftDecimal;
static fmiexport_fmi3SetShiftFractionFn check_SetShiftFraction = fmi3SetShiftFraction;
static fmiexport_fmi3EvaluateDiscreteStatesFn check_EvaluateDiscreteStates = fmi3EvaluateDiscreteStates;
static fmiexport_fmi3UpdateDiscreteStatesFn check_UpdateDiscreteStates = fmi3UpdateDiscreteStates;
static fmiexport_fmi3EnterContinuousTimeModeFn check_EnterContinuousTimeMode = fmi3EnterContinuousTimeMode;
static fmiexport_fmi3CompletedIntegratorStepFn check_CompletedIntegratorStep = fmi3CompletedIntegratorStep;
static fmiexport_fmi3SetTimeFn check_SetTime = fmi3SetTime;
static fmiexport_fmi3SetContinuousStatesFn check_SetContinuousStates = fmi3SetContinuousStates;
static fmiexport_fmi3GetContinuousStateDerivativesFn check_GetContinuousStateDerivatives = fmi3GetContinuousStateDerivatives;
static fmiexport_fmi3GetEventIndicatorsFn check_GetEventIndicators = fmi3GetEventIndicators;
static fmiexport_fmi3GetContinuousStatesFn check_GetContinuousStates = fmi3GetContinuousStates;
static fmiexport_fmi3GetNominalsOfContinuousStatesFn check_GetNominalsOfContinuousStates = fmi3GetNominalsOfContinuousStates;
static fmiexport_fmi3GetNumberOfEventIndicatorsFn check_GetNumberOfEventIndicators = fmi3GetNumberOfEventIndicators;
static fmiexport_fmi3GetNumberOfContinuousStatesFn check_GetNumberOfContinuousStates = fmi3GetNumberOfContinuousStates;
static fmiexport_fmi3EnterStepModeFn check_EnterStepMode = fmi3EnterStepMode;
static fmiexport_fmi3GetOutputDerivativesFn check_GetOutputDerivatives = fmi3GetOutputDerivatives;
static fmiexport_fmi3DoStepFn check_DoStep = fmi3DoStep;
static fmiexport_fmi3ActivateModelPartitionFn check_ActivateModelPartition = fmi3ActivateModelPartition;

/* 75 functions and 5 callback types checked: the count kept in one place for the reader. */
const void *const all_checked[] = {
    (const void *)&check_GetVersion, (const void *)&check_SetDebugLogging,
    (const void *)&check_InstantiateModelExchange, (const void *)&check_InstantiateCoSimulation,
    (const void *)&check_InstantiateScheduledExecution, (const void *)&check_FreeInstance,
    (const void *)&check_EnterInitializationMode, (const void *)&check_ExitInitializationMode,
    (const void *)&check_EnterEventMode, (const void *)&check_Terminate,
    (const void *)&check_Reset, (const void *)&check_GetFloat32,
    (const void *)&check_GetFloat64, (const void *)&check_GetInt8,
    (const void *)&check_GetUInt8, (const void *)&check_GetInt16,
    (const void *)&check_GetUInt16, (const void *)&check_GetInt32,
    (const void *)&check_GetUInt32, (const void *)&check_GetInt64,
    (const void *)&check_GetUInt64, (const void *)&check_GetBoolean,
    (const void *)&check_GetString, (const void *)&check_GetBinary,
    (const void *)&check_GetClock, (const void *)&check_SetFloat32,
    (const void *)&check_SetFloat64, (const void *)&check_SetInt8,
    (const void *)&check_SetUInt8, (const void *)&check_SetInt16,
    (const void *)&check_SetUInt16, (const void *)&check_SetInt32,
    (const void *)&check_SetUInt32, (const void *)&check_SetInt64,
    (const void *)&check_SetUInt64, (const void *)&check_SetBoolean,
    (const void *)&check_SetString, (const void *)&check_SetBinary,
    (const void *)&check_SetClock, (const void *)&check_GetNumberOfVariableDependencies,
    (const void *)&check_GetVariableDependencies, (const void *)&check_GetFMUState,
    (const void *)&check_SetFMUState, (const void *)&check_FreeFMUState,
    (const void *)&check_SerializedFMUStateSize, (const void *)&check_SerializeFMUState,
    (const void *)&check_DeserializeFMUState, (const void *)&check_GetDirectionalDerivative,
    (const void *)&check_GetAdjointDerivative, (const void *)&check_EnterConfigurationMode,
    (const void *)&check_ExitConfigurationMode, (const void *)&check_GetIntervalDecimal,
    (const void *)&check_GetIntervalFraction, (const void *)&check_GetShiftDecimal,
    (const void *)&check_GetShiftFraction, (const void *)&check_SetIntervalDecimal,
    (const void *)&check_SetIntervalFraction, (const void *)&check_SetShiftDecimal,
    (const void *)&check_SetShiftFraction, (const void *)&check_EvaluateDiscreteStates,
    (const void *)&check_UpdateDiscreteStates, (const void *)&check_EnterContinuousTimeMode,
    (const void *)&check_CompletedIntegratorStep, (const void *)&check_SetTime,
    (const void *)&check_SetContinuousStates, (const void *)&check_GetContinuousStateDerivatives,
    (const void *)&check_GetEventIndicators, (const void *)&check_GetContinuousStates,
    (const void *)&check_GetNominalsOfContinuousStates, (const void *)&check_GetNumberOfEventIndicators,
    (const void *)&check_GetNumberOfContinuousStates, (const void *)&check_EnterStepMode,
    (const void *)&check_GetOutputDerivatives, (const void *)&check_DoStep,
    (const void *)&check_ActivateModelPartition, (const void *)&check_LogMessageCallback_type,
    (const void *)&check_IntermediateUpdateCallback_type, (const void *)&check_ClockUpdateCallback_type,
    (const void *)&check_LockPreemptionCallback_type, (const void *)&check_UnlockPreemptionCallback_type,
};
_Static_assert(sizeof(all_checked) / sizeof(all_checked[0]) == 75 + 5, "75 functions + the 5 callback types");
