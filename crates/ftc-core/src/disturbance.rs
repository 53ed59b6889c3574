//! External disturbance moments d of eq. (3), Section 6: dᵢ = s·Aᵢ sin(ωᵢ t + φᵢ).

use crate::error::{check, check3, ParamError, Range};
use crate::math::{cos, sin};
use crate::types::Vec3;
use serde::{Deserialize, Serialize};

/// Sinusoidal disturbance per axis. Defaults are the paper's:
/// d1 = 2.5 sin(3t + 0.2), d2 = 5.5 sin(4t − 0.2), d3 = 5.5 sin(4t + 0.2) N·m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Disturbance {
    /// Aᵢ (N·m).
    pub amplitude: [f64; 3],
    /// ωᵢ (rad/s).
    pub frequency: [f64; 3],
    /// φᵢ (rad).
    pub phase: [f64; 3],
    /// s, one scale factor on all three amplitudes (1 = the paper's).
    pub scale: f64,
}

impl Default for Disturbance {
    fn default() -> Self {
        Disturbance {
            amplitude: [2.5, 5.5, 5.5],
            frequency: [3.0, 4.0, 4.0],
            phase: [0.2, -0.2, 0.2],
            scale: 1.0,
        }
    }
}

impl Disturbance {
    pub fn validate(&self) -> Result<(), ParamError> {
        check3(
            ["disturbance.amplitude[0]", "disturbance.amplitude[1]", "disturbance.amplitude[2]"],
            &self.amplitude,
            Range::closed(0.0, 1e4),
        )?;
        check3(
            ["disturbance.frequency[0]", "disturbance.frequency[1]", "disturbance.frequency[2]"],
            &self.frequency,
            Range::closed(0.0, 1e4),
        )?;
        check3(
            ["disturbance.phase[0]", "disturbance.phase[1]", "disturbance.phase[2]"],
            &self.phase,
            Range::closed(-1e3, 1e3),
        )?;
        check("disturbance.scale", self.scale, Range::closed(0.0, 100.0))
    }

    /// d(t) (N·m).
    pub fn at(&self, t: f64) -> Vec3 {
        Vec3::from_fn(|i, _| {
            self.scale * self.amplitude[i] * sin(self.frequency[i] * t + self.phase[i])
        })
    }

    /// ḋ(t) (N·m/s), used by the browser demo to draw the disturbance.
    pub fn rate_at(&self, t: f64) -> Vec3 {
        Vec3::from_fn(|i, _| {
            self.scale
                * self.amplitude[i]
                * self.frequency[i]
                * cos(self.frequency[i] * t + self.phase[i])
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn paper_values_at_one_second() {
        let d = Disturbance::default().at(1.0);
        assert!((d[0] - 2.5 * (3.2f64).sin()).abs() < 1e-14);
        assert!((d[1] - 5.5 * (3.8f64).sin()).abs() < 1e-14);
        assert!((d[2] - 5.5 * (4.2f64).sin()).abs() < 1e-14);
        let half = Disturbance { scale: 0.5, ..Default::default() }.at(1.0);
        assert!((half - d * 0.5).norm() < 1e-15);
    }
}
