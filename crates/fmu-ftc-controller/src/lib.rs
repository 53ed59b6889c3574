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

use fmu_glue::{probe_range, rw, EnumType, Model, StateReader, StateWriter, Var};
use ftc_core::ftc::FtcState;
use ftc_core::ftc::Law;
use ftc_core::{Ftc, FtcParams, Measurement, PenaltyMode, Reference};

pub struct FtcController {
    pub params: FtcParams,
    /// roll, pitch, yaw, p, q, r
    pub meas: [f64; 6],
    /// roll_ref, pitch_ref, yaw_ref, roll_ref_rate, pitch_ref_rate, yaw_ref_rate
    pub reference: [f64; 6],
    pub ctrl: Box<Ftc>,
    pub out: [f64; 3],
}

pub static PENALTY: EnumType = EnumType {
    name: "PenaltyMode",
    description: "Direction of the penalty term of eq. (28)",
    items: &[
        ("as_printed", "As printed: -lΓ Γ̂ (pᵀκ̂c) on every axis"),
        ("signed", "Ours: -lΓ sign(z1i) Γ̂i (pᵀκ̂c), back toward the inside"),
    ],
};

pub static LAW: EnumType = EnumType {
    name: "Law",
    description: "Which control law",
    items: &[
        ("paper", "The paper's law, eqs. (17)-(43), as printed"),
        ("hardened", "The paper's structure with the engineering repairs (docs/paper-map.md)"),
    ],
};

const AX: [&str; 3] = ["x", "y", "z"];
const ANG: [&str; 3] = ["roll", "pitch", "yaw"];
const RATE: [&str; 3] = ["p", "q", "r"];

fn range(core: &str, poison: impl FnOnce(&mut FtcParams)) -> Option<ftc_core::Range> {
    probe_range(core, poison, FtcParams::validate)
}

impl Model for FtcController {
    const MODEL_NAME: &'static str = "FtcController";
    const DESCRIPTION: &'static str = "Adaptive fault-tolerant quadrotor attitude controller (critic-actor RBF networks, Nussbaum gains, adaptive bound), Yang et al., Drones 2023, 7, 107, eqs. (17)-(43)";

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
                        "κ(z1{}) of eq. (18): true while z1{}² > c_κ{} (state constraint violated)",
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
        // ---- parameters
        for i in 0..3 {
            let core = ["k1[0]", "k1[1]", "k1[2]"][i];
            v.push(Var::param(&format!("k1_{}", AX[i]), "1/s", &format!("k1 (diagonal entry {}), attitude gain of the virtual control, eq. (28). Paper: 1.23.", i + 1), (Box::new(move |m: &M| m.params.k1[i]), Box::new(move |m: &mut M, x| m.params.k1[i] = x))).range(range(core, |p| p.k1[i] = f64::NAN), core));
        }
        macro_rules! scalar {
            ($name:literal, $unit:literal, $desc:literal, $($f:tt)+) => {
                v.push(Var::param($name, $unit, $desc, rw!(M, params.$($f)+)).range(range($name, |p| p.$($f)+ = f64::NAN), $name));
            };
        }
        scalar!("ka", "1/s", "k_a, rate-error gain in ω_a, eq. (41). Paper: 1.23.", ka);
        scalar!("kn", "", "k_N, Nussbaum adaptation gain, eq. (41). Paper: 0.8.", kn);
        scalar!("eta", "", "η, adaptation rate of ĥ, eq. (41). Paper: 0.5.", eta);
        scalar!("h_leakage", "", "l_ĥ, leakage of ĥ, eq. (41). Paper silent; ours.", h_leakage);
        scalar!(
            "k_vartheta",
            "",
            "k_ϑ in ϑ = k_ϑ/(1 + ‖𝔖‖∞), eq. (41). Paper silent; ours.",
            k_vartheta
        );
        scalar!("ell_gamma", "", "lΓ, penalty gain, eq. (28). Paper: 0.15.", ell_gamma);
        for i in 0..3 {
            let core = ["c_kappa[0]", "c_kappa[1]", "c_kappa[2]"][i];
            v.push(
                Var::param(
                    &format!("c_kappa_{}", AX[i]),
                    "",
                    &format!(
                        "c_κ{}, reward threshold on z1{}², eq. (18). Paper: 0.23.",
                        i + 1,
                        i + 1
                    ),
                    (
                        Box::new(move |m: &M| m.params.c_kappa[i]),
                        Box::new(move |m: &mut M, x| m.params.c_kappa[i] = x),
                    ),
                )
                .range(range(core, |p| p.c_kappa[i] = f64::NAN), core),
            );
        }
        for i in 0..3 {
            let core = ["kb[0]", "kb[1]", "kb[2]"][i];
            v.push(Var::param(&format!("kb_{}", AX[i]), "rad", &format!("k_b{} in z1{} = γ{}/k_b{}; the boundary is |γ{}| < k_b{}·√c_κ{}. Paper silent; ours.", i + 1, i + 1, i + 1, i + 1, i + 1, i + 1, i + 1), (Box::new(move |m: &M| m.params.kb[i]), Box::new(move |m: &mut M, x| m.params.kb[i] = x))).range(range(core, |p| p.kb[i] = f64::NAN), core));
        }
        scalar!("discount", "", "λ, discount factor, eq. (17). Paper: 0.97.", discount);
        scalar!("interval", "s", "T, integral reinforcement interval, eq. (17); T/sample_time must lie in [1, 1024]. Paper silent; ours.", interval);
        scalar!("critic_rate", "", "Λc, critic learning rate, eq. (25). Paper: 0.75.", critic_rate);
        scalar!(
            "critic_leakage",
            "",
            "lc, critic leakage, eq. (25). Paper silent; ours.",
            critic_leakage
        );
        scalar!("eta_kappa", "", "η_κ, rate of κ̂c, eq. (25). Paper: 0.75.", eta_kappa);
        scalar!("kappa_leakage", "", "l_κ, rate at which κ̂c tracks the measured interval cost, eq. (25). Paper silent; ours.", kappa_leakage);
        scalar!("actor_rate", "", "Λa, actor learning rate, eq. (43). Paper: 0.82.", actor_rate);
        scalar!(
            "actor_leakage",
            "",
            "Actor leakage, written k_a in eq. (43). Paper: 1.23.",
            actor_leakage
        );
        for (layer, sym, eq) in [("critic_rbf", "Hc", "(21)"), ("actor_rbf", "φa", "(38)")] {
            for j in 0..7 {
                let cc = format!("{layer}.centres");
                let cw = format!("{layer}.widths");
                let critic = layer == "critic_rbf";
                let rc = range(&cc, |p| {
                    if critic {
                        p.critic_rbf.centres[j] = f64::NAN
                    } else {
                        p.actor_rbf.centres[j] = f64::NAN
                    }
                });
                let rwd = range(&cw, |p| {
                    if critic {
                        p.critic_rbf.widths[j] = f64::NAN
                    } else {
                        p.actor_rbf.widths[j] = f64::NAN
                    }
                });
                v.push(
                    Var::param(&format!("{layer}_centre_{}", j + 1), "", &format!("Centre c{} of node {} of {sym}, eq. {eq} (repeated on the 3 inputs). Paper: -1.5…1.5.", j + 1, j + 1), (
                        Box::new(move |m: &M| if critic { m.params.critic_rbf.centres[j] } else { m.params.actor_rbf.centres[j] }),
                        Box::new(move |m: &mut M, x| if critic { m.params.critic_rbf.centres[j] = x } else { m.params.actor_rbf.centres[j] = x }),
                    ))
                    .range(rc, &cc),
                );
                v.push(
                    Var::param(&format!("{layer}_width_{}", j + 1), "", &format!("Width b{} of node {} of {sym}, exp(-‖x - c‖²/b²), eq. {eq}. Paper: 10.", j + 1, j + 1), (
                        Box::new(move |m: &M| if critic { m.params.critic_rbf.widths[j] } else { m.params.actor_rbf.widths[j] }),
                        Box::new(move |m: &mut M, x| if critic { m.params.critic_rbf.widths[j] = x } else { m.params.actor_rbf.widths[j] = x }),
                    ))
                    .range(rwd, &cw),
                );
            }
        }
        scalar!(
            "filter_time_constant",
            "s",
            "τf, time constant of the command filter that gives ω̇c. Ours.",
            filter_time_constant
        );
        scalar!(
            "chi_max",
            "",
            "χ_max, projection bound that keeps χ and N(χ) finite. Ours.",
            chi_max
        );
        for i in 0..3 {
            let core = ["chi_initial[0]", "chi_initial[1]", "chi_initial[2]"][i];
            v.push(
                Var::param(
                    &format!("chi_initial_{}", AX[i]),
                    "",
                    &format!("χ{}(0); Lemma 1 requires 0. Must lie in [-chi_max, chi_max].", i + 1),
                    (
                        Box::new(move |m: &M| m.params.chi_initial[i]),
                        Box::new(move |m: &mut M, x| m.params.chi_initial[i] = x),
                    ),
                )
                .range(range(core, |p| p.chi_initial[i] = f64::NAN), core),
            );
        }
        scalar!("h_initial", "", "ĥ(0).", h_initial);
        scalar!("sample_time", "s", "Controller sample time h. A communication step is split into n = ceil(step/h) updates of step/n; the critic delay line holds T/(step/n) samples.", sample_time);
        v.push(Var::param_bool("constraint_enabled", "State-constraint mechanism (critic and penalty) on. false = Case 2's unconstrained control group.", rw!(M, params.constraint_enabled)).core("constraint_enabled"));
        v.push(
            Var::param_enum(
                "penalty",
                "Direction of the penalty term of eq. (28): 1 = as printed, 2 = signed (ours).",
                &PENALTY,
                (
                    Box::new(|m: &M| match m.params.penalty {
                        PenaltyMode::AsPrinted => 1,
                        PenaltyMode::Signed => 2,
                    }),
                    Box::new(|m: &mut M, x| {
                        m.params.penalty =
                            if x == 2 { PenaltyMode::Signed } else { PenaltyMode::AsPrinted }
                    }),
                ),
            )
            .core("penalty"),
        );
        for i in 0..3 {
            let core = ["moment_limit[0]", "moment_limit[1]", "moment_limit[2]"][i];
            v.push(
                Var::param(
                    &format!("moment_limit_{}", AX[i]),
                    "N.m",
                    &format!("|M{}| never exceeds this, in both laws. Default 1e12 (no practical limit).", AX[i]),
                    (
                        Box::new(move |m: &M| m.params.moment_limit[i]),
                        Box::new(move |m: &mut M, x| m.params.moment_limit[i] = x),
                    ),
                )
                .range(range(core, |p| p.moment_limit[i] = f64::NAN), core),
            );
        }
        for i in 0..3 {
            let core = ["nominal_inertia[0]", "nominal_inertia[1]", "nominal_inertia[2]"][i];
            v.push(
                Var::param(
                    &format!("nominal_inertia_{}", AX[i]),
                    "kg.m2",
                    &format!(
                        "Nominal principal inertia J0{} from which the hardened law's gains scale.",
                        i + 1
                    ),
                    (
                        Box::new(move |m: &M| m.params.nominal_inertia[i]),
                        Box::new(move |m: &mut M, x| m.params.nominal_inertia[i] = x),
                    ),
                )
                .range(range(core, |p| p.nominal_inertia[i] = f64::NAN), core),
            );
        }
        v.push(
            Var::param_enum(
                "law",
                "Control law: 1 = paper (default), 2 = hardened.",
                &LAW,
                (
                    Box::new(|m: &M| match m.params.law {
                        Law::Paper => 1,
                        Law::Hardened => 2,
                    }),
                    Box::new(|m: &mut M, x| {
                        m.params.law = if x == 2 { Law::Hardened } else { Law::Paper }
                    }),
                ),
            )
            .core("law"),
        );
        v
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        *self.ctrl = Ftc::new(self.params).map_err(|e| e.to_string())?;
        self.out = [0.0; 3];
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), String> {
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
            let tau = self.ctrl.update(&meas, &r, dt).map_err(|e| e.to_string())?;
            self.out = tau.to_array();
        }
        Ok(())
    }

    fn save_state(&self, w: &mut StateWriter) {
        let s = self.ctrl.state();
        w.f64s(s.critic_weights.iter());
        w.f64s(s.actor_weights.iter());
        w.f64s(s.kappa_hat.iter());
        w.f64s(s.chi.iter());
        w.f64(s.h_hat);
        w.f64s(s.filtered_omega_c.iter());
        w.f64s(s.interval_cost.iter());
        for f in s.history_features.iter() {
            w.f64s(f.iter());
        }
        for r in s.history_reward.iter() {
            w.f64s(r.iter());
        }
        w.u64(s.head as u64);
        w.u64(s.samples);
        w.u64(s.delay as u64);
        w.f64(s.critic_dt);
        w.f64s(s.last_output.iter());
        let st = &s.status;
        for a in [
            &st.nussbaum_state,
            &st.nussbaum_gain,
            &st.gamma_hat,
            &st.kappa_hat,
            &st.interval_cost,
            &st.td_error,
            &st.z2,
            &st.z3,
            &st.omega_c,
            &st.omega_c_dot,
            &st.penalty,
            &st.actor_output,
            &st.omega_a,
        ] {
            w.f64s(a.iter());
        }
        w.f64(st.bound_estimate);
        w.f64(st.critic_interval);
        w.f64(st.constraint_measure);
        w.f64(st.psi);
        w.f64(st.vartheta);
        w.bools(&st.violation);
        w.bool(st.kinematics_guard);
        w.bool(st.chi_clamped);
        w.u32(st.rejected_updates);
        w.u32(st.rejected_inputs);
        w.f64s(self.out.iter());
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String> {
        let mut s: FtcState = self.ctrl.state();
        r.f64s(s.critic_weights.iter_mut())?;
        r.f64s(s.actor_weights.iter_mut())?;
        r.f64s(s.kappa_hat.iter_mut())?;
        r.f64s(s.chi.iter_mut())?;
        s.h_hat = r.f64()?;
        r.f64s(s.filtered_omega_c.iter_mut())?;
        r.f64s(s.interval_cost.iter_mut())?;
        for f in s.history_features.iter_mut() {
            r.f64s(f.iter_mut())?;
        }
        for x in s.history_reward.iter_mut() {
            r.f64s(x.iter_mut())?;
        }
        s.head = r.u64()? as usize;
        s.samples = r.u64()?;
        s.delay = r.u64()? as usize;
        s.critic_dt = r.f64()?;
        r.f64s(s.last_output.iter_mut())?;
        let st = &mut s.status;
        for a in [
            &mut st.nussbaum_state,
            &mut st.nussbaum_gain,
            &mut st.gamma_hat,
            &mut st.kappa_hat,
            &mut st.interval_cost,
            &mut st.td_error,
            &mut st.z2,
            &mut st.z3,
            &mut st.omega_c,
            &mut st.omega_c_dot,
            &mut st.penalty,
            &mut st.actor_output,
            &mut st.omega_a,
        ] {
            r.f64s(a.iter_mut())?;
        }
        st.bound_estimate = r.f64()?;
        st.critic_interval = r.f64()?;
        st.constraint_measure = r.f64()?;
        st.psi = r.f64()?;
        st.vartheta = r.f64()?;
        r.bools(&mut st.violation)?;
        st.kinematics_guard = r.bool()?;
        st.chi_clamped = r.bool()?;
        st.rejected_updates = r.u32()?;
        st.rejected_inputs = r.u32()?;
        r.f64s(self.out.iter_mut())?;
        self.ctrl.set_state(&s);
        Ok(())
    }

    fn documentation() -> String {
        "<h2>Timing</h2><p>The controller samples its inputs at the start of each <code>fmi2DoStep(t, h)</code>; \
         after the step its outputs <code>Mx My Mz</code> are the moments computed from those samples (sample and hold). \
         A Gauss–Seidel master that steps the controller, then the plant, then the reference reproduces the native closed loop \
         (<code>ftc simulate</code>) exactly. The internal sample time is the parameter <code>sample_time</code> (default 1 ms); \
         a communication step h is split into n = max(1, ceil(h/sample_time)) controller updates of h/n with the inputs held, \
         so variable communication steps are allowed. The critic's interval T spans round(T n/h) updates of h/n; a step that \
         changes that count restarts the critic's history.</p>\
         <p>Non-finite inputs are refused by fmi2SetReal (fmi2Error, value kept). Parameters are checked against their ranges \
         when set and as a whole at fmi2ExitInitializationMode, with a message naming the parameter and its allowed range.</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::FtcController);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn defaults_valid_and_every_range_probe_matches() {
        assert!(Ftc::new(FtcParams::default()).is_ok());
        fmu_glue::xml::check_table::<FtcController>().unwrap();
        for v in FtcController::variables() {
            if let (fmu_glue::Kind::Real { range, .. }, fmu_glue::Causality::Parameter) =
                (&v.kind, v.causality)
            {
                assert!(range.is_some(), "no range probed for `{}`", v.name);
            }
        }
    }

    #[test]
    fn checked_in_model_description_has_not_drifted() {
        if let Err(e) = fmu_glue::xml::check_no_drift::<FtcController>(env!("CARGO_MANIFEST_DIR")) {
            panic!("{e}");
        }
    }
}
