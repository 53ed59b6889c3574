//! Properties: finite outputs for random finite inputs and valid parameters.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ftc_core::{
    Ftc, FtcParams, Measurement, Plant, PlantParams, Reference, SmcNdo, SmcNdoParams, Vec3,
};
use proptest::prelude::*;

fn arr3(r: f64) -> impl Strategy<Value = [f64; 3]> {
    [-r..r, -r..r, -r..r]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn ftc_outputs_and_states_stay_finite(
        att in arr3(1.4), rates in arr3(20.0), refs in arr3(1.0),
        k1 in 0.1f64..20.0, ka in 0.1f64..50.0, kn in 0.1f64..10.0,
        ell in 0.0f64..10.0, kb in 0.05f64..2.0, lam in 0.5f64..0.999, rate in 0.0f64..100.0,
        signed in any::<bool>(), enabled in any::<bool>(),
    ) {
        let p = FtcParams { k1: [k1; 3], ka, kn, ell_gamma: ell, kb: [kb; 3], discount: lam, critic_rate: rate,
            penalty: if signed { ftc_core::PenaltyMode::Signed } else { ftc_core::PenaltyMode::AsPrinted },
            constraint_enabled: enabled, ..FtcParams::default() };
        let mut c = Ftc::new(p).unwrap();
        let m = Measurement { attitude: att, rates };
        let r = Reference { attitude: refs, rate: [0.0; 3] };
        for _ in 0..300 {
            let out = c.update(&m, &r, 0.001).unwrap();
            prop_assert!(out.to_array().iter().all(|v| v.is_finite()));
        }
        let s = c.status();
        prop_assert!(s.nussbaum_state.iter().all(|x| x.abs() <= p.chi_max));
        prop_assert!(s.bound_estimate.is_finite() && s.bound_estimate >= 0.0);
        prop_assert!(s.gamma_hat.iter().chain(s.kappa_hat.iter()).all(|v| v.is_finite()));
    }

    #[test]
    fn smc_outputs_stay_finite(att in arr3(1.4), rates in arr3(20.0), refs in arr3(1.0), l in 0.0f64..500.0) {
        let mut c = SmcNdo::new(SmcNdoParams { observer_gain: l, ..SmcNdoParams::default() }).unwrap();
        for _ in 0..300 {
            let out = c.update(&Measurement { attitude: att, rates }, &Reference { attitude: refs, rate: [0.0; 3] }, 0.001).unwrap();
            prop_assert!(out.to_array().iter().all(|v| v.is_finite()));
        }
    }

    #[test]
    fn plant_state_stays_finite(cmd in arr3(1e3), att in arr3(1.5), w in arr3(10.0), dx in -0.1f64..0.1, printed in any::<bool>()) {
        let mut p = Plant::new(PlantParams { initial_attitude: att, initial_rates: w, com_offset: [dx, 0.0, 0.0], com_offset_time: 0.0,
            eccentric: if printed { ftc_core::EccentricModel::AsPrinted } else { ftc_core::EccentricModel::Thrust }, ..PlantParams::default() }).unwrap();
        for _ in 0..100 {
            let o = p.step(0.001, &Vec3::from(cmd));
            prop_assert!(o.attitude.iter().chain(o.rates.iter()).all(|v| v.is_finite()));
            prop_assert!(o.applied.iter().zip([10.0, 10.0, 10.0]).all(|(v, l)| v.abs() <= l + 1e-9));
        }
    }
}
