//! A PX4-style cascaded attitude controller: attitude P → body-rate setpoint, rate PID →
//! moment. The structure of PX4's `mc_att_control` (`AttitudeControl::update`) and
//! `rate_control` (`RateControl::update`, `updateIntegral`); `docs/paper-map.md`, "PID
//! baseline", lists the equations (P1)–(P5) and where PX4 differs.
//!
//! - (P1) ω_sp = sat_ω̄(ℜ(γ)⁻¹(γ̇c + K_att (γc − γ))): P on the attitude error, the reference
//!   rate fed forward, the setpoint limited to the rate limit ω̄.
//! - (P2) e_ω = ω_sp − ω.
//! - (P3) α̂ₖ = α̂ₖ₋₁ + β((ωₖ − ωₖ₋₁)/h − α̂ₖ₋₁), β = 1 − exp(−2π f_d h): the measured angular
//!   acceleration through a first-order low-pass (derivative on the measurement).
//! - (P4) τ = sat_u_max(J*(K_p e_ω − K_d α̂) + ι).
//! - (P5) ιₖ₊₁ = sat_{f_I u_max}(ιₖ + h J* K_i ẽ_ω), ẽ_ω without the component that drives
//!   an axis further into its moment limit (anti-windup at the output limit).
//!
//! The rate gains act on angular acceleration and J* turns it into a moment, so K_p is the
//! rate-loop bandwidth (rad/s) and K_att the attitude-loop bandwidth on any airframe.

use crate::error::{ParamError, UpdateResult};
use crate::input_stage::{InputStage, InputStageParams, InputStageState};
use crate::kinematics::euler_rate_matrix_inverse;
use crate::math::exp;
use crate::types::{
    check_update_inputs, Mat3, Measurement, Moments, Reference, UpdateInputs, Vec3,
};
use serde::{Deserialize, Serialize};

/// Gains, limits and the nominal inertia of the PID law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PidParams {
    /// K_att of (P1), attitude-loop bandwidth (1/s).
    pub attitude_gain: [f64; 3],
    /// K_p of (P4), rate-loop bandwidth (1/s).
    pub rate_p: [f64; 3],
    /// K_i of (P5) (1/s²).
    pub rate_i: [f64; 3],
    /// K_d of (P4), dimensionless (the fraction of J* α̂ subtracted).
    pub rate_d: [f64; 3],
    /// f_d of (P3), cutoff of the derivative low-pass (Hz).
    pub derivative_cutoff: f64,
    /// ω̄ of (P1), body-rate setpoint limit (rad/s).
    pub rate_limit: [f64; 3],
    /// f_I of (P5): the integrator's limit as a fraction of the moment limit.
    pub integrator_limit: f64,
    /// u_max of (P4) (N·m); set it to the airframe's hover moment authority.
    pub moment_limit: [f64; 3],
    /// Diagonal of J* (kg·m²).
    pub inertia: [f64; 3],
    /// Off-diagonal entries of J*: [J₁₂, J₁₃, J₂₃] (kg·m²).
    pub inertia_products: [f64; 3],
    /// The vehicle's motor time constant τ_m (s): K_p is held to the bandwidth the lag
    /// allows ([`lag_rate_bandwidth`]); 0 = no cap.
    pub actuator_time_constant: f64,
    /// The flight stack's input stage the law reads its sensors through.
    pub input_stage: InputStageParams,
    /// σ_ω: the gyro's white noise per sample (rad/s, 1 σ) the gains are sized for
    /// ([`PidParams::effective_gains`]); 0 = no cap.
    pub gyro_noise: f64,
    /// V: the command variation (limits per second, per axis) that noise may cause.
    pub noise_variation: f64,
}

/// tan 30°/τ (rad/s): the loop crossover at which a first-order lag τ (the motor time
/// constant plus the delays in the loop) costs 30° of phase; infinite for τ = 0. The figure
/// `ftc airframe check` prints as the rate bandwidth the motors allow.
pub fn lag_rate_bandwidth(lag: f64) -> f64 {
    if lag > 0.0 {
        libm::tan(core::f64::consts::PI / 6.0) / lag
    } else {
        f64::INFINITY
    }
}

/// Default rate-loop bandwidth (rad/s): a fifth of the 1 kHz sample rate's Nyquist
/// frequency over 2π, and the order of PX4's default rate gains on a 250-class vehicle.
pub const DEFAULT_RATE_BANDWIDTH: f64 = 40.0;

impl Default for PidParams {
    /// [`PidParams::from_bandwidth`] at [`DEFAULT_RATE_BANDWIDTH`] on the paper's vehicle
    /// (J* of `PlantParams::default`, u_max = 10 N·m).
    fn default() -> Self {
        PidParams::from_bandwidth(
            DEFAULT_RATE_BANDWIDTH,
            [0.0820, 0.0845, 0.1377],
            [0.0; 3],
            [10.0; 3],
        )
    }
}

impl PidParams {
    /// Gains from one rate-loop bandwidth ω_r (rad/s): K_p = ω_r, K_att = ω_r/4 (the
    /// attitude loop a factor 4 slower), K_i = ω_r²/4 (the PI zero K_i/K_p at the attitude
    /// bandwidth ω_r/4), K_d = 0.1; f_d = 30 Hz and ω̄ = 220 °/s (PX4's `IMU_DGYRO_CUTOFF`
    /// and `MC_ROLLRATE_MAX` defaults); f_I = 0.6, twice PX4's `MC_ROLLRATE_I_LIM`, because
    /// the paper's disturbance reaches 55 % of u_max and a 0.3 integrator cannot hold it.
    pub fn from_bandwidth(
        rate_bandwidth: f64,
        inertia: [f64; 3],
        inertia_products: [f64; 3],
        moment_limit: [f64; 3],
    ) -> Self {
        let w = rate_bandwidth;
        PidParams {
            attitude_gain: [w / 4.0; 3],
            rate_p: [w; 3],
            rate_i: [w * w / 4.0; 3],
            rate_d: [0.1; 3],
            derivative_cutoff: 30.0,
            rate_limit: [220f64.to_radians(); 3],
            integrator_limit: 0.6,
            moment_limit,
            inertia,
            inertia_products,
            actuator_time_constant: 0.0,
            input_stage: InputStageParams::flight_stack(),
            gyro_noise: crate::ftc::DEFAULT_GYRO_NOISE,
            noise_variation: crate::ftc::DEFAULT_NOISE_VARIATION,
        }
    }

    /// The gains the law runs with at step h: where K_pᵢ exceeds ω_m =
    /// [`lag_rate_bandwidth`](τ_m + the stage's delay + h/2), K_pᵢ, K_attᵢ are scaled by
    /// r = ω_m/K_pᵢ and K_iᵢ by r² (the loops keep their ratios and the PI zero its place
    /// relative to the attitude bandwidth). Then the noise cap (N1) of the hardened law
    /// ([`crate::FtcParams::noise_caps`]): gyro noise moves the command by J(K_p + K_d β/h)Δω
    /// per sample (β of (P3): the D-term's share), held to V uᵢ h on the mean, so where
    /// K_p + K_d β/h exceeds V uᵢ h/(√(2/π) Jᵢ d σ_ω) K_att, K_p and K_d are scaled by the
    /// ratio s and K_i by s². Returns (K_att, K_p, K_i, K_d).
    pub fn effective_gains(&self, h: f64) -> (Vec3, Vec3, Vec3, Vec3) {
        let (mut katt, mut kp, mut ki) =
            (Vec3::from(self.attitude_gain), Vec3::from(self.rate_p), Vec3::from(self.rate_i));
        let mut kd = Vec3::from(self.rate_d);
        if self.actuator_time_constant > 0.0 {
            let cap = lag_rate_bandwidth(
                self.actuator_time_constant + self.input_stage.delay() + 0.5 * h,
            );
            for i in 0..3 {
                if kp[i] > cap {
                    let r = cap / kp[i];
                    (katt[i], kp[i], ki[i]) = (katt[i] * r, cap, ki[i] * r * r);
                }
            }
        }
        if self.gyro_noise > 0.0 {
            let (_, d) = self.input_stage.rate_noise_gains(h);
            let beta = 1.0 - exp(-2.0 * core::f64::consts::PI * self.derivative_cutoff * h);
            let per_unit = crate::math::sqrt(2.0 / core::f64::consts::PI) * d * self.gyro_noise;
            for i in 0..3 {
                let cap =
                    self.noise_variation * self.moment_limit[i] * h / (self.inertia[i] * per_unit);
                let load = kp[i] + kd[i] * beta / h;
                if load > cap {
                    let s = cap / load;
                    (katt[i], kp[i], kd[i], ki[i]) =
                        (katt[i] * s, kp[i] * s, kd[i] * s, ki[i] * s * s);
                }
            }
        }
        (katt, kp, ki, kd)
    }

    pub fn nominal_inertia(&self) -> Mat3 {
        crate::inertia::inertia_matrix(self.inertia, self.inertia_products)
    }

    /// Every entry of [`crate::registry::PID`], then J* positive definite.
    pub fn validate(&self) -> Result<(), ParamError> {
        crate::registry::check_table(&crate::registry::PID, self)?;
        crate::inertia::check_positive_definite(&self.nominal_inertia())
    }
}

/// PID diagnostics.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PidStatus {
    /// ω_sp of (P1) (rad/s).
    pub rate_setpoint: [f64; 3],
    /// e_ω of (P2) (rad/s).
    pub rate_error: [f64; 3],
    /// ι of (P5) after the update (N·m).
    pub integrator: [f64; 3],
    /// α̂ of (P3) (rad/s²).
    pub acceleration: [f64; 3],
    /// Whether the unlimited moment of (P4) exceeded u_max on each axis.
    pub saturated: [bool; 3],
    /// Updates refused because an input was not finite (cumulative).
    pub rejected_inputs: u32,
    /// State updates refused because a new value was not finite (cumulative).
    pub rejected_updates: u32,
}

/// Every state of [`Pid`] (FMU get/set/serialize).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PidState {
    pub integrator: Vec3,
    pub acceleration: Vec3,
    pub previous_rates: Vec3,
    pub started: bool,
    pub last_output: Vec3,
    pub status: PidStatus,
    pub stage: InputStageState,
}

/// The PX4-style cascaded PID controller.
#[derive(Debug, Clone)]
pub struct Pid {
    params: PidParams,
    j: Mat3,
    s: PidState,
    stage: InputStage,
    /// (h, [`PidParams::effective_gains`] at h) for the last step length: a pure function of
    /// h and the parameters, not state.
    gains: (f64, (Vec3, Vec3, Vec3, Vec3)),
}

/// (P1): the body-rate setpoint, K_att = `katt`; the yaw error is wrapped through ±π.
pub fn rate_setpoint(
    p: &PidParams,
    katt: &Vec3,
    gamma: &Vec3,
    gamma_c: &Vec3,
    gamma_c_dot: &Vec3,
) -> Vec3 {
    let mut err = gamma_c - gamma;
    err[2] = crate::ftc::wrap_angle(err[2]);
    let euler_rate = gamma_c_dot + katt.component_mul(&err);
    let w = euler_rate_matrix_inverse(gamma) * euler_rate;
    Vec3::from_fn(|i, _| w[i].clamp(-p.rate_limit[i], p.rate_limit[i]))
}

/// (P3): one step of the filtered measured acceleration.
pub fn filtered_acceleration(previous: &Vec3, raw: &Vec3, cutoff_hz: f64, dt: f64) -> Vec3 {
    let beta = 1.0 - exp(-2.0 * core::f64::consts::PI * cutoff_hz * dt);
    previous + (raw - previous) * beta
}

/// (P5): the next integrator from the rate error and the unlimited moment of (P4).
pub fn next_integrator(
    p: &PidParams,
    ki: &Vec3,
    j: &Mat3,
    integrator: &Vec3,
    rate_error: &Vec3,
    unlimited: &Vec3,
    dt: f64,
) -> Vec3 {
    let e = Vec3::from_fn(|i, _| {
        if unlimited[i] > p.moment_limit[i] {
            rate_error[i].min(0.0)
        } else if unlimited[i] < -p.moment_limit[i] {
            rate_error[i].max(0.0)
        } else {
            rate_error[i]
        }
    });
    let next = integrator + j * ki.component_mul(&e) * dt;
    Vec3::from_fn(|i, _| {
        let lim = p.integrator_limit * p.moment_limit[i];
        next[i].clamp(-lim, lim)
    })
}

impl Pid {
    pub fn new(params: PidParams) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(Pid {
            params,
            j: params.nominal_inertia(),
            s: PidState::default(),
            stage: InputStage::new(params.input_stage),
            gains: (f64::NAN, (Vec3::zeros(), Vec3::zeros(), Vec3::zeros(), Vec3::zeros())),
        })
    }

    pub fn reset(&mut self) {
        self.s = PidState::default();
        self.stage.reset();
    }

    pub fn params(&self) -> &PidParams {
        &self.params
    }

    /// Replace the gains live; the integrator and the filter are kept.
    pub fn set_params(&mut self, params: PidParams) -> Result<(), ParamError> {
        params.validate()?;
        self.params = params;
        self.j = params.nominal_inertia();
        self.stage.set_params(params.input_stage);
        self.gains.0 = f64::NAN;
        Ok(())
    }

    pub fn status(&self) -> &PidStatus {
        &self.s.status
    }

    pub fn state(&self) -> PidState {
        PidState { stage: self.stage.state, ..self.s }
    }

    pub fn set_state(&mut self, s: &PidState) {
        self.s = *s;
        self.stage.state = s.stage;
    }

    /// One update, same contract as `Ftc::update`: (P1)–(P5).
    pub fn update(&mut self, meas: &Measurement, reference: &Reference, dt: f64) -> UpdateResult {
        let UpdateInputs { gamma, omega, gamma_c, gamma_c_dot } =
            check_update_inputs(meas, reference, dt, &mut self.s.status.rejected_inputs)?;
        let (gamma, omega) = self.stage.apply(&gamma, &omega, dt)?;
        let p = self.params;
        if self.gains.0 != dt {
            self.gains = (dt, p.effective_gains(dt));
        }
        let (katt, kp, ki, kd) = self.gains.1;
        let w_sp = rate_setpoint(&p, &katt, &gamma, &gamma_c, &gamma_c_dot);
        let e = w_sp - omega;
        // No previous sample on the first update: the derivative starts at zero.
        let accel = if self.s.started {
            filtered_acceleration(
                &self.s.acceleration,
                &((omega - self.s.previous_rates) / dt),
                p.derivative_cutoff,
                dt,
            )
        } else {
            Vec3::zeros()
        };
        let unlimited =
            self.j * (kp.component_mul(&e) - kd.component_mul(&accel)) + self.s.integrator;
        let tau = Vec3::from_fn(|i, _| unlimited[i].clamp(-p.moment_limit[i], p.moment_limit[i]));
        let next_i = next_integrator(&p, &ki, &self.j, &self.s.integrator, &e, &unlimited, dt);

        let mut rejected = 0u32;
        if next_i.iter().chain(accel.iter()).all(|v| v.is_finite()) {
            self.s.integrator = next_i;
            self.s.acceleration = accel;
        } else {
            rejected += 1;
        }
        let out = if tau.iter().all(|v| v.is_finite()) {
            tau
        } else {
            rejected += 1;
            self.s.last_output
        };
        self.s.previous_rates = omega;
        self.s.last_output = out;
        self.s.started = true;
        self.s.status.rate_setpoint = w_sp.into();
        self.s.status.rate_error = e.into();
        self.s.status.integrator = self.s.integrator.into();
        self.s.status.acceleration = self.s.acceleration.into();
        self.s.status.saturated = [0, 1, 2].map(|i| unlimited[i].abs() > p.moment_limit[i]);
        self.s.status.rejected_updates = self.s.status.rejected_updates.saturating_add(rejected);
        Ok(Moments::from_vec(&out))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "{a} vs {b}");
    }

    #[test]
    fn defaults_validate_and_are_bandwidths() {
        let p = PidParams::default();
        p.validate().unwrap();
        assert_eq!(p.rate_p, [40.0; 3]);
        assert_eq!(p.attitude_gain, [10.0; 3]);
        assert_eq!(p.rate_i, [400.0; 3]);
        assert_eq!(p.integrator_limit, 0.6);
    }

    /// (N1) on lee's yaw: u = 0.034 N·m, J = 0.1377 kg·m², the 40 Hz low-pass at 1 kHz
    /// (d = 0.0659751), σ_ω = 0.01, V = 2.5: the cap 2.5·0.034·0.001/(0.1377·√(2/π)·d·0.01)
    /// = 1.17264 against K_p + K_d β/h = 40 + 0.1·171.796 = 57.1796, so s = 0.0205080:
    /// K_p = 0.820321, K_att = 0.205080, K_i = 400 s² = 0.168232, K_d = 0.00205080. Roll with
    /// 10 N·m on 0.082 keeps its defaults.
    #[test]
    fn noise_cap_by_hand() {
        let p = PidParams {
            inertia: [0.082, 0.0845, 0.1377],
            moment_limit: [10.0, 10.0, 0.034],
            ..PidParams::default()
        };
        let (katt, kp, ki, kd) = p.effective_gains(0.001);
        let near = |a: f64, b: f64| assert!((a - b).abs() < 1e-6 * b, "{a} vs {b}");
        near(kp[2], 0.820_320_88);
        near(katt[2], 0.205_080_22);
        near(ki[2], 0.168_231_59);
        near(kd[2], 0.002_050_802);
        assert_eq!((kp[0], katt[0], ki[0], kd[0]), (40.0, 10.0, 400.0, 0.1));
        let off = PidParams { gyro_noise: 0.0, ..p };
        assert_eq!(off.effective_gains(0.001).1[2], 40.0);
    }

    #[test]
    fn p1_rate_setpoint_by_hand() {
        let p = PidParams { attitude_gain: [2.0, 3.0, 4.0], ..PidParams::default() };
        // Level: ℜ⁻¹ = I, so ω_sp = γ̇c + K_att (γc − γ) = [0.1+2·0.1, 0.2+3·(−0.1), 0+4·0.05].
        let katt = Vec3::from(p.attitude_gain);
        let w = rate_setpoint(
            &p,
            &katt,
            &Vec3::zeros(),
            &Vec3::new(0.1, -0.1, 0.05),
            &Vec3::new(0.1, 0.2, 0.0),
        );
        close(w[0], 0.3);
        close(w[1], -0.1);
        close(w[2], 0.2);
        // θ = 0.3: ℜ⁻¹ first row [1, 0, −sin θ]; Euler-rate setpoint [0, 0, 4·0.5 = 2].
        let (g, gc) = (Vec3::new(0.0, 0.3, 0.0), Vec3::new(0.0, 0.3, 0.5));
        let w = rate_setpoint(&p, &katt, &g, &gc, &Vec3::zeros());
        close(w[0], -2.0 * 0.3f64.sin());
        close(w[1], 0.0);
        close(w[2], 2.0 * 0.3f64.cos());
        // The limit: 100 rad attitude error gives ω̄.
        let big = Vec3::new(100.0, -100.0, 0.0);
        let w = rate_setpoint(&p, &katt, &Vec3::zeros(), &big, &Vec3::zeros());
        close(w[0], 220f64.to_radians());
        close(w[1], -220f64.to_radians());
        // Yaw wraps: a heading of 3.1 commanded from −3.1 is 0.0832 rad the short way, not
        // −6.2 the long way.
        let (g, gc) = (Vec3::new(0.0, 0.0, -3.1), Vec3::new(0.0, 0.0, 3.1));
        let w = rate_setpoint(&p, &katt, &g, &gc, &Vec3::zeros());
        close(w[2], 4.0 * (6.2 - 2.0 * core::f64::consts::PI));
    }

    #[test]
    fn p3_filter_by_hand() {
        // β = 1 − e^{−2π·10·0.001} = 1 − e^{−0.0628318…} = 0.0608986…
        let beta = 1.0 - (-0.02 * core::f64::consts::PI).exp();
        close(beta, 0.060_898_632_575_000_25);
        let a = filtered_acceleration(
            &Vec3::new(1.0, 0.0, -1.0),
            &Vec3::new(11.0, 2.0, -1.0),
            10.0,
            0.001,
        );
        close(a[0], 1.0 + 10.0 * beta);
        close(a[1], 2.0 * beta);
        close(a[2], -1.0);
    }

    #[test]
    fn p4_p5_first_update_by_hand() {
        let p = PidParams {
            attitude_gain: [2.0; 3],
            rate_p: [10.0; 3],
            rate_i: [50.0; 3],
            rate_d: [0.5; 3],
            inertia: [0.1, 0.2, 0.3],
            moment_limit: [1.0; 3],
            // The law's own equations: no filter in front, no noise cap.
            input_stage: InputStageParams::OFF,
            gyro_noise: 0.0,
            ..PidParams::default()
        };
        let mut c = Pid::new(p).unwrap();
        let m = Measurement { attitude: [0.0; 3], rates: [0.1, 0.0, 0.0] };
        let r = Reference { attitude: [0.2, 0.0, 0.0], rate: [0.0; 3] };
        // ω_sp = [0.4, 0, 0]; e = [0.3, 0, 0]; α̂ = 0; τ = J K_p e = 0.1·10·0.3 = 0.3.
        let tau = c.update(&m, &r, 0.001).unwrap();
        close(tau.x, 0.3);
        assert_eq!((tau.y, tau.z), (0.0, 0.0));
        // ι = h J K_i e = 0.001·0.1·50·0.3 = 1.5e-3.
        close(c.status().integrator[0], 1.5e-3);
        // Second update, ω = 0.2: raw α = 100, α̂ = β·100 with f_d = 30 Hz.
        let m2 = Measurement { attitude: [0.0; 3], rates: [0.2, 0.0, 0.0] };
        let tau = c.update(&m2, &r, 0.001).unwrap();
        let beta = 1.0 - (-2.0 * core::f64::consts::PI * 30.0 * 0.001).exp();
        let alpha = 100.0 * beta;
        close(c.status().acceleration[0], alpha);
        // τ = J(K_p·0.2 − K_d α̂) + ι₁.
        close(tau.x, 0.1 * (10.0 * 0.2 - 0.5 * alpha) + 1.5e-3);
        close(c.status().integrator[0], 1.5e-3 + 0.001 * 0.1 * 50.0 * 0.2);
    }

    #[test]
    fn output_limited_and_integrator_stops_at_the_limit() {
        let p = PidParams { moment_limit: [0.5; 3], rate_i: [1e4; 3], ..PidParams::default() };
        let mut c = Pid::new(p).unwrap();
        let m = Measurement { attitude: [0.0; 3], rates: [0.0; 3] };
        let r = Reference { attitude: [1.0, -1.0, 0.0], rate: [0.0; 3] };
        // ω_sp = ±ω̄ (10 rad/s asked); τ_u = 0.082·40·3.84 = 12.6 > 0.5: saturated from the
        // first update, so the integrator never grows toward the saturating side.
        for _ in 0..100 {
            let tau = c.update(&m, &r, 0.001).unwrap();
            assert_eq!(tau.x, 0.5);
            assert_eq!(tau.y, -0.5);
        }
        assert_eq!(c.status().integrator[0], 0.0);
        assert_eq!(c.status().integrator[1], 0.0);
        assert_eq!(c.status().saturated, [true, true, false]);
        // Unsaturated, the integrator is clamped at f_I u_max = 0.6·10.
        let p = PidParams { rate_i: [1e6; 3], ..PidParams::default() };
        let mut c = Pid::new(p).unwrap();
        let r = Reference { attitude: [0.0; 3], rate: [0.0; 3] };
        let m = Measurement { attitude: [0.0; 3], rates: [-0.01, 0.0, 0.0] };
        for _ in 0..100 {
            c.update(&m, &r, 0.001).unwrap();
        }
        close(c.status().integrator[0], 0.6 * 10.0);
    }

    #[test]
    fn next_integrator_keeps_the_component_that_leaves_the_limit() {
        let p = PidParams { rate_i: [10.0; 3], inertia: [1.0; 3], ..PidParams::default() };
        let j = p.nominal_inertia();
        // Axis 0 saturated positive with e > 0 (blocked), axis 1 saturated positive with e < 0
        // (kept: it unwinds), axis 2 free.
        let n = next_integrator(
            &p,
            &Vec3::from(p.rate_i),
            &j,
            &Vec3::zeros(),
            &Vec3::new(1.0, -1.0, 1.0),
            &Vec3::new(20.0, 20.0, 0.0),
            0.01,
        );
        assert_eq!(n[0], 0.0);
        close(n[1], -0.1);
        close(n[2], 0.1);
    }

    #[test]
    fn bad_inputs_are_refused_and_counted() {
        let mut c = Pid::new(PidParams::default()).unwrap();
        let m = Measurement { attitude: [f64::NAN, 0.0, 0.0], rates: [0.0; 3] };
        assert!(c.update(&m, &Reference::default(), 0.001).is_err());
        assert_eq!(c.status().rejected_inputs, 1);
        let m = Measurement { attitude: [0.0; 3], rates: [0.0; 3] };
        assert!(c.update(&m, &Reference::default(), 0.0).is_err());
        let e = PidParams { integrator_limit: 1.5, ..PidParams::default() }.validate();
        assert_eq!(e.unwrap_err().name, "integrator_limit");
    }
}
