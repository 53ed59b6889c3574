//! Diagnostics of the last update.

use serde::{Deserialize, Serialize};

/// Diagnostics of the last update (the FMU's and the demo's diagnostic outputs).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FtcStatus {
    /// χᵢ, Nussbaum states, eq. (41).
    pub nussbaum_state: [f64; 3],
    /// N(χᵢ), eq. (15).
    pub nussbaum_gain: [f64; 3],
    /// ĥ, adaptive bound, eq. (41).
    pub bound_estimate: f64,
    /// Γ̂ = Ŵcᵀ H_c, eq. (22).
    pub gamma_hat: [f64; 3],
    /// κ̂c, eq. (25).
    pub kappa_hat: [f64; 3],
    /// c(t), the measured discounted cost over the last interval, eq. (19)–(20).
    pub interval_cost: [f64; 3],
    /// The critic's interval as run: delay samples × the dt the controller is stepped with (s).
    pub critic_interval: f64,
    /// TD error e, eq. (24).
    pub td_error: [f64; 3],
    /// κ(z₁ᵢ) of eq. (18): 1 while z₁ᵢ² > c_κᵢ.
    pub violation: [bool; 3],
    /// z₁ᵀz₁.
    pub constraint_measure: f64,
    /// z₂ = γ − γc.
    pub z2: [f64; 3],
    /// z₃ = ω − ω_c.
    pub z3: [f64; 3],
    /// ω_c of (28).
    pub omega_c: [f64; 3],
    /// ω̇c from the command filter.
    pub omega_c_dot: [f64; 3],
    /// The penalty term ℓΓ Γ̂ (pᵀκ̂c) of (28) (rad/s in Euler-rate space).
    pub penalty: [f64; 3],
    /// Ψ = ‖𝔖‖_F, eq. (37).
    pub psi: f64,
    /// ϑ, eq. (41).
    pub vartheta: f64,
    /// f̂ = Ŵaᵀφ_a, eq. (39).
    pub actor_output: [f64; 3],
    /// ω_a, eq. (41).
    pub omega_a: [f64; 3],
    /// Whether the θ = ±90° guard of (2) was active.
    pub kinematics_guard: bool,
    /// Per axis: the hardened law's reference governor changed the reference this update
    /// (the target held inside ±0.95 b).
    pub reference_limited: [bool; 3],
    /// Whether a χ hit ±χ_max this update.
    pub chi_clamped: bool,
    /// Adaptive-state updates refused because a new value was not finite (cumulative).
    pub rejected_updates: u32,
    /// Updates refused because an input was not finite (cumulative).
    pub rejected_inputs: u32,
}
