//! Inertia uncertainty from a centre-of-mass shift, eqs. (5)–(7), and the
//! linear-in-parameters operator L(x) behind the regressor (36).

use crate::error::{ParamError, Range};
use crate::kinematics::skew;
use crate::types::{Mat3, Vec3};
use nalgebra::SMatrix;

/// Regressor type 𝔖 ∈ R^{3×6}, eq. (36).
pub type Regressor = SMatrix<f64, 3, 6>;

/// J* from its diagonal [J₁, J₂, J₃] and products [J₁₂, J₁₃, J₂₃] (kg·m²), symmetric.
pub fn inertia_matrix(diagonal: [f64; 3], products: [f64; 3]) -> Mat3 {
    let [a, b, c] = diagonal;
    let [xy, xz, yz] = products;
    Mat3::new(a, xy, xz, xy, b, yz, xz, yz, c)
}

/// Refuses a J* that is not symmetric positive definite (Assumption 2 needs it invertible;
/// every law inverts it), naming the `inertia` parameter.
pub fn check_positive_definite(j: &Mat3) -> Result<(), ParamError> {
    if j.cholesky().is_none() {
        return Err(ParamError {
            name: "inertia",
            value: j.determinant(),
            allowed: Range::POSITIVE,
            reason: "J* must be symmetric positive definite (value shown: det J*)",
        });
    }
    Ok(())
}

/// ΔJ of eqs. (5)–(6), the parallel-axis terms for a CoM offset ρ̄ = [Δx, Δy, Δz] (m)
/// and mass m (kg): ΔJ = m(‖ρ̄‖²I − ρ̄ρ̄ᵀ), so the off-diagonal entries are −J_xy, −J_xz, −J_yz
/// with J_xy = mΔxΔy etc.
pub fn inertia_shift(mass: f64, offset: &Vec3) -> Mat3 {
    let (dx, dy, dz) = (offset[0], offset[1], offset[2]);
    let jxy = mass * dx * dy;
    let jxz = mass * dx * dz;
    let jyz = mass * dy * dz;
    Mat3::new(
        mass * (dy * dy + dz * dz),
        -jxy,
        -jxz, //
        -jxy,
        mass * (dx * dx + dz * dz),
        -jyz, //
        -jxz,
        -jyz,
        mass * (dx * dx + dy * dy),
    )
}

/// How the eccentric moment Λ is modelled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EccentricModel {
    /// Eq. (7) as printed: Λ = v^× ρ̄ (applied control moment × offset). Units are N·m²; kept
    /// because it is the paper's model.
    #[default]
    AsPrinted,
    /// Physical reading: thrust F = [0, 0, −m g] (body z down) acts at the geometric centre,
    /// a lever arm −ρ̄ from the CoM, so Λ = (−ρ̄) × F = ρ̄ × [0, 0, m g].
    Thrust,
    /// No eccentric moment (ablation).
    None,
}

/// Standard gravity (m/s²) for the thrust reading of Λ.
pub const GRAVITY: f64 = 9.80665;

/// Λ of eq. (7) under the chosen model. `applied` is v of eq. (8).
pub fn eccentric_moment(model: EccentricModel, applied: &Vec3, offset: &Vec3, mass: f64) -> Vec3 {
    match model {
        EccentricModel::AsPrinted => skew(applied) * offset,
        EccentricModel::Thrust => offset.cross(&Vec3::new(0.0, 0.0, mass * GRAVITY)),
        EccentricModel::None => Vec3::zeros(),
    }
}

/// L(x) with J x = L(x) θ for θ = [J11, J12, J13, J22, J23, J33] (the note to eq. (36)).
pub fn inertia_operator(x: &Vec3) -> Regressor {
    Regressor::new(
        x[0], x[1], x[2], 0.0, 0.0, 0.0, //
        0.0, x[0], 0.0, x[1], x[2], 0.0, //
        0.0, 0.0, x[0], 0.0, x[1], x[2],
    )
}

/// θ = [J11, J12, J13, J22, J23, J33] of a symmetric J.
pub fn inertia_parameters(j: &Mat3) -> nalgebra::SVector<f64, 6> {
    nalgebra::SVector::<f64, 6>::from([
        j[(0, 0)],
        j[(0, 1)],
        j[(0, 2)],
        j[(1, 1)],
        j[(1, 2)],
        j[(2, 2)],
    ])
}

/// 𝔖 = −ω^× L(ω) − L(ω̇c), eq. (36), so that −ω^×Jω − Jω̇c = 𝔖 θ.
pub fn regressor(omega: &Vec3, omega_c_dot: &Vec3) -> Regressor {
    -(skew(omega) * inertia_operator(omega)) - inertia_operator(omega_c_dot)
}

/// ‖𝔖‖∞, the maximum absolute row sum, used in ϑ of (41).
pub fn regressor_inf_norm(s: &Regressor) -> f64 {
    let mut best = 0.0_f64;
    for i in 0..3 {
        let mut row = 0.0;
        for j in 0..6 {
            row += crate::math::abs(s[(i, j)]);
        }
        if row > best {
            best = row;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertia_matrix_places_products_symmetrically() {
        let j = inertia_matrix([1.0, 2.0, 3.0], [0.1, 0.2, 0.3]);
        // Row-major [J₁ J₁₂ J₁₃; J₁₂ J₂ J₂₃; J₁₃ J₂₃ J₃].
        let want = [[1.0, 0.1, 0.2], [0.1, 2.0, 0.3], [0.2, 0.3, 3.0]];
        for (i, row) in want.iter().enumerate() {
            for (k, v) in row.iter().enumerate() {
                assert_eq!(j[(i, k)], *v, "entry ({i}, {k})");
            }
        }
    }

    #[test]
    fn an_indefinite_inertia_is_refused_by_name() {
        assert!(check_positive_definite(&inertia_matrix([1.0, 1.0, 1.0], [0.0; 3])).is_ok());
        // Positive diagonal, but J₁₂ = 2 > √(J₁J₂): det of the leading 2×2 block is −3.
        let e = check_positive_definite(&inertia_matrix([1.0, 1.0, 1.0], [2.0, 0.0, 0.0]));
        assert_eq!(e.map_err(|e| e.name), Err("inertia"));
    }

    #[test]
    fn eq6_hand_computed() {
        // m = 2, ρ = (0.1, -0.2, 0.3): ‖ρ‖² = 0.14.
        let dj = inertia_shift(2.0, &Vec3::new(0.1, -0.2, 0.3));
        let want = Mat3::new(
            2.0 * (0.04 + 0.09),
            2.0 * 0.02,
            -2.0 * 0.03, //
            2.0 * 0.02,
            2.0 * (0.01 + 0.09),
            2.0 * 0.06, //
            -2.0 * 0.03,
            2.0 * 0.06,
            2.0 * (0.01 + 0.04),
        );
        assert!((dj - want).norm() < 1e-15, "{dj}");
        // Paper case 1, Δx = -4 cm, m = 4.34 kg: ΔJyy = ΔJzz = 4.34·0.0016 = 0.006944.
        let dj = inertia_shift(4.34, &Vec3::new(-0.04, 0.0, 0.0));
        assert!((dj[(1, 1)] - 0.006944).abs() < 1e-12 && dj[(0, 0)] == 0.0);
    }

    #[test]
    fn eq7_as_printed_and_thrust() {
        let v = Vec3::new(1.0, 2.0, 3.0);
        let rho = Vec3::new(0.04, 0.0, 0.0);
        // v × ρ = (2·0 − 3·0, 3·0.04 − 1·0, 1·0 − 2·0.04) = (0, 0.12, −0.08)
        let l = eccentric_moment(EccentricModel::AsPrinted, &v, &rho, 1.0);
        assert!((l - Vec3::new(0.0, 0.12, -0.08)).norm() < 1e-15);
        // Nose-heavy (+x) under hover thrust pitches nose down: My = −Δx m g.
        let l = eccentric_moment(EccentricModel::Thrust, &v, &rho, 4.34);
        assert!((l - Vec3::new(0.0, -0.04 * 4.34 * GRAVITY, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn eq36_operator_reproduces_j_times_x() {
        let j = Mat3::new(0.08, 0.001, -0.002, 0.001, 0.09, 0.003, -0.002, 0.003, 0.14);
        let x = Vec3::new(0.3, -1.1, 2.0);
        let th = inertia_parameters(&j);
        assert!((inertia_operator(&x) * th - j * x).norm() < 1e-15);
        let w = Vec3::new(0.5, -0.25, 1.5);
        let wcd = Vec3::new(-2.0, 1.0, 0.5);
        let lhs = regressor(&w, &wcd) * th;
        let rhs = -(skew(&w) * (j * w)) - j * wcd;
        assert!((lhs - rhs).norm() < 1e-14);
    }

    #[test]
    fn eq36_hand_computed_entry() {
        // ω = (1, 2, 3), ω̇c = 0: row 0 of −ω^× L(ω) is −(−r·L₁ + q·L₂)(row) …
        // For θ = e1 (J11 only): 𝔖 e1 = −ω^× (x1 e1) = −(0, r·x1, −q·x1) = (0, −3, 2).
        let s = regressor(&Vec3::new(1.0, 2.0, 3.0), &Vec3::zeros());
        assert_eq!(s.column(0).into_owned(), Vec3::new(0.0, -3.0, 2.0));
        assert_eq!(regressor_inf_norm(&Regressor::from_element(-0.5)), 3.0);
    }
}
