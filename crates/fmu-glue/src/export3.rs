//! The FMI 3.0 C ABI. [`export_fmi3!`] defines every function of `fmi3Functions.h` for one
//! model type; each forwards to a generic function here, which converts the raw arguments
//! and runs the work through [`with_version`] (null and liveness check, `catch_unwind`, an
//! instance of the other FMI version refused). The shared library exports both versions;
//! the FMU's modelDescription.xml says which one an importer uses.
//!
//! # Safety
//! Every function here is `unsafe` for one reason: it takes the raw arguments of the FMI 3.0
//! call it serves and relies on the importer keeping that call's contract (FMI 3.0, 2.2.3):
//! an instance is NULL or a live value of fmi3Instantiate* of this library; an array of
//! length `n` is NULL or points to `n` elements (writable for outputs); a string is NULL or
//! NUL-terminated; a pointer to a result is NULL or writable.
#![allow(non_snake_case, clippy::too_many_arguments)]

use crate::export::with_version;
use crate::fmi3::{instantiate, Instantiate};
use crate::instance::{Instance, Interface, Status, ERROR, OK};
use crate::pointers::{slice, slice_mut, strings};
use crate::sys3::*;
use crate::Model;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Run `f` on the FMI 3.0 instance behind `c`.
///
/// # Safety
/// `c` keeps the instance contract of the module docs.
pub unsafe fn with3<M: Model>(
    c: fmi3Instance,
    call: &'static str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi3Status {
    // SAFETY: this function's contract is with_version's.
    unsafe { with_version(c, call, true, f) }
}

/// `fmi3GetVersion`: a static string.
pub fn version() -> *const c_char {
    c"3.0".as_ptr()
}

/// # Safety
/// The arguments keep fmi3InstantiateCoSimulation's contract (module docs).
pub unsafe fn instantiate_cs<M: Model>(
    name: fmi3String,
    token: fmi3String,
    resources: fmi3String,
    logging_on: bool,
    event_mode_used: bool,
    n_intermediate: usize,
    env: fmi3InstanceEnvironment,
    logger: fmi3LogMessageCallback,
) -> fmi3Instance {
    let a = Instantiate {
        call: "fmi3InstantiateCoSimulation",
        instance_name: name,
        token,
        resource_path: resources,
        logging_on,
        environment: env,
        logger,
        interface: Interface::CoSimulation { event_mode_used },
        n_intermediate,
    };
    // SAFETY: strings NULL or NUL-terminated, logger NULL or the importer's (this
    // function's contract, which is instantiate's).
    match catch_unwind(AssertUnwindSafe(|| unsafe { instantiate::<M>(a) })) {
        Ok(Some(b)) => Box::into_raw(b) as fmi3Instance,
        _ => std::ptr::null_mut(),
    }
}

/// # Safety
/// The arguments keep fmi3InstantiateScheduledExecution's contract (module docs).
pub unsafe fn instantiate_se<M: Model>(
    name: fmi3String,
    token: fmi3String,
    resources: fmi3String,
    logging_on: bool,
    env: fmi3InstanceEnvironment,
    logger: fmi3LogMessageCallback,
) -> fmi3Instance {
    let a = Instantiate {
        call: "fmi3InstantiateScheduledExecution",
        instance_name: name,
        token,
        resource_path: resources,
        logging_on,
        environment: env,
        logger,
        interface: Interface::ScheduledExecution,
        n_intermediate: 0,
    };
    // SAFETY: as in instantiate_cs.
    match catch_unwind(AssertUnwindSafe(|| unsafe { instantiate::<M>(a) })) {
        Ok(Some(b)) => Box::into_raw(b) as fmi3Instance,
        _ => std::ptr::null_mut(),
    }
}

/// fmi3InstantiateModelExchange: this FMU has no Model Exchange interface.
///
/// # Safety
/// The arguments keep fmi3InstantiateModelExchange's contract (module docs).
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
        crate::logging::log_raw3(logger, env, ERROR, "logStatusError", &msg)
    }));
    std::ptr::null_mut()
}

/// Frees the instance and the FMU states it holds; an FMI 2.0 instance is left alone.
///
/// # Safety
/// `c` keeps the instance contract; it is not used again after this call.
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` is NULL or a live instance of this model (this function's contract).
        if let Some(inst) = unsafe { crate::instance::instance::<M>(c) } {
            if inst.fmi3.is_none() {
                inst.error("fmi3FreeInstance", "this instance was made by fmi2Instantiate");
                return;
            }
            inst.event("freeing instance");
            inst.invalidate();
            // SAFETY: `c` is the pointer Box::into_raw gave in fmi3Instantiate* and the
            // importer frees an instance once (FMI 3.0); the reference above is not used
            // after this.
            drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
        }
    }));
}

/// # Safety
/// `c` keeps the instance contract; `cats` is NULL or points to `n` strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    on: bool,
    n: usize,
    cats: *const fmi3String,
) -> fmi3Status {
    const CALL: &str = "fmi3SetDebugLogging";
    // SAFETY: `c` keeps the instance contract; `cats` is NULL or `n` strings (this
    // function's contract, strings' contract).
    unsafe {
        with3::<M>(c, CALL, |i| match strings(cats, n) {
            Some(v) => i.set_debug_logging(CALL, on, &v),
            None => i.error(
                CALL,
                &format!("nCategories = {n} but categories is NULL or holds a NULL entry"),
            ),
        })
    }
}

/// # Safety
/// `c` keeps the instance contract.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tol_def: bool,
    tol: f64,
    start: f64,
    stop_def: bool,
    stop: f64,
) -> fmi3Status {
    const CALL: &str = "fmi3EnterInitializationMode";
    // SAFETY: `c` keeps the instance contract (this function's).
    unsafe {
        with3::<M>(c, CALL, |i| {
            i.enter_initialization_mode3(
                CALL,
                tol_def.then_some(tol),
                start,
                stop_def.then_some(stop),
            )
        })
    }
}

/// One-argument calls: exit initialization, event mode, step mode, terminate, reset.
///
/// # Safety
/// `c` keeps the instance contract.
pub unsafe fn simple<M: Model>(c: fmi3Instance, call: &'static str) -> fmi3Status {
    // SAFETY: `c` keeps the instance contract (this function's).
    unsafe {
        with3::<M>(c, call, |i| match call {
            "fmi3ExitInitializationMode" => i.exit_initialization_mode(call),
            "fmi3EnterEventMode" => i.enter_event_mode(call),
            "fmi3EnterStepMode" => i.enter_step_mode(call),
            "fmi3Terminate" => i.terminate(call),
            "fmi3Reset" => i.reset(call),
            _ => i.error(call, "not supported"),
        })
    }
}

/// The checks every typed get/set shares: state, NULL arrays, and nValues = nvr (every
/// variable of this FMU is a scalar).
///
/// # Safety
/// `vr` is NULL or points to `nvr` value references.
unsafe fn arrays<'a, M: Model>(
    i: &mut Instance<M>,
    call: &str,
    get: bool,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values_null: bool,
    n_values: usize,
) -> Result<&'a [u32], Status> {
    if get {
        i.before_get(call, nvr, values_null, vr.is_null())?;
    } else {
        i.allowed(call, crate::instance::MASK_SET)?;
        if nvr > 0 && (values_null || vr.is_null()) {
            return Err(i.error(
                call,
                &format!("nValueReferences = {nvr} but the value or value-reference array is NULL"),
            ));
        }
    }
    if n_values != nvr {
        return Err(i.error(
            call,
            &format!(
                "nValues = {n_values} but nValueReferences = {nvr}: every variable of this FMU \
                 is a scalar, so the two must be equal"
            ),
        ));
    }
    // SAFETY: `vr` is NULL (then nvr = 0 here) or points to `nvr` value references (this
    // function's contract).
    match unsafe { slice(vr, nvr) } {
        Some(r) => Ok(r),
        None => Err(i.error(call, "NULL value-reference array")),
    }
}

macro_rules! getter3 {
    ($name:ident, $call:literal, $t:ty, $method:ident) => {
        /// # Safety
        /// `c` keeps the instance contract; `vr` and `values` are NULL or point to `nvr`
        /// and `nv` elements, `values` writable.
        pub unsafe fn $name<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            nv: usize,
        ) -> fmi3Status {
            // SAFETY: the arrays hold `nvr` and `nv` elements (this function's contract),
            // `nv == nvr` is checked by `arrays` before `values` is sliced.
            unsafe {
                with3::<M>(c, $call, |i| {
                    let r = match arrays(i, $call, true, vr, nvr, values.is_null(), nv) {
                        Ok(r) => r,
                        Err(s) => return s,
                    };
                    match slice_mut(values, nvr) {
                        Some(v) => i.$method($call, r, v),
                        None => i.error($call, "NULL value array"),
                    }
                })
            }
        }
    };
}

macro_rules! setter3 {
    ($name:ident, $call:literal, $t:ty, $method:ident) => {
        /// # Safety
        /// `c` keeps the instance contract; `vr` and `values` are NULL or point to `nvr`
        /// and `nv` elements.
        pub unsafe fn $name<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $t,
            nv: usize,
        ) -> fmi3Status {
            // SAFETY: as in the getters; `values` is only read.
            unsafe {
                with3::<M>(c, $call, |i| {
                    let r = match arrays(i, $call, false, vr, nvr, values.is_null(), nv) {
                        Ok(r) => r,
                        Err(s) => return s,
                    };
                    match slice(values, nvr) {
                        Some(v) => i.$method($call, r, v),
                        None => i.error($call, "NULL value array"),
                    }
                })
            }
        }
    };
}

getter3!(get_float64, "fmi3GetFloat64", f64, get_float64);
getter3!(get_int32, "fmi3GetInt32", i32, get_int32);
getter3!(get_int64, "fmi3GetInt64", i64, get_int64);
getter3!(get_boolean, "fmi3GetBoolean", bool, get_boolean3);
setter3!(set_float64, "fmi3SetFloat64", f64, set_float64);
setter3!(set_int32, "fmi3SetInt32", i32, set_int32);
setter3!(set_int64, "fmi3SetInt64", i64, set_int64);
setter3!(set_boolean, "fmi3SetBoolean", bool, set_boolean3);

/// A typed get/set of a type this FMU has no variables of (Float32, the small integers,
/// String, Binary): nvr = 0 is a no-op, anything else names the first value reference.
///
/// # Safety
/// `c` keeps the instance contract; `vr` is NULL or points to `nvr` value references.
pub unsafe fn no_such_type<M: Model>(
    c: fmi3Instance,
    call: &'static str,
    ty: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    // SAFETY: `c` keeps the instance contract; `vr` NULL or `nvr` elements (this
    // function's contract).
    unsafe {
        with3::<M>(c, call, |i| {
            // A get in the states of a get, a set in those of a set, as for the types the
            // FMU has.
            let mask = if call.starts_with("fmi3Get") {
                crate::instance::MASK_GET
            } else {
                crate::instance::MASK_SET
            };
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

/// # Safety
/// `c` keeps the instance contract; `vr` and `values` are NULL or point to `nvr` elements.
pub unsafe fn set_clock<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    const CALL: &str = "fmi3SetClock";
    // SAFETY: `c` keeps the instance contract; both arrays NULL or `nvr` elements.
    unsafe {
        with3::<M>(c, CALL, |i| match (slice(vr, nvr), slice(values, nvr)) {
            (Some(r), Some(v)) => i.set_clock(CALL, r, v),
            _ => i.error(CALL, "NULL array"),
        })
    }
}

/// # Safety
/// `c` keeps the instance contract; `vr` is NULL or points to `nvr` elements.
pub unsafe fn get_clock<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> fmi3Status {
    const CALL: &str = "fmi3GetClock";
    // SAFETY: `c` keeps the instance contract; `vr` NULL or `nvr` elements.
    unsafe {
        with3::<M>(c, CALL, |i| match slice(vr, nvr) {
            Some(r) => i.get_clock(CALL, r),
            None => i.error(CALL, "NULL value-reference array"),
        })
    }
}

/// fmi3GetIntervalDecimal (`qualifiers` non-NULL) and fmi3GetShiftDecimal (NULL).
///
/// # Safety
/// `c` keeps the instance contract; the arrays are NULL or point to `nvr` writable elements.
pub unsafe fn clock_timing<M: Model>(
    c: fmi3Instance,
    call: &'static str,
    vr: *const fmi3ValueReference,
    nvr: usize,
    out: *mut f64,
    qualifiers: *mut fmi3IntervalQualifier,
    shift: bool,
) -> fmi3Status {
    // SAFETY: `c` keeps the instance contract; the arrays NULL or `nvr` elements.
    unsafe {
        with3::<M>(c, call, |i| {
            let q = if shift { None } else { slice_mut(qualifiers, nvr) };
            match (slice(vr, nvr), slice_mut(out, nvr)) {
                (Some(r), Some(o)) if shift || q.is_some() => i.clock_timing(call, r, o, q, shift),
                _ => i.error(call, "NULL array"),
            }
        })
    }
}

/// # Safety
/// `c` keeps the instance contract; every flag pointer is NULL or writable.
pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    need_update: *mut bool,
    terminate: *mut bool,
    nominals_changed: *mut bool,
    values_changed: *mut bool,
    next_defined: *mut bool,
    next_time: *mut f64,
) -> fmi3Status {
    const CALL: &str = "fmi3UpdateDiscreteStates";
    // SAFETY: `c` keeps the instance contract; each flag pointer NULL (refused) or
    // writable (this function's contract).
    unsafe {
        with3::<M>(c, CALL, |i| {
            let flags = [need_update, terminate, nominals_changed, values_changed, next_defined];
            if flags.iter().any(|p| p.is_null()) || next_time.is_null() {
                return i.error(CALL, "an output argument pointer is NULL");
            }
            let s = i.update_discrete_states(CALL);
            for p in flags {
                *p = false;
            }
            *next_time = 0.0;
            s
        })
    }
}

/// # Safety
/// `c` keeps the instance contract; the result pointers are NULL or writable.
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    event_handling_needed: *mut bool,
    terminate: *mut bool,
    early_return: *mut bool,
    last_successful_time: *mut f64,
) -> fmi3Status {
    const CALL: &str = "fmi3DoStep";
    // SAFETY: `c` keeps the instance contract; each result pointer NULL (refused) or
    // writable (this function's contract).
    unsafe {
        with3::<M>(c, CALL, |i| {
            let flags = [event_handling_needed, terminate, early_return];
            if flags.iter().any(|p| p.is_null()) || last_successful_time.is_null() {
                return i.error(CALL, "an output argument pointer is NULL");
            }
            let s = i.do_step3(CALL, t, h);
            for p in flags {
                *p = false;
            }
            *last_successful_time = i.last_successful_time;
            s
        })
    }
}

/// # Safety
/// `c` keeps the instance contract.
pub unsafe fn activate_model_partition<M: Model>(
    c: fmi3Instance,
    clock: fmi3ValueReference,
    at: f64,
) -> fmi3Status {
    const CALL: &str = "fmi3ActivateModelPartition";
    // SAFETY: `c` keeps the instance contract (this function's).
    unsafe { with3::<M>(c, CALL, |i| i.activate_model_partition(CALL, clock, at)) }
}

/// # Safety
/// `c` keeps the instance contract; `state` is NULL or points to a writable handle.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    const CALL: &str = "fmi3GetFMUState";
    // SAFETY: `c` keeps the instance contract; `state` NULL (refused) or the importer's
    // writable handle; only the handle's value is read, to be looked up.
    unsafe {
        with3::<M>(c, CALL, |i| match state.as_mut() {
            Some(h) => i.get_fmu_state(CALL, h),
            None => i.error(CALL, "FMUState pointer is NULL"),
        })
    }
}

/// # Safety
/// `c` keeps the instance contract. `state` is looked up, never dereferenced.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    const CALL: &str = "fmi3SetFMUState";
    // SAFETY: `c` keeps the instance contract (this function's).
    unsafe { with3::<M>(c, CALL, |i| i.set_fmu_state(CALL, state)) }
}

/// # Safety
/// `c` keeps the instance contract; `state` is NULL or points to a writable handle.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    const CALL: &str = "fmi3FreeFMUState";
    // SAFETY: as in get_fmu_state; the handle is looked up before anything is freed.
    unsafe {
        with3::<M>(c, CALL, |i| match state.as_mut() {
            Some(h) => i.free_fmu_state(CALL, h),
            None => i.error(CALL, "FMUState pointer is NULL"),
        })
    }
}

/// # Safety
/// `c` keeps the instance contract; `size` is NULL or writable.
pub unsafe fn serialized_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const CALL: &str = "fmi3SerializedFMUStateSize";
    // SAFETY: `c` keeps the instance contract; `size` NULL (refused) or writable; `state`
    // is looked up, never dereferenced.
    unsafe {
        with3::<M>(c, CALL, |i| {
            let Some(size) = size.as_mut() else {
                return i.error(CALL, "size pointer is NULL");
            };
            match i.snapshot(CALL, state) {
                Ok(b) => {
                    *size = b.len();
                    OK
                }
                Err(s) => s,
            }
        })
    }
}

/// # Safety
/// `c` keeps the instance contract; `out` is NULL or points to `size` writable bytes.
pub unsafe fn serialize<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    out: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const CALL: &str = "fmi3SerializeFMUState";
    // SAFETY: `c` keeps the instance contract; `out` NULL (None) or `size` writable bytes,
    // of which only the state's length (checked ≤ size first) is written.
    unsafe {
        with3::<M>(c, CALL, |i| {
            let out = slice_mut(out, size);
            i.serialize_into(CALL, "fmi3SerializedFMUStateSize", state, size, out)
        })
    }
}

/// # Safety
/// `c` keeps the instance contract; `data` is NULL or `size` bytes; `state` NULL or a
/// writable handle.
pub unsafe fn deserialize<M: Model>(
    c: fmi3Instance,
    data: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    const CALL: &str = "fmi3DeserializeFMUState";
    // SAFETY: `c` keeps the instance contract; `data` NULL (refused) or `size` readable
    // bytes; `state` NULL (refused) or the importer's writable handle.
    unsafe {
        with3::<M>(c, CALL, |i| {
            let Some(h) = state.as_mut() else {
                return i.error(CALL, "FMUState pointer is NULL");
            };
            match slice(data, size) {
                Some(b) => i.deserialize_fmu_state(CALL, b, h),
                None => i.error(CALL, "serializedState is NULL"),
            }
        })
    }
}

/// A call this FMU does not provide, refused with the reason.
///
/// # Safety
/// `c` keeps the instance contract.
pub unsafe fn unsupported<M: Model>(
    c: fmi3Instance,
    call: &'static str,
    why: &'static str,
) -> fmi3Status {
    // SAFETY: `c` keeps the instance contract (this function's).
    unsafe { with3::<M>(c, call, |i| i.error(call, &format!("not supported: {why}"))) }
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

/// Export every function of `fmi3Functions.h` for the model type `$m`.
#[macro_export]
macro_rules! export_fmi3 {
    ($m:ty) => {
        mod __fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::export3 as e;
            use $crate::sys3::*;
            type M = $m;
            type I = fmi3Instance;
            type Vr = *const fmi3ValueReference;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const std::os::raw::c_char {
                e::version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: I,
                on: fmi3Boolean,
                n: usize,
                cats: *const fmi3String,
            ) -> fmi3Status {
                // SAFETY: the importer keeps this call's FMI 3.0 contract (the
                // `fmu_glue::export3` docs), the contract of the generic function.
                unsafe { e::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _vis: fmi3Boolean,
                _log: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                logger: fmi3LogMessageCallback,
            ) -> I {
                // SAFETY: as above.
                unsafe { e::instantiate_me::<M>(env, logger) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                res: fmi3String,
                _vis: fmi3Boolean,
                log: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required: Vr,
                n_required: usize,
                env: fmi3InstanceEnvironment,
                logger: fmi3LogMessageCallback,
                _intermediate: fmi3IntermediateUpdateCallback,
            ) -> I {
                // SAFETY: as above.
                unsafe {
                    e::instantiate_cs::<M>(
                        name,
                        token,
                        res,
                        log,
                        event_mode_used,
                        n_required,
                        env,
                        logger,
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                token: fmi3String,
                res: fmi3String,
                _vis: fmi3Boolean,
                log: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                logger: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> I {
                // SAFETY: as above.
                unsafe { e::instantiate_se::<M>(name, token, res, log, env, logger) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: I) {
                // SAFETY: as above.
                unsafe { e::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: I,
                td: fmi3Boolean,
                tol: fmi3Float64,
                start: fmi3Float64,
                sd: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::enter_initialization_mode::<M>(c, td, tol, start, sd, stop) }
            }
            $crate::export_fmi3!(@simple fmi3ExitInitializationMode);
            $crate::export_fmi3!(@simple fmi3EnterEventMode);
            $crate::export_fmi3!(@simple fmi3Terminate);
            $crate::export_fmi3!(@simple fmi3Reset);
            $crate::export_fmi3!(@simple fmi3EnterStepMode);

            $crate::export_fmi3!(@get fmi3GetFloat64, fmi3Float64, get_float64);
            $crate::export_fmi3!(@get fmi3GetInt32, fmi3Int32, get_int32);
            $crate::export_fmi3!(@get fmi3GetInt64, fmi3Int64, get_int64);
            $crate::export_fmi3!(@get fmi3GetBoolean, fmi3Boolean, get_boolean);
            $crate::export_fmi3!(@set fmi3SetFloat64, fmi3Float64, set_float64);
            $crate::export_fmi3!(@set fmi3SetInt32, fmi3Int32, set_int32);
            $crate::export_fmi3!(@set fmi3SetInt64, fmi3Int64, set_int64);
            $crate::export_fmi3!(@set fmi3SetBoolean, fmi3Boolean, set_boolean);
            $crate::export_fmi3!(@none_get fmi3GetFloat32, fmi3Float32, "Float32");
            $crate::export_fmi3!(@none_get fmi3GetInt8, fmi3Int8, "Int8");
            $crate::export_fmi3!(@none_get fmi3GetUInt8, fmi3UInt8, "UInt8");
            $crate::export_fmi3!(@none_get fmi3GetInt16, fmi3Int16, "Int16");
            $crate::export_fmi3!(@none_get fmi3GetUInt16, fmi3UInt16, "UInt16");
            $crate::export_fmi3!(@none_get fmi3GetUInt32, fmi3UInt32, "UInt32");
            $crate::export_fmi3!(@none_get fmi3GetUInt64, fmi3UInt64, "UInt64");
            $crate::export_fmi3!(@none_get fmi3GetString, fmi3String, "String");
            $crate::export_fmi3!(@none_set fmi3SetFloat32, fmi3Float32, "Float32");
            $crate::export_fmi3!(@none_set fmi3SetInt8, fmi3Int8, "Int8");
            $crate::export_fmi3!(@none_set fmi3SetUInt8, fmi3UInt8, "UInt8");
            $crate::export_fmi3!(@none_set fmi3SetInt16, fmi3Int16, "Int16");
            $crate::export_fmi3!(@none_set fmi3SetUInt16, fmi3UInt16, "UInt16");
            $crate::export_fmi3!(@none_set fmi3SetUInt32, fmi3UInt32, "UInt32");
            $crate::export_fmi3!(@none_set fmi3SetUInt64, fmi3UInt64, "UInt64");
            $crate::export_fmi3!(@none_set fmi3SetString, fmi3String, "String");

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: I,
                vr: Vr,
                nvr: usize,
                _sizes: *mut usize,
                _v: *mut fmi3Binary,
                _nv: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::no_such_type::<M>(c, "fmi3GetBinary", "Binary", vr, nvr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: I,
                vr: Vr,
                nvr: usize,
                _sizes: *const usize,
                _v: *const fmi3Binary,
                _nv: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::no_such_type::<M>(c, "fmi3SetBinary", "Binary", vr, nvr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(c: I, vr: Vr, nvr: usize, _v: *mut fmi3Clock)
                -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::get_clock::<M>(c, vr, nvr) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(c: I, vr: Vr, nvr: usize, v: *const fmi3Clock)
                -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::set_clock::<M>(c, vr, nvr, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: I,
                _vr: fmi3ValueReference,
                _n: *mut usize,
            ) -> fmi3Status {
                let call = "fmi3GetNumberOfVariableDependencies";
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, call, e::WHY_DEPS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: I,
                _dependent: fmi3ValueReference,
                _ei: *mut usize,
                _independents: *mut fmi3ValueReference,
                _eii: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3GetVariableDependencies", e::WHY_DEPS) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: I, s: *mut fmi3FMUState) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: I, s: fmi3FMUState) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: I, s: *mut fmi3FMUState) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: I,
                s: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::serialized_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: I,
                s: fmi3FMUState,
                out: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::serialize::<M>(c, s, out, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: I,
                data: *const fmi3Byte,
                size: usize,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::deserialize::<M>(c, data, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: I,
                _u: Vr,
                _nu: usize,
                _k: Vr,
                _nk: usize,
                _seed: *const fmi3Float64,
                _ns: usize,
                _sens: *mut fmi3Float64,
                _nsens: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3GetDirectionalDerivative", e::WHY_DER) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: I,
                _u: Vr,
                _nu: usize,
                _k: Vr,
                _nk: usize,
                _seed: *const fmi3Float64,
                _ns: usize,
                _sens: *mut fmi3Float64,
                _nsens: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3GetAdjointDerivative", e::WHY_DER) }
            }
            $crate::export_fmi3!(@unsupported fmi3EnterConfigurationMode, WHY_CONFIG);
            $crate::export_fmi3!(@unsupported fmi3ExitConfigurationMode, WHY_CONFIG);
            $crate::export_fmi3!(@unsupported fmi3EvaluateDiscreteStates, WHY_EVAL);
            $crate::export_fmi3!(@unsupported fmi3EnterContinuousTimeMode, WHY_ME);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: I,
                vr: Vr,
                nvr: usize,
                out: *mut fmi3Float64,
                q: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::clock_timing::<M>(c, "fmi3GetIntervalDecimal", vr, nvr, out, q, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: I,
                vr: Vr,
                nvr: usize,
                out: *mut fmi3Float64,
            ) -> fmi3Status {
                let q = std::ptr::null_mut();
                // SAFETY: as above.
                unsafe { e::clock_timing::<M>(c, "fmi3GetShiftDecimal", vr, nvr, out, q, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: I,
                _vr: Vr,
                _nvr: usize,
                _counters: *mut fmi3UInt64,
                _res: *mut fmi3UInt64,
                _q: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3GetIntervalFraction", e::WHY_FRACTION) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: I,
                _vr: Vr,
                _nvr: usize,
                _counters: *mut fmi3UInt64,
                _res: *mut fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3GetShiftFraction", e::WHY_FRACTION) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: I,
                _vr: Vr,
                _nvr: usize,
                _v: *const fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe {
                    e::unsupported::<M>(c, "fmi3SetIntervalDecimal", e::WHY_SET_CLOCK_TIMING)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: I,
                _vr: Vr,
                _nvr: usize,
                _v: *const fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3SetShiftDecimal", e::WHY_SET_CLOCK_TIMING) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: I,
                _vr: Vr,
                _nvr: usize,
                _counters: *const fmi3UInt64,
                _res: *const fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3SetIntervalFraction", e::WHY_FRACTION) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: I,
                _vr: Vr,
                _nvr: usize,
                _counters: *const fmi3UInt64,
                _res: *const fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3SetShiftFraction", e::WHY_FRACTION) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: I,
                need: *mut fmi3Boolean,
                term: *mut fmi3Boolean,
                nominals: *mut fmi3Boolean,
                values: *mut fmi3Boolean,
                next_defined: *mut fmi3Boolean,
                next: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe {
                    let nd = next_defined;
                    e::update_discrete_states::<M>(c, need, term, nominals, values, nd, next)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: I,
                _no_set: fmi3Boolean,
                _enter: *mut fmi3Boolean,
                _term: *mut fmi3Boolean,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3CompletedIntegratorStep", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: I, _t: fmi3Float64) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3SetTime", e::WHY_ME) }
            }
            $crate::export_fmi3!(@me_array fmi3SetContinuousStates, *const fmi3Float64);
            $crate::export_fmi3!(@me_array fmi3GetContinuousStateDerivatives, *mut fmi3Float64);
            $crate::export_fmi3!(@me_array fmi3GetEventIndicators, *mut fmi3Float64);
            $crate::export_fmi3!(@me_array fmi3GetContinuousStates, *mut fmi3Float64);
            $crate::export_fmi3!(@me_array fmi3GetNominalsOfContinuousStates, *mut fmi3Float64);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: I, _n: *mut usize)
                -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3GetNumberOfEventIndicators", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: I, _n: *mut usize)
                -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3GetNumberOfContinuousStates", e::WHY_ME) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: I,
                _vr: Vr,
                _nvr: usize,
                _orders: *const fmi3Int32,
                _v: *mut fmi3Float64,
                _nv: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::unsupported::<M>(c, "fmi3GetOutputDerivatives", e::WHY_OUTDER) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: I,
                t: fmi3Float64,
                h: fmi3Float64,
                _no_set_prior: fmi3Boolean,
                event_needed: *mut fmi3Boolean,
                term: *mut fmi3Boolean,
                early: *mut fmi3Boolean,
                last: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::do_step::<M>(c, t, h, event_needed, term, early, last) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: I,
                clock: fmi3ValueReference,
                at: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { e::activate_model_partition::<M>(c, clock, at) }
            }

            // The signatures above are the standard's: each must coerce to the header's
            // function type (a compile error otherwise).
            const _: fmi3DoStepTYPE = Some(fmi3DoStep);
            const _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
            const _: fmi3InstantiateScheduledExecutionTYPE =
                Some(fmi3InstantiateScheduledExecution);
            const _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
            const _: fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);
            const _: fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
            const _: fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
            const _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
            const _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
            const _: fmi3GetBinaryTYPE = Some(fmi3GetBinary);
        }
    };
    (@simple $name:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: I) -> fmi3Status {
            // SAFETY: the importer keeps this call's FMI 3.0 contract (export3 docs).
            unsafe { e::simple::<M>(c, stringify!($name)) }
        }
    };
    (@unsupported $name:ident, $why:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: I) -> fmi3Status {
            // SAFETY: the importer keeps this call's FMI 3.0 contract (export3 docs).
            unsafe { e::unsupported::<M>(c, stringify!($name), e::$why) }
        }
    };
    (@me_array $name:ident, $p:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: I, _x: $p, _n: usize) -> fmi3Status {
            // SAFETY: the importer keeps this call's FMI 3.0 contract (export3 docs).
            unsafe { e::unsupported::<M>(c, stringify!($name), e::WHY_ME) }
        }
    };
    (@get $name:ident, $t:ty, $f:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: I, vr: Vr, nvr: usize, v: *mut $t, nv: usize)
            -> fmi3Status {
            // SAFETY: the importer keeps this call's FMI 3.0 contract (export3 docs).
            unsafe { e::$f::<M>(c, vr, nvr, v, nv) }
        }
    };
    (@set $name:ident, $t:ty, $f:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: I, vr: Vr, nvr: usize, v: *const $t, nv: usize)
            -> fmi3Status {
            // SAFETY: the importer keeps this call's FMI 3.0 contract (export3 docs).
            unsafe { e::$f::<M>(c, vr, nvr, v, nv) }
        }
    };
    (@none_get $name:ident, $t:ty, $ty:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: I, vr: Vr, nvr: usize, _v: *mut $t, _nv: usize)
            -> fmi3Status {
            // SAFETY: the importer keeps this call's FMI 3.0 contract (export3 docs).
            unsafe { e::no_such_type::<M>(c, stringify!($name), $ty, vr, nvr) }
        }
    };
    (@none_set $name:ident, $t:ty, $ty:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: I, vr: Vr, nvr: usize, _v: *const $t, _nv: usize)
            -> fmi3Status {
            // SAFETY: the importer keeps this call's FMI 3.0 contract (export3 docs).
            unsafe { e::no_such_type::<M>(c, stringify!($name), $ty, vr, nvr) }
        }
    };
}
