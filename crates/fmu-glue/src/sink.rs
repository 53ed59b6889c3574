//! Where messages go before and outside an instance: the importer's logger callback in
//! the signature of its FMI version, and the calls that log before an instance exists. A
//! leaf beside [`crate::codes`]: it knows no instance.

use crate::codes::Status;
use crate::pointers::cstring;
use crate::sys::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment};
use crate::sys3::{fmi3InstanceEnvironment, fmi3LogMessageCallback};

/// Log before an instance exists (fmi2Instantiate failures).
///
/// # Safety
/// `functions.logger`, when set, is a logger callback of the FMI 2.0 signature that may be
/// called with `functions.componentEnvironment`.
pub unsafe fn log_raw(
    functions: &fmi2CallbackFunctions,
    instance_name: &str,
    status: Status,
    category: &str,
    msg: &str,
) {
    if let Some(logger) = functions.logger {
        let name = cstring(instance_name);
        let cat = cstring(category);
        let text = cstring(&msg.replace('%', "%%"));
        // SAFETY: `logger` is the master's callback (this function's contract); the three
        // strings are NUL-terminated CStrings alive until the call returns, and the message
        // holds no conversion (`%` doubled), so the variadic part is never read.
        unsafe {
            logger(
                functions.componentEnvironment,
                name.as_ptr(),
                status,
                cat.as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

/// Where an instance's messages go: the callback and environment the importer passed at
/// instantiation, in the signature of its FMI version.
#[derive(Clone, Copy)]
pub enum Logger {
    Fmi2(fmi2CallbackLogger, fmi2ComponentEnvironment),
    Fmi3(fmi3LogMessageCallback, fmi3InstanceEnvironment),
}

/// Log before an FMI 3.0 instance exists (fmi3Instantiate* failures).
///
/// # Safety
/// `logger`, when set, is a callback of the FMI 3.0 signature, callable with `env`.
pub unsafe fn log_raw3(
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    status: Status,
    category: &str,
    msg: &str,
) {
    if let Some(logger) = logger {
        let cat = cstring(category);
        let text = cstring(msg);
        // SAFETY: `logger` is the importer's callback (this function's contract); both
        // strings are NUL-terminated CStrings alive until the call returns.
        unsafe { logger(env, status, cat.as_ptr(), text.as_ptr()) };
    }
}
