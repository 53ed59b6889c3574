//! `PidController.fmu`: value references → [`ftc_core::Pid`] fields. No formula lives here.
//!
//! Timing as `FtcController`: inputs sampled at the start of `fmi2DoStep(t, h)`, outputs
//! after the step computed from them; a step is split into n = max(1, ceil(h/sample_time))
//! updates of h/n ([`fmu_glue::substeps`]).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]
// Variable tables index per-axis name arrays and fields together; indices read best.
#![allow(clippy::needless_range_loop, clippy::too_many_arguments, clippy::type_complexity)]

use fmu_glue::{params_from, rw, Model, ModelError, StateReader, StateWriter, Var};
use ftc_core::registry;
use ftc_core::{Measurement, Pid, PidParams, Reference};

pub struct PidController {
    pub params: PidParams,
    /// Shell-level controller sample time (s): the PID law has no sample time of its own.
    pub sample_time: f64,
    pub meas: [f64; 6],
    pub reference: [f64; 6],
    pub ctrl: Pid,
    pub out: [f64; 3],
}

const AX: [&str; 3] = ["x", "y", "z"];
const ANG: [&str; 3] = ["roll", "pitch", "yaw"];
const RATE: [&str; 3] = ["p", "q", "r"];
type M = PidController;

impl Model for PidController {
    const MODEL_NAME: &'static str = "PidController";
    const DESCRIPTION: &'static str = "PX4-style cascaded attitude controller: attitude P to a \
        body-rate setpoint with the reference rate fed forward, rate PID with the derivative on \
        the filtered measurement, integrator anti-windup and output limited to the moment limits";

    fn new() -> Result<Self, String> {
        let params = PidParams::default();
        Ok(PidController {
            params,
            sample_time: 0.001,
            meas: [0.0; 6],
            reference: [0.0; 6],
            ctrl: Pid::new(params).map_err(|e| e.to_string())?,
            out: [0.0; 3],
        })
    }

    fn variables() -> Vec<Var<M>> {
        let mut v: Vec<Var<M>> = Vec::new();
        for i in 0..3 {
            v.push(Var::input(
                ANG[i],
                "rad",
                &format!("Measured Euler angle γ{} ({})", i + 1, ANG[i]),
                (Box::new(move |m: &M| m.meas[i]), Box::new(move |m: &mut M, x| m.meas[i] = x)),
            ));
        }
        for i in 0..3 {
            v.push(Var::input(
                RATE[i],
                "rad/s",
                &format!("Measured body rate ω{} ({})", i + 1, RATE[i]),
                (
                    Box::new(move |m: &M| m.meas[3 + i]),
                    Box::new(move |m: &mut M, x| m.meas[3 + i] = x),
                ),
            ));
        }
        for i in 0..3 {
            v.push(Var::input(
                &format!("{}_ref", ANG[i]),
                "rad",
                &format!("Commanded {} γc{}", ANG[i], i + 1),
                (
                    Box::new(move |m: &M| m.reference[i]),
                    Box::new(move |m: &mut M, x| m.reference[i] = x),
                ),
            ));
        }
        for i in 0..3 {
            v.push(Var::input(
                &format!("{}_ref_rate", ANG[i]),
                "rad/s",
                &format!("Time derivative γ̇c{} of the commanded {} (0 for steps)", i + 1, ANG[i]),
                (
                    Box::new(move |m: &M| m.reference[3 + i]),
                    Box::new(move |m: &mut M, x| m.reference[3 + i] = x),
                ),
            ));
        }
        let none: [&str; 0] = [];
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("M{}", AX[i]),
                    "N.m",
                    &format!("Commanded body moment τ{} = sat(J*(K_p e_ω - K_d α̂) + ι)", i + 1),
                    Box::new(move |m: &M| m.out[i]),
                )
                .depends_on(&none),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("rate_setpoint_{}", AX[i]),
                    "rad/s",
                    &format!("Body-rate setpoint ω_sp{} of the attitude loop", i + 1),
                    Box::new(move |m: &M| m.ctrl.status().rate_setpoint[i]),
                )
                .depends_on(&none),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("integrator_{}", AX[i]),
                    "N.m",
                    &format!("Rate-loop integrator ι{} (anti-windup, clamped)", i + 1),
                    Box::new(move |m: &M| m.ctrl.status().integrator[i]),
                )
                .depends_on(&none),
            );
        }
        v.push(
            Var::output_int(
                "rejected_updates",
                "State updates refused because a new value was not finite (cumulative)",
                Box::new(|m: &M| m.ctrl.status().rejected_updates.min(i32::MAX as u32) as i32),
            )
            .depends_on(&none),
        );
        v.extend(params_from(&registry::PID, |m: &M| &m.params, |m: &mut M| &mut m.params));
        let st = &registry::PID_SAMPLE_TIME;
        v.push(
            Var::param(st.flat[0], st.unit, st.description, rw!(M, sample_time))
                .range(Some(st.range), st.elements[0]),
        );
        v
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
        let st = &registry::PID_SAMPLE_TIME;
        st.check_value(st.elements[0], self.sample_time)?;
        self.ctrl = Pid::new(self.params)?;
        self.out = [0.0; 3];
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        let (n, dt) = fmu_glue::substeps(h, self.sample_time)?;
        let meas = Measurement {
            attitude: [self.meas[0], self.meas[1], self.meas[2]],
            rates: [self.meas[3], self.meas[4], self.meas[5]],
        };
        let r = Reference {
            attitude: [self.reference[0], self.reference[1], self.reference[2]],
            rate: [self.reference[3], self.reference[4], self.reference[5]],
        };
        for _ in 0..n {
            self.out = self.ctrl.update(&meas, &r, dt)?.to_array();
        }
        Ok(())
    }

    const CLOCKED: bool = true;
    fn clock_interval(&self) -> Option<f64> {
        Some(self.sample_time)
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.save(|w| self.ctrl.save_state(w));
        w.f64s(self.out.iter());
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String> {
        self.ctrl.load_state(r)?;
        r.f64s(self.out.iter_mut())
    }

    fn documentation() -> String {
        "<h2>Timing</h2><p>Sample and hold, as FtcController: inputs are sampled at the start of \
         each <code>fmi2DoStep(t, h)</code> and the outputs after the step are the moments \
         computed from them. The internal sample time is the parameter <code>sample_time</code> \
         (default 1 ms); a step h is split into n = max(1, ceil(h/sample_time)) updates of h/n \
         with the inputs held (the derivative term then sees the held rates).</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::PidController);
fmu_glue::export_fmi3!(crate::PidController);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn table_consistent_and_every_parameter_from_the_registry() {
        fmu_glue::xml::check_table::<PidController>().unwrap();
        let vars = PidController::variables();
        for e in &registry::PID {
            for (flat, core) in e.spec.flat.iter().zip(e.spec.elements) {
                let v = vars.iter().find(|v| v.name == *flat).unwrap();
                assert_eq!(v.core_name.as_deref(), Some(*core));
                if let fmu_glue::Kind::Real { range, unit, .. } = &v.kind {
                    assert_eq!((*range, *unit), (Some(e.spec.range), e.spec.unit), "{flat}");
                }
            }
        }
    }

    #[test]
    fn checked_in_model_description_has_not_drifted() {
        if let Err(e) = fmu_glue::xml::check_no_drift::<PidController>(env!("CARGO_MANIFEST_DIR")) {
            panic!("{e}");
        }
    }

    #[test]
    fn checked_in_fmi3_model_description_has_not_drifted() {
        if let Err(e) = fmu_glue::xml3::check_no_drift::<PidController>(env!("CARGO_MANIFEST_DIR"))
        {
            panic!("{e}");
        }
    }
}
