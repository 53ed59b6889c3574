//! The status queries (fmi2GetRealStatus for the last successful time, fmi2GetBooleanStatus
//! for termination, the kinds the FMUs refuse) and the Model Exchange and derivative
//! functions a Co-Simulation FMU refuses.

use super::*;

impl Fuzzer<'_> {
    pub(super) fn status_calls(&mut self, inst: Option<usize>) {
        let (api, (c, inst)) = (self.api, self.target(inst));
        let st = inst.map(|i| self.live[i].m.st);
        let state_ok = matches!(st, Some(St::StepComplete | St::Terminated));
        let null = self.core.rng.chance(0.05);
        match self.core.rng.below(5) {
            0 => {
                let last_time = fmi2StatusKind_fmi2LastSuccessfulTime;
                let kind = if self.core.rng.chance(0.8) {
                    last_time
                } else {
                    *self.core.rng.pick(&[0, 1, 3, 99])
                };
                let mut v = f64::NAN;
                let pv: *mut f64 = if null { null_mut() } else { &mut v };
                let want = if inst.is_some() && state_ok && !null && kind == last_time {
                    OK
                } else {
                    ERROR
                };
                // SAFETY: pv NULL or valid.
                let f = || unsafe { api.fmi2GetRealStatus(c, kind, pv) };
                if let (Some(i), OK) = (inst, self.call("fmi2GetRealStatus", inst, &[want], f)) {
                    let last = self.live[i].m.last;
                    if v.to_bits() != last.to_bits() && !self.live[i].m.tainted {
                        self.core.fail(format!("fmi2LastSuccessfulTime = {v}, expected {last}"));
                    }
                }
            }
            1 => {
                let terminated = fmi2StatusKind_fmi2Terminated;
                let kind = if self.core.rng.chance(0.8) {
                    terminated
                } else {
                    *self.core.rng.pick(&[0, 1, 2, 77])
                };
                let mut v: fmi2Boolean = 7;
                let pv: *mut fmi2Boolean = if null { null_mut() } else { &mut v };
                let want = if inst.is_some() && state_ok && !null && kind == terminated {
                    OK
                } else {
                    ERROR
                };
                // SAFETY: pv NULL or valid.
                let f = || unsafe { api.fmi2GetBooleanStatus(c, kind, pv) };
                if self.call("fmi2GetBooleanStatus", inst, &[want], f) == OK && v != 0 && v != 1 {
                    self.core.fail(format!("fmi2GetBooleanStatus(fmi2Terminated) wrote {v}"));
                }
            }
            k => {
                let (mut v0, mut v1, mut v2) = (0, 0, std::ptr::null());
                // Valid out-pointers; the call is refused.
                let (name, f) = nth_call!(k - 2, api;
                    fmi2GetStatus(c, 0, &mut v0),
                    fmi2GetIntegerStatus(c, 0, &mut v1),
                    fmi2GetStringStatus(c, 0, &mut v2),
                );
                self.call(name, inst, &[ERROR], f);
            }
        }
    }

    pub(super) fn unsupported(&mut self) {
        let (api, inst) = (self.api, self.pick_instance());
        let (c, inst) = self.target(inst);
        let mut buf = [0.0f64; 4];
        let mut b = [0 as fmi2Boolean; 2];
        let vr = [0u32, 1];
        let order = [1 as fmi2Integer, 1];
        let (p, null) = (buf.as_mut_ptr(), std::ptr::null());
        let (b0, b1) = (b.as_mut_ptr(), b[1..].as_mut_ptr());
        // SAFETY: plain integers and a double, for which zero is valid.
        let mut info: fmi2EventInfo = unsafe { std::mem::zeroed() };
        // Every pointer is valid for the sizes passed (or NULL); the FMU refuses the call.
        let (name, f) = nth_call!(self.core.rng.below(15), api;
            fmi2GetDirectionalDerivative(c, vr.as_ptr(), 2, vr.as_ptr(), 2, p, p),
            fmi2EnterEventMode(c),
            fmi2NewDiscreteStates(c, &mut info),
            fmi2EnterContinuousTimeMode(c),
            fmi2CompletedIntegratorStep(c, 1, b0, b1),
            fmi2SetTime(c, 1.0),
            fmi2SetContinuousStates(c, p, 4),
            fmi2GetDerivatives(c, p, 4),
            fmi2GetEventIndicators(c, p, 4),
            fmi2GetContinuousStates(c, p, 4),
            fmi2GetNominalsOfContinuousStates(c, p, 4),
            fmi2SetRealInputDerivatives(c, vr.as_ptr(), 2, order.as_ptr(), p),
            fmi2GetRealOutputDerivatives(c, vr.as_ptr(), 2, order.as_ptr(), p),
            fmi2CancelStep(c),
            fmi2GetDirectionalDerivative(c, null, 3, null, 3, std::ptr::null(), null_mut()),
        );
        self.call(name, inst, &[ERROR], f);
    }
}
