//! The FMI 2.0 C ABI. [`export_fmi2!`](crate::export_fmi2) is the table of every `fmi2*`
//! symbol for one model type: each row names the function, its fmi-sys type and the glue
//! function it forwards to; the arms of [`crate::boundary`] define the symbols and check
//! each signature against the standard's function type. The glue functions here are the
//! FMI 2.0-only ones; the calls both versions share are in [`crate::boundary`].
//!
//! # Safety
//! The contract of every function here is the one in the [`crate::boundary`] docs (FMI 2.0,
//! 2.1): a component is NULL or live, an array of length `n` is NULL or holds `n` elements,
//! a string is NULL or NUL-terminated.
#![allow(non_snake_case, clippy::too_many_arguments)]

use crate::boundary::{leak, with_version};
use crate::codes::Status;
use crate::instance::{self, Instance};
use crate::sys::*;
use crate::Model;

/// # Safety
/// The string and callback arguments keep the contract of the module docs.
pub unsafe fn instantiate<M: Model>(
    name: fmi2String,
    ty: fmi2Type,
    guid: fmi2String,
    res: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: strings NULL or NUL-terminated, `functions` NULL or the master's callbacks
    // (this function's contract, which is instantiate's).
    leak(|| unsafe { instance::instantiate::<M>(name, ty, guid, res, functions, visible, logging) })
}

/// fmi2GetRealStatus / fmi2GetBooleanStatus: `f` writes the status value.
///
/// # Safety
/// `c` keeps the component contract; `value` is NULL or points to a writable `T`.
pub unsafe fn status<M: Model, T>(
    call: &'static str,
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut T,
    f: impl FnOnce(&mut Instance<M>, fmi2StatusKind, &mut T) -> Status,
) -> Status {
    // SAFETY: `c` keeps the component contract; `value` is NULL (refused by as_mut) or
    // writable (this function's contract).
    unsafe {
        with_version::<M>(c, call, false, |i| match value.as_mut() {
            Some(v) => f(i, kind, v),
            None => i.error(call, "value pointer is NULL"),
        })
    }
}

pub const WHY_ME: &str =
    "this is a Co-Simulation-only FMU (the modelDescription has no ModelExchange element)";
pub const WHY_DIR: &str = "providesDirectionalDerivative is false";
pub const WHY_INTERP: &str = "canInterpolateInputs is false";
pub const WHY_OUTDER: &str = "maxOutputDerivativeOrder is 0";
pub const WHY_ASYNC: &str = "fmi2DoStep never returns fmi2Pending (canRunAsynchronuously is \
                             false), so there is no pending step";
pub const WHY_STATUS: &str = "only fmi2GetRealStatus(fmi2LastSuccessfulTime) and \
                              fmi2GetBooleanStatus(fmi2Terminated) are provided";

/// Export every `fmi2*` symbol of FMI 2.0 for the model type `$m`, each checked against its
/// fmi-sys function type (the arms are in [`crate::boundary`]).
#[macro_export]
macro_rules! export_fmi2 {
    ($m:ty) => {
        $crate::__fmi_export! { @module __fmi2_exports, $m, sys, export, FMI2, fmi2Component,
            fmi2Status, fmi2Boolean, fmi2ValueReference;
            type R = fmi2Real;

            x!(@str fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE = c"default");
            x!(@str fmi2GetVersion: fmi2GetVersionTYPE = c"2.0");
            x!(@k fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE
                (c: C, on: B, n: usize, cats: *const fmi2String) -> S
                => set_debug_logging(c, on != 0, n, cats));
            x!(@fn fmi2Instantiate: fmi2InstantiateTYPE (
                name: fmi2String, ty: fmi2Type, guid: fmi2String, res: fmi2String,
                f: *const fmi2CallbackFunctions, vis: B, log: B,
            ) -> C => e::instantiate::<M>(name, ty, guid, res, f, vis, log));
            x!(@k fmi2FreeInstance: fmi2FreeInstanceTYPE (c: C) => free_instance(c));
            x!(@with fmi2SetupExperiment: fmi2SetupExperimentTYPE
                (td: B, tol: R, start: R, sd: B, stop: R)
                |i, call| i.setup_experiment(call, td != 0, tol, start, sd != 0, stop));
            x!(@mode fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE
                => enter_initialization_mode);
            x!(@mode fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE
                => exit_initialization_mode);
            x!(@mode fmi2Terminate: fmi2TerminateTYPE => terminate);
            x!(@mode fmi2Reset: fmi2ResetTYPE => reset);

            x!(@access2_types
                fmi2GetReal fmi2GetRealTYPE fmi2SetReal fmi2SetRealTYPE R => get_real, set_real;
                fmi2GetInteger fmi2GetIntegerTYPE fmi2SetInteger fmi2SetIntegerTYPE fmi2Integer
                    => get_integer, set_integer;
                fmi2GetBoolean fmi2GetBooleanTYPE fmi2SetBoolean fmi2SetBooleanTYPE B
                    => get_boolean, set_boolean;
                fmi2GetString fmi2GetStringTYPE fmi2SetString fmi2SetStringTYPE fmi2String
                    => get_string, set_string;
            );

            x!(@fmu_states
                fmi2GetFMUstate fmi2GetFMUstateTYPE fmi2SetFMUstate fmi2SetFMUstateTYPE
                fmi2FreeFMUstate fmi2FreeFMUstateTYPE
                fmi2SerializedFMUstateSize fmi2SerializedFMUstateSizeTYPE
                fmi2SerializeFMUstate fmi2SerializeFMUstateTYPE
                fmi2DeSerializeFMUstate fmi2DeSerializeFMUstateTYPE; fmi2FMUstate, fmi2Byte);
            x!(@unsupported fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE (
                _u: Vr, _nu: usize, _z: Vr, _nz: usize, _dv: *const R, _dz: *mut R
            ) WHY_DIR);

            // Model Exchange: not provided.
            x!(@unsupported fmi2EnterEventMode: fmi2EnterEventModeTYPE () WHY_ME);
            x!(@unsupported fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE
                (_i: *mut fmi2EventInfo) WHY_ME);
            x!(@unsupported fmi2SetTime: fmi2SetTimeTYPE (_t: R) WHY_ME);
            x!(@unsupported fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE ()
                WHY_ME);
            x!(@unsupported fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE
                (_n: B, _e: *mut B, _t: *mut B) WHY_ME);
            x!(@unsupported fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE
                (_x: *const R, _n: usize) WHY_ME);
            x!(@unsupported fmi2GetDerivatives: fmi2GetDerivativesTYPE
                (_x: *mut R, _n: usize) WHY_ME);
            x!(@unsupported fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE
                (_x: *mut R, _n: usize) WHY_ME);
            x!(@unsupported fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE
                (_x: *mut R, _n: usize) WHY_ME);
            x!(@unsupported fmi2GetNominalsOfContinuousStates:
                fmi2GetNominalsOfContinuousStatesTYPE (_x: *mut R, _n: usize) WHY_ME);

            // Co-Simulation.
            x!(@unsupported fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE
                (_vr: Vr, _n: usize, _o: *const fmi2Integer, _v: *const R) WHY_INTERP);
            x!(@unsupported fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE
                (_vr: Vr, _n: usize, _o: *const fmi2Integer, _v: *mut R) WHY_OUTDER);
            x!(@with fmi2DoStep: fmi2DoStepTYPE (t: R, h: R, _p: B)
                |i, call| i.do_step(call, t, h, true));
            x!(@unsupported fmi2CancelStep: fmi2CancelStepTYPE () WHY_ASYNC);
            x!(@unsupported fmi2GetStatus: fmi2GetStatusTYPE
                (_k: fmi2StatusKind, _v: *mut S) WHY_STATUS);
            x!(@fn fmi2GetRealStatus: fmi2GetRealStatusTYPE (c: C, k: fmi2StatusKind, v: *mut R)
                -> S => e::status::<M, R>(stringify!(fmi2GetRealStatus), c, k, v,
                    |i, k, v| i.get_real_status(k, v)));
            x!(@unsupported fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE
                (_k: fmi2StatusKind, _v: *mut fmi2Integer) WHY_STATUS);
            x!(@fn fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE
                (c: C, k: fmi2StatusKind, v: *mut B)
                -> S => e::status::<M, B>(stringify!(fmi2GetBooleanStatus), c, k, v,
                    |i, k, v| i.get_boolean_status(k, v)));
            x!(@unsupported fmi2GetStringStatus: fmi2GetStringStatusTYPE
                (_k: fmi2StatusKind, _v: *mut fmi2String) WHY_STATUS);
        }
    };
}
