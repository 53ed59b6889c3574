//! The FMI 3.0 side of an FMU's shared library: every function of `fmi3Functions.h`, resolved
//! with libloading from the same library as the FMI 2.0 [`crate::ffi::Api`], and the logger
//! an importer gives to `fmi3Instantiate*` (fmu-support's; its `instanceEnvironment` is a
//! [`LogSink`]).

use crate::ffi::{api, LogSink};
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
    Api3(Fmi3Binding, fmi3Byte);
    states: fmi3GetFMUState fmi3SetFMUState fmi3FreeFMUState fmi3SerializedFMUStateSize
        fmi3SerializeFMUState fmi3DeserializeFMUState;
    fmi3GetVersion fmi3SetDebugLogging fmi3InstantiateModelExchange fmi3InstantiateCoSimulation
    fmi3InstantiateScheduledExecution fmi3FreeInstance fmi3EnterInitializationMode
    fmi3ExitInitializationMode fmi3EnterEventMode fmi3Terminate fmi3Reset fmi3GetFloat32
    fmi3GetFloat64 fmi3GetInt8 fmi3GetUInt8 fmi3GetInt16 fmi3GetUInt16 fmi3GetInt32
    fmi3GetUInt32 fmi3GetInt64 fmi3GetUInt64 fmi3GetBoolean fmi3GetString fmi3GetBinary
    fmi3GetClock fmi3SetFloat32 fmi3SetFloat64 fmi3SetInt8 fmi3SetUInt8 fmi3SetInt16
    fmi3SetUInt16 fmi3SetInt32 fmi3SetUInt32 fmi3SetInt64 fmi3SetUInt64 fmi3SetBoolean
    fmi3SetString fmi3SetBinary fmi3SetClock fmi3GetNumberOfVariableDependencies
    fmi3GetVariableDependencies fmi3GetDirectionalDerivative fmi3GetAdjointDerivative
    fmi3EnterConfigurationMode fmi3ExitConfigurationMode fmi3GetIntervalDecimal
    fmi3GetIntervalFraction fmi3GetShiftDecimal fmi3GetShiftFraction fmi3SetIntervalDecimal
    fmi3SetIntervalFraction fmi3SetShiftDecimal fmi3SetShiftFraction
    fmi3EvaluateDiscreteStates fmi3UpdateDiscreteStates fmi3EnterContinuousTimeMode
    fmi3CompletedIntegratorStep fmi3SetTime fmi3SetContinuousStates
    fmi3GetContinuousStateDerivatives fmi3GetEventIndicators fmi3GetContinuousStates
    fmi3GetNominalsOfContinuousStates fmi3GetNumberOfEventIndicators
    fmi3GetNumberOfContinuousStates fmi3EnterStepMode fmi3GetOutputDerivatives fmi3DoStep
    fmi3ActivateModelPartition
}

/// fmu-support's FMI 3.0 logger, as fmi-sys's types (checked here).
pub use fmu_support::callbacks::logger3_for;
const _: fn(&LogSink) -> (fmi3LogMessageCallback, fmi3InstanceEnvironment) = logger3_for;
