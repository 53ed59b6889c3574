//! The get/set call families: value references of every type (and wrong ones), wild and
//! in-range values, and the mirror's verdict on each.

use super::*;
use crate::shared::{null_if, set_verdict};
use std::ptr::null;

impl Fuzzer<'_> {
    /// Value references for a get/set: mostly of `ty`, sometimes of another type or unknown.
    /// Returns the list and whether every entry is of `ty`.
    pub(super) fn vrs(&mut self, ty: Ty, pool: &[u32]) -> (Vec<u32>, bool) {
        let n = self.core.rng.below(5);
        let mut out = Vec::new();
        let mut all_ok = true;
        for _ in 0..n {
            match self.core.rng.below(20) {
                0 => {
                    out.push(*self.core.rng.pick(&[
                        self.md.vars.len() as u32,
                        self.md.vars.len() as u32 + 7,
                        u32::MAX,
                        u32::MAX / 2,
                    ]));
                    all_ok = false;
                }
                1 => {
                    let v = &self.md.vars[self.core.rng.below(self.md.vars.len())];
                    let same = v.ty == ty || (ty == Ty::Integer && v.ty == Ty::Enumeration);
                    all_ok &= same;
                    out.push(v.vr);
                }
                _ if !pool.is_empty() => out.push(pool[self.core.rng.below(pool.len())]),
                _ => {}
            }
        }
        (out, all_ok)
    }

    pub(super) fn get_values(&mut self, inst: Option<usize>) {
        let api = self.api;
        let (c, inst) = self.target(inst);
        let ty = *self.core.rng.pick(&[Ty::Real, Ty::Real, Ty::Real, Ty::Integer, Ty::Boolean]);
        let string = self.core.rng.chance(0.05);
        let pool: Vec<u32> = self.md.of_type(ty).iter().map(|v| v.vr).collect();
        let (vr, types_ok) = if string { (vec![0], false) } else { self.vrs(ty, &pool) };
        let null_values = !vr.is_empty() && self.core.rng.chance(0.04);
        let null_vr = !vr.is_empty() && self.core.rng.chance(0.04);
        let (allowed, st): (Vec<fmi2Status>, Option<St>) = match inst {
            None => (vec![ERROR], None),
            Some(i) => {
                let m = &self.live[i].m;
                let state_ok =
                    matches!(m.st, St::Init | St::StepComplete | St::Terminated | St::Error);
                let a = if !state_ok || null_values || null_vr || !types_ok {
                    vec![ERROR]
                } else if m.st == St::Init && m.params_changed {
                    vec![OK, ERROR]
                } else {
                    vec![OK]
                };
                (a, Some(m.st))
            }
        };
        let n = vr.len();
        let pvr = if null_vr { std::ptr::null() } else { vr.as_ptr() };
        let mut reals = vec![0.0f64; n];
        let (mut strs, mut bools, mut ints) = (vec![null(); n], vec![0; n], vec![0; n]);
        let (pr, ps) =
            (null_if(null_values, reals.as_mut_ptr()), null_if(null_values, strs.as_mut_ptr()));
        let (pb, pi) =
            (null_if(null_values, bools.as_mut_ptr()), null_if(null_values, ints.as_mut_ptr()));
        let k = if string {
            0
        } else {
            [Ty::Real, Ty::Boolean].iter().position(|t| *t == ty).map_or(3, |k| k + 1)
        };
        // Arrays of n or NULL.
        let (name, f) = nth_call!(k, api;
            fmi2GetString(c, pvr, n, ps),
            fmi2GetReal(c, pvr, n, pr),
            fmi2GetBoolean(c, pvr, n, pb),
            fmi2GetInteger(c, pvr, n, pi),
        );
        let s = self.call(name, inst, &allowed, f);
        let tainted = inst.is_some_and(|i| self.live[i].m.tainted);
        if s == OK && name == "fmi2GetReal" && tainted && reals.iter().any(|x| !x.is_finite()) {
            self.tainted_nonfinite(inst);
        } else if s == OK && name == "fmi2GetReal" && st != Some(St::Error) {
            if let Some(k) = reals.iter().position(|x| !x.is_finite()) {
                let vname =
                    self.md.vars.get(vr[k] as usize).map(|v| v.name.clone()).unwrap_or_default();
                self.core
                    .fail(format!("fmi2GetReal gave `{vname}` = {} in state {st:?}", reals[k]));
            }
        }
    }

    /// Read every Real output after a successful step: all must be finite.
    pub(super) fn check_outputs(&mut self, i: usize) {
        let api = self.api;
        // SAFETY: arrays of vr.len().
        let read = |c, vr: &[u32], out: &mut [f64]| unsafe {
            api.fmi2GetReal(c, vr.as_ptr(), vr.len(), out.as_mut_ptr())
        };
        self.finite_outputs(i, ("fmi2GetReal", "fmi2DoStep"), read, |f| {
            f.tainted_nonfinite(Some(i))
        });
    }

    pub(super) fn set_reals(&mut self, inst: Option<usize>, params: bool) {
        let api = self.api;
        let (c, inst, pool, n) = self.real_draw(inst, params);
        let mut vr = Vec::new();
        let mut vals = Vec::new();
        // Outcome: Some(false) certain error, None uncertain, Some(true) certain OK.
        let mut certain_error = false;
        let mut uncertain = false;
        let st = inst.map(|i| self.live[i].m.st);
        if !matches!(st, Some(St::Instantiated | St::Init | St::StepComplete)) {
            certain_error = true;
        }
        for _ in 0..n {
            let pick_other = pool.is_empty() || self.core.rng.chance(0.08);
            if pick_other {
                if self.core.rng.chance(0.3) {
                    vr.push(self.md.vars.len() as u32 + self.core.rng.below(100) as u32);
                    vals.push(1.0);
                    certain_error = true;
                } else {
                    let v = self.md.vars[self.core.rng.below(self.md.vars.len())].clone();
                    let x = if v.is_parameter() { self.param_value(&v) } else { self.wild_real() };
                    let verdict = set_verdict(&v, x, st == Some(St::StepComplete));
                    vr.push(v.vr);
                    vals.push(x);
                    match verdict {
                        Some(false) => certain_error = true,
                        None => uncertain = true,
                        _ => {}
                    }
                }
            } else {
                let v = pool[self.core.rng.below(pool.len())].clone();
                let x = if params {
                    self.param_value(&v)
                } else if self.core.rng.chance(0.85) {
                    self.core.rng.uniform(-1.5, 1.5)
                } else {
                    self.wild_real()
                };
                match set_verdict(&v, x, st == Some(St::StepComplete)) {
                    Some(false) => certain_error = true,
                    None => uncertain = true,
                    _ => {}
                }
                vr.push(v.vr);
                vals.push(x);
            }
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

    pub(super) fn set_int_bool_string(&mut self, inst: Option<usize>) {
        let api = self.api;
        let (c, inst) = self.target(inst);
        let st = inst.map(|i| self.live[i].m.st);
        let state_ok = matches!(st, Some(St::Instantiated | St::Init | St::StepComplete));
        match self.core.rng.below(3) {
            0 => {
                let pool: Vec<Variable> = self
                    .md
                    .vars
                    .iter()
                    .filter(|v| matches!(v.ty, Ty::Integer | Ty::Enumeration))
                    .cloned()
                    .collect();
                let (vr, v, verdict) = if pool.is_empty() || self.core.rng.chance(0.1) {
                    (vec![self.md.vars.len() as u32], vec![1], Some(false))
                } else {
                    let var = pool[self.core.rng.below(pool.len())].clone();
                    let x: i32 = match self.core.rng.below(4) {
                        0 => var.start_f64().unwrap_or(0.0) as i32,
                        1 => *self.core.rng.pick(&[0, -1, i32::MIN, i32::MAX, 1000]),
                        _ => self.core.rng.below(6) as i32,
                    };
                    let (lo, hi) = if var.ty == Ty::Enumeration {
                        (1, var.items as i32)
                    } else {
                        (
                            var.min.unwrap_or(i32::MIN as f64) as i32,
                            var.max.unwrap_or(i32::MAX as f64) as i32,
                        )
                    };
                    let ok = var.settable()
                        && (lo..=hi).contains(&x)
                        && !(st == Some(St::StepComplete)
                            && var.is_parameter()
                            && var.variability != "tunable");
                    (vec![var.vr], vec![x], Some(ok))
                };
                let allowed: &[fmi2Status] = if inst.is_some() && state_ok && verdict == Some(true)
                {
                    &[OK]
                } else {
                    &[ERROR]
                };
                // SAFETY: arrays of equal length.
                let s = self.call("fmi2SetInteger", inst, allowed, || unsafe {
                    api.fmi2SetInteger(c, vr.as_ptr(), vr.len(), v.as_ptr())
                });
                if let (Some(i), OK) = (inst, s) {
                    if self.md.vars[vr[0] as usize].is_parameter() {
                        self.live[i].m.params_changed = true;
                    }
                }
            }
            1 => {
                let pool: Vec<Variable> =
                    self.md.vars.iter().filter(|v| v.ty == Ty::Boolean).cloned().collect();
                let (vr, ok) = if pool.is_empty() || self.core.rng.chance(0.1) {
                    (vec![u32::MAX], false)
                } else {
                    let var = pool[self.core.rng.below(pool.len())].clone();
                    let ok = var.settable()
                        && !(st == Some(St::StepComplete)
                            && var.is_parameter()
                            && var.variability != "tunable");
                    (vec![var.vr], ok)
                };
                let v = [*self.core.rng.pick(&[0, 1, 2, -1])];
                let allowed: &[fmi2Status] =
                    if inst.is_some() && state_ok && ok { &[OK] } else { &[ERROR] };
                // SAFETY: arrays of length 1.
                let s = self.call("fmi2SetBoolean", inst, allowed, || unsafe {
                    api.fmi2SetBoolean(c, vr.as_ptr(), 1, v.as_ptr())
                });
                if let (Some(i), OK) = (inst, s) {
                    if self.md.vars[vr[0] as usize].is_parameter() {
                        self.live[i].m.params_changed = true;
                    }
                }
            }
            _ => {
                // No String variables: n = 0 is OK, any reference is unknown.
                let n = self.core.rng.below(2);
                let vr = [0u32];
                let text = c"x";
                let v = [text.as_ptr()];
                let allowed: &[fmi2Status] =
                    if inst.is_some() && state_ok && n == 0 { &[OK] } else { &[ERROR] };
                // SAFETY: arrays of length 1 ≥ n.
                self.call("fmi2SetString", inst, allowed, || unsafe {
                    api.fmi2SetString(c, vr.as_ptr(), n, v.as_ptr())
                });
            }
        }
    }
}
