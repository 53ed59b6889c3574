//! Unit tests of the controller: hand-computed values of each equation group.
#![allow(clippy::unwrap_used, clippy::panic)]

use super::*;
use crate::inertia::{regressor, regressor_inf_norm};
use crate::input_stage::InputStageParams;
use crate::rbf::RbfLayer;

fn meas(att: [f64; 3]) -> Measurement {
    Measurement { attitude: att, rates: [0.0; 3] }
}

#[test]
fn td_error_hand_computed() {
    // Widths 1e6 make every feature 1 to 1e-11, so Ŵcᵀ H = Σⱼ W_j = 0.7 per axis.
    let p = FtcParams {
        critic_rbf: RbfLayer { widths: [1e6; 7], ..RbfLayer::default() },
        ..FtcParams::default()
    };
    let mut c = Ftc::new(p).unwrap();
    c.critic_weights = Weights::from_element(0.1);
    c.kappa_hat = Vec3::new(0.2, 0.0, 0.0);
    c.update(&meas([0.01, 0.0, 0.0]), &Reference::default(), 0.001).unwrap();
    // First sample: H(t−T) = H(t), so e = κ̂c + (λ − 1) Ŵcᵀ H = 0.2 − 0.03·0.7.
    let td = c.status().td_error;
    assert!((td[0] - 0.179).abs() < 1e-9, "{td:?}");
    assert!((td[1] + 0.021).abs() < 1e-9);
    assert!((c.status().gamma_hat[2] - 0.7).abs() < 1e-9);
}

#[test]
fn interval_cost_matches_eq20_for_a_full_violation() {
    let p = FtcParams::default();
    let mut c = Ftc::new(p).unwrap();
    // roll = 0.2 rad: z₁ = 0.8, z₁² = 0.64 > c_κ = 0.23 → κ = 1 on roll only.
    for _ in 0..(3 * p.delay_samples()) {
        c.update(
            &meas([0.2, 0.0, 0.0]),
            &Reference { attitude: [0.2, 0.0, 0.0], rate: [0.0; 3] },
            p.sample_time,
        )
        .unwrap();
    }
    let want = full_interval_cost(p.interval, p.discount); // T(λ−1)/ln λ = 0.098492…
    assert!((want - 0.0984921).abs() < 1e-6);
    let got = c.status().interval_cost;
    // The discrete sum differs from the integral by about h/(2T) = 0.5 %.
    assert!((got[0] - want).abs() / want < 0.01, "{got:?} vs {want}");
    assert_eq!(got[1], 0.0);
    assert!(c.status().violation[0] && !c.status().violation[1]);
}

/// Γ̂ rises while z₁ᵢ² > c_κ and decays after the state returns inside (paper-notes).
fn rise_and_decay(p: FtcParams, outside_s: f64, inside_s: f64) -> (f64, f64, f64) {
    let mut c = Ftc::new(p).unwrap();
    let h = p.sample_time;
    let r = Reference::default();
    let n_out = (outside_s / h) as usize;
    let mut early = 0.0;
    for k in 0..n_out {
        c.update(&meas([0.2, 0.0, 0.0]), &r, h).unwrap();
        if k == n_out / 10 {
            early = c.status().gamma_hat[0];
        }
    }
    let peak = c.status().gamma_hat[0];
    for _ in 0..((inside_s / h) as usize) {
        c.update(&meas([0.0, 0.0, 0.0]), &r, h).unwrap();
    }
    (early, peak, c.status().gamma_hat[0])
}

#[test]
fn gamma_hat_rises_outside_and_decays_inside_paper_values() {
    // With the paper's values the mechanism is slow (flat features, ΔH ≈ (λ−1)H):
    // Γ̂ grows by ~1e-2 per second of violation and decays on a ~100 s scale.
    let (early, peak, after) = rise_and_decay(FtcParams::default(), 5.0, 300.0);
    assert!(early > 0.0 && peak > 2.0 * early, "early {early}, peak {peak}");
    assert!(after < 0.5 * peak, "peak {peak}, after {after}");
}

#[test]
fn gamma_hat_rises_outside_and_decays_inside_active_critic() {
    let p = FtcParams {
        critic_rate: 50.0,
        critic_rbf: RbfLayer { widths: [0.5; 7], ..RbfLayer::default() },
        kappa_leakage: 20.0,
        ..FtcParams::default()
    };
    let (early, peak, after) = rise_and_decay(p, 2.0, 10.0);
    assert!(early > 0.0 && peak > 2.0 * early, "early {early}, peak {peak}");
    assert!(after < 0.2 * peak, "peak {peak}, after {after}");
}

#[test]
fn penalty_direction_as_printed_and_signed() {
    // Violation on the negative side: the printed penalty pushes ω_c the same way
    // (negative roll rate, i.e. further out); the signed one pushes back inside.
    for (mode, sign) in [(PenaltyMode::AsPrinted, -1.0), (PenaltyMode::Signed, 1.0)] {
        let p = FtcParams {
            penalty: mode,
            critic_rate: 50.0,
            critic_rbf: RbfLayer { widths: [0.5; 7], ..RbfLayer::default() },
            ..FtcParams::default()
        };
        let mut c = Ftc::new(p).unwrap();
        let r = Reference { attitude: [-0.2, 0.0, 0.0], rate: [0.0; 3] };
        for _ in 0..2000 {
            c.update(&meas([-0.2, 0.0, 0.0]), &r, 0.001).unwrap();
        }
        // z₂ = 0, so ω_c = −ℜ⁻¹ penalty; its roll component has the penalty's opposite sign.
        let wc = c.status().omega_c[0];
        assert!(wc * sign > 0.0, "{mode:?}: ω_c,x = {wc}");
    }
}

#[test]
fn zero_error_gives_zero_moment_and_first_command_is_hand_computed() {
    // χ(0) = 1, so N(χ(0)) = e^{1/2}·3·sin 1 = 4.16211 ≠ 0: a zero moment at zero error
    // comes from ω_a = 0, not from the gain.
    let p = FtcParams { chi_initial: [1.0; 3], ..FtcParams::default() };
    let mut c = Ftc::new(p).unwrap();
    let m = c.update(&meas([0.0; 3]), &Reference::default(), 0.001).unwrap();
    assert_eq!(m, Moments::default());
    // Roll error 0.1 alone: ℜ⁻¹ and ℜᵀ keep it on x, ω_c,x = −k₁·0.1, z₃,x = 0.123,
    // ω_a,x = −k_a·0.123 − ℜᵀz₂ = −0.15129 − 0.1 (ĥ = 0, Ŵa = 0), τ_x = N(1)·ω_a,x.
    let mut c = Ftc::new(p).unwrap();
    let m = c.update(&meas([0.1, 0.0, 0.0]), &Reference::default(), 0.001).unwrap();
    let n1 = 1.6487212707001282 * 3.0 * 0.8414709848078965;
    assert!((m.x - n1 * (-1.23 * 0.123 - 0.1)).abs() < 1e-12, "{m:?}");
    assert!(m.y.abs() < 1e-15 && m.z.abs() < 1e-15, "{m:?}");
}

#[test]
fn paper_start_is_open_loop() {
    // χ(0) = 0 (Lemma 1) → N = 0 → the first command is zero whatever the error.
    let mut c = Ftc::new(FtcParams::default()).unwrap();
    let m = c.update(&meas([0.1, -0.2, 0.3]), &Reference::default(), 0.001).unwrap();
    assert_eq!(m, Moments::default());
}

/// Every f64 of a controller's state set to a non-trivial value: χ on the first lobe,
/// ĥ > 0, non-zero Ŵa and Ŵc, κ̂c = 0 (so the penalty of (28) is 0 but Γ̂ ≠ 0).
fn loaded(p: FtcParams) -> Ftc {
    let mut c = Ftc::new(p).unwrap();
    let mut s = c.state();
    s.chi = Vec3::new(1.0, -0.7, 0.5);
    s.h_hat = 0.3;
    s.actor_weights = Weights::from_fn(|j, k| 0.01 * (j as f64 + 1.0) * (k as f64 - 1.2));
    s.critic_weights = Weights::from_fn(|j, k| 0.05 + 0.01 * j as f64 + 0.02 * k as f64);
    c.set_state(&s);
    c
}

/// The point of the update tests: ℜ(γ) is far from symmetric there.
const GAMMA: [f64; 3] = [0.3, -0.4, 0.2];
const OMEGA: [f64; 3] = [0.5, -0.2, 0.1];
const REF: Reference = Reference { attitude: [0.1, 0.05, -0.1], rate: [0.02, 0.0, 0.01] };

fn params_for_update_tests() -> FtcParams {
    FtcParams {
        actor_rbf: RbfLayer { widths: [0.8; 7], ..RbfLayer::default() },
        critic_rbf: RbfLayer { widths: [2.0; 7], ..RbfLayer::default() },
        ..FtcParams::default()
    }
}

/// ℜ(γ) of (2) written out, independent of `kinematics.rs`.
fn rate_matrix(g: [f64; 3]) -> Mat3 {
    let (sf, cf, tt, ct) = (g[0].sin(), g[0].cos(), g[1].tan(), g[1].cos());
    Mat3::new(1.0, sf * tt, cf * tt, 0.0, cf, -sf, 0.0, sf / ct, cf / ct)
}

/// Gaussian features exp(−‖x − cⱼ[1,1,1]‖²/bⱼ²), written out.
fn features(layer: &RbfLayer, x: &Vec3) -> Features {
    Features::from_fn(|j, _| {
        let d = x - Vec3::repeat(layer.centres[j]);
        (-d.dot(&d) / (layer.widths[j] * layer.widths[j])).exp()
    })
}

#[test]
fn eq41_43_updates_hand_computed_at_a_non_symmetric_attitude() {
    let p = params_for_update_tests();
    let mut c = loaded(p);
    let s0 = c.state();
    let dt = 0.001;
    let tau = c.update(&Measurement { attitude: GAMMA, rates: OMEGA }, &REF, dt).unwrap();
    let st = *c.status();

    let g = Vec3::from(GAMMA);
    let w = Vec3::from(OMEGA);
    let rm = rate_matrix(GAMMA);
    assert!((rm - rm.transpose()).norm() > 0.5, "point must tell ℜ from ℜᵀ");
    let z2 = g - Vec3::from(REF.attitude);
    // (28) with Γ̂ (pᵀκ̂c) = 0: ω_c = ℜ⁻¹(−k₁z₂ + γ̇c).
    let omega_c = rm.try_inverse().unwrap() * (-z2 * 1.23 + Vec3::from(REF.rate));
    let z3 = w - omega_c;
    // First sample: the command filter starts at ω_c, so ω̇c = 0 and 𝔖 = 𝔖(ω, 0).
    let psi = st.psi;
    let vartheta = p.k_vartheta / (1.0 + regressor_inf_norm(&regressor(&w, &Vec3::zeros())));
    assert!((psi - regressor(&w, &Vec3::zeros()).norm()).abs() < 1e-15 && psi > 0.1);
    let robust = z3.map(|v| (v / vartheta).tanh());
    let phi = features(&p.actor_rbf, &z3);
    let f_hat = s0.actor_weights.transpose() * phi;
    // ω_a = −k_a z₃ − Ψ ĥ tanh(z₃/ϑ) − ℜᵀz₂ − f̂, eq. (41) with ℜᵀ.
    let omega_a = -z3 * p.ka - robust * (psi * 0.3) - rm.transpose() * z2 - f_hat;
    let n = s0.chi.map(|x| (0.5 * x * x).exp() * (x * x + 2.0) * x.sin());
    let tau_want = n.component_mul(&omega_a);
    // χ̇ = −k_N z₃ ⊙ ω_a; ĥ̇ = η Ψ z₃ᵀ tanh(z₃/ϑ) − η l_ĥ ĥ.
    let chi_dot = -z3.component_mul(&omega_a) * p.kn;
    let h_dot = p.eta * psi * z3.dot(&robust) - p.eta * p.h_leakage * 0.3;
    // Ŵa' = Λa φa (z₃ + Γ̂)ᵀ − k_a Λa Ŵa with Γ̂ = Ŵcᵀ H_c(γ/k_b), eqs. (22), (42), (43).
    let gamma_hat = s0.critic_weights.transpose() * features(&p.critic_rbf, &(g / 0.25));
    assert!(gamma_hat.norm() > 0.01, "Γ̂ must enter e_a: {gamma_hat}");
    let wa_dot = phi * (z3 + gamma_hat).transpose() * p.actor_rate
        - s0.actor_weights * (p.actor_leakage * p.actor_rate);

    let close = |a: f64, b: f64, what: &str| {
        assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "{what}: got {a}, want {b}");
    };
    for i in 0..3 {
        close(st.omega_a[i], omega_a[i], "ω_a");
        close(tau.to_array()[i], tau_want[i], "τ");
        close((c.chi[i] - s0.chi[i]) / dt, chi_dot[i], "χ̇");
        close(st.gamma_hat[i], gamma_hat[i], "Γ̂");
    }
    close((c.h_hat - 0.3) / dt, h_dot, "ĥ̇");
    for j in 0..7 {
        for k in 0..3 {
            let got = (c.actor_weights[(j, k)] - s0.actor_weights[(j, k)]) / dt;
            close(got, wa_dot[(j, k)], "Ŵa'");
        }
    }
}

/// One update of `p` from the loaded state at the test point: (controller, output).
fn one_update(p: FtcParams) -> (Ftc, Vec3) {
    let mut c = loaded(p);
    let m = c.update(&Measurement { attitude: GAMMA, rates: OMEGA }, &REF, 0.001).unwrap();
    (c, m.to_vec())
}

#[test]
fn ablation_no_gamma_in_actor_drops_gamma_hat_from_the_action_error() {
    let p = params_for_update_tests();
    let (on, _) = one_update(p);
    let mut q = p;
    q.ablation.no_gamma_in_actor = true;
    let (off, _) = one_update(q);
    // The difference of the two Ŵa steps is Λa φa Γ̂ᵀ dt.
    let phi = features(&p.actor_rbf, &Vec3::from(on.status().z3));
    let gh = Vec3::from(on.status().gamma_hat);
    let want = phi * gh.transpose() * (p.actor_rate * 0.001);
    let diff = on.actor_weights - off.actor_weights;
    assert!((diff - want).norm() < 1e-12 && want.norm() > 1e-7, "{diff} vs {want}");
}

#[test]
fn ablation_no_actor_zeroes_f_hat_and_holds_the_weights_at_zero() {
    let mut p = params_for_update_tests();
    let (on, _) = one_update(p);
    assert!(Vec3::from(on.status().actor_output).norm() > 1e-3);
    p.ablation.no_actor = true;
    let (off, _) = one_update(p);
    assert_eq!(off.status().actor_output, [0.0; 3]);
    assert_eq!(off.actor_weights, Weights::zeros());
    // ω_a differs by exactly f̂.
    for i in 0..3 {
        let d = off.status().omega_a[i] - on.status().omega_a[i];
        assert!((d - on.status().actor_output[i]).abs() < 1e-12);
    }
}

#[test]
fn ablation_no_adaptive_bound_holds_h_and_drops_the_robust_term() {
    let mut p = params_for_update_tests();
    let (on, _) = one_update(p);
    p.ablation.no_adaptive_bound = true;
    let (off, _) = one_update(p);
    assert_ne!(on.h_hat, 0.3);
    assert_eq!(off.h_hat, 0.3);
    let st = on.status();
    for i in 0..3 {
        let robust = st.psi * 0.3 * (st.z3[i] / st.vartheta).tanh();
        let d = off.status().omega_a[i] - st.omega_a[i];
        assert!((d - robust).abs() < 1e-12 && robust.abs() > 1e-3, "{d} vs {robust}");
    }
}

#[test]
fn ablation_fixed_gain_replaces_n_and_freezes_chi() {
    let mut p = params_for_update_tests();
    p.ablation.fixed_gain = 2.5;
    let mut c = loaded(p);
    let chi0 = c.chi;
    for _ in 0..50 {
        let m = c.update(&Measurement { attitude: GAMMA, rates: OMEGA }, &REF, 0.001).unwrap();
        let wa = Vec3::from(c.status().omega_a);
        assert!((m.to_vec() - wa * 2.5).norm() < 1e-12);
    }
    assert_eq!(c.chi, chi0);
    assert_eq!(c.status().nussbaum_gain, [2.5; 3]);
    p.ablation.fixed_gain = -1.0;
    assert_eq!(Ftc::new(p).unwrap_err().name, "ablation.fixed_gain");
}

#[test]
fn kappa_hat_is_kept_non_negative() {
    // Inside the set (c(t) = 0) with z₂ᵀΓ̂ > 0, the coupling term of (25) drives κ̂c down
    // from 0: it must stop at 0.
    let p = params_for_update_tests();
    let mut c = loaded(p);
    let mut s = c.state();
    s.critic_weights = Weights::from_element(0.05);
    c.set_state(&s);
    let r = Reference { attitude: [0.0; 3], rate: [0.0; 3] };
    for _ in 0..10 {
        c.update(&meas([0.05, 0.05, 0.05]), &r, 0.001).unwrap();
        let st = c.status();
        assert!(Vec3::from(st.z2).dot(&Vec3::from(st.gamma_hat)) > 0.0);
        assert!(st.kappa_hat.iter().all(|k| *k >= 0.0), "{:?}", st.kappa_hat);
    }
    assert_eq!(c.status().kappa_hat, [0.0; 3]);
}

#[test]
fn critic_interval_and_cost_follow_the_actual_step() {
    // Stepped at 2 ms with sample_time = 1 ms: the delay line holds T/dt = 50 samples and
    // c(t) = dt Σᵢ λ^{1−i/50} κ(t − i dt) integrates with dt.
    let p = FtcParams::default();
    let mut c = Ftc::new(p).unwrap();
    let out = Reference { attitude: [0.2, 0.0, 0.0], rate: [0.0; 3] };
    let inside = Reference::default();
    for _ in 0..310 {
        c.update(&meas([0.2, 0.0, 0.0]), &out, 0.002).unwrap();
    }
    assert_eq!(c.delay, 50);
    assert!((c.status().critic_interval - 0.1).abs() < 1e-12);
    let want = full_interval_cost(p.interval, p.discount);
    let got = c.status().interval_cost[0];
    // A full violation: the discrete sum differs from T(λ−1)/ln λ by about dt/(2T) = 1 %.
    assert!((got - want).abs() / want < 0.02, "{got} vs {want}");
    // 30 samples back inside (no exact re-sum in between): ages 30..49 still count.
    for _ in 0..30 {
        c.update(&meas([0.0; 3]), &inside, 0.002).unwrap();
    }
    let want: f64 = (30..50).map(|i| 0.002 * p.discount.powf(1.0 - i as f64 / 50.0)).sum();
    let got = c.status().interval_cost[0];
    assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    // Back at the nominal step: 100 samples again.
    for _ in 0..325 {
        c.update(&meas([0.2, 0.0, 0.0]), &out, 0.001).unwrap();
    }
    assert_eq!(c.delay, 100);
    let want = full_interval_cost(p.interval, p.discount);
    let got = c.status().interval_cost[0];
    assert!((got - want).abs() / want < 0.01, "{got} vs {want}");
}

#[test]
fn non_finite_input_is_refused_and_state_kept() {
    let mut c = Ftc::new(FtcParams::default()).unwrap();
    for _ in 0..10 {
        c.update(&meas([0.1, 0.0, 0.0]), &Reference::default(), 0.001).unwrap();
    }
    let before = c.state();
    let e = c
        .update(
            &Measurement { attitude: [0.1, f64::NAN, 0.0], rates: [0.0; 3] },
            &Reference::default(),
            0.001,
        )
        .unwrap_err();
    assert!(matches!(e, UpdateError::NonFiniteInput { field: "pitch", value } if value.is_nan()));
    assert!(e.to_string().contains("pitch"));
    assert_eq!(
        c.update(&meas([0.0; 3]), &Reference::default(), 0.0).unwrap_err(),
        UpdateError::InvalidStep { dt: 0.0 }
    );
    let after = c.state();
    assert_eq!(before.chi, after.chi);
    assert_eq!(before.critic_weights, after.critic_weights);
    assert_eq!(c.status().rejected_inputs, 1);
}

#[test]
fn validate_names_parameter_and_range() {
    for (p, name) in [
        (FtcParams { discount: 1.0, ..FtcParams::default() }, "discount"),
        (FtcParams { interval: 0.0, ..FtcParams::default() }, "interval"),
        (FtcParams { ka: -1.0, ..FtcParams::default() }, "ka"),
        (FtcParams { kb: [0.25, 0.0, 0.25], ..FtcParams::default() }, "kb[1]"),
        (FtcParams { c_kappa: [0.23, 0.23, -0.1], ..FtcParams::default() }, "c_kappa[2]"),
        (FtcParams { interval: 5.0, ..FtcParams::default() }, "interval"),
        (FtcParams { chi_max: 40.0, ..FtcParams::default() }, "chi_max"),
    ] {
        let e = Ftc::new(p).unwrap_err();
        assert_eq!(e.name, name);
        let m = e.to_string();
        assert!(m.contains(name) && m.contains("allowed range"), "{m}");
    }
}

/// The hardened law scales its gains to the moment limit: selecting it with a limit left at
/// its default (10¹², no limit) is refused, naming the axis.
#[test]
fn hardened_law_refuses_an_unset_moment_limit() {
    let unset = FtcParams {
        law: Law::Hardened,
        nominal_inertia: [0.1; 3],
        ideal_actuators: true,
        ..FtcParams::default()
    };
    let e = Ftc::new(unset).unwrap_err();
    assert_eq!(e.name, "moment_limit[0]");
    assert!(e.to_string().contains("set moment_limit"), "{e}");
    let one_unset = FtcParams { moment_limit: [10.0, 10.0, MOMENT_LIMIT_MAX], ..unset };
    assert_eq!(Ftc::new(one_unset).unwrap_err().name, "moment_limit[2]");
    assert!(Ftc::new(FtcParams { moment_limit: [10.0; 3], ..unset }).is_ok());
    // The paper's law keeps its default (no practical limit).
    assert!(Ftc::new(FtcParams::default()).is_ok());
}

/// Selecting the hardened law is enough: with only the law, the limit and J₀ set it runs
/// its own gains, and the paper's fields are read only by the paper's law.
#[test]
fn hardened_law_reads_its_own_gains() {
    let p = FtcParams::hardened([0.082, 0.0845, 0.1377], [10.0; 3], 0.0);
    let e = p.effective();
    let h = HardenedRepairs::default();
    assert_eq!((e.k1, e.kn, e.ell_gamma), (h.attitude_gain, h.adaptation_gain, h.penalty_gain));
    assert_eq!((e.discount, e.critic_rate), (h.discount, h.critic_rate));
    assert!(e.critic_rbf.widths.iter().all(|w| *w == h.critic_width));
    assert_eq!(p.rate_gains(), h.rate_gain);
    // A paper gain changed under the hardened law changes nothing.
    let mut c = Ftc::new(p).unwrap();
    let mut d = Ftc::new(FtcParams { k1: [0.1; 3], ka: 0.1, kn: 0.1, ..p }).unwrap();
    let m = meas([0.05, -0.02, 0.01]);
    for _ in 0..100 {
        let a = c.update(&m, &Reference::default(), 0.001).unwrap();
        let b = d.update(&m, &Reference::default(), 0.001).unwrap();
        assert_eq!(a, b);
    }
    // Under the paper's law every field is read as given.
    let q = FtcParams { k1: [0.1; 3], ..FtcParams::default() };
    assert_eq!(q.effective(), q);
    assert_eq!(q.rate_gains(), [q.ka; 3]);
}

#[test]
fn chi_stays_inside_its_bound_under_persistent_error() {
    let p = FtcParams { chi_max: 4.0, kn: 100.0, ..FtcParams::default() };
    let mut c = Ftc::new(p).unwrap();
    for _ in 0..20000 {
        let m = c
            .update(
                &Measurement { attitude: [1.0, -1.0, 2.0], rates: [5.0, -5.0, 5.0] },
                &Reference::default(),
                0.001,
            )
            .unwrap();
        assert!(m.to_array().iter().all(|v| v.is_finite()));
    }
    assert!(c.status().nussbaum_state.iter().all(|x| x.abs() <= 4.0));
    assert!(c.status().chi_clamped);
}

#[test]
fn state_restores_the_delay_line_of_the_step_it_was_taken_at() {
    let mut a = Ftc::new(FtcParams::default()).unwrap();
    let r = Reference { attitude: [0.2, 0.0, 0.0], rate: [0.0; 3] };
    for _ in 0..77 {
        a.update(&meas([0.2, 0.0, 0.0]), &r, 0.002).unwrap();
    }
    let mut b = Ftc::new(FtcParams::default()).unwrap();
    b.set_state(&a.state());
    assert_eq!(b.delay, 50);
    for _ in 0..40 {
        let ma = a.update(&meas([0.1, 0.0, 0.0]), &r, 0.002).unwrap();
        let mb = b.update(&meas([0.1, 0.0, 0.0]), &r, 0.002).unwrap();
        assert_eq!(ma, mb);
    }
    assert_eq!(a.status(), b.status());
}

fn hardened_params() -> FtcParams {
    let mut p = FtcParams::hardened([0.082, 0.0845, 0.1377], [10.0; 3], 0.0);
    p.hardened.critic_width = 1e6;
    p
}

#[test]
fn hardened_critic_projection_keeps_gamma_hat_non_negative() {
    let run = |projection: bool| {
        let mut p = hardened_params();
        p.hardened.critic_projection = projection;
        let mut c = Ftc::new(p).unwrap();
        let mut s = c.state();
        s.critic_weights = Weights::from_element(-0.05);
        c.set_state(&s);
        c.update(&meas([0.05, 0.0, 0.0]), &Reference::default(), 0.001).unwrap();
        let h = c.critic.features(&Vec3::new(0.2, 0.0, 0.0));
        (Vec3::from(c.status().gamma_hat), c.critic_weights.transpose() * h)
    };
    let (used, next) = run(true);
    assert!(used.iter().all(|g| *g == 0.0), "{used}");
    assert!(next.iter().all(|g| *g >= -1e-12), "{next}");
    let (used, _) = run(false);
    assert!(used.iter().all(|g| *g < -0.3), "{used}");
}

#[test]
fn hardened_penalty_is_scaled_to_the_boundary() {
    // Features ≈ 1 (widths 1e6), Ŵc = 0.02 → Γ̂ = 0.14 per axis. Γ_full = T(λ−1)/ln λ/(1−λ)
    // = 0.1957615 (λ = 0.6); b = 0.25·√0.23 = 0.1198958; ℓΓ k₁ b Γ̂/Γ_full =
    // 1·12·0.1198958·0.14/0.1957615 = 1.0289301, times the direction clamp(x_c/0.8, ±1) =
    // 0.02/b/0.8 = 0.2085144 on roll and pitch: 0.2145468; yaw is free, so 0. Ŵc = 0.1
    // (Γ̂ > Γ_full): capped at ℓΓ k₁ b = 1.4387495, times 0.2085144: 0.3000000.
    for (w, want) in [(0.02, 0.2145468), (0.1, 0.3000000)] {
        let mut c = Ftc::new(hardened_params()).unwrap();
        let mut s = c.state();
        s.critic_weights = Weights::from_element(w);
        c.set_state(&s);
        c.update(&meas([0.02, -0.02, 0.01]), &Reference::default(), 0.001).unwrap();
        let pen = c.status().penalty;
        for (v, sign) in pen.iter().zip([1.0, -1.0, 0.0]) {
            assert!((v - sign * want).abs() < 1e-6, "{pen:?}");
        }
    }
    let mut s = Ftc::new(hardened_params()).unwrap().state();
    s.critic_weights = Weights::from_element(0.1);
    let mut p = hardened_params();
    p.hardened.critic_scaling = false;
    let mut c = Ftc::new(p).unwrap();
    c.set_state(&s);
    c.update(&meas([0.02, -0.02, 0.01]), &Reference::default(), 0.001).unwrap();
    // Unscaled, with κ̂c = 0 the printed penalty vanishes.
    assert_eq!(c.status().penalty, [0.0; 3]);
}

#[test]
fn rate_gain_ceiling_hand_computed() {
    // cos 60°/sin²60° = 0.5/0.75; over N₀(1 + s_r)τ_m = 1.25·0.05: 10.6667 1/s.
    let k = params::rate_gain_ceiling(60.0, 0.05, 1.25);
    assert!((k - 0.5 / 0.75 / 0.0625).abs() < 1e-9, "{k}");
    assert_eq!(params::rate_gain_ceiling(60.0, 0.0, 1.0), f64::INFINITY);
    // The hardened law with 50 ms motors, no lead and no input stage: the loop's lag is τ_m
    // plus half the 1 ms sample, 50.5 ms, so k_a = 0.6667/(1.25·0.0505) = 10.5611 on every
    // axis, k₁ = 12·10.5611/50 = 2.53465. (No noise cap: noise_caps_hand_computed.)
    let mut p = FtcParams { actuator_time_constant: 0.05, ..hardened_params() };
    p.hardened.motor_lead = false;
    p.hardened.input_stage = InputStageParams::OFF;
    p.hardened.gyro_noise = 0.0;
    assert!(p.rate_gains().iter().all(|g| (g - 10.561_056_105_6).abs() < 1e-6));
    assert!((p.effective().k1[0] - 2.534_653_465_3).abs() < 1e-6);
    // Ceiling: G(30°)/(1.25·0.0505·k_a) = 3.4641/(0.063125·10.5611) = 5.196.
    assert!((p.gain_ceilings()[0] - 5.196_152_4).abs() < 1e-6, "{:?}", p.gain_ceilings());
    // With the lead the loop keeps τ_d = max(1/(60π), τ_m/G) = 0.05/3 = 16.667 ms (a lead
    // gain bound G = 3 binds): lag 17.167 ms, so k_a = 0.6667/(1.25·0.017167) = 31.068.
    p.hardened.motor_lead = true;
    p.hardened.lead_max_gain = 3.0;
    assert!((p.loop_lag() - (0.05 / 3.0 + 0.0005)).abs() < 1e-15);
    assert!(p.rate_gains().iter().all(|g| (g - 31.067_961_165).abs() < 1e-6));
    // Without the bound (G = 100) τ_d = 1/(60π) = 5.3052 ms: 0.6667/(1.25·0.0058052) = 91.87
    // lies above 50, so k_a = 50; N at most 3.4641/(1.25·0.0058052·50) = 9.548.
    p.hardened.lead_max_gain = 100.0;
    assert_eq!(p.rate_gains(), [50.0; 3]);
    assert!((p.gain_ceilings()[0] - 9.548_1).abs() < 1e-3, "{:?}", p.gain_ceilings());
    // The input stage's delay joins the budget: 40 Hz Butterworth, √2/(80π) = 5.6270 ms.
    p.hardened.input_stage = InputStageParams::flight_stack();
    let lag = 1.0 / (60.0 * core::f64::consts::PI) + 2f64.sqrt() / (80.0 * core::f64::consts::PI);
    assert!((p.loop_lag() - (lag + 0.0005)).abs() < 1e-15);
    // Motors faster than the filter: no lead, τ_m stays the loop's lag.
    let q = FtcParams { actuator_time_constant: 0.004, ..p };
    assert!(!q.lead_active() && q.loop_lag() == 0.004 + q.delay_budget());
}

/// (N1) on lee's yaw (u_z = 0.034 N·m, J₀z = 0.1377 kg·m²), ideal motors (no lead, G = 1),
/// the 40 Hz low-pass at 1 kHz (d = 0.0659751), σ_ω = 0.01, V = 2.5:
/// 2.5·0.034·0.001/(√(2/π)·0.1377·0.0659751·0.01·2) = 0.58632 1/s on k_a and L; roll with
/// 10 N·m keeps its 50. The variation it allows is V by construction: the closed-loop figure
/// is in sensor_noise_keeps_the_command_smooth (tests/hardened.rs).
#[test]
fn noise_caps_hand_computed() {
    let p = FtcParams::hardened([0.082, 0.0845, 0.1377], [10.0, 10.0, 0.034], 0.0);
    let c = p.noise_caps();
    assert!((c[2] - 0.586_320_06).abs() < 1e-6, "{c:?}");
    let ka = p.rate_gains();
    assert!(ka[0] == 50.0 && (ka[2] - c[2]).abs() < 1e-12, "{ka:?}");
    assert!((p.effective().k1[2] - 12.0 * c[2] / 50.0).abs() < 1e-12);
    assert!((observer_bandwidths(&p)[2] - c[2]).abs() < 1e-12);
    assert_eq!(observer_bandwidths(&p)[0], 100.0);
    // The lead's gain G = τ_m/τ_d joins as G + 1: 50 ms motors, τ_d = max(1/(60π), 0.05/6)
    // = 8.333 ms, G = 6: the cap falls by 2/7.
    let q = FtcParams::hardened([0.082, 0.0845, 0.1377], [10.0, 10.0, 0.034], 0.05);
    assert!((q.noise_caps()[2] - c[2] * 2.0 / 7.0).abs() < 1e-9, "{:?}", q.noise_caps());
    // σ_ω = 0: no cap; the paper's law: none.
    let mut off = p;
    off.hardened.gyro_noise = 0.0;
    assert_eq!(off.noise_caps(), [f64::INFINITY; 3]);
    assert_eq!(FtcParams::default().noise_caps(), [f64::INFINITY; 3]);
}

/// y = ω_a + (τ_m/τ_d − 1)(ω_a − x): the first sample passes ω_a (x starts there); a step
/// of ω_a from 0 to 1 then gives 1 + (0.05/0.01 − 1)(1 − 0) = 5 with τ_d = 0.01 s, and x
/// moves by 1 − e^{−0.1} = 0.0951626 of the step in dt = 1 ms.
#[test]
fn motor_lead_hand_computed() {
    let mut p = FtcParams { actuator_time_constant: 0.05, ..hardened_params() };
    p.hardened.lead_cutoff = 1.0 / (2.0 * core::f64::consts::PI * 0.01);
    p.hardened.lead_max_gain = 100.0;
    let mut c = Ftc::new(p).unwrap();
    let (y, x) = c.motor_lead(&Vec3::new(0.3, 0.0, 0.0), 0.001);
    assert_eq!((y, x), (Vec3::new(0.3, 0.0, 0.0), Vec3::new(0.3, 0.0, 0.0)));
    c.samples = 1;
    c.lead = Vec3::zeros();
    let (y, x) = c.motor_lead(&Vec3::new(1.0, 0.0, 0.0), 0.001);
    assert!((y[0] - 5.0).abs() < 1e-9, "{y}");
    assert!((x[0] - (1.0 - (-0.1f64).exp())).abs() < 1e-12, "{x}");
    // A bound G = 3 widens τ_d to τ_m/3: the same step gives 1 + (3 − 1) = 3.
    p.hardened.lead_max_gain = 3.0;
    let mut c = Ftc::new(p).unwrap();
    c.samples = 1;
    c.lead = Vec3::zeros();
    let (y, _) = c.motor_lead(&Vec3::new(1.0, 0.0, 0.0), 0.001);
    assert!((y[0] - 3.0).abs() < 1e-9, "{y}");
}

/// The reward's start: the margin 0.8 for a reference at 0.5 b ((1 + 0.5)/2 = 0.75 < 0.8),
/// (1 + 0.9)/2 = 0.95 at 0.9 b, and the margin again for a reference outside (1.2 b).
#[test]
fn reward_start_hand_computed() {
    assert_eq!(critic::reward_start(0.8, 0.5), 0.8);
    assert!((critic::reward_start(0.8, 0.9) - 0.95).abs() < 1e-15);
    assert_eq!(critic::reward_start(0.8, 1.2), 0.8);
}

#[test]
fn allocation_limit_hand_computed() {
    // |τx|/ux + |τy|/uy = 1.2: roll and pitch scaled by 1/1.2, nothing left for yaw.
    let (t, s) = rate::allocation_limit(&Vec3::new(6.0, -6.0, 1.0), &[10.0, 10.0, 1.0]);
    assert!((t - Vec3::new(5.0, -5.0, 0.0)).norm() < 1e-12, "{t}");
    assert_eq!(s, [true, true, true]);
    // Share 0.5: roll and pitch as asked, yaw within 0.5 uz.
    let (t, s) = rate::allocation_limit(&Vec3::new(3.0, 2.0, -1.0), &[10.0, 10.0, 1.0]);
    assert_eq!((t, s), (Vec3::new(3.0, 2.0, -0.5), [false, false, true]));
}

#[test]
fn wrap_angle_hand_computed() {
    use core::f64::consts::PI;
    assert!((wrap_angle(1.5 * PI) + 0.5 * PI).abs() < 1e-12);
    assert!((wrap_angle(-1.5 * PI) - 0.5 * PI).abs() < 1e-12);
    assert!((wrap_angle(PI) + PI).abs() < 1e-12);
    assert_eq!(wrap_angle(0.3), 0.3);
}

#[test]
fn disturbance_observer_one_step_hand_computed() {
    // z = 0, τ_a = 0, ω = (1, 0, 0), J₀ₓ = 0.1, L = 10, τ = (1, 0, 0), dt = 0.01, τ_m = 0:
    // d̂ = 0 + 10·0.1·1 = 1; ż = −L(τ_a − ω×J₀ω + d̂) = −10 → z = −0.1; τ_a = τ.
    let p = FtcParams {
        nominal_inertia: [0.1, 0.1, 0.1],
        ..FtcParams::hardened([0.1; 3], [10.0; 3], 0.0)
    };
    let w = Vec3::new(1.0, 0.0, 0.0);
    let mut o = DisturbanceObserver::default();
    let l = Vec3::repeat(10.0);
    assert!((o.estimate(&p, &l, &w)[0] - 1.0).abs() < 1e-12);
    o.advance(&p, &l, &w, &Vec3::new(1.0, 0.0, 0.0), 0.01);
    assert!((o.z[0] + 0.1).abs() < 1e-12 && o.applied[0] == 1.0, "{o:?}");
    assert!((o.estimate(&p, &l, &w)[0] - 0.9).abs() < 1e-12);
    // The share caps it: 1·10 N·m by default, 0.5·10 N·m at share 0.5.
    assert_eq!(o.estimate(&p, &l, &Vec3::new(100.0, 0.0, 0.0))[0], 10.0);
    let mut half = p;
    half.hardened.disturbance_share = 0.5;
    assert_eq!(o.estimate(&half, &l, &Vec3::new(100.0, 0.0, 0.0))[0], 5.0);
    // L at most 0.5/h (h = 1 ms: 100 < 500; h = 10 ms: 50) and 1/τ of the loop's lag.
    let slow = FtcParams { sample_time: 0.01, ..p };
    assert_eq!((observer_bandwidth(&p), observer_bandwidth(&slow)), (100.0, 50.0));
    // 50 ms motors, no lead, no stage: 1/(0.05 + 0.0005) = 19.802.
    let mut lag = FtcParams { actuator_time_constant: 0.05, ..p };
    lag.hardened.motor_lead = false;
    lag.hardened.input_stage = InputStageParams::OFF;
    assert!((observer_bandwidth(&lag) - 1.0 / 0.0505).abs() < 1e-9);
}

#[test]
fn shaping_bandwidth_and_step_peak_hand_computed() {
    // x(1 − x/2)e^{−x} at x = 2 − √2: 0.585786·0.707107·0.556677 = 0.230579.
    let x = 2.0 - 2f64.sqrt();
    let peak = x * (1.0 - x / 2.0) * (-x).exp();
    assert!((peak - shaping::STEP_PEAK_ACCELERATION).abs() < 1e-12);
    // lee, limit 10 N·m: √(0.5·(10/0.082)/(0.230579·0.119896)) = 46.97 > 20: ω_r = 20; with
    // 80 ms motors 1/τ_m = 12.5; yaw with 0.034 N·m on 0.1377: √(0.5·0.2469/0.027645) = 2.113.
    let p = FtcParams::hardened([0.082, 0.0845, 0.1377], [10.0, 10.0, 0.034], 0.0);
    let w = shaping_bandwidths(&p);
    assert_eq!(w[0], 20.0);
    assert!((w[2] - 2.113).abs() < 1e-3, "{w:?}");
    // (80.5 ms with half the sample and no input stage: 12.422.)
    let mut q = FtcParams { actuator_time_constant: 0.08, ..p };
    q.hardened.motor_lead = false;
    q.hardened.input_stage = InputStageParams::OFF;
    assert!((shaping_bandwidths(&q)[0] - 1.0 / 0.0805).abs() < 1e-9);
    // With the lead the loop keeps τ_d = 0.08/3 = 26.7 ms (1/27.2 ms = 36.8), but the
    // feedforward's τ_m r⃛
    // counts against the authority: 0.230579 ω² + 0.08 ω³ = 0.5·121.95/0.119896 = 508.57,
    // 71.52 + 437.05 at ω = 17.612, so ω_r = 17.612 < 20.
    q.hardened.motor_lead = true;
    let w = shaping_bandwidths(&q)[0];
    let g = |w: f64| 0.230_579_396 * w * w + 0.08 * w * w * w;
    assert!((g(w) - 0.5 * (10.0 / 0.082) / 0.119_895_788).abs() < 1e-6, "{w}");
    assert!((w - 17.612).abs() < 1e-3, "{w}");
}

/// The weight projection alone (not the clip of Γ̂ at its output) keeps the critic's raw
/// output ŴcᵀH_c(x_c) ≥ 0 at the present state: a roll swinging between ±1.67 b trains Ŵc
/// on both sides; the unclipped output is checked after every update.
#[test]
fn hardened_weight_projection_keeps_raw_critic_output_non_negative() {
    let run = |projection: bool| {
        let mut p = FtcParams::hardened([0.082, 0.0845, 0.1377], [10.0; 3], 0.0);
        p.hardened.critic_projection = projection;
        // The law sees the attitude the test computes x_c from: no filter between.
        p.hardened.input_stage = InputStageParams::OFF;
        let mut c = Ftc::new(p).unwrap();
        let b = constraint_boundary(&c.params);
        let mut worst = f64::MAX;
        for k in 0..6000 {
            let t = k as f64 * 1e-3;
            let g = [0.2 * (3.0 * t).sin(), 0.1 * (2.0 * t).cos(), 0.0];
            c.update(&meas(g), &Reference::default(), 0.001).unwrap();
            let xc = Vec3::new(g[0] / b[0], g[1] / b[1], g[2] / b[2]);
            let raw = c.critic_weights.transpose() * c.critic.features(&xc);
            worst = raw.iter().fold(worst, |w, v| w.min(*v));
        }
        worst
    };
    let on = run(true);
    assert!(on >= -1e-12, "raw Ŵcᵀ H_c went negative with the projection: {on}");
    let off = run(false);
    assert!(off < -1e-3, "without the projection the raw output should go negative: {off}");
}

/// The saturation feedback's cut at a hand-computed point: limits 1 N·m, so the tolerance is
/// 1e-3 N·m. Command [0.5, −0.5, 0.2]; allocated [0.4989, −0.4991, 0.25]: roll short by
/// 1.1e-3 (cut), pitch by 0.9e-3 (not cut), yaw beyond the command (not cut).
#[test]
fn allocator_shortfall_beyond_the_tolerance_counts_as_cut() {
    let mut c = Ftc::new(FtcParams::hardened([0.01; 3], [1.0; 3], 0.0)).unwrap();
    c.last_output = Vec3::new(0.5, -0.5, 0.2);
    c.set_allocated(Some([0.5 - 1.1e-3, -0.5 + 0.9e-3, 0.25])).unwrap();
    assert_eq!(c.allocator_short(), [true, false, false]);
    // A refused value names its input and keeps the last feedback.
    let e = c.set_allocated(Some([0.5, f64::NAN, 0.2])).unwrap_err();
    assert!(e.to_string().contains("My_allocated"), "{e}");
    assert_eq!(c.allocator_short(), [true, false, false]);
    c.set_allocated(None).unwrap();
    assert_eq!(c.allocator_short(), [false; 3]);
}

/// The cut holds χ and Ŵa of that axis only when `saturation_feedback` is on: one update
/// outside the dead zone (ω = 0.6 rad/s on every axis, τ well inside the law's own limit)
/// with roll cut by the allocator.
#[test]
fn allocator_cut_holds_that_axis_adaptation_only_with_saturation_feedback() {
    let step = |feedback: bool| {
        let mut p = FtcParams::hardened([0.001; 3], [1.0; 3], 0.0);
        p.hardened.saturation_feedback = feedback;
        let mut c = Ftc::new(p).unwrap();
        c.last_output = Vec3::new(0.5, 0.5, 0.5);
        c.set_allocated(Some([0.3, 0.5, 0.5])).unwrap();
        let chi0 = c.status().nussbaum_state;
        let m = Measurement { attitude: [0.0; 3], rates: [0.6; 3] };
        c.update(&m, &Reference::default(), p.sample_time).unwrap();
        assert!(c.status().omega_a.iter().all(|w| 0.001 * w.abs() * 1.5 < 1.0), "own limit");
        let chi = c.status().nussbaum_state;
        let column = |i: usize| c.actor_weights().column(i).iter().any(|w| *w != 0.0);
        ([chi[0] != chi0[0], chi[1] != chi0[1]], [column(0), column(1)])
    };
    assert_eq!(step(true), ([false, true], [false, true]));
    assert_eq!(step(false), ([true, true], [true, true]));
}

/// Feedback connected with anti-windup off would be read by nothing: refused, naming both.
#[test]
fn saturation_feedback_without_anti_windup_is_refused() {
    let mut p = FtcParams::hardened([0.01; 3], [1.0; 3], 0.0);
    p.hardened.saturation_feedback = true;
    assert!(Ftc::new(p).is_ok());
    p.hardened.anti_windup = false;
    let e = Ftc::new(p).unwrap_err();
    assert_eq!(e.name, "hardened.saturation_feedback");
    assert!(e.to_string().contains("hardened.anti_windup"), "{e}");
}

/// (Y1) by hand, a = 2 rad/s², k = 4 1/s, dt = 10 ms, from rest toward 1 rad: the linear
/// region is a/k² = 0.125, so v* = √(2·2·(1 − 0.0625)) = 1.93649 and a_c = a = 2 (clamped).
/// Without a lag r̈ = 2, ṙ = 0.02, r = ½·2·1e-4. Through τ = 50 ms r̈ = 2(1 − e^{−0.2}) =
/// 0.362538. Moving at 1 rad/s the error is taken τ ahead: 1 − 0.05 = 0.95 → v* =
/// √(4·0.8875) = 1.88414, a_c = clamp(10·(1.88414 − 1)) = 2 still; at 1.9 rad/s a_c =
/// 10·(v* − 1.9) with e = 1 − 0.095, v* = √(4·0.8425) = 1.83576: −0.64240.
#[test]
fn yaw_profile_step_by_hand() {
    let ((r, v, acc), ac) =
        shaping::yaw_profile_step((0.0, 0.0, 0.0), 1.0, 0.0, 2.0, 4.0, 0.0, 0.01);
    assert_eq!(ac, 2.0);
    assert!((acc - 2.0).abs() < 1e-15 && (v - 0.02).abs() < 1e-15 && (r - 1e-4).abs() < 1e-15);
    let ((_, _, acc), _) =
        shaping::yaw_profile_step((0.0, 0.0, 0.0), 1.0, 0.0, 2.0, 4.0, 0.05, 0.01);
    assert!((acc - 2.0 * (1.0 - (-0.2f64).exp())).abs() < 1e-12, "{acc}");
    let (_, ac) = shaping::yaw_profile_step((0.0, 1.9, 0.0), 1.0, 0.0, 2.0, 4.0, 0.05, 0.01);
    assert!((ac - 10.0 * ((4.0f64 * 0.8425).sqrt() - 1.9)).abs() < 1e-12, "{ac}");
    assert!((ac + 0.642_40).abs() < 1e-4, "{ac}");
    // Through ±π: from 3.0 toward −3.0 the error is +0.283 (the short way), not −6.0.
    let (_, ac) = shaping::yaw_profile_step((3.0, 0.0, 0.0), -3.0, 0.0, 2.0, 4.0, 0.0, 0.01);
    assert_eq!(ac, 2.0);
}

/// The hardened penalty's direction s(x_c) = clamp(x_c/m, ±1), m = `reward_margin` 0.8:
/// continuous at γ = 0 (the signed sgn(z₁) jumped from −1 to 1 there), 0.5 at half the
/// margin, full from the margin outward; a margin of 0 keeps the sign.
#[test]
fn penalty_direction_is_continuous_at_zero() {
    use super::critic::penalty_direction;
    assert_eq!(penalty_direction(1e-9, 0.8), 1e-9 / 0.8);
    assert_eq!(penalty_direction(-1e-9, 0.8), -1e-9 / 0.8);
    assert_eq!(penalty_direction(0.4, 0.8), 0.5);
    assert_eq!((penalty_direction(0.8, 0.8), penalty_direction(-3.0, 0.8)), (1.0, -1.0));
    assert_eq!(penalty_direction(1e-9, 0.0), 1.0);
}
