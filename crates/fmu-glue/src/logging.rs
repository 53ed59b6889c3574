//! The FMI logger: categories, per-instance switches (fmi2SetDebugLogging) and the
//! messages every call writes. Messages reach the master pre-formatted, with `%` escaped,
//! because the FMI logger is a printf-style function.

use crate::instance::{Instance, State, Status, ERROR, FATAL, OK};
use crate::pointers::cstring;
use crate::sys::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment};
use crate::sys3::{fmi3InstanceEnvironment, fmi3LogMessageCallback};
use crate::Model;

/// Log categories, in the order of `<LogCategories>`.
pub const CATEGORIES: [(&str, &str); 7] = [
    ("logEvents", "Instance life cycle: initialization, termination, reset, FMU state"),
    ("logCalls", "Every call with its arguments (verbose)"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error, with the reason"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logAll", "Every message of every category"),
];
pub(crate) const CAT_EVENTS: usize = 0;
pub(crate) const CAT_CALLS: usize = 1;
pub(crate) const CAT_ERROR: usize = 4;
pub(crate) const CAT_FATAL: usize = 5;
pub(crate) const CAT_ALL: usize = 6;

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

impl<M: Model> Instance<M> {
    fn enabled(&self, cat: usize) -> bool {
        self.categories[cat] || self.categories[CAT_ALL]
    }

    pub fn log(&self, status: Status, cat: usize, msg: &str) {
        if !self.enabled(cat) {
            return;
        }
        let c = cstring(CATEGORIES[cat].0);
        match self.logger {
            Logger::Fmi2(Some(logger), env) => {
                let text = cstring(&msg.replace('%', "%%"));
                // SAFETY: `logger` and `env` are what the master passed to fmi2Instantiate,
                // valid until fmi2FreeInstance (FMI 2.0); the strings are NUL-terminated and
                // alive until the call returns; the message holds no conversion (`%`
                // doubled).
                unsafe {
                    logger(env, self.instance_name.as_ptr(), status, c.as_ptr(), text.as_ptr())
                };
            }
            Logger::Fmi3(Some(logger), env) => {
                // The FMI 3.0 logger takes the message as it is (not printf-style).
                let text = cstring(msg);
                // SAFETY: `logger` and `env` are what the importer passed to
                // fmi3Instantiate*, valid until fmi3FreeInstance (FMI 3.0); the strings are
                // NUL-terminated and alive until the call returns.
                unsafe { logger(env, status, c.as_ptr(), text.as_ptr()) };
            }
            _ => {}
        }
    }

    /// Log an error and return fmi2Error.
    pub fn error(&self, call: &str, msg: &str) -> Status {
        self.log(ERROR, CAT_ERROR, &format!("{call}: {msg}"));
        ERROR
    }

    pub fn fatal(&mut self, call: &str, msg: &str) -> Status {
        self.state = State::Error;
        self.log(FATAL, CAT_FATAL, &format!("{call}: {msg}"));
        FATAL
    }

    pub fn event(&self, msg: &str) {
        self.log(OK, CAT_EVENTS, msg);
    }

    /// Per-call trace; the message is only built when `logCalls` (or `logAll`) is on.
    pub fn trace(&self, msg: impl FnOnce() -> String) {
        if self.enabled(CAT_CALLS) {
            self.log(OK, CAT_CALLS, &msg());
        }
    }

    /// fmi2SetDebugLogging: every category name is checked before any switch changes.
    pub fn set_debug_logging(
        &mut self,
        call: &str,
        logging_on: bool,
        categories: &[String],
    ) -> Status {
        if categories.is_empty() {
            self.categories = [logging_on; CATEGORIES.len()];
            return OK;
        }
        // Check every name before changing anything.
        for name in categories {
            if !CATEGORIES.iter().any(|(c, _)| c == name) {
                let known: Vec<&str> = CATEGORIES.iter().map(|c| c.0).collect();
                return self.error(
                    call,
                    &format!(
                        "unknown log category `{name}`; known categories: {}",
                        known.join(", ")
                    ),
                );
            }
        }
        for name in categories {
            if let Some(i) = CATEGORIES.iter().position(|(c, _)| c == name) {
                self.categories[i] = logging_on;
                if i == CAT_ALL && !logging_on {
                    self.categories = [false; CATEGORIES.len()];
                }
            }
        }
        OK
    }
}
