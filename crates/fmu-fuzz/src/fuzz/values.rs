//! The get/set call families: value references of every type (and wrong ones), wild and
//! in-range values, and the mirror's verdict on each.

use super::*;
use crate::shared::set_verdict;

impl Fuzzer<'_> {
    pub(super) fn set_reals(&mut self, inst: Option<usize>, params: bool) {
        let api = self.api;
        let (c, inst, pool, n) = self.real_draw(inst, params);
        let st = inst.map(|i| self.live[i].m.st);
        let (mut vr, mut vals, mut uncertain) = (Vec::new(), Vec::new(), false);
        let mut certain_error = !matches!(st, Some(St::Instantiated | St::Init | St::StepComplete));
        for _ in 0..n {
            let other = pool.is_empty() || self.core.rng.chance(0.08);
            let (r, x, verdict) = if other && self.core.rng.chance(0.3) {
                (self.md.vars.len() as u32 + self.core.rng.below(100) as u32, 1.0, Some(false))
            } else {
                let (v, x) = self.real_value(&pool, params, other);
                (v.vr, x, set_verdict(&v, x, st == Some(St::StepComplete)))
            };
            certain_error |= verdict == Some(false);
            uncertain |= verdict.is_none();
            vr.push(r);
            vals.push(x);
        }
        let null = !vr.is_empty() && self.core.rng.chance(0.03);
        if null {
            certain_error = true;
        }
        let allowed = outcome(inst.is_some() && !certain_error, !uncertain);
        let pv = if null { std::ptr::null() } else { vals.as_ptr() };
        // SAFETY: arrays of vr.len() or NULL.
        let s = self.call("fmi2SetReal", inst, allowed, || unsafe {
            api.fmi2SetReal(c, vr.as_ptr(), vr.len(), pv)
        });
        if let (Some(i), OK) = (inst, s) {
            self.after_set(i, &vr, &vals);
        }
    }

    pub(super) fn set_inputs(&mut self, inst: Option<usize>) {
        self.set_reals(inst, false)
    }
    pub(super) fn set_params(&mut self, inst: Option<usize>) {
        self.set_reals(inst, true)
    }

    /// fmi2SetInteger (Integer and Enumeration), fmi2SetBoolean and fmi2SetString (no String
    /// variables: n = 0 is OK, any reference is unknown) of one variable.
    pub(super) fn set_int_bool_string(&mut self, inst: Option<usize>) {
        let (api, md, (c, inst)) = (self.api, self.md, self.target(inst));
        let st = inst.map(|i| self.live[i].m.st);
        let state_ok = matches!(st, Some(St::Instantiated | St::Init | St::StepComplete));
        let want = |ok: bool| if inst.is_some() && state_ok && ok { OK } else { ERROR };
        let fixed = |v: &Variable| v.is_parameter() && v.variability != "tunable";
        let settable = |v: &Variable| v.settable() && !(st == Some(St::StepComplete) && fixed(v));
        let (s, vr) = match self.core.rng.below(3) {
            0 => {
                let ints = md.vars.iter().filter(|v| matches!(v.ty, Ty::Integer | Ty::Enumeration));
                let pool: Vec<&Variable> = ints.collect();
                let (vr, x, ok) = if pool.is_empty() || self.core.rng.chance(0.1) {
                    (md.vars.len() as u32, 1, false)
                } else {
                    let var = pool[self.core.rng.below(pool.len())];
                    let x: i32 = match self.core.rng.below(4) {
                        0 => var.start_f64().unwrap_or(0.0) as i32,
                        1 => *self.core.rng.pick(&[0, -1, i32::MIN, i32::MAX, 1000]),
                        _ => self.core.rng.below(6) as i32,
                    };
                    let (lo, hi) = if var.ty == Ty::Enumeration {
                        (1, var.items as i32)
                    } else {
                        let (lo, hi) = (var.min.unwrap_or(i32::MIN as f64), var.max);
                        (lo as i32, hi.unwrap_or(i32::MAX as f64) as i32)
                    };
                    (var.vr, x, settable(var) && (lo..=hi).contains(&x))
                };
                // SAFETY: arrays of length 1.
                let f = || unsafe { api.fmi2SetInteger(c, &vr, 1, &x) };
                (self.call("fmi2SetInteger", inst, &[want(ok)], f), vr)
            }
            1 => {
                let pool: Vec<&Variable> = md.vars.iter().filter(|v| v.ty == Ty::Boolean).collect();
                let (vr, ok) = if pool.is_empty() || self.core.rng.chance(0.1) {
                    (u32::MAX, false)
                } else {
                    let var = pool[self.core.rng.below(pool.len())];
                    (var.vr, settable(var))
                };
                let v = *self.core.rng.pick(&[0, 1, 2, -1]);
                // SAFETY: arrays of length 1.
                let f = || unsafe { api.fmi2SetBoolean(c, &vr, 1, &v) };
                (self.call("fmi2SetBoolean", inst, &[want(ok)], f), vr)
            }
            _ => {
                let n = self.core.rng.below(2);
                // SAFETY: arrays of length 1 ≥ n.
                let f = || unsafe { api.fmi2SetString(c, &0, n, &c"x".as_ptr()) };
                self.call("fmi2SetString", inst, &[want(n == 0)], f);
                return;
            }
        };
        if let (Some(i), OK) = (inst, s) {
            if md.vars.get(vr as usize).is_some_and(|v| v.is_parameter()) {
                self.live[i].m.params_changed = true;
            }
        }
    }
}
