//! The paper's Case 2 baseline: sliding-mode attitude control on the nominal inertia J*
//! with a nonlinear disturbance observer (Chen-type, acceleration level).
//!
//! Model the controller believes: ω̇ = −J*⁻¹(ω^× J* ω) + J*⁻¹ τ + δ, with δ the lumped
//! disturbance (faults, ΔJ, eccentric moment, d, all in rad/s²).
//! - Surface: s = ω − ω_r, with ω_r = ℜ(γ)⁻¹(γ̇c − c_s z₂) and z₂ = γ − γc.
//! - Observer: δ̂ = ξ + L ω, ξ̇ = −L ξ − L(f₀(ω) + J*⁻¹τ + L ω), so δ̂̇ = L(δ − δ̂).
//! - Law: τ = J*(−f₀(ω) + ω̇_r − K s − k_sw tanh(s/φ) − δ̂) (boundary-layer switching term).

use crate::error::{ParamError, Range, UpdateResult};
use crate::input_stage::{InputStage, InputStageParams, InputStageState};
use crate::kinematics::{euler_rate_matrix_inverse, skew};
use crate::math::{exp, tanh};
use crate::types::{
    check_update_inputs, Mat3, Measurement, Moments, Reference, UpdateInputs, Vec3,
};
use serde::{Deserialize, Serialize};

/// Baseline gains and the nominal inertia it relies on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SmcNdoParams {
    /// c_s, sliding-surface slope on the attitude error (1/s). Default = the paper's k₁ for the
    /// FTC.
    pub surface_slope: [f64; 3],
    /// K, linear reaching gain on s (1/s). Default = the paper's k_a for the FTC.
    pub reaching_gain: [f64; 3],
    /// k_sw, switching gain (rad/s²).
    pub switching_gain: [f64; 3],
    /// φ, boundary-layer width of tanh(s/φ) (rad/s).
    pub boundary_layer: f64,
    /// L, observer gain = observer bandwidth (rad/s). Default 100: 25× the fastest
    /// disturbance frequency (4 rad/s), the usual rule for Chen's NDO, not tuned.
    pub observer_gain: f64,
    /// Diagonal of J* (kg·m²), the nominal inertia the law and the observer use.
    pub inertia: [f64; 3],
    /// Off-diagonal entries of J*: [J₁₂, J₁₃, J₂₃] (kg·m²).
    pub inertia_products: [f64; 3],
    /// Time constant (s) of the command filter that gives ω̇_r (same filter as the FTC).
    pub filter_time_constant: f64,
    /// The vehicle's motor time constant τ_m (s): K and L are held to the bandwidth the lag
    /// allows ([`crate::pid::lag_rate_bandwidth`]); 0 = no cap (the paper's baseline).
    pub actuator_time_constant: f64,
    /// The flight stack's input stage; off by default (the paper's baseline has none).
    pub input_stage: InputStageParams,
}

impl Default for SmcNdoParams {
    fn default() -> Self {
        SmcNdoParams {
            surface_slope: [1.23; 3],
            reaching_gain: [1.23; 3],
            switching_gain: [0.5; 3],
            boundary_layer: 0.05,
            observer_gain: 100.0,
            inertia: [0.0820, 0.0845, 0.1377],
            inertia_products: [0.0; 3],
            filter_time_constant: 0.02,
            actuator_time_constant: 0.0,
            input_stage: InputStageParams::OFF,
        }
    }
}

impl SmcNdoParams {
    /// Tuned gains: the winner of the same grid search as `FtcParams::tuned`
    /// (`examples/tune.rs`: c_s, K, L).
    pub fn tuned() -> Self {
        SmcNdoParams {
            surface_slope: [8.0; 3],
            reaching_gain: [24.0; 3],
            observer_gain: 200.0,
            ..SmcNdoParams::default()
        }
    }

    /// K and L at step h: each at most [`crate::pid::lag_rate_bandwidth`](τ_m + the
    /// stage's delay + h/2) where τ_m > 0. Returns (K, L).
    pub fn effective_gains(&self, h: f64) -> (Vec3, f64) {
        let (mut k, mut l) = (Vec3::from(self.reaching_gain), self.observer_gain);
        if self.actuator_time_constant > 0.0 {
            let cap = crate::pid::lag_rate_bandwidth(
                self.actuator_time_constant + self.input_stage.delay() + 0.5 * h,
            );
            k = k.map(|x| x.min(cap));
            l = l.min(cap);
        }
        (k, l)
    }

    pub fn nominal_inertia(&self) -> Mat3 {
        crate::inertia::inertia_matrix(self.inertia, self.inertia_products)
    }

    /// Every entry of [`crate::registry::SMC_NDO`], then J* positive definite.
    pub fn validate(&self) -> Result<(), ParamError> {
        crate::registry::check_table(&crate::registry::SMC_NDO, self)?;
        crate::inertia::check_positive_definite(&self.nominal_inertia())
    }
}

/// Baseline diagnostics.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SmcNdoStatus {
    /// J* δ̂, the observer's disturbance estimate as a moment (N·m).
    pub disturbance_estimate: [f64; 3],
    /// s, sliding variable (rad/s).
    pub sliding_variable: [f64; 3],
    /// z₂ = γ − γc.
    pub z2: [f64; 3],
    /// Updates refused because an input was not finite (cumulative).
    pub rejected_inputs: u32,
    /// State updates refused because a new value was not finite (cumulative).
    pub rejected_updates: u32,
}

/// SMC + NDO baseline controller.
#[derive(Debug, Clone)]
pub struct SmcNdo {
    params: SmcNdoParams,
    j: Mat3,
    j_inv: Mat3,
    s: SmcNdoState,
    stage: InputStage,
}

/// Every state of [`SmcNdo`] (FMU get/set/serialize).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SmcNdoState {
    pub observer_state: Vec3,
    pub filtered_omega_r: Vec3,
    pub started: bool,
    pub last_output: Vec3,
    pub status: SmcNdoStatus,
    pub stage: InputStageState,
}

impl SmcNdo {
    pub fn new(params: SmcNdoParams) -> Result<Self, ParamError> {
        params.validate()?;
        let j = params.nominal_inertia();
        let Some(j_inv) = j.try_inverse() else {
            return Err(ParamError {
                name: "inertia",
                value: j.determinant(),
                allowed: Range::POSITIVE,
                reason: "J* must be invertible",
            });
        };
        let stage = InputStage::new(params.input_stage);
        Ok(SmcNdo { params, j, j_inv, s: SmcNdoState::default(), stage })
    }

    pub fn reset(&mut self) {
        self.s = SmcNdoState::default();
        self.stage.reset();
    }

    pub fn params(&self) -> &SmcNdoParams {
        &self.params
    }

    /// Replace the gains live; observer and filter states are kept.
    pub fn set_params(&mut self, params: SmcNdoParams) -> Result<(), ParamError> {
        let fresh = SmcNdo::new(params)?;
        self.params = params;
        self.j = fresh.j;
        self.j_inv = fresh.j_inv;
        self.stage.set_params(params.input_stage);
        Ok(())
    }

    pub fn status(&self) -> &SmcNdoStatus {
        &self.s.status
    }

    pub fn state(&self) -> SmcNdoState {
        SmcNdoState { stage: self.stage.state, ..self.s }
    }

    pub fn set_state(&mut self, s: &SmcNdoState) {
        self.s = *s;
        self.stage.state = s.stage;
    }

    /// One update, same contract as `Ftc::update`.
    pub fn update(&mut self, meas: &Measurement, reference: &Reference, dt: f64) -> UpdateResult {
        let UpdateInputs { gamma, omega, gamma_c, gamma_c_dot } =
            check_update_inputs(meas, reference, dt, &mut self.s.status.rejected_inputs)?;
        let (gamma, omega) = self.stage.apply(&gamma, &omega, dt)?;
        let pr = self.params;
        let (gain_k, l) = pr.effective_gains(dt);
        let mut z2 = gamma - gamma_c;
        // Yaw is an angle: the error is the short way round (unchanged inside ±π).
        z2[2] = crate::ftc::wrap_angle(z2[2]);
        let omega_r = euler_rate_matrix_inverse(&gamma)
            * (gamma_c_dot - Vec3::from(pr.surface_slope).component_mul(&z2));
        if !self.s.started {
            self.s.filtered_omega_r = omega_r;
            // Start the observer at δ̂ = 0.
            self.s.observer_state = -omega * pr.observer_gain;
        }
        let omega_r_dot = (omega_r - self.s.filtered_omega_r) / pr.filter_time_constant;
        let new_filtered = self.s.filtered_omega_r
            + (omega_r - self.s.filtered_omega_r) * (1.0 - exp(-dt / pr.filter_time_constant));
        let s = omega - omega_r;
        let f0 = -(self.j_inv * (skew(&omega) * (self.j * omega)));
        let delta_hat = self.s.observer_state + omega * l;
        let switching = Vec3::from_fn(|i, _| pr.switching_gain[i] * tanh(s[i] / pr.boundary_layer));
        let accel = -f0 + omega_r_dot - gain_k.component_mul(&s) - switching - delta_hat;
        let tau = self.j * accel;
        // Observer: ξ̇ = −L ξ − L(f₀ + J*⁻¹τ + L ω).
        let xi_dot = -self.s.observer_state * l - (f0 + self.j_inv * tau + omega * l) * l;
        let new_xi = self.s.observer_state + xi_dot * dt;

        let mut rejected = 0u32;
        if new_xi.iter().all(|v| v.is_finite()) && new_filtered.iter().all(|v| v.is_finite()) {
            self.s.observer_state = new_xi;
            self.s.filtered_omega_r = new_filtered;
        } else {
            rejected += 1;
        }
        let out = if tau.iter().all(|v| v.is_finite()) {
            tau
        } else {
            rejected += 1;
            self.s.last_output
        };
        self.s.last_output = out;
        self.s.started = true;
        self.s.status.disturbance_estimate = (self.j * delta_hat).into();
        self.s.status.sliding_variable = s.into();
        self.s.status.z2 = z2.into();
        self.s.status.rejected_updates = self.s.status.rejected_updates.saturating_add(rejected);
        Ok(Moments::from_vec(&out))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// A heading of 3.1 commanded from −3.1 is an error of 6.2 − 2π = −0.0832 rad the
    /// short way, not −6.2 the long way; inside ±π the error is unchanged bit for bit.
    #[test]
    fn yaw_error_wraps_through_pi() {
        let mut c = SmcNdo::new(SmcNdoParams::default()).unwrap();
        let m = Measurement { attitude: [0.0, 0.0, -3.1], rates: [0.0; 3] };
        let r = Reference { attitude: [0.0, 0.0, 3.1], rate: [0.0; 3] };
        c.update(&m, &r, 0.001).unwrap();
        let want = -3.1 - 3.1 + 2.0 * core::f64::consts::PI;
        assert!((c.status().z2[2] - want).abs() < 1e-12, "{:?}", c.status().z2);
        let mut c = SmcNdo::new(SmcNdoParams::default()).unwrap();
        let r = Reference { attitude: [0.0, 0.0, 0.3], rate: [0.0; 3] };
        c.update(&Measurement { attitude: [0.0; 3], rates: [0.0; 3] }, &r, 0.001).unwrap();
        assert_eq!(c.status().z2[2], -0.3);
    }
}
