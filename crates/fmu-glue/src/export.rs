//! The C ABI. [`export_fmi2!`] defines every `fmi2*` symbol for one model type; each one
//! forwards to a generic function here, which null-checks its pointers, wraps the work in
//! `catch_unwind` and turns a panic into `fmi2Fatal` with a logged message.
//!
//! # Safety
//! Every function here is `unsafe` for one reason: it takes the raw arguments of the FMI 2.0
//! call it serves and relies on the master keeping that call's contract (FMI 2.0, 2.1):
//! - a component `c` is NULL or a value fmi2Instantiate of this library returned that has not
//!   been passed to fmi2FreeInstance (see [`instance()`]);
//! - an array argument of length `n` (`vr`, `value`, a state buffer of `size` bytes) is NULL
//!   or points to at least `n` elements, readable or, for outputs, writable, and not used by
//!   anything else during the call;
//! - a string argument is NULL or NUL-terminated; a pointer to a handle or a result is NULL
//!   or points to writable storage of that type.
//!
//! NULL where the standard allows none is refused with `fmi2Error` and a message; an FMU
//! state handle is looked up, never dereferenced ([`crate::snapshot`]).
#![allow(non_snake_case, clippy::too_many_arguments)]

use crate::instance::{self, instance, Instance, Status, ERROR, FATAL, MASK_SET, OK};
use crate::pointers::{slice, slice_mut, strings};
use crate::sys::*;
use crate::Model;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Run `f` on the instance behind `c`; null or dead pointers give fmi2Error, panics
/// fmi2Fatal (logged, instance moved to Error).
///
/// # Safety
/// `c` keeps the component contract of the module docs.
pub unsafe fn with<M: Model>(
    c: fmi2Component,
    call: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: this function's contract is with_version's.
    unsafe { with_version(c, call, false, f) }
}

/// [`with`] for an FMI 2.0 (`fmi3` false) or FMI 3.0 call: an instance made through the
/// other version's functions is refused with a message.
///
/// # Safety
/// `c` keeps the component contract of the module docs.
pub unsafe fn with_version<M: Model>(
    c: fmi2Component,
    call: &'static str,
    fmi3: bool,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: `c` is NULL or a live component of this model (this function's contract).
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return ERROR;
    };
    if inst.fmi3.is_some() != fmi3 {
        let (made, by) =
            if fmi3 { ("2.0", "fmi2Instantiate") } else { ("3.0", "fmi3Instantiate*") };
        return inst.error(call, &format!("this instance was made by {by} (FMI {made})"));
    }
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => s,
        Err(_) => {
            let r = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: the same live component; the borrow the panicking closure held
                // ended with the unwind, so this is the only reference.
                match unsafe { instance::<M>(c) } {
                    Some(i) => i.fatal(
                        call,
                        "internal error: a panic was caught at the FMI boundary; the instance \
                         is unusable (reset or free it)",
                    ),
                    None => FATAL,
                }
            }));
            r.unwrap_or(FATAL)
        }
    }
}

/// `fmi2GetTypesPlatform`: a static string.
pub fn types_platform() -> *const c_char {
    c"default".as_ptr()
}
/// `fmi2GetVersion`: a static string.
pub fn version() -> *const c_char {
    c"2.0".as_ptr()
}

/// # Safety
/// The string and callback arguments keep the contract of the module docs.
pub unsafe fn fmi2Instantiate<M: Model>(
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
    let r = catch_unwind(AssertUnwindSafe(|| unsafe {
        instance::instantiate::<M>(name, ty, guid, res, functions, visible, logging)
    }));
    match r {
        Ok(Some(b)) => Box::into_raw(b) as fmi2Component,
        _ => std::ptr::null_mut(),
    }
}

/// Frees the instance and every FMU state it still holds.
///
/// # Safety
/// `c` keeps the component contract; it is not used again after this call.
pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` is NULL or a live component of this model (this function's contract).
        if let Some(inst) = unsafe { instance::<M>(c) } {
            // Left to fmi3FreeInstance, which the importer of an FMI 3.0 instance calls: had
            // this freed it, that call would use freed memory.
            if inst.fmi3.is_some() {
                inst.error("fmi2FreeInstance", "this instance was made by fmi3Instantiate*");
                return;
            }
            inst.event("freeing instance");
            inst.invalidate();
            // SAFETY: `c` is the pointer Box::into_raw gave in fmi2Instantiate and the master
            // frees an instance once (FMI 2.0); the reference above is not used after this.
            // Dropping the instance drops its FMU states: fmi2FreeInstance frees all memory
            // the FMU allocated, states included.
            drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
        }
    }));
}

/// # Safety
/// `c` keeps the component contract; `cats` is NULL or points to `n` strings.
pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    cats: *const fmi2String,
) -> Status {
    const CALL: &str = "fmi2SetDebugLogging";
    // SAFETY: `c` keeps the component contract (this function's); `cats` is NULL or points
    // to `n` entries, each NULL or NUL-terminated (strings' contract).
    unsafe {
        with::<M>(c, CALL, |i| match strings(cats, n) {
            Some(v) => i.set_debug_logging(CALL, on != 0, &v),
            None => i.error(
                CALL,
                &format!("nCategories = {n} but categories is NULL or holds a NULL entry"),
            ),
        })
    }
}

/// # Safety
/// `c` keeps the component contract.
pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    tol_def: fmi2Boolean,
    tol: f64,
    start: f64,
    stop_def: fmi2Boolean,
    stop: f64,
) -> Status {
    // SAFETY: `c` keeps the component contract (this function's).
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |i| {
            i.setup_experiment("fmi2SetupExperiment", tol_def != 0, tol, start, stop_def != 0, stop)
        })
    }
}
/// # Safety
/// `c` keeps the component contract.
pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: `c` keeps the component contract (this function's).
    unsafe {
        with::<M>(c, "fmi2EnterInitializationMode", |i| {
            i.enter_initialization_mode("fmi2EnterInitializationMode")
        })
    }
}
/// # Safety
/// `c` keeps the component contract.
pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: `c` keeps the component contract (this function's).
    unsafe {
        with::<M>(c, "fmi2ExitInitializationMode", |i| {
            i.exit_initialization_mode("fmi2ExitInitializationMode")
        })
    }
}
/// # Safety
/// `c` keeps the component contract.
pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: `c` keeps the component contract (this function's).
    unsafe { with::<M>(c, "fmi2Terminate", |i| i.terminate("fmi2Terminate")) }
}
/// # Safety
/// `c` keeps the component contract.
pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> Status {
    // SAFETY: `c` keeps the component contract (this function's).
    unsafe { with::<M>(c, "fmi2Reset", |i| i.reset("fmi2Reset")) }
}

macro_rules! getter {
    ($fname:ident, $call:literal, $t:ty, $method:ident) => {
        /// # Safety
        /// `c` keeps the component contract; `vr` and `values` are NULL or point to `n`
        /// elements, `values` writable.
        pub unsafe fn $fname<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            values: *mut $t,
        ) -> Status {
            // SAFETY: `c` keeps the component contract; `vr` and `values` are NULL (checked
            // by before_get and slice) or point to `n` elements, `values` writable and used
            // by nothing else during the call (this function's contract).
            unsafe {
                with::<M>(c, $call, |i| {
                    if let Err(s) = i.before_get($call, n, values.is_null(), vr.is_null()) {
                        return s;
                    }
                    match (slice(vr, n), slice_mut(values, n)) {
                        (Some(r), Some(v)) => i.$method($call, r, v),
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

/// # Safety
/// `c` keeps the component contract; `vr` is NULL or points to `n` value references.
pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *mut fmi2String,
) -> Status {
    const CALL: &str = "fmi2GetString";
    // SAFETY: `c` keeps the component contract; `vr` is NULL (checked) or points to `n`
    // value references (this function's contract). `values` is only null-checked: this FMU
    // has no String variables, so nothing is written.
    unsafe {
        with::<M>(c, CALL, |i| {
            if let Err(s) = i.before_get(CALL, n, values.is_null(), vr.is_null()) {
                return s;
            }
            match slice(vr, n) {
                Some(r) => i.get_string(CALL, r),
                None => ERROR,
            }
        })
    }
}

macro_rules! setter {
    ($fname:ident, $call:literal, $t:ty, $method:ident) => {
        /// # Safety
        /// `c` keeps the component contract; `vr` and `values` are NULL or point to `n`
        /// elements.
        pub unsafe fn $fname<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            values: *const $t,
        ) -> Status {
            // SAFETY: `c` keeps the component contract; `vr` and `values` are NULL (refused
            // by slice) or point to `n` readable elements (this function's contract).
            unsafe {
                with::<M>(c, $call, |i| {
                    if let Err(s) = i.allowed($call, MASK_SET) {
                        return s;
                    }
                    match (slice(vr, n), slice(values, n)) {
                        (Some(r), Some(v)) => i.$method($call, r, v),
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

/// # Safety
/// `c` keeps the component contract; `vr` is NULL or points to `n` value references.
pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const fmi2String,
) -> Status {
    const CALL: &str = "fmi2SetString";
    // SAFETY: `c` keeps the component contract; `vr` is NULL (checked) or points to `n`
    // value references (this function's contract). `values` is only null-checked: every
    // value reference is refused (no String variables), so no string is read.
    unsafe {
        with::<M>(c, CALL, |i| {
            if let Err(s) = i.allowed(CALL, MASK_SET) {
                return s;
            }
            if n > 0 && (vr.is_null() || values.is_null()) {
                return i.error(
                    CALL,
                    &format!("nvr = {n} but the value or value-reference array is NULL"),
                );
            }
            match slice(vr, n) {
                Some([]) => OK,
                Some([r, ..]) => i.error(
                    CALL,
                    &format!("unknown value reference {r}: this FMU has no String variables"),
                ),
                None => ERROR,
            }
        })
    }
}

/// # Safety
/// `c` keeps the component contract; `state` is NULL or points to a writable handle.
pub unsafe fn fmi2GetFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    const CALL: &str = "fmi2GetFMUstate";
    // SAFETY: `c` keeps the component contract; `state` is NULL (refused by as_mut) or
    // points to the master's writable handle variable (this function's contract). Only the
    // handle's value is read, to be looked up; what it points to is never read.
    unsafe {
        with::<M>(c, CALL, |i| match state.as_mut() {
            Some(handle) => i.get_fmu_state(CALL, handle),
            None => i.error(CALL, "FMUstate pointer is NULL"),
        })
    }
}

/// # Safety
/// `c` keeps the component contract. `state` may be anything: it is looked up in the
/// instance's own states, never dereferenced.
pub unsafe fn fmi2SetFMUstate<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> Status {
    // SAFETY: `c` keeps the component contract (this function's).
    unsafe { with::<M>(c, "fmi2SetFMUstate", |i| i.set_fmu_state("fmi2SetFMUstate", state)) }
}

/// # Safety
/// `c` keeps the component contract; `state` is NULL or points to a writable handle.
pub unsafe fn fmi2FreeFMUstate<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    const CALL: &str = "fmi2FreeFMUstate";
    // SAFETY: `c` keeps the component contract; `state` is NULL (refused by as_mut) or
    // points to the master's writable handle variable (this function's contract). The
    // handle is looked up before anything is freed, never dereferenced.
    unsafe {
        with::<M>(c, CALL, |i| match state.as_mut() {
            Some(handle) => i.free_fmu_state(CALL, handle),
            None => i.error(CALL, "FMUstate pointer is NULL"),
        })
    }
}

/// # Safety
/// `c` keeps the component contract; `size` is NULL or points to a writable `usize`.
pub unsafe fn fmi2SerializedFMUstateSize<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    const CALL: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: `c` keeps the component contract; `size` is NULL (refused by as_mut) or
    // writable (this function's contract); `state` is looked up, never dereferenced.
    unsafe {
        with::<M>(c, CALL, |i| {
            let Some(size) = size.as_mut() else {
                return i.error(CALL, "size pointer is NULL");
            };
            match i.snapshot(CALL, state) {
                Ok(bytes) => {
                    *size = bytes.len();
                    OK
                }
                Err(s) => s,
            }
        })
    }
}

/// # Safety
/// `c` keeps the component contract; `out` is NULL or points to `size` writable bytes.
pub unsafe fn fmi2SerializeFMUstate<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> Status {
    const CALL: &str = "fmi2SerializeFMUstate";
    // SAFETY: `c` keeps the component contract; `out` is NULL (None) or points to `size`
    // writable bytes (this function's contract), of which only the state's length (checked
    // ≤ size first) is written; `state` is looked up, never dereferenced.
    unsafe {
        with::<M>(c, CALL, |i| {
            let out = slice_mut(out as *mut u8, size);
            i.serialize_into(CALL, "fmi2SerializedFMUstateSize", state, size, out)
        })
    }
}

/// # Safety
/// `c` keeps the component contract; `data` is NULL or points to `size` bytes; `state` is
/// NULL or points to a writable handle.
pub unsafe fn fmi2DeSerializeFMUstate<M: Model>(
    c: fmi2Component,
    data: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    const CALL: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: `c` keeps the component contract; `data` is NULL (refused by slice) or points
    // to `size` readable bytes, `state` NULL (refused by as_mut) or the master's writable
    // handle variable (this function's contract).
    unsafe {
        with::<M>(c, CALL, |i| {
            let Some(handle) = state.as_mut() else {
                return i.error(CALL, "FMUstate pointer is NULL");
            };
            match slice(data as *const u8, size) {
                Some(bytes) => i.deserialize_fmu_state(CALL, bytes, handle),
                None => i.error(CALL, "serializedState is NULL"),
            }
        })
    }
}

/// # Safety
/// `c` keeps the component contract.
pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: fmi2Boolean,
) -> Status {
    // SAFETY: `c` keeps the component contract (this function's).
    unsafe { with::<M>(c, "fmi2DoStep", |i| i.do_step("fmi2DoStep", t, h, true)) }
}

/// # Safety
/// `c` keeps the component contract; `value` is NULL or points to a writable `f64`.
pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut f64,
) -> Status {
    // SAFETY: `c` keeps the component contract; `value` is NULL (refused by as_mut) or
    // writable (this function's contract).
    unsafe {
        with::<M>(c, "fmi2GetRealStatus", |i| match value.as_mut() {
            Some(v) => i.get_real_status(kind, v),
            None => i.error("fmi2GetRealStatus", "value pointer is NULL"),
        })
    }
}

/// # Safety
/// `c` keeps the component contract; `value` is NULL or points to a writable fmi2Boolean.
pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> Status {
    // SAFETY: `c` keeps the component contract; `value` is NULL (refused by as_mut) or
    // writable (this function's contract).
    unsafe {
        with::<M>(c, "fmi2GetBooleanStatus", |i| match value.as_mut() {
            Some(v) => i.get_boolean_status(kind, v),
            None => i.error("fmi2GetBooleanStatus", "value pointer is NULL"),
        })
    }
}

/// A call this FMU does not support: fmi2Error with the reason logged.
///
/// # Safety
/// `c` keeps the component contract; no other argument is read.
pub unsafe fn unsupported<M: Model>(
    c: fmi2Component,
    call: &'static str,
    why: &'static str,
) -> Status {
    // SAFETY: `c` keeps the component contract (this function's).
    unsafe { with::<M>(c, call, |i| i.error(call, &format!("not supported: {why}"))) }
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

/// Export every `fmi2*` symbol of FMI 2.0 for the model type `$m`.
#[macro_export]
macro_rules! export_fmi2 {
    ($m:ty) => {
        mod __fmi2_exports {
            #![allow(non_snake_case)]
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
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SetDebugLogging::<M>(c, on, n, cats) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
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
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2Instantiate::<M>(name, ty, guid, res, f, vis, log) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2FreeInstance::<M>(c) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                td: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                sd: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SetupExperiment::<M>(c, td, tol, start, sd, stop) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2EnterInitializationMode::<M>(c) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2ExitInitializationMode::<M>(c) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2Terminate::<M>(c) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2Reset::<M>(c) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2GetReal::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2GetInteger::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2GetBoolean::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2GetString::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SetReal::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SetInteger::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SetBoolean::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SetString::<M>(c, vr, n, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2GetFMUstate::<M>(c, s) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SetFMUstate::<M>(c, s) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2FreeFMUstate::<M>(c, s) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SerializedFMUstateSize::<M>(c, s, size) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                b: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2SerializeFMUstate::<M>(c, s, b, size) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                b: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2DeSerializeFMUstate::<M>(c, b, size, s) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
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
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetDirectionalDerivative", e::WHY_DIR) }
            }
            // Model Exchange: not provided.
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2EnterEventMode", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                _i: *mut fmi2EventInfo,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2NewDiscreteStates", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2EnterContinuousTimeMode", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _n: fmi2Boolean,
                _e: *mut fmi2Boolean,
                _t: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2CompletedIntegratorStep", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, _t: fmi2Real) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2SetTime", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                _x: *const fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2SetContinuousStates", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetDerivatives", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetEventIndicators", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetContinuousStates", e::WHY_ME) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetNominalsOfContinuousStates", e::WHY_ME) }
            }
            // Co-Simulation.
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2SetRealInputDerivatives", e::WHY_INTERP) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", e::WHY_OUTDER) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                p: fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2DoStep::<M>(c, t, h, p) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2CancelStep", e::WHY_ASYNC) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                _k: fmi2StatusKind,
                _v: *mut fmi2Status,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetStatus", e::WHY_STATUS) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2GetRealStatus::<M>(c, k, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _k: fmi2StatusKind,
                _v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetIntegerStatus", e::WHY_STATUS) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::fmi2GetBooleanStatus::<M>(c, k, v) }
            }
            /// # Safety
            /// The FMI 2.0 contract of this call (the `fmu_glue::export` docs).
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _k: fmi2StatusKind,
                _v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: the master keeps this call's FMI 2.0 contract (component, arrays,
                // strings: the `fmu_glue::export` docs), the contract of the generic function.
                unsafe { e::unsupported::<M>(c, "fmi2GetStringStatus", e::WHY_STATUS) }
            }

            // Every export has the signature of the standard's function type (fmi2FunctionTypes.h,
            // through fmi-sys): a mismatch does not compile.
            const _: [fmi2GetTypesPlatformTYPE; 1] = [Some(fmi2GetTypesPlatform)];
            const _: [fmi2GetVersionTYPE; 1] = [Some(fmi2GetVersion)];
            const _: [fmi2SetDebugLoggingTYPE; 1] = [Some(fmi2SetDebugLogging)];
            const _: [fmi2InstantiateTYPE; 1] = [Some(fmi2Instantiate)];
            const _: [fmi2FreeInstanceTYPE; 1] = [Some(fmi2FreeInstance)];
            const _: [fmi2SetupExperimentTYPE; 1] = [Some(fmi2SetupExperiment)];
            const _: [fmi2EnterInitializationModeTYPE; 1] = [Some(fmi2EnterInitializationMode)];
            const _: [fmi2ExitInitializationModeTYPE; 1] = [Some(fmi2ExitInitializationMode)];
            const _: [fmi2TerminateTYPE; 1] = [Some(fmi2Terminate)];
            const _: [fmi2ResetTYPE; 1] = [Some(fmi2Reset)];
            const _: [fmi2GetRealTYPE; 1] = [Some(fmi2GetReal)];
            const _: [fmi2GetIntegerTYPE; 1] = [Some(fmi2GetInteger)];
            const _: [fmi2GetBooleanTYPE; 1] = [Some(fmi2GetBoolean)];
            const _: [fmi2GetStringTYPE; 1] = [Some(fmi2GetString)];
            const _: [fmi2SetRealTYPE; 1] = [Some(fmi2SetReal)];
            const _: [fmi2SetIntegerTYPE; 1] = [Some(fmi2SetInteger)];
            const _: [fmi2SetBooleanTYPE; 1] = [Some(fmi2SetBoolean)];
            const _: [fmi2SetStringTYPE; 1] = [Some(fmi2SetString)];
            const _: [fmi2GetFMUstateTYPE; 1] = [Some(fmi2GetFMUstate)];
            const _: [fmi2SetFMUstateTYPE; 1] = [Some(fmi2SetFMUstate)];
            const _: [fmi2FreeFMUstateTYPE; 1] = [Some(fmi2FreeFMUstate)];
            const _: [fmi2SerializedFMUstateSizeTYPE; 1] = [Some(fmi2SerializedFMUstateSize)];
            const _: [fmi2SerializeFMUstateTYPE; 1] = [Some(fmi2SerializeFMUstate)];
            const _: [fmi2DeSerializeFMUstateTYPE; 1] = [Some(fmi2DeSerializeFMUstate)];
            const _: [fmi2GetDirectionalDerivativeTYPE; 1] = [Some(fmi2GetDirectionalDerivative)];
            const _: [fmi2EnterEventModeTYPE; 1] = [Some(fmi2EnterEventMode)];
            const _: [fmi2NewDiscreteStatesTYPE; 1] = [Some(fmi2NewDiscreteStates)];
            const _: [fmi2EnterContinuousTimeModeTYPE; 1] = [Some(fmi2EnterContinuousTimeMode)];
            const _: [fmi2CompletedIntegratorStepTYPE; 1] = [Some(fmi2CompletedIntegratorStep)];
            const _: [fmi2SetTimeTYPE; 1] = [Some(fmi2SetTime)];
            const _: [fmi2SetContinuousStatesTYPE; 1] = [Some(fmi2SetContinuousStates)];
            const _: [fmi2GetDerivativesTYPE; 1] = [Some(fmi2GetDerivatives)];
            const _: [fmi2GetEventIndicatorsTYPE; 1] = [Some(fmi2GetEventIndicators)];
            const _: [fmi2GetContinuousStatesTYPE; 1] = [Some(fmi2GetContinuousStates)];
            const _: [fmi2GetNominalsOfContinuousStatesTYPE; 1] =
                [Some(fmi2GetNominalsOfContinuousStates)];
            const _: [fmi2SetRealInputDerivativesTYPE; 1] = [Some(fmi2SetRealInputDerivatives)];
            const _: [fmi2GetRealOutputDerivativesTYPE; 1] = [Some(fmi2GetRealOutputDerivatives)];
            const _: [fmi2DoStepTYPE; 1] = [Some(fmi2DoStep)];
            const _: [fmi2CancelStepTYPE; 1] = [Some(fmi2CancelStep)];
            const _: [fmi2GetStatusTYPE; 1] = [Some(fmi2GetStatus)];
            const _: [fmi2GetRealStatusTYPE; 1] = [Some(fmi2GetRealStatus)];
            const _: [fmi2GetIntegerStatusTYPE; 1] = [Some(fmi2GetIntegerStatus)];
            const _: [fmi2GetBooleanStatusTYPE; 1] = [Some(fmi2GetBooleanStatus)];
            const _: [fmi2GetStringStatusTYPE; 1] = [Some(fmi2GetStringStatus)];
        }
    };
}
