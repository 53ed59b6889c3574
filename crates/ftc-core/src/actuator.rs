//! Actuator faults and input saturation, eqs. (8)–(13).

use crate::math::tanh;
use crate::types::Vec3;

/// sat(τᵢ) of eq. (9), symmetric limits u_max,i > 0.
pub fn saturate(tau: &Vec3, limit: &Vec3) -> Vec3 {
    Vec3::new(
        tau[0].clamp(-limit[0], limit[0]),
        tau[1].clamp(-limit[1], limit[1]),
        tau[2].clamp(-limit[2], limit[2]),
    )
}

/// κᵢ(τᵢ) = u_max,i tanh(τᵢ/u_max,i), the smooth approximation (10)–(11) used in the analysis.
pub fn smooth_saturate(tau: &Vec3, limit: &Vec3) -> Vec3 {
    Vec3::new(
        limit[0] * tanh(tau[0] / limit[0]),
        limit[1] * tanh(tau[1] / limit[1]),
        limit[2] * tanh(tau[2] / limit[2]),
    )
}

/// v = F sat(τ) + ū, eq. (8): effectiveness F = diag(l₁, l₂, l₃) ∈ [0,1]³ and stuck/bias moment ū.
pub fn applied_moment(tau: &Vec3, limit: &Vec3, effectiveness: &Vec3, stuck: &Vec3) -> Vec3 {
    effectiveness.component_mul(&saturate(tau, limit)) + stuck
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq9_saturation() {
        let s = saturate(&Vec3::new(12.0, -3.0, -20.0), &Vec3::new(10.0, 10.0, 5.0));
        assert_eq!(s, Vec3::new(10.0, -3.0, -5.0));
    }

    #[test]
    fn eq11_bound_of_approximation_error() {
        // |sat(τ) − κ(τ)| ≤ u_max (1 − tanh 1) = 10·0.238405844 at τ = u_max.
        let l = Vec3::new(10.0, 10.0, 10.0);
        let k = smooth_saturate(&Vec3::new(10.0, 0.0, -5.0), &l);
        assert!((k[0] - 7.615941559557649).abs() < 1e-12);
        assert_eq!(k[1], 0.0);
        assert!((k[2] + 10.0 * 0.46211715726000974).abs() < 1e-12);
        let bound = 10.0 * (1.0 - 1f64.tanh());
        for i in 0..200 {
            let t = -40.0 + 0.4 * i as f64;
            let e = saturate(&Vec3::new(t, 0.0, 0.0), &l)[0]
                - smooth_saturate(&Vec3::new(t, 0.0, 0.0), &l)[0];
            assert!(e.abs() <= bound + 1e-12, "τ = {t}: {e}");
        }
    }

    #[test]
    fn eq8_fault_and_stuck() {
        let v = applied_moment(
            &Vec3::new(5.0, 20.0, -1.0),
            &Vec3::new(10.0, 10.0, 10.0),
            &Vec3::new(0.8, 0.83, 0.8),
            &Vec3::new(0.0, 0.5, 0.0),
        );
        assert!((v - Vec3::new(4.0, 8.8, -0.8)).norm() < 1e-12);
    }
}
