//! The rate loop: z₃ (34), the rate law τ = N(χ)ω_a of (41) with the actor (38)–(39), and
//! the adaptive laws of χ, ĥ (41) and Ŵa (42)–(43).

use super::outer::VirtualControl;
use super::{Coordinates, Ftc};
use crate::inertia::{regressor, regressor_inf_norm};
use crate::math::{exp, tanh};
use crate::nussbaum::clamp_chi;
use crate::types::{Features, Vec3, Weights};

use super::params::ROBUST_SLOPE;

/// The terms of (41) at this sample.
pub(super) struct RateLaw {
    /// z₃ = ω − ω_c, eq. (34).
    pub z3: Vec3,
    /// Ψ = ‖𝔖‖_F, eq. (37).
    pub psi: f64,
    /// ϑ = k_ϑ/(1 + ‖𝔖‖∞).
    pub vartheta: f64,
    /// tanh(z₃ᵢ/ϑ), the robust term's direction.
    pub robust: Vec3,
    /// φ_a(z₃), eq. (38).
    pub phi: Features,
    /// f̂ = Ŵaᵀφ_a, eq. (39).
    pub f_hat: Vec3,
    pub omega_a: Vec3,
    /// The lead's low-pass of ω_a after this sample (hardened `motor_lead`).
    pub lead: Vec3,
    pub n_gain: Vec3,
    /// τ = N(χ) ω_a (hardened with gain scaling: J₀ N(χ) ω_a), within ±moment_limit.
    pub tau: Vec3,
    /// Whether axis i's command was cut to its limit.
    pub saturated: [bool; 3],
}

/// The adaptive states after this sample, before the commit.
pub(super) struct AdaptiveStep {
    pub chi: Vec3,
    pub chi_clamped: bool,
    pub h: f64,
    pub actor: Weights,
}

impl Ftc {
    /// ω_a = −k_a z₃ − Ψ ĥ tanh(z₃/ϑ) − ℜᵀz₂ − f̂ and τ = N(χ) ω_a, eq. (41).
    pub(super) fn rate_law(
        &self,
        co: &Coordinates,
        omega: &Vec3,
        vc: &VirtualControl,
        accel: &Vec3,
        dt: f64,
    ) -> RateLaw {
        let pr = &self.params;
        let ab = &pr.ablation;
        let z3 = omega - vc.omega_c;
        let s = regressor(omega, &vc.omega_c_dot);
        let psi = s.norm();
        let vartheta = pr.k_vartheta / (1.0 + regressor_inf_norm(&s));
        let hr = self.hardened();
        let robust = match hr {
            // The slope Ψĥ/ϑ at most s_r k_aᵢ: the robust term adds at most that to the rate
            // gain the actuator's phase margin was sized for.
            Some(h) if h.actuator_bandwidth => Vec3::from_fn(|i, _| {
                let floor = psi * self.h_hat / (ROBUST_SLOPE * self.rate_gain[i]);
                tanh(z3[i] / vartheta.max(floor))
            }),
            _ => Vec3::from_fn(|i, _| tanh(z3[i] / vartheta)),
        };
        let phi = self.actor.features(&z3);
        let f_hat = if ab.no_actor { Vec3::zeros() } else { self.actor_weights.transpose() * phi };
        let omega_a = if ab.no_adaptive_bound {
            -z3.component_mul(&self.rate_gain) - co.rm.transpose() * co.z2 - f_hat
        } else {
            -z3.component_mul(&self.rate_gain)
                - robust * (psi * self.h_hat)
                - co.rm.transpose() * co.z2
                - f_hat
        };
        let (fed, lead) =
            if pr.lead_active() { self.motor_lead(&omega_a, dt) } else { (omega_a, self.lead) };
        let n_gain = Vec3::from_fn(|i, _| self.gain(i));
        let raw = n_gain.component_mul(&fed);
        let raw = match hr {
            Some(h) if h.gain_scaling => raw.component_mul(&Vec3::from(pr.nominal_inertia)),
            _ => raw,
        };
        let raw = match hr {
            // The shaped reference's acceleration, lead τ_m for the motor: J₀ ℜ⁻¹(r̈ + τ_m r⃛).
            Some(h) if h.reference_shaping => {
                raw + (co.rm_inv * accel).component_mul(&Vec3::from(pr.nominal_inertia))
            }
            _ => raw,
        };
        let raw = match hr {
            Some(h) if h.disturbance_observer => {
                raw - self.observer.estimate(pr, &self.observer_gain, omega)
            }
            _ => raw,
        };
        let (tau, saturated) = match hr {
            Some(h) if h.allocation_limit => allocation_limit(&raw, &pr.moment_limit),
            _ => box_limit(&raw, &pr.moment_limit),
        };
        RateLaw { z3, psi, vartheta, robust, phi, f_hat, omega_a, lead, n_gain, tau, saturated }
    }

    /// y = (1 + τ_m s)/(1 + τ_d s) ω_a = ω_a + (τ_m/τ_d − 1)(ω_a − x), x the low-pass
    /// x' = (ω_a − x)/τ_d discretised exactly over `dt` (x starts at ω_a: no kick at start).
    /// Returns y and x after this sample.
    pub(super) fn motor_lead(&self, omega_a: &Vec3, dt: f64) -> (Vec3, Vec3) {
        let pr = &self.params;
        let td = pr.lead_filter_time_constant();
        let x = if self.samples == 0 { *omega_a } else { self.lead };
        let y = omega_a + (omega_a - x) * (pr.actuator_time_constant / td - 1.0);
        (y, x + (omega_a - x) * (1.0 - exp(-dt / td)))
    }

    /// χ̇ = −k_N z₃ ⊙ ω_a, ĥ̇ = η Ψ z₃ᵀtanh(z₃/ϑ) − η l_ĥ ĥ (41) and
    /// Ŵa' = Λa φa e_aᵀ − k_a Λa Ŵa with e_a = z₃ + Γ̂ (42)–(43), explicit Euler over `dt`.
    pub(super) fn adaptive_laws(&self, rl: &RateLaw, gamma_hat: &Vec3, dt: f64) -> AdaptiveStep {
        let pr = &self.params;
        let ab = &pr.ablation;
        let z3 = rl.z3;
        let mut chi_clamped = false;
        let hr = self.hardened();
        // At the limit: cut by the law's own limit, or (feedback connected) by the allocator.
        let cut = |i: usize| {
            rl.saturated[i]
                || (hr.is_some_and(|h| h.saturation_feedback) && self.allocator_short[i])
        };
        let windup = |i: usize| hr.is_some_and(|h| h.anti_windup) && cut(i);
        let sigma = match hr {
            Some(h) if h.gain_return => h.gain_return_rate,
            _ => 0.0,
        };
        let dead =
            |i: usize| hr.is_some_and(|h| h.chi_dead_zone) && z3[i].abs() < pr.hardened.dead_zone;
        let chi = if ab.fixed_gain > 0.0 {
            self.chi
        } else {
            let mut chi_dot = -z3.component_mul(&rl.omega_a) * pr.kn;
            if let Some(h) = hr {
                for i in 0..3 {
                    if h.gain_scaling {
                        // Fraction of the authority: J₀/u_max turns ω_a into τ/u_max.
                        chi_dot[i] *= pr.nominal_inertia[i] / pr.moment_limit[i];
                    }
                    if windup(i) || dead(i) {
                        chi_dot[i] = 0.0;
                    }
                    // σ-modification: back toward χ₀ (N back to its start).
                    chi_dot[i] -= sigma * (self.chi[i] - self.chi_lo);
                }
            }
            Vec3::from_fn(|i, _| {
                let raw = self.chi[i] + chi_dot[i] * dt;
                let c = match hr {
                    Some(h) if h.nussbaum_lobe => raw.clamp(self.chi_lo, self.chi_hi[i]),
                    _ => clamp_chi(raw, pr.chi_max),
                };
                chi_clamped |= c != raw;
                c
            })
        };
        let h_held = hr.is_some_and(|h| (h.anti_windup && (0..3).all(&cut)) || (0..3).all(&dead));
        // z₃ᵀtanh(z₃/ϑ); the hardened law sums only the axes that are neither at their limit
        // (anti-windup) nor inside the dead zone.
        let drive = if hr.is_some() {
            (0..3).filter(|i| !windup(*i) && !dead(*i)).map(|i| z3[i] * rl.robust[i]).sum::<f64>()
        } else {
            z3.dot(&rl.robust)
        };
        let h = if ab.no_adaptive_bound || h_held {
            self.h_hat
        } else {
            self.h_hat + (pr.eta * rl.psi * drive - pr.eta * pr.h_leakage * self.h_hat) * dt
        };
        let actor = if ab.no_actor {
            Weights::zeros()
        } else {
            let ea = if ab.no_gamma_in_actor { z3 } else { z3 + gamma_hat };
            let mut next = self.actor_weights
                + ((rl.phi * ea.transpose()) * pr.actor_rate
                    - self.actor_weights * (pr.actor_leakage * pr.actor_rate))
                    * dt;
            for i in 0..3 {
                if windup(i) {
                    next.set_column(i, &self.actor_weights.column(i));
                }
            }
            next
        };
        AdaptiveStep { chi, chi_clamped, h, actor }
    }
}

/// |τᵢ| ≤ uᵢ on each axis alone. A non-finite τ passes through so that the commit refuses it.
fn box_limit(raw: &Vec3, limit: &[f64; 3]) -> (Vec3, [bool; 3]) {
    let mut saturated = [false; 3];
    let tau = Vec3::from_fn(|i, _| {
        let l = limit[i];
        saturated[i] = raw[i].abs() > l;
        if raw[i].is_finite() {
            raw[i].clamp(-l, l)
        } else {
            raw[i]
        }
    });
    (tau, saturated)
}

/// The rotors' limit about hover on an X quadrotor: a rotor's share is
/// |τx|/ux + |τy|/uy + |τz|/uz of its margin. Roll and pitch keep priority (scaled together
/// to |τx|/ux + |τy|/uy ≤ 1, so the direction of the tilt demand is kept) and yaw gets what
/// is left.
pub(super) fn allocation_limit(raw: &Vec3, limit: &[f64; 3]) -> (Vec3, [bool; 3]) {
    if !raw.iter().all(|v| v.is_finite()) {
        return (*raw, [false; 3]);
    }
    let share = raw[0].abs() / limit[0] + raw[1].abs() / limit[1];
    let (scale, tilt_cut) = if share > 1.0 { (1.0 / share, true) } else { (1.0, false) };
    let room = limit[2] * (1.0 - share.min(1.0));
    let tau = Vec3::new(raw[0] * scale, raw[1] * scale, raw[2].clamp(-room, room));
    (tau, [tilt_cut, tilt_cut, raw[2].abs() > room])
}
