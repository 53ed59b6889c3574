//! Quadrotor attitude plant, eqs. (1)–(9): Euler kinematics, rigid body with J* + ΔJ,
//! eccentric moment, actuator faults, saturation and disturbances. Fixed-step RK4.

use crate::actuator::{applied_moment, saturate};
use crate::disturbance::Disturbance;
use crate::error::{ParamError, Range};
use crate::inertia::{eccentric_moment, inertia_shift, EccentricModel};
use crate::kinematics::{euler_rate_matrix, skew};
use crate::types::{Mat3, Measurement, Vec3};
use serde::{Deserialize, Serialize};

/// Plant parameters. Defaults: the paper's Section 6 scenario (Case 1, Δx = −4 cm) on the
/// Lee et al. multirotor inertia; see `docs/paper-map.md` for where each value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlantParams {
    /// Diagonal of the nominal inertia J* (kg·m²). Paper silent; Lee et al. multirotor.
    pub inertia: [f64; 3],
    /// Off-diagonal entries of J*: [J*₁₂, J*₁₃, J*₂₃] (kg·m²), as matrix entries.
    pub inertia_products: [f64; 3],
    /// m (kg), used by ΔJ (6) and the thrust reading of (7).
    pub mass: f64,
    /// ρ̄ = [Δx, Δy, Δz] (m), CoM offset, active from `com_offset_time`.
    pub com_offset: [f64; 3],
    /// When the CoM offset appears (s).
    pub com_offset_time: f64,
    /// Remaining effectiveness lᵢ ∈ [0, 1] after `fault_time` (F of (8)); 1 before.
    pub effectiveness: [f64; 3],
    /// Onset of the loss-of-effectiveness fault (s).
    pub fault_time: f64,
    /// Stuck/bias moment ū (N·m) of (8), active from `stuck_time`.
    pub stuck_moment: [f64; 3],
    /// Onset of the stuck fault (s).
    pub stuck_time: f64,
    /// u_max,i of (9) (N·m).
    pub moment_limit: [f64; 3],
    /// d of (3).
    pub disturbance: Disturbance,
    /// Λ of (7): as printed, or from thrust.
    pub eccentric: EccentricModel,
    /// γ(0) = [φ, θ, ψ] (rad).
    pub initial_attitude: [f64; 3],
    /// ω(0) = [p, q, r] (rad/s).
    pub initial_rates: [f64; 3],
    /// RK4 substeps per `step`.
    pub substeps: u32,
}

impl Default for PlantParams {
    fn default() -> Self {
        PlantParams {
            inertia: [0.0820, 0.0845, 0.1377],
            inertia_products: [0.0; 3],
            mass: 4.34,
            com_offset: [-0.04, 0.0, 0.0],
            com_offset_time: 10.0,
            effectiveness: [0.8, 0.83, 0.8],
            fault_time: 5.0,
            stuck_moment: [0.0; 3],
            stuck_time: 0.0,
            moment_limit: [10.0; 3],
            disturbance: Disturbance::default(),
            eccentric: EccentricModel::AsPrinted,
            initial_attitude: [0.017, 0.026, 0.017],
            initial_rates: [0.0; 3],
            substeps: 1,
        }
    }
}

/// Largest number of RK4 substeps per step.
pub const MAX_SUBSTEPS: u32 = 1000;

impl PlantParams {
    /// J* as a matrix.
    pub fn nominal_inertia(&self) -> Mat3 {
        let [a, b, c] = self.inertia;
        let [xy, xz, yz] = self.inertia_products;
        Mat3::new(a, xy, xz, xy, b, yz, xz, yz, c)
    }

    /// J* + ΔJ(ρ̄), eqs. (3), (5)–(6).
    pub fn shifted_inertia(&self) -> Mat3 {
        self.nominal_inertia() + inertia_shift(self.mass, &Vec3::from(self.com_offset))
    }

    /// Every entry of [`crate::registry::PLANT`], then J* positive definite.
    pub fn validate(&self) -> Result<(), ParamError> {
        crate::registry::check_table(&crate::registry::PLANT, self)?;
        let j = self.nominal_inertia();
        if j.cholesky().is_none() {
            return Err(ParamError {
                name: "inertia",
                value: j.determinant(),
                allowed: Range::POSITIVE,
                reason: "J* must be symmetric positive definite (value shown: det J*)",
            });
        }
        Ok(())
    }
}

/// Everything the plant reports after a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantOutput {
    pub attitude: Vec3,
    pub rates: Vec3,
    /// v = F sat(τ) + ū applied during the last step (N·m).
    pub applied: Vec3,
    /// Λ during the last step (N·m).
    pub eccentric: Vec3,
    /// d at the end of the last step (N·m).
    pub disturbance: Vec3,
    /// The effective inertia J* + ΔJ in force at the end of the step.
    pub inertia: Mat3,
    /// Whether each commanded moment exceeded its limit.
    pub saturated: [bool; 3],
    /// Whether the θ = ±90° guard of (2) was active.
    pub kinematics_guard: bool,
}

/// The rigid-body attitude plant.
#[derive(Debug, Clone)]
pub struct Plant {
    params: PlantParams,
    time: f64,
    attitude: Vec3,
    rates: Vec3,
    inertia_before: Mat3,
    inertia_before_inv: Mat3,
    inertia_after: Mat3,
    inertia_after_inv: Mat3,
    last: PlantOutput,
    /// Caches of pure functions, keyed by the exact bits of their argument, so that a value
    /// computed at the end of one step is not recomputed at the start of the next:
    /// d(t) (cleared when the parameters change) and ℜ(γ) of (2).
    dist_cache: (u64, Vec3),
    rate_cache: ([u64; 3], Mat3),
}

fn bits3(v: &Vec3) -> [u64; 3] {
    [v[0].to_bits(), v[1].to_bits(), v[2].to_bits()]
}

/// A time whose bits no step produces (a NaN payload): marks the d(t) cache empty.
const NO_TIME: u64 = 0x7ff8_dead_beef_0001;

/// The regime (which faults are on) over one integration segment.
#[derive(Clone, Copy)]
struct Regime {
    offset_on: bool,
    fault_on: bool,
    stuck_on: bool,
}

impl Plant {
    /// A plant at t = 0 in its initial state. Fails on invalid parameters.
    pub fn new(params: PlantParams) -> Result<Self, ParamError> {
        params.validate()?;
        let jb = params.nominal_inertia();
        let ja = params.shifted_inertia();
        let (Some(jbi), Some(jai)) = (jb.try_inverse(), ja.try_inverse()) else {
            return Err(ParamError {
                name: "inertia",
                value: jb.determinant(),
                allowed: Range::POSITIVE,
                reason: "J* + ΔJ must be invertible (Assumption 2)",
            });
        };
        let mut p = Plant {
            params,
            time: 0.0,
            attitude: Vec3::from(params.initial_attitude),
            rates: Vec3::from(params.initial_rates),
            inertia_before: jb,
            inertia_before_inv: jbi,
            inertia_after: ja,
            inertia_after_inv: jai,
            last: PlantOutput {
                attitude: Vec3::zeros(),
                rates: Vec3::zeros(),
                applied: Vec3::zeros(),
                eccentric: Vec3::zeros(),
                disturbance: Vec3::zeros(),
                inertia: jb,
                saturated: [false; 3],
                kinematics_guard: false,
            },
            dist_cache: (NO_TIME, Vec3::zeros()),
            rate_cache: ([NO_TIME; 3], Mat3::zeros()),
        };
        p.reset();
        Ok(p)
    }

    /// Back to t = 0 and the initial state.
    pub fn reset(&mut self) {
        self.time = 0.0;
        self.attitude = Vec3::from(self.params.initial_attitude);
        self.rates = Vec3::from(self.params.initial_rates);
        let r = self.regime_at(0.0);
        self.last.attitude = self.attitude;
        self.last.rates = self.rates;
        self.last.applied = self.stuck(r);
        self.last.eccentric = Vec3::zeros();
        self.last.disturbance = self.params.disturbance.at(0.0);
        self.dist_cache = (0.0f64.to_bits(), self.last.disturbance);
        self.last.inertia = if r.offset_on { self.inertia_after } else { self.inertia_before };
        self.last.saturated = [false; 3];
        let (rm, guard) = euler_rate_matrix(&self.attitude);
        self.rate_cache = (bits3(&self.attitude), rm);
        self.last.kinematics_guard = guard;
    }

    /// Replace the parameters mid-run (live fault injection). The state and clock are kept;
    /// the initial-state fields take effect at the next `reset`.
    pub fn set_params(&mut self, params: PlantParams) -> Result<(), ParamError> {
        let fresh = Plant::new(params)?;
        self.params = params;
        self.inertia_before = fresh.inertia_before;
        self.inertia_before_inv = fresh.inertia_before_inv;
        self.inertia_after = fresh.inertia_after;
        self.inertia_after_inv = fresh.inertia_after_inv;
        self.dist_cache.0 = NO_TIME;
        Ok(())
    }

    pub fn params(&self) -> &PlantParams {
        &self.params
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    /// Set the clock (an FMU master's communication point).
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }
    pub fn output(&self) -> &PlantOutput {
        &self.last
    }
    pub fn measurement(&self) -> Measurement {
        Measurement { attitude: self.attitude.into(), rates: self.rates.into() }
    }
    /// Overwrite the state (used by FMU state restore).
    pub fn set_state(&mut self, time: f64, attitude: Vec3, rates: Vec3) {
        self.time = time;
        self.attitude = attitude;
        self.rates = rates;
        self.last.attitude = attitude;
        self.last.rates = rates;
    }
    /// Restore the full report of the last step (FMU state restore).
    pub fn set_last_output(&mut self, out: PlantOutput) {
        self.last = out;
    }

    fn regime_at(&self, t: f64) -> Regime {
        Regime {
            offset_on: t >= self.params.com_offset_time,
            fault_on: t >= self.params.fault_time,
            stuck_on: t >= self.params.stuck_time,
        }
    }

    fn stuck(&self, r: Regime) -> Vec3 {
        if r.stuck_on {
            Vec3::from(self.params.stuck_moment)
        } else {
            Vec3::zeros()
        }
    }

    /// Advance by `dt` (s) with the commanded moment τ held (zero-order hold). A fault,
    /// offset or stuck onset inside the step splits it there. Returns the new report.
    pub fn step(&mut self, dt: f64, command: &Vec3) -> &PlantOutput {
        let t0 = self.time;
        let t1 = t0 + dt;
        let mut cuts = [t1; 3];
        let mut n = 0;
        for s in [self.params.com_offset_time, self.params.fault_time, self.params.stuck_time] {
            if s > t0 && s < t1 && (s - t0) > 1e-12 * dt.max(1.0) && (t1 - s) > 1e-12 * dt.max(1.0)
            {
                cuts[n] = s;
                n += 1;
            }
        }
        cuts[..n].sort_unstable_by(|a, b| a.total_cmp(b));
        let mut a = t0;
        for &b in cuts[..n].iter().chain(core::iter::once(&t1)) {
            if b > a {
                self.integrate(a, b, command);
                a = b;
            }
        }
        self.time = t1;
        let r = self.regime_at(t1);
        self.last.attitude = self.attitude;
        self.last.rates = self.rates;
        self.last.disturbance = if self.dist_cache.0 == t1.to_bits() {
            self.dist_cache.1
        } else {
            let d = self.params.disturbance.at(t1);
            self.dist_cache = (t1.to_bits(), d);
            d
        };
        self.last.inertia = if r.offset_on { self.inertia_after } else { self.inertia_before };
        let lim = Vec3::from(self.params.moment_limit);
        self.last.saturated =
            [command[0].abs() > lim[0], command[1].abs() > lim[1], command[2].abs() > lim[2]];
        let (rm, guard) = euler_rate_matrix(&self.attitude);
        self.rate_cache = (bits3(&self.attitude), rm);
        self.last.kinematics_guard = guard;
        &self.last
    }

    /// RK4 over [a, b] with one regime, `substeps` equal substeps.
    fn integrate(&mut self, a: f64, b: f64, command: &Vec3) {
        let r = self.regime_at(0.5 * (a + b));
        let p = &self.params;
        let eff = if r.fault_on { Vec3::from(p.effectiveness) } else { Vec3::repeat(1.0) };
        let v = applied_moment(command, &Vec3::from(p.moment_limit), &eff, &self.stuck(r));
        let rho = if r.offset_on { Vec3::from(p.com_offset) } else { Vec3::zeros() };
        let lam = eccentric_moment(p.eccentric, &v, &rho, p.mass);
        let (j, jinv) = if r.offset_on {
            (self.inertia_after, self.inertia_after_inv)
        } else {
            (self.inertia_before, self.inertia_before_inv)
        };
        let forcing = lam + v;
        let dist = p.disturbance;
        // d(t) through the cache (hit: the previous step ended at this very t).
        let dist_cache = &mut self.dist_cache;
        let mut dist_at = |t: f64| -> Vec3 {
            if dist_cache.0 == t.to_bits() {
                dist_cache.1
            } else {
                let d = dist.at(t);
                *dist_cache = (t.to_bits(), d);
                d
            }
        };
        let rate_cache = &self.rate_cache;
        let rate_matrix = |g: &Vec3| -> Mat3 {
            if rate_cache.0 == bits3(g) {
                rate_cache.1
            } else {
                euler_rate_matrix(g).0
            }
        };
        let deriv = |d: Vec3, g: &Vec3, w: &Vec3| -> (Vec3, Vec3) {
            let rm = rate_matrix(g);
            // (1): γ̇ = ℜ(γ)ω.  (3): J ω̇ = −ω^× J ω + Λ + v + d.
            let wd = jinv * (-(skew(w) * (j * w)) + forcing + d);
            (rm * w, wd)
        };
        let n = p.substeps.max(1);
        let h = (b - a) / n as f64;
        let (mut g, mut w) = (self.attitude, self.rates);
        for k in 0..n {
            let t = a + h * k as f64;
            let (k1g, k1w) = deriv(dist_at(t), &g, &w);
            // k2 and k3 share the time t + h/2, so d is evaluated once for both.
            let d_mid = dist_at(t + 0.5 * h);
            let (k2g, k2w) = deriv(d_mid, &(g + k1g * (0.5 * h)), &(w + k1w * (0.5 * h)));
            let (k3g, k3w) = deriv(d_mid, &(g + k2g * (0.5 * h)), &(w + k2w * (0.5 * h)));
            let (k4g, k4w) = deriv(dist_at(t + h), &(g + k3g * h), &(w + k3w * h));
            g += (k1g + k2g * 2.0 + k3g * 2.0 + k4g) * (h / 6.0);
            w += (k1w + k2w * 2.0 + k3w * 2.0 + k4w) * (h / 6.0);
        }
        self.attitude = g;
        self.rates = w;
        self.last.applied = v;
        self.last.eccentric = lam;
    }

    /// Saturated commanded moment, for reporting.
    pub fn saturated_command(&self, command: &Vec3) -> Vec3 {
        saturate(command, &Vec3::from(self.params.moment_limit))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quiet() -> PlantParams {
        PlantParams {
            disturbance: Disturbance { scale: 0.0, ..Default::default() },
            initial_attitude: [0.0; 3],
            ..Default::default()
        }
    }

    #[test]
    fn rk4_matches_constant_moment_closed_form() {
        // Pure roll: J11 ω̇ = M, no coupling with q = r = 0: p(t) = M t / J11, φ = M t²/(2 J11).
        let mut p =
            Plant::new(PlantParams { fault_time: 100.0, com_offset_time: 100.0, ..quiet() })
                .unwrap();
        for _ in 0..100 {
            p.step(0.001, &Vec3::new(0.082, 0.0, 0.0));
        }
        let o = p.output();
        assert!((o.rates[0] - 0.1).abs() < 1e-12, "{}", o.rates[0]);
        assert!((o.attitude[0] - 0.005).abs() < 1e-12);
    }

    #[test]
    fn step_is_split_at_fault_onset() {
        // Fault at 0.0105 s inside the step [0.01, 0.011]: half the step at effectiveness 1, half at 0.5.
        let params = PlantParams {
            effectiveness: [0.5, 1.0, 1.0],
            fault_time: 0.0105,
            com_offset_time: 100.0,
            ..quiet()
        };
        let mut p = Plant::new(params).unwrap();
        p.set_time(0.01);
        p.step(0.001, &Vec3::new(1.0, 0.0, 0.0));
        let want = (0.0005 * 1.0 + 0.0005 * 0.5) / 0.0820;
        assert!((p.output().rates[0] - want).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_parameters() {
        let e = Plant::new(PlantParams { effectiveness: [0.8, 1.2, 0.8], ..Default::default() })
            .unwrap_err();
        assert_eq!(e.name, "effectiveness[1]");
        let e = Plant::new(PlantParams { inertia: [0.1, -0.1, 0.1], ..Default::default() })
            .unwrap_err();
        assert_eq!(e.name, "inertia[1]");
        let e = Plant::new(PlantParams { inertia_products: [0.2, 0.0, 0.0], ..Default::default() })
            .unwrap_err();
        assert_eq!(e.name, "inertia");
        assert!(e.to_string().contains("positive definite"));
    }

    #[test]
    fn com_shift_changes_inertia_at_onset() {
        let mut p = Plant::new(PlantParams { com_offset_time: 0.002, ..quiet() }).unwrap();
        p.step(0.001, &Vec3::zeros());
        assert_eq!(p.output().inertia[(1, 1)], 0.0845);
        p.step(0.001, &Vec3::zeros());
        assert!((p.output().inertia[(1, 1)] - (0.0845 + 4.34 * 0.0016)).abs() < 1e-15);
    }
}
