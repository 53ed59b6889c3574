//! The FMU-state call families: get, set, free (and the standard's double free), serialize
//! and deserialize, with blobs that are valid, truncated, bit-flipped or re-sealed wrong.

use super::*;
use crate::shared::{WrongVersion, V2};
use crate::states::{impl_states, States};

impl Fuzzer<'_> {
    // ------------------------------------------------------------------ FMU states

    pub(super) fn set_fmu_state(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        match self.any_state(i) {
            Some((j, k)) => {
                let (s, snap) = self.live[j].states[k].clone();
                // Another instance's state is refused (a state moves between instances by
                // serializing it); one restored from a corrupt payload may be refused.
                let allowed: &[fmi2Status] = if j != i {
                    &[ERROR]
                } else if snap.tainted {
                    &[OK, ERROR]
                } else {
                    &[OK]
                };
                // SAFETY: a live handle of this FMU.
                let r = self.call("fmi2SetFMUstate", Some(i), allowed, || unsafe {
                    (api.set_fmu_state)(c, s)
                });
                if r == OK {
                    self.core.report.states_restored += 1;
                    if snap.tainted {
                        self.core.report.tainted_restores += 1;
                    }
                    self.live[i].m = snap;
                }
            }
            None => {
                // SAFETY: NULL state is refused.
                self.call("fmi2SetFMUstate", Some(i), &[ERROR], || unsafe {
                    (api.set_fmu_state)(c, null_mut())
                });
            }
        }
    }

    pub(super) fn free_fmu_state(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else {
            let mut s: fmi2FMUstate = null_mut();
            // SAFETY: NULL component.
            self.call("fmi2FreeFMUstate", None, &[ERROR], || unsafe {
                (api.free_fmu_state)(null_mut(), &mut s)
            });
            return;
        };
        let c = self.live[i].c;
        match self.core.rng.below(10) {
            0 => {
                // SAFETY: NULL out-pointer is refused.
                self.call("fmi2FreeFMUstate", Some(i), &[ERROR], || unsafe {
                    (api.free_fmu_state)(c, null_mut())
                });
            }
            1 | 2 => {
                // *state == NULL: nothing to free (what a second free through the same,
                // now NULL, handle does).
                let mut s: fmi2FMUstate = null_mut();
                // SAFETY: pointer to a NULL handle.
                self.call("fmi2FreeFMUstate", Some(i), &[OK], || unsafe {
                    (api.free_fmu_state)(c, &mut s)
                });
            }
            3 => {
                // Another instance's state: refused (it owns it and frees it).
                let j = self.core.rng.below(self.live.len());
                if j == i || self.live[j].states.is_empty() {
                    return;
                }
                let k = self.core.rng.below(self.live[j].states.len());
                let mut s = self.live[j].states[k].0;
                // SAFETY: a live handle of this FMU.
                let r = self.call("fmi2FreeFMUstate", Some(i), &[ERROR], || unsafe {
                    (api.free_fmu_state)(c, &mut s)
                });
                if r == OK {
                    self.live[j].states.swap_remove(k);
                }
            }
            _ => {
                if self.live[i].states.is_empty() {
                    return;
                }
                let k = self.core.rng.below(self.live[i].states.len());
                let mut s = self.live[i].states[k].0;
                // SAFETY: our live handle.
                let r = self.call("fmi2FreeFMUstate", Some(i), &[OK], || unsafe {
                    (api.free_fmu_state)(c, &mut s)
                });
                if r == OK {
                    self.live[i].states.swap_remove(k);
                    if !s.is_null() {
                        self.core.fail("fmi2FreeFMUstate did not set the handle to NULL".into());
                    }
                    // The standard's double free: the handle is now NULL; freeing it again is a
                    // no-op.
                    if self.core.rng.chance(0.5) {
                        // SAFETY: pointer to the (now NULL) handle.
                        self.call("fmi2FreeFMUstate", Some(i), &[OK], || unsafe {
                            (api.free_fmu_state)(c, &mut s)
                        });
                    }
                }
            }
        }
    }

    /// A non-finite value read from an instance restored from a corrupt payload: allowed
    /// only in the Error state (a state saved after a failed step). Ask the FMU which
    /// state it is in: fmi2Terminate is refused with a message naming the state unless the
    /// state is StepComplete (then it is accepted, which also ends the tainted run).
    pub(super) fn tainted_nonfinite(&mut self, inst: Option<usize>) {
        self.core.report.tainted_nonfinite_reads += 1;
        let Some(i) = inst else { return };
        let (api, c, cats) = (self.api, self.live[i].c, self.live[i].cats);
        let on = [c"logStatusError".as_ptr()];
        // SAFETY: live instance; one valid category name.
        let logging = |x| unsafe { (api.set_debug_logging)(c, x as fmi2Boolean, 1, on.as_ptr()) };
        // SAFETY: live instance.
        let terminate = || unsafe { (api.terminate)(c) };
        self.core.check_in_error(&self.live[i].sink, cats, "fmi2Terminate", logging, terminate);
        // The state is now unknown (fmi2Terminate may have been accepted): reset it.
        self.reset(Some(i));
    }
}

impl_states!(
    Fuzzer,
    V2,
    fmi2Byte,
    [
        "fmi2GetFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
    ],
    2,
    WrongVersion::Pick,
    refused: |_f| null_mut(),
    empty: Snap::fresh(0, &[])
);
