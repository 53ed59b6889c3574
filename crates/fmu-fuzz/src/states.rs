//! The FMU-state flows both fuzzers share, written once over [`States`]: get (new and
//! reused handles), set (own, another instance's or a refused handle), free (NULL pointer,
//! the standard's second free through the NULL handle, another instance's, a foreign one,
//! our own), serialize (too small, NULL buffer, exact or larger size, never written past)
//! and deserialize (valid, truncated, bit-flipped, re-sealed wrong, corrupt payload,
//! garbage; into new or reused handles; NULL data and out-pointers). What FMI 3.0 adds
//! (freed, made-up and FMI 2.0 handles, the event mode) comes in through the hooks.

use crate::blobs::blob_variant;
use crate::ffi::Binding;
use crate::mirror::{Fuzz, Snap};
use crate::shared::{Version, MAX_STATES};
use fmu_support::status::{Status, ERROR, OK};
use std::ffi::c_void;
use std::ptr::{null, null_mut};

/// An instance or state handle (`fmi2Component`/`fmi3Instance`, `fmi2FMUstate`/`fmi3FMUState`).
pub type Handle = *mut c_void;

/// The state functions of one version (`B`: its byte type, `fmi2Byte` or `fmi3Byte`).
pub struct StateFns<B> {
    pub get: unsafe extern "C" fn(Handle, *mut Handle) -> Status,
    pub set: unsafe extern "C" fn(Handle, Handle) -> Status,
    pub free: unsafe extern "C" fn(Handle, *mut Handle) -> Status,
    pub size: unsafe extern "C" fn(Handle, Handle, *mut usize) -> Status,
    pub serialize: unsafe extern "C" fn(Handle, Handle, *mut B, usize) -> Status,
    pub deserialize: unsafe extern "C" fn(Handle, *const B, usize, *mut Handle) -> Status,
}

impl<B> Clone for StateFns<B> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<B> Copy for StateFns<B> {}

/// What one fmiXFreeFMUState call frees.
#[derive(Clone, Copy)]
pub enum FreeArm {
    /// A NULL pointer to the handle: refused.
    NullPointer,
    /// A NULL handle: nothing to free (what a second free through the same handle does).
    NullHandle,
    /// Another instance's state: refused (it owns it and frees it).
    Other,
    /// A handle of no instance ([`States::foreign_handle`]): refused.
    Foreign,
    /// One of our own states: freed, the handle set to NULL, then maybe freed again.
    Own,
}

/// The FMU-state flows of either version, over its hooks.
impl<'a, V: Version> Fuzz<'a, V>
where
    Self: Hooks<V = V>,
{
    /// fmiXFreeInstance (made by `free`) of a live instance, its states freed first half of
    /// the time and else left to it (it frees what it allocated), or of NULL (a no-op the
    /// standard allows).
    pub(crate) fn free_instance_with(&mut self, free: impl Fn(Handle)) {
        let (fns, name) = (self.api.states(), V::STATE_NAMES[2]);
        match self.pick_instance() {
            Some(i) if !self.core.rng.chance(0.1) => {
                let mut l = self.live.swap_remove(i);
                if self.core.rng.chance(0.5) {
                    for (mut s, _) in std::mem::take(&mut l.states) {
                        let freed = s;
                        // SAFETY: our live handle.
                        let st = unsafe { (fns.free)(l.c, &mut s) };
                        V::count_free(&mut self.core, name, Some(st));
                        self.forget_handle(freed);
                        if st != OK || !s.is_null() {
                            self.core.fail(format!(
                                "{name} of an own state gave {} (handle NULL: {})",
                                V::status_name(st),
                                s.is_null()
                            ));
                        }
                    }
                }
                free(l.c);
                V::count_free(&mut self.core, V::FREE_INSTANCE, None);
                self.core.account_logs(&l.sink);
                for (s, _) in std::mem::take(&mut l.states) {
                    self.forget_handle(s);
                }
            }
            _ => {
                free(null_mut());
                V::count_free(&mut self.core, V::FREE_INSTANCE, None);
            }
        }
    }

    /// A state handle to use: own (most often), another live instance's, or none.
    pub(crate) fn any_state(&mut self, i: usize) -> Option<(usize, usize)> {
        if !self.live[i].states.is_empty() && self.core.rng.chance(0.85) {
            let n = self.live[i].states.len();
            return Some((i, self.core.rng.below(n)));
        }
        let live = self.live.len();
        let j = self.core.rng.below(live);
        let n = self.live[j].states.len();
        (n > 0).then(|| (j, self.core.rng.below(n)))
    }

    pub(crate) fn get_fmu_state(&mut self, inst: Option<usize>) {
        let (fns, name) = (self.api.states(), V::STATE_NAMES[0]);
        let (c, inst) = self.target(inst);
        let Some(i) = inst else {
            let mut s: Handle = null_mut();
            // SAFETY: NULL instance is refused.
            self.call(name, None, &[ERROR], || unsafe { (fns.get)(c, &mut s) });
            return;
        };
        if self.core.rng.chance(0.05) {
            // SAFETY: NULL out-pointer is refused.
            self.call(name, Some(i), &[ERROR], || unsafe { (fns.get)(c, null_mut()) });
            return;
        }
        let n = self.live[i].states.len();
        let reuse = n > 0 && (n >= MAX_STATES || self.core.rng.chance(0.4));
        let k = reuse.then(|| self.core.rng.below(n));
        let mut s = k.map_or(null_mut(), |k| self.live[i].states[k].0);
        let before = s;
        // SAFETY: NULL or our live handle (overwritten in place).
        let st = self.call(name, Some(i), &[OK], || unsafe { (fns.get)(c, &mut s) });
        if st != OK {
            return;
        }
        let m = self.live[i].m.clone();
        match k {
            Some(k) if s == before => self.live[i].states[k].1 = m,
            Some(_) => {
                let e = format!("{name} on an existing handle allocated a new one");
                return self.core.fail(e);
            }
            None if s.is_null() => return self.core.fail(format!("{name} returned OK and NULL")),
            None => self.live[i].states.push((s, m)),
        }
        self.core.report.states_saved += 1;
    }

    pub(crate) fn set_fmu_state(&mut self, inst: Option<usize>) {
        let (fns, name) = (self.api.states(), V::STATE_NAMES[1]);
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        match self.any_state(i) {
            Some((j, k)) if self.keep_found_state() => {
                let (s, snap) = self.live[j].states[k].clone();
                // Another instance's state is refused (a state moves by serializing it), so
                // is one this instance cannot hold; one restored from a corrupt payload may
                // be refused.
                let tainted = snap.tainted;
                let allowed: &[Status] = if j != i || !self.may_restore(i, &snap) {
                    &[ERROR]
                } else if tainted {
                    &[OK, ERROR]
                } else {
                    &[OK]
                };
                // SAFETY: a live handle of this library (looked up, never read, by the FMU).
                let r = self.call(name, Some(i), allowed, || unsafe { (fns.set)(c, s) });
                if r == OK {
                    self.core.report.states_restored += 1;
                    if tainted {
                        self.core.report.tainted_restores += 1;
                    }
                    self.live[i].m = snap;
                }
            }
            _ => {
                let (h, _) = self.foreign();
                // SAFETY: a handle the FMU looks up in its own list and refuses.
                self.call(name, Some(i), &[ERROR], || unsafe { (fns.set)(c, h) });
            }
        }
    }

    pub(crate) fn free_fmu_state(&mut self, inst: Option<usize>) {
        let (fns, name) = (self.api.states(), V::STATE_NAMES[2]);
        let Some(i) = inst else {
            let mut s: Handle = null_mut();
            // SAFETY: NULL instance.
            self.call(name, None, &[ERROR], || unsafe { (fns.free)(null_mut(), &mut s) });
            return;
        };
        let c = self.live[i].c;
        match V::FREE_ARMS[self.core.rng.below(10)] {
            FreeArm::NullPointer => {
                // SAFETY: NULL out-pointer is refused.
                self.call(name, Some(i), &[ERROR], || unsafe { (fns.free)(c, null_mut()) });
            }
            FreeArm::NullHandle => {
                let mut s: Handle = null_mut();
                // SAFETY: pointer to a NULL handle.
                self.call(name, Some(i), &[OK], || unsafe { (fns.free)(c, &mut s) });
            }
            FreeArm::Other => {
                let live = self.live.len();
                let j = self.core.rng.below(live);
                let n = self.live[j].states.len();
                if j == i || n == 0 {
                    return;
                }
                let k = self.core.rng.below(n);
                let mut s = self.live[j].states[k].0;
                // SAFETY: a live handle of another instance: refused, not freed.
                let r = self.call(name, Some(i), &[ERROR], || unsafe { (fns.free)(c, &mut s) });
                if r == OK {
                    self.live[j].states.swap_remove(k);
                }
            }
            FreeArm::Foreign => {
                let (mut h, what) = self.foreign();
                if h.is_null() {
                    return;
                }
                // SAFETY: a freed or foreign handle: looked up and refused, never read.
                let r = self.call(name, Some(i), &[ERROR], || unsafe { (fns.free)(c, &mut h) });
                if r == OK {
                    self.core.fail(format!("{name} freed a {what} handle"));
                }
            }
            FreeArm::Own => {
                let n = self.live[i].states.len();
                if n == 0 {
                    return;
                }
                let k = self.core.rng.below(n);
                let mut s = self.live[i].states[k].0;
                let freed = s;
                // SAFETY: our live handle.
                let r = self.call(name, Some(i), &[OK], || unsafe { (fns.free)(c, &mut s) });
                if r == OK {
                    self.live[i].states.swap_remove(k);
                    self.forget_handle(freed);
                    if !s.is_null() {
                        self.core.fail(format!("{name} did not set the handle to NULL"));
                    }
                    // The standard's double free: the handle is now NULL, a no-op.
                    if self.core.rng.chance(0.5) {
                        // SAFETY: pointer to the (now NULL) handle.
                        self.call(name, Some(i), &[OK], || unsafe { (fns.free)(c, &mut s) });
                    }
                }
            }
        }
    }

    pub(crate) fn serialize(&mut self, inst: Option<usize>) {
        let fns = self.api.states();
        let [.., size_name, name, _] = V::STATE_NAMES;
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        let Some((j, k)) = self.any_state(i) else {
            let (h, _) = self.foreign();
            let mut n = 0usize;
            // SAFETY: a handle the FMU refuses.
            self.call(size_name, Some(i), &[ERROR], || unsafe { (fns.size)(c, h, &mut n) });
            return;
        };
        let (s, snap) = self.live[j].states[k].clone();
        if self.core.rng.chance(0.05) {
            // SAFETY: NULL size pointer is refused.
            self.call(size_name, Some(i), &[ERROR], || unsafe { (fns.size)(c, s, null_mut()) });
            return;
        }
        let mut n = 0usize;
        // Another instance's state is refused: only the instance that made it serializes it.
        let allowed = if j == i { [OK] } else { [ERROR] };
        // SAFETY: live handle, valid out-pointer.
        let r = self.call(size_name, Some(i), &allowed, || unsafe { (fns.size)(c, s, &mut n) });
        if r != OK {
            return;
        }
        if n == 0 || n > 1 << 24 {
            return self.core.fail(format!("{size_name} = {n}"));
        }
        let mut buf = vec![0u8; n + 16];
        let p = buf.as_mut_ptr().cast::<V::Byte>();
        match self.core.rng.below(10) {
            0 => {
                let small = self.core.rng.below(n);
                // SAFETY: buffer larger than `small`; a too-small size is refused.
                self.call(name, Some(i), &[ERROR], || unsafe { (fns.serialize)(c, s, p, small) });
            }
            1 => {
                // SAFETY: NULL buffer is refused.
                self.call(name, Some(i), &[ERROR], || unsafe {
                    (fns.serialize)(c, s, null_mut(), n)
                });
            }
            _ => {
                let size = if self.core.rng.chance(0.2) { n + 16 } else { n };
                // SAFETY: buffer of n + 16 ≥ size bytes.
                let r =
                    self.call(name, Some(i), &[OK], || unsafe { (fns.serialize)(c, s, p, size) });
                if r == OK {
                    if buf[n..].iter().any(|b| *b != 0) {
                        self.core.fail(format!("{name} wrote past the serialized size"));
                    }
                    buf.truncate(n);
                    let (core, blobs) = (&mut self.core, &mut self.blobs);
                    core.push_blob(blobs, (buf, Some(snap)));
                }
            }
        }
    }

    pub(crate) fn deserialize(&mut self, inst: Option<usize>) {
        let fns = self.api.states();
        let name = V::STATE_NAMES[5];
        let Some(i) = inst else { return };
        let c = self.live[i].c;
        let (core, blobs) = (&mut self.core, &mut self.blobs);
        let (bytes, outcome) =
            blob_variant(&mut core.rng, blobs, V::VALID_BLOBS, V::WRONG_VERSION, taint);
        // A plain value beside the flag: no Option is matched after the FFI call (valgrind
        // flagged the optimised match on its None arm).
        let accept = outcome.is_some();
        let snap = outcome.unwrap_or_else(|| V::empty_snap());
        let (p, len) = (bytes.as_ptr().cast::<V::Byte>(), bytes.len());
        if self.core.rng.chance(0.04) {
            let mut s: Handle = null_mut();
            // SAFETY: NULL data with size > 0 is refused.
            self.call(name, Some(i), &[ERROR], || unsafe {
                (fns.deserialize)(c, null(), 40, &mut s)
            });
            return;
        }
        if self.core.rng.chance(0.03) {
            // SAFETY: NULL out-pointer is refused.
            self.call(name, Some(i), &[ERROR], || unsafe {
                (fns.deserialize)(c, p, len, null_mut())
            });
            return;
        }
        let n = self.live[i].states.len();
        let reuse = n > 0 && (n >= MAX_STATES || self.core.rng.chance(0.3));
        let k = reuse.then(|| self.core.rng.below(n));
        let mut s = k.map_or(null_mut(), |k| self.live[i].states[k].0);
        let before = s;
        let allowed = if accept { [OK] } else { [ERROR] };
        // SAFETY: bytes of the given length; s NULL or our live handle.
        let r =
            self.call(name, Some(i), &allowed, || unsafe { (fns.deserialize)(c, p, len, &mut s) });
        match (r, accept) {
            (OK, true) => {
                if snap.tainted {
                    self.core.report.corrupt_payloads_accepted += 1;
                }
                match k {
                    Some(k) if s == before => self.live[i].states[k].1 = snap,
                    Some(_) => {
                        let e = format!("{name} into an existing handle allocated a new one");
                        self.core.fail(e)
                    }
                    None => self.live[i].states.push((s, snap)),
                }
            }
            (ERROR, false) => {
                self.core.report.corrupt_blobs_rejected += 1;
                if s != before {
                    self.core.fail(format!("a refused {name} changed the handle"));
                }
            }
            _ => {}
        }
    }
}

/// The mirror state a corrupt payload restores: unknown until reset.
fn taint<V: Version>(mut s: Snap<V>) -> Snap<V> {
    s.tainted = true;
    s
}

/// What a version adds to the shared flows; the defaults are FMI 2.0's: no foreign handles
/// (NULL is refused), every state restorable, nothing kept of freed handles.
pub trait Hooks {
    type V: Version;
    /// A handle no instance owns, and what it is (the FMU refuses it everywhere).
    fn foreign(&mut self) -> (Handle, &'static str) {
        (null_mut(), "NULL")
    }
    /// Use the state found for fmiXSetFMUState (else a foreign handle).
    fn keep_found_state(&mut self) -> bool {
        true
    }
    /// May state `snap` be restored into instance `i`?
    fn may_restore(&self, _i: usize, _snap: &Snap<Self::V>) -> bool {
        true
    }
    /// A handle this run freed.
    fn forget_handle(&mut self, _h: Handle) {}
}

/// The six FMU-state function names of FMI `$v`: Get, Set, Free, SerializedSize, Serialize
/// and `$de` (`DeSerialize` in 2.0) of `$state` (`FMUstate` in 2.0, `FMUState` in 3.0).
macro_rules! state_names {
    ($v:literal, $state:literal, $de:literal) => {
        [
            concat!("fmi", $v, "Get", $state),
            concat!("fmi", $v, "Set", $state),
            concat!("fmi", $v, "Free", $state),
            concat!("fmi", $v, "Serialized", $state, "Size"),
            concat!("fmi", $v, "Serialize", $state),
            concat!("fmi", $v, $de, $state),
        ]
    };
}
pub(crate) use state_names;
