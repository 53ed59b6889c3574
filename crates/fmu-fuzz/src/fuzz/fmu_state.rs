//! The FMU-state call families: get, set, free (and the standard's double free), serialize
//! and deserialize, with blobs that are valid, truncated, bit-flipped or re-sealed wrong.

use super::*;
use crate::shared::{blob_variant, WrongVersion};

impl Fuzzer<'_> {
    // ------------------------------------------------------------------ FMU states

    pub(super) fn get_fmu_state(&mut self, inst: Option<usize>) {
        let api = self.api;
        let (c, inst) = match inst {
            Some(i) if !self.core.rng.chance(0.04) => (self.live[i].c, Some(i)),
            _ => (null_mut(), None),
        };
        let Some(i) = inst else {
            let mut s: fmi2FMUstate = null_mut();
            // SAFETY: NULL component is refused.
            self.call("fmi2GetFMUstate", None, &[ERROR], || unsafe {
                (api.get_fmu_state)(c, &mut s)
            });
            return;
        };
        if self.core.rng.chance(0.05) {
            // SAFETY: NULL out-pointer is refused.
            self.call("fmi2GetFMUstate", Some(i), &[ERROR], || unsafe {
                (api.get_fmu_state)(c, null_mut())
            });
            return;
        }
        let reuse = !self.live[i].states.is_empty()
            && (self.live[i].states.len() >= MAX_STATES || self.core.rng.chance(0.4));
        if reuse {
            let k = self.core.rng.below(self.live[i].states.len());
            let mut s = self.live[i].states[k].0;
            let before = s;
            // SAFETY: our live handle: the FMU overwrites it in place.
            let st = self.call("fmi2GetFMUstate", Some(i), &[OK], || unsafe {
                (api.get_fmu_state)(c, &mut s)
            });
            if st == OK {
                if s != before {
                    self.core
                        .fail("fmi2GetFMUstate on an existing handle allocated a new one".into());
                }
                self.live[i].states[k].1 = self.live[i].m.clone();
                self.core.report.states_saved += 1;
            }
        } else {
            let mut s: fmi2FMUstate = null_mut();
            // SAFETY: new handle.
            let st = self.call("fmi2GetFMUstate", Some(i), &[OK], || unsafe {
                (api.get_fmu_state)(c, &mut s)
            });
            if st == OK {
                if s.is_null() {
                    self.core.fail("fmi2GetFMUstate returned OK and a NULL state".into());
                } else {
                    let m = self.live[i].m.clone();
                    self.live[i].states.push((s, m));
                    self.core.report.states_saved += 1;
                }
            }
        }
    }

    /// A state handle to use: own (most often), another live instance's, or none.
    pub(super) fn any_state(&mut self, i: usize) -> Option<(usize, usize)> {
        let own = !self.live[i].states.is_empty() && self.core.rng.chance(0.85);
        if own {
            return Some((i, self.core.rng.below(self.live[i].states.len())));
        }
        let j = self.core.rng.below(self.live.len());
        if self.live[j].states.is_empty() {
            None
        } else {
            Some((j, self.core.rng.below(self.live[j].states.len())))
        }
    }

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

    pub(super) fn serialize(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        let Some((j, k)) = self.any_state(i) else {
            let mut n = 0usize;
            // SAFETY: NULL state is refused.
            self.call("fmi2SerializedFMUstateSize", Some(i), &[ERROR], || unsafe {
                (api.serialized_fmu_state_size)(c, null_mut(), &mut n)
            });
            return;
        };
        let (s, snap) = self.live[j].states[k].clone();
        if self.core.rng.chance(0.05) {
            // SAFETY: NULL size pointer is refused.
            self.call("fmi2SerializedFMUstateSize", Some(i), &[ERROR], || unsafe {
                (api.serialized_fmu_state_size)(c, s, null_mut())
            });
            return;
        }
        let mut n = 0usize;
        // Another instance's state is refused: only the instance that made it serializes it.
        let allowed: &[fmi2Status] = if j == i { &[OK] } else { &[ERROR] };
        // SAFETY: live handle, valid out-pointer.
        let r = self.call("fmi2SerializedFMUstateSize", Some(i), allowed, || unsafe {
            (api.serialized_fmu_state_size)(c, s, &mut n)
        });
        if r != OK {
            return;
        }
        if n == 0 || n > 1 << 24 {
            self.core.fail(format!("fmi2SerializedFMUstateSize = {n}"));
            return;
        }
        let mut buf = vec![0u8; n + 16];
        match self.core.rng.below(10) {
            0 => {
                let small = self.core.rng.below(n);
                // SAFETY: buffer larger than `small`; the FMU must refuse a too-small size.
                self.call("fmi2SerializeFMUstate", Some(i), &[ERROR], || unsafe {
                    (api.serialize_fmu_state)(c, s, buf.as_mut_ptr() as *mut fmi2Byte, small)
                });
            }
            1 => {
                // SAFETY: NULL buffer is refused.
                self.call("fmi2SerializeFMUstate", Some(i), &[ERROR], || unsafe {
                    (api.serialize_fmu_state)(c, s, null_mut(), n)
                });
            }
            _ => {
                let size = if self.core.rng.chance(0.2) { n + 16 } else { n };
                // SAFETY: buffer of n + 16 ≥ size bytes.
                let r = self.call("fmi2SerializeFMUstate", Some(i), &[OK], || unsafe {
                    (api.serialize_fmu_state)(c, s, buf.as_mut_ptr() as *mut fmi2Byte, size)
                });
                if r == OK {
                    if buf[n..].iter().any(|b| *b != 0) {
                        self.core
                            .fail("fmi2SerializeFMUstate wrote past the serialized size".into());
                    }
                    buf.truncate(n);
                    self.core.push_blob(&mut self.blobs, (buf, Some(snap)));
                }
            }
        }
    }

    pub(super) fn deserialize(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        let (bytes, outcome) =
            blob_variant(&mut self.core.rng, &self.blobs, 2, WrongVersion::Pick, |mut t| {
                t.tainted = true;
                t
            });
        let accept = outcome.is_some();
        let snap = outcome.unwrap_or_else(|| Snap::fresh(0, &[]));
        if self.core.rng.chance(0.04) {
            let mut s: fmi2FMUstate = null_mut();
            // SAFETY: NULL data with size > 0 is refused.
            self.call("fmi2DeSerializeFMUstate", Some(i), &[ERROR], || unsafe {
                (api.deserialize_fmu_state)(c, std::ptr::null(), 40, &mut s)
            });
            return;
        }
        if self.core.rng.chance(0.03) {
            // SAFETY: NULL out-pointer is refused.
            self.call("fmi2DeSerializeFMUstate", Some(i), &[ERROR], || unsafe {
                (api.deserialize_fmu_state)(
                    c,
                    bytes.as_ptr() as *const fmi2Byte,
                    bytes.len(),
                    null_mut(),
                )
            });
            return;
        }
        let reuse = !self.live[i].states.is_empty()
            && (self.live[i].states.len() >= MAX_STATES || self.core.rng.chance(0.3));
        let k = if reuse { Some(self.core.rng.below(self.live[i].states.len())) } else { None };
        let mut s: fmi2FMUstate = k.map(|k| self.live[i].states[k].0).unwrap_or(null_mut());
        let before = s;
        let allowed: &[fmi2Status] = if accept { &[OK] } else { &[ERROR] };
        // SAFETY: bytes of the given length; s NULL or our live handle.
        let r = self.call("fmi2DeSerializeFMUstate", Some(i), allowed, || unsafe {
            (api.deserialize_fmu_state)(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
        });
        match (r, accept) {
            (OK, true) => {
                if snap.tainted {
                    self.core.report.corrupt_payloads_accepted += 1;
                }
                match k {
                    Some(k) => {
                        if s != before {
                            self.core.fail(
                                "fmi2DeSerializeFMUstate into an existing handle allocated a \
                                new one"
                                    .into(),
                            );
                        }
                        self.live[i].states[k].1 = snap;
                    }
                    None => self.live[i].states.push((s, snap)),
                }
            }
            (ERROR, false) => {
                self.core.report.corrupt_blobs_rejected += 1;
                if s != before {
                    self.core.fail("a refused fmi2DeSerializeFMUstate changed the handle".into());
                }
            }
            _ => {}
        }
    }

    /// A non-finite value read from an instance restored from a corrupt payload: allowed
    /// only in the Error state (a state saved after a failed step). Ask the FMU which
    /// state it is in: fmi2Terminate is refused with a message naming the state unless the
    /// state is StepComplete (then it is accepted, which also ends the tainted run).
    pub(super) fn tainted_nonfinite(&mut self, inst: Option<usize>) {
        self.core.report.tainted_nonfinite_reads += 1;
        let Some(i) = inst else { return };
        let api = self.api;
        let c = self.live[i].c;
        let cats = self.live[i].cats;
        let on = [c"logStatusError".as_ptr()];
        // SAFETY: live instance; one valid category name.
        unsafe { (api.set_debug_logging)(c, 1, 1, on.as_ptr()) };
        self.live[i].sink.clear();
        // SAFETY: live instance.
        let s = unsafe { (api.terminate)(c) };
        self.core.report.calls += 2;
        let logs = self.live[i].sink.take();
        let in_error =
            s == ERROR && logs.iter().any(|e| e.message.contains("not allowed in state Error"));
        if !in_error {
            let msgs: Vec<String> = logs.into_iter().map(|e| e.message).collect();
            self.core.fail(format!(
                "a restored state gave a non-finite value outside the Error state \
                (fmi2Terminate: {}, {msgs:?})",
                status_name(s)
            ));
        }
        if !cats[4] && !cats[6] {
            // SAFETY: as above.
            unsafe { (api.set_debug_logging)(c, 0, 1, on.as_ptr()) };
            self.core.report.calls += 1;
        }
        // The state is now unknown (fmi2Terminate may have been accepted): reset it.
        self.reset(Some(i));
    }
}
