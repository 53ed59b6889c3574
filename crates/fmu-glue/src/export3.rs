//! The FMI 3.0 C ABI. [`export_fmi3!`](crate::export_fmi3) is the table of every function
//! of `fmi3Functions.h` for one model type: each row names the function, its fmi-sys type
//! and the glue function it forwards to; the arms of [`crate::boundary`] define the symbols
//! and check each signature against the standard's function type. The shared library
//! exports both versions; the FMU's modelDescription.xml says which one an importer uses.
//!
//! # Safety
//! The contract of every function here is the one in the [`crate::boundary`] docs (FMI 3.0,
//! 2.2.3): an instance is NULL or a live value of fmi3Instantiate* of this library; an array
//! of length `n` is NULL or points to `n` elements (writable for outputs); a string is NULL
//! or NUL-terminated; a pointer to a result is NULL or writable.
#![allow(non_snake_case, clippy::too_many_arguments)]

use crate::boundary::{leak, with_version};
use crate::codes::{Status, ERROR, OK};
use crate::fmi3::{instantiate as make, Instantiate};
use crate::instance::{Instance, Interface, MASK_GET, MASK_SET};
use crate::pointers::{slice, slice_mut};
use crate::sys3::*;
use crate::Model;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// fmi3InstantiateCoSimulation and fmi3InstantiateScheduledExecution.
///
/// # Safety
/// The strings are NULL or NUL-terminated; `logger` is NULL or the importer's, callable with
/// `env` (module docs).
pub unsafe fn instantiate<M: Model>(
    call: &'static str,
    interface: Interface,
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: bool,
    n_intermediate: usize,
    environment: fmi3InstanceEnvironment,
    logger: fmi3LogMessageCallback,
) -> fmi3Instance {
    let a = Instantiate {
        call,
        instance_name: name,
        token,
        resource_path,
        logging_on,
        environment,
        logger,
        interface,
        n_intermediate,
    };
    // SAFETY: strings NULL or NUL-terminated, logger NULL or the importer's (this
    // function's contract, which is instantiate's).
    leak(|| unsafe { make::<M>(a) })
}

/// fmi3InstantiateModelExchange: this FMU has no Model Exchange interface.
///
/// # Safety
/// `logger` is NULL or the importer's, callable with `env` (module docs).
pub unsafe fn instantiate_me<M: Model>(
    env: fmi3InstanceEnvironment,
    logger: fmi3LogMessageCallback,
) -> fmi3Instance {
    let msg = format!(
        "fmi3InstantiateModelExchange: {} has no Model Exchange interface (Co-Simulation{})",
        M::MODEL_NAME,
        if M::CLOCKED { " and Scheduled Execution" } else { "" }
    );
    // SAFETY: logger NULL or the importer's, callable with env (this function's contract).
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe {
        crate::sink::log_raw3(logger, env, ERROR, "logStatusError", &msg)
    }));
    std::ptr::null_mut()
}

/// A typed get/set of a type this FMU has no variables of (Float32, the small integers,
/// String, Binary): nvr = 0 is a no-op, anything else names the first value reference.
///
/// # Safety
/// `c` keeps the instance contract; `vr` is NULL or points to `nvr` value references.
pub unsafe fn no_such_type<M: Model>(
    call: &'static str,
    ty: &'static str,
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    // SAFETY: `c` keeps the instance contract; `vr` NULL or `nvr` elements (this
    // function's contract).
    unsafe {
        with_version::<M>(c, call, true, |i| {
            // A get in the states of a get, a set in those of a set, as for the types the
            // FMU has.
            let mask = if call.starts_with("fmi3Get") { MASK_GET } else { MASK_SET };
            if let Err(s) = i.allowed(call, mask) {
                return s;
            }
            match slice(vr, nvr) {
                Some([]) => OK,
                Some([r, ..]) => i.error(
                    call,
                    &format!("unknown value reference {r}: this FMU has no {ty} variables"),
                ),
                None => i.error(call, "NULL value-reference array"),
            }
        })
    }
}

/// fmi3SetClock (`values` non-NULL) and fmi3GetClock (NULL: the clock is only read).
///
/// # Safety
/// `c` keeps the instance contract; `vr` and `values` are NULL or point to `nvr` elements.
pub unsafe fn clock<M: Model>(
    call: &'static str,
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: Option<*const fmi3Clock>,
) -> fmi3Status {
    // SAFETY: `c` keeps the instance contract; both arrays NULL or `nvr` elements.
    unsafe {
        with_version::<M>(c, call, true, |i| {
            match (slice(vr, nvr), values.map(|v| slice(v, nvr))) {
                (Some(r), None) => i.get_clock(call, r),
                (Some(r), Some(Some(v))) => i.set_clock(call, r, v),
                (None, None) => i.error(call, "NULL value-reference array"),
                _ => i.error(call, "NULL array"),
            }
        })
    }
}

/// fmi3GetIntervalDecimal (`qualifiers` non-NULL) and fmi3GetShiftDecimal (NULL).
///
/// # Safety
/// `c` keeps the instance contract; the arrays are NULL or point to `nvr` writable elements.
pub unsafe fn clock_timing<M: Model>(
    call: &'static str,
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    out: *mut f64,
    qualifiers: *mut fmi3IntervalQualifier,
    shift: bool,
) -> fmi3Status {
    // SAFETY: `c` keeps the instance contract; the arrays NULL or `nvr` elements.
    unsafe {
        with_version::<M>(c, call, true, |i| {
            let q = if shift { None } else { slice_mut(qualifiers, nvr) };
            match (slice(vr, nvr), slice_mut(out, nvr)) {
                (Some(r), Some(o)) if shift || q.is_some() => i.clock_timing(call, r, o, q, shift),
                _ => i.error(call, "NULL array"),
            }
        })
    }
}

/// fmi3UpdateDiscreteStates and fmi3DoStep: every result pointer NULL-checked, then `f`,
/// which returns the status and the time to write; the flags are all false (this FMU never
/// needs an event, terminates or returns early).
///
/// # Safety
/// `c` keeps the instance contract; every flag pointer and `time` is NULL or writable.
pub unsafe fn with_results<M: Model>(
    call: &'static str,
    c: fmi3Instance,
    flags: &[*mut bool],
    time: *mut f64,
    f: impl FnOnce(&mut Instance<M>) -> (Status, f64),
) -> fmi3Status {
    // SAFETY: `c` keeps the instance contract; each result pointer NULL (refused) or
    // writable (this function's contract).
    unsafe {
        with_version::<M>(c, call, true, |i| {
            if flags.iter().any(|p| p.is_null()) || time.is_null() {
                return i.error(call, "an output argument pointer is NULL");
            }
            let (s, t) = f(i);
            for p in flags {
                **p = false;
            }
            *time = t;
            s
        })
    }
}

pub const WHY_ME: &str = "this FMU has no Model Exchange interface";
pub const WHY_DER: &str = "providesDirectionalDerivatives and providesAdjointDerivatives are false";
pub const WHY_DEPS: &str = "the dependencies are in modelDescription.xml <ModelStructure>";
pub const WHY_CONFIG: &str = "this FMU has no structural parameters";
pub const WHY_FRACTION: &str = "the clock has supportsFraction = false; use the Decimal calls";
pub const WHY_SET_CLOCK_TIMING: &str =
    "`sample_clock` takes its interval from the parameter `sample_time` (set it in the \
     initialization mode); it has no intervalDecimal to override";
pub const WHY_EVAL: &str = "providesEvaluateDiscreteStates is false";
pub const WHY_OUTDER: &str = "maxOutputDerivativeOrder is 0";

/// Export every function of `fmi3Functions.h` for the model type `$m`, each checked against
/// its fmi-sys function type (the arms are in [`crate::boundary`]).
#[macro_export]
macro_rules! export_fmi3 {
    ($m:ty) => {
        $crate::__fmi_export! { @module __fmi3_exports, $m, sys3, export3, FMI3, fmi3Instance,
            fmi3Status, fmi3Boolean, fmi3ValueReference;
            type F = fmi3Float64;
            type F32 = fmi3Float32;
            type U = fmi3UInt64;
            type Str = fmi3String;
            type Env = fmi3InstanceEnvironment;
            type Log = fmi3LogMessageCallback;
            type Q = fmi3IntervalQualifier;

            x!(@str fmi3GetVersion: fmi3GetVersionTYPE = c"3.0");
            x!(@k fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE
                (c: C, on: B, n: usize, cats: *const Str) -> S
                => set_debug_logging(c, on, n, cats));
            x!(@fn fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE
                (_name: Str, _token: Str, _res: Str, _vis: B, _log: B, env: Env, logger: Log)
                -> C => e::instantiate_me::<M>(env, logger));
            x!(@fn fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE (
                name: Str, token: Str, res: Str, _vis: B, log: B, event_mode_used: B,
                _early_return_allowed: B, _required: Vr, n_required: usize, env: Env,
                logger: Log, _intermediate: fmi3IntermediateUpdateCallback,
            ) -> C => e::instantiate::<M>(
                "fmi3InstantiateCoSimulation",
                $crate::instance::Interface::CoSimulation { event_mode_used },
                name, token, res, log, n_required, env, logger,
            ));
            x!(@fn fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE (
                name: Str, token: Str, res: Str, _vis: B, log: B, env: Env, logger: Log,
                _clock_update: fmi3ClockUpdateCallback, _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> C => e::instantiate::<M>(
                "fmi3InstantiateScheduledExecution",
                $crate::instance::Interface::ScheduledExecution,
                name, token, res, log, 0, env, logger,
            ));
            x!(@k fmi3FreeInstance: fmi3FreeInstanceTYPE (c: C) => free_instance(c));

            x!(@with fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE
                (td: B, tol: F, start: F, sd: B, stop: F)
                |i, call| i.enter_initialization_mode3(
                    call, td.then_some(tol), start, sd.then_some(stop)
                ));
            x!(@mode fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE
                => exit_initialization_mode);
            x!(@mode fmi3EnterEventMode: fmi3EnterEventModeTYPE => enter_event_mode);
            x!(@mode fmi3Terminate: fmi3TerminateTYPE => terminate);
            x!(@mode fmi3Reset: fmi3ResetTYPE => reset);
            x!(@mode fmi3EnterStepMode: fmi3EnterStepModeTYPE => enter_step_mode);

            x!(@access3 fmi3GetFloat64: fmi3GetFloat64TYPE, *mut F => get_float64);
            x!(@access3 fmi3GetInt32: fmi3GetInt32TYPE, *mut fmi3Int32 => get_int32);
            x!(@access3 fmi3GetInt64: fmi3GetInt64TYPE, *mut fmi3Int64 => get_int64);
            x!(@access3 fmi3GetBoolean: fmi3GetBooleanTYPE, *mut B => get_boolean3);
            x!(@access3 fmi3SetFloat64: fmi3SetFloat64TYPE, *const F => set_float64);
            x!(@access3 fmi3SetInt32: fmi3SetInt32TYPE, *const fmi3Int32 => set_int32);
            x!(@access3 fmi3SetInt64: fmi3SetInt64TYPE, *const fmi3Int64 => set_int64);
            x!(@access3 fmi3SetBoolean: fmi3SetBooleanTYPE, *const B => set_boolean3);
            x!(@none_types
                Float32 fmi3GetFloat32 fmi3GetFloat32TYPE fmi3SetFloat32 fmi3SetFloat32TYPE F32;
                Int8 fmi3GetInt8 fmi3GetInt8TYPE fmi3SetInt8 fmi3SetInt8TYPE fmi3Int8;
                UInt8 fmi3GetUInt8 fmi3GetUInt8TYPE fmi3SetUInt8 fmi3SetUInt8TYPE fmi3UInt8;
                Int16 fmi3GetInt16 fmi3GetInt16TYPE fmi3SetInt16 fmi3SetInt16TYPE fmi3Int16;
                UInt16 fmi3GetUInt16 fmi3GetUInt16TYPE fmi3SetUInt16 fmi3SetUInt16TYPE fmi3UInt16;
                UInt32 fmi3GetUInt32 fmi3GetUInt32TYPE fmi3SetUInt32 fmi3SetUInt32TYPE fmi3UInt32;
                UInt64 fmi3GetUInt64 fmi3GetUInt64TYPE fmi3SetUInt64 fmi3SetUInt64TYPE U;
                String fmi3GetString fmi3GetStringTYPE fmi3SetString fmi3SetStringTYPE Str;
            );
            x!(@none fmi3GetBinary: fmi3GetBinaryTYPE
                (_sizes: *mut usize, _v: *mut fmi3Binary, _n: usize) "Binary");
            x!(@none fmi3SetBinary: fmi3SetBinaryTYPE
                (_sizes: *const usize, _v: *const fmi3Binary, _n: usize) "Binary");
            x!(@fn fmi3GetClock: fmi3GetClockTYPE (c: C, vr: Vr, nvr: usize, _v: *mut fmi3Clock)
                -> S => e::clock::<M>("fmi3GetClock", c, vr, nvr, None));
            x!(@fn fmi3SetClock: fmi3SetClockTYPE (c: C, vr: Vr, nvr: usize, v: *const fmi3Clock)
                -> S => e::clock::<M>("fmi3SetClock", c, vr, nvr, Some(v)));

            x!(@unsupported fmi3GetNumberOfVariableDependencies:
                fmi3GetNumberOfVariableDependenciesTYPE
                (_vr: fmi3ValueReference, _n: *mut usize) WHY_DEPS);
            x!(@unsupported fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE (
                _dependent: fmi3ValueReference, _ei: *mut usize,
                _independents: *mut fmi3ValueReference, _eii: *mut usize,
                _kinds: *mut fmi3DependencyKind, _n: usize
            ) WHY_DEPS);

            x!(@fmu_states
                fmi3GetFMUState fmi3GetFMUStateTYPE fmi3SetFMUState fmi3SetFMUStateTYPE
                fmi3FreeFMUState fmi3FreeFMUStateTYPE
                fmi3SerializedFMUStateSize fmi3SerializedFMUStateSizeTYPE
                fmi3SerializeFMUState fmi3SerializeFMUStateTYPE
                fmi3DeserializeFMUState fmi3DeserializeFMUStateTYPE; fmi3FMUState, fmi3Byte);

            x!(@unsupported fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE (
                _u: Vr, _nu: usize, _k: Vr, _nk: usize, _seed: *const F, _ns: usize,
                _sens: *mut F, _nsens: usize
            ) WHY_DER);
            x!(@unsupported fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE (
                _u: Vr, _nu: usize, _k: Vr, _nk: usize, _seed: *const F, _ns: usize,
                _sens: *mut F, _nsens: usize
            ) WHY_DER);
            x!(@unsupported fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE ()
                WHY_CONFIG);
            x!(@unsupported fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE ()
                WHY_CONFIG);

            x!(@fn fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE
                (c: C, vr: Vr, nvr: usize, out: *mut F, q: *mut Q) -> S
                => e::clock_timing::<M>("fmi3GetIntervalDecimal", c, vr, nvr, out, q, false));
            x!(@fn fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE
                (c: C, vr: Vr, nvr: usize, out: *mut F) -> S
                => e::clock_timing::<M>(
                    "fmi3GetShiftDecimal", c, vr, nvr, out, std::ptr::null_mut(), true
                ));
            x!(@unsupported fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE
                (_vr: Vr, _nvr: usize, _counters: *mut U, _res: *mut U, _q: *mut Q)
                WHY_FRACTION);
            x!(@unsupported fmi3GetShiftFraction: fmi3GetShiftFractionTYPE
                (_vr: Vr, _nvr: usize, _counters: *mut U, _res: *mut U) WHY_FRACTION);
            x!(@unsupported fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE
                (_vr: Vr, _nvr: usize, _v: *const F) WHY_SET_CLOCK_TIMING);
            x!(@unsupported fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE
                (_vr: Vr, _nvr: usize, _v: *const F) WHY_SET_CLOCK_TIMING);
            x!(@unsupported fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE
                (_vr: Vr, _nvr: usize, _counters: *const U, _res: *const U) WHY_FRACTION);
            x!(@unsupported fmi3SetShiftFraction: fmi3SetShiftFractionTYPE
                (_vr: Vr, _nvr: usize, _counters: *const U, _res: *const U) WHY_FRACTION);
            x!(@unsupported fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE ()
                WHY_EVAL);
            x!(@fn fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE (
                c: C, need: *mut B, term: *mut B, nominals: *mut B, values: *mut B,
                next_defined: *mut B, next: *mut F,
            ) -> S => e::with_results::<M>(
                "fmi3UpdateDiscreteStates", c, &[need, term, nominals, values, next_defined],
                next, |i| (i.update_discrete_states("fmi3UpdateDiscreteStates"), 0.0),
            ));

            // Model Exchange: not provided.
            x!(@unsupported fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE ()
                WHY_ME);
            x!(@unsupported fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE
                (_no_set: B, _enter: *mut B, _term: *mut B) WHY_ME);
            x!(@unsupported fmi3SetTime: fmi3SetTimeTYPE (_t: F) WHY_ME);
            x!(@unsupported fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE
                (_x: *const F, _n: usize) WHY_ME);
            x!(@unsupported fmi3GetContinuousStateDerivatives:
                fmi3GetContinuousStateDerivativesTYPE (_x: *mut F, _n: usize) WHY_ME);
            x!(@unsupported fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE
                (_n: *mut usize) WHY_ME);
            x!(@unsupported fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE
                (_x: *mut F, _n: usize) WHY_ME);
            x!(@unsupported fmi3GetNumberOfContinuousStates:
                fmi3GetNumberOfContinuousStatesTYPE (_n: *mut usize) WHY_ME);
            x!(@unsupported fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE
                (_x: *mut F, _n: usize) WHY_ME);
            x!(@unsupported fmi3GetNominalsOfContinuousStates:
                fmi3GetNominalsOfContinuousStatesTYPE (_x: *mut F, _n: usize) WHY_ME);

            // Co-Simulation and Scheduled Execution.
            x!(@unsupported fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE (
                _vr: Vr, _nvr: usize, _orders: *const fmi3Int32, _v: *mut F, _nv: usize
            ) WHY_OUTDER);
            x!(@fn fmi3DoStep: fmi3DoStepTYPE (
                c: C, t: F, h: F, _no_set_prior: B, event_needed: *mut B, term: *mut B,
                early: *mut B, last: *mut F,
            ) -> S => e::with_results::<M>(
                "fmi3DoStep", c, &[event_needed, term, early], last,
                |i| (i.do_step3("fmi3DoStep", t, h), i.last_successful_time),
            ));
            x!(@with fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE
                (clock: fmi3ValueReference, at: F)
                |i, call| i.activate_model_partition(call, clock, at));
        }
    };
}
