//! `PidController.fmu`: the shared controller shell ([`fmu_glue::controller`]) over
//! [`ftc_core::Pid`]. No formula lives here; the variables are the registry's.
//!
//! Timing as `FtcController`: inputs sampled at the start of `fmi2DoStep(t, h)`, outputs
//! after the step computed from them; a step is split into n = max(1, ceil(h/sample_time))
//! updates of h/n ([`fmu_glue::substeps`]). The law has no sample time of its own, so the
//! shell holds the parameter `sample_time` (registry `PID_SAMPLE_TIME`).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

use fmu_glue::controller::{self as c, Controller, ControllerFmu};
use fmu_glue::ports::Value;
use ftc_core::registry::{self, ports, Spec};
use ftc_core::{Pid, PidParams};

/// The PID baseline's part of the shell.
pub struct PidShell;

pub type PidController = Controller<PidShell>;

impl ControllerFmu for PidShell {
    type Law = Pid;
    const MODEL_NAME: &'static str = "PidController";
    const DESCRIPTION: &'static str = "PX4-style cascaded attitude controller: attitude P to a \
        body-rate setpoint with the reference rate fed forward, rate PID with the derivative on \
        the filtered measurement, integrator anti-windup and output limited to the moment limits";
    const INTERFACE: &'static ports::Interface = &ports::PID;
    const PARAMS: &'static [registry::Param<PidParams>] = &registry::PID;
    const SHELL_SAMPLE_TIME: Option<&'static Spec> = Some(&registry::PID_SAMPLE_TIME);

    fn diagnostic(port: &str, i: usize) -> Option<Value<PidController>> {
        match port {
            "rate_setpoint" => c::real::<Self>(move |s| s.rate_setpoint[i]),
            "integrator" => c::real::<Self>(move |s| s.integrator[i]),
            "rejected_updates" => c::rejected_updates::<Self>(),
            _ => None,
        }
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
fmu_glue::model_tests!(PidController, registry::PID);
