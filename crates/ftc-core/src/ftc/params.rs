//! Gains, design constants and ablation switches of the controller.

use super::CRITIC_DELAY_CAPACITY;
use crate::error::{ParamError, Range};
use crate::input_stage::InputStageParams;
use crate::math::{round, sqrt};
use crate::rbf::RbfLayer;
use serde::{Deserialize, Serialize};

/// How the penalty of (28) acts on each axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PenaltyMode {
    /// As printed: −ℓΓ Γ̂ (pᵀκ̂c), the same direction on every axis whatever side was crossed.
    #[default]
    AsPrinted,
    /// Ours: −ℓΓ sign(z₁ᵢ) Γ̂ᵢ (pᵀκ̂c), pushing each axis back toward the inside.
    Signed,
}

/// Every gain and design constant of the controller. Defaults: the paper's Section 6 values
/// where given; the others are ours and documented in `docs/paper-map.md`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FtcParams {
    /// k₁ (diagonal), eq. (28). Paper: 1.23 I₃.
    pub k1: [f64; 3],
    /// k_a, rate-error gain in ω_a, eq. (41). Paper: 1.23.
    pub ka: f64,
    /// k_N, Nussbaum adaptation gain, eq. (41). Paper: 0.8.
    pub kn: f64,
    /// η, adaptation rate of ĥ, eq. (41). Paper: 0.5.
    pub eta: f64,
    /// l_ĥ, leakage of ĥ, eq. (41). Paper silent.
    pub h_leakage: f64,
    /// k_ϑ in ϑ = k_ϑ/(1 + ‖𝔖‖∞), eq. (41). Paper silent.
    pub k_vartheta: f64,
    /// ℓΓ, penalty gain, eq. (28). Paper: 0.15.
    pub ell_gamma: f64,
    /// c_κᵢ, reward threshold on z₁ᵢ², eq. (18). Paper: 0.23.
    pub c_kappa: [f64; 3],
    /// k_bᵢ in z₁ᵢ = γᵢ/k_bᵢ; the boundary is |γᵢ| < k_bᵢ √c_κᵢ. Paper silent.
    pub kb: [f64; 3],
    /// λ, discount factor, eq. (17). Paper: 0.97.
    pub discount: f64,
    /// T, integral reinforcement interval (s), eq. (17). Paper silent.
    pub interval: f64,
    /// Λ_c, critic learning rate, eq. (25). Paper: 0.75.
    pub critic_rate: f64,
    /// ℓ_c, critic leakage, eq. (25). Paper silent.
    pub critic_leakage: f64,
    /// η_κ, rate of κ̂c, eq. (25). Paper: 0.75.
    pub eta_kappa: f64,
    /// l_κ, rate at which κ̂c tracks the measured interval cost, eq. (25). Paper silent.
    pub kappa_leakage: f64,
    /// Λ_a, actor learning rate, eq. (43). Paper: 0.82.
    pub actor_rate: f64,
    /// Actor leakage, written k_a in (43) (the paper reuses the symbol). Paper: 1.23.
    pub actor_leakage: f64,
    /// Critic RBF layer H_c, input x_c = z₁. Paper: centres −1.5…1.5, b = 10.
    pub critic_rbf: RbfLayer,
    /// Actor RBF layer φ_a, input x_a = z₃. Paper: centres −1.5…1.5, b = 10.
    pub actor_rbf: RbfLayer,
    /// τ_f (s), time constant of the first-order command filter that gives ω̇c. Ours.
    pub filter_time_constant: f64,
    /// χ_max, the projection bound that keeps χ (and N(χ)) finite. Ours.
    pub chi_max: f64,
    /// χ(0). Lemma 1 requires 0.
    pub chi_initial: [f64; 3],
    /// ĥ(0).
    pub h_initial: f64,
    /// The state-constraint mechanism (critic and penalty). Off = Case 2's control group.
    pub constraint_enabled: bool,
    /// Direction of the penalty term in (28).
    pub penalty: PenaltyMode,
    /// Nominal controller sample time h (s). The critic's delay line holds T/dt samples of
    /// the `dt` the controller is actually stepped with; a scenario requires dt = h.
    pub sample_time: f64,
    /// The paper's mechanisms removed one at a time (all off by default).
    pub ablation: FtcAblation,
    /// Which law: the paper's as printed (default) or with the engineering repairs.
    pub law: Law,
    /// |τᵢ| never exceeds this (N·m), in both laws. Default 10¹² (no practical limit); the
    /// hardened law scales its gains to it and refuses the default.
    pub moment_limit: [f64; 3],
    /// Nominal principal inertia J₀ (kg·m²) from which the hardened gains scale.
    pub nominal_inertia: [f64; 3],
    /// The vehicle's motor time constant τ_m (s), which bounds the hardened law's rate gain.
    /// The hardened law refuses 0 unless `ideal_actuators` says the motors have no lag.
    pub actuator_time_constant: f64,
    /// The motors respond at once (τ_m = 0 on purpose): what a moment-level plant such as
    /// the paper's has. Without it the hardened law refuses τ_m = 0 as a value left unset.
    pub ideal_actuators: bool,
    /// The hardened law's repairs, each switchable (read only when `law = hardened`).
    pub hardened: HardenedRepairs,
}

impl Default for FtcParams {
    fn default() -> Self {
        FtcParams {
            k1: [1.23; 3],
            ka: 1.23,
            kn: 0.8,
            eta: 0.5,
            h_leakage: 0.01,
            k_vartheta: 0.05,
            ell_gamma: 0.15,
            c_kappa: [0.23; 3],
            kb: [0.25; 3],
            discount: 0.97,
            interval: 0.1,
            critic_rate: 0.75,
            critic_leakage: 0.01,
            eta_kappa: 0.75,
            kappa_leakage: 1.0,
            actor_rate: 0.82,
            actor_leakage: 1.23,
            critic_rbf: RbfLayer::default(),
            actor_rbf: RbfLayer::default(),
            filter_time_constant: 0.02,
            chi_max: 2.5 * core::f64::consts::PI,
            chi_initial: [0.0; 3],
            h_initial: 0.0,
            constraint_enabled: true,
            penalty: PenaltyMode::AsPrinted,
            sample_time: 0.001,
            ablation: FtcAblation::default(),
            law: Law::Paper,
            moment_limit: [MOMENT_LIMIT_MAX; 3],
            nominal_inertia: [0.0; 3],
            actuator_time_constant: 0.0,
            ideal_actuators: false,
            hardened: HardenedRepairs::default(),
        }
    }
}

impl FtcParams {
    /// Our tuned gains: the winner of the grid search in `examples/tune.rs` (k₁, k_a, k_N
    /// over the same-sized grid the baseline gets), every other value the paper's.
    pub fn tuned() -> Self {
        FtcParams { k1: [4.0; 3], ka: 12.0, kn: 0.8, ..FtcParams::default() }
    }

    /// The hardened law for a vehicle of nominal inertia `inertia` (kg·m²) and moment limit
    /// `limit` (N·m) and motor time constant `actuator_time_constant` (s; 0 declares ideal
    /// actuators); every gain is the law's own default in [`HardenedRepairs`].
    pub fn hardened(inertia: [f64; 3], limit: [f64; 3], actuator_time_constant: f64) -> Self {
        FtcParams {
            law: Law::Hardened,
            moment_limit: limit,
            nominal_inertia: inertia,
            actuator_time_constant,
            ideal_actuators: actuator_time_constant == 0.0,
            ..FtcParams::default()
        }
    }

    /// The values the law runs with. The paper's law reads every field as given. The hardened
    /// law takes k₁, k_N, ℓΓ, λ, Λc and the H_c widths from [`HardenedRepairs`] (its own
    /// dimensionless defaults, so selecting it is enough) and signs its penalty; the paper's
    /// fields keep their values for a switch back.
    pub fn effective(&self) -> FtcParams {
        match self.law {
            Law::Paper => *self,
            Law::Hardened => {
                let h = &self.hardened;
                let widths = [h.critic_width; crate::types::RBF_NODES];
                let ka = self.rate_gains();
                let k1 = core::array::from_fn(|i| h.attitude_gain[i] * ka[i] / h.rate_gain[i]);
                FtcParams {
                    k1,
                    kn: h.adaptation_gain,
                    ell_gamma: h.penalty_gain,
                    discount: h.discount,
                    critic_rate: h.critic_rate,
                    critic_rbf: RbfLayer { widths, ..self.critic_rbf },
                    penalty: PenaltyMode::Signed,
                    ..*self
                }
            }
        }
    }

    /// k_a per axis (1/s): the paper's scalar on every axis, or the hardened law's own, with
    /// `actuator_bandwidth` at most [`rate_gain_ceiling`] of the motor lag (k₁ follows in the
    /// same ratio, [`FtcParams::effective`]).
    pub fn rate_gains(&self) -> [f64; 3] {
        match self.law {
            Law::Paper => [self.ka; 3],
            Law::Hardened => {
                let h = &self.hardened;
                let cap = if h.actuator_bandwidth {
                    rate_gain_ceiling(
                        h.phase_margin,
                        self.loop_lag(),
                        h.nominal_gain * (1.0 + ROBUST_SLOPE),
                    )
                } else {
                    f64::INFINITY
                };
                let noise = self.noise_caps();
                core::array::from_fn(|i| h.rate_gain[i].min(cap).min(noise[i]))
            }
        }
    }

    /// (N1) The hardened law's noise cap per axis (1/s), on k_a and on the observer's L
    /// alike: gyro noise σ_ω, through the input stage's low-pass (σ_Δ = d σ_ω on the
    /// sample-to-sample change, [`InputStageParams::rate_noise_gains`]), reaches the command
    /// as J₀ᵢ(G k_a + L)·Δω with G the lead's high-frequency gain (1 without the lead); its
    /// mean |Δτ| = √(2/π) σ per sample is held to V uᵢ h, so
    /// k_a, L ≤ V uᵢ h / (√(2/π) J₀ᵢ d σ_ω (G + 1)). Infinite with σ_ω = 0.
    pub fn noise_caps(&self) -> [f64; 3] {
        let h = &self.hardened;
        if self.law != Law::Hardened || h.gyro_noise <= 0.0 {
            return [f64::INFINITY; 3];
        }
        let dt = self.sample_time;
        let (_, d) = h.input_stage.rate_noise_gains(dt);
        let g = if self.lead_active() {
            self.actuator_time_constant / self.lead_filter_time_constant()
        } else {
            1.0
        };
        let per_unit = sqrt(2.0 / core::f64::consts::PI) * d * h.gyro_noise * (g + 1.0);
        core::array::from_fn(|i| {
            h.noise_variation * self.moment_limit[i] * dt / (self.nominal_inertia[i] * per_unit)
        })
    }

    /// The hardened law's ceiling on N(χᵢ) per axis: `max_gain`, and with
    /// `actuator_bandwidth` the gain at which the rate loop keeps half the design phase
    /// margin, [`rate_gain_ceiling`] at φ/2 over k_a; never below `nominal_gain`.
    pub fn gain_ceilings(&self) -> [f64; 3] {
        let h = &self.hardened;
        let ka = self.rate_gains();
        core::array::from_fn(|i| {
            let lag = if h.actuator_bandwidth {
                let top =
                    rate_gain_ceiling(0.5 * h.phase_margin, self.loop_lag(), 1.0 + ROBUST_SLOPE);
                top / ka[i]
            } else {
                f64::INFINITY
            };
            h.max_gain.min(lag).max(h.nominal_gain)
        })
    }

    /// τ_d = 1/(2π `lead_cutoff`) (s), the hardened lead's derivative filter.
    pub fn lead_time_constant(&self) -> f64 {
        1.0 / (2.0 * core::f64::consts::PI * self.hardened.lead_cutoff)
    }

    /// Whether the hardened law's motor lead acts: `motor_lead` on and τ_m > τ_d.
    pub fn lead_active(&self) -> bool {
        self.law == Law::Hardened
            && self.hardened.motor_lead
            && self.actuator_time_constant > self.lead_filter_time_constant()
    }

    /// τ_d = max(1/(2π `lead_cutoff`), τ_m/G), G = `lead_max_gain`: the lead's
    /// high-frequency gain τ_m/τ_d is at most G ([`HardenedRepairs::lead_max_gain`]).
    pub fn lead_filter_time_constant(&self) -> f64 {
        let g = self.hardened.lead_max_gain;
        self.lead_time_constant().max(self.actuator_time_constant / g)
    }

    /// The hardened law's delay budget (s): the input stage's low-frequency group delay
    /// ([`InputStageParams::delay`]) and half a sample for the command's hold.
    pub fn delay_budget(&self) -> f64 {
        self.hardened.input_stage.delay() + 0.5 * self.sample_time
    }

    /// The first-order lag the rate loop is sized for: τ_d where the lead cancels τ_m, else
    /// τ_m, plus the delay budget ([`FtcParams::delay_budget`]) under the hardened law.
    pub fn loop_lag(&self) -> f64 {
        let lag = if self.lead_active() {
            self.lead_filter_time_constant()
        } else {
            self.actuator_time_constant
        };
        if self.law == Law::Hardened {
            lag + self.delay_budget()
        } else {
            lag
        }
    }

    /// Number of controller samples in one interval T.
    pub fn delay_samples(&self) -> usize {
        round(self.interval / self.sample_time) as usize
    }

    /// The hardened law's refusals of a vehicle left unset: J₀ = 0 (the default), and
    /// τ_m = 0 without `ideal_actuators`.
    fn validate_vehicle(&self) -> Result<(), ParamError> {
        let names = crate::registry::find(&crate::registry::FTC, "nominal_inertia")
            .map_or(&[][..], |e| e.spec.elements);
        for (name, v) in names.iter().zip(self.nominal_inertia) {
            if v <= 0.0 {
                return Err(ParamError {
                    name,
                    value: v,
                    allowed: Range::left_open(0.0, 1e3),
                    reason: "law = hardened scales its gains to the vehicle's inertia: set \
                             nominal_inertia to the vehicle's principal inertia (kg·m²); 0 \
                             means unset",
                });
            }
        }
        if self.actuator_time_constant == 0.0 && !self.ideal_actuators {
            return Err(ParamError {
                name: "actuator_time_constant",
                value: 0.0,
                allowed: Range::left_open(0.0, 10.0),
                reason: "law = hardened sizes its rate loop to the motor lag: set \
                         actuator_time_constant to the vehicle's motor time constant (s), or \
                         ideal_actuators = true for actuators without lag",
            });
        }
        Ok(())
    }

    /// Every entry of [`crate::registry::FTC`], then the checks that tie fields together.
    pub fn validate(&self) -> Result<(), ParamError> {
        crate::registry::check_table(&crate::registry::FTC, self)?;
        // |χᵢ(0)| ≤ χ_max: the registry holds the static bound ±CHI_MAX_LIMIT.
        let chi = Range::closed(-self.chi_max, self.chi_max);
        let names = crate::registry::find(&crate::registry::FTC, "chi_initial")
            .map_or(&[][..], |e| e.spec.elements);
        for (name, v) in names.iter().zip(self.chi_initial) {
            if !chi.contains(v) {
                let reason = "|χᵢ(0)| must not exceed chi_max";
                return Err(ParamError { name, value: v, allowed: chi, reason });
            }
        }
        // The hardened law's gains are fractions of the authority: it needs the vehicle's limit.
        if self.law == Law::Hardened {
            let names = crate::registry::find(&crate::registry::FTC, "moment_limit")
                .map_or(&[][..], |e| e.spec.elements);
            for (name, v) in names.iter().zip(self.moment_limit) {
                if v >= MOMENT_LIMIT_MAX {
                    return Err(ParamError {
                        name,
                        value: v,
                        allowed: Range::left_open(0.0, MOMENT_LIMIT_MAX),
                        reason: "law = hardened scales its gains to the vehicle's moment \
                                 limit: set moment_limit to the moment the rotors can \
                                 produce about hover (N·m), below 1e12",
                    });
                }
            }
        }
        if self.law == Law::Hardened {
            self.validate_vehicle()?;
        }
        // The feedback acts only through anti-windup: connected without it, it would be ignored.
        let h = &self.hardened;
        if self.law == Law::Hardened && h.saturation_feedback && !h.anti_windup {
            return Err(ParamError {
                name: "hardened.saturation_feedback",
                value: 1.0,
                allowed: Range::closed(0.0, 0.0),
                reason: "hardened.saturation_feedback acts through anti-windup: set \
                         hardened.anti_windup = true, or saturation_feedback = false",
            });
        }
        // The lobe's top may not lie below its start.
        let hr = &self.hardened;
        if hr.max_gain < hr.nominal_gain {
            return Err(ParamError {
                name: "hardened.max_gain",
                value: hr.max_gain,
                allowed: Range::closed(hr.nominal_gain, NOMINAL_GAIN_MAX),
                reason: "hardened.max_gain must not be below hardened.nominal_gain",
            });
        }
        let n = self.interval / self.sample_time;
        let cap = CRITIC_DELAY_CAPACITY as f64;
        if !(0.5..=cap).contains(&n) {
            return Err(ParamError {
                name: "interval",
                value: self.interval,
                allowed: Range::closed(self.sample_time, cap * self.sample_time),
                reason: "T / sample_time must lie in [1, 1024]",
            });
        }
        // Explicit Euler of the leakage terms must not overshoot zero.
        if self.sample_time * self.eta * self.h_leakage >= 1.0 {
            return Err(ParamError {
                name: "h_leakage",
                value: self.h_leakage,
                allowed: Range::closed(0.0, 1.0 / (self.sample_time * self.eta.max(1e-300))),
                reason: "sample_time·η·l_ĥ must be < 1",
            });
        }
        Ok(())
    }
}

/// Mechanisms of the paper removed for the report's ablations. Every switch off by default
/// (the paper's law).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FtcAblation {
    /// Γ̂ left out of the action error: e_a = z₃ instead of z₃ + Γ̂, eqs. (42)–(43).
    pub no_gamma_in_actor: bool,
    /// No actor: f̂ = 0 in ω_a of (41) and Ŵa held at 0, eq. (43).
    pub no_actor: bool,
    /// No adaptive bound: ĥ held at ĥ(0) and the tanh robust term removed from ω_a, eq. (41).
    pub no_adaptive_bound: bool,
    /// Fixed gain (> 0): N(χ) of (41) replaced by this constant and χ held; 0 = off.
    pub fixed_gain: f64,
}

/// G of [`HardenedRepairs::lead_max_gain`] by default (`docs/paper-map.md`, "Input stage").
pub const DEFAULT_LEAD_MAX_GAIN: f64 = 6.0;
/// σ_ω of [`HardenedRepairs::gyro_noise`] by default (rad/s): a MEMS gyro sampled at 1 kHz
/// (PX4's EKF2_GYR_NOISE is 0.015).
pub const DEFAULT_GYRO_NOISE: f64 = 0.01;
/// V of [`HardenedRepairs::noise_variation`] by default (1/s): half the 5/s a smooth
/// command stays under, the rest left to the reference, the disturbance and the faults.
pub const DEFAULT_NOISE_VARIATION: f64 = 2.5;

/// Largest and default `moment_limit` (N·m): far above any command of the paper presets
/// (≤ 112 N·m), so their trajectories are unchanged.
pub const MOMENT_LIMIT_MAX: f64 = 1e12;

/// Largest N on the first lobe of (15) is about 167 (near χ = 2.9); gains stay below it.
pub const NOMINAL_GAIN_MAX: f64 = 150.0;

/// Shortfall of the allocated moment behind the command, as a share of uᵢ, above which an
/// axis counts as saturated (`saturation_feedback`): far above the round-off of an allocation
/// that realises the command (about 1e-15 uᵢ through the rotors' √ and square), far below a
/// cut that winds the adaptation up.
pub const ALLOCATION_TOLERANCE: f64 = 1e-3;

/// s_r: with `actuator_bandwidth` the robust term's slope is at most s_r k_a.
pub const ROBUST_SLOPE: f64 = 0.25;

/// Largest k_a (1/s) at which a loop N k_a/(s(τ_m s + 1)) at N = `gain` keeps the phase margin
/// `phase_margin` (degrees): G(φ)/(gain τ_m), G(φ) = cos φ/sin²φ (crossover ω τ_m = cot φ).
/// τ_m = 0: no ceiling.
pub fn rate_gain_ceiling(phase_margin: f64, time_constant: f64, gain: f64) -> f64 {
    if time_constant <= 0.0 {
        return f64::INFINITY;
    }
    let phi = phase_margin.to_radians();
    let s = crate::math::sin(phi);
    crate::math::cos(phi) / (s * s) / (gain * time_constant)
}

/// Which control law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// The paper's law, eqs. (17)–(43), as printed and read in `docs/paper-map.md`.
    #[default]
    Paper,
    /// The paper's structure with the repairs of [`HardenedRepairs`].
    Hardened,
}

/// The hardened law's repairs (each on by default, so each can be ablated) and their
/// settings. `docs/paper-map.md` says what each restores.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct HardenedRepairs {
    /// χ, Ŵa (per axis) and ĥ (any axis) are held while the command is at its limit.
    pub anti_windup: bool,
    /// χ(0) = χ₀ with N(χ₀) = `nominal_gain`, instead of N(χ(0)) = 0.
    pub nussbaum_start: bool,
    /// χ kept in [χ₀, χ_max] on the first lobe of (15), where N > 0 and rises with χ;
    /// N(χ_max) = `max_gain`.
    pub nussbaum_lobe: bool,
    /// χ̇ᵢ = 0 while |z₃ᵢ| < `dead_zone`, and ĥ̇ = 0 while every |z₃ᵢ| < `dead_zone`.
    pub chi_dead_zone: bool,
    /// Γ̂ ≥ 0: each column of Ŵc projected onto ŴcᵀH_c ≥ 0 after its update.
    pub critic_projection: bool,
    /// Critic and penalty in units of the boundary bᵢ: x_c = z₁ᵢ/√c_κᵢ = γᵢ/bᵢ in (21), κ
    /// of (18) ramped from `reward_margin`·bᵢ, penalty ℓΓ sign(z₁ᵢ) k₁ᵢ bᵢ min(Γ̂ᵢ/Γ_full, 1).
    pub critic_scaling: bool,
    /// τ = J₀ N(χ) ω_a (k₁, k_a are bandwidths in 1/s) and χ̇ scaled by J₀/u_max.
    pub gain_scaling: bool,
    /// N(χ₀), the gain at start.
    pub nominal_gain: f64,
    /// N at the top of the lobe.
    pub max_gain: f64,
    /// Dead zone on |z₃ᵢ| (rad/s).
    pub dead_zone: f64,
    /// m: with `critic_scaling`, κ of (18) rises from 0 at |γᵢ| = m bᵢ to 1 at bᵢ (1: as printed).
    pub reward_margin: f64,
    /// With `critic_scaling`: for a reference inside the set at rᵢ = |γcᵢ|/bᵢ < 1, κ rises
    /// from max(m, (1 + rᵢ)/2) instead of m, so that holding a reference near the boundary
    /// is not a cost (no steady-state bias), only an excursion past it is.
    pub reward_past_reference: bool,
    /// k_a of (41) at most G(φ)/(N₀(1 + s_r)τ_m) with G(φ) = cos φ/sin²φ, the loop gain at
    /// which a first-order actuator lag τ_m leaves the phase margin φ (`phase_margin`);
    /// k₁ scales with it; N(χ) at most the gain that leaves φ/2; the robust term's slope
    /// Ψĥ/ϑ at most s_r k_a (ϑᵢ ≥ Ψĥ/(s_r k_aᵢ)).
    pub actuator_bandwidth: bool,
    /// φ (degrees): the rate loop's phase margin at the nominal gain.
    pub phase_margin: f64,
    /// χ̇ᵢ gets −σ(χᵢ − χ₀) (σ-modification): N comes back to its start once the error is
    /// inside the dead zone.
    pub gain_return: bool,
    /// σ (1/s) of `gain_return`.
    pub gain_return_rate: f64,
    /// The reference passes a critically damped model (s + ω_r)³ (`reference_bandwidth`, at
    /// most 1/τ_m and sized to the authority) starting at the measured attitude; (28) tracks
    /// its r, ṙ, τ gets J₀ℜ⁻¹(r̈ + τ_m r⃛), and the yaw error is wrapped to [−π, π).
    pub reference_shaping: bool,
    /// With `reference_shaping` and the constraint on: the model's target is kept within
    /// ±`GOVERNOR_SHARE`·bᵢ (a reference governor), so a reference outside the set is held
    /// just inside it without relying on the critic; references inside pass unchanged.
    pub reference_governor: bool,
    /// ω_r (1/s) of `reference_shaping` before its caps.
    pub reference_bandwidth: f64,
    /// A disturbance estimate d̂ (observer of J₀ω̇ = τ_a − ω×J₀ω + d, τ_a the command through
    /// the actuator lag τ_m) subtracted from τ, within ±`disturbance_share`·u_max.
    pub disturbance_observer: bool,
    /// L (1/s), the observer's bandwidth, at most 1/τ of the loop's lag and 0.5/h.
    pub observer_bandwidth: f64,
    /// Largest |d̂ᵢ| as a share of uᵢ.
    pub disturbance_share: f64,
    /// The rate law's feedback ω_a passes a lead (1 + τ_m s)/(1 + τ_d s) that cancels the
    /// motor lag τ_m, leaving the derivative filter τ_d = 1/(2π `lead_cutoff`) in the rate
    /// loop: the phase-margin ceilings of `actuator_bandwidth` then use τ_d instead of τ_m.
    /// Acts only when τ_m > τ_d.
    pub motor_lead: bool,
    /// Cut-off (Hz) of the lead's derivative filter, as a flight stack's D-term low-pass.
    pub lead_cutoff: f64,
    /// G: the lead's high-frequency gain τ_m/τ_d is at most G, so τ_d ≥ τ_m/G. The lead
    /// multiplies the measurement noise above 1/(2π τ_d) by τ_m/τ_d; `docs/paper-map.md`,
    /// "Input stage", derives the default from the noise and filters in use.
    pub lead_max_gain: f64,
    /// The flight stack's input stage the law reads its sensors through
    /// ([`crate::input_stage`]).
    pub input_stage: InputStageParams,
    /// σ_ω: the gyro's white noise per sample (rad/s, 1 σ) the gains are sized for
    /// ([`FtcParams::noise_caps`]); 0 = no cap.
    pub gyro_noise: f64,
    /// V: the command variation (limits per second, per axis) that noise may cause.
    pub noise_variation: f64,
    /// With `reference_governor`: the heading is bounded too (the governor and the critic
    /// act on yaw). Off by default: roll and pitch only, so the vehicle can turn.
    pub yaw_bound: bool,
    /// Limit shaped like an X quadrotor's rotors: |τx|/ux + |τy|/uy ≤ 1 (roll and pitch
    /// scaled together), yaw gets what is left, |τz| ≤ uz(1 − |τx|/ux − |τy|/uy). Off by
    /// default: a moment-level plant (Case 2's box limits) is not shaped so; on for a rotor
    /// vehicle whose `moment_limit` is the authority about hover (the family presets).
    pub allocation_limit: bool,
    /// With `anti_windup`: axis i also counts as at its limit while the allocator's realised
    /// moment ([`super::Ftc::set_allocated`]) fell short of the last command by more than
    /// [`ALLOCATION_TOLERANCE`]·uᵢ. Off by default (nothing connected).
    pub saturation_feedback: bool,
    /// k₁ of (28) under this law (1/s, a bandwidth with `gain_scaling`).
    pub attitude_gain: [f64; 3],
    /// k_a of (41) per axis under this law (1/s).
    pub rate_gain: [f64; 3],
    /// k_N of (41) under this law (χ̇ in fractions of the authority with `gain_scaling`).
    pub adaptation_gain: f64,
    /// ℓΓ of (28) under this law: 1 = the largest penalty is k₁ᵢ bᵢ.
    pub penalty_gain: f64,
    /// λ of (17) under this law.
    pub discount: f64,
    /// Λc of (25) under this law: Γ̂ learns within about a second (the rate scales with
    /// (1 − λ)²).
    pub critic_rate: f64,
    /// Width of every H_c node of (21) under this law, in units of the boundary b.
    pub critic_width: f64,
}

impl Default for HardenedRepairs {
    fn default() -> Self {
        HardenedRepairs {
            anti_windup: true,
            nussbaum_start: true,
            nussbaum_lobe: true,
            chi_dead_zone: true,
            critic_projection: true,
            critic_scaling: true,
            gain_scaling: true,
            nominal_gain: 1.0,
            max_gain: 10.0,
            dead_zone: 0.3,
            reward_margin: 0.8,
            reward_past_reference: true,
            actuator_bandwidth: true,
            phase_margin: 60.0,
            gain_return: true,
            gain_return_rate: 0.5,
            allocation_limit: false,
            motor_lead: true,
            lead_cutoff: 30.0,
            lead_max_gain: DEFAULT_LEAD_MAX_GAIN,
            input_stage: InputStageParams::flight_stack(),
            gyro_noise: DEFAULT_GYRO_NOISE,
            noise_variation: DEFAULT_NOISE_VARIATION,
            yaw_bound: false,
            saturation_feedback: false,
            disturbance_observer: true,
            observer_bandwidth: 100.0,
            disturbance_share: 1.0,
            reference_shaping: true,
            reference_governor: true,
            reference_bandwidth: 20.0,
            attitude_gain: [12.0; 3],
            rate_gain: [50.0; 3],
            adaptation_gain: 20.0,
            penalty_gain: 1.0,
            discount: 0.6,
            critic_rate: 100.0,
            critic_width: 1.0,
        }
    }
}
