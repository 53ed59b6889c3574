//! The hardened law's disturbance estimate: an observer of J₀ω̇ = τ_a − ω×J₀ω + d with
//! d̂ = z + L J₀ω, ż = −L(τ_a − ω×J₀ω + d̂) (so d̂' = L(d − d̂)), τ_a the previous command
//! through the first-order actuator lag τ_m.

use super::params::FtcParams;
use crate::math::exp;
use crate::types::Vec3;

/// The observer's state: z and the modelled applied moment τ_a.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DisturbanceObserver {
    pub z: Vec3,
    pub applied: Vec3,
}

/// L per axis (1/s): `observer_bandwidth`, at most 1/τ of the lag left in the rate loop
/// ([`FtcParams::loop_lag`]) and at most 0.5/h, where explicit Euler over the sample time h
/// stays monotone.
pub fn observer_bandwidth(p: &FtcParams) -> f64 {
    let l = p.hardened.observer_bandwidth.min(0.5 / p.sample_time);
    if p.loop_lag() > 0.0 {
        l.min(1.0 / p.loop_lag())
    } else {
        l
    }
}

/// L per axis: [`observer_bandwidth`], at most the noise cap of (N1) ([`FtcParams::noise_caps`]).
pub fn observer_bandwidths(p: &FtcParams) -> Vec3 {
    let l = observer_bandwidth(p);
    Vec3::from(p.noise_caps().map(|c| l.min(c)))
}

impl DisturbanceObserver {
    /// d̂ = z + L J₀ω, each within ±share·uᵢ.
    pub fn estimate(&self, p: &FtcParams, l: &Vec3, omega: &Vec3) -> Vec3 {
        let j0 = Vec3::from(p.nominal_inertia);
        let share = p.hardened.disturbance_share;
        Vec3::from_fn(|i, _| {
            let cap = share * p.moment_limit[i];
            (self.z[i] + l[i] * j0[i] * omega[i]).clamp(-cap, cap)
        })
    }

    /// One step of `dt`: z by explicit Euler with the unclipped d̂, then τ_a toward the
    /// command `tau` through e^{−dt/τ_m}.
    pub fn advance(&mut self, p: &FtcParams, l: &Vec3, omega: &Vec3, tau: &Vec3, dt: f64) {
        let j0 = Vec3::from(p.nominal_inertia);
        let jw = j0.component_mul(omega);
        let gyro = omega.cross(&jw);
        let d = self.z + jw.component_mul(l);
        self.z -= (self.applied - gyro + d).component_mul(l) * dt;
        let tm = p.actuator_time_constant;
        let g = if tm > 0.0 { 1.0 - exp(-dt / tm) } else { 1.0 };
        self.applied += (tau - self.applied) * g;
    }
}
