//! The callbacks an importer gives an FMU, once for every importer of this repo: FMI 2.0's
//! callback struct (logger, allocateMemory, freeMemory, componentEnvironment) and FMI 3.0's
//! logger, both logging into the [`LogSink`] passed as the environment. Plain C types, not
//! fmi-sys's (fmu-harness is cross-built without bindgen); fmu-fuzz checks them against
//! fmi-sys's binding of the headers at build time.

use crate::log::{LogEntry, LogSink};
use crate::status::Status;
use std::ffi::{c_char, c_void, CStr};
use std::sync::atomic::{AtomicU64, Ordering};

/// `fmi2CallbackLogger` (fmi2FunctionTypes.h): printf-style, so variadic.
pub type Logger2 =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, ...);
/// `fmi3LogMessageCallback` (fmi3FunctionTypes.h): plain text, no instance name.
pub type Logger3 = unsafe extern "C" fn(*mut c_void, Status, *const c_char, *const c_char);

/// `fmi2CallbackFunctions`, field for field.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct Callbacks2 {
    pub logger: Option<Logger2>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    pub component_environment: *mut c_void,
}

/// Calls of our allocateMemory / freeMemory (the FMUs declare
/// canNotUseMemoryManagementFunctions = true, so these stay 0; counted to show it).
pub static ALLOCATIONS: AtomicU64 = AtomicU64::new(0);
pub static FREES: AtomicU64 = AtomicU64::new(0);

/// A C string from the FMU as text (`<NULL>` for NULL).
///
/// # Safety
/// `p` is NULL or NUL-terminated and alive for the call.
pub unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".into()
    } else {
        // SAFETY: non-null and NUL-terminated by the caller's contract; copied at once.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The sink an instance logs into: the environment given at instantiation (or none).
///
/// # Safety
/// `env` is NULL or a [`LogSink`] that outlives the instance.
unsafe fn sink<'a>(env: *mut c_void) -> Option<&'a LogSink> {
    // SAFETY: the caller's contract.
    unsafe { (env as *const LogSink).as_ref() }
}

/// The FMI 2.0 logger. C declares it variadic; the glue passes a complete message with `%`
/// escaped as `%%` and no further arguments, so a non-variadic function with the five fixed
/// parameters receives them correctly (x86-64 System V and Windows, AArch64: the fixed
/// arguments of a variadic call are passed exactly like those of a normal call).
unsafe extern "C" fn logger2(
    env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the componentEnvironment we passed.
    if let Some(sink) = unsafe { sink(env) } {
        // SAFETY: NUL-terminated strings from the FMU, alive for the call.
        let (instance, category, raw) = unsafe { (text(instance), text(category), text(message)) };
        sink.push_printf(instance, status, category, &raw);
    }
}

/// The FMI 3.0 logger: the message is plain text; the environment tells the instance.
unsafe extern "C" fn logger3(
    env: *mut c_void,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the instanceEnvironment we passed.
    if let Some(sink) = unsafe { sink(env) } {
        // SAFETY: NUL-terminated strings from the FMU, alive for the call.
        let (category, message) = unsafe { (text(category), text(message)) };
        sink.push(LogEntry { instance: String::new(), status, category, message });
    }
}

unsafe extern "C" fn allocate_memory(n: usize, size: usize) -> *mut c_void {
    ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
    // SAFETY: plain calloc, as the standard specifies for allocateMemory.
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn free_memory(p: *mut c_void) {
    FREES.fetch_add(1, Ordering::Relaxed);
    // SAFETY: p came from allocate_memory (or is NULL, which free accepts).
    unsafe { free(p) }
}

extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

/// The callback struct to pass to fmi2Instantiate, logging into `sink` (which must outlive
/// the instance).
pub fn callbacks2(sink: &LogSink) -> Callbacks2 {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char);
    let fixed: Fixed = logger2;
    // SAFETY: see `logger2`: the same fixed parameters; no variadic argument is ever read.
    let logger = unsafe { std::mem::transmute::<Fixed, Logger2>(fixed) };
    Callbacks2 {
        logger: Some(logger),
        allocate_memory: Some(allocate_memory),
        free_memory: Some(free_memory),
        step_finished: None,
        component_environment: sink as *const LogSink as *mut c_void,
    }
}

/// The logger to pass to fmi3Instantiate*, with `sink` (which must outlive the instance)
/// as its `instanceEnvironment`.
pub fn logger3_for(sink: &LogSink) -> (Option<Logger3>, *mut c_void) {
    (Some(logger3), sink as *const LogSink as *mut c_void)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// Both loggers record into the sink given as the environment, FMI 2.0's through the
    /// printf unescaping, and allocateMemory/freeMemory count their calls.
    #[test]
    fn loggers_record_into_the_environment() {
        let sink = LogSink::new(8);
        let cb = callbacks2(&sink);
        let log2 = cb.logger.unwrap();
        // SAFETY: the environment is `sink`; valid NUL-terminated strings.
        unsafe {
            log2(cb.component_environment, c"i".as_ptr(), 3, c"cat".as_ptr(), c"50%%".as_ptr())
        };
        let (log3, env) = logger3_for(&sink);
        // SAFETY: as above; NULL message.
        unsafe { log3.unwrap()(env, 1, c"c3".as_ptr(), std::ptr::null()) };
        let got: Vec<(String, Status, String, String)> = sink
            .take()
            .into_iter()
            .map(|e| (e.instance, e.status, e.category, e.message))
            .collect();
        assert_eq!(
            got,
            [
                ("i".into(), 3, "cat".into(), "50%".into()),
                (String::new(), 1, "c3".into(), "<NULL>".into())
            ]
        );
        let (a, f) = (ALLOCATIONS.load(Ordering::Relaxed), FREES.load(Ordering::Relaxed));
        // SAFETY: calloc'd memory given back to free_memory once.
        unsafe { cb.free_memory.unwrap()(cb.allocate_memory.unwrap()(4, 8)) };
        assert_eq!(
            (ALLOCATIONS.load(Ordering::Relaxed), FREES.load(Ordering::Relaxed)),
            (a + 1, f + 1)
        );
    }
}
