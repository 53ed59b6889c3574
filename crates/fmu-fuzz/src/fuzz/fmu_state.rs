//! The FMU-state call families: get, set, free (and the standard's double free), serialize
//! and deserialize, with blobs that are valid, truncated, bit-flipped or re-sealed wrong.

use super::*;
use crate::states::{Handle, Hooks};

/// The FMI 2.0 hooks of the shared state flows: no foreign handles (NULL is refused), every
/// state restorable, nothing kept of freed handles.
impl Hooks for Fuzzer<'_> {
    type V = V2;
    fn foreign(&mut self) -> (Handle, &'static str) {
        (null_mut(), "NULL")
    }
    fn keep_found_state(&mut self) -> bool {
        true
    }
    fn may_restore(&self, _i: usize, _snap: &Snap) -> bool {
        true
    }
    fn forget_handle(&mut self, _h: Handle) {}
}

impl Fuzzer<'_> {
    /// A non-finite value read from an instance restored from a corrupt payload: allowed
    /// only in the Error state (a state saved after a failed step). Ask the FMU which
    /// state it is in: fmi2Terminate is refused with a message naming the state unless the
    /// state is StepComplete (then it is accepted, which also ends the tainted run).
    pub(super) fn tainted_nonfinite(&mut self, inst: Option<usize>) {
        let (api, on) = (self.api, [c"logStatusError".as_ptr()]);
        // SAFETY: a live instance; one valid category name.
        let logging =
            |c, x| unsafe { api.fmi2SetDebugLogging(c, x as fmi2Boolean, 1, on.as_ptr()) };
        // SAFETY: a live instance.
        let terminate = |c| unsafe { api.fmi2Terminate(c) };
        // The state is now unknown (fmi2Terminate may have been accepted): reset it.
        if let Some(i) = self.tainted_read(inst, "fmi2Terminate", logging, terminate) {
            self.reset(Some(i));
        }
    }
}
