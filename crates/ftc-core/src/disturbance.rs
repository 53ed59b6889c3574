//! External disturbance moments d of eq. (3), Section 6: dᵢ = s·Aᵢ sin(ωᵢ t + φᵢ).

use crate::error::ParamError;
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
    /// The `disturbance.*` entries of [`crate::registry::PLANT`] (d is a plant parameter;
    /// its entries live in the plant's table so the FMU keeps one variable order).
    pub fn validate(&self) -> Result<(), ParamError> {
        let p = crate::plant::PlantParams { disturbance: *self, ..Default::default() };
        crate::registry::PLANT
            .iter()
            .filter(|e| e.spec.name.starts_with("disturbance."))
            .try_for_each(|e| e.check(&p))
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
