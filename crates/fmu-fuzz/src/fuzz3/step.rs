//! Time and the clock: fmi3DoStep (Co-Simulation), fmi3ActivateModelPartition (Scheduled
//! Execution), fmi3SetClock and fmi3UpdateDiscreteStates (the event mode), and the input
//! clock's interval, shift and value.

use super::*;

impl Fuzzer3<'_> {
    /// fmi3ActivateModelPartition: sane (the next tick) or wild activation times and clock
    /// references.
    pub(super) fn activate(&mut self, inst: Option<usize>, sane: bool) {
        let (api, (c, inst)) = (self.api, self.target_or_live(inst, sane));
        let clock = self.x.clock_vr.unwrap_or(self.x.time_vr + 1);
        let Some(i) = inst else {
            // SAFETY: NULL is refused.
            self.call("fmi3ActivateModelPartition", None, &[ERROR], || unsafe {
                api.fmi3ActivateModelPartition(c, clock, 0.0)
            });
            return;
        };
        let (m, iface) = (self.live[i].m.clone(), self.live[i].iface);
        let vr = if sane || self.core.rng.chance(0.85) {
            clock
        } else {
            *self.core.rng.pick(&[0, self.x.time_vr, u32::MAX, clock + 1])
        };
        let at = if sane || self.core.rng.chance(0.6) {
            if self.core.rng.chance(0.1) {
                m.time
            } else {
                m.time + if m.x.sample.is_finite() { m.x.sample } else { 0.001 }
            }
        } else {
            match self.core.rng.below(5) {
                0 => m.time - *self.core.rng.pick(&[1e-3, 1.0, 1e-12]),
                1 => m.time + *self.core.rng.pick(&[1e-12, 0.5, 1e3]),
                2 => *self.core.rng.pick(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]),
                3 => m.stop.unwrap_or(m.time) + *self.core.rng.pick(&[0.0, 1e-3]),
                _ => wild_real(&mut self.core.rng),
            }
        };
        let eps = 1e-9 * m.time.abs().max(1.0);
        let arg_ok = iface == Iface::Se
            && m.st == St::Step
            && Some(vr) == self.x.clock_vr
            && at.is_finite()
            && at >= m.time - eps
            && m.stop.is_none_or(|stop| at <= stop + eps);
        let allowed = outcome(arg_ok, self.tame(&m));
        // SAFETY: live instance.
        let s = self.call("fmi3ActivateModelPartition", Some(i), allowed, || unsafe {
            api.fmi3ActivateModelPartition(c, vr, at)
        });
        if self.live[i].m.tainted || !arg_ok {
            return;
        }
        let m = &mut self.live[i].m;
        m.calm &= at - m.time <= 0.05;
        m.time = at;
        if s == OK {
            m.last = at;
            m.x.updates += 1;
        } else {
            self.core.report.model_step_errors += 1;
            m.st = St::Error;
        }
    }

    /// fmi3SetClock: the input clock (valid), other references, a deactivation, NULL.
    pub(super) fn set_clock(&mut self, inst: Option<usize>, sane: bool) {
        let (api, (c, inst)) = (self.api, self.target_or_live(inst, sane));
        let clock = self.x.clock_vr.unwrap_or(self.x.time_vr + 1);
        let n = if sane { 1 } else { self.core.rng.below(3) };
        let mut vr = vec![clock; n];
        let mut vals = vec![true; n];
        let mut bad = false;
        if !sane && n > 0 && self.core.rng.chance(0.3) {
            let k = self.core.rng.below(n);
            if self.core.rng.chance(0.5) {
                vr[k] = *self.core.rng.pick(&[0, self.x.time_vr, u32::MAX, clock + 1]);
            } else {
                vals[k] = false;
            }
            bad = true;
        }
        let null_arr = !sane && n > 0 && self.core.rng.chance(0.05);
        let p_vr = if null_arr && self.core.rng.chance(0.5) { null() } else { vr.as_ptr() };
        let p_v = if null_arr && !p_vr.is_null() { null() } else { vals.as_ptr() };
        let ok = inst.is_some_and(|i| {
            self.live[i].iface == Iface::CsEvent && self.live[i].m.st == St::Event
        }) && !bad
            && !null_arr
            && (n == 0 || self.clocked());
        // SAFETY: arrays of n or NULL.
        let s = self.call("fmi3SetClock", inst, &[if ok { OK } else { ERROR }], || unsafe {
            api.fmi3SetClock(c, p_vr, n, p_v)
        });
        if let (Some(i), OK, true) = (inst, s, n > 0) {
            self.live[i].m.x.clock_active = true;
        }
    }

    /// fmi3UpdateDiscreteStates: runs the partition when the clock was set.
    pub(super) fn update_discrete_states(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let mut flags = [true; 5];
        let mut next = f64::NAN;
        let null_out = self.core.rng.chance(0.03);
        let p_next: *mut f64 = if null_out { null_mut() } else { &mut next };
        let legal = inst.is_some_and(|i| self.live[i].m.st == St::Event) && !null_out;
        let active = inst.is_some_and(|i| self.live[i].m.x.clock_active);
        let allowed: &[fmi3Status] = match inst {
            Some(i) if legal && (!active || self.tame(&self.live[i].m)) => &[OK],
            Some(_) if legal => &[OK, ERROR],
            _ => &[ERROR],
        };
        let [a, b, d, e, g] = &mut flags;
        // SAFETY: live instance or NULL; every out-pointer valid (or `p_next` NULL).
        let s = self.call("fmi3UpdateDiscreteStates", inst, allowed, || unsafe {
            api.fmi3UpdateDiscreteStates(c, a, b, d, e, g, p_next)
        });
        let Some(i) = inst else { return };
        if self.live[i].m.tainted || !legal {
            return;
        }
        let m = &mut self.live[i].m;
        m.x.clock_active = false;
        if s == OK {
            if active {
                m.x.updates += 1;
                m.last = m.time;
            }
            if flags.iter().any(|f| *f) || next != 0.0 {
                self.core.fail(format!("fmi3UpdateDiscreteStates OK with flags {flags:?}, {next}"));
            }
        } else {
            self.core.report.model_step_errors += 1;
            m.st = St::Error;
        }
    }

    /// fmi3GetIntervalDecimal / fmi3GetShiftDecimal / fmi3GetClock of the input clock.
    pub(super) fn clock_timing(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let clock = self.x.clock_vr.unwrap_or(self.x.time_vr + 1);
        let n = self.core.rng.below(3);
        let mut vr = vec![clock; n];
        let mut bad = n > 0 && !self.clocked();
        if n > 0 && self.core.rng.chance(0.15) {
            vr[self.core.rng.below(n)] = *self.core.rng.pick(&[0, self.x.time_vr, u32::MAX]);
            bad = true;
        }
        let null_arr = n > 0 && self.core.rng.chance(0.05);
        let m = inst.map(|i| self.live[i].m.clone());
        let iface = inst.map(|i| self.live[i].iface);
        let mut out = vec![f64::NAN; n];
        let mut q = vec![99 as fmi3IntervalQualifier; n];
        match self.core.rng.below(3) {
            which @ (0 | 1) => {
                let shift = which == 1;
                let state_ok = m.as_ref().is_some_and(|m| MASK_GET.contains(&m.st));
                let uncertain = m.as_ref().is_some_and(|m| m.st == St::Init && m.params_changed);
                let allowed = outcome(state_ok && !bad && !null_arr, !uncertain);
                let p_out = if null_arr { null_mut() } else { out.as_mut_ptr() };
                let (pv, pq) = (vr.as_ptr(), q.as_mut_ptr());
                // Arrays of n or NULL.
                let (name, f) = nth_call!(which, api;
                    fmi3GetIntervalDecimal(c, pv, n, p_out, pq),
                    fmi3GetShiftDecimal(c, pv, n, p_out),
                );
                let s = self.call(name, inst, allowed, f);
                let tainted = m.as_ref().is_some_and(|m| m.tainted);
                if s == OK && !tainted {
                    let want = if shift { 0.0 } else { m.map_or(f64::NAN, |m| m.x.sample) };
                    if out.iter().any(|x| x.to_bits() != want.to_bits())
                        || (!shift && q.iter().any(|x| *x != 2))
                    {
                        self.core.fail(format!("{name} gave {out:?} {q:?}, expected {want}"));
                    }
                }
            }
            _ => {
                // No output clocks: only nValueReferences = 0 is accepted, in the event mode
                // or the clock activation mode.
                let state_ok = matches!(
                    (iface, m.as_ref().map(|m| m.st)),
                    (Some(Iface::CsEvent), Some(St::Event)) | (Some(Iface::Se), Some(St::Step))
                );
                let ok = state_ok && n == 0;
                let mut v = vec![false; n];
                let p_vr = if null_arr { null() } else { vr.as_ptr() };
                // SAFETY: arrays of n or NULL.
                self.call("fmi3GetClock", inst, &[if ok { OK } else { ERROR }], || unsafe {
                    api.fmi3GetClock(c, p_vr, n, v.as_mut_ptr())
                });
            }
        }
    }
}
