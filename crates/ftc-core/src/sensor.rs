//! What a vehicle's sensors report: the gyro (white noise, a bias random walk, optional
//! quantisation) and the attitude estimate (white noise, a first-order estimator lag,
//! optional quantisation), both delayed by k samples. One draw per plant step, from one
//! seeded generator, so a run is bit-reproducible on every platform. Every part is off by
//! default: the measured signals then equal the true ones bit for bit (the paper's world).
//!
//! Per step of length h, in this order (S1)–(S5):
//! - (S1) b ← b + σ_b √h n_b, the gyro bias random walk (σ_b in rad/s/√s);
//! - (S2) ω̃ = q_ω(ω + b + σ_ω n_ω);
//! - (S3) γ_l ← γ_l + (1 − e^{−h/τ_e}) wrap(γ − γ_l), the estimator lag (γ_l = γ when τ_e = 0);
//! - (S4) γ̃ = q_γ(γ_l + σ_γ n_γ);
//! - (S5) the pair (γ̃, ω̃) enters a delay line; the output is the pair of k steps ago.
//!
//! n are independent standard normal draws (SplitMix64, Box–Muller) and q_x(v) = x·round(v/x)
//! (identity for x = 0). `docs/paper-map.md`, "Sensors", gives each default range's source.

use crate::error::{ParamError, Range};
use crate::math::{cos, exp, ln, round, sqrt};
use crate::types::Vec3;
use serde::{Deserialize, Serialize};

/// Largest sample delay k of (S5).
pub const MAX_SENSOR_DELAY: usize = 32;

/// The sensor model's parameters; every default 0 (off).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SensorParams {
    /// σ_ω of (S2): gyro white noise per sample, 1 σ (rad/s).
    pub gyro_noise: f64,
    /// σ_b of (S1): gyro bias random walk (rad/s/√s).
    pub gyro_bias_walk: f64,
    /// b(0) of (S1): the gyro bias at start (rad/s).
    pub gyro_bias: [f64; 3],
    /// σ_γ of (S4): attitude-estimate white noise per sample, 1 σ (rad).
    pub attitude_noise: f64,
    /// τ_e of (S3): the attitude estimator's first-order lag (s); 0 = none.
    pub estimator_lag: f64,
    /// k of (S5): samples of delay on both signals.
    pub delay: u32,
    /// Quantum of the gyro (rad/s, one LSB); 0 = none.
    pub gyro_quantum: f64,
    /// Quantum of the attitude estimate (rad); 0 = none.
    pub attitude_quantum: f64,
    /// Seed of the noise generator.
    pub seed: u32,
}

impl SensorParams {
    /// Whether any part acts (otherwise measured = true, bit for bit).
    pub fn active(&self) -> bool {
        self.gyro_noise > 0.0
            || self.gyro_bias_walk > 0.0
            || self.gyro_bias.iter().any(|b| *b != 0.0)
            || self.attitude_noise > 0.0
            || self.estimator_lag > 0.0
            || self.delay > 0
            || self.gyro_quantum > 0.0
            || self.attitude_quantum > 0.0
    }

    /// The ranges are the plant registry's (`sensors.*`); this checks the delay capacity.
    pub fn validate(&self) -> Result<(), ParamError> {
        if self.delay as usize > MAX_SENSOR_DELAY {
            return Err(ParamError {
                name: "sensors.delay",
                value: self.delay as f64,
                allowed: Range::closed(0.0, MAX_SENSOR_DELAY as f64),
                reason: "the sensor delay line holds at most 32 samples",
            });
        }
        Ok(())
    }
}

/// SplitMix64 (Steele, Lea, Flood 2014) as a stream: one 64-bit draw per call.
pub fn splitmix64_next(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// One standard normal draw by Box–Muller from two uniform draws in (0, 1].
pub fn standard_normal(state: &mut u64) -> f64 {
    let u1 = ((splitmix64_next(state) >> 11) as f64 + 1.0) / (1u64 << 53) as f64;
    let u2 = (splitmix64_next(state) >> 11) as f64 / (1u64 << 53) as f64;
    sqrt(-2.0 * ln(u1)) * cos(2.0 * core::f64::consts::PI * u2)
}

/// q_x(v) = x round(v/x); x = 0 leaves v.
pub fn quantise(v: f64, quantum: f64) -> f64 {
    if quantum > 0.0 {
        quantum * round(v / quantum)
    } else {
        v
    }
}

/// The sensors' state: generator, bias, estimator, delay line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SensorState {
    pub rng: u64,
    pub bias: Vec3,
    /// γ_l of (S3).
    pub lagged: Vec3,
    /// (γ̃, ω̃) of the last `MAX_SENSOR_DELAY + 1` steps; `head` is the newest.
    pub line: [[f64; 6]; MAX_SENSOR_DELAY + 1],
    pub head: u32,
    /// Samples taken since start (the line is filled with the first one).
    pub samples: u64,
}

/// The seeded sensor model.
#[derive(Debug, Clone)]
pub struct Sensor {
    params: SensorParams,
    s: SensorState,
}

impl Sensor {
    pub fn new(params: SensorParams) -> Self {
        let s = SensorState {
            rng: 0,
            bias: Vec3::zeros(),
            lagged: Vec3::zeros(),
            line: [[0.0; 6]; MAX_SENSOR_DELAY + 1],
            head: 0,
            samples: 0,
        };
        let mut sensor = Sensor { params, s };
        sensor.reset();
        sensor
    }

    /// Back to the start: bias b(0), generator at its seed, empty line.
    pub fn reset(&mut self) {
        self.s.rng = 0x5e45_0000_0000_0000 ^ u64::from(self.params.seed);
        self.s.bias = Vec3::from(self.params.gyro_bias);
        self.s.lagged = Vec3::zeros();
        self.s.head = 0;
        self.s.samples = 0;
    }

    /// New parameters, the state kept (live changes); the generator keeps its stream.
    pub fn set_params(&mut self, params: SensorParams) {
        self.params = params;
    }

    pub fn params(&self) -> &SensorParams {
        &self.params
    }
    pub fn state(&self) -> &SensorState {
        &self.s
    }
    pub fn set_state(&mut self, s: &SensorState) {
        self.s = *s;
        self.s.head %= (MAX_SENSOR_DELAY + 1) as u32;
    }

    /// (S1)–(S5) for one step of length `h` (0 at start) on the true γ, ω: the measured
    /// attitude and rates. Off, it returns γ, ω themselves.
    pub fn sample(&mut self, gamma: &Vec3, omega: &Vec3, h: f64) -> (Vec3, Vec3) {
        let p = self.params;
        if !p.active() {
            return (*gamma, *omega);
        }
        let s = &mut self.s;
        if p.gyro_bias_walk > 0.0 && h > 0.0 {
            for i in 0..3 {
                s.bias[i] += p.gyro_bias_walk * sqrt(h) * standard_normal(&mut s.rng);
            }
        }
        let mut gyro = Vec3::zeros();
        for i in 0..3 {
            let n =
                if p.gyro_noise > 0.0 { p.gyro_noise * standard_normal(&mut s.rng) } else { 0.0 };
            gyro[i] = quantise(omega[i] + s.bias[i] + n, p.gyro_quantum);
        }
        if s.samples == 0 || p.estimator_lag <= 0.0 {
            s.lagged = *gamma;
        } else {
            let g = 1.0 - exp(-h / p.estimator_lag);
            for i in 0..3 {
                let e = gamma[i] - s.lagged[i];
                let e = if i == 2 { crate::ftc::wrap_angle(e) } else { e };
                s.lagged[i] += g * e;
            }
        }
        let mut att = Vec3::zeros();
        for i in 0..3 {
            let n = if p.attitude_noise > 0.0 {
                p.attitude_noise * standard_normal(&mut s.rng)
            } else {
                0.0
            };
            att[i] = quantise(s.lagged[i] + n, p.attitude_quantum);
        }
        let row = [att[0], att[1], att[2], gyro[0], gyro[1], gyro[2]];
        let cap = (MAX_SENSOR_DELAY + 1) as u32;
        if s.samples == 0 {
            s.line = [row; MAX_SENSOR_DELAY + 1];
            s.head = 0;
        } else {
            s.head = (s.head + 1) % cap;
            s.line[s.head as usize] = row;
        }
        s.samples += 1;
        let k = (p.delay as usize).min(MAX_SENSOR_DELAY) as u32;
        let out = s.line[((s.head + cap - k) % cap) as usize];
        (Vec3::new(out[0], out[1], out[2]), Vec3::new(out[3], out[4], out[5]))
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn off_is_the_identity() {
        let mut s = Sensor::new(SensorParams::default());
        let g = Vec3::new(0.1, -0.2, 3.0);
        let w = Vec3::new(-0.0, 1e-300, 5.0);
        let (a, r) = s.sample(&g, &w, 0.001);
        assert_eq!((a, r), (g, w));
        assert_eq!(r[0].to_bits(), (-0.0f64).to_bits());
    }

    #[test]
    fn splitmix_and_box_muller_by_hand() {
        // SplitMix64 from state 0: the reference sequence's first value.
        let mut st = 0u64;
        assert_eq!(splitmix64_next(&mut st), 0xe220_a839_7b1d_cdaf);
        // Box–Muller: u1 = (x1>>11 + 1)/2^53, u2 = (x2>>11)/2^53, n = √(−2 ln u1) cos 2πu2.
        let mut st = 0u64;
        let x1 = splitmix64_next(&mut st);
        let x2 = splitmix64_next(&mut st);
        let u1 = ((x1 >> 11) as f64 + 1.0) / 9_007_199_254_740_992.0;
        let u2 = (x2 >> 11) as f64 / 9_007_199_254_740_992.0;
        let n = (-2.0 * u1.ln()).sqrt() * (2.0 * core::f64::consts::PI * u2).cos();
        let mut st = 0u64;
        assert!((standard_normal(&mut st) - n).abs() < 1e-12);
    }

    #[test]
    fn noise_has_its_sigma_and_the_seed_fixes_it() {
        let p = SensorParams { gyro_noise: 0.01, attitude_noise: 0.002, ..Default::default() };
        let mut s = Sensor::new(p);
        let n = 20_000;
        let (mut sg, mut sa) = (0.0, 0.0);
        for _ in 0..n {
            let (a, r) = s.sample(&Vec3::zeros(), &Vec3::zeros(), 0.001);
            sg += r[0] * r[0];
            sa += a[1] * a[1];
        }
        let (sg, sa) = ((sg / n as f64).sqrt(), (sa / n as f64).sqrt());
        // 1 σ of a 20 000-sample estimate of σ is σ/√(2n) = 0.5 %: 3 % is six of them.
        assert!((sg / 0.01 - 1.0).abs() < 0.03, "gyro σ {sg}");
        assert!((sa / 0.002 - 1.0).abs() < 0.03, "attitude σ {sa}");
        let mut a = Sensor::new(p);
        let mut b = Sensor::new(p);
        let mut c = Sensor::new(SensorParams { seed: 7, ..p });
        let x = Vec3::new(0.1, 0.2, 0.3);
        let (ra, rb, rc) =
            (a.sample(&x, &x, 0.001), b.sample(&x, &x, 0.001), c.sample(&x, &x, 0.001));
        assert_eq!(ra, rb);
        assert_ne!(ra.1, rc.1);
    }

    #[test]
    fn delay_lag_bias_and_quantum_by_hand() {
        // Delay 2: the output at step k is the input of step k − 2 (the first repeats).
        let mut s = Sensor::new(SensorParams { delay: 2, ..Default::default() });
        let outs: Vec<f64> =
            (0..5).map(|k| s.sample(&Vec3::repeat(k as f64), &Vec3::zeros(), 0.001).0[0]).collect();
        assert_eq!(outs, [0.0, 0.0, 0.0, 1.0, 2.0]);
        // Lag τ_e = 0.01 s, h = 0.001: γ_l = 0 then 1 − e^{−0.1} = 0.0951625819… of a unit step.
        let mut s = Sensor::new(SensorParams { estimator_lag: 0.01, ..Default::default() });
        s.sample(&Vec3::zeros(), &Vec3::zeros(), 0.0);
        let a = s.sample(&Vec3::repeat(1.0), &Vec3::zeros(), 0.001).0;
        assert!((a[0] - 0.095_162_581_964_040_43).abs() < 1e-15);
        // The yaw lag goes the short way through ±π: from 3.1 toward −3.1 is +0.0832 rad.
        let mut s = Sensor::new(SensorParams { estimator_lag: 0.01, ..Default::default() });
        s.sample(&Vec3::new(0.0, 0.0, 3.1), &Vec3::zeros(), 0.0);
        let a = s.sample(&Vec3::new(0.0, 0.0, -3.1), &Vec3::zeros(), 0.001).0;
        let e = 2.0 * core::f64::consts::PI - 6.2;
        assert!((a[2] - (3.1 + 0.095_162_581_964_040_43 * e)).abs() < 1e-12, "{}", a[2]);
        // A constant bias adds; the quantum rounds: 0.0123 + 0.001 → 0.013 at 1e-3.
        let mut s = Sensor::new(SensorParams {
            gyro_bias: [0.001, 0.0, 0.0],
            gyro_quantum: 1e-3,
            ..Default::default()
        });
        let r = s.sample(&Vec3::zeros(), &Vec3::new(0.0123, 0.0, 0.0), 0.001).1;
        assert!((r[0] - 0.013).abs() < 1e-15);
        assert_eq!(quantise(0.26, 0.5), 0.5);
        assert_eq!(quantise(0.24, 0.5), 0.0);
    }

    #[test]
    fn bias_walk_grows_as_the_root_of_time() {
        // σ_b √t after t: 1e-3 rad/s/√s over 10 s is 3.16e-3 rad/s (1 σ), over 400 runs.
        let mut sq = 0.0;
        let runs = 400;
        for seed in 0..runs {
            let p = SensorParams { gyro_bias_walk: 1e-3, seed, ..Default::default() };
            let mut s = Sensor::new(p);
            for _ in 0..10_000 {
                s.sample(&Vec3::zeros(), &Vec3::zeros(), 0.001);
            }
            sq += s.state().bias[0] * s.state().bias[0];
        }
        let sigma = (sq / runs as f64).sqrt();
        // 400 draws: the estimate of σ is within ±3.5 % (1 σ); 12 % is over three.
        assert!((sigma / (1e-3 * 10f64.sqrt()) - 1.0).abs() < 0.12, "{sigma}");
    }
}
