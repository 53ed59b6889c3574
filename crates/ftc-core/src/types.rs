//! Plain signal types shared by the plant, the controllers and the shells.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use serde::{Deserialize, Serialize};

pub type Vec3 = Vector3<f64>;
pub type Mat3 = Matrix3<f64>;
/// Number of RBF hidden nodes (the paper's 7 centres per input).
pub const RBF_NODES: usize = 7;
/// RBF feature vector H(x) ∈ R⁷.
pub type Features = SVector<f64, RBF_NODES>;
/// RBF output weights W ∈ R^{7×3}.
pub type Weights = SMatrix<f64, RBF_NODES, 3>;

/// What a controller measures: attitude γ = [φ, θ, ψ] (rad) and body rates ω = [p, q, r] (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Measurement {
    pub attitude: [f64; 3],
    pub rates: [f64; 3],
}

/// The commanded attitude γc (rad) and its time derivative γ̇c (rad/s).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Reference {
    pub attitude: [f64; 3],
    pub rate: [f64; 3],
}

/// Commanded body moments τ = [Mx, My, Mz] (N·m).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Moments {
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

impl Moments {
    pub fn from_vec(v: &Vec3) -> Self {
        Moments { x: v[0], y: v[1], z: v[2] }
    }
    pub fn to_vec(self) -> Vec3 {
        Vec3::new(self.x, self.y, self.z)
    }
    pub fn to_array(self) -> [f64; 3] {
        [self.x, self.y, self.z]
    }
}

/// The inputs of one controller update, checked: γ, ω, γc, γ̇c.
pub(crate) struct UpdateInputs {
    pub gamma: Vec3,
    pub omega: Vec3,
    pub gamma_c: Vec3,
    pub gamma_c_dot: Vec3,
}

/// The one input check of every controller's `update`: dt finite and > 0, then every
/// measurement and reference component finite (the error names the first bad field; such a
/// refusal is counted in `rejected_inputs`, the controller status's counter).
pub(crate) fn check_update_inputs(
    meas: &Measurement,
    reference: &Reference,
    dt: f64,
    rejected_inputs: &mut u32,
) -> Result<UpdateInputs, crate::error::UpdateError> {
    use crate::error::UpdateError;
    if !(dt.is_finite() && dt > 0.0) {
        return Err(UpdateError::InvalidStep { dt });
    }
    // The controllers' FMU input names, in the order of `values`.
    const NAMES: [&str; 12] = crate::registry::ports::CONTROLLER_INPUTS;
    let [a, b, c] = meas.attitude;
    let [p, q, r] = meas.rates;
    let [ra, rb, rc] = reference.attitude;
    let [da, db, dc] = reference.rate;
    let values = [a, b, c, p, q, r, ra, rb, rc, da, db, dc];
    if let Some((field, value)) =
        NAMES.iter().zip(values.iter()).find(|(_, v)| !v.is_finite()).map(|(n, v)| (*n, *v))
    {
        *rejected_inputs = rejected_inputs.saturating_add(1);
        return Err(UpdateError::NonFiniteInput { field, value });
    }
    Ok(UpdateInputs {
        gamma: Vec3::new(a, b, c),
        omega: Vec3::new(p, q, r),
        gamma_c: Vec3::new(ra, rb, rc),
        gamma_c_dot: Vec3::new(da, db, dc),
    })
}
