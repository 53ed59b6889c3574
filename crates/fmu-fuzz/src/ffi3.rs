//! The FMI 3.0 side of an FMU's shared library: every function of `fmi3Functions.h`, resolved
//! with libloading from the same library as the FMI 2.0 [`crate::ffi::Api`], and the logger
//! an importer gives to `fmi3Instantiate*` (its `instanceEnvironment` is a [`LogSink`]).

use crate::ffi::{api, text, LogEntry, LogSink};
use fmi_sys::fmi3::*;

/// fmi3Status values (fmi3PlatformTypes.h): fmu-support's codes, FMI 3.0 has no Pending.
pub use fmu_support::status::{
    status_name3, DISCARD as DISCARD3, ERROR as ERROR3, FATAL as FATAL3, OK as OK3,
    WARNING as WARNING3,
};
const _: [fmi3Status; 5] = [OK3, WARNING3, DISCARD3, ERROR3, FATAL3];
const _: () = assert!(
    OK3 == fmi3Status_fmi3OK
        && WARNING3 == fmi3Status_fmi3Warning
        && DISCARD3 == fmi3Status_fmi3Discard
        && ERROR3 == fmi3Status_fmi3Error
        && FATAL3 == fmi3Status_fmi3Fatal
);

api! {
    /// Every fmi3* function of one loaded FMU library.
    Api3;
    get_version: fmi3GetVersionTYPE = b"fmi3GetVersion\0",
    set_debug_logging: fmi3SetDebugLoggingTYPE = b"fmi3SetDebugLogging\0",
    instantiate_me: fmi3InstantiateModelExchangeTYPE = b"fmi3InstantiateModelExchange\0",
    instantiate_cs: fmi3InstantiateCoSimulationTYPE = b"fmi3InstantiateCoSimulation\0",
    instantiate_se:
        fmi3InstantiateScheduledExecutionTYPE = b"fmi3InstantiateScheduledExecution\0",
    free_instance: fmi3FreeInstanceTYPE = b"fmi3FreeInstance\0",
    enter_initialization_mode: fmi3EnterInitializationModeTYPE = b"fmi3EnterInitializationMode\0",
    exit_initialization_mode: fmi3ExitInitializationModeTYPE = b"fmi3ExitInitializationMode\0",
    enter_event_mode: fmi3EnterEventModeTYPE = b"fmi3EnterEventMode\0",
    terminate: fmi3TerminateTYPE = b"fmi3Terminate\0",
    reset: fmi3ResetTYPE = b"fmi3Reset\0",
    get_float32: fmi3GetFloat32TYPE = b"fmi3GetFloat32\0",
    get_float64: fmi3GetFloat64TYPE = b"fmi3GetFloat64\0",
    get_int8: fmi3GetInt8TYPE = b"fmi3GetInt8\0",
    get_uint8: fmi3GetUInt8TYPE = b"fmi3GetUInt8\0",
    get_int16: fmi3GetInt16TYPE = b"fmi3GetInt16\0",
    get_uint16: fmi3GetUInt16TYPE = b"fmi3GetUInt16\0",
    get_int32: fmi3GetInt32TYPE = b"fmi3GetInt32\0",
    get_uint32: fmi3GetUInt32TYPE = b"fmi3GetUInt32\0",
    get_int64: fmi3GetInt64TYPE = b"fmi3GetInt64\0",
    get_uint64: fmi3GetUInt64TYPE = b"fmi3GetUInt64\0",
    get_boolean: fmi3GetBooleanTYPE = b"fmi3GetBoolean\0",
    get_string: fmi3GetStringTYPE = b"fmi3GetString\0",
    get_binary: fmi3GetBinaryTYPE = b"fmi3GetBinary\0",
    get_clock: fmi3GetClockTYPE = b"fmi3GetClock\0",
    set_float32: fmi3SetFloat32TYPE = b"fmi3SetFloat32\0",
    set_float64: fmi3SetFloat64TYPE = b"fmi3SetFloat64\0",
    set_int8: fmi3SetInt8TYPE = b"fmi3SetInt8\0",
    set_uint8: fmi3SetUInt8TYPE = b"fmi3SetUInt8\0",
    set_int16: fmi3SetInt16TYPE = b"fmi3SetInt16\0",
    set_uint16: fmi3SetUInt16TYPE = b"fmi3SetUInt16\0",
    set_int32: fmi3SetInt32TYPE = b"fmi3SetInt32\0",
    set_uint32: fmi3SetUInt32TYPE = b"fmi3SetUInt32\0",
    set_int64: fmi3SetInt64TYPE = b"fmi3SetInt64\0",
    set_uint64: fmi3SetUInt64TYPE = b"fmi3SetUInt64\0",
    set_boolean: fmi3SetBooleanTYPE = b"fmi3SetBoolean\0",
    set_string: fmi3SetStringTYPE = b"fmi3SetString\0",
    set_binary: fmi3SetBinaryTYPE = b"fmi3SetBinary\0",
    set_clock: fmi3SetClockTYPE = b"fmi3SetClock\0",
    get_number_of_variable_dependencies:
        fmi3GetNumberOfVariableDependenciesTYPE = b"fmi3GetNumberOfVariableDependencies\0",
    get_variable_dependencies:
        fmi3GetVariableDependenciesTYPE = b"fmi3GetVariableDependencies\0",
    get_fmu_state: fmi3GetFMUStateTYPE = b"fmi3GetFMUState\0",
    set_fmu_state: fmi3SetFMUStateTYPE = b"fmi3SetFMUState\0",
    free_fmu_state: fmi3FreeFMUStateTYPE = b"fmi3FreeFMUState\0",
    serialized_fmu_state_size: fmi3SerializedFMUStateSizeTYPE = b"fmi3SerializedFMUStateSize\0",
    serialize_fmu_state: fmi3SerializeFMUStateTYPE = b"fmi3SerializeFMUState\0",
    deserialize_fmu_state: fmi3DeserializeFMUStateTYPE = b"fmi3DeserializeFMUState\0",
    get_directional_derivative:
        fmi3GetDirectionalDerivativeTYPE = b"fmi3GetDirectionalDerivative\0",
    get_adjoint_derivative: fmi3GetAdjointDerivativeTYPE = b"fmi3GetAdjointDerivative\0",
    enter_configuration_mode: fmi3EnterConfigurationModeTYPE = b"fmi3EnterConfigurationMode\0",
    exit_configuration_mode: fmi3ExitConfigurationModeTYPE = b"fmi3ExitConfigurationMode\0",
    get_interval_decimal: fmi3GetIntervalDecimalTYPE = b"fmi3GetIntervalDecimal\0",
    get_interval_fraction: fmi3GetIntervalFractionTYPE = b"fmi3GetIntervalFraction\0",
    get_shift_decimal: fmi3GetShiftDecimalTYPE = b"fmi3GetShiftDecimal\0",
    get_shift_fraction: fmi3GetShiftFractionTYPE = b"fmi3GetShiftFraction\0",
    set_interval_decimal: fmi3SetIntervalDecimalTYPE = b"fmi3SetIntervalDecimal\0",
    set_interval_fraction: fmi3SetIntervalFractionTYPE = b"fmi3SetIntervalFraction\0",
    set_shift_decimal: fmi3SetShiftDecimalTYPE = b"fmi3SetShiftDecimal\0",
    set_shift_fraction: fmi3SetShiftFractionTYPE = b"fmi3SetShiftFraction\0",
    evaluate_discrete_states: fmi3EvaluateDiscreteStatesTYPE = b"fmi3EvaluateDiscreteStates\0",
    update_discrete_states: fmi3UpdateDiscreteStatesTYPE = b"fmi3UpdateDiscreteStates\0",
    enter_continuous_time_mode:
        fmi3EnterContinuousTimeModeTYPE = b"fmi3EnterContinuousTimeMode\0",
    completed_integrator_step: fmi3CompletedIntegratorStepTYPE = b"fmi3CompletedIntegratorStep\0",
    set_time: fmi3SetTimeTYPE = b"fmi3SetTime\0",
    set_continuous_states: fmi3SetContinuousStatesTYPE = b"fmi3SetContinuousStates\0",
    get_continuous_state_derivatives:
        fmi3GetContinuousStateDerivativesTYPE = b"fmi3GetContinuousStateDerivatives\0",
    get_event_indicators: fmi3GetEventIndicatorsTYPE = b"fmi3GetEventIndicators\0",
    get_continuous_states: fmi3GetContinuousStatesTYPE = b"fmi3GetContinuousStates\0",
    get_nominals_of_continuous_states:
        fmi3GetNominalsOfContinuousStatesTYPE = b"fmi3GetNominalsOfContinuousStates\0",
    get_number_of_event_indicators:
        fmi3GetNumberOfEventIndicatorsTYPE = b"fmi3GetNumberOfEventIndicators\0",
    get_number_of_continuous_states:
        fmi3GetNumberOfContinuousStatesTYPE = b"fmi3GetNumberOfContinuousStates\0",
    enter_step_mode: fmi3EnterStepModeTYPE = b"fmi3EnterStepMode\0",
    get_output_derivatives: fmi3GetOutputDerivativesTYPE = b"fmi3GetOutputDerivatives\0",
    do_step: fmi3DoStepTYPE = b"fmi3DoStep\0",
    activate_model_partition: fmi3ActivateModelPartitionTYPE = b"fmi3ActivateModelPartition\0",
}

/// The FMI 3.0 logger (not printf-style: the message is plain text; no instance name is
/// passed, the environment tells the instance).
unsafe extern "C" fn logger3(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the LogSink passed as instanceEnvironment; it outlives the instance.
    let sink = unsafe { &*(env as *const LogSink) };
    sink.push(LogEntry {
        instance: String::new(),
        status,
        // SAFETY: NUL-terminated strings from the FMU.
        category: unsafe { text(category) },
        // SAFETY: as above.
        message: unsafe { text(message) },
    });
}

/// The logger to pass to fmi3Instantiate*, with the sink as its `instanceEnvironment`.
pub fn logger3_for(sink: &LogSink) -> (fmi3LogMessageCallback, fmi3InstanceEnvironment) {
    (Some(logger3), sink as *const LogSink as fmi3InstanceEnvironment)
}
