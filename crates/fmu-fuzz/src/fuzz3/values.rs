//! The typed get/set families of FMI 3.0: Float64 (with `time`), Int32, Int64
//! (enumerations), Boolean, and the types the FMUs have no variables of; value references
//! of the wrong type, unknown, `time` and the clock; NULL arrays and nValues ≠ nvr.

use super::*;
use crate::shared::set_verdict;

impl Fuzzer3<'_> {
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
}
