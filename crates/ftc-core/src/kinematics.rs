//! Euler-angle kinematics, eqs. (1), (2) and (4).

use crate::math::{abs, cos, sin};
use crate::types::{Mat3, Vec3};

/// Smallest |cos θ| used in (2). Below it (|θ| within ~0.057° of ±90°) the
/// matrix is evaluated at this value with the sign of cos θ, and the guard is reported.
pub const COS_PITCH_GUARD: f64 = 1e-3;

/// ℜ(γ) of eq. (2), mapping body rates to Euler-angle rates, and whether the
/// θ = ±90° guard was active.
pub fn euler_rate_matrix(attitude: &Vec3) -> (Mat3, bool) {
    let (sf, cf) = (sin(attitude[0]), cos(attitude[0]));
    let (st, ct_raw) = (sin(attitude[1]), cos(attitude[1]));
    rate_matrix_from_trig(sf, cf, st, ct_raw)
}

#[inline]
fn rate_matrix_from_trig(sf: f64, cf: f64, st: f64, ct_raw: f64) -> (Mat3, bool) {
    let guarded = abs(ct_raw) < COS_PITCH_GUARD;
    let ct = if guarded {
        if ct_raw < 0.0 {
            -COS_PITCH_GUARD
        } else {
            COS_PITCH_GUARD
        }
    } else {
        ct_raw
    };
    let tt = st / ct;
    let sec = 1.0 / ct;
    let m = Mat3::new(
        1.0,
        sf * tt,
        cf * tt, //
        0.0,
        cf,
        -sf, //
        0.0,
        sf * sec,
        cf * sec,
    );
    (m, guarded)
}

#[inline]
fn rate_matrix_inverse_from_trig(sf: f64, cf: f64, st: f64, ct: f64) -> Mat3 {
    Mat3::new(
        1.0,
        0.0,
        -st, //
        0.0,
        cf,
        sf * ct, //
        0.0,
        -sf,
        cf * ct,
    )
}

/// ℜ(γ)⁻¹ in closed form (body rates from Euler rates). It is defined for every
/// attitude, so (28) never inverts a matrix numerically.
pub fn euler_rate_matrix_inverse(attitude: &Vec3) -> Mat3 {
    let (sf, cf) = (sin(attitude[0]), cos(attitude[0]));
    let (st, ct) = (sin(attitude[1]), cos(attitude[1]));
    rate_matrix_inverse_from_trig(sf, cf, st, ct)
}

/// ℜ(γ), the guard flag and ℜ(γ)⁻¹ from one evaluation of sin/cos of φ and θ: the same
/// values, bit for bit, as [`euler_rate_matrix`] and [`euler_rate_matrix_inverse`], at half
/// the trigonometric calls (the controller needs both every update).
pub fn euler_rate_matrices(attitude: &Vec3) -> (Mat3, bool, Mat3) {
    let (sf, cf) = (sin(attitude[0]), cos(attitude[0]));
    let (st, ct) = (sin(attitude[1]), cos(attitude[1]));
    let (m, guarded) = rate_matrix_from_trig(sf, cf, st, ct);
    (m, guarded, rate_matrix_inverse_from_trig(sf, cf, st, ct))
}

/// ω^× of eq. (4): the skew-symmetric cross-product matrix.
pub fn skew(w: &Vec3) -> Mat3 {
    Mat3::new(
        0.0, -w[2], w[1], //
        w[2], 0.0, -w[0], //
        -w[1], w[0], 0.0,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq2_hand_computed() {
        // φ = 0.5, θ = 0.3: sin φ = 0.479425538604203, cos φ = 0.877582561890373,
        // tan θ = 0.309336249609623, sec θ = 1.046751601538086.
        let (m, g) = euler_rate_matrix(&Vec3::new(0.5, 0.3, 0.1));
        assert!(!g);
        let want = [
            [1.0, 0.148303698, 0.271468098],
            [0.0, 0.877582562, -0.479425539],
            [0.0, 0.501839450, 0.918610952],
        ];
        for i in 0..3 {
            for j in 0..3 {
                assert!(
                    (m[(i, j)] - want[i][j]).abs() < 1e-8,
                    "({i},{j}) {} vs {}",
                    m[(i, j)],
                    want[i][j]
                );
            }
        }
    }

    #[test]
    fn closed_form_inverse_is_inverse() {
        let a = Vec3::new(-0.7, 1.2, 2.0);
        let (m, _) = euler_rate_matrix(&a);
        let p = m * euler_rate_matrix_inverse(&a);
        assert!((p - Mat3::identity()).norm() < 1e-12);
    }

    #[test]
    fn guard_at_ninety_degrees_is_finite_and_reported() {
        let (m, g) = euler_rate_matrix(&Vec3::new(0.2, core::f64::consts::FRAC_PI_2, 0.0));
        assert!(g);
        assert!(m.iter().all(|v| v.is_finite()));
        assert!(m[(0, 2)].abs() <= 1.0 / COS_PITCH_GUARD + 1.0);
    }

    #[test]
    fn shared_trig_matches_separate_calls_bit_for_bit() {
        for a in [
            Vec3::new(0.5, 0.3, 0.1),
            Vec3::new(-2.0, core::f64::consts::FRAC_PI_2, 1.0),
            Vec3::new(3.0, -1.5, 0.0),
        ] {
            let (m, g, mi) = euler_rate_matrices(&a);
            assert_eq!((m, g), euler_rate_matrix(&a));
            assert_eq!(mi, euler_rate_matrix_inverse(&a));
        }
    }

    #[test]
    fn eq4_skew_is_cross_product() {
        let a = Vec3::new(1.0, -2.0, 3.0);
        let b = Vec3::new(0.5, 4.0, -1.0);
        // a × b = (-2·-1 - 3·4, 3·0.5 - 1·-1, 1·4 - (-2)·0.5) = (-10, 2.5, 5)
        assert_eq!(skew(&a) * b, Vec3::new(-10.0, 2.5, 5.0));
    }
}
