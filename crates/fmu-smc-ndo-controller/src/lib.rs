//! `SmcNdoController.fmu`: value references → [`ftc_core::SmcNdo`] fields. No formula lives here.
//!
//! Timing as `FtcController`: inputs sampled at the start of `fmi2DoStep(t, h)`, outputs
//! after the step computed from them; a step is split into n = max(1, ceil(h/sample_time))
//! updates of h/n ([`fmu_glue::substeps`]).
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]
// Variable tables index per-axis name arrays and fields together; indices read best.
#![allow(clippy::needless_range_loop, clippy::too_many_arguments, clippy::type_complexity)]

use fmu_glue::{probe_range, rw, Model, Range, StateReader, StateWriter, Var};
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
/// Allowed controller sample time (s).
pub const SAMPLE_TIME_RANGE: Range = Range::left_open(0.0, 1.0);

fn range(core: &str, poison: impl FnOnce(&mut SmcNdoParams)) -> Option<Range> {
    probe_range(core, poison, SmcNdoParams::validate)
}

type M = SmcNdoController;

macro_rules! vec3 {
    ($v:ident, $prefix:literal, $suffix:expr, $unit:literal, $desc:literal, $($f:tt)+) => {
        for i in 0..3 {
            let core: String = format!("{}[{i}]", stringify!($($f)+).replace(' ', ""));
            let r = range(&core, |p| p.$($f)+[i] = f64::NAN);
            $v.push(Var::param(&format!("{}_{}", $prefix, $suffix[i]), $unit, &format!($desc, i + 1), (Box::new(move |m: &M| m.params.$($f)+[i]), Box::new(move |m: &mut M, x| m.params.$($f)+[i] = x))).range(r, &core));
        }
    };
}
macro_rules! scalar {
    ($v:ident, $name:literal, $unit:literal, $desc:literal, $($f:tt)+) => {
        let core: String = stringify!($($f)+).replace(' ', "");
        $v.push(Var::param($name, $unit, $desc, rw!(M, params.$($f)+)).range(range(&core, |p| p.$($f)+ = f64::NAN), &core));
    };
}

impl Model for SmcNdoController {
    const MODEL_NAME: &'static str = "SmcNdoController";
    const DESCRIPTION: &'static str = "Sliding-mode attitude controller with a nonlinear disturbance observer on the nominal inertia: the Case 2 baseline of Yang et al., Drones 2023, 7, 107";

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
        vec3!(
            v,
            "surface_slope",
            AX,
            "1/s",
            "c_s{}, sliding-surface slope on the attitude error.",
            surface_slope
        );
        vec3!(v, "reaching_gain", AX, "1/s", "K{}, linear reaching gain on s.", reaching_gain);
        vec3!(
            v,
            "switching_gain",
            AX,
            "rad/s2",
            "k_sw{}, switching gain of the boundary-layer term.",
            switching_gain
        );
        scalar!(
            v,
            "boundary_layer",
            "rad/s",
            "φ, boundary-layer width of tanh(s/φ).",
            boundary_layer
        );
        scalar!(
            v,
            "observer_gain",
            "1/s",
            "L, observer gain (bandwidth) of the disturbance observer.",
            observer_gain
        );
        vec3!(
            v,
            "inertia",
            ["xx", "yy", "zz"],
            "kg.m2",
            "Nominal inertia J* the law and observer use, diagonal entry {}.",
            inertia
        );
        vec3!(
            v,
            "inertia",
            ["xy", "xz", "yz"],
            "kg.m2",
            "Nominal inertia J*, product of inertia {} (J12, J13, J23).",
            inertia_products
        );
        scalar!(
            v,
            "filter_time_constant",
            "s",
            "Time constant of the command filter that gives ω̇r (same filter as the FTC).",
            filter_time_constant
        );
        v.push(Var::param("sample_time", "s", "Controller sample time: a communication step is split into ceil(step/sample_time) updates.", rw!(M, sample_time)).range(Some(SAMPLE_TIME_RANGE), "sample_time"));
        v
    }

    fn initialize(&mut self, _start_time: f64) -> Result<(), String> {
        if !SAMPLE_TIME_RANGE.contains(self.sample_time) {
            return Err(format!(
                "parameter `sample_time` = {} is not allowed: allowed range {SAMPLE_TIME_RANGE}",
                self.sample_time
            ));
        }
        self.ctrl = SmcNdo::new(self.params).map_err(|e| e.to_string())?;
        self.out = [0.0; 3];
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), String> {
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
            self.out = self.ctrl.update(&meas, &r, dt).map_err(|e| e.to_string())?.to_array();
        }
        Ok(())
    }

    fn save_state(&self, w: &mut StateWriter) {
        let s = self.ctrl.state();
        w.f64s(s.observer_state.iter());
        w.f64s(s.filtered_omega_r.iter());
        w.bool(s.started);
        w.f64s(s.last_output.iter());
        w.f64s(s.status.disturbance_estimate.iter());
        w.f64s(s.status.sliding_variable.iter());
        w.f64s(s.status.z2.iter());
        w.u32(s.status.rejected_inputs);
        w.u32(s.status.rejected_updates);
        w.f64s(self.out.iter());
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String> {
        let mut s = self.ctrl.state();
        r.f64s(s.observer_state.iter_mut())?;
        r.f64s(s.filtered_omega_r.iter_mut())?;
        s.started = r.bool()?;
        r.f64s(s.last_output.iter_mut())?;
        r.f64s(s.status.disturbance_estimate.iter_mut())?;
        r.f64s(s.status.sliding_variable.iter_mut())?;
        r.f64s(s.status.z2.iter_mut())?;
        s.status.rejected_inputs = r.u32()?;
        s.status.rejected_updates = r.u32()?;
        r.f64s(self.out.iter_mut())?;
        self.ctrl.set_state(&s);
        Ok(())
    }

    fn documentation() -> String {
        "<h2>Timing</h2><p>Sample and hold, as FtcController: inputs are sampled at the start of each <code>fmi2DoStep(t, h)</code> \
         and the outputs after the step are the moments computed from them. The internal sample time is the parameter \
         <code>sample_time</code> (default 1 ms); a step h is split into n = max(1, ceil(h/sample_time)) updates of h/n with the \
         inputs held.</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::SmcNdoController);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn table_consistent_and_every_range_probe_matches() {
        fmu_glue::xml::check_table::<SmcNdoController>().unwrap();
        for v in SmcNdoController::variables() {
            if let (fmu_glue::Kind::Real { range, .. }, fmu_glue::Causality::Parameter) =
                (&v.kind, v.causality)
            {
                assert!(range.is_some(), "no range probed for `{}`", v.name);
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
}
