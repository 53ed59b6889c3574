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

/// Every finite check of an input goes through here; returns the name of the first bad field.
pub(crate) fn first_non_finite(names: &[&'static str], values: &[f64]) -> Option<(&'static str, f64)> {
    names.iter().zip(values.iter()).find(|(_, v)| !v.is_finite()).map(|(n, v)| (*n, *v))
}
