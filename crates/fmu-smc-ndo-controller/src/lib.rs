//! `SmcNdoController.fmu`: value references → [`ftc_core::SmcNdo`] fields. No formula lives here.
//!
//! Timing as `FtcController`: inputs sampled at the start of `fmi2DoStep(t, h)`, outputs
//! after the step computed from them; a step is split into n = max(1, ceil(h/sample_time))
//! updates of h/n ([`fmu_glue::substeps`]).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]
// Variable tables index per-axis name arrays and fields together; indices read best.
#![allow(clippy::needless_range_loop, clippy::too_many_arguments, clippy::type_complexity)]

use fmu_glue::{params_from, rw, Model, ModelError, StateReader, StateWriter, Var};
use ftc_core::registry;
use ftc_core::{Measurement, Reference, SmcNdo, SmcNdoParams};

pub struct SmcNdoController {
    pub params: SmcNdoParams,
    /// Shell-level controller sample time (s): the SMC law has no sample time of its own.
    pub sample_time: f64,
    pub meas: [f64; 6],
    pub reference: [f64; 6],
    pub ctrl: SmcNdo,
    pub out: [f64; 3],
}

const AX: [&str; 3] = ["x", "y", "z"];
const ANG: [&str; 3] = ["roll", "pitch", "yaw"];
const RATE: [&str; 3] = ["p", "q", "r"];
type M = SmcNdoController;

impl Model for SmcNdoController {
    const MODEL_NAME: &'static str = "SmcNdoController";
    const DESCRIPTION: &'static str = "Sliding-mode attitude controller with a nonlinear \
        disturbance observer on the nominal inertia: the Case 2 baseline of Yang et al., Drones \
        2023, 7, 107";

    fn new() -> Result<Self, String> {
        let params = SmcNdoParams::default();
        Ok(SmcNdoController {
            params,
            sample_time: 0.001,
            meas: [0.0; 6],
            reference: [0.0; 6],
            ctrl: SmcNdo::new(params).map_err(|e| e.to_string())?,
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
                    &format!(
                        "Commanded body moment τ{} = J*(-f0 + ω̇r - K s - k_sw tanh(s/φ) - δ̂)",
                        i + 1
                    ),
                    Box::new(move |m: &M| m.out[i]),
                )
                .depends_on(&none),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("dist_est_{}", AX[i]),
                    "N.m",
                    &format!("Observer disturbance estimate J*δ̂ component {}", i + 1),
                    Box::new(move |m: &M| m.ctrl.status().disturbance_estimate[i]),
                )
                .depends_on(&none),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("sliding_{}", AX[i]),
                    "rad/s",
                    &format!("Sliding variable s{} = ω{} - ωr{}", i + 1, i + 1, i + 1),
                    Box::new(move |m: &M| m.ctrl.status().sliding_variable[i]),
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
        v.extend(params_from(&registry::SMC_NDO, |m: &M| &m.params, |m: &mut M| &mut m.params));
        let st = &registry::SMC_SAMPLE_TIME;
        v.push(
            Var::param(st.flat[0], st.unit, st.description, rw!(M, sample_time))
                .range(Some(st.range), st.elements[0]),
        );
        v
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
        let st = &registry::SMC_SAMPLE_TIME;
        st.check_value(st.elements[0], self.sample_time)?;
        self.ctrl = SmcNdo::new(self.params)?;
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
         with the inputs held.</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::SmcNdoController);
fmu_glue::export_fmi3!(crate::SmcNdoController);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn table_consistent_and_every_parameter_from_the_registry() {
        fmu_glue::xml::check_table::<SmcNdoController>().unwrap();
        let vars = SmcNdoController::variables();
        for e in &registry::SMC_NDO {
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
        if let Err(e) =
            fmu_glue::xml::check_no_drift::<SmcNdoController>(env!("CARGO_MANIFEST_DIR"))
        {
            panic!("{e}");
        }
    }

    #[test]
    fn checked_in_fmi3_model_description_has_not_drifted() {
        if let Err(e) =
            fmu_glue::xml3::check_no_drift::<SmcNdoController>(env!("CARGO_MANIFEST_DIR"))
        {
            panic!("{e}");
        }
    }
}
