//! The FMU-state call families: get, set, free (and the standard's double free), serialize
//! and deserialize, with blobs that are valid, truncated, bit-flipped or re-sealed wrong.

use super::*;

/// FNV-1a 64 (the state envelope's checksum; re-sealing lets us build blobs with a valid
/// checksum but a wrong version, GUID or payload).
fn fnv1a64(data: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in data {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Append the envelope checksum to `body` (a state re-sealed after a change).
pub(crate) fn reseal(body: &mut Vec<u8>) {
    let sum = fnv1a64(body);
    body.extend_from_slice(&sum.to_le_bytes());
}

impl Fuzzer<'_> {
    // ------------------------------------------------------------------ FMU states

    pub(super) fn get_fmu_state(&mut self, inst: Option<usize>) {
        let api = self.api;
        let (c, inst) = match inst {
            Some(i) if !self.rng.chance(0.04) => (self.live[i].c, Some(i)),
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
        if self.rng.chance(0.05) {
            // SAFETY: NULL out-pointer is refused.
            self.call("fmi2GetFMUstate", Some(i), &[ERROR], || unsafe {
                (api.get_fmu_state)(c, null_mut())
            });
            return;
        }
        let reuse = !self.live[i].states.is_empty()
            && (self.live[i].states.len() >= MAX_STATES || self.rng.chance(0.4));
        if reuse {
            let k = self.rng.below(self.live[i].states.len());
            let mut s = self.live[i].states[k].0;
            let before = s;
            // SAFETY: our live handle: the FMU overwrites it in place.
            let st = self.call("fmi2GetFMUstate", Some(i), &[OK], || unsafe {
                (api.get_fmu_state)(c, &mut s)
            });
            if st == OK {
                if s != before {
                    self.fail("fmi2GetFMUstate on an existing handle allocated a new one".into());
                }
                self.live[i].states[k].1 = self.live[i].m.clone();
                self.report.states_saved += 1;
            }
        } else {
            let mut s: fmi2FMUstate = null_mut();
            // SAFETY: new handle.
            let st = self.call("fmi2GetFMUstate", Some(i), &[OK], || unsafe {
                (api.get_fmu_state)(c, &mut s)
            });
            if st == OK {
                if s.is_null() {
                    self.fail("fmi2GetFMUstate returned OK and a NULL state".into());
                } else {
                    let m = self.live[i].m.clone();
                    self.live[i].states.push((s, m));
                    self.report.states_saved += 1;
                }
            }
        }
    }

    /// A state handle to use: own (most often), another live instance's, or none.
    pub(super) fn any_state(&mut self, i: usize) -> Option<(usize, usize)> {
        let own = !self.live[i].states.is_empty() && self.rng.chance(0.85);
        if own {
            return Some((i, self.rng.below(self.live[i].states.len())));
        }
        let j = self.rng.below(self.live.len());
        if self.live[j].states.is_empty() {
            None
        } else {
            Some((j, self.rng.below(self.live[j].states.len())))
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
                    self.report.states_restored += 1;
                    if snap.tainted {
                        self.report.tainted_restores += 1;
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
        match self.rng.below(10) {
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
                let j = self.rng.below(self.live.len());
                if j == i || self.live[j].states.is_empty() {
                    return;
                }
                let k = self.rng.below(self.live[j].states.len());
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
                let k = self.rng.below(self.live[i].states.len());
                let mut s = self.live[i].states[k].0;
                // SAFETY: our live handle.
                let r = self.call("fmi2FreeFMUstate", Some(i), &[OK], || unsafe {
                    (api.free_fmu_state)(c, &mut s)
                });
                if r == OK {
                    self.live[i].states.swap_remove(k);
                    if !s.is_null() {
                        self.fail("fmi2FreeFMUstate did not set the handle to NULL".into());
                    }
                    // The standard's double free: the handle is now NULL; freeing it again is a
                    // no-op.
                    if self.rng.chance(0.5) {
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
        if self.rng.chance(0.05) {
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
            self.fail(format!("fmi2SerializedFMUstateSize = {n}"));
            return;
        }
        let mut buf = vec![0u8; n + 16];
        match self.rng.below(10) {
            0 => {
                let small = self.rng.below(n);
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
                let size = if self.rng.chance(0.2) { n + 16 } else { n };
                // SAFETY: buffer of n + 16 ≥ size bytes.
                let r = self.call("fmi2SerializeFMUstate", Some(i), &[OK], || unsafe {
                    (api.serialize_fmu_state)(c, s, buf.as_mut_ptr() as *mut fmi2Byte, size)
                });
                if r == OK {
                    if buf[n..].iter().any(|b| *b != 0) {
                        self.fail("fmi2SerializeFMUstate wrote past the serialized size".into());
                    }
                    buf.truncate(n);
                    if self.blobs.len() >= MAX_BLOBS {
                        let drop = self.rng.below(self.blobs.len());
                        self.blobs.swap_remove(drop);
                    }
                    self.blobs.push((buf, snap));
                }
            }
        }
    }

    /// Blob variants: valid, or corrupt in one of several ways. Returns (bytes, outcome):
    /// outcome Some(snap) = the FMU must accept it as that state; None = must refuse;
    /// the payload-corrupt variant is accepted by the envelope check and gives a tainted state.
    pub(super) fn blob_variant(&mut self) -> (Vec<u8>, Option<Snap>, &'static str) {
        if self.blobs.is_empty() || self.rng.chance(0.1) {
            let n = *self.rng.pick(&[0usize, 1, 7, 31, 64, 300]);
            let mut b: Vec<u8> = (0..n).map(|_| self.rng.next_u64() as u8).collect();
            if n >= 8 && self.rng.chance(0.5) {
                b[..8].copy_from_slice(b"QFTCFMU\0");
            }
            return (b, None, "garbage");
        }
        let (blob, snap) = self.blobs[self.rng.below(self.blobs.len())].clone();
        let n = blob.len();
        let body_len = n - 8;
        let mut b = blob.clone();
        match self.rng.below(9) {
            0 | 1 => (b, Some(snap), "valid"),
            2 => {
                b.truncate(self.rng.below(n));
                (b, None, "truncated")
            }
            3 => {
                let k = self.rng.below(n);
                b[k] ^= 1 << self.rng.below(8);
                (b, None, "bit flip")
            }
            4 => {
                b.truncate(body_len);
                // Any version but the one the blob carries (the FMU's own): a fixed list
                // went stale when the format moved to version 2, and a "wrong" version equal
                // to the current one is just the valid blob again.
                let cur = u32::from_le_bytes([b[8], b[9], b[10], b[11]]);
                let v = match *self.rng.pick(&[0u32, 1, 2, 3, 4]) {
                    0 => 0,
                    1 => cur.wrapping_sub(1),
                    2 => cur.wrapping_add(1),
                    3 => 999,
                    _ => u32::MAX,
                };
                let v = if v == cur { cur ^ 0x8000_0000 } else { v };
                b[8..12].copy_from_slice(&v.to_le_bytes());
                reseal(&mut b);
                (b, None, "wrong version (resealed)")
            }
            5 => {
                b.truncate(body_len);
                // The GUID text starts after magic(8) + version(4) + length(4); change one digit.
                let k = 16 + 1 + self.rng.below(8);
                b[k] = if b[k] == b'0' { b'1' } else { b'0' };
                reseal(&mut b);
                (b, None, "wrong GUID (resealed)")
            }
            6 => {
                b.truncate(body_len);
                b.extend_from_slice(&[0, 1, 2]);
                reseal(&mut b);
                (b, None, "trailing bytes (resealed)")
            }
            _ => {
                // Corrupt the payload and reseal: the envelope is valid, the content is not.
                b.truncate(body_len);
                let guid_len = u32::from_le_bytes([b[12], b[13], b[14], b[15]]) as usize;
                let payload_start = 16 + guid_len + 8;
                if payload_start >= body_len {
                    return (blob, Some(snap), "valid");
                }
                let span = body_len - payload_start;
                for _ in 0..1 + self.rng.below(3) {
                    let k = payload_start + self.rng.below(span);
                    if self.rng.chance(0.5) && k + 8 <= body_len {
                        let word = *self.rng.pick(&[
                            u64::MAX,
                            0x7ff8_0000_0000_0000,
                            0x7ff0_0000_0000_0000,
                            1 << 40,
                            0,
                        ]);
                        b[k..k + 8].copy_from_slice(&word.to_le_bytes());
                    } else {
                        b[k] = self.rng.next_u64() as u8;
                    }
                }
                reseal(&mut b);
                let mut t = snap;
                t.tainted = true;
                (b, Some(t), "corrupt payload (resealed)")
            }
        }
    }

    pub(super) fn deserialize(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        let (bytes, outcome, _what) = self.blob_variant();
        let accept = outcome.is_some();
        let snap = outcome.unwrap_or_else(|| Snap::fresh(0, &[]));
        if self.rng.chance(0.04) {
            let mut s: fmi2FMUstate = null_mut();
            // SAFETY: NULL data with size > 0 is refused.
            self.call("fmi2DeSerializeFMUstate", Some(i), &[ERROR], || unsafe {
                (api.deserialize_fmu_state)(c, std::ptr::null(), 40, &mut s)
            });
            return;
        }
        if self.rng.chance(0.03) {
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
            && (self.live[i].states.len() >= MAX_STATES || self.rng.chance(0.3));
        let k = if reuse { Some(self.rng.below(self.live[i].states.len())) } else { None };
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
                    self.report.corrupt_payloads_accepted += 1;
                }
                match k {
                    Some(k) => {
                        if s != before {
                            self.fail(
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
                self.report.corrupt_blobs_rejected += 1;
                if s != before {
                    self.fail("a refused fmi2DeSerializeFMUstate changed the handle".into());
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
        self.report.tainted_nonfinite_reads += 1;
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
        self.report.calls += 2;
        let logs = self.live[i].sink.take();
        let in_error =
            s == ERROR && logs.iter().any(|e| e.message.contains("not allowed in state Error"));
        if !in_error {
            let msgs: Vec<String> = logs.into_iter().map(|e| e.message).collect();
            self.fail(format!(
                "a restored state gave a non-finite value outside the Error state \
                (fmi2Terminate: {}, {msgs:?})",
                status_name(s)
            ));
        }
        if !cats[4] && !cats[6] {
            // SAFETY: as above.
            unsafe { (api.set_debug_logging)(c, 0, 1, on.as_ptr()) };
            self.report.calls += 1;
        }
        // The state is now unknown (fmi2Terminate may have been accepted): reset it.
        self.reset(Some(i));
    }
}
