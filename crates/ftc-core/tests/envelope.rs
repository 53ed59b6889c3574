//! Numerical envelope of both controllers: extreme but finite inputs (angles to ±80°, rates to
//! ±20 rad/s, references far off) and every FTC parameter at the edges of its documented range.
//! Outputs must stay finite and χ inside ±χ_max; the largest χ and |N(χ)| are printed.
//!
//! Short form (in the test suite): `cargo test -p ftc-core --test envelope`.
//! Long form (figures for docs/reliability.md):
//! `FTC_ENVELOPE_FULL=1 cargo test --release -p ftc-core --test envelope -- --nocapture`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ftc_core::{Ftc, FtcParams, Measurement, Reference, SmcNdo, SmcNdoParams};

/// Deterministic generator (64-bit LCG), so every failure reproduces.
struct Lcg(u64);
impl Lcg {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn sym(&mut self, r: f64) -> f64 {
        // Corners of the box a quarter of the time, uniform otherwise.
        let u = self.unit();
        if u < 0.125 {
            -r
        } else if u < 0.25 {
            r
        } else {
            r * (2.0 * self.unit() - 1.0)
        }
    }
}

fn edge_params() -> Vec<(&'static str, FtcParams)> {
    let d = FtcParams::default();
    vec![
        ("defaults", d),
        ("tuned", FtcParams::tuned()),
        ("k1 max", FtcParams { k1: [1e6; 3], ..d }),
        ("k1 tiny", FtcParams { k1: [1e-6; 3], ..d }),
        ("ka max", FtcParams { ka: 1e6, ..d }),
        ("kn max", FtcParams { kn: 1e6, ..d }),
        ("eta max", FtcParams { eta: 1e6, h_leakage: 0.0, ..d }),
        ("k_vartheta tiny", FtcParams { k_vartheta: 1e-9, ..d }),
        ("ell_gamma max", FtcParams { ell_gamma: 1e6, ..d }),
        ("kb tiny", FtcParams { kb: [1e-3; 3], ..d }),
        ("c_kappa tiny", FtcParams { c_kappa: [1e-9; 3], ..d }),
        ("discount near 0", FtcParams { discount: 1e-6, ..d }),
        ("discount near 1", FtcParams { discount: 1.0 - 1e-9, ..d }),
        ("critic rate max", FtcParams { critic_rate: 1e6, ..d }),
        ("actor rate max", FtcParams { actor_rate: 1e6, ..d }),
        (
            "narrow features",
            FtcParams {
                critic_rbf: ftc_core::rbf::RbfLayer { widths: [1e-5; 7], ..Default::default() },
                actor_rbf: ftc_core::rbf::RbfLayer { widths: [1e-5; 7], ..Default::default() },
                ..d
            },
        ),
        ("filter fast", FtcParams { filter_time_constant: 1e-9, ..d }),
        ("chi_max limit", FtcParams { chi_max: ftc_core::nussbaum::CHI_MAX_LIMIT, kn: 1e3, ..d }),
        ("interval max", FtcParams { interval: 1.024, ..d }),
        (
            "signed, unconstrained",
            FtcParams { penalty: ftc_core::PenaltyMode::Signed, constraint_enabled: false, ..d },
        ),
    ]
}

#[test]
fn controllers_stay_finite_over_the_envelope() {
    let full = std::env::var("FTC_ENVELOPE_FULL").is_ok();
    let (cases, updates) = if full { (400, 2000) } else { (12, 200) };
    let deg80 = 80f64.to_radians();
    let mut rng = Lcg(0x5eed);
    let mut chi_max_seen = 0.0f64;
    let mut n_max_seen = 0.0f64;
    let mut total = 0u64;
    for (label, p) in edge_params() {
        let mut ftc = Ftc::new(p).unwrap_or_else(|e| panic!("{label}: {e}"));
        for _ in 0..cases {
            let m = Measurement {
                attitude: [rng.sym(deg80), rng.sym(deg80), rng.sym(deg80)],
                rates: [rng.sym(20.0), rng.sym(20.0), rng.sym(20.0)],
            };
            let r = Reference {
                attitude: [rng.sym(1.5), rng.sym(1.5), rng.sym(3.0)],
                rate: [rng.sym(1.0), rng.sym(1.0), rng.sym(1.0)],
            };
            for _ in 0..updates {
                let out = ftc.update(&m, &r, p.sample_time).unwrap();
                assert!(
                    out.to_array().iter().all(|v| v.is_finite()),
                    "{label}: non-finite output for {m:?} {r:?}"
                );
                total += 1;
            }
            let s = ftc.status();
            for i in 0..3 {
                assert!(s.nussbaum_state[i].abs() <= p.chi_max, "{label}: χ outside ±χ_max");
                chi_max_seen = chi_max_seen.max(s.nussbaum_state[i].abs());
                n_max_seen = n_max_seen.max(s.nussbaum_gain[i].abs());
            }
            assert!(
                s.bound_estimate.is_finite() && s.gamma_hat.iter().all(|v| v.is_finite()),
                "{label}"
            );
        }
    }
    let mut smc = SmcNdo::new(SmcNdoParams::tuned()).unwrap();
    for _ in 0..cases * 10 {
        let m = Measurement {
            attitude: [rng.sym(deg80), rng.sym(deg80), rng.sym(deg80)],
            rates: [rng.sym(20.0), rng.sym(20.0), rng.sym(20.0)],
        };
        let r = Reference { attitude: [rng.sym(1.5), rng.sym(1.5), rng.sym(3.0)], rate: [0.0; 3] };
        for _ in 0..updates {
            assert!(smc.update(&m, &r, 0.001).unwrap().to_array().iter().all(|v| v.is_finite()));
            total += 1;
        }
    }
    println!("envelope: {} parameter sets, {total} updates, all outputs finite; largest |χ| = {chi_max_seen:.6}, largest |N(χ)| = {n_max_seen:.6e}", edge_params().len());
}
