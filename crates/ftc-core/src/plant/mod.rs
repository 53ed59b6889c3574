//! Quadrotor attitude plant, eqs. (1)–(9): Euler kinematics, rigid body with J* + ΔJ,
//! eccentric moment, actuator faults, saturation and disturbances. Fixed-step RK4.

use crate::actuator::{applied_moment, saturate};
use crate::disturbance::Disturbance;
use crate::error::{ParamError, Range};
use crate::inertia::{eccentric_moment, inertia_shift, EccentricModel};
use crate::kinematics::{euler_rate_matrix, skew};
use crate::rotor::RotorParams;
use crate::sensor::{Sensor, SensorParams};
use crate::types::{Mat3, Measurement, Vec3};
use core::fmt;
use serde::{Deserialize, Serialize};

mod rotor_level;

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
    /// This and `fault_time`, `stuck_moment`, `stuck_time`, `moment_limit` are the per-axis
    /// actuator of (8)–(9), unused when `rotor_level` is set.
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
    /// Actuators: false = the paper's per-axis (8)–(9); true = the rotors of `rotors`.
    pub rotor_level: bool,
    /// Rotor-level actuators (`rotor.rs`), used when `rotor_level` is set.
    pub rotors: RotorParams,
    /// What the sensors report of γ and ω ([`crate::sensor`]); all off by default.
    pub sensors: SensorParams,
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
            rotor_level: false,
            rotors: RotorParams::default(),
            sensors: SensorParams::default(),
        }
    }
}

/// Largest number of RK4 substeps per step.
pub const MAX_SUBSTEPS: u32 = 1000;

impl PlantParams {
    /// J* as a matrix.
    pub fn nominal_inertia(&self) -> Mat3 {
        crate::inertia::inertia_matrix(self.inertia, self.inertia_products)
    }

    /// J* + ΔJ(ρ̄), eqs. (3), (5)–(6).
    pub fn shifted_inertia(&self) -> Mat3 {
        self.nominal_inertia() + inertia_shift(self.mass, &Vec3::from(self.com_offset))
    }

    /// Every entry of [`crate::registry::PLANT`], then J* positive definite.
    pub fn validate(&self) -> Result<(), ParamError> {
        crate::registry::check_table(&crate::registry::PLANT, self)?;
        self.rotors.validate()?;
        self.sensors.validate()?;
        crate::inertia::check_positive_definite(&self.nominal_inertia())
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
    /// The moment the allocator realised from the command held over the last step (N·m),
    /// before faults and motor lag: sat(τ) of (9) per axis; rotor-level, the moment of the
    /// allocated, clipped rotor thrusts with healthy rotors. The saturation feedback a flight
    /// stack's allocator gives its rate controller.
    pub allocated: Vec3,
    /// Whether the θ = ±90° guard of (2) was active.
    pub kinematics_guard: bool,
    /// Rotor-level mode: rotor speeds ϖᵢ at the end of the step (rad/s); zero otherwise.
    pub rotor_speed: [f64; 4],
    /// Rotor-level mode: rotor thrusts eᵢ k_f ϖᵢ² at the end of the step (N); zero otherwise.
    pub rotor_thrust: [f64; 4],
    /// Rotor-level mode: whether each commanded rotor speed was clipped to its limits.
    pub rotor_clipped: [bool; 4],
    /// Rotor-level mode: collective thrust ΣTᵢ at the end of the step (N); zero otherwise.
    pub thrust: f64,
    /// The attitude the sensors report at the end of the step ([`crate::sensor`]; = `attitude`
    /// with the sensors off).
    pub measured_attitude: Vec3,
    /// The body rates the gyro reports at the end of the step (= `rates` with the sensors off).
    pub measured_rates: Vec3,
}

/// Why a plant step was refused. The plant state and clock are untouched.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepError {
    /// A command component (`Mx`, `My`, `Mz`) or the collective `thrust` is NaN or infinite.
    NonFiniteInput { field: &'static str, value: f64 },
    /// The collective thrust must be ≥ 0.
    NegativeThrust { value: f64 },
    /// `dt` must be finite and ≥ 0.
    InvalidStep { dt: f64 },
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::NonFiniteInput { field, value } => write!(
                f,
                "plant input `{field}` = {value} is not finite: allowed range (-inf, inf); \
                 step refused, state kept"
            ),
            StepError::NegativeThrust { value } => write!(
                f,
                "plant input `thrust` = {value} N is not allowed: allowed range [0, inf); \
                 state kept"
            ),
            StepError::InvalidStep { dt } => {
                write!(f, "plant step dt = {dt} is not allowed: allowed range [0, inf); state kept")
            }
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for StepError {}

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
    /// Rotor-level state: rotor speeds ϖᵢ (rad/s).
    rotor_speed: [f64; 4],
    /// Collective thrust input (N); `None` = hover m g.
    thrust: Option<f64>,
    sensor: Sensor,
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
    /// Rotor-level mode: per-rotor loss of effectiveness on, and the stuck rotor on.
    rotor_fault_on: [bool; 4],
    rotor_stuck_on: bool,
}

/// d(t) through a one-entry cache keyed by the bits of t: a step starts where the previous
/// one ended, so its first evaluation is a hit.
#[inline]
fn cached_disturbance(cache: &mut (u64, Vec3), dist: &Disturbance, t: f64) -> Vec3 {
    if cache.0 == t.to_bits() {
        cache.1
    } else {
        let d = dist.at(t);
        *cache = (t.to_bits(), d);
        d
    }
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
                allocated: Vec3::zeros(),
                kinematics_guard: false,
                rotor_speed: [0.0; 4],
                rotor_thrust: [0.0; 4],
                rotor_clipped: [false; 4],
                thrust: 0.0,
                measured_attitude: Vec3::zeros(),
                measured_rates: Vec3::zeros(),
            },
            dist_cache: (NO_TIME, Vec3::zeros()),
            rate_cache: ([NO_TIME; 3], Mat3::zeros()),
            rotor_speed: [0.0; 4],
            thrust: None,
            sensor: Sensor::new(params.sensors),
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
        self.last.allocated = Vec3::zeros();
        let (rm, guard) = euler_rate_matrix(&self.attitude);
        self.rate_cache = (bits3(&self.attitude), rm);
        self.last.kinematics_guard = guard;
        if self.params.rotor_level {
            // Start at trim: the speeds that give the collective thrust and zero moment.
            let r = &self.params.rotors;
            let (w, _) = r.speeds_for(&r.allocate(self.collective_thrust(), &Vec3::zeros()));
            self.rotor_speed = w;
            self.last.allocated = r.wrench(&r.thrusts(&w, &[1.0; 4])).1;
            self.report_rotors(self.regime_at(0.0), [false; 4]);
            self.last.applied = self.rotor_moment(&w, self.regime_at(0.0));
        } else {
            self.rotor_speed = [0.0; 4];
        }
        self.sensor.reset();
        self.measure(0.0);
    }

    /// The sensors' sample of the state at the end of a step of `h` ([`Sensor::sample`]).
    fn measure(&mut self, h: f64) {
        let (a, r) = self.sensor.sample(&self.attitude, &self.rates, h);
        self.last.measured_attitude = a;
        self.last.measured_rates = r;
    }

    /// The sensor model's state (FMU state save).
    pub fn sensor(&self) -> &Sensor {
        &self.sensor
    }
    /// Overwrite the sensor model's state (FMU state restore).
    pub fn set_sensor_state(&mut self, s: &crate::sensor::SensorState) {
        self.sensor.set_state(s);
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
        self.sensor.set_params(params.sensors);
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
    /// The true attitude and rates.
    pub fn measurement(&self) -> Measurement {
        Measurement { attitude: self.attitude.into(), rates: self.rates.into() }
    }
    /// What the sensors report at the current time (the controller's input).
    pub fn measured(&self) -> Measurement {
        Measurement {
            attitude: self.last.measured_attitude.into(),
            rates: self.last.measured_rates.into(),
        }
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
        let rp = &self.params.rotors;
        Regime {
            offset_on: t >= self.params.com_offset_time,
            fault_on: t >= self.params.fault_time,
            stuck_on: t >= self.params.stuck_time,
            rotor_fault_on: core::array::from_fn(|i| t >= rp.effectiveness_time[i]),
            rotor_stuck_on: rp.stuck_rotor > 0 && t >= rp.stuck_time,
        }
    }

    fn stuck(&self, r: Regime) -> Vec3 {
        if r.stuck_on {
            Vec3::from(self.params.stuck_moment)
        } else {
            Vec3::zeros()
        }
    }

    /// Advance by `dt` (s) with the commanded moment τ (and, rotor-level, the collective
    /// thrust) held (zero-order hold). A fault, offset or stuck onset inside the step splits
    /// it there. Returns the new report; a non-finite τ or a bad `dt` is refused with the
    /// state and clock kept.
    pub fn step(&mut self, dt: f64, command: &Vec3) -> Result<&PlantOutput, StepError> {
        if !(dt.is_finite() && dt >= 0.0) {
            return Err(StepError::InvalidStep { dt });
        }
        for (i, field) in ["Mx", "My", "Mz"].into_iter().enumerate() {
            if !command[i].is_finite() {
                return Err(StepError::NonFiniteInput { field, value: command[i] });
            }
        }
        let t0 = self.time;
        let t1 = t0 + dt;
        let p = &self.params;
        let rp = &p.rotors;
        let per_axis = [p.com_offset_time, p.fault_time, p.stuck_time];
        let rotor_level = [
            p.com_offset_time,
            rp.effectiveness_time[0],
            rp.effectiveness_time[1],
            rp.effectiveness_time[2],
            rp.effectiveness_time[3],
            if rp.stuck_rotor > 0 { rp.stuck_time } else { t1 },
        ];
        let onsets: &[f64] = if p.rotor_level { &rotor_level } else { &per_axis };
        let mut cuts = [t1; 6];
        let mut n = 0;
        for &s in onsets {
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
                if self.params.rotor_level {
                    self.integrate_rotors(a, b, command);
                } else {
                    self.integrate(a, b, command);
                }
                a = b;
            }
        }
        self.time = t1;
        let r = self.regime_at(t1);
        self.last.attitude = self.attitude;
        self.last.rates = self.rates;
        self.last.disturbance =
            cached_disturbance(&mut self.dist_cache, &self.params.disturbance, t1);
        self.last.inertia = if r.offset_on { self.inertia_after } else { self.inertia_before };
        if !self.params.rotor_level {
            let lim = Vec3::from(self.params.moment_limit);
            self.last.saturated =
                [command[0].abs() > lim[0], command[1].abs() > lim[1], command[2].abs() > lim[2]];
            self.last.allocated = saturate(command, &lim);
        }
        let (rm, guard) = euler_rate_matrix(&self.attitude);
        self.rate_cache = (bits3(&self.attitude), rm);
        self.last.kinematics_guard = guard;
        self.measure(dt);
        Ok(&self.last)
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
        let mut dist_at = |t: f64| cached_disturbance(dist_cache, &dist, t);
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
mod tests;
