//! The call families both versions make alike, written once over the [`Version`]: the same
//! generator and the same checks, what differs (function names, the states that allow a
//! call, FMI 3.0's nValues, `time` and clock) being the version's items.

use crate::md::Ty;
use crate::mirror::Fuzz;
use crate::shared::{outcome, Values, Version};
use fmu_support::status::OK;
use std::ptr::null;

impl<V: Version> Fuzz<'_, V> {
    /// nValues for `n` value references: `n`, or (FMI 3.0, 4 %) one more or one less.
    pub(crate) fn n_values(&mut self, n: usize) -> usize {
        if !V::N_VALUES || !self.core.rng.chance(0.04) {
            n
        } else if n > 0 && self.core.rng.chance(0.5) {
            n - 1
        } else {
            n + 1
        }
    }

    /// fmiXReset of `inst` or NULL: the mirror starts afresh.
    pub(crate) fn reset(&mut self, inst: Option<usize>) {
        let api = self.api;
        // SAFETY: a live instance or NULL.
        self.reset_with(inst, V::RESET, |c| unsafe { V::reset(api, c) });
    }

    /// A get of floats, integers, enumerations or Booleans: value references of the call's
    /// family, of others, unknown or special (`time`, the clock), NULL arrays, nValues ≠ n.
    /// What an accepted call reads is checked: floats finite outside the Error state,
    /// `time` the mirror's bit for bit, integers within their min and max, enumerations
    /// items of their type, Booleans 0 or 1.
    pub(crate) fn get_values(&mut self, inst: Option<usize>) {
        let (api, md, (c, inst)) = (self.api, self.md, self.target(inst));
        let ty = *self.core.rng.pick(V::GET_TYPES);
        let same = |t| V::same_family(ty, t);
        let pool: Vec<u32> = md.vars.iter().filter(|v| same(v.ty)).map(|v| v.vr).collect();
        let specials = V::specials(&self.x);
        let extra = |_: &Self, k: usize| specials.get(k - 2).map(|(r, t)| (*r, *t == Some(ty)));
        let (vr, types_ok) = self.value_refs(20 + 2 * specials.len(), &pool, same, extra);
        let n = vr.len();
        let nv = self.n_values(n);
        let null_values = n > 0 && self.core.rng.chance(0.04);
        let null_vr = n > 0 && self.core.rng.chance(0.04);
        let m = inst.map(|i| self.live[i].m.clone());
        let state_ok = m.as_ref().is_some_and(|m| V::GET_STATES.contains(&m.st));
        let valid = state_ok && !null_values && !null_vr && nv == n && types_ok;
        let init = |m: &crate::mirror::Snap<V>| m.st == V::INIT && m.params_changed;
        let allowed = outcome(valid, !m.as_ref().is_some_and(init));
        let pvr = if null_vr { null() } else { vr.as_ptr() };
        let mut out = Values::new(n.max(nv) + 1);
        // SAFETY: `pvr` is NULL or n references; the arrays hold more than n and nv values.
        let (name, s) = self.call_n(inst, allowed, || unsafe {
            V::get(api, ty, c, (pvr, n, nv), &mut out, null_values)
        });
        let Some(m) = m.filter(|_| s == OK) else { return };
        if m.tainted {
            if ty == Ty::Real && out.reals[..n].iter().any(|x| !x.is_finite()) {
                self.tainted_nonfinite(inst);
            }
            return;
        }
        let time = V::time_vr(&self.x);
        for (k, r) in vr.iter().enumerate() {
            let (var, x, i) = (md.vars.get(*r as usize), out.reals[k], out.ints[k]);
            let bad = match (ty, var) {
                (Ty::Real, _) if Some(*r) == time => x.to_bits() != m.time.to_bits(),
                (Ty::Real, _) => !x.is_finite() && m.st != V::ERROR,
                (_, Some(v)) if v.ty == Ty::Enumeration => !(1..=v.items as i64).contains(&i),
                (Ty::Integer, Some(v)) => {
                    v.min.is_some_and(|lo| (i as f64) < lo)
                        || v.max.is_some_and(|hi| (i as f64) > hi)
                }
                (Ty::Boolean, _) => i != 0 && i != 1,
                _ => false,
            };
            if bad {
                let vname = var.map_or("time", |v| v.name.as_str());
                let got = if ty == Ty::Real { x.to_string() } else { i.to_string() };
                return self.core.fail(format!("{name} gave `{vname}` = {got}; mirror {m:?}"));
            }
        }
    }

    /// Read every floating-point output of instance `i` after a successful `after`: all
    /// must be finite, or, from an instance restored from a corrupt payload, come from the
    /// Error state ([`Self::tainted_nonfinite`]).
    pub(crate) fn check_outputs(&mut self, i: usize, after: &str) {
        let (api, c, vr) = (self.api, self.live[i].c, self.output_vrs());
        let (n, mut out) = (vr.len(), Values::new(vr.len() + 1));
        // SAFETY: n references, arrays of n + 1 values.
        let read = || unsafe { V::get(api, Ty::Real, c, (vr.as_ptr(), n, n), &mut out, false) };
        if self.call_n(Some(i), &[OK], read).1 != OK {
            return;
        }
        let reals = &out.reals[..n];
        if self.live[i].m.tainted {
            if reals.iter().any(|x| !x.is_finite()) {
                self.tainted_nonfinite(Some(i));
            }
        } else if let Some(k) = reals.iter().position(|x| !x.is_finite()) {
            let name = self.md.vars[vr[k] as usize].name.clone();
            let m = format!("{:?}", self.live[i].m);
            self.core.fail(format!(
                "after a successful {after} `{name}` = {}; mirror {m}",
                out.reals[k]
            ));
        }
    }

    /// A non-finite value read from an instance restored from a corrupt payload: allowed
    /// only in the Error state (a state saved after a failed step). Ask the FMU which state
    /// it is in: fmiXTerminate is refused with a message naming the state unless the state
    /// allows it ([`Self::tainted_read`]); the state is then unknown: reset it.
    pub(crate) fn tainted_nonfinite(&mut self, inst: Option<usize>) {
        let (api, on) = (self.api, [c"logStatusError".as_ptr()]);
        // SAFETY: a live instance; one valid category name.
        let logging = |c, x| unsafe { V::set_debug_logging(api, c, x, 1, on.as_ptr()) };
        // SAFETY: a live instance.
        let terminate = |c| unsafe { V::terminate(api, c) };
        if let Some(i) = self.tainted_read(inst, V::TERMINATE, logging, terminate) {
            self.reset(Some(i));
        }
    }
}
