//! Gaussian RBF networks: the critic features H_c (21)–(23) and the actor features φ_a (38)–(39).

use crate::math::exp;
use crate::types::{Features, Vec3, RBF_NODES};
use serde::{Deserialize, Serialize};

/// Centres and widths of a 3-input, 7-node Gaussian RBF layer.
///
/// Section 6 gives the 3×7 centre matrix with every row −1.5…1.5, so node j is centred at
/// cⱼ[1, 1, 1]. Node j computes Hⱼ(x) = exp(−‖x − cⱼ‖² / bⱼ²), the width inside the exponential.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RbfLayer {
    /// cⱼ, one scalar per node, repeated on the three inputs.
    pub centres: [f64; RBF_NODES],
    /// bⱼ, the paper's b = 10·[1,…,1].
    pub widths: [f64; RBF_NODES],
}

impl Default for RbfLayer {
    fn default() -> Self {
        RbfLayer { centres: [-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5], widths: [10.0; RBF_NODES] }
    }
}

/// Precomputed 1/bⱼ² so that a feature evaluation costs 7 exponentials and no division.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RbfEval {
    centres: [f64; RBF_NODES],
    inv_width_sq: [f64; RBF_NODES],
}

impl RbfEval {
    pub fn new(layer: &RbfLayer) -> Self {
        let mut inv = [0.0; RBF_NODES];
        for (d, b) in inv.iter_mut().zip(layer.widths.iter()) {
            *d = 1.0 / (b * b);
        }
        RbfEval { centres: layer.centres, inv_width_sq: inv }
    }

    /// H(x) ∈ R⁷.
    #[inline]
    pub fn features(&self, x: &Vec3) -> Features {
        Features::from_fn(|j, _| {
            let c = self.centres[j];
            let d = (x[0] - c) * (x[0] - c) + (x[1] - c) * (x[1] - c) + (x[2] - c) * (x[2] - c);
            exp(-d * self.inv_width_sq[j])
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn hand_computed_feature() {
        let e = RbfEval::new(&RbfLayer {
            centres: [0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            widths: [1.0, 2.0, 1.0, 1.0, 1.0, 1.0, 1.0],
        });
        let h = e.features(&Vec3::new(1.0, 0.0, 0.0));
        assert!((h[0] - (-1.0f64).exp()).abs() < 1e-15);
        // node 1: ‖(1,0,0) − (1,1,1)‖² = 2, b² = 4 → e^{−0.5}
        assert!((h[1] - (-0.5f64).exp()).abs() < 1e-15);
        // The paper's b = 10 makes the layer nearly flat: H₃(0) = 1, H₀(0) = e^{−6.75/100}.
        let p = RbfEval::new(&RbfLayer::default()).features(&Vec3::zeros());
        assert_eq!(p[3], 1.0);
        assert!((p[0] - (-0.0675f64).exp()).abs() < 1e-15);
    }
}
