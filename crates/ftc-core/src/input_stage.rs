//! The flight stack's input stage, shared by every law: what a controller does to its
//! sensors before the law sees them (PX4's `IMU_GYRO_CUTOFF` low-pass and `IMU_GYRO_NF0`
//! notch on the gyro; its attitude estimator's complementary filter). Off, every part is the
//! identity bit for bit.
//!
//! Per update of length h, in order (F1)–(F3); `docs/paper-map.md`, "Input stage":
//! - (F1) a 2nd-order Butterworth low-pass at f_c on each rate, by the bilinear transform
//!   with the cut-off prewarped: Ω = tan(π f_c h), c = 1 + √2 Ω + Ω², b₀ = Ω²/c, b₁ = 2b₀,
//!   b₂ = b₀, a₁ = 2(Ω² − 1)/c, a₂ = (1 − √2 Ω + Ω²)/c (transposed direct form II,
//!   started at rest on the first sample);
//! - (F2) a notch at f₀ of bandwidth Δf: α = tan(π Δf h), β = −cos(2π f₀ h), b₀ = b₂ =
//!   1/(1 + α), b₁ = a₁ = 2β/(1 + α), a₂ = (1 − α)/(1 + α);
//! - (F3) a complementary filter on the attitude: γ_p = γ_f + h ℜ(γ_f) ω_f, then
//!   γ_f = γ_p + (1 − e^{−h/τ_c}) wrap(γ − γ_p), so that γ_f follows the integrated filtered
//!   gyro above 1/(2π τ_c) and the attitude estimate below it.
//!
//! Each part's low-frequency group delay goes into the law's delay budget
//! ([`InputStageParams::delay`]): √2/(2π f_c) for (F1), Δf/(2π f₀²) for (F2).

use crate::error::UpdateError;
use crate::kinematics::euler_rate_matrix;
use crate::math::{cos, exp, sqrt};
use crate::types::Vec3;
use serde::{Deserialize, Serialize};

/// PX4's `IMU_GYRO_CUTOFF` default (Hz).
pub const PX4_GYRO_CUTOFF: f64 = 40.0;
/// PX4's `IMU_GYRO_NF0_BW` default (Hz); its notch is off by default (`IMU_GYRO_NF0_FRQ` 0).
pub const PX4_NOTCH_BANDWIDTH: f64 = 20.0;
/// τ_c of (F3) by default (s): 20 ms, a tenth of the attitude loop's time scale on the
/// slowest family vehicle, so the estimate's white noise is cut √(2τ_c/h) = 6.3 times.
pub const DEFAULT_ATTITUDE_BLEND: f64 = 0.02;

/// The stage's parameters. [`InputStageParams::OFF`] is the identity;
/// [`InputStageParams::flight_stack`] PX4's defaults and the complementary filter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InputStageParams {
    /// f_c of (F1) (Hz); 0 = off.
    pub gyro_cutoff: f64,
    /// f₀ of (F2) (Hz); 0 = off.
    pub notch_frequency: f64,
    /// Δf of (F2) (Hz).
    pub notch_bandwidth: f64,
    /// τ_c of (F3) (s); 0 = off.
    pub attitude_blend: f64,
}

impl Default for InputStageParams {
    fn default() -> Self {
        InputStageParams::flight_stack()
    }
}

impl InputStageParams {
    /// Every part off.
    pub const OFF: InputStageParams = InputStageParams {
        gyro_cutoff: 0.0,
        notch_frequency: 0.0,
        notch_bandwidth: PX4_NOTCH_BANDWIDTH,
        attitude_blend: 0.0,
    };

    /// The gyro low-pass at PX4's default, no notch, the complementary filter at
    /// [`DEFAULT_ATTITUDE_BLEND`].
    pub const fn flight_stack() -> Self {
        InputStageParams {
            gyro_cutoff: PX4_GYRO_CUTOFF,
            notch_frequency: 0.0,
            notch_bandwidth: PX4_NOTCH_BANDWIDTH,
            attitude_blend: DEFAULT_ATTITUDE_BLEND,
        }
    }

    /// Whether any part acts.
    pub fn active(&self) -> bool {
        self.gyro_cutoff > 0.0 || self.notch_frequency > 0.0 || self.attitude_blend > 0.0
    }

    /// (σ_y, σ_Δy) per unit σ of white gyro noise at step h: the noise the law sees on a
    /// rate and on its sample-to-sample change, through (F1) ([`Biquad::noise_gains`]);
    /// (1, √2) with the low-pass off. The notch is left out: its gain is at most 1.
    pub fn rate_noise_gains(&self, h: f64) -> (f64, f64) {
        if self.gyro_cutoff > 0.0 && self.gyro_cutoff * h < 0.5 {
            Biquad::butterworth(self.gyro_cutoff, h).noise_gains()
        } else {
            (1.0, core::f64::consts::SQRT_2)
        }
    }

    /// The stage's low-frequency group delay on the rates (s): √2/(2π f_c) + Δf/(2π f₀²).
    pub fn delay(&self) -> f64 {
        let two_pi = 2.0 * core::f64::consts::PI;
        let lp = if self.gyro_cutoff > 0.0 {
            core::f64::consts::SQRT_2 / (two_pi * self.gyro_cutoff)
        } else {
            0.0
        };
        let notch = if self.notch_frequency > 0.0 {
            self.notch_bandwidth / (two_pi * self.notch_frequency * self.notch_frequency)
        } else {
            0.0
        };
        lp + notch
    }
}

/// A biquad's coefficients (a₀ = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Biquad {
    pub b: [f64; 3],
    pub a: [f64; 2],
}

impl Biquad {
    /// (F1) at f_c (Hz), step h (s).
    pub fn butterworth(cutoff: f64, h: f64) -> Biquad {
        let o = libm::tan(core::f64::consts::PI * cutoff * h);
        let r2 = core::f64::consts::SQRT_2;
        let c = 1.0 + r2 * o + o * o;
        let b0 = o * o / c;
        Biquad { b: [b0, 2.0 * b0, b0], a: [2.0 * (o * o - 1.0) / c, (1.0 - r2 * o + o * o) / c] }
    }

    /// (F2) at f₀ (Hz), bandwidth Δf (Hz), step h (s).
    pub fn notch(frequency: f64, bandwidth: f64, h: f64) -> Biquad {
        let alpha = libm::tan(core::f64::consts::PI * bandwidth * h);
        let beta = -cos(2.0 * core::f64::consts::PI * frequency * h);
        let a0 = 1.0 + alpha;
        let b0 = 1.0 / a0;
        let b1 = 2.0 * beta / a0;
        Biquad { b: [b0, b1, b0], a: [b1, (1.0 - alpha) / a0] }
    }

    /// (σ_y, σ_Δy) for unit white noise in: r₀ = Σhₖ² and r₁ = Σhₖhₖ₊₁ of the impulse
    /// response h, from the stationary state covariance P = APAᵀ + BBᵀ of the transposed
    /// form (A = [[−a₁, 1], [−a₂, 0]], B = [b₁ − a₁b₀, b₂ − a₂b₀], y = s₁ + b₀x):
    /// r₀ = P₁₁ + b₀², r₁ = (AP)₁₁ + B₁b₀, σ_y = √r₀, σ_Δy = √(2(r₀ − r₁)).
    pub fn noise_gains(&self) -> (f64, f64) {
        let (a1, a2) = (self.a[0], self.a[1]);
        let b0 = self.b[0];
        let (b1, b2) = (self.b[1] - a1 * b0, self.b[2] - a2 * b0);
        // P₁₁ from the three equations of P = APAᵀ + BBᵀ (P₂₂ and P₁₂ eliminated).
        let p = (b1 * b1 + b2 * b2 - 2.0 * a1 * b1 * b2 / (1.0 + a2))
            / (1.0 - a1 * a1 - a2 * a2 + 2.0 * a1 * a1 * a2 / (1.0 + a2));
        let q = (a1 * a2 * p + b1 * b2) / (1.0 + a2);
        let r0 = p + b0 * b0;
        let r1 = -a1 * p + q + b1 * b0;
        (sqrt(r0), sqrt(2.0 * (r0 - r1)))
    }

    /// One sample through transposed direct form II: y = b₀x + s₁, s₁ ← b₁x − a₁y + s₂,
    /// s₂ ← b₂x − a₂y (`d` = (s₁, s₂)).
    pub fn apply(&self, d: &mut [f64; 2], x: f64) -> f64 {
        let y = self.b[0] * x + d[0];
        d[0] = self.b[1] * x - self.a[0] * y + d[1];
        d[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    /// The state at which a constant input x is the output (unit DC gain): s₂ = (b₂ − a₂)x,
    /// s₁ = (b₁ − a₁)x + s₂. Finite for every cut-off, unlike direct form II's x/(1 + a₁ + a₂)
    /// as Ω → 0.
    pub fn rest(&self, x: f64) -> [f64; 2] {
        let s2 = (self.b[2] - self.a[1]) * x;
        [(self.b[1] - self.a[0]) * x + s2, s2]
    }
}

/// The stage's state (saved with the law's state).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputStageState {
    pub lowpass: [[f64; 2]; 3],
    pub notch: [[f64; 2]; 3],
    /// γ_f of (F3).
    pub attitude: Vec3,
    pub started: bool,
}

/// The running stage: parameters, coefficients for the last step, state.
#[derive(Debug, Clone)]
pub struct InputStage {
    params: InputStageParams,
    /// (h, low-pass, notch, 1 − e^{−h/τ_c}) for the last h: a pure function of h and the
    /// parameters, not state.
    coefficients: (f64, Biquad, Biquad, f64),
    pub state: InputStageState,
}

impl InputStage {
    pub fn new(params: InputStageParams) -> Self {
        let none = Biquad { b: [1.0, 0.0, 0.0], a: [0.0, 0.0] };
        InputStage {
            params,
            coefficients: (f64::NAN, none, none, 0.0),
            state: InputStageState::default(),
        }
    }

    pub fn reset(&mut self) {
        self.state = InputStageState::default();
    }

    /// New parameters; the state is kept, the coefficients recomputed at the next sample.
    pub fn set_params(&mut self, params: InputStageParams) {
        self.params = params;
        self.coefficients.0 = f64::NAN;
    }

    fn coefficients_for(&mut self, h: f64) -> (Biquad, Biquad, f64) {
        if self.coefficients.0 != h {
            let p = &self.params;
            let lp = Biquad::butterworth(p.gyro_cutoff, h);
            let notch = Biquad::notch(p.notch_frequency, p.notch_bandwidth, h);
            let g = if p.attitude_blend > 0.0 { 1.0 - exp(-h / p.attitude_blend) } else { 1.0 };
            self.coefficients = (h, lp, notch, g);
        }
        (self.coefficients.1, self.coefficients.2, self.coefficients.3)
    }

    /// (F1)–(F3) on the measured γ, ω: what the law sees. Off, γ and ω unchanged. A filter
    /// at or above half the sample rate 1/(2h) is refused, the state kept.
    pub fn apply(
        &mut self,
        gamma: &Vec3,
        omega: &Vec3,
        h: f64,
    ) -> Result<(Vec3, Vec3), UpdateError> {
        let p = self.params;
        if !p.active() {
            return Ok((*gamma, *omega));
        }
        let notch_width = if p.notch_frequency > 0.0 { p.notch_bandwidth } else { 0.0 };
        for (name, f) in [
            ("gyro_cutoff", p.gyro_cutoff),
            ("notch_frequency", p.notch_frequency),
            ("notch_bandwidth", notch_width),
        ] {
            if f * h >= 0.5 {
                return Err(UpdateError::AboveNyquist { name, frequency: f, dt: h });
            }
        }
        let (lp, notch, g) = self.coefficients_for(h);
        let s = &mut self.state;
        let first = !s.started;
        let mut w = *omega;
        for i in 0..3 {
            if p.gyro_cutoff > 0.0 {
                if first {
                    s.lowpass[i] = lp.rest(w[i]);
                }
                w[i] = lp.apply(&mut s.lowpass[i], w[i]);
            }
            if p.notch_frequency > 0.0 {
                if first {
                    s.notch[i] = notch.rest(w[i]);
                }
                w[i] = notch.apply(&mut s.notch[i], w[i]);
            }
        }
        let att = if p.attitude_blend <= 0.0 || first {
            *gamma
        } else {
            let (rm, _) = euler_rate_matrix(&s.attitude);
            let pred = s.attitude + rm * w * h;
            let mut e = gamma - pred;
            e[2] = crate::ftc::wrap_angle(e[2]);
            pred + e * g
        };
        s.attitude = att;
        s.started = true;
        Ok((att, w))
    }
}

/// White noise of σ per sample through (F1): σ √(Σ hₖ²), the filter's noise gain, with hₖ
/// its impulse response (summed until it has decayed below 1e-12).
pub fn lowpass_noise_gain(cutoff: f64, h: f64) -> f64 {
    let f = Biquad::butterworth(cutoff, h);
    let mut d = [0.0; 2];
    let mut sum = 0.0;
    let mut x = 1.0;
    for k in 0..100_000 {
        let y = f.apply(&mut d, x);
        x = 0.0;
        sum += y * y;
        if k > 10 && y.abs() < 1e-12 && d[0].abs() < 1e-12 && d[1].abs() < 1e-12 {
            break;
        }
    }
    sqrt(sum)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn off_is_the_identity() {
        let mut s = InputStage::new(InputStageParams::OFF);
        let g = Vec3::new(0.1, -0.0, 3.0);
        let w = Vec3::new(1.0, 2.0, 3.0);
        assert_eq!(s.apply(&g, &w, 0.001).unwrap(), (g, w));
    }

    #[test]
    fn butterworth_coefficients_by_hand() {
        // f_c = 40 Hz, h = 1 ms: Ω = tan(0.04π) = 0.12632938…, b₀ = Ω²/c = 0.01335920…
        let f = Biquad::butterworth(40.0, 0.001);
        let o: f64 = 0.126_329_378_446_108_17;
        let c = 1.0 + 2f64.sqrt() * o + o * o;
        assert!((f.b[0] - o * o / c).abs() < 1e-15);
        assert!((f.b[0] - 0.013_359_200_0).abs() < 1e-9, "{}", f.b[0]);
        // DC gain 1: (b₀ + b₁ + b₂)/(1 + a₁ + a₂).
        let dc = (f.b[0] + f.b[1] + f.b[2]) / (1.0 + f.a[0] + f.a[1]);
        assert!((dc - 1.0).abs() < 1e-12);
        // −3 dB at f_c: |H(e^{jωh})| at ω = 2π·40 is 1/√2 (the prewarped bilinear design).
        let z = num_complex_unit(2.0 * core::f64::consts::PI * 40.0 * 0.001);
        let mag = biquad_gain(&f, z);
        assert!((mag - 0.5f64.sqrt()).abs() < 1e-9, "{mag}");
    }

    /// e^{jθ} as (re, im).
    fn num_complex_unit(theta: f64) -> (f64, f64) {
        (theta.cos(), theta.sin())
    }

    /// |B(z)/A(z)| at z = e^{jθ}, with z⁻¹ = conj(z).
    fn biquad_gain(f: &Biquad, z: (f64, f64)) -> f64 {
        let zi = (z.0, -z.1);
        let zi2 = (zi.0 * zi.0 - zi.1 * zi.1, 2.0 * zi.0 * zi.1);
        let num = (f.b[0] + f.b[1] * zi.0 + f.b[2] * zi2.0, f.b[1] * zi.1 + f.b[2] * zi2.1);
        let den = (1.0 + f.a[0] * zi.0 + f.a[1] * zi2.0, f.a[0] * zi.1 + f.a[1] * zi2.1);
        (num.0.hypot(num.1)) / (den.0.hypot(den.1))
    }

    #[test]
    fn notch_removes_its_frequency_and_passes_dc() {
        let f = Biquad::notch(80.0, 20.0, 0.001);
        let at =
            |hz: f64| biquad_gain(&f, num_complex_unit(2.0 * core::f64::consts::PI * hz * 1e-3));
        assert!(at(80.0) < 1e-9, "{}", at(80.0));
        assert!((at(0.0) - 1.0).abs() < 1e-12);
        // −3 dB at the band's edges f₀ ± Δf/2 (approximately, for Δf ≪ f_s).
        assert!((at(90.5) - 0.5f64.sqrt()).abs() < 0.03, "{}", at(90.5));
    }

    /// A filter at or above half the sample rate is refused, naming it, and the state kept.
    #[test]
    fn filters_above_nyquist_are_refused() {
        let mut s = InputStage::new(InputStageParams::flight_stack());
        s.apply(&Vec3::zeros(), &Vec3::repeat(0.1), 0.001).unwrap();
        let kept = s.state;
        // 40 Hz at h = 12.5 ms: 0.5 of the sample rate.
        let e = s.apply(&Vec3::zeros(), &Vec3::repeat(0.2), 0.0125).unwrap_err();
        assert!(e.to_string().contains("gyro_cutoff"), "{e}");
        assert_eq!(s.state, kept);
        let wide = InputStageParams {
            notch_frequency: 80.0,
            notch_bandwidth: 600.0,
            ..InputStageParams::OFF
        };
        let mut s = InputStage::new(wide);
        let e = s.apply(&Vec3::zeros(), &Vec3::zeros(), 0.001).unwrap_err();
        assert!(e.to_string().contains("notch_bandwidth"), "{e}");
        // The bandwidth of a notch that is off is not checked.
        let off = InputStageParams { notch_bandwidth: 600.0, ..InputStageParams::flight_stack() };
        assert!(InputStage::new(off).apply(&Vec3::zeros(), &Vec3::zeros(), 0.001).is_ok());
    }

    #[test]
    fn delay_budget_by_hand() {
        let p = InputStageParams { notch_frequency: 80.0, ..InputStageParams::flight_stack() };
        // √2/(2π·40) = 5.6270e-3 s; 20/(2π·80²) = 4.9736e-4 s.
        let want = 2f64.sqrt() / (2.0 * core::f64::consts::PI * 40.0)
            + 20.0 / (2.0 * core::f64::consts::PI * 6400.0);
        assert!((p.delay() - want).abs() < 1e-15);
        assert!((p.delay() - 6.124_4e-3).abs() < 1e-6, "{}", p.delay());
        assert_eq!(InputStageParams::OFF.delay(), 0.0);
    }

    #[test]
    fn lowpass_starts_at_rest_and_cuts_white_noise() {
        let mut s = InputStage::new(InputStageParams { attitude_blend: 0.0, ..Default::default() });
        // A constant input passes unchanged from the first sample (started at rest).
        for _ in 0..5 {
            let (_, w) = s.apply(&Vec3::zeros(), &Vec3::repeat(0.7), 0.001).unwrap();
            assert!((w[0] - 0.7).abs() < 1e-12);
        }
        // Any cut-off in range starts at rest with a finite state, the smallest included
        // (direct form II divides by 1 + a₁ + a₂ = 4Ω²/c, which underflows to 0 here).
        let tiny = InputStageParams { gyro_cutoff: 1e-300, ..InputStageParams::OFF };
        let mut s = InputStage::new(tiny);
        let (_, w) = s.apply(&Vec3::zeros(), &Vec3::repeat(0.7), 0.001).unwrap();
        assert_eq!(w, Vec3::repeat(0.7));
        assert!(s.state.lowpass.iter().flatten().all(|v| v.is_finite()), "{:?}", s.state);
        // The closed form equals the impulse response's sums (0.296875 and 0.0659751 at
        // 40 Hz, 1 kHz; the sums below to 1e-12).
        let f = Biquad::butterworth(40.0, 0.001);
        let (mut d, mut x, mut prev, mut r0, mut dd) = ([0.0; 2], 1.0, 0.0, 0.0, 0.0);
        for _ in 0..20_000 {
            let y = f.apply(&mut d, x);
            x = 0.0;
            r0 += y * y;
            dd += (y - prev) * (y - prev);
            prev = y;
        }
        let (g, gd) = f.noise_gains();
        assert!((g - r0.sqrt()).abs() < 1e-12 && (gd - dd.sqrt()).abs() < 1e-12, "{g} {gd}");
        assert!((g - 0.296_875_4).abs() < 1e-6 && (gd - 0.065_975_1).abs() < 1e-6, "{g} {gd}");
        // Noise gain at 40 Hz, 1 kHz: about √(π f_c h/(2√2)·…) ≈ 0.2960 (sum of h_k²).
        let g = lowpass_noise_gain(40.0, 0.001);
        assert!((0.28..0.31).contains(&g), "{g}");
    }

    #[test]
    fn complementary_filter_follows_the_gyro_and_cuts_attitude_noise() {
        let p = InputStageParams { gyro_cutoff: 0.0, ..Default::default() };
        let mut s = InputStage::new(p);
        // Level, a rate of 1 rad/s about x: γ_f = γ_p = h·1 per step when γ agrees.
        s.apply(&Vec3::zeros(), &Vec3::new(1.0, 0.0, 0.0), 0.001).unwrap();
        let (a, _) =
            s.apply(&Vec3::new(0.001, 0.0, 0.0), &Vec3::new(1.0, 0.0, 0.0), 0.001).unwrap();
        assert!((a[0] - 0.001).abs() < 1e-15);
        // A measured attitude 0.01 above the prediction moves γ_f by (1 − e^{−0.05})·0.01.
        let (a, _) =
            s.apply(&Vec3::new(0.012, 0.0, 0.0), &Vec3::new(1.0, 0.0, 0.0), 0.001).unwrap();
        let g = 1.0 - (-0.05f64).exp();
        assert!((a[0] - (0.002 + g * 0.01)).abs() < 1e-15, "{}", a[0]);
    }
}
