//! The critic and the state constraint, eqs. (17)–(25): reward, interval cost c(t), TD
//! error, Ŵc and κ̂c, and the penalty of (28) built from them.

use super::params::{FtcParams, PenaltyMode};
use super::{Coordinates, Ftc, CRITIC_DELAY_CAPACITY};
use crate::math::{ln, round, sqrt};
use crate::types::{Vec3, Weights};

/// What one critic update produces: Γ̂, the penalty of (28) and the new critic states.
pub(super) struct CriticStep {
    /// 1 where z₁ᵢ² > c_κᵢ (outside the set), else 0.
    pub violation: Vec3,
    /// Γ̂ = Ŵcᵀ H_c(z₁), eq. (22).
    pub gamma_hat: Vec3,
    /// ℓΓ Γ̂ (pᵀκ̂c), the penalty of (28).
    pub penalty: Vec3,
    /// e of (24).
    pub td: Vec3,
    pub critic: Weights,
    pub kappa: Vec3,
    pub cost: Vec3,
}

/// Samples in one interval T for the step `dt`: round(T/dt) in [1, CRITIC_DELAY_CAPACITY].
pub(super) fn delay_for(interval: f64, dt: f64) -> usize {
    let n = round(interval / dt);
    if n >= CRITIC_DELAY_CAPACITY as f64 {
        CRITIC_DELAY_CAPACITY
    } else if n >= 1.0 {
        n as usize
    } else {
        1
    }
}

impl Ftc {
    /// Eqs. (18)–(25) at the present sample. With the constraint off, Γ̂ = 0 and nothing
    /// changes. Writes the present sample into the delay line.
    pub(super) fn critic_step(&mut self, co: &Coordinates, dt: f64) -> CriticStep {
        let pr = self.params;
        let z1 = co.z1;
        let violation = Vec3::from_fn(|i, _| if z1[i] * z1[i] > pr.c_kappa[i] { 1.0 } else { 0.0 });
        let scaled = self.hardened().is_some_and(|h| h.critic_scaling);
        // The hardened law leaves the heading free unless `yaw_bound`: no reward, no penalty,
        // and the critic does not see it.
        let free_yaw = self.hardened().is_some_and(|h| !h.yaw_bound);
        // Hardened: x_c = z₁ᵢ/√c_κᵢ = γᵢ/bᵢ, the state in units of the boundary.
        let mut xc = if scaled { Vec3::from_fn(|i, _| z1[i] / sqrt(pr.c_kappa[i])) } else { z1 };
        if free_yaw {
            xc[2] = 0.0;
        }
        // κ of (18): 1 or 0 (hardened with `critic_scaling`: ramped from the margin, or,
        // for a reference inside the set, from halfway between it and the boundary where that
        // lies further out: holding a reference inside the set, with its tracking error, is
        // not a cost, only an excursion past it toward the boundary is).
        let reward = if scaled {
            let m = pr.hardened.reward_margin;
            if pr.hardened.reward_past_reference {
                let b = constraint_boundary(&pr);
                Vec3::from_fn(|i, _| ramp(xc[i].abs(), reward_start(m, co.gamma_c[i].abs() / b[i])))
            } else {
                xc.map(|x| ramp(x.abs(), m))
            }
        } else {
            violation
        };
        let mut reward = reward;
        if free_yaw {
            reward[2] = 0.0;
        }
        let mut out = CriticStep {
            violation,
            gamma_hat: Vec3::zeros(),
            penalty: Vec3::zeros(),
            td: Vec3::zeros(),
            critic: self.critic_weights,
            kappa: self.kappa_hat,
            cost: self.interval_cost,
        };
        if !pr.constraint_enabled {
            return out;
        }
        self.follow_step(dt);
        let h_now = self.critic.features(&xc);
        let (h_old, r_old) = if self.samples < self.delay as u64 {
            // History not yet one interval long: treat the state as constant before t = 0.
            (h_now, [0.0; 3])
        } else {
            (self.history_features[self.head], self.history_reward[self.head])
        };
        // c(t) = ∫_{t−T}^{t} λ^{(ζ−t+T)/T} κ dζ, shifted by one sample (exact recursion).
        let w_new = self.cost_weights[0];
        let w_old = self.cost_weights[self.delay - 1];
        for i in 0..3 {
            out.cost[i] = dt * w_new * reward[i]
                + self.cost_shift * (self.interval_cost[i] - dt * w_old * r_old[i]);
            if out.cost[i] < 0.0 {
                out.cost[i] = 0.0; // the max{0, ·} of (19)
            }
        }
        // ΔH = λ H(x_c(t)) − H(x_c(t−T)), eq. (24) with λ on the present term.
        let dh = h_now * pr.discount - h_old;
        let mut gamma_hat = self.critic_weights.transpose() * h_now;
        if self.hardened().is_some_and(|h| h.critic_projection) {
            gamma_hat = gamma_hat.map(|g| if g < 0.0 { 0.0 } else { g });
        }
        // e = κ̂c + Ŵcᵀ ΔH, eq. (24) with κ̂c standing for c.
        out.td = self.kappa_hat + self.critic_weights.transpose() * dh;
        // Ŵc update, eq. (25) with Ŵc for W̃c.
        let dw = -(dh * out.td.transpose()) * pr.critic_rate
            - self.critic_weights * (pr.critic_leakage * pr.critic_rate);
        out.critic = self.critic_weights + dw * dt;
        let hr = self.hardened().copied();
        if hr.is_some_and(|h| h.critic_projection) {
            // Γ̂ estimates a non-negative return: project each column onto ŴᵀH_c ≥ 0.
            let hh = h_now.dot(&h_now);
            for i in 0..3 {
                let g = out.critic.column(i).dot(&h_now);
                if g < 0.0 && hh > 0.0 {
                    let col = out.critic.column(i) - h_now * (g / hh);
                    out.critic.set_column(i, &col);
                }
            }
        }
        // κ̂c: adaptive low-pass of the measured cost, plus the coupling term of (25); it
        // estimates a max{0, ·}, so it is kept ≥ 0 (a NaN stays NaN for the commit check).
        let coupling = pr.ell_gamma * co.z2.dot(&gamma_hat);
        let dk = (out.cost - self.kappa_hat) * (pr.eta_kappa * pr.kappa_leakage)
            - Vec3::repeat(pr.eta_kappa * coupling);
        out.kappa = (self.kappa_hat + dk * dt).map(|k| if k < 0.0 { 0.0 } else { k });
        if scaled {
            // ℓΓ s(x_cᵢ) k₁ᵢ bᵢ min(Γ̂ᵢ/Γ_full, 1): Γ̂ over the return of a permanent
            // violation, c_full/(1 − λ), times the attitude loop's k₁ at the boundary bᵢ.
            // s(x) = clamp(x/m, −1, 1), m the reward margin: sgn(x) wherever κ can be
            // non-zero, and continuous through γ = 0 (a sign there would flip the penalty
            // with the noise on a level vehicle).
            let full =
                full_interval_cost(self.delay as f64 * dt, pr.discount) / (1.0 - pr.discount);
            let b = constraint_boundary(&pr);
            let m = pr.hardened.reward_margin;
            out.penalty = Vec3::from_fn(|i, _| {
                let g = (gamma_hat[i] / full).min(1.0);
                pr.ell_gamma * penalty_direction(xc[i], m) * pr.k1[i] * b[i] * g
            });
            if free_yaw {
                out.penalty[2] = 0.0;
            }
        } else {
            // Penalty of (28): ℓΓ Γ̂ (pᵀκ̂c).
            let scale = pr.ell_gamma * self.kappa_hat.sum();
            out.penalty = match pr.penalty {
                PenaltyMode::AsPrinted => gamma_hat * scale,
                PenaltyMode::Signed => Vec3::from_fn(|i, _| signum(z1[i]) * gamma_hat[i] * scale),
            };
        }
        out.gamma_hat = gamma_hat;
        // Store the present sample at the slot that held the one T ago.
        self.history_features[self.head] = h_now;
        self.history_reward[self.head] = reward.into();
        out
    }

    /// Keep N·dt = T for the step the controller is actually run with: a step that changes
    /// N = round(T/dt) rebuilds the delay line and restarts the history.
    fn follow_step(&mut self, dt: f64) {
        if dt == self.critic_dt {
            return;
        }
        self.critic_dt = dt;
        let n = delay_for(self.params.interval, dt);
        if n != self.delay {
            self.build_delay(n);
            self.restart_history();
        }
    }

    /// Advance the delay line by one sample; every N samples re-sum c(t) exactly.
    pub(super) fn advance_history(&mut self) {
        // head < delay always (set_state reduces it), so a compare replaces the division.
        self.head = if self.head + 1 >= self.delay { 0 } else { self.head + 1 };
        self.samples += 1;
        if self.samples.is_multiple_of(self.delay as u64) {
            self.resum_cost();
        }
    }

    /// Recompute c(t) exactly from the reward history (removes recursion round-off).
    fn resum_cost(&mut self) {
        let n = self.delay;
        let hs = self.critic_dt;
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
}

/// Where the hardened κ starts to rise, in units of the boundary: the margin m, or
/// (1 + r)/2 for a reference at r = |γcᵢ|/bᵢ inside the set (r < 1) where that is larger.
pub(super) fn reward_start(m: f64, r: f64) -> f64 {
    if r < 1.0 {
        m.max(0.5 * (1.0 + r))
    } else {
        m
    }
}

/// κ of (18) in units of the boundary, s = |γᵢ|/bᵢ: 0 up to the margin m, 1 from s = 1,
/// linear between (m = 1: the printed step).
fn ramp(s: f64, m: f64) -> f64 {
    if s >= 1.0 {
        1.0
    } else if s <= m {
        0.0
    } else {
        (s - m) / (1.0 - m)
    }
}

/// s(x) = clamp(x/m, −1, 1) of the hardened penalty; m ≤ 0 gives sgn(x).
pub(super) fn penalty_direction(x: f64, m: f64) -> f64 {
    if m > 0.0 {
        (x / m).clamp(-1.0, 1.0)
    } else {
        signum(x)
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

/// Closed-form interval cost of (20) for a violation lasting the whole interval:
/// T(λ − 1)/ln λ.
pub fn full_interval_cost(interval: f64, discount: f64) -> f64 {
    interval * (discount - 1.0) / ln(discount)
}

/// The constraint boundary on |γᵢ|: k_bᵢ √c_κᵢ (rad).
pub fn constraint_boundary(p: &FtcParams) -> [f64; 3] {
    [p.kb[0] * sqrt(p.c_kappa[0]), p.kb[1] * sqrt(p.c_kappa[1]), p.kb[2] * sqrt(p.c_kappa[2])]
}
