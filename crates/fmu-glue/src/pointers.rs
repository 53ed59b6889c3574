//! C strings and arrays from the master: the only place raw argument pointers become Rust
//! values. Each function states the FMI 2.0 rule it relies on; a NULL where the standard
//! allows none gives `None`, so the calling method can refuse the call with a message.

use crate::sys::fmi2String;
use std::ffi::{CStr, CString};

/// Text of a C string argument, or None for null.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string that stays valid during the call.
pub unsafe fn c_str(p: fmi2String) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: `p` is non-null (checked above) and, per this function's contract, points
        // to a NUL-terminated string valid for the call; the text is copied out at once.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// A C string for the logger: interior NULs (which would cut the text) become spaces.
pub(crate) fn cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// Build the slice of `n` elements behind `p`; None (and the caller errors) when p is null
/// but n > 0. n = 0 gives an empty slice whatever p is.
///
/// # Safety
/// When non-null, `p` points to at least `n` valid, initialised elements that nothing
/// writes during `'a`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: `p` is non-null (checked above) and points to `n` initialised elements
        // not written during `'a` (this function's contract, the FMI rule for `vr` and
        // `value` arrays of length `nvr`).
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// As [`slice()`], writable.
///
/// # Safety
/// When non-null, `p` points to at least `n` writable elements that nothing else reads or
/// writes during `'a`.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: `p` is non-null (checked above) and points to `n` writable elements used
        // by nothing else during `'a` (this function's contract: the master's output array
        // of length `nvr`, or its buffer of `size` bytes).
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// C string array to `Vec<String>` (fmi2SetDebugLogging's categories); None when the array
/// is NULL with n > 0 or holds a NULL entry.
///
/// # Safety
/// `p` is null or points to `n` entries, each null or a NUL-terminated string.
pub unsafe fn strings(p: *const fmi2String, n: usize) -> Option<Vec<String>> {
    // SAFETY: this function's contract: `p` is null or points to `n` entries.
    let s = unsafe { slice(p, n) }?;
    let mut out = Vec::with_capacity(n);
    for q in s {
        // SAFETY: each entry is null or a NUL-terminated string (this function's contract).
        out.push(unsafe { c_str(*q) }?);
    }
    Some(out)
}

/// An importer's value array: `*const T` for a set (read), `*mut T` for a get (written).
/// One generic get/set serves both directions, with the direction in the type.
pub trait Values: Copy {
    /// The Rust view of the array: `&[T]` or `&mut [T]`.
    type View<'a>;
    /// True for an output array (a get).
    const WRITTEN: bool;
    fn is_null(self) -> bool;
    /// The `n` elements; None for NULL with `n > 0`.
    ///
    /// # Safety
    /// The contract of [`slice()`] (read) or [`slice_mut()`] (written).
    unsafe fn view<'a>(self, n: usize) -> Option<Self::View<'a>>;
}

macro_rules! values {
    ($p:ty, $view:ty, $written:literal, $f:ident) => {
        impl<T: 'static> Values for $p {
            type View<'a> = $view;
            const WRITTEN: bool = $written;
            fn is_null(self) -> bool {
                <$p>::is_null(self)
            }
            unsafe fn view<'a>(self, n: usize) -> Option<$view> {
                // SAFETY: the contract of `slice` / `slice_mut` is this function's.
                unsafe { $f(self, n) }
            }
        }
    };
}
values!(*const T, &'a [T], false, slice);
values!(*mut T, &'a mut [T], true, slice_mut);
