//! The C boundary both FMI versions share: [`with_version`] (null and liveness check,
//! `catch_unwind`, an instance of the other version refused), the calls whose FMI 2.0 and
//! FMI 3.0 forms differ only in names (debug logging, free, FMU states, unsupported calls),
//! and the macro whose arms define the exported symbols, one arm per function shape
//! ([`export_fmi2!`](crate::export_fmi2), [`export_fmi3!`](crate::export_fmi3) are its tables).
//!
//! # Safety
//! Every function here is `unsafe` for one reason: it takes the raw arguments of the FMI call
//! it serves and relies on the importer keeping that call's contract (FMI 2.0, 2.1; FMI 3.0,
//! 2.2.3):
//! - an instance `c` is NULL or a value fmi2Instantiate / fmi3Instantiate* of this library
//!   returned that has not been freed (see [`instance()`]);
//! - an array argument of length `n` (`vr`, `value`, a state buffer of `size` bytes) is NULL
//!   or points to at least `n` elements, readable or, for outputs, writable, and not used by
//!   anything else during the call;
//! - a string argument is NULL or NUL-terminated; a pointer to a handle or a result is NULL
//!   or points to writable storage of that type.
//!
//! NULL where the standard allows none is refused with an error status and a message; an
//! FMU state handle is looked up, never dereferenced ([`crate::snapshot`]).

use crate::codes::{Status, FATAL, OK};
use crate::instance::{instance, Instance, MASK_SET};
use crate::pointers::{slice, slice_mut, strings, Values};
use crate::sys::{fmi2Component, fmi2FMUstate, fmi2String};
use crate::Model;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// What the shared calls name differently in the two versions.
pub struct Version {
    pub fmi3: bool,
    /// The standard's spelling of an FMU state in messages.
    pub fmu_state: &'static str,
    /// The call that tells a serialized state's size.
    pub size_call: &'static str,
    /// The other version's instantiation, named when its instance is refused.
    pub other: &'static str,
}

pub const FMI2: Version = Version {
    fmi3: false,
    fmu_state: "FMUstate",
    size_call: "fmi2SerializedFMUstateSize",
    other: "fmi3Instantiate*",
};
pub const FMI3: Version = Version {
    fmi3: true,
    fmu_state: "FMUState",
    size_call: "fmi3SerializedFMUStateSize",
    other: "fmi2Instantiate",
};

/// The instance `make` builds as the pointer the importer gets: NULL when it fails or panics.
pub fn leak<M: Model>(make: impl FnOnce() -> Option<Box<Instance<M>>>) -> fmi2Component {
    match catch_unwind(AssertUnwindSafe(make)) {
        Ok(Some(b)) => Box::into_raw(b) as fmi2Component,
        _ => std::ptr::null_mut(),
    }
}

/// Run `f` on the instance behind `c` for an FMI 2.0 (`fmi3` false) or FMI 3.0 call. Null or
/// dead pointers give an error status, an instance made through the other version's functions
/// is refused with a message, and a panic gives the fatal status (logged, instance moved to
/// Error).
///
/// # Safety
/// `c` keeps the instance contract of the module docs.
pub unsafe fn with_version<M: Model>(
    c: fmi2Component,
    call: &'static str,
    fmi3: bool,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> Status {
    // SAFETY: `c` is NULL or a live instance of this model (this function's contract).
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return crate::codes::ERROR;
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
                // SAFETY: the same live instance; the borrow the panicking closure held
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

/// [`with_version`] for version `v`, with the call's name passed on to `f`.
///
/// # Safety
/// `c` keeps the instance contract.
pub unsafe fn with_call<M: Model>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    f: impl FnOnce(&mut Instance<M>, &'static str) -> Status,
) -> Status {
    // SAFETY: this function's contract is with_version's.
    unsafe { with_version(c, call, v.fmi3, |i| f(i, call)) }
}

/// Frees the instance and every FMU state it still holds (fmi2FreeInstance frees all memory
/// the FMU allocated, states included); an instance of the other version is left to that
/// version's free, which its importer calls (freeing it here would make that call use freed
/// memory).
///
/// # Safety
/// `c` keeps the instance contract; it is not used again after this call.
pub unsafe fn free_instance<M: Model>(v: &Version, call: &'static str, c: fmi2Component) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `c` is NULL or a live instance of this model (this function's contract).
        if let Some(inst) = unsafe { instance::<M>(c) } {
            if inst.fmi3.is_some() != v.fmi3 {
                inst.error(call, &format!("this instance was made by {}", v.other));
                return;
            }
            inst.event("freeing instance");
            inst.invalidate();
            // SAFETY: `c` is the pointer Box::into_raw gave at instantiation and the importer
            // frees an instance once; the reference above is not used after this.
            drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
        }
    }));
}

/// # Safety
/// `c` keeps the instance contract; `cats` is NULL or points to `n` strings.
pub unsafe fn set_debug_logging<M: Model>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    on: bool,
    n: usize,
    cats: *const fmi2String,
) -> Status {
    // SAFETY: `c` keeps the instance contract (this function's); `cats` is NULL or points
    // to `n` entries, each NULL or NUL-terminated (strings' contract).
    unsafe {
        with_call::<M>(v, call, c, |i, call| match strings(cats, n) {
            Some(names) => i.set_debug_logging(call, on, &names),
            None => i.error(
                call,
                &format!("nCategories = {n} but categories is NULL or holds a NULL entry"),
            ),
        })
    }
}

/// fmi2GetFMUstate, fmi2FreeFMUstate and FMI 3.0's: `f` on the importer's handle variable.
/// The handle's value is only looked up ([`crate::snapshot`]), never dereferenced.
///
/// # Safety
/// `c` keeps the instance contract; `state` is NULL or points to a writable handle.
pub unsafe fn handle<M: Model>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    state: *mut fmi2FMUstate,
    f: impl FnOnce(&mut Instance<M>, &'static str, &mut fmi2FMUstate) -> Status,
) -> Status {
    // SAFETY: `c` keeps the instance contract; `state` is NULL (refused by as_mut) or points
    // to the importer's writable handle variable (this function's contract).
    unsafe {
        with_call::<M>(v, call, c, |i, call| match state.as_mut() {
            Some(handle) => f(i, call, handle),
            None => i.error(call, &format!("{} pointer is NULL", v.fmu_state)),
        })
    }
}

/// # Safety
/// `c` keeps the instance contract. `state` may be anything: it is looked up in the
/// instance's own states, never dereferenced.
pub unsafe fn set_fmu_state<M: Model>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    state: fmi2FMUstate,
) -> Status {
    // SAFETY: `c` keeps the instance contract (this function's).
    unsafe { with_call::<M>(v, call, c, |i, call| i.set_fmu_state(call, state)) }
}

/// # Safety
/// `c` keeps the instance contract; `size` is NULL or points to a writable `usize`.
pub unsafe fn serialized_size<M: Model>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> Status {
    // SAFETY: `c` keeps the instance contract; `size` is NULL (refused by as_mut) or
    // writable (this function's contract); `state` is looked up, never dereferenced.
    unsafe {
        with_call::<M>(v, call, c, |i, call| {
            let Some(size) = size.as_mut() else {
                return i.error(call, "size pointer is NULL");
            };
            i.snapshot(call, state).map_or_else(
                |s| s,
                |bytes| {
                    *size = bytes.len();
                    OK
                },
            )
        })
    }
}

/// # Safety
/// `c` keeps the instance contract; `out` is NULL or points to `size` writable bytes.
pub unsafe fn serialize<M: Model>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut u8,
    size: usize,
) -> Status {
    // SAFETY: `c` keeps the instance contract; `out` is NULL (None) or points to `size`
    // writable bytes (this function's contract), of which only the state's length (checked
    // ≤ size first) is written; `state` is looked up, never dereferenced.
    unsafe {
        with_call::<M>(v, call, c, |i, call| {
            i.serialize_into(call, v.size_call, state, size, slice_mut(out, size))
        })
    }
}

/// Checked (seal, GUID, version) before a state is made.
///
/// # Safety
/// `c` keeps the instance contract; `data` is NULL or points to `size` bytes; `state` is
/// NULL or points to a writable handle.
pub unsafe fn deserialize<M: Model>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    data: *const u8,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    // SAFETY: `c` and `state` keep handle's contract; `data` is NULL (refused by slice) or
    // points to `size` readable bytes (this function's contract).
    unsafe {
        handle::<M>(v, call, c, state, |i, call, h| match slice(data, size) {
            Some(bytes) => i.deserialize_fmu_state(call, bytes, h),
            None => i.error(call, "serializedState is NULL"),
        })
    }
}

/// Every typed get/set of both versions: the state and NULL checks, for FMI 3.0 (`nv` set)
/// also nValues = nvr (every variable of this FMU is a scalar), then `f` on the value
/// references and the values. The messages are each version's (they name its arguments).
///
/// # Safety
/// `c` keeps the instance contract; `vr` and `values` are NULL or point to `nvr` elements
/// (and `nv` values; `values` writable for a get).
#[allow(clippy::too_many_arguments)]
pub unsafe fn access<M: Model, P: Values>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    vr: *const u32,
    nvr: usize,
    values: P,
    nv: Option<usize>,
    f: impl FnOnce(&mut Instance<M>, &'static str, &[u32], P::View<'_>) -> Status,
) -> Status {
    let null = "but the value or value-reference array is NULL";
    // SAFETY: `c` keeps the instance contract; `vr` and `values` are NULL (checked by
    // before_get and the slicing) or point to `nvr` elements, an output array writable and
    // used by nothing else during the call (this function's contract); for FMI 3.0 `nv ==
    // nvr` is checked before `values` is sliced.
    unsafe {
        with_call::<M>(v, call, c, |i, call| {
            if P::WRITTEN {
                if let Err(s) = i.before_get(call, nvr, values.is_null(), vr.is_null()) {
                    return s;
                }
            } else if let Err(s) = i.allowed(call, MASK_SET) {
                return s;
            } else if v.fmi3 && nvr > 0 && (values.is_null() || vr.is_null()) {
                return i.error(call, &format!("nValueReferences = {nvr} {null}"));
            }
            if let Some(nv) = nv.filter(|nv| *nv != nvr) {
                return i.error(
                    call,
                    &format!(
                        "nValues = {nv} but nValueReferences = {nvr}: every variable of this \
                         FMU is a scalar, so the two must be equal"
                    ),
                );
            }
            match (slice(vr, nvr), values.view(nvr)) {
                (Some(r), Some(x)) => f(i, call, r, x),
                _ if !v.fmi3 && P::WRITTEN => i.error(call, "NULL array"),
                _ if !v.fmi3 => i.error(call, &format!("nvr = {nvr} {null}")),
                (None, _) => i.error(call, "NULL value-reference array"),
                (_, None) => i.error(call, "NULL value array"),
            }
        })
    }
}

/// A call this FMU does not support: an error status with the reason logged.
///
/// # Safety
/// `c` keeps the instance contract; no other argument is read.
pub unsafe fn unsupported<M: Model>(
    v: &Version,
    call: &'static str,
    c: fmi2Component,
    why: &'static str,
) -> Status {
    // SAFETY: `c` keeps the instance contract (this function's).
    unsafe { with_call::<M>(v, call, c, |i, call| i.error(call, &format!("not supported: {why}"))) }
}

/// The arms of the export tables, one per function shape. Each row names the symbol and
/// its fmi-sys function type; the arm defines the `extern "C"` function and binds it to
/// that type in a const item, so an export whose signature is not the standard's does not
/// compile. Expanded inside `export_fmi2!` / `export_fmi3!`, which define `M` (the model),
/// `C` (instance), `S` (status), `Vr` (value-reference array), `V` (the [`Version`]) and
/// the paths `k` (this module) and `e` (the version's export module).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_export {
    // The module of one version's exports: the names the rows and arms use, then the rows.
    (@module $mod:ident, $m:ty, $sys:ident, $e:ident, $v:ident, $c:ty, $s:ty, $b:ty, $vr:ty;
        $($rows:tt)*) => {
        mod $mod {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::__fmi_export as x;
            use $crate::boundary as k;
            use $crate::$e as e;
            use $crate::$sys::*;
            type M = $m;
            type C = $c;
            type S = $s;
            type B = $b;
            type Vr = *const $vr;
            const V: k::Version = k::$v;
            $($rows)*
        }
    };
    // Forward the raw arguments to a glue function.
    (@fn $name:ident : $ty:ident ($($a:ident : $t:ty),* $(,)?) $(-> $r:ty)? => $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name($($a: $t),*) $(-> $r)? {
            // SAFETY: the importer keeps this call's contract (FMI 2.0, 2.1; FMI 3.0, 2.2.3:
            // the `fmu_glue::boundary` docs), which is the contract of the glue function the
            // row forwards to.
            unsafe { $body }
        }
        const _: $ty = Some($name);
    };
    // A static string (the version and platform queries).
    (@str $name:ident : $ty:ident = $s:literal) => {
        #[no_mangle]
        pub extern "C" fn $name() -> *const std::os::raw::c_char {
            $s.as_ptr()
        }
        const _: $ty = Some($name);
    };
    // A version-shared call of this module, given its name.
    (@k $name:ident : $ty:ident ($($a:ident : $t:ty),*) $(-> $r:ty)? => $f:ident($($x:expr),*)) => {
        $crate::__fmi_export!(@fn $name: $ty ($($a: $t),*) $(-> $r)?
            => k::$f::<M>(&V, stringify!($name), $($x),*));
    };
    // An instance method run through `with_call` (only `c` is a pointer).
    (@with $name:ident : $ty:ident ($($a:ident : $t:ty),*) |$i:ident, $n:ident| $body:expr) => {
        $crate::__fmi_export!(@fn $name: $ty (c: C, $($a: $t),*) -> S
            => k::with_call::<M>(&V, stringify!($name), c, |$i, $n| $body));
    };
    // A mode change: the instance and nothing else.
    (@mode $name:ident : $ty:ident => $method:ident) => {
        $crate::__fmi_export!(@with $name: $ty () |i, call| i.$method(call));
    };
    // Refused with the reason `e::$why`; the other arguments are not read.
    (@unsupported $name:ident : $ty:ident ($($a:ident : $t:ty),*) $why:ident) => {
        $crate::__fmi_export!(@fn $name: $ty (c: C, $($a: $t),*) -> S
            => k::unsupported::<M>(&V, stringify!($name), c, e::$why));
    };
    // The six FMU-state calls (get, set, free, size, serialize, deserialize), given their
    // names and types, the handle type and the byte type.
    (@fmu_states $g:ident $gt:ident $s:ident $st:ident $f:ident $ft:ident $z:ident $zt:ident
        $w:ident $wt:ident $d:ident $dt:ident; $h:ty, $byte:ty) => {
        $crate::__fmi_export!(@k $g: $gt (c: C, s: *mut $h) -> S
            => handle(c, s, |i, call, h| i.get_fmu_state(call, h)));
        $crate::__fmi_export!(@k $s: $st (c: C, s: $h) -> S => set_fmu_state(c, s));
        $crate::__fmi_export!(@k $f: $ft (c: C, s: *mut $h) -> S
            => handle(c, s, |i, call, h| i.free_fmu_state(call, h)));
        $crate::__fmi_export!(@k $z: $zt (c: C, s: $h, size: *mut usize) -> S
            => serialized_size(c, s, size));
        $crate::__fmi_export!(@k $w: $wt (c: C, s: $h, b: *mut $byte, size: usize) -> S
            => serialize(c, s, b.cast(), size));
        $crate::__fmi_export!(@k $d: $dt (c: C, b: *const $byte, size: usize, s: *mut $h) -> S
            => deserialize(c, b.cast(), size, s));
    };
    // A typed get (`*mut`) or set (`*const`) of FMI 2.0: (c, vr, n, values).
    (@access2 $name:ident : $ty:ident, $p:ty => $method:ident) => {
        $crate::__fmi_export!(@fn $name: $ty (c: C, vr: Vr, n: usize, v: $p) -> S
            => k::access::<M, $p>(&V, stringify!($name), c, vr, n, v, None,
                |i, call, r, v| i.$method(call, r, v)));
    };
    // The get (values `*mut $t`) and the set (`*const $t`) of each FMI 2.0 type.
    (@access2_types $($get:ident $gty:ident $set:ident $sty:ident $t:ty
        => $gm:ident, $sm:ident);* $(;)?) => {
        $(
            $crate::__fmi_export!(@access2 $get: $gty, *mut $t => $gm);
            $crate::__fmi_export!(@access2 $set: $sty, *const $t => $sm);
        )*
    };
    // A typed get or set of FMI 3.0: (c, vr, nvr, values, nValues).
    (@access3 $name:ident : $ty:ident, $p:ty => $method:ident) => {
        $crate::__fmi_export!(@fn $name: $ty (c: C, vr: Vr, nvr: usize, v: $p, nv: usize) -> S
            => k::access::<M, $p>(&V, stringify!($name), c, vr, nvr, v, Some(nv),
                |i, call, r, v| i.$method(call, r, v)));
    };
    // A get or set of an FMI 3.0 type this FMU has no variables of (named `$what`).
    (@none $name:ident : $ty:ident ($($a:ident : $t:ty),*) $what:expr) => {
        $crate::__fmi_export!(@fn $name: $ty (c: C, vr: Vr, nvr: usize, $($a: $t),*) -> S
            => e::no_such_type::<M>(stringify!($name), $what, c, vr, nvr));
    };
    // The get and the set of each such type: its name, the two calls, its C type.
    (@none_types $($what:ident $get:ident $gty:ident $set:ident $sty:ident $t:ty);* $(;)?) => {
        $(
            $crate::__fmi_export!(@none $get: $gty (_v: *mut $t, _n: usize) stringify!($what));
            $crate::__fmi_export!(@none $set: $sty (_v: *const $t, _n: usize) stringify!($what));
        )*
    };
}
