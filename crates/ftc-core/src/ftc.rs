//! The adaptive fault-tolerant controller of Section 4, eqs. (17)–(43).
//!
//! Outer loop: backstepping on the Euler kinematics with the critic's state-constraint
//! penalty (28). Inner loop: the rate law (41) with the adaptive bound ĥ, the tanh robust
//! term, the actor network (42)–(43) and one Nussbaum gain per axis (15).

use crate::error::{ParamError, Range, UpdateError};
use crate::inertia::{regressor, regressor_inf_norm};
use crate::kinematics::euler_rate_matrices;
use crate::math::{exp, ln, pow, round, sqrt, tanh};
use crate::nussbaum::{clamp_chi, nussbaum};
use crate::rbf::{RbfEval, RbfLayer};
use crate::types::{
    check_update_inputs, Features, Measurement, Moments, Reference, UpdateInputs, Vec3, Weights,
};
use serde::{Deserialize, Serialize};

/// Capacity of the critic's delay line: T / sample_time may not exceed it.
pub const CRITIC_DELAY_CAPACITY: usize = 1024;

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
    /// Nominal controller sample time h (s); sets the critic delay T/h.
    pub sample_time: f64,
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
        }
    }
}

impl FtcParams {
    /// Our tuned gains: the winner of the grid search in `examples/tune.rs` (k₁, k_a, k_N
    /// over the same-sized grid the baseline gets), every other value the paper's.
    pub fn tuned() -> Self {
        FtcParams { k1: [4.0; 3], ka: 12.0, kn: 0.8, ..FtcParams::default() }
    }

    /// Number of controller samples in one interval T.
    pub fn delay_samples(&self) -> usize {
        round(self.interval / self.sample_time) as usize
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
    /// Whether a χ hit ±χ_max this update.
    pub chi_clamped: bool,
    /// Adaptive-state updates refused because a new value was not finite (cumulative).
    pub rejected_updates: u32,
    /// Updates refused because an input was not finite (cumulative).
    pub rejected_inputs: u32,
}

/// The controller. Fixed-size, no heap; construct once, `update` every sample.
#[derive(Debug, Clone)]
pub struct Ftc {
    params: FtcParams,
    critic: RbfEval,
    actor: RbfEval,
    delay: usize,
    cost_weights: [f64; CRITIC_DELAY_CAPACITY],
    cost_shift: f64,
    /// Cache of the command filter's 1 − e^{−dt/τ_f} for the last (dt, τ_f): a pure function
    /// of its key, not state (the sample time rarely changes between updates).
    filter_gain_cache: (f64, f64, f64),
    // --- state ---
    critic_weights: Weights,
    actor_weights: Weights,
    kappa_hat: Vec3,
    chi: Vec3,
    h_hat: f64,
    filtered_omega_c: Vec3,
    interval_cost: Vec3,
    history_features: [Features; CRITIC_DELAY_CAPACITY],
    history_reward: [[f64; 3]; CRITIC_DELAY_CAPACITY],
    head: usize,
    samples: u64,
    last_output: Vec3,
    status: FtcStatus,
}

impl Ftc {
    pub fn new(params: FtcParams) -> Result<Self, ParamError> {
        params.validate()?;
        let delay = params.delay_samples().max(1);
        let mut cost_weights = [0.0; CRITIC_DELAY_CAPACITY];
        for (i, w) in cost_weights.iter_mut().enumerate().take(delay) {
            // wᵢ = λ^{1 − i/N}: weight of the sample i steps old in c(t) (eq. 19, as read in paper-notes).
            *w = pow(params.discount, 1.0 - i as f64 / delay as f64);
        }
        let mut c = Ftc {
            params,
            critic: RbfEval::new(&params.critic_rbf),
            actor: RbfEval::new(&params.actor_rbf),
            delay,
            cost_weights,
            cost_shift: pow(params.discount, -1.0 / delay as f64),
            filter_gain_cache: (f64::NAN, f64::NAN, f64::NAN),
            critic_weights: Weights::zeros(),
            actor_weights: Weights::zeros(),
            kappa_hat: Vec3::zeros(),
            chi: Vec3::zeros(),
            h_hat: 0.0,
            filtered_omega_c: Vec3::zeros(),
            interval_cost: Vec3::zeros(),
            history_features: [Features::zeros(); CRITIC_DELAY_CAPACITY],
            history_reward: [[0.0; 3]; CRITIC_DELAY_CAPACITY],
            head: 0,
            samples: 0,
            last_output: Vec3::zeros(),
            status: FtcStatus::default(),
        };
        c.reset();
        Ok(c)
    }

    /// Back to the initial adaptive states (χ(0), ĥ(0), zero weights, empty history).
    pub fn reset(&mut self) {
        self.critic_weights = Weights::zeros();
        self.actor_weights = Weights::zeros();
        self.kappa_hat = Vec3::zeros();
        self.chi = Vec3::from(self.params.chi_initial);
        self.h_hat = self.params.h_initial;
        self.filtered_omega_c = Vec3::zeros();
        self.interval_cost = Vec3::zeros();
        self.head = 0;
        self.samples = 0;
        self.last_output = Vec3::zeros();
        self.status = FtcStatus {
            nussbaum_state: self.chi.into(),
            bound_estimate: self.h_hat,
            ..FtcStatus::default()
        };
        for i in 0..3 {
            self.status.nussbaum_gain[i] = nussbaum(self.chi[i]);
        }
    }

    pub fn params(&self) -> &FtcParams {
        &self.params
    }

    /// Replace the gains live (browser sliders). Adaptive states are kept; changing
    /// `interval`, `sample_time` or the RBF layers restarts the critic history.
    pub fn set_params(&mut self, params: FtcParams) -> Result<(), ParamError> {
        let fresh = Ftc::new(params)?;
        let restart_history = fresh.delay != self.delay
            || params.critic_rbf != self.params.critic_rbf
            || params.discount != self.params.discount;
        self.params = params;
        self.critic = fresh.critic;
        self.actor = fresh.actor;
        self.cost_weights = fresh.cost_weights;
        self.cost_shift = fresh.cost_shift;
        self.delay = fresh.delay;
        if restart_history {
            self.samples = 0;
            self.head = 0;
            self.interval_cost = Vec3::zeros();
        }
        for i in 0..3 {
            self.chi[i] = clamp_chi(self.chi[i], params.chi_max);
        }
        Ok(())
    }

    pub fn status(&self) -> &FtcStatus {
        &self.status
    }

    /// Ŵc, critic weights, eq. (22).
    pub fn critic_weights(&self) -> &Weights {
        &self.critic_weights
    }
    /// Ŵa, actor weights, eq. (39).
    pub fn actor_weights(&self) -> &Weights {
        &self.actor_weights
    }

    /// One control update: measurement and reference at the sample instant, `dt` the time
    /// since the last update (s). Returns the commanded moments τ of (41). A non-finite input
    /// is refused and leaves the state untouched.
    pub fn update(
        &mut self,
        meas: &Measurement,
        reference: &Reference,
        dt: f64,
    ) -> Result<Moments, UpdateError> {
        let UpdateInputs { gamma, omega, gamma_c, gamma_c_dot } =
            check_update_inputs(meas, reference, dt).inspect_err(|e| {
                if matches!(e, UpdateError::NonFiniteInput { .. }) {
                    self.status.rejected_inputs = self.status.rejected_inputs.saturating_add(1);
                }
            })?;
        let pr = self.params;

        // Coordinates: z₁ = γ/k_b, z₂ = γ − γc.
        let z1 = gamma.component_div(&Vec3::from(pr.kb));
        let z2 = gamma - gamma_c;
        let (rm, guard, rm_inv) = euler_rate_matrices(&gamma);

        // ---- Critic, eqs. (18)–(25) ----
        let reward = Vec3::from_fn(|i, _| if z1[i] * z1[i] > pr.c_kappa[i] { 1.0 } else { 0.0 });
        let mut gamma_hat = Vec3::zeros();
        let mut penalty = Vec3::zeros();
        let mut td = Vec3::zeros();
        let mut new_critic = self.critic_weights;
        let mut new_kappa = self.kappa_hat;
        let mut new_cost = self.interval_cost;
        if pr.constraint_enabled {
            let h_now = self.critic.features(&z1);
            let (h_old, r_old) = if self.samples < self.delay as u64 {
                // History not yet one interval long: treat the state as constant before t = 0.
                (h_now, [0.0; 3])
            } else {
                (self.history_features[self.head], self.history_reward[self.head])
            };
            // c(t) = ∫_{t−T}^{t} λ^{(ζ−t+T)/T} κ dζ, shifted by one sample (exact recursion).
            let hs = pr.sample_time;
            let w_new = self.cost_weights[0];
            let w_old = self.cost_weights[self.delay - 1];
            for i in 0..3 {
                new_cost[i] = hs * w_new * reward[i]
                    + self.cost_shift * (self.interval_cost[i] - hs * w_old * r_old[i]);
                if new_cost[i] < 0.0 {
                    new_cost[i] = 0.0; // the max{0, ·} of (19)
                }
            }
            // ΔH = λ H(x_c(t)) − H(x_c(t−T)), eq. (24) as read in paper-notes.
            let dh = h_now * pr.discount - h_old;
            gamma_hat = self.critic_weights.transpose() * h_now;
            // e = κ̂c + Ŵcᵀ ΔH, eq. (24) with κ̂c standing for c.
            td = self.kappa_hat + self.critic_weights.transpose() * dh;
            // Ŵc update, eq. (25) with Ŵc for W̃c.
            let dw = -(dh * td.transpose()) * pr.critic_rate
                - self.critic_weights * (pr.critic_leakage * pr.critic_rate);
            new_critic = self.critic_weights + dw * dt;
            // κ̂c: adaptive low-pass of the measured cost, plus the coupling term of (25).
            let coupling = pr.ell_gamma * z2.dot(&gamma_hat);
            let dk = (new_cost - self.kappa_hat) * (pr.eta_kappa * pr.kappa_leakage)
                - Vec3::repeat(pr.eta_kappa * coupling);
            new_kappa = self.kappa_hat + dk * dt;
            // Penalty of (28): ℓΓ Γ̂ (pᵀκ̂c).
            let scale = pr.ell_gamma * self.kappa_hat.sum();
            penalty = match pr.penalty {
                PenaltyMode::AsPrinted => gamma_hat * scale,
                PenaltyMode::Signed => Vec3::from_fn(|i, _| signum(z1[i]) * gamma_hat[i] * scale),
            };
            // Store the present sample at the slot that held the one T ago.
            self.history_features[self.head] = h_now;
            self.history_reward[self.head] = reward.into();
        }

        // ---- Virtual control (28) and the command filter ----
        let omega_c = rm_inv * (-(Vec3::from(pr.k1).component_mul(&z2)) + gamma_c_dot - penalty);
        if self.samples == 0 {
            self.filtered_omega_c = omega_c;
        }
        let omega_c_dot = (omega_c - self.filtered_omega_c) / pr.filter_time_constant;
        let (cached_dt, cached_tf, cached_gain) = self.filter_gain_cache;
        let filter_gain = if cached_dt == dt && cached_tf == pr.filter_time_constant {
            cached_gain
        } else {
            let g = 1.0 - exp(-dt / pr.filter_time_constant);
            self.filter_gain_cache = (dt, pr.filter_time_constant, g);
            g
        };
        let new_filtered = self.filtered_omega_c + (omega_c - self.filtered_omega_c) * filter_gain;

        // ---- Rate loop (34)–(41) ----
        let z3 = omega - omega_c;
        let s = regressor(&omega, &omega_c_dot);
        let psi = s.norm();
        let vartheta = pr.k_vartheta / (1.0 + regressor_inf_norm(&s));
        let robust = Vec3::from_fn(|i, _| tanh(z3[i] / vartheta));
        let phi = self.actor.features(&z3);
        let f_hat = self.actor_weights.transpose() * phi;
        let omega_a = -z3 * pr.ka - robust * (psi * self.h_hat) - rm.transpose() * z2 - f_hat;
        let n_gain = Vec3::from_fn(|i, _| nussbaum(self.chi[i]));
        let tau = n_gain.component_mul(&omega_a);

        // ---- Adaptive laws (41), (43) ----
        let chi_dot = -z3.component_mul(&omega_a) * pr.kn;
        let mut clamped = false;
        let new_chi = Vec3::from_fn(|i, _| {
            let raw = self.chi[i] + chi_dot[i] * dt;
            let c = clamp_chi(raw, pr.chi_max);
            clamped |= c != raw;
            c
        });
        let new_h =
            self.h_hat + (pr.eta * psi * z3.dot(&robust) - pr.eta * pr.h_leakage * self.h_hat) * dt;
        // Ŵa' = Λa φa (z₃ + Γ̂)ᵀ − k_a Λa Ŵa, eq. (43) with the action error (42).
        let ea = z3 + gamma_hat;
        let new_actor = self.actor_weights
            + ((phi * ea.transpose()) * pr.actor_rate
                - self.actor_weights * (pr.actor_leakage * pr.actor_rate))
                * dt;

        // ---- Commit only finite values (keep the last good one otherwise) ----
        let mut rejected = 0u32;
        commit_vec(&mut self.chi, new_chi, &mut rejected);
        if new_h.is_finite() {
            self.h_hat = new_h.max(0.0);
        } else {
            rejected += 1;
        }
        commit_mat(&mut self.actor_weights, new_actor, &mut rejected);
        commit_mat(&mut self.critic_weights, new_critic, &mut rejected);
        commit_vec(&mut self.kappa_hat, new_kappa, &mut rejected);
        commit_vec(&mut self.interval_cost, new_cost, &mut rejected);
        commit_vec(&mut self.filtered_omega_c, new_filtered, &mut rejected);
        let out = if tau.iter().all(|v| v.is_finite()) {
            tau
        } else {
            rejected += 1;
            self.last_output
        };
        self.last_output = out;
        if pr.constraint_enabled {
            // head < delay always (set_state reduces it), so a compare replaces the division.
            self.head = if self.head + 1 >= self.delay { 0 } else { self.head + 1 };
            self.samples += 1;
            if self.samples % self.delay as u64 == 0 {
                self.resum_cost();
            }
        } else {
            self.samples += 1;
        }

        let st = &mut self.status;
        st.nussbaum_state = self.chi.into();
        st.nussbaum_gain = n_gain.into();
        st.bound_estimate = self.h_hat;
        st.gamma_hat = gamma_hat.into();
        st.kappa_hat = self.kappa_hat.into();
        st.interval_cost = self.interval_cost.into();
        st.td_error = td.into();
        st.violation = [reward[0] > 0.0, reward[1] > 0.0, reward[2] > 0.0];
        st.constraint_measure = z1.dot(&z1);
        st.z2 = z2.into();
        st.z3 = z3.into();
        st.omega_c = omega_c.into();
        st.omega_c_dot = omega_c_dot.into();
        st.penalty = penalty.into();
        st.psi = psi;
        st.vartheta = vartheta;
        st.actor_output = f_hat.into();
        st.omega_a = omega_a.into();
        st.kinematics_guard = guard;
        st.chi_clamped = clamped;
        st.rejected_updates = st.rejected_updates.saturating_add(rejected);
        Ok(Moments::from_vec(&out))
    }

    /// Recompute c(t) exactly from the reward history (removes recursion round-off).
    fn resum_cost(&mut self) {
        let n = self.delay;
        let hs = self.params.sample_time;
        let mut c = Vec3::zeros();
        // The newest sample sits just before `head`; age i lives at head − 1 − i.
        for i in 0..n {
            let idx = (self.head + n - 1 - i) % n;
            let r = self.history_reward[idx];
            for k in 0..3 {
                c[k] += hs * self.cost_weights[i] * r[k];
            }
        }
        self.interval_cost = c;
    }

    /// The full internal state, for FMU get/set/serialize. Order is documented in
    /// [`FtcState`].
    pub fn state(&self) -> FtcState {
        FtcState {
            critic_weights: self.critic_weights,
            actor_weights: self.actor_weights,
            kappa_hat: self.kappa_hat,
            chi: self.chi,
            h_hat: self.h_hat,
            filtered_omega_c: self.filtered_omega_c,
            interval_cost: self.interval_cost,
            history_features: self.history_features,
            history_reward: self.history_reward,
            head: self.head,
            samples: self.samples,
            last_output: self.last_output,
            status: self.status,
        }
    }

    /// Restore a state taken by [`Ftc::state`] from a controller with the same parameters.
    pub fn set_state(&mut self, s: &FtcState) {
        self.critic_weights = s.critic_weights;
        self.actor_weights = s.actor_weights;
        self.kappa_hat = s.kappa_hat;
        self.chi = s.chi;
        self.h_hat = s.h_hat;
        self.filtered_omega_c = s.filtered_omega_c;
        self.interval_cost = s.interval_cost;
        self.history_features = s.history_features;
        self.history_reward = s.history_reward;
        self.head = s.head % self.delay;
        self.samples = s.samples;
        self.last_output = s.last_output;
        self.status = s.status;
    }
}

/// Snapshot of every adaptive and filter state of [`Ftc`].
#[derive(Debug, Clone, PartialEq)]
pub struct FtcState {
    pub critic_weights: Weights,
    pub actor_weights: Weights,
    pub kappa_hat: Vec3,
    pub chi: Vec3,
    pub h_hat: f64,
    pub filtered_omega_c: Vec3,
    pub interval_cost: Vec3,
    pub history_features: [Features; CRITIC_DELAY_CAPACITY],
    pub history_reward: [[f64; 3]; CRITIC_DELAY_CAPACITY],
    pub head: usize,
    pub samples: u64,
    pub last_output: Vec3,
    pub status: FtcStatus,
}

impl FtcState {
    /// Every f64 of the state in a fixed order (for serialisation), then `head`, `samples`.
    pub fn for_each_f64(&self, mut f: impl FnMut(f64)) {
        self.critic_weights.iter().for_each(|v| f(*v));
        self.actor_weights.iter().for_each(|v| f(*v));
        self.kappa_hat.iter().for_each(|v| f(*v));
        self.chi.iter().for_each(|v| f(*v));
        f(self.h_hat);
        self.filtered_omega_c.iter().for_each(|v| f(*v));
        self.interval_cost.iter().for_each(|v| f(*v));
        self.history_features.iter().for_each(|h| h.iter().for_each(|v| f(*v)));
        self.history_reward.iter().for_each(|r| r.iter().for_each(|v| f(*v)));
        self.last_output.iter().for_each(|v| f(*v));
    }
}

fn signum(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

fn commit_vec(dst: &mut Vec3, new: Vec3, rejected: &mut u32) {
    if new.iter().all(|v| v.is_finite()) {
        *dst = new;
    } else {
        *rejected += 1;
    }
}

fn commit_mat(dst: &mut Weights, new: Weights, rejected: &mut u32) {
    if new.iter().all(|v| v.is_finite()) {
        *dst = new;
    } else {
        *rejected += 1;
    }
}

/// Closed-form interval cost of (20) for a violation lasting the whole interval:
/// T(λ − 1)/ln λ.
pub fn full_interval_cost(interval: f64, discount: f64) -> f64 {
    interval * (discount - 1.0) / ln(discount)
}

/// The constraint boundary on |γᵢ|: k_bᵢ √c_κᵢ (rad).
pub fn constraint_boundary(p: &FtcParams) -> [f64; 3] {
    [p.kb[0] * sqrt(p.c_kappa[0]), p.kb[1] * sqrt(p.c_kappa[1]), p.kb[2] * sqrt(p.c_kappa[2])]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rbf::RbfLayer;

    fn meas(att: [f64; 3]) -> Measurement {
        Measurement { attitude: att, rates: [0.0; 3] }
    }

    #[test]
    fn td_error_hand_computed() {
        // Widths 1e6 make every feature 1 to 1e-11, so Ŵcᵀ H = Σⱼ W_j = 0.7 per axis.
        let p = FtcParams {
            critic_rbf: RbfLayer { widths: [1e6; 7], ..RbfLayer::default() },
            ..FtcParams::default()
        };
        let mut c = Ftc::new(p).unwrap();
        c.critic_weights = Weights::from_element(0.1);
        c.kappa_hat = Vec3::new(0.2, 0.0, 0.0);
        c.update(&meas([0.01, 0.0, 0.0]), &Reference::default(), 0.001).unwrap();
        // First sample: H(t−T) = H(t), so e = κ̂c + (λ − 1) Ŵcᵀ H = 0.2 − 0.03·0.7.
        let td = c.status().td_error;
        assert!((td[0] - 0.179).abs() < 1e-9, "{td:?}");
        assert!((td[1] + 0.021).abs() < 1e-9);
        assert!((c.status().gamma_hat[2] - 0.7).abs() < 1e-9);
    }

    #[test]
    fn interval_cost_matches_eq20_for_a_full_violation() {
        let p = FtcParams::default();
        let mut c = Ftc::new(p).unwrap();
        // roll = 0.2 rad: z₁ = 0.8, z₁² = 0.64 > c_κ = 0.23 → κ = 1 on roll only.
        for _ in 0..(3 * p.delay_samples()) {
            c.update(
                &meas([0.2, 0.0, 0.0]),
                &Reference { attitude: [0.2, 0.0, 0.0], rate: [0.0; 3] },
                p.sample_time,
            )
            .unwrap();
        }
        let want = full_interval_cost(p.interval, p.discount); // T(λ−1)/ln λ = 0.098492…
        assert!((want - 0.0984921).abs() < 1e-6);
        let got = c.status().interval_cost;
        // The discrete sum differs from the integral by about h/(2T) = 0.5 %.
        assert!((got[0] - want).abs() / want < 0.01, "{got:?} vs {want}");
        assert_eq!(got[1], 0.0);
        assert!(c.status().violation[0] && !c.status().violation[1]);
    }

    /// Γ̂ rises while z₁ᵢ² > c_κ and decays after the state returns inside (paper-notes).
    fn rise_and_decay(p: FtcParams, outside_s: f64, inside_s: f64) -> (f64, f64, f64) {
        let mut c = Ftc::new(p).unwrap();
        let h = p.sample_time;
        let r = Reference::default();
        let n_out = (outside_s / h) as usize;
        let mut early = 0.0;
        for k in 0..n_out {
            c.update(&meas([0.2, 0.0, 0.0]), &r, h).unwrap();
            if k == n_out / 10 {
                early = c.status().gamma_hat[0];
            }
        }
        let peak = c.status().gamma_hat[0];
        for _ in 0..((inside_s / h) as usize) {
            c.update(&meas([0.0, 0.0, 0.0]), &r, h).unwrap();
        }
        (early, peak, c.status().gamma_hat[0])
    }

    #[test]
    fn gamma_hat_rises_outside_and_decays_inside_paper_values() {
        // With the paper's values the mechanism is slow (flat features, ΔH ≈ (λ−1)H):
        // Γ̂ grows by ~1e-2 per second of violation and decays on a ~100 s scale.
        let (early, peak, after) = rise_and_decay(FtcParams::default(), 5.0, 300.0);
        assert!(early > 0.0 && peak > 2.0 * early, "early {early}, peak {peak}");
        assert!(after < 0.5 * peak, "peak {peak}, after {after}");
    }

    #[test]
    fn gamma_hat_rises_outside_and_decays_inside_active_critic() {
        let p = FtcParams {
            critic_rate: 50.0,
            critic_rbf: RbfLayer { widths: [0.5; 7], ..RbfLayer::default() },
            kappa_leakage: 20.0,
            ..FtcParams::default()
        };
        let (early, peak, after) = rise_and_decay(p, 2.0, 10.0);
        assert!(early > 0.0 && peak > 2.0 * early, "early {early}, peak {peak}");
        assert!(after < 0.2 * peak, "peak {peak}, after {after}");
    }

    #[test]
    fn penalty_direction_as_printed_and_signed() {
        // Violation on the negative side: the printed penalty pushes ω_c the same way
        // (negative roll rate, i.e. further out); the signed one pushes back inside.
        for (mode, sign) in [(PenaltyMode::AsPrinted, -1.0), (PenaltyMode::Signed, 1.0)] {
            let p = FtcParams {
                penalty: mode,
                critic_rate: 50.0,
                critic_rbf: RbfLayer { widths: [0.5; 7], ..RbfLayer::default() },
                ..FtcParams::default()
            };
            let mut c = Ftc::new(p).unwrap();
            let r = Reference { attitude: [-0.2, 0.0, 0.0], rate: [0.0; 3] };
            for _ in 0..2000 {
                c.update(&meas([-0.2, 0.0, 0.0]), &r, 0.001).unwrap();
            }
            // z₂ = 0, so ω_c = −ℜ⁻¹ penalty; its roll component has the penalty's opposite sign.
            let wc = c.status().omega_c[0];
            assert!(wc * sign > 0.0, "{mode:?}: ω_c,x = {wc}");
        }
    }

    #[test]
    fn zero_error_gives_zero_moment_and_first_command_is_zero() {
        let mut c = Ftc::new(FtcParams::default()).unwrap();
        let m = c.update(&meas([0.0; 3]), &Reference::default(), 0.001).unwrap();
        assert_eq!(m, Moments::default());
        // χ(0) = 0 → N = 0 → the first command is zero whatever the error.
        let mut c = Ftc::new(FtcParams::default()).unwrap();
        let m = c.update(&meas([0.1, -0.2, 0.3]), &Reference::default(), 0.001).unwrap();
        assert_eq!(m, Moments::default());
    }

    #[test]
    fn non_finite_input_is_refused_and_state_kept() {
        let mut c = Ftc::new(FtcParams::default()).unwrap();
        for _ in 0..10 {
            c.update(&meas([0.1, 0.0, 0.0]), &Reference::default(), 0.001).unwrap();
        }
        let before = c.state();
        let e = c
            .update(
                &Measurement { attitude: [0.1, f64::NAN, 0.0], rates: [0.0; 3] },
                &Reference::default(),
                0.001,
            )
            .unwrap_err();
        assert!(
            matches!(e, UpdateError::NonFiniteInput { field: "pitch", value } if value.is_nan())
        );
        assert!(e.to_string().contains("pitch"));
        assert_eq!(
            c.update(&meas([0.0; 3]), &Reference::default(), 0.0).unwrap_err(),
            UpdateError::InvalidStep { dt: 0.0 }
        );
        let after = c.state();
        assert_eq!(before.chi, after.chi);
        assert_eq!(before.critic_weights, after.critic_weights);
        assert_eq!(c.status().rejected_inputs, 1);
    }

    #[test]
    fn validate_names_parameter_and_range() {
        for (p, name) in [
            (FtcParams { discount: 1.0, ..FtcParams::default() }, "discount"),
            (FtcParams { interval: 0.0, ..FtcParams::default() }, "interval"),
            (FtcParams { ka: -1.0, ..FtcParams::default() }, "ka"),
            (FtcParams { kb: [0.25, 0.0, 0.25], ..FtcParams::default() }, "kb[1]"),
            (FtcParams { c_kappa: [0.23, 0.23, -0.1], ..FtcParams::default() }, "c_kappa[2]"),
            (FtcParams { interval: 5.0, ..FtcParams::default() }, "interval"),
            (FtcParams { chi_max: 40.0, ..FtcParams::default() }, "chi_max"),
        ] {
            let e = Ftc::new(p).unwrap_err();
            assert_eq!(e.name, name);
            let m = e.to_string();
            assert!(m.contains(name) && m.contains("allowed range"), "{m}");
        }
    }

    #[test]
    fn chi_stays_inside_its_bound_under_persistent_error() {
        let p = FtcParams { chi_max: 4.0, kn: 100.0, ..FtcParams::default() };
        let mut c = Ftc::new(p).unwrap();
        for _ in 0..20000 {
            let m = c
                .update(
                    &Measurement { attitude: [1.0, -1.0, 2.0], rates: [5.0, -5.0, 5.0] },
                    &Reference::default(),
                    0.001,
                )
                .unwrap();
            assert!(m.to_array().iter().all(|v| v.is_finite()));
        }
        assert!(c.status().nussbaum_state.iter().all(|x| x.abs() <= 4.0));
        assert!(c.status().chi_clamped);
    }
}
