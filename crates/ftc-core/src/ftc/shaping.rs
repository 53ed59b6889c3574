//! Reference shaping of the hardened law: a critically damped third-order model
//! (s + ω_r)³ between the reference and the backstepping of (28), and the nominal
//! feedforward J₀ ℜ⁻¹(r̈ + τ_m r⃛) it makes possible.

use super::params::FtcParams;
use crate::types::Vec3;

/// Peak acceleration of the unit step response of (s + ω)³, over ω²: max of
/// x(1 − x/2)e^{−x} at x = 2 − √2.
pub const STEP_PEAK_ACCELERATION: f64 = 0.230_579_396_003_601_75;

/// The reference governor's target bound, as a share of the boundary b.
pub const GOVERNOR_SHARE: f64 = 0.95;

/// Fraction of the angular acceleration u/J₀ a step of one boundary b may ask for.
pub const SHAPING_AUTHORITY: f64 = 0.5;

/// Fraction of the yaw acceleration u_z/J₀z a free heading's shaper (Y1) may ask for: the
/// rest is left to the feedback.
pub const YAW_AUTHORITY_SHARE: f64 = 0.7;

/// ω_r per axis (1/s): `reference_bandwidth`, at most 1/τ of the lag left in the rate loop
/// ([`FtcParams::loop_lag`]) and at most the ω at which the feedforward of a step of bᵢ,
/// J₀(r̈ + τ_m r⃛), peaks at `SHAPING_AUTHORITY` of uᵢ: the peaks of r̈ (0.2306 b ω²) and of
/// τ_m r⃛ (τ_m b ω³, at the step) added, b(0.2306 ω² + τ_m ω³) ≤ 0.5 u/J₀.
pub fn shaping_bandwidths(p: &FtcParams) -> [f64; 3] {
    let b = super::constraint_boundary(p);
    let h = &p.hardened;
    let lag = if p.loop_lag() > 0.0 { 1.0 / p.loop_lag() } else { f64::INFINITY };
    let tm = p.actuator_time_constant;
    core::array::from_fn(|i| {
        let room = SHAPING_AUTHORITY * p.moment_limit[i] / p.nominal_inertia[i] / b[i];
        h.reference_bandwidth.min(lag).min(authority_bandwidth(room, tm))
    })
}

/// The ω ≥ 0 with 0.2306 ω² + τ ω³ = `room` (increasing in ω): √(room/0.2306) for τ = 0,
/// else by bisection below it.
fn authority_bandwidth(room: f64, tau: f64) -> f64 {
    let top = crate::math::sqrt(room / STEP_PEAK_ACCELERATION);
    if tau <= 0.0 || !top.is_finite() {
        return top;
    }
    let (mut lo, mut hi) = (0.0, top);
    for _ in 0..60 {
        let w = 0.5 * (lo + hi);
        if STEP_PEAK_ACCELERATION * w * w + tau * w * w * w > room {
            hi = w;
        } else {
            lo = w;
        }
    }
    lo
}

/// The model's state: r, ṙ, r̈ per axis.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ReferenceModel {
    pub r: Vec3,
    pub v: Vec3,
    pub a: Vec3,
}

/// What the law uses of the model at this sample.
pub(super) struct Shaped {
    pub gamma_c: Vec3,
    pub gamma_c_dot: Vec3,
    /// r̈ + τ_m r⃛, the acceleration the feedforward asks for (before ℜ⁻¹ and J₀).
    pub accel: Vec3,
}

impl ReferenceModel {
    /// r⃛ = ω³(wrap(γc − r)) + 3ω²(γ̇c − ṙ) − 3ω r̈, explicit Euler in sub-steps of at most
    /// 0.05/ω. Returns the state after `dt` and r⃛ at its start.
    pub fn advance(&mut self, target: &Vec3, target_rate: &Vec3, w: &[f64; 3], dt: f64) -> Vec3 {
        let mut jerk0 = Vec3::zeros();
        for i in 0..3 {
            let wi = w[i];
            let n = crate::math::round(wi * dt / 0.05 + 0.5).max(1.0);
            let h = dt / n;
            let (mut r, mut v, mut a) = (self.r[i], self.v[i], self.a[i]);
            for k in 0..n as usize {
                let e = if i == 2 { wrap_angle(target[i] - r) } else { target[i] - r };
                let j = wi * wi * wi * e + 3.0 * wi * wi * (target_rate[i] - v) - 3.0 * wi * a;
                if k == 0 {
                    jerk0[i] = j;
                }
                r += v * h;
                v += a * h;
                a += j * h;
            }
            (self.r[i], self.v[i], self.a[i]) = (r, v, a);
        }
        jerk0
    }
}

/// x wrapped to [−π, π).
pub fn wrap_angle(x: f64) -> f64 {
    use core::f64::consts::PI;
    if (-PI..PI).contains(&x) {
        return x;
    }
    let t = 2.0 * PI;
    let y = x - t * crate::math::round(x / t);
    if y >= PI {
        y - t
    } else if y < -PI {
        y + t
    } else {
        y
    }
}

/// One step of the free heading's shaper (Y1): the square-root profile of a double
/// integrator with acceleration limit a and gain k (ArduPilot's input shaping), on the
/// error the reference will have once the motors respond, e = wrap(ψc − r − ṙτ):
/// v* = k e for |e| ≤ a/k², else sgn(e)√(2a(|e| − a/(2k²))); the commanded acceleration
/// a_c = clamp((v* + ψ̇c − ṙ)/dt, ±a) reaches the reference through the motor lag τ,
/// r̈ ← r̈ + (a_c − r̈)(1 − e^{−dt/τ}) (r̈ = a_c for τ = 0), so the reference is one the
/// vehicle can fly and a_c is the feedforward that flies it. Returns (r, ṙ, r̈) after `dt`
/// and a_c.
/// The profile's position gain k as a share of its rate gain k_v at most: the outer loop
/// slower than the inner one, so the lagged double integrator settles without a cycle.
pub const KV_SHARE: f64 = 0.5;

#[allow(clippy::too_many_arguments)]
pub fn yaw_profile_step(
    now: (f64, f64, f64),
    target: f64,
    target_rate: f64,
    a: f64,
    k: f64,
    tau: f64,
    dt: f64,
) -> ((f64, f64, f64), f64) {
    let (r, v, acc) = now;
    let e = wrap_angle(target - r - v * tau);
    let linear = a / (k * k);
    let v_star = if e.abs() <= linear {
        k * e
    } else {
        e.signum() * crate::math::sqrt(2.0 * a * (e.abs() - 0.5 * linear))
    };
    // The rate loop of the profile: deadbeat without a lag; through a lag τ, gain 1/(2τ).
    let kv = 1.0 / dt.max(2.0 * tau);
    let ac = (kv * (v_star + target_rate - v)).clamp(-a, a);
    let g = if tau > 0.0 { 1.0 - crate::math::exp(-dt / tau) } else { 1.0 };
    let acc = acc + (ac - acc) * g;
    ((r + v * dt + 0.5 * acc * dt * dt, v + acc * dt, acc), ac)
}

impl super::Ftc {
    /// The reference the law tracks: under the hardened law with `reference_shaping` the
    /// model's r, ṙ (starting at the measured attitude, at rest) and the feedforward
    /// acceleration; otherwise the reference as given.
    pub(super) fn shape_reference(
        &mut self,
        gamma: &Vec3,
        gamma_c: &Vec3,
        gamma_c_dot: &Vec3,
        dt: f64,
    ) -> Shaped {
        if !self.hardened().is_some_and(|h| h.reference_shaping) {
            return Shaped { gamma_c: *gamma_c, gamma_c_dot: *gamma_c_dot, accel: Vec3::zeros() };
        }
        if self.samples == 0 {
            self.shaping = ReferenceModel { r: *gamma, ..ReferenceModel::default() };
        }
        let now = self.shaping;
        let yaw_bound = self.params.hardened.yaw_bound;
        let governed =
            self.params.constraint_enabled && self.hardened().is_some_and(|h| h.reference_governor);
        let mut target = *gamma_c;
        let mut rate = *gamma_c_dot;
        let mut limited = [false; 3];
        if governed {
            let b = super::constraint_boundary(&self.params);
            // The heading is free unless `yaw_bound`: the vehicle must be able to turn.
            let axes = if yaw_bound { 3 } else { 2 };
            for i in 0..axes {
                let m = GOVERNOR_SHARE * b[i];
                if target[i].abs() > m {
                    target[i] = target[i].clamp(-m, m);
                    rate[i] = 0.0;
                    limited[i] = true;
                }
            }
        }
        self.status.reference_limited = limited;
        let jerk = self.shaping.advance(&target, &rate, &self.shaping_bandwidth, dt);
        let mut accel = now.a + jerk * self.params.actuator_time_constant;
        if !yaw_bound {
            // A free heading may turn by π: a linear model sized for a step of b would ask
            // for many times the authority, so yaw follows the profile (Y1) instead.
            // The profile's own acceleration limit keeps it inside the authority, so its gain
            // near the target is the loop's (the bandwidth without the authority term).
            let p = &self.params;
            let a = YAW_AUTHORITY_SHARE * p.moment_limit[2] / p.nominal_inertia[2];
            let lag = if p.loop_lag() > 0.0 { 1.0 / p.loop_lag() } else { f64::INFINITY };
            let kv = 1.0 / dt.max(2.0 * p.actuator_time_constant);
            let k = p.hardened.reference_bandwidth.min(lag).min(KV_SHARE * kv);
            let tau = p.actuator_time_constant;
            let state = (now.r[2], now.v[2], now.a[2]);
            let ((r, v, acc), ac) = yaw_profile_step(state, target[2], rate[2], a, k, tau, dt);
            (self.shaping.r[2], self.shaping.v[2], self.shaping.a[2]) = (wrap_angle(r), v, acc);
            accel[2] = ac;
        }
        Shaped { gamma_c: now.r, gamma_c_dot: now.v, accel }
    }
}
