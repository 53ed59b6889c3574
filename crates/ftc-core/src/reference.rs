//! Attitude references γc(t) and γ̇c(t): the paper's profile (Section 6), plus steps,
//! ramps and sines on any axis.

use crate::error::{ParamError, Range};
use crate::math::{cos, sin};
use crate::types::Reference;
use serde::de::{SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Most switch points one `Steps` signal holds.
pub const MAX_STEPS: usize = 8;

/// A list of (time, value) switch points with fixed capacity (no heap). Serialised as
/// `[[t, v], ...]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepList {
    len: usize,
    items: [(f64, f64); MAX_STEPS],
}

impl StepList {
    /// Build from a slice; `None` if it holds more than [`MAX_STEPS`] points.
    pub fn from_slice(points: &[(f64, f64)]) -> Option<Self> {
        if points.len() > MAX_STEPS {
            return None;
        }
        let mut items = [(0.0, 0.0); MAX_STEPS];
        items[..points.len()].copy_from_slice(points);
        Some(StepList { len: points.len(), items })
    }
    pub fn as_slice(&self) -> &[(f64, f64)] {
        &self.items[..self.len]
    }
}

impl Serialize for StepList {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeSeq;
        let mut seq = s.serialize_seq(Some(self.len))?;
        for p in self.as_slice() {
            seq.serialize_element(&[p.0, p.1])?;
        }
        seq.end()
    }
}

impl<'de> Deserialize<'de> for StepList {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = StepList;
            fn expecting(&self, f: &mut core::fmt::Formatter) -> core::fmt::Result {
                write!(f, "a list of at most {MAX_STEPS} [time, value] pairs")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<StepList, A::Error> {
                let mut items = [(0.0, 0.0); MAX_STEPS];
                let mut len = 0;
                while let Some([t, v]) = seq.next_element::<[f64; 2]>()? {
                    if len == MAX_STEPS {
                        return Err(serde::de::Error::invalid_length(len + 1, &self));
                    }
                    items[len] = (t, v);
                    len += 1;
                }
                Ok(StepList { len, items })
            }
        }
        d.deserialize_seq(V)
    }
}

/// One axis of the reference.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "alloc",
    derive(Serialize, Deserialize),
    serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)
)]
pub enum Signal {
    /// γc = value.
    Constant { value: f64 },
    /// γc = `initial`, then each `[t, v]` switches to v from time t (times increasing).
    Steps { initial: f64, steps: StepList },
    /// γc = initial + slope·(t − start) for t ≥ start, `initial` before.
    Ramp { initial: f64, start: f64, slope: f64 },
    /// γc = offset + amplitude·sin(frequency·t + phase).
    Sine { offset: f64, amplitude: f64, frequency: f64, phase: f64 },
}

impl Signal {
    /// (γc, γ̇c) at time t. Steps have γ̇c = 0 between switches.
    pub fn at(&self, t: f64) -> (f64, f64) {
        match *self {
            Signal::Constant { value } => (value, 0.0),
            Signal::Steps { initial, ref steps } => {
                let mut v = initial;
                for &(ts, vs) in steps.as_slice() {
                    if t >= ts {
                        v = vs;
                    }
                }
                (v, 0.0)
            }
            Signal::Ramp { initial, start, slope } => {
                if t >= start {
                    (initial + slope * (t - start), slope)
                } else {
                    (initial, 0.0)
                }
            }
            Signal::Sine { offset, amplitude, frequency, phase } => (
                offset + amplitude * sin(frequency * t + phase),
                amplitude * frequency * cos(frequency * t + phase),
            ),
        }
    }

    /// Each field of the variant against its entry in [`crate::registry::signal`].
    fn validate(&self, axis: usize) -> Result<(), ParamError> {
        use crate::registry::signal::{self as f, check};
        let name = f::AXES[axis.min(2)];
        match *self {
            Signal::Constant { value } => check(name, &f::LEVEL, value),
            Signal::Steps { initial, ref steps } => {
                check(name, &f::LEVEL, initial)?;
                let mut last = f64::NEG_INFINITY;
                for &(t, v) in steps.as_slice() {
                    check(name, &f::STEP_VALUE, v)?;
                    check(name, &f::STEP_TIME, t)?;
                    if t < last {
                        return Err(ParamError {
                            name,
                            value: t,
                            allowed: Range { min: last, ..f::STEP_TIME.range },
                            reason: "step times must increase",
                        });
                    }
                    last = t;
                }
                Ok(())
            }
            Signal::Ramp { initial, start, slope } => {
                check(name, &f::LEVEL, initial)?;
                check(name, &f::RAMP_START, start)?;
                check(name, &f::RAMP_SLOPE, slope)
            }
            Signal::Sine { offset, amplitude, frequency, phase } => {
                check(name, &f::LEVEL, offset)?;
                check(name, &f::SINE_AMPLITUDE, amplitude)?;
                check(name, &f::SINE_FREQUENCY, frequency)?;
                check(name, &f::SINE_PHASE, phase)
            }
        }
    }
}

/// γc for roll, pitch and yaw.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "alloc", derive(Serialize, Deserialize), serde(deny_unknown_fields))]
pub struct ReferenceProfile {
    pub roll: Signal,
    pub pitch: Signal,
    pub yaw: Signal,
}

impl Default for ReferenceProfile {
    fn default() -> Self {
        Self::paper()
    }
}

impl ReferenceProfile {
    /// Section 6: roll 0.087 rad on 1–8 s, 0.02 on 8–20 s, 0.05 after 20 s (0 before 1 s, which
    /// the paper does not state); pitch 0; yaw 0.035 rad.
    pub fn paper() -> Self {
        let steps = StepList {
            len: 3,
            items: {
                let mut a = [(0.0, 0.0); MAX_STEPS];
                a[0] = (1.0, 0.087);
                a[1] = (8.0, 0.02);
                a[2] = (20.0, 0.05);
                a
            },
        };
        ReferenceProfile {
            roll: Signal::Steps { initial: 0.0, steps },
            pitch: Signal::Constant { value: 0.0 },
            yaw: Signal::Constant { value: 0.035 },
        }
    }

    pub fn validate(&self) -> Result<(), ParamError> {
        self.roll.validate(0)?;
        self.pitch.validate(1)?;
        self.yaw.validate(2)
    }

    /// γc(t), γ̇c(t).
    pub fn at(&self, t: f64) -> Reference {
        let (a, da) = self.roll.at(t);
        let (b, db) = self.pitch.at(t);
        let (c, dc) = self.yaw.at(t);
        Reference { attitude: [a, b, c], rate: [da, db, dc] }
    }

    /// Times where some axis switches (for step splitting and metrics).
    pub fn switch_times(&self) -> impl Iterator<Item = f64> + '_ {
        [&self.roll, &self.pitch, &self.yaw].into_iter().flat_map(|s| {
            let sl: &[(f64, f64)] = match s {
                Signal::Steps { steps, .. } => steps.as_slice(),
                _ => &[],
            };
            sl.iter().map(|p| p.0)
        })
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn paper_profile_values() {
        let p = ReferenceProfile::paper();
        assert_eq!(p.at(0.5).attitude, [0.0, 0.0, 0.035]);
        assert_eq!(p.at(1.0).attitude, [0.087, 0.0, 0.035]);
        assert_eq!(p.at(7.999).attitude[0], 0.087);
        assert_eq!(p.at(8.0).attitude[0], 0.02);
        assert_eq!(p.at(25.0).attitude[0], 0.05);
        assert_eq!(p.at(25.0).rate, [0.0; 3]);
    }

    #[test]
    fn ramp_and_sine_derivatives() {
        let r = Signal::Ramp { initial: 0.1, start: 2.0, slope: 0.05 };
        assert_eq!(r.at(1.0), (0.1, 0.0));
        assert!((r.at(4.0).0 - 0.2).abs() < 1e-15);
        let s = Signal::Sine { offset: 0.0, amplitude: 0.1, frequency: 2.0, phase: 0.0 };
        let (v, d) = s.at(0.25);
        assert!((v - 0.1 * 0.5f64.sin()).abs() < 1e-15 && (d - 0.2 * 0.5f64.cos()).abs() < 1e-15);
    }

    #[test]
    fn validation_rejects_decreasing_steps() {
        let steps = StepList::from_slice(&[(2.0, 0.1), (1.0, 0.2)]).unwrap();
        let p = ReferenceProfile {
            roll: Signal::Steps { initial: 0.0, steps },
            ..ReferenceProfile::paper()
        };
        assert_eq!(p.validate().unwrap_err().name, "reference.roll");
    }
}
