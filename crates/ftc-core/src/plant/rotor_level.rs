//! The rotor-level half of the plant: collective thrust, rotor speeds with their first-order
//! motor lag, per-rotor faults, and the RK4 segment that integrates them.

use super::{cached_disturbance, Plant, Regime, StepError};
use crate::inertia::{eccentric_moment, GRAVITY};
use crate::kinematics::{euler_rate_matrix, skew};
use crate::rotor::motor_lag;
use crate::types::Vec3;

impl Plant {
    /// Collective thrust in force (N): the input, or hover m g when none was set.
    pub fn collective_thrust(&self) -> f64 {
        self.thrust.unwrap_or(self.params.mass * GRAVITY)
    }

    /// Set the collective thrust input T (N), held like the moment command; `None` = hover
    /// m g. Used in rotor-level mode only. Refused (input kept) unless finite and ≥ 0.
    pub fn set_thrust(&mut self, thrust: Option<f64>) -> Result<(), StepError> {
        if let Some(t) = thrust {
            if !t.is_finite() {
                return Err(StepError::NonFiniteInput { field: "thrust", value: t });
            }
            if t < 0.0 {
                return Err(StepError::NegativeThrust { value: t });
            }
        }
        self.thrust = thrust;
        Ok(())
    }

    /// The thrust input as set (`None` = hover m g).
    pub fn thrust_input(&self) -> Option<f64> {
        self.thrust
    }

    /// Rotor speeds ϖᵢ (rad/s), rotor-level state.
    pub fn rotor_speeds(&self) -> [f64; 4] {
        self.rotor_speed
    }

    /// Overwrite the rotor speeds (used by FMU state restore).
    pub fn set_rotor_speeds(&mut self, w: [f64; 4]) {
        self.rotor_speed = w;
    }

    /// Per-rotor effectiveness in a regime.
    fn rotor_effectiveness(&self, r: Regime) -> [f64; 4] {
        let e = &self.params.rotors.effectiveness;
        core::array::from_fn(|i| if r.rotor_fault_on[i] { e[i] } else { 1.0 })
    }

    /// Body moments of the rotors at speeds w in regime r.
    pub(super) fn rotor_moment(&self, w: &[f64; 4], r: Regime) -> Vec3 {
        let rp = &self.params.rotors;
        rp.wrench(&rp.thrusts(w, &self.rotor_effectiveness(r))).1
    }

    /// Fill the rotor part of the report from the current rotor speeds.
    pub(super) fn report_rotors(&mut self, r: Regime, clipped: [bool; 4]) {
        let rp = &self.params.rotors;
        let t = rp.thrusts(&self.rotor_speed, &self.rotor_effectiveness(r));
        self.last.rotor_speed = self.rotor_speed;
        self.last.rotor_thrust = t;
        self.last.rotor_clipped = clipped;
        self.last.thrust = t.iter().sum();
        let any = clipped.iter().any(|&c| c);
        self.last.saturated = [any; 3];
    }

    /// Rotor-level RK4 over [a, b] with one regime: the command is allocated to rotor speeds
    /// once (zero-order hold); each rotor follows the exact first-order lag towards its
    /// command (the stuck rotor keeps its speed), and every RK4 stage uses the moments of the
    /// rotor speeds at its own time.
    pub(super) fn integrate_rotors(&mut self, a: f64, b: f64, command: &Vec3) {
        let r = self.regime_at(0.5 * (a + b));
        let p = &self.params;
        let rp = p.rotors;
        let (wc, clipped) = rp.speeds_for(&rp.allocate(self.collective_thrust(), command));
        let w0 = self.rotor_speed;
        let stuck = if r.rotor_stuck_on { rp.stuck_rotor as usize - 1 } else { 4 };
        let eff = self.rotor_effectiveness(r);
        let speeds_at = |s: f64| -> [f64; 4] {
            core::array::from_fn(|i| {
                if i == stuck {
                    w0[i]
                } else {
                    motor_lag(w0[i], wc[i], s, rp.time_constant)
                }
            })
        };
        let moment_at = |s: f64| rp.wrench(&rp.thrusts(&speeds_at(s), &eff)).1;
        let rho = if r.offset_on { Vec3::from(p.com_offset) } else { Vec3::zeros() };
        let (j, jinv) = if r.offset_on {
            (self.inertia_after, self.inertia_after_inv)
        } else {
            (self.inertia_before, self.inertia_before_inv)
        };
        let (model, mass, dist) = (p.eccentric, p.mass, p.disturbance);
        let dist_cache = &mut self.dist_cache;
        let mut dist_at = |t: f64| cached_disturbance(dist_cache, &dist, t);
        let deriv = |d: Vec3, v: &Vec3, g: &Vec3, w: &Vec3| -> (Vec3, Vec3) {
            let lam = eccentric_moment(model, v, &rho, mass);
            // (1): γ̇ = ℜ(γ)ω.  (3): J ω̇ = −ω^× J ω + Λ + v + d, v from the rotors.
            let wd = jinv * (-(skew(w) * (j * w)) + lam + v + d);
            (euler_rate_matrix(g).0 * w, wd)
        };
        let n = p.substeps.max(1);
        let h = (b - a) / n as f64;
        let (mut g, mut w) = (self.attitude, self.rates);
        for k in 0..n {
            let t = a + h * k as f64;
            let (v1, v2, v4) = (moment_at(t - a), moment_at(t + 0.5 * h - a), moment_at(t + h - a));
            let (k1g, k1w) = deriv(dist_at(t), &v1, &g, &w);
            let d_mid = dist_at(t + 0.5 * h);
            let (k2g, k2w) = deriv(d_mid, &v2, &(g + k1g * (0.5 * h)), &(w + k1w * (0.5 * h)));
            let (k3g, k3w) = deriv(d_mid, &v2, &(g + k2g * (0.5 * h)), &(w + k2w * (0.5 * h)));
            let (k4g, k4w) = deriv(dist_at(t + h), &v4, &(g + k3g * h), &(w + k3w * h));
            g += (k1g + k2g * 2.0 + k3g * 2.0 + k4g) * (h / 6.0);
            w += (k1w + k2w * 2.0 + k3w * 2.0 + k4w) * (h / 6.0);
        }
        self.attitude = g;
        self.rates = w;
        self.rotor_speed = speeds_at(b - a);
        let v = moment_at(b - a);
        self.last.applied = v;
        self.last.eccentric = eccentric_moment(model, &v, &rho, mass);
        // What the allocator realised: the clipped commanded speeds' moment, healthy rotors.
        self.last.allocated = rp.wrench(&rp.thrusts(&wc, &[1.0; 4])).1;
        self.report_rotors(r, clipped);
    }
}
