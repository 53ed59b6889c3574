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
