//! `FtcController.fmu`: value references → [`ftc_core::Ftc`] fields. No formula lives here.
//!
//! Timing: the controller samples its inputs at the start of each `fmi2DoStep(t, h)` and
//! its outputs after the step are the moments computed from those samples (a sample-and-
//! hold controller, so a Gauss–Seidel master stepping controller then plant reproduces the
//! native closed loop exactly). A step h is split into n = max(1, ceil(h / sample_time))
//! updates of h/n with the inputs held ([`fmu_glue::substeps`]).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]
// Variable tables index per-axis name arrays and fields together; indices read best.
#![allow(clippy::needless_range_loop, clippy::too_many_arguments, clippy::type_complexity)]

use fmu_glue::{params_from, Model, ModelError, StateReader, StateWriter, Var};
use ftc_core::registry;
use ftc_core::types::RBF_NODES;
use ftc_core::{Ftc, FtcParams, Measurement, Reference};

pub struct FtcController {
    pub params: FtcParams,
    /// roll, pitch, yaw, p, q, r
    pub meas: [f64; 6],
    /// roll_ref, pitch_ref, yaw_ref, roll_ref_rate, pitch_ref_rate, yaw_ref_rate
    pub reference: [f64; 6],
    pub ctrl: Box<Ftc>,
    pub out: [f64; 3],
}

const AX: [&str; 3] = ["x", "y", "z"];
const ANG: [&str; 3] = ["roll", "pitch", "yaw"];
const RATE: [&str; 3] = ["p", "q", "r"];

impl Model for FtcController {
    const MODEL_NAME: &'static str = "FtcController";
    const DESCRIPTION: &'static str = "Adaptive fault-tolerant quadrotor attitude controller \
        (critic-actor RBF networks, Nussbaum gains, adaptive bound), Yang et al., Drones 2023, 7, \
        107, eqs. (17)-(43)";

    fn new() -> Result<Self, String> {
        let params = FtcParams::default();
        let ctrl = Box::new(Ftc::new(params).map_err(|e| e.to_string())?);
        Ok(FtcController { params, meas: [0.0; 6], reference: [0.0; 6], ctrl, out: [0.0; 3] })
    }

    fn variables() -> Vec<Var<Self>> {
        type M = FtcController;
        let mut v: Vec<Var<M>> = Vec::new();
        // ---- inputs
        for i in 0..3 {
            v.push(Var::input(
                ANG[i],
                "rad",
                &format!("Measured Euler angle γ{} ({}), eq. (1)", i + 1, ANG[i]),
                (Box::new(move |m: &M| m.meas[i]), Box::new(move |m: &mut M, x| m.meas[i] = x)),
            ));
        }
        for i in 0..3 {
            v.push(Var::input(
                RATE[i],
                "rad/s",
                &format!("Measured body rate ω{} ({}), eq. (1)", i + 1, RATE[i]),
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
                &format!("Time derivative of the commanded {}, γ̇c{} (0 for steps)", ANG[i], i + 1),
                (
                    Box::new(move |m: &M| m.reference[3 + i]),
                    Box::new(move |m: &mut M, x| m.reference[3 + i] = x),
                ),
            ));
        }
        // ---- outputs
        let none: [&str; 0] = [];
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("M{}", AX[i]),
                    "N.m",
                    &format!("Commanded body moment τ{}, eq. (41)", i + 1),
                    Box::new(move |m: &M| m.out[i]),
                )
                .depends_on(&none),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("chi_{}", AX[i]),
                    "",
                    &format!("Nussbaum state χ{}, eq. (41)", i + 1),
                    Box::new(move |m: &M| m.ctrl.status().nussbaum_state[i]),
                )
                .depends_on(&[format!("chi_initial_{}", AX[i])]),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("N_{}", AX[i]),
                    "",
                    &format!("Nussbaum gain N(χ{}), eq. (15)", i + 1),
                    Box::new(move |m: &M| m.ctrl.status().nussbaum_gain[i]),
                )
                .depends_on(&[format!("chi_initial_{}", AX[i])]),
            );
        }
        v.push(
            Var::output(
                "h_hat",
                "",
                "Adaptive bound ĥ, eq. (41)",
                Box::new(|m: &M| m.ctrl.status().bound_estimate),
            )
            .depends_on(&["h_initial"]),
        );
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("gamma_hat_{}", AX[i]),
                    "",
                    &format!("Critic output Γ̂{} = Ŵcᵀ Hc, eq. (22)", i + 1),
                    Box::new(move |m: &M| m.ctrl.status().gamma_hat[i]),
                )
                .depends_on(&none),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("kappa_hat_{}", AX[i]),
                    "",
                    &format!("κ̂c{}, estimated interval cost, eq. (25)", i + 1),
                    Box::new(move |m: &M| m.ctrl.status().kappa_hat[i]),
                )
                .depends_on(&none),
            );
        }
        v.push(
            Var::output(
                "constraint_measure",
                "",
                "z1ᵀz1 with z1 = γ/kb; the constraint set is z1i² ≤ c_κi, eq. (18)",
                Box::new(|m: &M| m.ctrl.status().constraint_measure),
            )
            .depends_on(&none),
        );
        for i in 0..3 {
            v.push(
                Var::output_bool(
                    &format!("violation_{}", AX[i]),
                    &format!(
                        "κ(z1{}) of eq. (18): true while z1{}² > c_κ{} \
                         (state constraint violated)",
                        i + 1,
                        i + 1,
                        i + 1
                    ),
                    Box::new(move |m: &M| m.ctrl.status().violation[i]),
                )
                .depends_on(&none),
            );
        }
        v.push(
            Var::output(
                "penalty_norm",
                "rad/s",
                "‖lΓ Γ̂ (pᵀκ̂c)‖, the penalty term of eq. (28)",
                Box::new(|m: &M| {
                    let p = m.ctrl.status().penalty;
                    (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()
                }),
            )
            .depends_on(&none),
        );
        v.push(
            Var::output_int(
                "rejected_updates",
                "Adaptive-state updates refused because a new value was not finite (cumulative)",
                Box::new(|m: &M| m.ctrl.status().rejected_updates.min(i32::MAX as u32) as i32),
            )
            .depends_on(&none),
        );
        // ---- parameters: the registry, with each RBF layer node by node (centre_j,
        // width_j), the order their value references were first published in.
        let mut params = params_from(&registry::FTC, |m: &M| &m.params, |m: &mut M| &mut m.params);
        for layer in ["critic_rbf_", "actor_rbf_"] {
            if let Some(at) = params.iter().position(|p| p.name.starts_with(layer)) {
                let tail = params.split_off(at + 2 * RBF_NODES);
                let widths = params.split_off(at + RBF_NODES);
                let centres = params.split_off(at);
                params.extend(centres.into_iter().zip(widths).flat_map(|(c, w)| [c, w]));
                params.extend(tail);
            }
        }
        v.extend(params);
        v
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), ModelError> {
        *self.ctrl = Ftc::new(self.params)?;
        self.out = [0.0; 3];
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        let (n, dt) = fmu_glue::substeps(h, self.params.sample_time)?;
        let meas = Measurement {
            attitude: [self.meas[0], self.meas[1], self.meas[2]],
            rates: [self.meas[3], self.meas[4], self.meas[5]],
        };
        let r = Reference {
            attitude: [self.reference[0], self.reference[1], self.reference[2]],
            rate: [self.reference[3], self.reference[4], self.reference[5]],
        };
        for _ in 0..n {
            let tau = self.ctrl.update(&meas, &r, dt)?;
            self.out = tau.to_array();
        }
        Ok(())
    }

    const CLOCKED: bool = true;
    fn clock_interval(&self) -> Option<f64> {
        Some(self.params.sample_time)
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
        "<h2>Timing</h2><p>The controller samples its inputs at the start of each \
         <code>fmi2DoStep(t, h)</code>; after the step its outputs <code>Mx My Mz</code> are the \
         moments computed from those samples (sample and hold). A Gauss–Seidel master that steps \
         the controller, then the plant, then the reference reproduces the native closed loop \
         (<code>ftc simulate</code>) exactly. The internal sample time is the parameter \
         <code>sample_time</code> (default 1 ms); a communication step h is split into \
         n = max(1, ceil(h/sample_time)) controller updates of h/n with the inputs held, so \
         variable communication steps are allowed. The critic's interval T spans round(T n/h) \
         updates of h/n; a step that changes that count restarts the critic's history.</p>\
         <p>Non-finite inputs are refused by fmi2SetReal (fmi2Error, value kept). Parameters are \
         checked against their ranges when set and as a whole at fmi2ExitInitializationMode, with \
         a message naming the parameter and its allowed range.</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::FtcController);
fmu_glue::export_fmi3!(crate::FtcController);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn defaults_valid_and_every_parameter_from_the_registry() {
        assert!(Ftc::new(FtcParams::default()).is_ok());
        fmu_glue::xml::check_table::<FtcController>().unwrap();
        let vars = FtcController::variables();
        let params: Vec<_> =
            vars.iter().filter(|v| v.settable() && v.core_name.is_some()).collect();
        let elements: usize = registry::FTC.iter().map(|e| e.len()).sum();
        assert_eq!(params.len(), elements);
        for e in &registry::FTC {
            for (flat, core) in e.spec.flat.iter().zip(e.spec.elements) {
                let v = params.iter().find(|v| v.name == *flat).unwrap();
                assert_eq!(v.core_name.as_deref(), Some(*core));
                if let fmu_glue::Kind::Real { range, unit, .. } = &v.kind {
                    assert_eq!((*range, *unit), (Some(e.spec.range), e.spec.unit), "{flat}");
                }
            }
        }
    }

    #[test]
    fn checked_in_model_description_has_not_drifted() {
        if let Err(e) = fmu_glue::xml::check_no_drift::<FtcController>(env!("CARGO_MANIFEST_DIR")) {
            panic!("{e}");
        }
    }

    #[test]
    fn checked_in_fmi3_model_description_has_not_drifted() {
        if let Err(e) = fmu_glue::xml3::check_no_drift::<FtcController>(env!("CARGO_MANIFEST_DIR"))
        {
            panic!("{e}");
        }
    }
}
