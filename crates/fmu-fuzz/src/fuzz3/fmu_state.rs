//! FMU states through FMI 3.0: get (new and reused handles), set, free (and the standard's
//! second free through the handle set to NULL), serialize and deserialize, with blobs that
//! are valid, corrupt, or made by an FMI 2.0 instance; handles of other instances, of the
//! FMI 2.0 instance, and handles already freed.

use super::*;
use crate::states::Handle;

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

    /// A freed handle whose address is not live again, if there is one.
    fn stale_handle(&mut self) -> Option<fmi3FMUState> {
        if self.x.stale.is_empty() {
            return None;
        }
        let h = self.x.stale[self.core.rng.below(self.x.stale.len())];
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
                None => (&self.x.stale as *const Vec<fmi3FMUState> as fmi3FMUState, "made-up"),
            },
            1 => match self.x.live2.as_ref().and_then(|l| l.states.first().copied()) {
                Some(h) => (h, "FMI 2.0"),
                None => (null_mut(), "NULL"),
            },
            _ => (null_mut(), "NULL"),
        }
    }
}

/// The FMI 3.0 hooks of the shared state flows.
impl Hooks for Fuzzer3<'_> {
    type V = V3;
    fn foreign(&mut self) -> (Handle, &'static str) {
        self.foreign_handle()
    }
    /// Mostly the state found, else a foreign handle.
    fn keep_found_state(&mut self) -> bool {
        self.core.rng.chance(0.9)
    }
    fn may_restore(&self, i: usize, snap: &Snap) -> bool {
        Self::restorable(snap, self.live[i].iface)
    }
    fn forget_handle(&mut self, h: Handle) {
        if self.x.stale.len() >= MAX_STALE {
            self.x.stale.remove(0);
        }
        self.x.stale.push(h);
    }
}
