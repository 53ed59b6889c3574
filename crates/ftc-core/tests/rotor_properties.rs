//! Properties of the rotor-level allocation on every published airframe.

#![allow(clippy::unwrap_used)]

use ftc_core::{Airframe, Vec3};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Inside the speed limits, moments + thrust → rotor speeds → moments + thrust is the
    /// identity (to rounding): allocation and the rotors' wrench are inverses.
    #[test]
    fn allocation_round_trip_inside_the_limits(
        frame in 0usize..4, thrust_frac in 0.6f64..1.25, fx in -0.99f64..0.99, fy in -0.99f64..0.99,
        fz in -0.99f64..0.99,
    ) {
        let a = Airframe::ALL[frame];
        let r = a.rotors();
        let thrust = thrust_frac * a.hover_thrust();
        // Up to 1.25 m g: the Crazyflie's thrust-to-weight is 1.33. Moments up to a third of
        // the single-axis authority each, so that together they stay inside the limits.
        let auth = r.moment_authority(thrust);
        let m = Vec3::new(fx * auth[0], fy * auth[1], fz * auth[2]) / 3.0;
        let (w, clipped) = r.speeds_for(&r.allocate(thrust, &m));
        prop_assert_eq!(clipped, [false; 4]);
        let (t, back) = r.wrench(&r.thrusts(&w, &[1.0; 4]));
        prop_assert!((t - thrust).abs() <= 1e-12 * thrust, "{} vs {}", t, thrust);
        for k in 0..3 {
            prop_assert!((back[k] - m[k]).abs() <= 1e-12 * auth[k].max(1e-300) + 1e-15,
                "axis {}: {} vs {}", k, back[k], m[k]);
        }
    }

    /// Outside the limits every rotor speed stays inside [ϖ_min, ϖ_max].
    #[test]
    fn clipped_speeds_stay_inside_the_limits(
        frame in 0usize..4, thrust in 0.0f64..200.0, m in prop::array::uniform3(-50.0f64..50.0),
    ) {
        let r = Airframe::ALL[frame].rotors();
        let (w, _) = r.speeds_for(&r.allocate(thrust, &Vec3::from(m)));
        prop_assert!(w.iter().all(|&x| x >= r.speed_min && x <= r.speed_max), "{:?}", w);
    }
}
