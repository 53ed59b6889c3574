//! The FMI logger of an instance: per-instance switches (fmi2SetDebugLogging) and the
//! messages every call writes. Messages reach the master pre-formatted, with `%` escaped,
//! because the FMI logger is a printf-style function. The categories are in
//! [`crate::codes`], the callbacks in [`crate::sink`].

pub use crate::codes::CATEGORIES;
use crate::codes::{Status, CAT_ALL, CAT_CALLS, CAT_ERROR, CAT_EVENTS, CAT_FATAL};
use crate::codes::{ERROR, FATAL, OK};
use crate::instance::{Instance, State};
use crate::pointers::cstring;
pub use crate::sink::{log_raw, log_raw3, Logger};
use crate::Model;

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
