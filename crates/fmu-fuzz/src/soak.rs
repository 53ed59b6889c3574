//! Soak: the closed loop AttitudeReference → controller → QuadrotorPlant through the C ABI,
//! at 1 kHz (communication step 1 ms), Gauss–Seidel in the order the FMU documentation
//! gives (controller, plant, reference), for a long simulated time. Every step: every value
//! passed between the FMUs is finite; the attitude and rates stay inside stated bounds;
//! every plant and controller output goes into a fingerprint (two runs must match bit for
//! bit); the process RSS is sampled every simulated minute.

use crate::ffi::{Fmu, Unit};
use crate::md::Ty;
use crate::{rss_bytes, Fingerprint};

/// Bounds the closed loop must respect: leaving them is divergence (1.5 rad is short of the
/// Euler-angle singularity at ±π/2 pitch; 20 rad/s is the edge of the core's envelope grid).
pub const MAX_ANGLE: f64 = 1.5;
pub const MAX_RATE: f64 = 20.0;
/// Excursions beyond these (the paper's profile commands at most 0.087 rad) are counted and
/// reported, not failed: they show transients, not divergence.
pub const EXCURSION_ANGLE: f64 = 0.5;
pub const EXCURSION_RATE: f64 = 5.0;

#[derive(Debug, Clone)]
pub struct SoakReport {
    pub controller: String,
    pub reference: &'static str,
    pub steps: u64,
    pub calls: u64,
    pub fingerprint: Fingerprint,
    pub max_angle: f64,
    pub max_rate: f64,
    pub max_moment: f64,
    /// RMS attitude error over the last simulated minute (rad).
    pub final_rms_error: f64,
    pub nonfinite: u64,
    pub out_of_bounds: u64,
    /// RSS (bytes) after the first simulated minute and at the end, and the range over the
    /// per-minute samples from then on.
    pub rss_first: u64,
    pub rss_last: u64,
    pub rss_min: u64,
    pub rss_max: u64,
    pub rss_samples: usize,
    pub wall_seconds: f64,
    /// Per simulated minute: (max |angle|, max |moment|).
    pub per_minute: Vec<(f64, f64)>,
    /// Names of the controller's Real outputs and their values at the end of each minute.
    pub output_names: Vec<String>,
    pub per_minute_outputs: Vec<Vec<f64>>,
    /// Minutes with a step outside the bounds.
    pub minutes_out_of_bounds: Vec<u64>,
    /// Steps beyond the excursion thresholds, and the minutes they fall in.
    pub excursions: u64,
    pub minutes_with_excursions: Vec<u64>,
}

impl SoakReport {
    pub fn summary(&self) -> String {
        format!(
            "soak {} ({}): {} steps ({} s simulated at 1 kHz), {} FMI calls, {:.1} s wall; max \
                |angle| {:.4} rad, max |rate| {:.4} rad/s, max |moment| {:.4} N.m, RMS attitude \
                error over the last minute {:.2e} rad; non-finite values {}, steps out of bounds \
                (|angle| > 1.5 rad or |rate| > 20 rad/s) {} (in minutes {:?}), excursions \
                (|angle| > 0.5 rad or |rate| > 5 rad/s) {} steps (in minutes {:?}); RSS after 1 \
                min {:.2} MiB, at end {:.2} MiB, range over {} per-minute samples {:.2}..{:.2} \
                MiB (max - min {} bytes, end - first {} bytes); fingerprint {:016x}",
            self.controller,
            self.reference,
            self.steps,
            self.steps / 1000,
            self.calls,
            self.wall_seconds,
            self.max_angle,
            self.max_rate,
            self.max_moment,
            self.final_rms_error,
            self.nonfinite,
            self.out_of_bounds,
            self.minutes_out_of_bounds,
            self.excursions,
            self.minutes_with_excursions,
            self.rss_first as f64 / 1048576.0,
            self.rss_last as f64 / 1048576.0,
            self.rss_samples,
            self.rss_min as f64 / 1048576.0,
            self.rss_max as f64 / 1048576.0,
            self.rss_max.saturating_sub(self.rss_min),
            self.rss_last as i64 - self.rss_first as i64,
            self.fingerprint.0
        )
    }
}

fn vrs(i: &Unit, names: &[&str]) -> Result<Vec<u32>, String> {
    names.iter().map(|n| i.vr(n)).collect()
}

/// The controller FMUs the soak closes the loop with.
pub const CONTROLLERS: [&str; 3] = ["FtcController", "SmcNdoController", "PidController"];

/// Run the loop for `seconds` of simulated time with `controller` (one of [`CONTROLLERS`]).
/// `sine`: add a pitch sine (0.05 rad, 0.5 rad/s) to the paper's profile.
pub fn run(controller: &str, seconds: u64, sine: bool) -> Result<SoakReport, String> {
    let t0 = std::time::Instant::now();
    let cfmu = Fmu::load(controller)?;
    let pfmu = Fmu::load("QuadrotorPlant")?;
    let rfmu = Fmu::load("AttitudeReference")?;
    run_with(&cfmu, &pfmu, &rfmu, seconds, sine, t0)
}

pub fn run_with(
    cfmu: &Fmu,
    pfmu: &Fmu,
    rfmu: &Fmu,
    seconds: u64,
    sine: bool,
    t0: std::time::Instant,
) -> Result<SoakReport, String> {
    let ctrl = cfmu.instance("controller")?;
    let plant = pfmu.instance("plant")?;
    let refr = rfmu.instance("reference")?;
    // Optionally keep the reference moving for the whole run: a pitch sine on top of the
    // paper's roll steps and yaw constant.
    if sine {
        let kind = refr.vr("pitch_kind")?;
        refr.set_integers(&[kind], &[4])?;
        let amp = refr.vr("pitch_sine_amplitude")?;
        let freq = refr.vr("pitch_sine_frequency")?;
        refr.set_reals(&[amp, freq], &[0.05, 0.5])?;
    }
    for i in [&ctrl, &plant, &refr] {
        i.initialize(0.0)?;
    }
    let c_in = vrs(
        &ctrl,
        &[
            "roll",
            "pitch",
            "yaw",
            "p",
            "q",
            "r",
            "roll_ref",
            "pitch_ref",
            "yaw_ref",
            "roll_ref_rate",
            "pitch_ref_rate",
            "yaw_ref_rate",
        ],
    )?;
    let c_out = vrs(&ctrl, &["Mx", "My", "Mz"])?;
    let p_in = vrs(&plant, &["Mx", "My", "Mz"])?;
    let p_out = vrs(&plant, &["roll", "pitch", "yaw", "p", "q", "r"])?;
    let r_out = vrs(
        &refr,
        &["roll_ref", "pitch_ref", "yaw_ref", "roll_ref_rate", "pitch_ref_rate", "yaw_ref_rate"],
    )?;
    let c_all: Vec<u32> = cfmu
        .md
        .vars
        .iter()
        .filter(|v| v.causality == "output" && v.ty == Ty::Real)
        .map(|v| v.vr)
        .collect();
    let mut c_all_v = vec![0.0; c_all.len()];
    let mut x = [0.0; 12];
    let mut m = [0.0; 3];
    let mut y = [0.0; 6];
    let mut rr = [0.0; 6];
    let h = 0.001;
    // The communication point of all three, advanced by h after each step.
    let mut time = 0.0;
    let steps = seconds * 1000;
    let mut rep = SoakReport {
        controller: cfmu.md.model.clone(),
        reference: if sine { "paper profile + pitch sine" } else { "paper profile" },
        steps,
        calls: 0,
        fingerprint: Fingerprint::default(),
        max_angle: 0.0,
        max_rate: 0.0,
        max_moment: 0.0,
        final_rms_error: 0.0,
        nonfinite: 0,
        out_of_bounds: 0,
        rss_first: 0,
        rss_last: 0,
        rss_min: u64::MAX,
        rss_max: 0,
        rss_samples: 0,
        wall_seconds: 0.0,
        per_minute: Vec::new(),
        output_names: c_all.iter().map(|vr| cfmu.md.vars[*vr as usize].name.clone()).collect(),
        per_minute_outputs: Vec::new(),
        minutes_out_of_bounds: Vec::new(),
        excursions: 0,
        minutes_with_excursions: Vec::new(),
    };
    let (mut min_ang, mut min_mom) = (0.0f64, 0.0f64);
    let mut err2 = 0.0;
    let mut err_n = 0u64;
    plant.get_reals(&p_out, &mut y)?;
    refr.get_reals(&r_out, &mut rr)?;
    rep.calls += 2;
    for n in 0..steps {
        x[..6].copy_from_slice(&y);
        x[6..].copy_from_slice(&rr);
        ctrl.set_reals(&c_in, &x)?;
        ctrl.do_step(time, h)?;
        ctrl.get_reals(&c_out, &mut m)?;
        plant.set_reals(&p_in, &m)?;
        plant.do_step(time, h)?;
        refr.do_step(time, h)?;
        time += h;
        plant.get_reals(&p_out, &mut y)?;
        refr.get_reals(&r_out, &mut rr)?;
        rep.calls += 8;
        let minute_end = (n + 1) % 60_000 == 0;
        // Every controller output (diagnostics too) goes into the fingerprint once per
        // 100 steps; the exchanged values every step.
        if n % 100 == 0 || minute_end {
            ctrl.get_reals(&c_all, &mut c_all_v)?;
            rep.calls += 1;
            for v in &c_all_v {
                rep.fingerprint.add(*v);
                if !v.is_finite() {
                    rep.nonfinite += 1;
                }
            }
        }
        for v in y.iter().chain(&m).chain(&rr) {
            rep.fingerprint.add(*v);
            if !v.is_finite() {
                rep.nonfinite += 1;
            }
        }
        let ang = y[..3].iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let rate = y[3..].iter().fold(0.0f64, |a, v| a.max(v.abs()));
        rep.max_angle = rep.max_angle.max(ang);
        rep.max_rate = rep.max_rate.max(rate);
        rep.max_moment = m.iter().fold(rep.max_moment, |a, v| a.max(v.abs()));
        min_ang = min_ang.max(ang);
        min_mom = m.iter().fold(min_mom, |a, v| a.max(v.abs()));
        if ang > EXCURSION_ANGLE || rate > EXCURSION_RATE {
            rep.excursions += 1;
            let minute = n / 60_000;
            if rep.minutes_with_excursions.last() != Some(&minute) {
                rep.minutes_with_excursions.push(minute);
            }
        }
        if ang > MAX_ANGLE || rate > MAX_RATE || !(ang.is_finite() && rate.is_finite()) {
            rep.out_of_bounds += 1;
            let minute = n / 60_000;
            if rep.minutes_out_of_bounds.last() != Some(&minute) {
                rep.minutes_out_of_bounds.push(minute);
            }
        }
        if n + 60_000 >= steps {
            err2 += (0..3).map(|k| (y[k] - rr[k]).powi(2)).sum::<f64>();
            err_n += 3;
        }
        if minute_end {
            rep.per_minute.push((min_ang, min_mom));
            rep.per_minute_outputs.push(c_all_v.clone());
            min_ang = 0.0;
            min_mom = 0.0;
            let rss = rss_bytes().unwrap_or(0);
            if n + 1 == 60_000 {
                rep.rss_first = rss;
            }
            rep.rss_min = rep.rss_min.min(rss);
            rep.rss_max = rep.rss_max.max(rss);
            rep.rss_samples += 1;
            rep.rss_last = rss;
        }
    }
    if rep.rss_samples == 0 {
        let rss = rss_bytes().unwrap_or(0);
        rep.rss_first = rss;
        rep.rss_last = rss;
        rep.rss_min = rss;
        rep.rss_max = rss;
    }
    rep.final_rms_error = if err_n > 0 { (err2 / err_n as f64).sqrt() } else { 0.0 };
    rep.wall_seconds = t0.elapsed().as_secs_f64();
    Ok(rep)
}
