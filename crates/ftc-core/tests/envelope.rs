//! Numerical envelope of both controllers: extreme but finite inputs (angles to ±80°, rates to
//! ±20 rad/s, references far off) and every FTC parameter at the edges of its documented range.
//! Every update must be accepted: the controllers keep their last good value of any state or
//! output that comes out non-finite (and clamp χ and ĥ), so a finite output proves nothing;
//! `rejected_updates == 0` proves every value was finite before any guard. The largest χ,
//! |N(χ)| and the number of updates where χ hit ±χ_max are printed.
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

/// Parameter sets whose adaptive laws are unstable as discretised: explicit Euler of a gradient
/// law ẇ = −Λ g gᵀ w diverges once Λ‖g‖²h > 2, and validation accepts rates up to 10⁶, so at
/// h = 1 ms (Λh = 10³) these states blow up and only the finiteness guard keeps the controller
/// usable. For them the test requires the guard to act (refusals counted, output finite);
/// for every other set it requires no refusal at all.
const EULER_UNSTABLE: [&str; 3] = ["ell_gamma max", "critic rate max", "actor rate max"];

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
fn controllers_accept_every_update_over_the_envelope() {
    let full = std::env::var("FTC_ENVELOPE_FULL").is_ok();
    let (cases, updates) = if full { (400, 2000) } else { (12, 200) };
    let deg80 = 80f64.to_radians();
    let mut rng = Lcg(0x5eed);
    let mut chi_max_seen = 0.0f64;
    let mut n_max_seen = 0.0f64;
    let mut total = 0u64;
    let mut chi_clamps = 0u64;
    let mut refused = Vec::new();
    let mut guarded = Vec::new();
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
                assert!(out.to_array().iter().all(|v| v.is_finite()), "{label}: output not finite");
                chi_clamps += ftc.status().chi_clamped as u64;
                total += 1;
            }
            let s = ftc.status();
            for i in 0..3 {
                chi_max_seen = chi_max_seen.max(s.nussbaum_state[i].abs());
                n_max_seen = n_max_seen.max(s.nussbaum_gain[i].abs());
            }
        }
        let s = ftc.status();
        assert_eq!(s.rejected_inputs, 0, "{label}: finite inputs refused");
        if EULER_UNSTABLE.contains(&label) {
            assert!(s.rejected_updates > 0, "{label}: expected the guard to act");
            guarded.push(format!("{label}: {}", s.rejected_updates));
        } else if s.rejected_updates != 0 {
            refused.push(format!("{label}: {} updates", s.rejected_updates));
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
            smc.update(&m, &r, 0.001).unwrap();
            total += 1;
        }
    }
    if smc.status().rejected_updates != 0 {
        refused.push(format!("SMC+NDO: {} updates", smc.status().rejected_updates));
    }
    assert!(refused.is_empty(), "non-finite adaptive state or output refused: {refused:#?}");
    println!(
        "envelope: {} parameter sets, {total} updates, none refused outside the Euler-unstable \
         sets (refused there: {guarded:?}); largest |χ| = {chi_max_seen:.6}, \
         largest |N(χ)| = {n_max_seen:.6e}, χ projected in {chi_clamps} FTC updates",
        edge_params().len()
    );
}
