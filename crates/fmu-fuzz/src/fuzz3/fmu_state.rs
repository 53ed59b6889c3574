//! FMU states through FMI 3.0: get (new and reused handles), set, free (and the standard's
//! second free through the handle set to NULL), serialize and deserialize, with blobs that
//! are valid, corrupt, or made by an FMI 2.0 instance; handles of other instances, of the
//! FMI 2.0 instance, and handles already freed.

use super::*;
use crate::shared::{WrongVersion, V3};
use crate::states::{impl_states, States};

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
        let h = self.stale[self.core.rng.below(self.stale.len())];
        (!self.handle_live(h)).then_some(h)
    }

    /// A handle this instance does not own: freed, made up, of the FMI 2.0 instance, or
    /// NULL.
    fn foreign_handle(&mut self) -> (fmi3FMUState, &'static str) {
        match self.core.rng.below(3) {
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
            Some((j, k)) if self.core.rng.chance(0.9) => {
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
                    self.core.report.states_restored += 1;
                    if snap.tainted {
                        self.core.report.tainted_restores += 1;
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
        match self.core.rng.below(10) {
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
                let j = self.core.rng.below(self.live.len());
                if j == i || self.live[j].states.is_empty() {
                    return;
                }
                let k = self.core.rng.below(self.live[j].states.len());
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
                    self.core.fail(format!("fmi3FreeFMUState freed a {what} handle"));
                }
            }
            _ => {
                if self.live[i].states.is_empty() {
                    return;
                }
                let k = self.core.rng.below(self.live[i].states.len());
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
                        self.core.fail("fmi3FreeFMUState did not set the handle to NULL".into());
                    }
                    if self.core.rng.chance(0.5) {
                        // SAFETY: pointer to the (now NULL) handle.
                        self.call("fmi3FreeFMUState", Some(i), &[OK], || unsafe {
                            (api.free_fmu_state)(c, &mut s)
                        });
                    }
                }
            }
        }
    }
}

impl_states!(
    Fuzzer3,
    V3,
    fmi3Byte,
    [
        "fmi3GetFMUState",
        "fmi3SerializedFMUStateSize",
        "fmi3SerializeFMUState",
        "fmi3DeserializeFMUState",
    ],
    3,
    WrongVersion::Flip,
    refused: |f| f.foreign_handle().0,
    empty: Snap::fresh(&[], f64::NAN)
);
