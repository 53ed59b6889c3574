//! Typed errors: every rejected value names the parameter, its value and the allowed range.

use core::fmt;

/// An allowed range for a parameter. Displayed in interval notation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: f64,
    pub min_inclusive: bool,
    pub max: f64,
    pub max_inclusive: bool,
}

impl Range {
    pub const POSITIVE: Range =
        Range { min: 0.0, min_inclusive: false, max: f64::INFINITY, max_inclusive: false };
    pub const NON_NEGATIVE: Range =
        Range { min: 0.0, min_inclusive: true, max: f64::INFINITY, max_inclusive: false };
    pub const OPEN_UNIT: Range =
        Range { min: 0.0, min_inclusive: false, max: 1.0, max_inclusive: false };
    pub const UNIT: Range = Range { min: 0.0, min_inclusive: true, max: 1.0, max_inclusive: true };
    pub const FINITE: Range = Range {
        min: f64::NEG_INFINITY,
        min_inclusive: false,
        max: f64::INFINITY,
        max_inclusive: false,
    };

    pub const fn closed(min: f64, max: f64) -> Range {
        Range { min, min_inclusive: true, max, max_inclusive: true }
    }
    pub const fn left_open(min: f64, max: f64) -> Range {
        Range { min, min_inclusive: false, max, max_inclusive: true }
    }

    /// True when `v` is finite and lies inside the range.
    pub fn contains(&self, v: f64) -> bool {
        if !v.is_finite() {
            return false;
        }
        let lo = if self.min_inclusive { v >= self.min } else { v > self.min };
        let hi = if self.max_inclusive { v <= self.max } else { v < self.max };
        lo && hi
    }
}

impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let l = if self.min_inclusive { '[' } else { '(' };
        let r = if self.max_inclusive { ']' } else { ')' };
        if self.min == f64::NEG_INFINITY {
            write!(f, "{l}-inf, ")?;
        } else {
            write!(f, "{l}{}, ", self.min)?;
        }
        if self.max == f64::INFINITY {
            write!(f, "inf{r}")
        } else {
            write!(f, "{}{r}", self.max)
        }
    }
}

/// A parameter outside its allowed range (or an inconsistent combination).
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    /// Parameter name, as in the parameter struct, scenario file and FMU.
    pub name: &'static str,
    pub value: f64,
    pub allowed: Range,
    /// Extra context, e.g. "must be positive definite".
    pub reason: &'static str,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "parameter `{}` = {} is not allowed: allowed range {}",
            self.name, self.value, self.allowed
        )?;
        if !self.reason.is_empty() {
            write!(f, " ({})", self.reason)?;
        }
        Ok(())
    }
}

#[cfg(feature = "std")]
impl std::error::Error for ParamError {}

/// Check one scalar against its range.
pub fn check(name: &'static str, value: f64, allowed: Range) -> Result<(), ParamError> {
    if allowed.contains(value) {
        Ok(())
    } else {
        Err(ParamError { name, value, allowed, reason: "" })
    }
}

/// Check each component of a 3-vector; the error names the component (`name[i]`).
pub fn check3(
    names: [&'static str; 3],
    values: &[f64; 3],
    allowed: Range,
) -> Result<(), ParamError> {
    for i in 0..3 {
        check(names[i], values[i], allowed)?;
    }
    Ok(())
}

/// What every controller's `update` returns: the commanded moments τ (N·m), or why the sample
/// was refused.
pub type UpdateResult = Result<crate::types::Moments, UpdateError>;

/// Why a controller update was refused. The controller state is untouched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum UpdateError {
    /// A measurement or reference component is NaN or infinite.
    NonFiniteInput { field: &'static str, value: f64 },
    /// `dt` must be finite and > 0.
    InvalidStep { dt: f64 },
    /// A filter of the input stage at or above half the sample rate of this step.
    AboveNyquist { name: &'static str, frequency: f64, dt: f64 },
    /// An input the parameters switch on was never given.
    MissingInput { names: &'static str, reason: &'static str },
}

impl fmt::Display for UpdateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            UpdateError::NonFiniteInput { field, value } => {
                write!(f, "input `{field}` = {value} is not finite; update refused, state kept")
            }
            UpdateError::InvalidStep { dt } => {
                write!(f, "step dt = {dt} is not allowed: allowed range (0, inf)")
            }
            UpdateError::AboveNyquist { name, frequency, dt } => write!(
                f,
                "input stage `{name}` = {frequency} Hz is not below half the sample rate \
                 1/(2 dt) = {} Hz: allowed range [0, {}), update refused, state kept",
                0.5 / dt,
                0.5 / dt
            ),
            UpdateError::MissingInput { names, reason } => {
                write!(f, "{reason}: connect the inputs {names}, or switch the feedback off")
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for UpdateError {}
