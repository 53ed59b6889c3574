//! The fields of one axis of the reference γc(t) ([`crate::Signal`]). A signal is an enum,
//! so these entries carry no accessor; `Signal::validate` checks each variant's fields
//! against them and the AttitudeReference FMU takes its ranges and units from them.

use super::{ours, paper, Origin, Spec};
use crate::error::{ParamError, Range};

const ANGLE: Range = Range::closed(-3.2, 3.2);
const TIME: Range = Range::closed(0.0, 1e9);
/// Section 6 commands steps; the other shapes are ours.
const STEPS: Origin = paper("Section 6: the commanded steps");
const SHAPES: Origin = ours("ramps and sines beyond the paper's steps");

const fn spec(
    name: &'static str,
    symbol: &'static str,
    unit: &'static str,
    description: &'static str,
    range: Range,
    origin: Origin,
) -> Spec {
    Spec {
        name,
        elements: &[],
        flat: &[],
        symbol,
        equation: "",
        unit,
        description,
        range,
        tuning: None,
        origin,
    }
}

/// `constant.value`, `steps.initial`, `ramp.initial`, `sine.offset`: an attitude.
pub const LEVEL: Spec = spec("value", "γc", "rad", "commanded angle", ANGLE, STEPS);
/// A switch time of `steps` (times increase).
pub const STEP_TIME: Spec = spec("steps.time", "t_k", "s", "switch time", TIME, STEPS);
/// The value a `steps` signal takes from a switch time on.
pub const STEP_VALUE: Spec = spec("steps.value", "γc,k", "rad", "switch value", ANGLE, STEPS);
/// When a ramp starts.
pub const RAMP_START: Spec = spec("ramp.start", "t₀", "s", "ramp start", TIME, SHAPES);
/// Slope of a ramp.
pub const RAMP_SLOPE: Spec =
    spec("ramp.slope", "γ̇c", "rad/s", "ramp slope", Range::closed(-10.0, 10.0), SHAPES);
/// Amplitude of a sine.
pub const SINE_AMPLITUDE: Spec =
    spec("sine.amplitude", "a", "rad", "sine amplitude", Range::closed(0.0, 3.2), SHAPES);
/// Angular frequency of a sine.
pub const SINE_FREQUENCY: Spec =
    spec("sine.frequency", "ω", "rad/s", "sine frequency", Range::closed(0.0, 1e3), SHAPES);
/// Phase of a sine.
pub const SINE_PHASE: Spec =
    spec("sine.phase", "φ", "rad", "sine phase", Range::closed(-1e3, 1e3), SHAPES);

/// Every signal field, for documentation and export.
pub const ALL: [Spec; 8] = [
    LEVEL,
    STEP_TIME,
    STEP_VALUE,
    RAMP_START,
    RAMP_SLOPE,
    SINE_AMPLITUDE,
    SINE_FREQUENCY,
    SINE_PHASE,
];

/// The parameter name of the reference's axis `axis` (0 roll, 1 pitch, 2 yaw).
pub const AXES: [&str; 3] = ["reference.roll", "reference.pitch", "reference.yaw"];

/// `v` against `field`'s range; the error names the axis and says which field.
pub fn check(axis: &'static str, field: &Spec, v: f64) -> Result<(), ParamError> {
    if field.range.contains(v) {
        Ok(())
    } else {
        Err(ParamError { name: axis, value: v, allowed: field.range, reason: field.description })
    }
}
