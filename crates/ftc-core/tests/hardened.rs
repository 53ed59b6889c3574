//! Closed-loop checks of the hardened law. Each names the repair it guards and shows, with
//! that repair switched off, that the same check fails.
#![allow(clippy::unwrap_used, clippy::panic)]

use ftc_core::ftc::constraint_boundary;
use ftc_core::reference::{Signal, StepList};
use ftc_core::scenario::{resolve_preset, Scenario};
use ftc_core::sim::{simulate, Run};
use ftc_core::{ControllerParams, Ftc, FtcParams, HardenedRepairs, Measurement, Reference};

fn preset(name: &str) -> Scenario {
    resolve_preset(name).unwrap().remove(0)
}

fn ftc_params(s: &mut Scenario) -> &mut FtcParams {
    match &mut s.controller {
        ControllerParams::Ftc { params } => params,
        _ => panic!("not an FTC scenario"),
    }
}

fn max_abs_over(run: &Run, col: &str, from: f64, to: f64) -> f64 {
    let t = run.col("time");
    run.col(col)
        .iter()
        .zip(t)
        .filter(|(_, t)| **t >= from && **t <= to)
        .fold(0.0, |m, (v, _)| m.max(v.abs()))
}

/// Largest change (max − min) of a channel over [from, end].
fn spread(run: &Run, col: &str, from: f64) -> f64 {
    let t = run.col("time");
    let v: Vec<f64> =
        run.col(col).iter().zip(t).filter(|(_, t)| **t >= from).map(|(v, _)| *v).collect();
    v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
}

/// Largest change (max − min) of a channel over [from, to].
fn spread_between(run: &Run, col: &str, from: f64, to: f64) -> f64 {
    let t = run.col("time");
    let v: Vec<f64> = run
        .col(col)
        .iter()
        .zip(t)
        .filter(|(_, t)| **t >= from && **t <= to)
        .map(|(v, _)| *v)
        .collect();
    v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
}

fn rejected(run: &Run) -> bool {
    run.stopped_early.is_some()
}

/// Guards `chi_dead_zone`: over a 300 s Case 2 run with every repair, χ and ĥ change by
/// < 1e-3 over the last 100 s (the target); with the dead zone off they do not settle so.
/// With the disturbance observer on, it carries the fault and the disturbance and the error
/// stays inside the dead zone, so the adaptation is also shown with the observer off: χ and
/// ĥ then move by more than 0.01 in the first 100 s, and not with adaptation switched off.
#[test]
fn long_run_chi_and_h_settle_chi_dead_zone() {
    let run = |edit: fn(&mut FtcParams)| {
        let mut s = preset("hardened-case2-constrained");
        s.duration = 300.0;
        edit(ftc_params(&mut s));
        let run = simulate(&s).unwrap();
        assert!(!rejected(&run));
        let cols = ["chi_x", "chi_y", "chi_z", "h_hat"];
        let early = cols.map(|c| spread_between(&run, c, 0.0, 100.0));
        let late = cols.map(|c| spread(&run, c, 200.0));
        (early, late)
    };
    let worst = |v: [f64; 4]| v.iter().cloned().fold(0.0, f64::max);
    let (_, late) = run(|_| {});
    eprintln!("late spread with every repair: {late:?}");
    assert!(worst(late) < 1e-3, "every repair: {late:?}");
    let (_, off) = run(|p| p.hardened.chi_dead_zone = false);
    eprintln!("late spread, dead zone off: {off:?}");
    assert!(worst(off) >= 1e-3, "dead zone off should not settle to 1e-3: {off:?}");
    let (early, _) = run(|p| p.hardened.disturbance_observer = false);
    assert!(early.iter().any(|d| *d > 0.01), "the states never adapted: {early:?}");
    let (early, _) = run(|p| {
        p.hardened.disturbance_observer = false;
        p.ablation.fixed_gain = 1.0;
        p.ablation.no_adaptive_bound = true;
    });
    assert!(early.iter().all(|d| *d <= 0.01), "adaptation off should not adapt: {early:?}");
}

/// Guards `reference_governor`: Case 2 with the hardened law and the roll reference at 2.5 b
/// from 1 s. The constrained run holds the set (≤ 0.1 s outside after 2 s); the
/// unconstrained one (`constraint_enabled` off, the control group) and the governor off (the
/// critic alone) do not; the command is at its limit < 5 % of the time after 2 s (a share
/// of samples, not the clamp).
#[test]
fn case2_stays_inside_and_commands_within_limit() {
    let fly = |constrained: bool, governor: bool| {
        let (run, b) = critic_stress(&[(1.0, 0.2998)], |p| {
            p.constraint_enabled = constrained;
            p.hardened.reference_governor = governor;
        });
        let (out, _) = roll_outside(&run, b[0], 2.0);
        let t = run.col("time");
        let cols = [run.col("Mx_cmd"), run.col("My_cmd"), run.col("Mz_cmd")];
        let n = t.iter().filter(|t| **t >= 2.0).count() as f64;
        let at = (0..t.len())
            .filter(|k| t[*k] >= 2.0 && (0..3).any(|i| cols[i][*k].abs() >= 0.999 * 10.0))
            .count() as f64;
        (out, at / n)
    };
    let (out, at) = fly(true, true);
    eprintln!("constrained: {out} s outside, {at} of the time at the limit");
    assert!(out <= 0.1 && at < 0.05, "{out} s outside, {at} at the limit");
    let (out_free, _) = fly(false, true);
    assert!(out_free > 10.0, "the unconstrained run should leave the set: {out_free} s");
    let (critic_only, _) = fly(true, false);
    eprintln!("governor off: {critic_only} s outside");
    assert!(critic_only > 10.0, "the critic alone should not hold 2.5 b: {critic_only} s");
}

/// Guards `moment_limit` in the paper's law: with the limit equal to the plant's u_max the
/// applied moments are unchanged, and the command never exceeds the limit.
#[test]
fn paper_law_with_the_plant_limit_applies_the_same_moments() {
    let free = simulate(&preset("paper-case2-constrained")).unwrap();
    let mut s = preset("paper-case2-constrained");
    ftc_params(&mut s).moment_limit = s.plant.moment_limit;
    let cut = simulate(&s).unwrap();
    assert!(max_abs_over(&free, "Mx_cmd", 0.0, 30.0) > 10.0, "the test needs saturation");
    for c in ["Mx_cmd", "My_cmd", "Mz_cmd"] {
        assert!(max_abs_over(&cut, c, 0.0, 30.0) <= 10.0);
    }
    for c in ["Mx", "My", "Mz", "roll", "pitch", "yaw"] {
        assert_eq!(free.col(c), cut.col(c), "{c}");
    }
}

/// A controller held at a constant large error, so its command sits at the limit.
fn held_at_limit(p: FtcParams, n: usize) -> Ftc {
    let mut c = Ftc::new(p).unwrap();
    let m = Measurement { attitude: [0.3, -0.3, 0.3], rates: [2.0, -2.0, 2.0] };
    for _ in 0..n {
        let tau = c.update(&m, &Reference::default(), 0.001).unwrap();
        assert!(tau.to_array().iter().zip(p.moment_limit).all(|(t, l)| t.abs() <= l));
    }
    c
}

/// Guards `anti_windup`: while every axis is at its limit, χ and ĥ stay where they started.
#[test]
fn chi_and_h_do_not_wind_up_at_the_limit_anti_windup() {
    let p = FtcParams::hardened([0.082, 0.0845, 0.1377], [0.5; 3], 0.0);
    let c = held_at_limit(p, 2000);
    let chi0 = ftc_core::nussbaum::inverse_on_first_lobe(1.0);
    assert!(c.status().nussbaum_state.iter().all(|x| *x == chi0));
    assert_eq!(c.status().bound_estimate, 0.0);
    let mut q = p;
    q.hardened.anti_windup = false;
    let c = held_at_limit(q, 2000);
    assert!(c.status().nussbaum_state.iter().all(|x| *x > chi0 + 0.1));
    assert!(c.status().bound_estimate > 0.0);
}

/// Guards `nussbaum_lobe` and `nussbaum_start`: N starts at the nominal gain 1 (χ₀ = 0.4303,
/// where e^{χ²/2}(χ² + 2) sin χ = 1), and under a persistent error N rises but never leaves
/// [1, ceiling]; without the lobe χ passes π and N changes sign. Without `nussbaum_start`
/// N starts at 0.
#[test]
fn gain_stays_on_one_lobe_nussbaum_lobe_and_start() {
    let mut p = FtcParams::hardened([0.082, 0.0845, 0.1377], [20.0; 3], 0.0);
    p.hardened.chi_dead_zone = false;
    p.hardened.gain_return = false;
    p.hardened.anti_windup = false;
    let c = Ftc::new(p).unwrap();
    for (n, x) in c.status().nussbaum_gain.iter().zip(c.status().nussbaum_state) {
        assert!((n - 1.0).abs() < 1e-9 && (x - 0.4303).abs() < 1e-4, "N = {n}, χ = {x}");
    }
    let q = FtcParams { hardened: HardenedRepairs { nussbaum_start: false, ..p.hardened }, ..p };
    assert_eq!(Ftc::new(q).unwrap().status().nussbaum_gain, [0.0; 3]);
    let m = Measurement { attitude: [0.3, -0.3, 0.3], rates: [2.0, -2.0, 2.0] };
    let range = |p: FtcParams| {
        let mut c = Ftc::new(p).unwrap();
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for _ in 0..20000 {
            c.update(&m, &Reference::default(), 0.001).unwrap();
            for n in c.status().nussbaum_gain {
                lo = lo.min(n);
                hi = hi.max(n);
            }
        }
        (lo, hi)
    };
    let top = p.gain_ceilings()[0].max(p.gain_ceilings()[1]).max(p.gain_ceilings()[2]);
    let (lo, hi) = range(p);
    assert!(lo >= 1.0 - 1e-9 && hi <= top + 1e-9 && hi > 2.0, "[{lo}, {hi}], ceiling {top}");
    p.hardened.nussbaum_lobe = false;
    let (lo, _) = range(p);
    assert!(lo < 0.0, "without the lobe N should change sign: min {lo}");
}

/// Guards `gain_scaling`: a vehicle whose inertia, limit and disturbance do not scale
/// together (J × 0.01, u_max × 0.02, d × 0.005 of Case 2's, no CoM offset) flies with the
/// same dimensionless gains: bounded, mean RMS after 2 s < 0.01 rad (the family's nominal
/// target), command at its limit < 5 % of the time. Without the scaling the gains act in
/// N·m/(rad/s) on a 100 times smaller inertia and the run fails one of these.
#[test]
fn one_set_of_gains_fits_a_scaled_vehicle_gain_scaling() {
    let fly = |gain_scaling: bool| {
        let mut s = preset("hardened-case2-constrained");
        s.duration = 10.0;
        s.plant.com_offset = [0.0; 3];
        for i in 0..3 {
            s.plant.inertia[i] *= 0.01;
            s.plant.moment_limit[i] *= 0.02;
            s.plant.disturbance.amplitude[i] *= 0.005;
        }
        let (inertia, limit) = (s.plant.inertia, s.plant.moment_limit);
        let p = ftc_params(&mut s);
        p.hardened.gain_scaling = gain_scaling;
        p.nominal_inertia = inertia;
        p.moment_limit = limit;
        let run = simulate(&s).unwrap();
        let m = ftc_core::metrics::compute(&run, &s);
        let t = run.col("time");
        let cols = [run.col("Mx_cmd"), run.col("My_cmd"), run.col("Mz_cmd")];
        let n = t.iter().filter(|t| **t >= 2.0).count().max(1) as f64;
        let at = (0..t.len())
            .filter(|k| t[*k] >= 2.0 && (0..3).any(|i| cols[i][*k].abs() >= 0.999 * limit[i]))
            .count() as f64;
        let rms = m.rms_error.iter().sum::<f64>() / 3.0;
        (m.bounded && !rejected(&run), rms, at / n)
    };
    let (bounded, rms, at) = fly(true);
    eprintln!("gain scaling on: bounded {bounded}, RMS {rms}, at limit {at}");
    assert!(bounded && rms < 0.01 && at < 0.05, "{bounded} {rms} {at}");
    let (bounded, rms, at) = fly(false);
    eprintln!("gain scaling off: bounded {bounded}, RMS {rms}, at limit {at}");
    assert!(!bounded || rms >= 0.01 || at >= 0.05, "should fail without: {bounded} {rms} {at}");
}

/// The critic stress run: Case 2 (hardened) with the roll reference one step at 1 s to
/// `roll` rad (0.14 rad = 1.17 b lies outside the set), optionally a step sequence.
fn critic_stress(roll: &[(f64, f64)], edit: impl Fn(&mut FtcParams)) -> (Run, [f64; 3]) {
    let mut s = preset("hardened-case2-constrained");
    s.reference.roll = Signal::Steps { initial: 0.0, steps: StepList::from_slice(roll).unwrap() };
    // The critic alone: the reference governor would keep these references inside the set.
    ftc_params(&mut s).hardened.reference_governor = false;
    edit(ftc_params(&mut s));
    let b = constraint_boundary(ftc_params(&mut s));
    let run = simulate(&s).unwrap();
    assert!(!rejected(&run));
    (run, b)
}

/// Time (s) with |roll| > b after `from`, and the largest |roll|/b there.
fn roll_outside(run: &Run, b: f64, from: f64) -> (f64, f64) {
    let t = run.col("time");
    let dt = t[1] - t[0];
    run.col("roll").iter().zip(t).filter(|(_, t)| **t >= from).fold((0.0, 0.0), |(o, m), (v, _)| {
        (if v.abs() > b { o + dt } else { o }, f64::max(m, v.abs() / b))
    })
}

/// Guards `critic_scaling` and `reward_margin`: a roll reference at 1.17 b (outside the set)
/// is held inside by the penalty of (28). Measured: 0 s outside after 2 s, max roll 0.999 b;
/// with the repair off, with ℓΓ = 0 (the actor alone) or without the margin
/// (`reward_margin` = 1, κ as printed) roll stays out 28 s, 28 s and 6.9 s.
#[test]
fn penalty_holds_the_constraint_critic_scaling_and_reward_margin() {
    let step = [(1.0, 0.14)];
    let outside = |edit: fn(&mut FtcParams)| {
        let (run, b) = critic_stress(&step, edit);
        roll_outside(&run, b[0], 2.0)
    };
    let (on, max_on) = outside(|_| {});
    assert!(on < 0.05 && max_on < 1.02, "repair on: {on} s outside, max {max_on} b");
    let (off, _) = outside(|p| p.hardened.critic_scaling = false);
    assert!(off > 10.0, "critic_scaling off should leave the set: {off} s");
    let (actor, _) = outside(|p| p.hardened.penalty_gain = 0.0);
    assert!(actor > 10.0, "ℓΓ = 0 (no penalty) should leave the set: {actor} s");
    let (step_reward, _) = outside(|p| p.hardened.reward_margin = 1.0);
    assert!(step_reward > 1.0, "without the margin the critic learns late: {step_reward} s");
}

/// Guards `critic_projection`: a roll reference switching between ±0.2 rad (±1.67 b) every
/// second trains Ŵc on both sides; Γ̂ stays ≥ 0 throughout (measured: without the projection
/// min Γ̂ = −0.056, a penalty pushing outward).
#[test]
fn gamma_hat_stays_non_negative_critic_projection() {
    let seq = [(1.0, 0.2), (2.0, 0.0), (3.0, -0.2), (4.0, 0.2), (5.0, -0.2), (6.0, 0.0)];
    let min_gamma = |projection: bool| {
        let (run, _) = critic_stress(&seq, |p| p.hardened.critic_projection = projection);
        ["gamma_hat_x", "gamma_hat_y", "gamma_hat_z"]
            .iter()
            .flat_map(|c| run.col(c).iter().copied())
            .fold(f64::MAX, f64::min)
    };
    let on = min_gamma(true);
    assert!(on >= 0.0, "Γ̂ went negative with the projection: {on}");
    let off = min_gamma(false);
    assert!(off < -0.02, "without the projection Γ̂ should go negative: {off}");
}

/// A rigid body J₀ω̇ = b τ, γ̇ = ω (small angles) with the sign b of the control direction,
/// flown by `p` from γ(0) = 0.1 rad on every axis for `seconds`. Returns the smallest and
/// largest N(χᵢ) seen and max |γᵢ| over the last second.
fn fly_direction(p: FtcParams, b: f64, seconds: f64) -> (f64, f64, f64) {
    let (dt, j) = (0.001, p.nominal_inertia);
    let mut c = Ftc::new(p).unwrap();
    let (mut gamma, mut omega) = ([0.1; 3], [0.0; 3]);
    let (mut lo, mut hi, mut last) = (f64::MAX, f64::MIN, 0.0_f64);
    let n = (seconds / dt) as usize;
    for k in 0..n {
        let m = Measurement { attitude: gamma, rates: omega };
        let tau = c.update(&m, &Reference::default(), dt).unwrap().to_array();
        for ((w, g), (t, j)) in omega.iter_mut().zip(gamma.iter_mut()).zip(tau.iter().zip(j)) {
            *w += b * t / j * dt;
            *g += *w * dt;
        }
        for g in c.status().nussbaum_gain {
            lo = lo.min(g);
            hi = hi.max(g);
        }
        if k + 1000 >= n {
            last = gamma.iter().fold(last, |w, g| w.max(g.abs()));
        }
        if !gamma.iter().all(|g| g.is_finite() && g.abs() < 1e3) {
            return (lo, hi, f64::INFINITY);
        }
    }
    (lo, hi, last)
}

/// Guards `nussbaum_lobe` against a reversed control direction (b = −1): the hardened law
/// keeps N(χ) on the first lobe, in [nominal_gain, ceiling], so it never turns the command
/// round (it assumes the direction the vehicle's allocation gives, b = +1, which it
/// regulates). Without the lobe, the paper's Nussbaum search drives N negative on the same
/// reversed plant. Anti-windup, the dead zone and the σ-return are off, so only the lobe
/// can stop χ.
#[test]
fn reversed_control_direction_nussbaum_lobe() {
    let mut p = FtcParams::hardened([0.082, 0.0845, 0.1377], [20.0; 3], 0.0);
    // Only the lobe may stop χ: nothing holds it at the limit, in the dead zone or pulls it back.
    p.hardened.anti_windup = false;
    p.hardened.chi_dead_zone = false;
    p.hardened.gain_return = false;
    let top = p.gain_ceilings().iter().fold(0.0_f64, |a, b| a.max(*b));
    let (lo, hi, end) = fly_direction(p, 1.0, 10.0);
    eprintln!("b = +1: N in [{lo}, {hi}], last |γ| {end}");
    assert!(end < 0.01, "b = +1 should be regulated: {end}");
    let (lo, hi, end) = fly_direction(p, -1.0, 10.0);
    eprintln!("b = -1, lobe: N in [{lo}, {hi}], last |γ| {end}");
    assert!(lo >= p.hardened.nominal_gain - 1e-9 && hi <= top + 1e-9, "[{lo}, {hi}], top {top}");
    p.hardened.nussbaum_lobe = false;
    let (lo, hi, end) = fly_direction(p, -1.0, 10.0);
    eprintln!("b = -1, no lobe: N in [{lo}, {hi}], last |γ| {end}");
    assert!(lo < 0.0, "without the lobe N should change sign on a reversed plant: {lo}");
}

/// Guards `reward_past_reference`: a constant roll reference of 0.11 rad, inside the set
/// (b = 0.1199 rad), on Case 2 settles within 1 % of itself (mean roll over the last 5 s of
/// 30 s); with the reward ramped from the margin alone (0.8 b = 0.096 rad) the critic
/// penalises holding it and roll settles more than 5 % short.
#[test]
fn a_reference_inside_the_set_is_not_biased_reward_past_reference() {
    let settle = |past_reference: bool| {
        let mut s = preset("hardened-case2-constrained");
        s.reference.roll = Signal::Constant { value: 0.11 };
        ftc_params(&mut s).hardened.reward_past_reference = past_reference;
        let run = simulate(&s).unwrap();
        assert!(!rejected(&run));
        let t = run.col("time");
        let late: Vec<f64> =
            run.col("roll").iter().zip(t).filter(|(_, t)| **t >= 25.0).map(|(v, _)| *v).collect();
        (0.11 - late.iter().sum::<f64>() / late.len() as f64) / 0.11
    };
    let on = settle(true);
    eprintln!("0.11 rad inside the set: error {:.3} %", on * 100.0);
    assert!(on.abs() < 0.01, "with the repair: {:.3} % short", on * 100.0);
    let off = settle(false);
    assert!(off > 0.05, "reward from the margin alone should bias it: {:.3} %", off * 100.0);
}

/// Guards `motor_lead`: `family-small-nominal` (0.5 kg, 50 ms motors, a disturbance of 10 % of
/// the authority at 3–4 rad/s) without pinning the command. The lead, bounded in
/// high-frequency gain to `lead_max_gain` = 3 so that sensor noise is not amplified more,
/// lets the rate gain rise above the ceiling the motor lag leaves: the RMS error is less
/// than half of what it is without the lead. (Unbounded, τ_m/τ_d = 9.4, it met 0.01 rad
/// without noise; docs/paper-map.md, "Input stage", gives the trade.)
#[test]
fn slow_motors_lead_halves_the_rms_error_motor_lead() {
    let fly = |lead: bool| {
        let mut s = preset("family-small-nominal");
        ftc_params(&mut s).hardened.motor_lead = lead;
        let run = simulate(&s).unwrap();
        assert!(!rejected(&run));
        let m = ftc_core::metrics::compute(&run, &s);
        (m.rms_error.iter().cloned().fold(0.0, f64::max), m.time_at_limit)
    };
    let (on, at) = fly(true);
    let (off, _) = fly(false);
    eprintln!(
        "small, 50 ms motors: RMS {on:.4} rad with the lead, {off:.4} without, at the limit {at:?}"
    );
    assert!(at.iter().all(|a| *a < 0.05), "with the lead: at the limit {at:?}");
    assert!(on < 0.5 * off, "the lead should halve the error: {on} vs {off} rad");
}

/// `family-small-rotor30` as a user might set it up wrong: the rotors' top speed lowered to a
/// thrust-to-weight ratio of 1.3 (authority about hover 0.15 of the preset's), `moment_limit`
/// left at the preset's full-speed authority, `allocation_limit` off, no disturbance. After
/// the 30 % loss at 3.7 s the rotors clip: the law's own limit model never sees it.
fn wrong_limit_model(feedback: bool) -> Scenario {
    let mut s = preset("family-small-rotor30");
    let r = &mut s.plant.rotors;
    let hover = (s.plant.mass * ftc_core::inertia::GRAVITY / 4.0 / r.thrust_coefficient).sqrt();
    r.speed_max = hover * 1.3f64.sqrt();
    s.plant.disturbance.scale = 0.0;
    s.duration = 10.0;
    let p = ftc_params(&mut s);
    p.hardened.allocation_limit = false;
    p.hardened.saturation_feedback = feedback;
    s
}

/// What the adaptation did while the allocator cut the command: per sample k whose previous
/// command the allocator realised short (by more than the law's tolerance), the rise of χᵢ
/// summed over the axes (N rises with χ on the hardened law's lobe); over the run the largest
/// N(χᵢ), the largest ĥ, the share of samples cut, the largest |γ − γc| and |χ − χ(0)|.
struct Windup {
    rise_while_cut: f64,
    max_gain: f64,
    max_h: f64,
    cut_share: f64,
    max_error: f64,
    chi_moved: f64,
}

fn windup_of(s: &Scenario) -> Windup {
    use ftc_core::sim::ClosedLoop;
    let tol = ftc_core::ftc::ALLOCATION_TOLERANCE;
    let limit = match &s.controller {
        ControllerParams::Ftc { params } => params.moment_limit,
        _ => unreachable!(),
    };
    let mut cl = ClosedLoop::new(s).unwrap();
    let mut w = Windup {
        rise_while_cut: 0.0,
        max_gain: 0.0,
        max_h: 0.0,
        cut_share: 0.0,
        max_error: 0.0,
        chi_moved: 0.0,
    };
    let status = |cl: &ClosedLoop| match &cl.controller {
        ftc_core::Controller::Ftc(c) => *c.status(),
        _ => unreachable!(),
    };
    let chi0 = status(&cl).nussbaum_state;
    let (mut cut, mut n, mut chi) = ([false; 3], 0usize, chi0);
    while let Some(row) = cl.step() {
        let st = status(&cl);
        for i in 0..3 {
            if cut[i] {
                w.rise_while_cut += (st.nussbaum_state[i] - chi[i]).max(0.0);
            }
            w.max_gain = w.max_gain.max(st.nussbaum_gain[i]);
            w.max_error = w.max_error.max((row[1 + i] - row[4 + i]).abs());
            w.chi_moved = w.chi_moved.max((st.nussbaum_state[i] - chi0[i]).abs());
        }
        chi = st.nussbaum_state;
        w.max_h = w.max_h.max(st.bound_estimate);
        let a = cl.plant.output().allocated;
        cut = core::array::from_fn(|i| {
            let tau = row[10 + i];
            tau.signum() * (tau - a[i]) > tol * limit[i] && tau != 0.0
        });
        w.cut_share += cut.iter().any(|c| *c) as u8 as f64;
        n += 1;
    }
    assert!(cl.run.stopped_early.is_none(), "{:?}", cl.run.stopped_early);
    w.cut_share /= n as f64;
    w
}

/// Guards `saturation_feedback`: with the law's limit model wrong (see [`wrong_limit_model`])
/// and the allocator's realised moment connected, χ does not rise while the allocator cuts
/// the command, and the run's largest N and ĥ stay below half of, and 3/4 of, those of the
/// same run without the feedback, where they wind up.
#[test]
fn allocated_moment_stops_the_windup_the_limit_model_misses_saturation_feedback() {
    let with = windup_of(&wrong_limit_model(true));
    let without = windup_of(&wrong_limit_model(false));
    for (name, w) in [("with", &with), ("without", &without)] {
        eprintln!(
            "{name} feedback: rise of χ while cut {:.4}, max N {:.3}, max ĥ {:.3}, cut {:.1} % \
             of the samples, max |γ − γc| {:.3} rad",
            w.rise_while_cut,
            w.max_gain,
            w.max_h,
            100.0 * w.cut_share,
            w.max_error
        );
    }
    // The allocator does cut, in both runs: the case is there.
    assert!(with.cut_share > 0.02 && without.cut_share > 0.02);
    assert!(without.rise_while_cut > 0.01, "no windup to repair: {}", without.rise_while_cut);
    assert!(with.rise_while_cut == 0.0, "χ rose while cut: {}", with.rise_while_cut);
    assert!(with.max_gain - 1.0 < 0.5 * (without.max_gain - 1.0));
    assert!(with.max_h < 0.75 * without.max_h, "{} vs {}", with.max_h, without.max_h);
    assert!(with.max_error < 1.0, "not bounded: {}", with.max_error);
}

/// Guards the choice of the allocated (not the applied) moment: on `family-small-rotor30` and
/// `family-lee-rotor30` as given (the vehicle's limits, allocation_limit on) with the feedback
/// connected, the 30 % rotor loss makes the applied moment fall short of the command without
/// any saturation; the law still adapts through it (χ moves by at least 0.005, as much as
/// without the feedback) and stays bounded. The disturbance observer is off here: with it,
/// it carries the loss and the error stays inside the dead zone, so nothing would adapt.
#[test]
fn rotor_loss_with_feedback_connected_still_adapts_saturation_feedback() {
    for name in ["family-small-rotor30", "family-lee-rotor30"] {
        let run = |feedback: bool| {
            let mut s = preset(name);
            ftc_params(&mut s).hardened.saturation_feedback = feedback;
            ftc_params(&mut s).hardened.disturbance_observer = false;
            windup_of(&s)
        };
        let (with, without) = (run(true), run(false));
        eprintln!(
            "{name}: χ moved {:.4} with the feedback, {:.4} without; max |γ − γc| {:.3} rad",
            with.chi_moved, without.chi_moved, with.max_error
        );
        assert!(with.chi_moved > 0.005, "{name}: χ froze during the fault: {}", with.chi_moved);
        assert!(with.chi_moved > 0.9 * without.chi_moved, "{name}: adaptation cut");
        assert!(with.max_error < 1.0, "{name}: not bounded");
    }
}

/// Guards `gyro_noise` (the noise cap N1) and the input stage: the iris and lee family
/// airframes with 50 and 80 ms motors, gyro noise 0.01 rad/s and attitude noise 0.002 rad
/// (1 σ at 1 kHz), the hardened law from its defaults plus the vehicle's values
/// (`hardened_for`). Every axis's command varies by less than 5 limits per second and sits
/// at its limit less than 5 % of the time. Sized for no noise (`gyro_noise` = 0), lee's yaw
/// (0.034 N·m on 0.1377 kg·m²) varies by more than 20 limits per second.
#[test]
fn sensor_noise_keeps_the_command_smooth_gyro_noise() {
    use ftc_core::scenario::hardened_for;
    use ftc_core::sensor::SensorParams;
    let fly = |airframe: &str, tau: f64, sized: bool| {
        let mut s = preset(&format!("family-{airframe}-nominal"));
        s.plant.rotors.time_constant = tau;
        s.plant.sensors =
            SensorParams { gyro_noise: 0.01, attitude_noise: 0.002, seed: 3, ..Default::default() };
        let mut p = hardened_for(&s.plant);
        if !sized {
            p.hardened.gyro_noise = 0.0;
        }
        s.controller = ControllerParams::Ftc { params: p };
        let run = simulate(&s).unwrap();
        assert!(!rejected(&run));
        ftc_core::metrics::compute(&run, &s)
    };
    for airframe in ["iris", "lee"] {
        for tau in [0.05, 0.08] {
            let m = fly(airframe, tau, true);
            eprintln!(
                "{airframe}, {tau} s: variation {:?} 1/s, at the limit {:?}, RMS {:?}",
                m.command_variation, m.time_at_limit, m.rms_error
            );
            assert!(m.bounded);
            assert!(m.command_variation.iter().all(|v| *v < 5.0), "{:?}", m.command_variation);
            assert!(m.time_at_limit.iter().all(|a| *a < 0.05), "{:?}", m.time_at_limit);
        }
    }
    let m = fly("lee", 0.05, false);
    eprintln!("lee, 0.05 s, sized for no noise: variation {:?}", m.command_variation);
    assert!(m.command_variation[2] > 20.0, "{:?}", m.command_variation);
}

/// Guards the free heading (`yaw_bound` off) and its profile: on every family airframe
/// (its own motors, the law from `hardened_for`), heading steps of 0.5 and 1.5 rad and one
/// through ±π (3.0 → −3.0, 0.283 rad the short way) at 1 s, level reference. The yaw error
/// (wrapped) settles into 2 % of the step within 1.5× the least time the yaw authority
/// allows, 2√(Δψ/α_z) with α_z = u_z/J_z (4× on small, whose motor lag is a fifth of
/// that time); roll and pitch RMS stay below 0.01 rad; the
/// governor never reports the yaw reference as cut. With the yaw bound opted in, a 0.5 rad
/// step is cut (reference_limited_z) and does not settle.
#[test]
fn heading_steps_settle_within_the_authority_time_yaw_bound() {
    use ftc_core::ftc::wrap_angle;
    use ftc_core::scenario::hardened_for;
    let fly = |a: ftc_core::Airframe, from: f64, to: f64, bound: bool| {
        let mut s = preset(&format!("family-{}-roll-step", a.id()));
        s.plant.initial_attitude = [0.0, 0.0, from];
        s.plant.disturbance.scale = 0.0;
        s.reference.roll = Signal::Constant { value: 0.0 };
        s.reference.pitch = Signal::Constant { value: 0.0 };
        let steps = StepList::from_slice(&[(1.0, to)]).unwrap();
        s.reference.yaw = Signal::Steps { initial: from, steps };
        s.duration = s.duration.max(15.0);
        let mut p = hardened_for(&s.plant);
        p.hardened.yaw_bound = bound;
        s.controller = ControllerParams::Ftc { params: p };
        let run = simulate(&s).unwrap();
        assert!(!rejected(&run));
        let (t, yaw) = (run.col("time"), run.col("yaw"));
        let step = wrap_angle(to - from).abs();
        let mut last_out = 1.0;
        for (ti, y) in t.iter().zip(yaw) {
            if *ti >= 1.0 && wrap_angle(y - to).abs() > 0.02 * step {
                last_out = *ti;
            }
        }
        let settle = last_out - 1.0;
        let rms = |c: &str| {
            let v = run.col(c);
            (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
        };
        let cut = run.col("reference_limited_z").iter().any(|v| *v != 0.0);
        let alpha = a.moment_authority()[2] / a.inertia()[2];
        let least = 2.0 * (step / alpha).sqrt();
        (settle, least, rms("roll").max(rms("pitch")), cut, *t.last().unwrap() - 1.0)
    };
    for a in ftc_core::Airframe::ALL {
        for (from, to) in [(0.0, 0.5), (0.0, 1.5), (3.0, -3.0)] {
            let (settle, least, rp, cut, _) = fly(a, from, to, false);
            eprintln!(
                "{}: {from} → {to}: settled in {settle:.2} s, least {least:.2} s, roll/pitch RMS \
                 {rp:.4}",
                a.id()
            );
            // small's 50 ms motors are a fifth of its least turn time (0.27 s for 0.5 rad):
            // the profile's loop through that lag settles in 1.9-3.8× it, short of the 1.5×
            // target (docs/results.md, "Heading").
            let factor = if a.id() == "small" { 4.0 } else { 1.5 };
            assert!(settle <= factor * least, "{}: {settle} s > {factor} × {least} s", a.id());
            assert!(rp < 0.01 && !cut, "{}: roll/pitch RMS {rp}, cut {cut}", a.id());
        }
    }
    let (settle, _, _, cut, span) = fly(ftc_core::Airframe::ALL[0], 0.0, 0.5, true);
    assert!(cut && settle >= span - 0.01, "with the bound: cut {cut}, settled in {settle} s");
}
