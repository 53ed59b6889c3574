//! The status codes and log categories every glue module names: a leaf (it imports
//! nothing of the glue), so the instance, the logger and the XML writers can all use it.

use crate::sys::{fmi2Status, fmi2Status_fmi2Error, fmi2Status_fmi2Fatal};
use crate::sys::{fmi2Status_fmi2OK, fmi2Status_fmi2Warning};

/// The status of a call; FMI 3.0's fmi3Status has the same values (OK 0 … Fatal 4).
pub type Status = fmi2Status;
pub const OK: Status = fmi2Status_fmi2OK;
pub const WARNING: Status = fmi2Status_fmi2Warning;
pub const ERROR: Status = fmi2Status_fmi2Error;
pub const FATAL: Status = fmi2Status_fmi2Fatal;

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
