//! FMU states through FMI 3.0: get (new and reused handles), set, free (and the standard's
//! second free through the handle set to NULL), serialize and deserialize, with blobs that
//! are valid, corrupt, or made by an FMI 2.0 instance; handles of other instances, of the
//! FMI 2.0 instance, and handles already freed.

use super::*;

impl Fuzzer3<'_> {
    /// May a state of mirror `snap` be restored into an instance of `iface`? The event mode
    /// exists only with eventModeUsed.
    fn restorable(snap: &Snap, iface: Iface) -> bool {
        snap.st != St::Event || iface == Iface::CsEvent
    }

    /// Is `h` a live state handle of any instance (a freed address given out again)?
    fn handle_live(&self, h: fmi3FMUState) -> bool {
        self.live.iter().any(|l| l.states.iter().any(|(s, _)| *s == h))
    }

    pub(super) fn forget_handle(&mut self, h: fmi3FMUState) {
        if self.stale.len() >= MAX_STALE {
            self.stale.remove(0);
        }
        self.stale.push(h);
    }

    /// A freed handle whose address is not live again, if there is one.
    fn stale_handle(&mut self) -> Option<fmi3FMUState> {
        if self.stale.is_empty() {
            return None;
        }
        let h = self.stale[self.rng.below(self.stale.len())];
        (!self.handle_live(h)).then_some(h)
    }

    pub(super) fn get_fmu_state(&mut self, inst: Option<usize>) {
        let api = self.api;
        let (c, inst) = self.target(inst);
        let Some(i) = inst else {
            let mut s: fmi3FMUState = null_mut();
            // SAFETY: NULL instance is refused.
            self.call("fmi3GetFMUState", None, &[ERROR], || unsafe {
                (api.get_fmu_state)(c, &mut s)
            });
            return;
        };
        if self.rng.chance(0.05) {
            // SAFETY: NULL out-pointer is refused.
            self.call("fmi3GetFMUState", Some(i), &[ERROR], || unsafe {
                (api.get_fmu_state)(c, null_mut())
            });
            return;
        }
        let reuse = !self.live[i].states.is_empty()
            && (self.live[i].states.len() >= MAX_STATES || self.rng.chance(0.4));
        let k = reuse.then(|| self.rng.below(self.live[i].states.len()));
        let mut s = k.map_or(null_mut(), |k| self.live[i].states[k].0);
        let before = s;
        // SAFETY: NULL or our live handle (overwritten in place).
        let st = self
            .call("fmi3GetFMUState", Some(i), &[OK], || unsafe { (api.get_fmu_state)(c, &mut s) });
        if st != OK {
            return;
        }
        let m = self.live[i].m.clone();
        match k {
            Some(k) if s == before => self.live[i].states[k].1 = m,
            Some(_) => {
                self.fail("fmi3GetFMUState on an existing handle allocated a new one".into())
            }
            None if s.is_null() => self.fail("fmi3GetFMUState returned OK and NULL".into()),
            None => self.live[i].states.push((s, m)),
        }
        self.report.states_saved += 1;
    }

    /// A state handle to use: own (most often), another live instance's, or none.
    fn any_state(&mut self, i: usize) -> Option<(usize, usize)> {
        if !self.live[i].states.is_empty() && self.rng.chance(0.85) {
            return Some((i, self.rng.below(self.live[i].states.len())));
        }
        let j = self.rng.below(self.live.len());
        if self.live[j].states.is_empty() {
            None
        } else {
            Some((j, self.rng.below(self.live[j].states.len())))
        }
    }

    /// A handle this instance does not own: freed, made up, of the FMI 2.0 instance, or
    /// NULL.
    fn foreign_handle(&mut self) -> (fmi3FMUState, &'static str) {
        match self.rng.below(3) {
            0 => match self.stale_handle() {
                Some(h) => (h, "freed"),
                // No freed address that is not live again: an address that is never a state
                // (the fuzzer's own), so that the run does not depend on where the
                // allocator puts states.
                None => (&self.stale as *const Vec<fmi3FMUState> as fmi3FMUState, "made-up"),
            },
            1 => match self.live2.as_ref().and_then(|l| l.states.first().copied()) {
                Some(h) => (h, "FMI 2.0"),
                None => (null_mut(), "NULL"),
            },
            _ => (null_mut(), "NULL"),
        }
    }

    pub(super) fn set_fmu_state(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        match self.any_state(i) {
            Some((j, k)) if self.rng.chance(0.9) => {
                let (s, snap) = self.live[j].states[k].clone();
                // Another instance's state is refused (a state moves by serializing it); so
                // is the event mode in an instance without it; a state restored from a
                // corrupt payload may be refused.
                let allowed: &[fmi3Status] =
                    if j != i || !Self::restorable(&snap, self.live[i].iface) {
                        &[ERROR]
                    } else if snap.tainted {
                        &[OK, ERROR]
                    } else {
                        &[OK]
                    };
                // SAFETY: a live handle of this library (looked up, never read, by the FMU).
                let r = self.call("fmi3SetFMUState", Some(i), allowed, || unsafe {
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
            _ => {
                let (h, _) = self.foreign_handle();
                // SAFETY: a handle the FMU looks up in its own list and refuses.
                self.call("fmi3SetFMUState", Some(i), &[ERROR], || unsafe {
                    (api.set_fmu_state)(c, h)
                });
            }
        }
    }

    pub(super) fn free_fmu_state(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else {
            let mut s: fmi3FMUState = null_mut();
            // SAFETY: NULL instance.
            self.call("fmi3FreeFMUState", None, &[ERROR], || unsafe {
                (api.free_fmu_state)(null_mut(), &mut s)
            });
            return;
        };
        let c = self.live[i].c;
        match self.rng.below(10) {
            0 => {
                // SAFETY: NULL out-pointer is refused.
                self.call("fmi3FreeFMUState", Some(i), &[ERROR], || unsafe {
                    (api.free_fmu_state)(c, null_mut())
                });
            }
            1 => {
                // *state == NULL: nothing to free (a second free through the same handle).
                let mut s: fmi3FMUState = null_mut();
                // SAFETY: pointer to a NULL handle.
                self.call("fmi3FreeFMUState", Some(i), &[OK], || unsafe {
                    (api.free_fmu_state)(c, &mut s)
                });
            }
            2 => {
                let j = self.rng.below(self.live.len());
                if j == i || self.live[j].states.is_empty() {
                    return;
                }
                let k = self.rng.below(self.live[j].states.len());
                let mut s = self.live[j].states[k].0;
                // SAFETY: a live handle of another instance: refused, not freed.
                let r = self.call("fmi3FreeFMUState", Some(i), &[ERROR], || unsafe {
                    (api.free_fmu_state)(c, &mut s)
                });
                if r == OK {
                    self.live[j].states.swap_remove(k);
                }
            }
            3 => {
                let (mut h, what) = self.foreign_handle();
                if h.is_null() {
                    return;
                }
                // SAFETY: a freed or FMI 2.0 handle: looked up and refused, never read.
                let r = self.call("fmi3FreeFMUState", Some(i), &[ERROR], || unsafe {
                    (api.free_fmu_state)(c, &mut h)
                });
                if r == OK {
                    self.fail(format!("fmi3FreeFMUState freed a {what} handle"));
                }
            }
            _ => {
                if self.live[i].states.is_empty() {
                    return;
                }
                let k = self.rng.below(self.live[i].states.len());
                let mut s = self.live[i].states[k].0;
                let freed = s;
                // SAFETY: our live handle.
                let r = self.call("fmi3FreeFMUState", Some(i), &[OK], || unsafe {
                    (api.free_fmu_state)(c, &mut s)
                });
                if r == OK {
                    self.live[i].states.swap_remove(k);
                    self.forget_handle(freed);
                    if !s.is_null() {
                        self.fail("fmi3FreeFMUState did not set the handle to NULL".into());
                    }
                    if self.rng.chance(0.5) {
                        // SAFETY: pointer to the (now NULL) handle.
                        self.call("fmi3FreeFMUState", Some(i), &[OK], || unsafe {
                            (api.free_fmu_state)(c, &mut s)
                        });
                    }
                }
            }
        }
    }

    pub(super) fn push_blob(&mut self, b: Blob) {
        if self.blobs.len() >= MAX_BLOBS {
            let k = self.rng.below(self.blobs.len());
            self.blobs.swap_remove(k);
        }
        self.blobs.push(b);
    }

    pub(super) fn serialize(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        let Some((j, k)) = self.any_state(i) else {
            let (h, _) = self.foreign_handle();
            let mut n = 0usize;
            // SAFETY: a handle the FMU refuses.
            self.call("fmi3SerializedFMUStateSize", Some(i), &[ERROR], || unsafe {
                (api.serialized_fmu_state_size)(c, h, &mut n)
            });
            return;
        };
        let (s, snap) = self.live[j].states[k].clone();
        if self.rng.chance(0.05) {
            // SAFETY: NULL size pointer is refused.
            self.call("fmi3SerializedFMUStateSize", Some(i), &[ERROR], || unsafe {
                (api.serialized_fmu_state_size)(c, s, null_mut())
            });
            return;
        }
        let mut n = 0usize;
        let allowed: &[fmi3Status] = if j == i { &[OK] } else { &[ERROR] };
        // SAFETY: live handle, valid out-pointer.
        let r = self.call("fmi3SerializedFMUStateSize", Some(i), allowed, || unsafe {
            (api.serialized_fmu_state_size)(c, s, &mut n)
        });
        if r != OK {
            return;
        }
        if n == 0 || n > 1 << 24 {
            self.fail(format!("fmi3SerializedFMUStateSize = {n}"));
            return;
        }
        let mut buf = vec![0u8; n + 16];
        match self.rng.below(10) {
            0 => {
                let small = self.rng.below(n);
                // SAFETY: buffer larger than `small`; a too-small size is refused.
                self.call("fmi3SerializeFMUState", Some(i), &[ERROR], || unsafe {
                    (api.serialize_fmu_state)(c, s, buf.as_mut_ptr(), small)
                });
            }
            1 => {
                // SAFETY: NULL buffer is refused.
                self.call("fmi3SerializeFMUState", Some(i), &[ERROR], || unsafe {
                    (api.serialize_fmu_state)(c, s, null_mut(), n)
                });
            }
            _ => {
                let size = if self.rng.chance(0.2) { n + 16 } else { n };
                // SAFETY: buffer of n + 16 ≥ size bytes.
                let r = self.call("fmi3SerializeFMUState", Some(i), &[OK], || unsafe {
                    (api.serialize_fmu_state)(c, s, buf.as_mut_ptr(), size)
                });
                if r == OK {
                    if buf[n..].iter().any(|b| *b != 0) {
                        self.fail("fmi3SerializeFMUState wrote past the serialized size".into());
                    }
                    buf.truncate(n);
                    self.push_blob(Blob { bytes: buf, snap, origin: Origin::Fmi3 });
                }
            }
        }
    }

    /// Blob variants: (bytes, Some(snap) = must be accepted as that state, None = must be
    /// refused). A state of the FMI 2.0 instance is refused whatever its shape: its
    /// envelope carries the FMI 2.0 GUID, not the instantiation token.
    fn blob_variant(&mut self) -> (Vec<u8>, Option<Snap>) {
        if self.blobs.is_empty() || self.rng.chance(0.1) {
            let n = *self.rng.pick(&[0usize, 1, 7, 31, 64, 300]);
            let mut b: Vec<u8> = (0..n).map(|_| self.rng.next_u64() as u8).collect();
            if n >= 8 && self.rng.chance(0.5) {
                b[..8].copy_from_slice(b"QFTCFMU\0");
            }
            return (b, None);
        }
        let Blob { bytes: blob, snap, origin } =
            self.blobs[self.rng.below(self.blobs.len())].clone();
        let accept = |s: Snap| if origin == Origin::Fmi3 { Some(s) } else { None };
        let n = blob.len();
        let body_len = n - 8;
        let mut b = blob.clone();
        match self.rng.below(9) {
            0..=2 => (b, accept(snap)),
            3 => {
                b.truncate(self.rng.below(n));
                (b, None)
            }
            4 => {
                let k = self.rng.below(n);
                b[k] ^= 1 << self.rng.below(8);
                (b, None)
            }
            5 => {
                b.truncate(body_len);
                let cur = u32::from_le_bytes([b[8], b[9], b[10], b[11]]);
                b[8..12].copy_from_slice(&(cur ^ 0x8000_0001).to_le_bytes());
                reseal(&mut b);
                (b, None)
            }
            6 => {
                b.truncate(body_len);
                let k = 16 + 1 + self.rng.below(8);
                b[k] = if b[k] == b'0' { b'1' } else { b'0' };
                reseal(&mut b);
                (b, None)
            }
            7 => {
                b.truncate(body_len);
                b.extend_from_slice(&[0, 1, 2]);
                reseal(&mut b);
                (b, None)
            }
            _ => {
                b.truncate(body_len);
                let guid_len = u32::from_le_bytes([b[12], b[13], b[14], b[15]]) as usize;
                let payload_start = 16 + guid_len + 8;
                if payload_start >= body_len {
                    return (blob, accept(snap));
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
                (b, accept(t))
            }
        }
    }

    pub(super) fn deserialize(&mut self, inst: Option<usize>) {
        let api = self.api;
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        let (bytes, outcome) = self.blob_variant();
        // A plain value beside the flag, as in the FMI 2.0 fuzzer: no Option is matched
        // after the FFI call (valgrind flagged the optimised match on its None arm).
        let accept = outcome.is_some();
        let snap = outcome.unwrap_or_else(|| Snap::fresh(&[], f64::NAN));
        if self.rng.chance(0.04) {
            let mut s: fmi3FMUState = null_mut();
            // SAFETY: NULL data with size > 0 is refused.
            self.call("fmi3DeserializeFMUState", Some(i), &[ERROR], || unsafe {
                (api.deserialize_fmu_state)(c, null(), 40, &mut s)
            });
            return;
        }
        if self.rng.chance(0.03) {
            // SAFETY: NULL out-pointer is refused.
            self.call("fmi3DeserializeFMUState", Some(i), &[ERROR], || unsafe {
                (api.deserialize_fmu_state)(c, bytes.as_ptr(), bytes.len(), null_mut())
            });
            return;
        }
        let reuse = !self.live[i].states.is_empty()
            && (self.live[i].states.len() >= MAX_STATES || self.rng.chance(0.3));
        let k = reuse.then(|| self.rng.below(self.live[i].states.len()));
        let mut s = k.map_or(null_mut(), |k| self.live[i].states[k].0);
        let before = s;
        let allowed: &[fmi3Status] = if accept { &[OK] } else { &[ERROR] };
        // SAFETY: bytes of the given length; s NULL or our live handle.
        let r = self.call("fmi3DeserializeFMUState", Some(i), allowed, || unsafe {
            (api.deserialize_fmu_state)(c, bytes.as_ptr(), bytes.len(), &mut s)
        });
        match (r, accept) {
            (OK, true) => {
                if snap.tainted {
                    self.report.corrupt_payloads_accepted += 1;
                }
                match k {
                    Some(k) if s == before => self.live[i].states[k].1 = snap,
                    Some(_) => self.fail(
                        "fmi3DeserializeFMUState into an existing handle allocated a new one"
                            .into(),
                    ),
                    None => self.live[i].states.push((s, snap)),
                }
            }
            (ERROR, false) => {
                self.report.corrupt_blobs_rejected += 1;
                if s != before {
                    self.fail("a refused fmi3DeserializeFMUState changed the handle".into());
                }
            }
            _ => {}
        }
    }
}
