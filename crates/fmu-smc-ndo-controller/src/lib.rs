//! `SmcNdoController.fmu`: the shared controller shell ([`fmu_glue::controller`]) over
//! [`ftc_core::SmcNdo`]. No formula lives here; the variables are the registry's.
//!
//! Timing as `FtcController`: inputs sampled at the start of `fmi2DoStep(t, h)`, outputs
//! after the step computed from them; a step is split into n = max(1, ceil(h/sample_time))
//! updates of h/n ([`fmu_glue::substeps`]). The law has no sample time of its own, so the
//! shell holds the parameter `sample_time` (registry `SMC_SAMPLE_TIME`).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

use fmu_glue::controller::{self as c, Controller, ControllerFmu};
use fmu_glue::ports::Value;
use ftc_core::registry::{self, ports, Spec};
use ftc_core::{SmcNdo, SmcNdoParams};

/// The SMC+NDO baseline's part of the shell.
pub struct SmcNdoShell;

pub type SmcNdoController = Controller<SmcNdoShell>;

impl ControllerFmu for SmcNdoShell {
    type Law = SmcNdo;
    const MODEL_NAME: &'static str = "SmcNdoController";
    const DESCRIPTION: &'static str = "Sliding-mode attitude controller with a nonlinear \
        disturbance observer on the nominal inertia: the Case 2 baseline of Yang et al., Drones \
        2023, 7, 107";
    const INTERFACE: &'static ports::Interface = &ports::SMC_NDO;
    const PARAMS: &'static [registry::Param<SmcNdoParams>] = &registry::SMC_NDO;
    const SHELL_SAMPLE_TIME: Option<&'static Spec> = Some(&registry::SMC_SAMPLE_TIME);

    fn diagnostic(port: &str, i: usize) -> Option<Value<SmcNdoController>> {
        match port {
            "disturbance_estimate" => c::real::<Self>(move |s| s.disturbance_estimate[i]),
            "sliding_variable" => c::real::<Self>(move |s| s.sliding_variable[i]),
            "rejected_updates" => c::rejected_updates::<Self>(),
            _ => None,
        }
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
fmu_glue::model_tests!(SmcNdoController, registry::SMC_NDO);
