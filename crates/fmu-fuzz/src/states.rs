//! The FMU-state flows both fuzzers share, written once over [`States`]: get (new and
//! reused handles), set (own, another instance's or a refused handle), free (NULL pointer,
//! the standard's second free through the NULL handle, another instance's, a foreign one,
//! our own), serialize (too small, NULL buffer, exact or larger size, never written past)
//! and deserialize (valid, truncated, bit-flipped, re-sealed wrong, corrupt payload,
//! garbage; into new or reused handles; NULL data and out-pointers). What FMI 3.0 adds
//! (freed, made-up and FMI 2.0 handles, the event mode) comes in through the hooks.

use crate::mirror::{Fuzz, Snap};
use crate::shared::{blob_variant, Core, Version, WrongVersion, MAX_STATES};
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

/// What the shared flows ask of a fuzzer.
pub(crate) trait States {
    type V: Version;
    /// The mirror's view of an instance, which a saved state holds.
    type Snap: Clone;
    type Byte;
    /// fmiXGetFMUState, SetFMUState, FreeFMUState, SerializedFMUStateSize,
    /// SerializeFMUState, DeserializeFMUState.
    const NAMES: [&'static str; 6];
    /// fmiXFreeFMUState: what a draw of 0..10 frees.
    const FREE_ARMS: [FreeArm; 10];
    /// How many of the nine blob variants keep a serialized state as it is.
    const VALID_BLOBS: usize;
    const WRONG_VERSION: WrongVersion;

    fn core(&mut self) -> &mut Core<Self::V>;
    fn fns(&self) -> StateFns<Self::Byte>;
    fn live_len(&self) -> usize;
    fn instance(&self, i: usize) -> Handle;
    fn mirror(&self, i: usize) -> Self::Snap;
    fn mirror_mut(&mut self, i: usize) -> &mut Self::Snap;
    fn states(&mut self, i: usize) -> &mut Vec<(Handle, Self::Snap)>;
    /// The generator and the serialized states with the mirror state each holds (None: the
    /// FMU must refuse it whatever its shape).
    #[allow(clippy::type_complexity)]
    fn blobs(&mut self) -> (&mut Core<Self::V>, &mut Vec<(Vec<u8>, Option<Self::Snap>)>);
    /// The call wrapper of the fuzzer (the checks of [`Core::call`] on its instance `inst`).
    fn checked(
        &mut self,
        name: &'static str,
        inst: Option<usize>,
        allowed: &[Status],
        f: impl FnOnce() -> Status,
    ) -> Status;
    /// A handle no instance owns, and what it is (the FMU refuses it everywhere).
    fn foreign_handle(&mut self) -> (Handle, &'static str);
    /// Use the state found for fmiXSetFMUState (else a foreign handle).
    fn keep_found(&mut self) -> bool;
    /// May state `snap` be restored into instance `i`?
    fn restorable(&self, i: usize, snap: &Self::Snap) -> bool;
    /// A handle this run freed.
    fn forget(&mut self, h: Handle);
    /// The mirror state a corrupt payload restores: unknown until reset.
    fn taint(s: Self::Snap) -> Self::Snap;
    /// A placeholder mirror for a blob the FMU must refuse.
    fn empty_snap(&self) -> Self::Snap;

    /// A live instance, or NULL 4 % of the time.
    fn target_of(&mut self, inst: Option<usize>) -> (Handle, Option<usize>) {
        match inst {
            Some(i) if !self.core().rng.chance(0.04) => (self.instance(i), Some(i)),
            _ => (null_mut(), None),
        }
    }

    /// A state handle to use: own (most often), another live instance's, or none.
    fn any_state(&mut self, i: usize) -> Option<(usize, usize)> {
        if !self.states(i).is_empty() && self.core().rng.chance(0.85) {
            let n = self.states(i).len();
            return Some((i, self.core().rng.below(n)));
        }
        let live = self.live_len();
        let j = self.core().rng.below(live);
        let n = self.states(j).len();
        (n > 0).then(|| (j, self.core().rng.below(n)))
    }

    fn get_fmu_state(&mut self, inst: Option<usize>) {
        let (fns, name) = (self.fns(), Self::NAMES[0]);
        let (c, inst) = self.target_of(inst);
        let Some(i) = inst else {
            let mut s: Handle = null_mut();
            // SAFETY: NULL instance is refused.
            self.checked(name, None, &[ERROR], || unsafe { (fns.get)(c, &mut s) });
            return;
        };
        if self.core().rng.chance(0.05) {
            // SAFETY: NULL out-pointer is refused.
            self.checked(name, Some(i), &[ERROR], || unsafe { (fns.get)(c, null_mut()) });
            return;
        }
        let n = self.states(i).len();
        let reuse = n > 0 && (n >= MAX_STATES || self.core().rng.chance(0.4));
        let k = reuse.then(|| self.core().rng.below(n));
        let mut s = k.map_or(null_mut(), |k| self.states(i)[k].0);
        let before = s;
        // SAFETY: NULL or our live handle (overwritten in place).
        let st = self.checked(name, Some(i), &[OK], || unsafe { (fns.get)(c, &mut s) });
        if st != OK {
            return;
        }
        let m = self.mirror(i);
        match k {
            Some(k) if s == before => self.states(i)[k].1 = m,
            Some(_) => {
                let e = format!("{name} on an existing handle allocated a new one");
                return self.core().fail(e);
            }
            None if s.is_null() => return self.core().fail(format!("{name} returned OK and NULL")),
            None => self.states(i).push((s, m)),
        }
        self.core().report.states_saved += 1;
    }

    fn set_fmu_state(&mut self, inst: Option<usize>) {
        let (fns, name) = (self.fns(), Self::NAMES[1]);
        let Some(i) = inst else { return };
        let c = self.instance(i);
        match self.any_state(i) {
            Some((j, k)) if self.keep_found() => {
                let (s, snap) = self.states(j)[k].clone();
                // Another instance's state is refused (a state moves by serializing it), so
                // is one this instance cannot hold; one restored from a corrupt payload may
                // be refused.
                let tainted = Self::is_tainted(&snap);
                let allowed: &[Status] = if j != i || !self.restorable(i, &snap) {
                    &[ERROR]
                } else if tainted {
                    &[OK, ERROR]
                } else {
                    &[OK]
                };
                // SAFETY: a live handle of this library (looked up, never read, by the FMU).
                let r = self.checked(name, Some(i), allowed, || unsafe { (fns.set)(c, s) });
                if r == OK {
                    self.core().report.states_restored += 1;
                    if tainted {
                        self.core().report.tainted_restores += 1;
                    }
                    *self.mirror_mut(i) = snap;
                }
            }
            _ => {
                let (h, _) = self.foreign_handle();
                // SAFETY: a handle the FMU looks up in its own list and refuses.
                self.checked(name, Some(i), &[ERROR], || unsafe { (fns.set)(c, h) });
            }
        }
    }

    fn free_fmu_state(&mut self, inst: Option<usize>) {
        let (fns, name) = (self.fns(), Self::NAMES[2]);
        let Some(i) = inst else {
            let mut s: Handle = null_mut();
            // SAFETY: NULL instance.
            self.checked(name, None, &[ERROR], || unsafe { (fns.free)(null_mut(), &mut s) });
            return;
        };
        let c = self.instance(i);
        match Self::FREE_ARMS[self.core().rng.below(10)] {
            FreeArm::NullPointer => {
                // SAFETY: NULL out-pointer is refused.
                self.checked(name, Some(i), &[ERROR], || unsafe { (fns.free)(c, null_mut()) });
            }
            FreeArm::NullHandle => {
                let mut s: Handle = null_mut();
                // SAFETY: pointer to a NULL handle.
                self.checked(name, Some(i), &[OK], || unsafe { (fns.free)(c, &mut s) });
            }
            FreeArm::Other => {
                let live = self.live_len();
                let j = self.core().rng.below(live);
                let n = self.states(j).len();
                if j == i || n == 0 {
                    return;
                }
                let k = self.core().rng.below(n);
                let mut s = self.states(j)[k].0;
                // SAFETY: a live handle of another instance: refused, not freed.
                let r = self.checked(name, Some(i), &[ERROR], || unsafe { (fns.free)(c, &mut s) });
                if r == OK {
                    self.states(j).swap_remove(k);
                }
            }
            FreeArm::Foreign => {
                let (mut h, what) = self.foreign_handle();
                if h.is_null() {
                    return;
                }
                // SAFETY: a freed or foreign handle: looked up and refused, never read.
                let r = self.checked(name, Some(i), &[ERROR], || unsafe { (fns.free)(c, &mut h) });
                if r == OK {
                    self.core().fail(format!("{name} freed a {what} handle"));
                }
            }
            FreeArm::Own => {
                let n = self.states(i).len();
                if n == 0 {
                    return;
                }
                let k = self.core().rng.below(n);
                let mut s = self.states(i)[k].0;
                let freed = s;
                // SAFETY: our live handle.
                let r = self.checked(name, Some(i), &[OK], || unsafe { (fns.free)(c, &mut s) });
                if r == OK {
                    self.states(i).swap_remove(k);
                    self.forget(freed);
                    if !s.is_null() {
                        self.core().fail(format!("{name} did not set the handle to NULL"));
                    }
                    // The standard's double free: the handle is now NULL, a no-op.
                    if self.core().rng.chance(0.5) {
                        // SAFETY: pointer to the (now NULL) handle.
                        self.checked(name, Some(i), &[OK], || unsafe { (fns.free)(c, &mut s) });
                    }
                }
            }
        }
    }

    fn serialize(&mut self, inst: Option<usize>) {
        let fns = self.fns();
        let [.., size_name, name, _] = Self::NAMES;
        let Some(i) = inst else { return };
        let c = self.instance(i);
        let Some((j, k)) = self.any_state(i) else {
            let (h, _) = self.foreign_handle();
            let mut n = 0usize;
            // SAFETY: a handle the FMU refuses.
            self.checked(size_name, Some(i), &[ERROR], || unsafe { (fns.size)(c, h, &mut n) });
            return;
        };
        let (s, snap) = self.states(j)[k].clone();
        if self.core().rng.chance(0.05) {
            // SAFETY: NULL size pointer is refused.
            self.checked(size_name, Some(i), &[ERROR], || unsafe { (fns.size)(c, s, null_mut()) });
            return;
        }
        let mut n = 0usize;
        // Another instance's state is refused: only the instance that made it serializes it.
        let allowed = if j == i { [OK] } else { [ERROR] };
        // SAFETY: live handle, valid out-pointer.
        let r = self.checked(size_name, Some(i), &allowed, || unsafe { (fns.size)(c, s, &mut n) });
        if r != OK {
            return;
        }
        if n == 0 || n > 1 << 24 {
            return self.core().fail(format!("{size_name} = {n}"));
        }
        let mut buf = vec![0u8; n + 16];
        let p = buf.as_mut_ptr().cast::<Self::Byte>();
        match self.core().rng.below(10) {
            0 => {
                let small = self.core().rng.below(n);
                // SAFETY: buffer larger than `small`; a too-small size is refused.
                self.checked(name, Some(i), &[ERROR], || unsafe {
                    (fns.serialize)(c, s, p, small)
                });
            }
            1 => {
                // SAFETY: NULL buffer is refused.
                self.checked(name, Some(i), &[ERROR], || unsafe {
                    (fns.serialize)(c, s, null_mut(), n)
                });
            }
            _ => {
                let size = if self.core().rng.chance(0.2) { n + 16 } else { n };
                // SAFETY: buffer of n + 16 ≥ size bytes.
                let r = self
                    .checked(name, Some(i), &[OK], || unsafe { (fns.serialize)(c, s, p, size) });
                if r == OK {
                    if buf[n..].iter().any(|b| *b != 0) {
                        self.core().fail(format!("{name} wrote past the serialized size"));
                    }
                    buf.truncate(n);
                    let (core, blobs) = self.blobs();
                    core.push_blob(blobs, (buf, Some(snap)));
                }
            }
        }
    }

    fn deserialize(&mut self, inst: Option<usize>) {
        let fns = self.fns();
        let name = Self::NAMES[5];
        let Some(i) = inst else { return };
        let c = self.instance(i);
        let (core, blobs) = self.blobs();
        let (bytes, outcome) =
            blob_variant(&mut core.rng, blobs, Self::VALID_BLOBS, Self::WRONG_VERSION, Self::taint);
        // A plain value beside the flag: no Option is matched after the FFI call (valgrind
        // flagged the optimised match on its None arm).
        let accept = outcome.is_some();
        let snap = outcome.unwrap_or_else(|| self.empty_snap());
        let (p, len) = (bytes.as_ptr().cast::<Self::Byte>(), bytes.len());
        if self.core().rng.chance(0.04) {
            let mut s: Handle = null_mut();
            // SAFETY: NULL data with size > 0 is refused.
            self.checked(name, Some(i), &[ERROR], || unsafe {
                (fns.deserialize)(c, null(), 40, &mut s)
            });
            return;
        }
        if self.core().rng.chance(0.03) {
            // SAFETY: NULL out-pointer is refused.
            self.checked(name, Some(i), &[ERROR], || unsafe {
                (fns.deserialize)(c, p, len, null_mut())
            });
            return;
        }
        let n = self.states(i).len();
        let reuse = n > 0 && (n >= MAX_STATES || self.core().rng.chance(0.3));
        let k = reuse.then(|| self.core().rng.below(n));
        let mut s = k.map_or(null_mut(), |k| self.states(i)[k].0);
        let before = s;
        let allowed = if accept { [OK] } else { [ERROR] };
        // SAFETY: bytes of the given length; s NULL or our live handle.
        let r = self
            .checked(name, Some(i), &allowed, || unsafe { (fns.deserialize)(c, p, len, &mut s) });
        match (r, accept) {
            (OK, true) => {
                if Self::is_tainted(&snap) {
                    self.core().report.corrupt_payloads_accepted += 1;
                }
                match k {
                    Some(k) if s == before => self.states(i)[k].1 = snap,
                    Some(_) => {
                        let e = format!("{name} into an existing handle allocated a new one");
                        self.core().fail(e)
                    }
                    None => self.states(i).push((s, snap)),
                }
            }
            (ERROR, false) => {
                self.core().report.corrupt_blobs_rejected += 1;
                if s != before {
                    self.core().fail(format!("a refused {name} changed the handle"));
                }
            }
            _ => {}
        }
    }

    fn is_tainted(s: &Self::Snap) -> bool;
}

/// What a version adds to the shared flows.
pub(crate) trait Hooks {
    type V: Version;
    /// A handle no instance owns, and what it is (the FMU refuses it everywhere).
    fn foreign(&mut self) -> (Handle, &'static str);
    /// Use the state found for fmiXSetFMUState (else a foreign handle).
    fn keep_found_state(&mut self) -> bool;
    /// May state `snap` be restored into instance `i`?
    fn may_restore(&self, i: usize, snap: &Snap<Self::V>) -> bool;
    /// A handle this run freed.
    fn forget_handle(&mut self, h: Handle);
}

impl<'a, V: Version> States for Fuzz<'a, V>
where
    Fuzz<'a, V>: Hooks<V = V>,
{
    type V = V;
    type Snap = Snap<V>;
    type Byte = V::Byte;
    const NAMES: [&'static str; 6] = V::STATE_NAMES;
    const FREE_ARMS: [FreeArm; 10] = V::FREE_ARMS;
    const VALID_BLOBS: usize = V::VALID_BLOBS;
    const WRONG_VERSION: WrongVersion = V::WRONG_VERSION;
    fn core(&mut self) -> &mut Core<V> {
        &mut self.core
    }
    fn fns(&self) -> StateFns<V::Byte> {
        V::state_fns(self.api)
    }
    fn live_len(&self) -> usize {
        self.live.len()
    }
    fn instance(&self, i: usize) -> Handle {
        self.live[i].c
    }
    fn mirror(&self, i: usize) -> Snap<V> {
        self.live[i].m.clone()
    }
    fn mirror_mut(&mut self, i: usize) -> &mut Snap<V> {
        &mut self.live[i].m
    }
    fn states(&mut self, i: usize) -> &mut Vec<(Handle, Snap<V>)> {
        &mut self.live[i].states
    }
    fn blobs(&mut self) -> (&mut Core<V>, &mut Vec<(Vec<u8>, Option<Snap<V>>)>) {
        (&mut self.core, &mut self.blobs)
    }
    fn checked(
        &mut self,
        name: &'static str,
        inst: Option<usize>,
        allowed: &[Status],
        f: impl FnOnce() -> Status,
    ) -> Status {
        self.call(name, inst, allowed, f)
    }
    fn foreign_handle(&mut self) -> (Handle, &'static str) {
        self.foreign()
    }
    fn keep_found(&mut self) -> bool {
        self.keep_found_state()
    }
    fn restorable(&self, i: usize, snap: &Snap<V>) -> bool {
        self.may_restore(i, snap)
    }
    fn forget(&mut self, h: Handle) {
        self.forget_handle(h)
    }
    fn taint(mut s: Snap<V>) -> Snap<V> {
        s.tainted = true;
        s
    }
    fn empty_snap(&self) -> Snap<V> {
        V::empty_snap()
    }
    fn is_tainted(s: &Snap<V>) -> bool {
        s.tainted
    }
}
