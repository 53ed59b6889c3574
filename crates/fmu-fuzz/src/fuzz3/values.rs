//! The typed get/set families of FMI 3.0: Float64 (with `time`), Int32, Int64
//! (enumerations), Boolean, and the types the FMUs have no variables of; value references
//! of the wrong type, unknown, `time` and the clock; NULL arrays and nValues ≠ nvr.

use super::*;
use crate::shared::{null_if, set_verdict};

/// The FMI 3.0 call family a table variable belongs to (Int32 for Integer, Int64 for
/// Enumeration: no sharing, unlike FMI 2.0).
fn family(ty: Ty) -> &'static str {
    match ty {
        Ty::Real => "Float64",
        Ty::Integer => "Int32",
        Ty::Enumeration => "Int64",
        Ty::Boolean => "Boolean",
        Ty::String => "String",
    }
}

impl Fuzzer3<'_> {
    /// nValues for `n` value references: `n`, or (4 %) one more or one less.
    fn n_values(&mut self, n: usize) -> usize {
        if self.core.rng.chance(0.04) {
            if n > 0 && self.core.rng.chance(0.5) {
                n - 1
            } else {
                n + 1
            }
        } else {
            n
        }
    }

    pub(super) fn get_values(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let (r, e) = (Ty::Real, Ty::Enumeration);
        let ty = *self.core.rng.pick(&[r, r, r, Ty::Integer, e, Ty::Boolean]);
        let pool: Vec<u32> = self.md.vars.iter().filter(|v| v.ty == ty).map(|v| v.vr).collect();
        // Sometimes `time` (a Float64) or the clock (of no typed family).
        let (t, clock) = (self.x.time_vr, self.x.clock_vr.unwrap_or(self.x.time_vr + 1));
        let extra = |_: &Self, k| [(t, ty == Ty::Real), (clock, false)].get(k - 2).copied();
        let same = |t| family(t) == family(ty);
        let (vr, types_ok) = self.value_refs(24, &pool, same, extra);
        let n = vr.len();
        let nv = self.n_values(n);
        let null_values = n > 0 && self.core.rng.chance(0.04);
        let null_vr = n > 0 && self.core.rng.chance(0.04);
        let m = inst.map(|i| self.live[i].m.clone());
        let state_ok = m.as_ref().is_some_and(|m| MASK_GET.contains(&m.st));
        let valid = state_ok && !null_values && !null_vr && nv == n && types_ok;
        let init = |m: &Snap| m.st == St::Init && (m.params_changed || m.start.abs() > 1e9);
        let allowed = outcome(valid, !m.as_ref().is_some_and(init));
        let pvr = if null_vr { null() } else { vr.as_ptr() };
        let cap = n.max(nv) + 1;
        let (mut reals, mut ints) = (vec![f64::NAN; cap], vec![i64::MIN; cap]);
        let (mut i32s, mut bools) = (vec![i32::MIN; cap], vec![false; cap]);
        let k = [Ty::Real, Ty::Integer, Ty::Enumeration].iter().position(|t| *t == ty);
        let (pr, p32) =
            (null_if(null_values, reals.as_mut_ptr()), null_if(null_values, i32s.as_mut_ptr()));
        let (p64, pb) =
            (null_if(null_values, ints.as_mut_ptr()), null_if(null_values, bools.as_mut_ptr()));
        // Arrays of at least nv and n elements, or NULL.
        let (name, f) = nth_call!(k.unwrap_or(3), api;
            fmi3GetFloat64(c, pvr, n, pr, nv),
            fmi3GetInt32(c, pvr, n, p32, nv),
            fmi3GetInt64(c, pvr, n, p64, nv),
            fmi3GetBoolean(c, pvr, n, pb, nv),
        );
        let s = self.call(name, inst, allowed, f);
        if ty == Ty::Integer {
            for (o, x) in ints.iter_mut().zip(&i32s) {
                *o = i64::from(*x);
            }
        }
        let Some(m) = m else { return };
        if s != OK {
            return;
        }
        if m.tainted {
            if ty == Ty::Real && reals[..n].iter().any(|x| !x.is_finite()) {
                self.tainted_nonfinite(inst);
            }
            return;
        }
        for (k, r) in vr.iter().enumerate() {
            let var = self.md.vars.get(*r as usize);
            let bad = match ty {
                Ty::Real if *r == self.x.time_vr => reals[k].to_bits() != m.time.to_bits(),
                Ty::Real => !reals[k].is_finite() && m.st != St::Error,
                Ty::Integer => var.is_some_and(|v| {
                    v.min.is_some_and(|lo| (ints[k] as f64) < lo)
                        || v.max.is_some_and(|hi| (ints[k] as f64) > hi)
                }),
                Ty::Enumeration => var.is_some_and(|v| !(1..=v.items as i64).contains(&ints[k])),
                _ => false,
            };
            if bad {
                let vname = var.map(|v| v.name.clone()).unwrap_or_else(|| "time".into());
                let got = if ty == Ty::Real { reals[k].to_string() } else { ints[k].to_string() };
                self.core.fail(format!("{name} gave `{vname}` = {got}; mirror {m:?}"));
                return;
            }
        }
    }

    /// Read every Float64 output after a successful step: all must be finite.
    pub(super) fn check_outputs(&mut self, i: usize) {
        let api = self.api;
        // SAFETY: arrays of vr.len().
        let read = |c, vr: &[u32], out: &mut [f64]| unsafe {
            api.fmi3GetFloat64(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), vr.len())
        };
        self.finite_outputs(i, ("fmi3GetFloat64", "step"), read, |f| f.tainted_nonfinite(Some(i)));
    }

    /// fmi3SetFloat64 of inputs or parameters (wild values, other references, `time`).
    pub(super) fn set_reals(&mut self, inst: Option<usize>, params: bool) {
        let api = self.api;
        let (c, inst, pool, n) = self.real_draw(inst, params);
        let st = inst.map(|i| self.live[i].m.st);
        let mut certain_error = !st.is_some_and(|s| MASK_SET.contains(&s));
        let mut uncertain = false;
        let (mut vr, mut vals) = (Vec::new(), Vec::new());
        for _ in 0..n {
            let other = pool.is_empty() || self.core.rng.chance(0.1);
            let (r, x, verdict) = match other.then(|| self.core.rng.below(4)) {
                Some(0) => {
                    (self.md.vars.len() as u32 + self.core.rng.below(100) as u32, 1.0, Some(false))
                }
                Some(1) => {
                    let (t, clock) = (self.x.time_vr, self.x.clock_vr);
                    (*self.core.rng.pick(&[t, clock.unwrap_or(t)]), 0.0, None)
                }
                _ => {
                    let (v, x) = self.real_value(&pool, params, other);
                    (v.vr, x, set_verdict(&v, x, matches!(st, Some(St::Step | St::Event))))
                }
            };
            // `time` is independent and the clock is not a Float64: both refused.
            let verdict = if r == self.x.time_vr || Some(r) == self.x.clock_vr {
                Some(false)
            } else {
                verdict
            };
            certain_error |= verdict == Some(false);
            uncertain |= verdict.is_none();
            vr.push(r);
            vals.push(x);
        }
        let nv = self.n_values(n);
        let null_values = n > 0 && self.core.rng.chance(0.03);
        certain_error |= null_values || nv != n || inst.is_none();
        let allowed = outcome(!certain_error, !uncertain);
        vals.resize(n.max(nv) + 1, 0.0);
        let pv = if null_values { null() } else { vals.as_ptr() };
        // SAFETY: arrays of at least n and nv elements, or NULL.
        let s = self.call("fmi3SetFloat64", inst, allowed, || unsafe {
            api.fmi3SetFloat64(c, vr.as_ptr(), n, pv, nv)
        });
        if let (Some(i), OK) = (inst, s) {
            self.after_set3(i, &vr, &vals);
        }
    }

    /// The mirror after an accepted set, the clock's interval included.
    fn after_set3(&mut self, i: usize, vr: &[u32], vals: &[f64]) {
        self.after_set(i, vr, vals);
        for (r, x) in vr.iter().zip(vals) {
            if Some(*r) == self.x.sample_vr {
                self.live[i].m.x.sample = *x;
            }
        }
    }

    /// fmi3SetInt32 (Integer), fmi3SetInt64 (Enumeration) and fmi3SetBoolean, with values in
    /// and out of range and references of the other families.
    pub(super) fn set_int_bool(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let st = inst.map(|i| self.live[i].m.st);
        let state_ok = st.is_some_and(|s| MASK_SET.contains(&s));
        let ty = *self.core.rng.pick(&[Ty::Integer, Ty::Enumeration, Ty::Boolean]);
        let md = self.md;
        let pool: Vec<&Variable> = md.vars.iter().filter(|v| v.ty == ty).collect();
        let (var, ok) = if pool.is_empty() || self.core.rng.chance(0.1) {
            let v =
                (self.core.rng.below(3) > 0).then(|| &md.vars[self.core.rng.below(md.vars.len())]);
            (v, v.is_some_and(|v| v.ty == ty))
        } else {
            (Some(pool[self.core.rng.below(pool.len())]), true)
        };
        let vr = match var {
            Some(v) => v.vr,
            None => *self.core.rng.pick(&[self.x.time_vr, md.vars.len() as u32, u32::MAX]),
        };
        let fixed = |v: &Variable| v.is_parameter() && v.variability != "tunable";
        let step = matches!(st, Some(St::Step | St::Event));
        let settable = var.is_some_and(|v| v.settable() && !(step && fixed(v)));
        let x: i64 = match self.core.rng.below(5) {
            0 => var.and_then(|v| v.start_f64()).unwrap_or(0.0) as i64,
            1 => *self.core.rng.pick(&[0, -1, i64::from(i32::MIN), i64::from(i32::MAX), 1000]),
            2 if ty == Ty::Enumeration => {
                *self.core.rng.pick(&[i64::MAX, i64::MIN, i64::from(i32::MAX) + 1])
            }
            _ => self.core.rng.below(6) as i64,
        };
        let in_range = match var {
            Some(v) if ty == Ty::Enumeration => (1..=v.items as i64).contains(&x),
            Some(v) if ty == Ty::Integer => {
                let (lo, hi) = (v.min.unwrap_or(f64::from(i32::MIN)), v.max);
                (lo as i64..=hi.unwrap_or(f64::from(i32::MAX)) as i64).contains(&x)
            }
            _ => true,
        };
        let empty = self.core.rng.chance(0.05);
        let n = usize::from(!empty);
        let nv = self.n_values(n);
        let good = inst.is_some() && state_ok && nv == n && (empty || (ok && settable && in_range));
        let want = if good { OK } else { ERROR };
        let (vrs, v32, v64, vb) = ([vr, vr], [x as i32; 2], [x; 2], [x % 2 == 0; 2]);
        let k = [Ty::Integer, Ty::Enumeration].iter().position(|t| *t == ty).unwrap_or(2);
        // Arrays of 2 ≥ n, nv elements.
        let (name, f) = nth_call!(k, api;
            fmi3SetInt32(c, vrs.as_ptr(), n, v32.as_ptr(), nv),
            fmi3SetInt64(c, vrs.as_ptr(), n, v64.as_ptr(), nv),
            fmi3SetBoolean(c, vrs.as_ptr(), n, vb.as_ptr(), nv),
        );
        let s = self.call(name, inst, &[want], f);
        if let (Some(i), OK, false) = (inst, s, empty) {
            if var.is_some_and(|v| v.is_parameter()) {
                self.live[i].m.params_changed = true;
            }
        }
    }

    /// A typed get/set of a type the FMUs have no variables of: nValueReferences = 0 is
    /// accepted where the call's state allows it, any reference is unknown.
    pub(super) fn no_such_type(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let n = *self.core.rng.pick(&[0usize, 0, 1, 2]);
        let vr = [*self.core.rng.pick(&[0u32, 1, self.x.time_vr, u32::MAX]), 0];
        let p_vr = if n > 0 && self.core.rng.chance(0.1) { null() } else { vr.as_ptr() };
        let get = self.core.rng.chance(0.5);
        let st = inst.map(|i| self.live[i].m.st);
        let state_ok =
            st.is_some_and(|s| if get { MASK_GET.contains(&s) } else { MASK_SET.contains(&s) });
        let want = if state_ok && n == 0 { OK } else { ERROR };
        let mut buf = [0u64; 4];
        let p = buf.as_mut_ptr();
        let mut sizes = [0usize; 2];
        let strs: [fmi3String; 2] = [c"x".as_ptr(), c"y".as_ptr()];
        let bins: [fmi3Binary; 2] = [b"ab".as_ptr(), b"cd".as_ptr()];
        let mut strs_out: [fmi3String; 2] = [null(); 2];
        let mut bins_out: [fmi3Binary; 2] = [null(); 2];
        let k = self.core.rng.below(9) + if get { 0 } else { 9 };
        // Every value array holds at least 2 ≥ n elements of its type (`buf` is 32 bytes,
        // aligned for any of the numeric types); `p_vr` is NULL or 2 references.
        let (name, f) = nth_call!(k, api;
            fmi3GetFloat32(c, p_vr, n, p.cast(), n),
            fmi3GetInt8(c, p_vr, n, p.cast(), n),
            fmi3GetUInt8(c, p_vr, n, p.cast(), n),
            fmi3GetInt16(c, p_vr, n, p.cast(), n),
            fmi3GetUInt16(c, p_vr, n, p.cast(), n),
            fmi3GetUInt32(c, p_vr, n, p.cast(), n),
            fmi3GetUInt64(c, p_vr, n, p.cast(), n),
            fmi3GetString(c, p_vr, n, strs_out.as_mut_ptr(), n),
            fmi3GetBinary(c, p_vr, n, sizes.as_mut_ptr(), bins_out.as_mut_ptr(), n),
            fmi3SetFloat32(c, p_vr, n, p.cast(), n),
            fmi3SetInt8(c, p_vr, n, p.cast(), n),
            fmi3SetUInt8(c, p_vr, n, p.cast(), n),
            fmi3SetInt16(c, p_vr, n, p.cast(), n),
            fmi3SetUInt16(c, p_vr, n, p.cast(), n),
            fmi3SetUInt32(c, p_vr, n, p.cast(), n),
            fmi3SetUInt64(c, p_vr, n, p.cast(), n),
            fmi3SetString(c, p_vr, n, strs.as_ptr(), n),
            fmi3SetBinary(c, p_vr, n, [2usize, 2].as_ptr(), bins.as_ptr(), n),
        );
        self.call(name, inst, &[want], f);
    }

    /// A non-finite value read from an instance restored from a corrupt payload: allowed
    /// only in the Error state. Ask the FMU: fmi3Terminate is refused with a message
    /// naming the state unless it is the step or event mode.
    pub(super) fn tainted_nonfinite(&mut self, inst: Option<usize>) {
        let (api, on) = (self.api, [c"logStatusError".as_ptr()]);
        // SAFETY: a live instance; one valid category name.
        let logging = |c, x| unsafe { api.fmi3SetDebugLogging(c, x, 1, on.as_ptr()) };
        // SAFETY: a live instance.
        let terminate = |c| unsafe { api.fmi3Terminate(c) };
        if let Some(i) = self.tainted_read(inst, "fmi3Terminate", logging, terminate) {
            self.reset(Some(i));
        }
    }
}
