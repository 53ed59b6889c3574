//! The attitude loop: virtual control (28) and the command filter that supplies ω̇c.

use super::{Coordinates, Ftc};
use crate::math::exp;
use crate::types::Vec3;

/// ω_c of (28), its filtered derivative and the filter's next state.
pub(super) struct VirtualControl {
    pub omega_c: Vec3,
    pub omega_c_dot: Vec3,
    /// ω_f after this step, committed later.
    pub filtered: Vec3,
}

impl Ftc {
    /// ω_c = ℜ⁻¹(−k₁z₂ + γ̇c − penalty), eq. (28); ω̇c ≈ (ω_c − ω_f)/τ_f from the filter
    /// ω_f' = (ω_c − ω_f)/τ_f, discretised exactly over `dt`.
    pub(super) fn virtual_control(
        &mut self,
        co: &Coordinates,
        gamma_c_dot: &Vec3,
        penalty: &Vec3,
        dt: f64,
    ) -> VirtualControl {
        let pr = &self.params;
        let omega_c =
            co.rm_inv * (-(Vec3::from(pr.k1).component_mul(&co.z2)) + gamma_c_dot - penalty);
        if self.samples == 0 {
            self.filtered_omega_c = omega_c;
        }
        let tf = pr.filter_time_constant;
        let omega_c_dot = (omega_c - self.filtered_omega_c) / tf;
        let (cached_dt, cached_tf, cached_gain) = self.filter_gain_cache;
        let filter_gain = if cached_dt == dt && cached_tf == tf {
            cached_gain
        } else {
            let g = 1.0 - exp(-dt / tf);
            self.filter_gain_cache = (dt, tf, g);
            g
        };
        let filtered = self.filtered_omega_c + (omega_c - self.filtered_omega_c) * filter_gain;
        VirtualControl { omega_c, omega_c_dot, filtered }
    }
}
