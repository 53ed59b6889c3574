//! `AttitudeReference.fmu`: parameters → [`ftc_core::ReferenceProfile`]. No formula lives
//! here: the outputs after `fmi2DoStep(t, h)` are `ReferenceProfile::at(t + h)`.
//!
//! Each axis is one [`Signal`]: `<axis>_kind` picks constant / steps / ramp / sine, and
//! `<axis>_initial` is its constant value, initial value, ramp start value or sine offset.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]
// Variable tables index per-axis name arrays and fields together; indices read best.
#![allow(clippy::needless_range_loop, clippy::too_many_arguments, clippy::type_complexity)]

use fmu_glue::ports::Value;
use fmu_glue::{EnumType, Model, ModelError, StateReader, StateWriter, Var};
use ftc_core::reference::StepList;
use ftc_core::registry::{ports, signal, Spec};
use ftc_core::{ReferenceProfile, Signal};

/// Switch points per axis exposed as parameters.
pub const STEPS: usize = 4;

/// The parameters of one axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// 1 constant, 2 steps, 3 ramp, 4 sine.
    pub kind: i32,
    pub initial: f64,
    pub step_count: i32,
    pub step_time: [f64; STEPS],
    pub step_value: [f64; STEPS],
    pub ramp_start: f64,
    pub ramp_slope: f64,
    pub sine_amplitude: f64,
    pub sine_frequency: f64,
    pub sine_phase: f64,
}

impl Axis {
    /// The parameters that represent `s` (defaults come from the core's profile).
    fn from_signal(s: &Signal) -> Axis {
        let mut a = Axis {
            kind: 1,
            initial: 0.0,
            step_count: 0,
            step_time: [0.0; STEPS],
            step_value: [0.0; STEPS],
            ramp_start: 0.0,
            ramp_slope: 0.0,
            sine_amplitude: 0.0,
            sine_frequency: 0.0,
            sine_phase: 0.0,
        };
        match *s {
            Signal::Constant { value } => a.initial = value,
            Signal::Steps { initial, ref steps } => {
                a.kind = 2;
                a.initial = initial;
                for (k, (t, v)) in steps.as_slice().iter().take(STEPS).enumerate() {
                    a.step_time[k] = *t;
                    a.step_value[k] = *v;
                    a.step_count = k as i32 + 1;
                }
            }
            Signal::Ramp { initial, start, slope } => {
                a.kind = 3;
                a.initial = initial;
                a.ramp_start = start;
                a.ramp_slope = slope;
            }
            Signal::Sine { offset, amplitude, frequency, phase } => {
                a.kind = 4;
                a.initial = offset;
                a.sine_amplitude = amplitude;
                a.sine_frequency = frequency;
                a.sine_phase = phase;
            }
        }
        a
    }

    fn to_signal(self) -> Signal {
        match self.kind {
            2 => {
                let n = (self.step_count.clamp(0, STEPS as i32)) as usize;
                let pts: Vec<(f64, f64)> =
                    (0..n).map(|k| (self.step_time[k], self.step_value[k])).collect();
                match StepList::from_slice(&pts) {
                    Some(steps) => Signal::Steps { initial: self.initial, steps },
                    None => Signal::Constant { value: self.initial },
                }
            }
            3 => Signal::Ramp {
                initial: self.initial,
                start: self.ramp_start,
                slope: self.ramp_slope,
            },
            4 => Signal::Sine {
                offset: self.initial,
                amplitude: self.sine_amplitude,
                frequency: self.sine_frequency,
                phase: self.sine_phase,
            },
            _ => Signal::Constant { value: self.initial },
        }
    }
}

pub struct AttitudeReference {
    pub axes: [Axis; 3],
    pub profile: ReferenceProfile,
    pub time: f64,
}

pub static SIGNAL_KIND: EnumType = EnumType {
    name: "SignalKind",
    description: "Shape of one axis of the commanded attitude",
    items: &[
        ("constant", "γc = initial"),
        (
            "steps",
            "γc = initial, then step_value_k from step_time_k \
             (k = 1..step_count, times increasing)",
        ),
        ("ramp", "γc = initial + ramp_slope·(t - ramp_start) for t ≥ ramp_start"),
        ("sine", "γc = initial + sine_amplitude·sin(sine_frequency·t + sine_phase)"),
    ],
};

const ANG: [&str; 3] = ports::ATTITUDE;

type M = AttitudeReference;

/// One Real parameter of an axis; unit and range from the registry's signal field `spec`.
fn real(
    v: &mut Vec<Var<M>>,
    axis: usize,
    field: &str,
    desc: &str,
    spec: &Spec,
    get: fn(&Axis) -> f64,
    set: fn(&mut Axis, f64),
) {
    v.push(
        Var::param(
            &format!("{}_{field}", ANG[axis]),
            spec.unit,
            desc,
            (
                Box::new(move |m: &M| get(&m.axes[axis])),
                Box::new(move |m: &mut M, x| set(&mut m.axes[axis], x)),
            ),
        )
        .range(Some(spec.range), signal::AXES[axis]),
    );
}

/// The parameters output element `i` depends on: the attitude on every field of its axis,
/// the rate on those that shape a slope (a step's rate is 0).
fn depends(attitude: bool, i: usize) -> Vec<String> {
    let mut fields = vec!["kind", "initial", "step_count"];
    if !attitude {
        fields = vec!["kind"];
    }
    fields.extend(["ramp_start", "ramp_slope", "sine_amplitude", "sine_frequency", "sine_phase"]);
    let mut names: Vec<String> = fields.iter().map(|f| format!("{}_{f}", ANG[i])).collect();
    if attitude {
        for k in 1..=STEPS {
            names.push(format!("{}_step_time_{k}", ANG[i]));
            names.push(format!("{}_step_value_{k}", ANG[i]));
        }
    }
    names
}

impl Model for AttitudeReference {
    const MODEL_NAME: &'static str = "AttitudeReference";
    const DESCRIPTION: &'static str = "Commanded attitude γc(t) and its rate γ̇c(t); default: \
        the profile of Section 6 of Yang et al., Drones 2023, 7, 107";

    fn new() -> Result<Self, String> {
        let p = ReferenceProfile::paper();
        Ok(AttitudeReference {
            axes: [
                Axis::from_signal(&p.roll),
                Axis::from_signal(&p.pitch),
                Axis::from_signal(&p.yaw),
            ],
            profile: p,
            time: 0.0,
        })
    }

    fn variables() -> Vec<Var<M>> {
        let mut v: Vec<Var<M>> = Vec::new();
        for p in ports::REFERENCE_FMU.outputs() {
            for i in 0..p.elements.len() {
                let value: Value<M> = if p.name == "reference" {
                    Value::Real(Box::new(move |m: &M| m.profile.at(m.time).attitude[i]))
                } else {
                    Value::Real(Box::new(move |m: &M| m.profile.at(m.time).rate[i]))
                };
                v.push(fmu_glue::ports::output(p, i, value, &depends(p.name == "reference", i)));
            }
        }
        for i in 0..3 {
            let a = ANG[i];
            v.push(
                Var::param_enum(
                    &format!("{a}_kind"),
                    &format!("Shape of the commanded {a}: 1 constant, 2 steps, 3 ramp, 4 sine."),
                    &SIGNAL_KIND,
                    (
                        Box::new(move |m: &M| m.axes[i].kind),
                        Box::new(move |m: &mut M, x| m.axes[i].kind = x),
                    ),
                )
                .core(signal::AXES[i]),
            );
            real(
                &mut v,
                i,
                "initial",
                &format!(
                    "Constant value, initial value (steps, ramp) or offset (sine) of the \
                     commanded {a}."
                ),
                &signal::LEVEL,
                |x| x.initial,
                |x, y| x.initial = y,
            );
            v.push(
                Var::param_int(
                    &format!("{a}_step_count"),
                    &format!("Number of switch points used for the {a} steps (kind = steps)."),
                    0,
                    STEPS as i32,
                    (
                        Box::new(move |m: &M| m.axes[i].step_count),
                        Box::new(move |m: &mut M, x| m.axes[i].step_count = x),
                    ),
                )
                .core(signal::AXES[i]),
            );
            for k in 0..STEPS {
                let (get_t, set_t, get_v, set_v): (
                    fn(&Axis) -> f64,
                    fn(&mut Axis, f64),
                    fn(&Axis) -> f64,
                    fn(&mut Axis, f64),
                ) = match k {
                    0 => (
                        |x| x.step_time[0],
                        |x, y| x.step_time[0] = y,
                        |x| x.step_value[0],
                        |x, y| x.step_value[0] = y,
                    ),
                    1 => (
                        |x| x.step_time[1],
                        |x, y| x.step_time[1] = y,
                        |x| x.step_value[1],
                        |x, y| x.step_value[1] = y,
                    ),
                    2 => (
                        |x| x.step_time[2],
                        |x, y| x.step_time[2] = y,
                        |x| x.step_value[2],
                        |x, y| x.step_value[2] = y,
                    ),
                    _ => (
                        |x| x.step_time[3],
                        |x, y| x.step_time[3] = y,
                        |x| x.step_value[3],
                        |x, y| x.step_value[3] = y,
                    ),
                };
                real(
                    &mut v,
                    i,
                    &format!("step_time_{}", k + 1),
                    &format!(
                        "Time of switch point {} of the {a} steps (times must increase).",
                        k + 1
                    ),
                    &signal::STEP_TIME,
                    get_t,
                    set_t,
                );
                real(
                    &mut v,
                    i,
                    &format!("step_value_{}", k + 1),
                    &format!("Commanded {a} from switch point {} on.", k + 1),
                    &signal::STEP_VALUE,
                    get_v,
                    set_v,
                );
            }
            real(
                &mut v,
                i,
                "ramp_start",
                &format!("Start time of the {a} ramp."),
                &signal::RAMP_START,
                |x| x.ramp_start,
                |x, y| x.ramp_start = y,
            );
            real(
                &mut v,
                i,
                "ramp_slope",
                &format!("Slope of the {a} ramp."),
                &signal::RAMP_SLOPE,
                |x| x.ramp_slope,
                |x, y| x.ramp_slope = y,
            );
            real(
                &mut v,
                i,
                "sine_amplitude",
                &format!("Amplitude of the {a} sine."),
                &signal::SINE_AMPLITUDE,
                |x| x.sine_amplitude,
                |x, y| x.sine_amplitude = y,
            );
            real(
                &mut v,
                i,
                "sine_frequency",
                &format!("Angular frequency of the {a} sine."),
                &signal::SINE_FREQUENCY,
                |x| x.sine_frequency,
                |x, y| x.sine_frequency = y,
            );
            real(
                &mut v,
                i,
                "sine_phase",
                &format!("Phase of the {a} sine."),
                &signal::SINE_PHASE,
                |x| x.sine_phase,
                |x, y| x.sine_phase = y,
            );
        }
        v
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        let p = ReferenceProfile {
            roll: self.axes[0].to_signal(),
            pitch: self.axes[1].to_signal(),
            yaw: self.axes[2].to_signal(),
        };
        p.validate()?;
        self.profile = p;
        self.time = start_time;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        self.time = t + h;
        Ok(())
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.f64(self.time);
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String> {
        self.time = r.f64()?;
        Ok(())
    }

    fn documentation() -> String {
        "<h2>Timing</h2><p>A source: after <code>fmi2DoStep(t, h)</code> the outputs are \
         γc(t + h) and γ̇c(t + h); after initialization they are γc(startTime). A master must \
         read them before stepping this FMU (step it last). The default is the paper's Section 6 \
         profile: roll 0 before 1 s, 0.087 rad on 1–8 s, 0.02 rad on 8–20 s, 0.05 rad after \
         20 s; pitch 0; yaw 0.035 rad.</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::AttitudeReference);
fmu_glue::export_fmi3!(crate::AttitudeReference);

fmu_glue::model_tests!(AttitudeReference);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_papers_profile() {
        let mut m = AttitudeReference::new().unwrap();
        m.initialize(0.0).unwrap();
        assert_eq!(m.profile, ReferenceProfile::paper());
    }
}
