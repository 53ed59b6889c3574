//! The C ABI. [`export_fmi2!`] defines every `fmi2*` symbol for one model type; each one
//! forwards to a generic function here, which null-checks its pointers, wraps the work in
//! `catch_unwind` and turns a panic into `fmi2Fatal` with a logged message.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::instance::{
    self, instance, slice, slice_mut, strings, Instance, Snapshot, Status, ERROR, FATAL,
    MASK_FMU_STATE, MASK_SET, OK,
};
use crate::sys::*;
use crate::Model;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Run `f` on the instance behind `c`; null or dead pointers give fmi2Error, panics
/// fmi2Fatal (logged, instance moved to Error).
pub unsafe fn with<M: Model>(
    c: fmi2Component,
    call: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: forwarded FMI contract on `c`.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return ERROR;
    };
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => s,
        Err(_) => {
            let r = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above; the panicking borrow has ended.
                match unsafe { instance::<M>(c) } {
                    Some(i) => i.fatal(call, "internal error: a panic was caught at the FMI boundary; the instance is unusable (fmi2Reset or fmi2FreeInstance)"),
                    None => FATAL,
                }
            }));
            r.unwrap_or(FATAL)
        }
    }
}

pub fn types_platform() -> *const c_char {
    c"default".as_ptr()
}
pub fn version() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn fmi2Instantiate<M: Model>(
    name: fmi2String,
    ty: fmi2Type,
    guid: fmi2String,
    res: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: FMI contract on the arguments.
    let r = catch_unwind(AssertUnwindSafe(|| unsafe {
        instance::instantiate::<M>(name, ty, guid, res, functions, visible, logging)
    }));
    match r {
        Ok(Some(b)) => Box::into_raw(b) as fmi2Component,
        _ => std::ptr::null_mut(),
    }
}

pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: FMI contract: c came from fmi2Instantiate.
        if let Some(inst) = unsafe { instance::<M>(c) } {
            inst.event("freeing instance");
            // The standard: fmi2FreeInstance frees all memory the FMU allocated, FMU states
            // included.
            for p in std::mem::take(&mut inst.snapshots) {
                // SAFETY: every entry is a live Box<Snapshot> this instance allocated.
                unsafe {
                    (*p).invalidate();
                    drop(Box::from_raw(p));
                }
            }
            inst.invalidate();
            // SAFETY: the pointer is our Box, reclaimed exactly once (magic cleared above).
            drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
        }
    }));
}

pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    cats: *const fmi2String,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2SetDebugLogging", |i| match strings(cats, n) {
            Some(v) => i.set_debug_logging(on != 0, &v),
            None => i.error(
                "fmi2SetDebugLogging",
                &format!("nCategories = {n} but categories is NULL or holds a NULL entry"),
            ),
        })
    }
}

pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    tol_def: fmi2Boolean,
    tol: f64,
    start: f64,
    stop_def: fmi2Boolean,
    stop: f64,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |i| {
            i.setup_experiment(tol_def != 0, tol, start, stop_def != 0, stop)
        })
    }
}
pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: FMI contract.
    unsafe { with::<M>(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode()) }
}
pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: FMI contract.
    unsafe { with::<M>(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode()) }
}
pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: FMI contract.
    unsafe { with::<M>(c, "fmi2Terminate", |i| i.terminate()) }
}
pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: FMI contract.
    unsafe { with::<M>(c, "fmi2Reset", |i| i.reset()) }
}

macro_rules! getter {
    ($fname:ident, $call:literal, $t:ty, $method:ident) => {
        pub unsafe fn $fname<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            values: *mut $t,
        ) -> Status {
            // SAFETY: FMI contract; array pointers are checked against NULL with n.
            unsafe {
                with::<M>(c, $call, |i| {
                    if let Err(s) = i.before_get($call, n, values.is_null(), vr.is_null()) {
                        return s;
                    }
                    match (slice(vr, n), slice_mut(values, n)) {
                        (Some(r), Some(v)) => i.$method(r, v),
                        _ => i.error($call, "NULL array"),
                    }
                })
            }
        }
    };
}
getter!(fmi2GetReal, "fmi2GetReal", fmi2Real, get_real);
getter!(fmi2GetInteger, "fmi2GetInteger", fmi2Integer, get_integer);
getter!(fmi2GetBoolean, "fmi2GetBoolean", fmi2Boolean, get_boolean);

pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *mut fmi2String,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2GetString", |i| {
            if let Err(s) = i.before_get("fmi2GetString", n, values.is_null(), vr.is_null()) {
                return s;
            }
            match slice(vr, n) {
                Some(r) => i.get_string(r),
                None => ERROR,
            }
        })
    }
}

macro_rules! setter {
    ($fname:ident, $call:literal, $t:ty, $method:ident) => {
        pub unsafe fn $fname<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            values: *const $t,
        ) -> Status {
            // SAFETY: FMI contract; array pointers are checked against NULL with n.
            unsafe {
                with::<M>(c, $call, |i| {
                    if let Err(s) = i.allowed($call, MASK_SET) {
                        return s;
                    }
                    match (slice(vr, n), slice(values, n)) {
                        (Some(r), Some(v)) => i.$method(r, v),
                        _ => i.error(
                            $call,
                            &format!("nvr = {n} but the value or value-reference array is NULL"),
                        ),
                    }
                })
            }
        }
    };
}
setter!(fmi2SetReal, "fmi2SetReal", fmi2Real, set_real);
setter!(fmi2SetInteger, "fmi2SetInteger", fmi2Integer, set_integer);
setter!(fmi2SetBoolean, "fmi2SetBoolean", fmi2Boolean, set_boolean);

pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const fmi2String,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2SetString", |i| {
            if let Err(s) = i.allowed("fmi2SetString", MASK_SET) {
                return s;
            }
            if n > 0 && (vr.is_null() || values.is_null()) {
                return i.error(
                    "fmi2SetString",
                    &format!("nvr = {n} but the value or value-reference array is NULL"),
                );
            }
            match slice(vr, n) {
                Some([]) => OK,
                Some([r, ..]) => i.error(
                    "fmi2SetString",
                    &format!("unknown value reference {r}: this FMU has no String variables"),
                ),
                None => ERROR,
            }
        })
    }
}

pub unsafe fn fmi2GetFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    // SAFETY: FMI contract; `state` checked against NULL; a non-null *state is our Snapshot.
    unsafe {
        with::<M>(c, "fmi2GetFMUstate", |i| {
            if let Err(s) = i.allowed("fmi2GetFMUstate", MASK_FMU_STATE) {
                return s;
            }
            if state.is_null() {
                return i.error("fmi2GetFMUstate", "FMUstate pointer is NULL");
            }
            let bytes = i.snapshot_bytes();
            let old = *state as *mut Snapshot;
            if !old.is_null() && (*old).is_valid() {
                (*old).bytes = bytes;
            } else {
                let p = Box::into_raw(Snapshot::new(bytes));
                i.snapshots.push(p);
                *state = p as fmi2FMUstate;
            }
            i.event(&format!("FMU state saved at t = {}", i.time));
            OK
        })
    }
}

/// The snapshot behind an FMUstate handle, or None.
unsafe fn snapshot<'a>(s: fmi2FMUstate) -> Option<&'a mut Snapshot> {
    if s.is_null() {
        return None;
    }
    // SAFETY: FMI contract: handles come from fmi2GetFMUstate/fmi2DeSerializeFMUstate.
    let snap = unsafe { &mut *(s as *mut Snapshot) };
    if snap.is_valid() {
        Some(snap)
    } else {
        None
    }
}

pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2SetFMUstate", |i| {
            if let Err(s) = i.allowed("fmi2SetFMUstate", MASK_FMU_STATE) {
                return s;
            }
            let Some(snap) = snapshot(state) else {
                return i.error("fmi2SetFMUstate", "FMUstate is NULL or not a state of this FMU");
            };
            let bytes = snap.bytes.clone();
            match i.restore(&bytes) {
                Ok(()) => {
                    i.event(&format!("FMU state restored at t = {}", i.time));
                    OK
                }
                Err(m) => i.error("fmi2SetFMUstate", &m),
            }
        })
    }
}

pub unsafe fn fmi2FreeFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2FreeFMUstate", |i| {
            if state.is_null() {
                return i.error("fmi2FreeFMUstate", "FMUstate pointer is NULL");
            }
            if (*state).is_null() {
                return OK;
            }
            let Some(snap) = snapshot(*state) else {
                return i.error("fmi2FreeFMUstate", "FMUstate is not a state of this FMU");
            };
            let p = *state as *mut Snapshot;
            let Some(k) = i.snapshots.iter().position(|q| *q == p) else {
                return i.error("fmi2FreeFMUstate", "FMUstate was created by another instance of this FMU; free it with that instance (fmi2FreeInstance of that instance also frees it)");
            };
            i.snapshots.swap_remove(k);
            snap.invalidate();
            drop(Box::from_raw(p));
            *state = std::ptr::null_mut();
            OK
        })
    }
}

pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2SerializedFMUstateSize", |i| {
            if size.is_null() {
                return i.error("fmi2SerializedFMUstateSize", "size pointer is NULL");
            }
            match snapshot(state) {
                Some(s) => {
                    *size = s.bytes.len();
                    OK
                }
                None => i.error(
                    "fmi2SerializedFMUstateSize",
                    "FMUstate is NULL or not a state of this FMU",
                ),
            }
        })
    }
}

pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2SerializeFMUstate", |i| {
            let Some(s) = snapshot(state) else {
                return i
                    .error("fmi2SerializeFMUstate", "FMUstate is NULL or not a state of this FMU");
            };
            if size < s.bytes.len() {
                return i.error("fmi2SerializeFMUstate", &format!("buffer of {size} bytes is smaller than the state ({} bytes, see fmi2SerializedFMUstateSize)", s.bytes.len()));
            }
            match slice_mut(out as *mut u8, s.bytes.len()) {
                Some(dst) => {
                    dst.copy_from_slice(&s.bytes);
                    OK
                }
                None => i.error("fmi2SerializeFMUstate", "serializedState buffer is NULL"),
            }
        })
    }
}

pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    data: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2DeSerializeFMUstate", |i| {
            if state.is_null() {
                return i.error("fmi2DeSerializeFMUstate", "FMUstate pointer is NULL");
            }
            let Some(bytes) = slice(data as *const u8, size) else {
                return i.error("fmi2DeSerializeFMUstate", "serializedState is NULL");
            };
            if let Err(m) = crate::state::open(&i.guid, bytes) {
                return i.error("fmi2DeSerializeFMUstate", &m);
            }
            let old = *state as *mut Snapshot;
            if !old.is_null() && (*old).is_valid() {
                (*old).bytes = bytes.to_vec();
            } else {
                let p = Box::into_raw(Snapshot::new(bytes.to_vec()));
                i.snapshots.push(p);
                *state = p as fmi2FMUstate;
            }
            OK
        })
    }
}

pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: fmi2Boolean,
) -> Status {
    // SAFETY: FMI contract.
    unsafe { with::<M>(c, "fmi2DoStep", |i| i.do_step(t, h)) }
}

pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut f64,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2GetRealStatus", |i| match value.as_mut() {
            Some(v) => i.get_real_status(kind, v),
            None => i.error("fmi2GetRealStatus", "value pointer is NULL"),
        })
    }
}

pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> Status {
    // SAFETY: FMI contract.
    unsafe {
        with::<M>(c, "fmi2GetBooleanStatus", |i| match value.as_mut() {
            Some(v) => i.get_boolean_status(kind, v),
            None => i.error("fmi2GetBooleanStatus", "value pointer is NULL"),
        })
    }
}

/// A call this FMU does not support: fmi2Error with the reason logged.
pub unsafe fn unsupported<M: Model>(
    c: fmi2Component,
    call: &'static str,
    why: &'static str,
) -> Status {
    // SAFETY: FMI contract.
    unsafe { with::<M>(c, call, |i| i.error(call, &format!("not supported: {why}"))) }
}

pub const WHY_ME: &str =
    "this is a Co-Simulation-only FMU (the modelDescription has no ModelExchange element)";
pub const WHY_DIR: &str = "providesDirectionalDerivative is false";
pub const WHY_INTERP: &str = "canInterpolateInputs is false";
pub const WHY_OUTDER: &str = "maxOutputDerivativeOrder is 0";
pub const WHY_ASYNC: &str = "fmi2DoStep never returns fmi2Pending (canRunAsynchronuously is false), so there is no pending step";
pub const WHY_STATUS: &str = "only fmi2GetRealStatus(fmi2LastSuccessfulTime) and fmi2GetBooleanStatus(fmi2Terminated) are provided";

/// Export every `fmi2*` symbol of FMI 2.0 for the model type `$m`.
#[macro_export]
macro_rules! export_fmi2 {
    ($m:ty) => {
        mod __fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::export as e;
            use $crate::sys::*;
            type M = $m;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const std::os::raw::c_char {
                e::types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const std::os::raw::c_char {
                e::version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                unsafe { e::fmi2SetDebugLogging::<M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                vis: fmi2Boolean,
                log: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { e::fmi2Instantiate::<M>(name, ty, guid, res, f, vis, log) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { e::fmi2FreeInstance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                td: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                sd: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe { e::fmi2SetupExperiment::<M>(c, td, tol, start, sd, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { e::fmi2EnterInitializationMode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { e::fmi2ExitInitializationMode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { e::fmi2Terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { e::fmi2Reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { e::fmi2GetReal::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { e::fmi2GetInteger::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { e::fmi2GetBoolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { e::fmi2GetString::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { e::fmi2SetReal::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { e::fmi2SetInteger::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { e::fmi2SetBoolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                unsafe { e::fmi2SetString::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { e::fmi2GetFMUstate::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { e::fmi2SetFMUstate::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { e::fmi2FreeFMUstate::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { e::fmi2SerializedFMUstateSize::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                b: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { e::fmi2SerializeFMUstate::<M>(c, s, b, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                b: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { e::fmi2DeSerializeFMUstate::<M>(c, b, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _u: *const fmi2ValueReference,
                _nu: usize,
                _z: *const fmi2ValueReference,
                _nz: usize,
                _dv: *const fmi2Real,
                _dz: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetDirectionalDerivative", e::WHY_DIR) }
            }
            // Model Exchange: not provided.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2EnterEventMode", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                _i: *mut fmi2EventInfo,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2NewDiscreteStates", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2EnterContinuousTimeMode", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _n: fmi2Boolean,
                _e: *mut fmi2Boolean,
                _t: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2CompletedIntegratorStep", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, _t: fmi2Real) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2SetTime", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                _x: *const fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2SetContinuousStates", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetDerivatives", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetEventIndicators", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetContinuousStates", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetNominalsOfContinuousStates", e::WHY_ME) }
            }
            // Co-Simulation.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2SetRealInputDerivatives", e::WHY_INTERP) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", e::WHY_OUTDER) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                p: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { e::fmi2DoStep::<M>(c, t, h, p) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2CancelStep", e::WHY_ASYNC) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                _k: fmi2StatusKind,
                _v: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetStatus", e::WHY_STATUS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { e::fmi2GetRealStatus::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _k: fmi2StatusKind,
                _v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetIntegerStatus", e::WHY_STATUS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { e::fmi2GetBooleanStatus::<M>(c, k, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _k: fmi2StatusKind,
                _v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { e::unsupported::<M>(c, "fmi2GetStringStatus", e::WHY_STATUS) }
            }

            // The signatures must match the standard's function types.
            const _: [fmi2DoStepTYPE; 1] = [Some(fmi2DoStep)];
            const _: [fmi2InstantiateTYPE; 1] = [Some(fmi2Instantiate)];
            const _: [fmi2GetRealTYPE; 1] = [Some(fmi2GetReal)];
            const _: [fmi2SetRealTYPE; 1] = [Some(fmi2SetReal)];
            const _: [fmi2SetDebugLoggingTYPE; 1] = [Some(fmi2SetDebugLogging)];
            const _: [fmi2SerializeFMUstateTYPE; 1] = [Some(fmi2SerializeFMUstate)];
            const _: [fmi2DeSerializeFMUstateTYPE; 1] = [Some(fmi2DeSerializeFMUstate)];
            const _: [fmi2GetDirectionalDerivativeTYPE; 1] = [Some(fmi2GetDirectionalDerivative)];
            const _: [fmi2NewDiscreteStatesTYPE; 1] = [Some(fmi2NewDiscreteStates)];
            const _: [fmi2GetStatusTYPE; 1] = [Some(fmi2GetStatus)];
            const _: [fmi2GetBooleanStatusTYPE; 1] = [Some(fmi2GetBooleanStatus)];
        }
    };
}
