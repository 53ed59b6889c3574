//! Properties over random finite inputs and valid parameters.
//!
//! The controllers keep the last good value of any state or output that comes out non-finite,
//! and clamp χ to ±χ_max and ĥ to ≥ 0, so "outputs finite", "|χ| ≤ χ_max" and "ĥ ≥ 0" cannot
//! fail. What is checked instead: no update was refused (every value was finite before any
//! guard), and the adaptive laws (41) for χ and ĥ hold step by step, computed from the logged
//! status of that step; the plant conserves the torque-free invariants of (3).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic, clippy::needless_range_loop)]

use ftc_core::{
    Ftc, FtcParams, Measurement, Plant, PlantParams, Reference, SmcNdo, SmcNdoParams, Vec3,
};
use proptest::prelude::*;

fn arr3(r: f64) -> impl Strategy<Value = [f64; 3]> {
    [-r..r, -r..r, -r..r]
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// χ̇ᵢ = −k_N z₃ᵢ ω_aᵢ and ĥ̇ = η Ψ z₃ᵀ tanh(z₃/ϑ) − η l_ĥ ĥ of (41), explicit Euler over dt,
    /// at every step where χ was not projected; and no update refused.
    #[test]
    fn ftc_adaptive_laws_hold_and_no_update_is_refused(
        att in arr3(1.4), rates in arr3(20.0), refs in arr3(1.0),
        k1 in 0.1f64..20.0, ka in 0.1f64..50.0, kn in 0.1f64..10.0,
        eta in 0.01f64..10.0, h_leak in 0.0f64..1.0,
        ell in 0.0f64..10.0, kb in 0.05f64..2.0, lam in 0.5f64..0.999, rate in 0.0f64..100.0,
        signed in any::<bool>(), enabled in any::<bool>(),
    ) {
        let p = FtcParams { k1: [k1; 3], ka, kn, eta, h_leakage: h_leak, ell_gamma: ell,
            kb: [kb; 3], discount: lam, critic_rate: rate,
            penalty: if signed {
                ftc_core::PenaltyMode::Signed
            } else {
                ftc_core::PenaltyMode::AsPrinted
            },
            constraint_enabled: enabled, ..FtcParams::default() };
        let dt = p.sample_time;
        let mut c = Ftc::new(p).unwrap();
        let m = Measurement { attitude: att, rates };
        let r = Reference { attitude: refs, rate: [0.0; 3] };
        for _ in 0..300 {
            let chi0 = c.status().nussbaum_state;
            let h0 = c.status().bound_estimate;
            c.update(&m, &r, dt).unwrap();
            let s = c.status();
            if !s.chi_clamped {
                for i in 0..3 {
                    let want = chi0[i] + (-(s.z3[i] * s.omega_a[i]) * kn) * dt;
                    prop_assert!(close(s.nussbaum_state[i], want),
                        "χ[{i}] = {} ≠ {want}", s.nussbaum_state[i]);
                }
            }
            let drive: f64 = (0..3).map(|i| s.z3[i] * (s.z3[i] / s.vartheta).tanh()).sum();
            prop_assert!(drive >= 0.0);
            let want_h = (h0 + (eta * s.psi * drive - eta * h_leak * h0) * dt).max(0.0);
            prop_assert!(close(s.bound_estimate, want_h), "ĥ = {} ≠ {want_h}", s.bound_estimate);
        }
        let s = c.status();
        prop_assert_eq!(s.rejected_updates, 0);
        prop_assert_eq!(s.rejected_inputs, 0);
    }

    #[test]
    fn smc_accepts_every_update(
        att in arr3(1.4), rates in arr3(20.0), refs in arr3(1.0), l in 0.0f64..500.0,
    ) {
        let mut c =
            SmcNdo::new(SmcNdoParams { observer_gain: l, ..SmcNdoParams::default() }).unwrap();
        let m = Measurement { attitude: att, rates };
        let r = Reference { attitude: refs, rate: [0.0; 3] };
        for _ in 0..300 {
            c.update(&m, &r, 0.001).unwrap();
        }
        prop_assert_eq!(c.status().rejected_updates, 0);
        prop_assert_eq!(c.status().rejected_inputs, 0);
    }

    /// Applied moments never exceed the limits of (9), whatever the command.
    #[test]
    fn plant_applies_at_most_the_limit(
        cmd in arr3(1e3), att in arr3(1.5), w in arr3(10.0), dx in -0.1f64..0.1,
        printed in any::<bool>(),
    ) {
        let eccentric = if printed {
            ftc_core::EccentricModel::AsPrinted
        } else {
            ftc_core::EccentricModel::Thrust
        };
        let mut p = Plant::new(PlantParams { initial_attitude: att, initial_rates: w,
            com_offset: [dx, 0.0, 0.0], com_offset_time: 0.0, eccentric,
            ..PlantParams::default() }).unwrap();
        for _ in 0..100 {
            let o = p.step(0.001, &Vec3::from(cmd)).unwrap();
            prop_assert!(o.attitude.iter().chain(o.rates.iter()).all(|v| v.is_finite()));
            prop_assert!(
                o.applied.iter().zip([10.0, 10.0, 10.0]).all(|(v, l)| v.abs() <= l + 1e-9)
            );
        }
    }

    /// Torque-free rigid body, eq. (3) with v = d = 0: the kinetic energy ½ωᵀJω and |Jω| are
    /// invariants, for any (shifted, non-diagonal) J. RK4 at h = 1 ms with |ω| ≤ 10√3 rad/s has
    /// a local error of order (|ω|h)⁵ ≈ 1e-8 of the state, so 100 steps stay within 1e-6.
    #[test]
    fn plant_conserves_torque_free_invariants(
        w in arr3(10.0), prod in arr3(0.01), dx in arr3(0.1),
    ) {
        let mut pp = PlantParams { initial_rates: w, inertia_products: prod, com_offset: dx,
            com_offset_time: 0.0, ..PlantParams::default() };
        pp.disturbance.scale = 0.0;
        let mut p = Plant::new(pp).unwrap();
        p.step(1e-9, &Vec3::zeros()).unwrap();
        let j = p.output().inertia;
        let w0 = p.output().rates;
        let (e0, l0) = ((w0.transpose() * j * w0)[0], (j * w0).norm());
        for _ in 0..100 {
            p.step(0.001, &Vec3::zeros()).unwrap();
        }
        let o = p.output();
        prop_assert_eq!(o.inertia, j);
        let (e1, l1) = ((o.rates.transpose() * j * o.rates)[0], (j * o.rates).norm());
        prop_assert!((e1 - e0).abs() <= 1e-6 * e0.max(1e-12), "energy {e0} → {e1}");
        prop_assert!((l1 - l0).abs() <= 1e-6 * l0.max(1e-12), "|Jω| {l0} → {l1}");
    }
}
