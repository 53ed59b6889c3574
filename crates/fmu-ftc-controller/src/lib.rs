//! `FtcController.fmu`: the shared controller shell ([`fmu_glue::controller`]) over
//! [`ftc_core::Ftc`]. No formula lives here; the variables are the registry's.
//!
//! Timing: the controller samples its inputs at the start of each `fmi2DoStep(t, h)` and
//! its outputs after the step are the moments computed from those samples (a sample-and-
//! hold controller, so a Gauss–Seidel master stepping controller then plant reproduces the
//! native closed loop exactly). A step h is split into n = max(1, ceil(h / sample_time))
//! updates of h/n with the inputs held ([`fmu_glue::substeps`]).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

use fmu_glue::controller::{self as c, Controller, ControllerFmu};
use fmu_glue::ports::Value;
use ftc_core::registry::{self, ports};
use ftc_core::{Ftc, FtcParams};

/// The FTC's part of the shell.
pub struct FtcShell;

pub type FtcController = Controller<FtcShell>;

const AX: [&str; 3] = ["x", "y", "z"];

impl ControllerFmu for FtcShell {
    type Law = Ftc;
    const MODEL_NAME: &'static str = "FtcController";
    const DESCRIPTION: &'static str = "Adaptive fault-tolerant quadrotor attitude controller \
        (critic-actor RBF networks, Nussbaum gains, adaptive bound), Yang et al., Drones 2023, 7, \
        107, eqs. (17)-(43)";
    const INTERFACE: &'static ports::Interface = &ports::FTC;
    const PARAMS: &'static [registry::Param<FtcParams>] = &registry::FTC;
    const INTERLEAVED: &'static [(&'static str, &'static str)] = &registry::FTC_INTERLEAVED;

    fn law_sample_time(p: &FtcParams) -> Option<f64> {
        Some(p.sample_time)
    }

    fn diagnostic(port: &str, i: usize) -> Option<Value<FtcController>> {
        match port {
            "chi" => c::real::<Self>(move |s| s.nussbaum_state[i]),
            "nussbaum_gain" => c::real::<Self>(move |s| s.nussbaum_gain[i]),
            "h_hat" => c::real::<Self>(|s| s.bound_estimate),
            "gamma_hat" => c::real::<Self>(move |s| s.gamma_hat[i]),
            "kappa_hat" => c::real::<Self>(move |s| s.kappa_hat[i]),
            "constraint_measure" => c::real::<Self>(|s| s.constraint_measure),
            "violation" => c::boolean::<Self>(move |s| s.violation[i]),
            "penalty_norm" => c::real::<Self>(|s| {
                let p = s.penalty;
                (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt()
            }),
            "rejected_updates" => c::rejected_updates::<Self>(),
            "reference_limited" => c::boolean::<Self>(move |s| s.reference_limited[i]),
            _ => None,
        }
    }

    fn depends(port: &str, i: usize) -> Vec<String> {
        match port {
            "chi" | "nussbaum_gain" => vec![format!("chi_initial_{}", AX[i])],
            "h_hat" => vec!["h_initial".to_string()],
            _ => Vec::new(),
        }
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
fmu_glue::model_tests!(FtcController, registry::FTC);
