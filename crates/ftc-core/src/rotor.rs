//! Rotor-level actuators of an X quadrotor: allocation of collective thrust and body
//! moments to rotor speeds, first-order motor lag, per-rotor faults, and the body moments
//! the rotors actually produce. An option of the plant beside the paper's per-axis model
//! of (8)–(9); `docs/paper-map.md` ("Rotor-level actuators") gives the equations.
//!
//! Frame: body x forward, y right, z down (as `EccentricModel::Thrust`). Rotor i sits at
//! (xᵢ, yᵢ, 0) and pushes F = [0, 0, −Tᵢ]; its moment about the centre is
//! r × F = [−yᵢTᵢ, xᵢTᵢ, 0]. Rotors, in PX4/RotorS quad-X order: 1 front-right (+lx, +ly),
//! CCW; 2 rear-left (−lx, −ly), CCW; 3 front-left (+lx, −ly), CW; 4 rear-right (−lx, +ly),
//! CW, with lx = l cos α, ly = l sin α. A CCW rotor's drag torque Qᵢ = c Tᵢ turns the body
//! clockwise seen from above, +z.

use crate::error::{ParamError, Range};
use crate::math::{cos, exp, sin, sqrt};
use crate::types::Vec3;
use serde::{Deserialize, Serialize};

/// Signs of each rotor's thrust in Mx, My, Mz (rotor order as in the module doc).
const SIGN_X: [f64; 4] = [-1.0, 1.0, 1.0, -1.0];
const SIGN_Y: [f64; 4] = [1.0, -1.0, 1.0, -1.0];
const SIGN_Z: [f64; 4] = [1.0, 1.0, -1.0, -1.0];

/// Rotor-level actuator parameters. Defaults: the `lee` airframe (`airframe.rs`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RotorParams {
    /// l (m): distance from the body centre to each rotor axis.
    pub arm_length: f64,
    /// α (rad): angle of the front arms from the body x axis; π/4 is a symmetric X.
    pub arm_angle: f64,
    /// k_f (N/(rad/s)²): rotor thrust Tᵢ = k_f ϖᵢ².
    pub thrust_coefficient: f64,
    /// k_m (N·m/(rad/s)²): rotor drag torque Qᵢ = k_m ϖᵢ².
    pub drag_coefficient: f64,
    /// ϖ_min (rad/s), lower limit of every rotor speed.
    pub speed_min: f64,
    /// ϖ_max (rad/s), upper limit of every rotor speed.
    pub speed_max: f64,
    /// τ_m (s), first-order motor lag ϖ̇ = (ϖ_c − ϖ)/τ_m; 0 = no lag.
    pub time_constant: f64,
    /// Remaining effectiveness eᵢ ∈ [0, 1] of rotor i (thrust and torque) from its onset.
    pub effectiveness: [f64; 4],
    /// Onset of each rotor's loss of effectiveness (s).
    pub effectiveness_time: [f64; 4],
    /// Rotor that sticks at its speed from `stuck_time`: 1–4, or 0 for none.
    pub stuck_rotor: u32,
    /// Onset of the stuck rotor (s).
    pub stuck_time: f64,
}

impl Default for RotorParams {
    fn default() -> Self {
        crate::airframe::Airframe::Lee.rotors()
    }
}

/// Largest speed limit accepted (rad/s).
pub const MAX_SPEED: f64 = 1e5;

impl RotorParams {
    /// Lever arms [lx, ly] (m) of the rotors about the body y and x axes.
    pub fn lever_arms(&self) -> [f64; 2] {
        [self.arm_length * cos(self.arm_angle), self.arm_length * sin(self.arm_angle)]
    }

    /// c = k_m/k_f (m): drag torque per newton of thrust.
    pub fn torque_ratio(&self) -> f64 {
        self.drag_coefficient / self.thrust_coefficient
    }

    /// Collective thrust and body moments [T, Mx, My, Mz] of rotor thrusts Tᵢ:
    /// T = ΣTᵢ, Mx = ly(−T₁+T₂+T₃−T₄), My = lx(T₁−T₂+T₃−T₄), Mz = c(T₁+T₂−T₃−T₄).
    pub fn wrench(&self, thrusts: &[f64; 4]) -> (f64, Vec3) {
        let [lx, ly] = self.lever_arms();
        let c = self.torque_ratio();
        let mut m = [0.0; 3];
        let mut total = 0.0;
        for i in 0..4 {
            total += thrusts[i];
            m[0] += SIGN_X[i] * thrusts[i];
            m[1] += SIGN_Y[i] * thrusts[i];
            m[2] += SIGN_Z[i] * thrusts[i];
        }
        (total, Vec3::new(ly * m[0], lx * m[1], c * m[2]))
    }

    /// Rotor thrusts for collective thrust T and moments M, the inverse of [`Self::wrench`]
    /// (its rows are orthogonal): Tᵢ = T/4 + sₓᵢMx/(4ly) + s_yᵢMy/(4lx) + s_zᵢMz/(4c).
    pub fn allocate(&self, thrust: f64, moments: &Vec3) -> [f64; 4] {
        let [lx, ly] = self.lever_arms();
        let c = self.torque_ratio();
        let (ax, ay, az) =
            (moments[0] / (4.0 * ly), moments[1] / (4.0 * lx), moments[2] / (4.0 * c));
        core::array::from_fn(|i| 0.25 * thrust + SIGN_X[i] * ax + SIGN_Y[i] * ay + SIGN_Z[i] * az)
    }

    /// Commanded rotor speeds ϖ_c,ᵢ = √(max(Tᵢ, 0)/k_f) clipped to [ϖ_min, ϖ_max], and
    /// whether each was clipped.
    pub fn speeds_for(&self, thrusts: &[f64; 4]) -> ([f64; 4], [bool; 4]) {
        let mut clipped = [false; 4];
        let speeds = core::array::from_fn(|i| {
            let w = sqrt(thrusts[i].max(0.0) / self.thrust_coefficient);
            let c = w.clamp(self.speed_min, self.speed_max);
            clipped[i] = c != w;
            c
        });
        (speeds, clipped)
    }

    /// Rotor thrusts eᵢ k_f ϖᵢ² at speeds ϖ with effectiveness e.
    pub fn thrusts(&self, speeds: &[f64; 4], effectiveness: &[f64; 4]) -> [f64; 4] {
        core::array::from_fn(|i| effectiveness[i] * self.thrust_coefficient * speeds[i] * speeds[i])
    }

    /// Largest |Mx|, |My|, |Mz| (each alone) the healthy rotors give at collective thrust T:
    /// 4 l_k min(T_max − T/4, T/4 − T_min) with T_max,min = k_f ϖ²_max,min and l_k = ly, lx, c.
    pub fn moment_authority(&self, thrust: f64) -> Vec3 {
        let [lx, ly] = self.lever_arms();
        let t_hi = self.thrust_coefficient * self.speed_max * self.speed_max;
        let t_lo = self.thrust_coefficient * self.speed_min * self.speed_min;
        let room = (t_hi - 0.25 * thrust).min(0.25 * thrust - t_lo).max(0.0);
        Vec3::new(4.0 * ly * room, 4.0 * lx * room, 4.0 * self.torque_ratio() * room)
    }

    /// The cross-field check; the ranges of every field are entries of
    /// [`crate::registry::PLANT`] (checked by `PlantParams::validate`).
    pub fn validate(&self) -> Result<(), ParamError> {
        if self.speed_max <= self.speed_min {
            return Err(ParamError {
                name: "rotors.speed_max",
                value: self.speed_max,
                allowed: Range { min: self.speed_min, min_inclusive: false, ..Range::POSITIVE },
                reason: "must exceed rotors.speed_min",
            });
        }
        Ok(())
    }
}

/// Exact first-order lag after time s with the command held: ϖ_c + (ϖ₀ − ϖ_c) e^{−s/τ_m};
/// τ_m = 0 reaches ϖ_c at once.
pub fn motor_lag(start: f64, command: f64, s: f64, time_constant: f64) -> f64 {
    if time_constant == 0.0 {
        command
    } else {
        command + (start - command) * exp(-s / time_constant)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    /// A symmetric X with easy numbers: l = √2 (lx = ly = 1), k_f = 1e-6, c = 0.01.
    fn easy() -> RotorParams {
        RotorParams {
            arm_length: core::f64::consts::SQRT_2,
            arm_angle: core::f64::consts::FRAC_PI_4,
            thrust_coefficient: 1e-6,
            drag_coefficient: 1e-8,
            speed_min: 100.0,
            speed_max: 2000.0,
            time_constant: 0.02,
            effectiveness: [1.0; 4],
            effectiveness_time: [0.0; 4],
            stuck_rotor: 0,
            stuck_time: 0.0,
        }
    }

    #[test]
    fn allocation_hand_computed_and_back() {
        let r = easy();
        // T = 8 N, M = [0.4, -0.2, 0.02]: Tᵢ = 2 + sₓ·0.1 + s_y·(−0.05) + s_z·0.5.
        let t = r.allocate(8.0, &Vec3::new(0.4, -0.2, 0.02));
        let want = [
            2.0 - 0.1 - 0.05 + 0.5,
            2.0 + 0.1 + 0.05 + 0.5,
            2.0 + 0.1 - 0.05 - 0.5,
            2.0 - 0.1 + 0.05 - 0.5,
        ];
        for i in 0..4 {
            assert!((t[i] - want[i]).abs() < 1e-12, "rotor {}: {} vs {}", i + 1, t[i], want[i]);
        }
        let (total, m) = r.wrench(&want);
        assert!((total - 8.0).abs() < 1e-12);
        assert!((m - Vec3::new(0.4, -0.2, 0.02)).norm() < 1e-12, "{m}");
    }

    #[test]
    fn unequal_lever_arms_go_to_the_right_axes() {
        // α = atan2(0.21, 0.13): ly = 0.21 carries roll, lx = 0.13 carries pitch.
        let r = RotorParams {
            arm_length: (0.13f64 * 0.13 + 0.21 * 0.21).sqrt(),
            arm_angle: 0.21f64.atan2(0.13),
            ..easy()
        };
        // Rotors 2 and 3 (left side, y < 0) +1 N: Mx = 0.21·2; front rotors 1, 3 +1 N: My = 0.13·2.
        let (_, mx) = r.wrench(&[0.0, 1.0, 1.0, 0.0]);
        let (_, my) = r.wrench(&[1.0, 0.0, 1.0, 0.0]);
        assert!((mx[0] - 0.42).abs() < 1e-12 && mx[1].abs() < 1e-12, "{mx}");
        assert!((my[1] - 0.26).abs() < 1e-12 && my[0].abs() < 1e-12, "{my}");
    }

    #[test]
    fn speed_limits_clip() {
        let r = easy();
        // 1 N → 1000 rad/s inside; 9 N → 3000 clipped to 2000; 0.001 N → 31.6 clipped to 100;
        // a negative thrust asks for 0 speed, clipped to 100.
        let (w, c) = r.speeds_for(&[1.0, 9.0, 0.001, -1.0]);
        assert!((w[0] - 1000.0).abs() < 1e-9);
        assert_eq!([w[1], w[2], w[3]], [2000.0, 100.0, 100.0]);
        assert_eq!(c, [false, true, true, true]);
    }

    #[test]
    fn motor_lag_exact_step() {
        // 1000 → 2000 rad/s over 0.01 s with τ = 0.02: 2000 − 1000 e^{−1/2} = 1393.46934...
        let w = motor_lag(1000.0, 2000.0, 0.01, 0.02);
        assert!((w - 1393.469340287366).abs() < 1e-9, "{w}");
        assert_eq!(motor_lag(1000.0, 2000.0, 0.01, 0.0), 2000.0);
    }

    #[test]
    fn authority_at_hover_hand_computed() {
        let r = easy();
        // T = 8: T/4 = 2, T_max = 4, T_min = 0.01 → room = min(2, 1.99) = 1.99.
        let a = r.moment_authority(8.0);
        assert!((a - Vec3::new(4.0 * 1.99, 4.0 * 1.99, 4.0 * 0.01 * 1.99)).norm() < 1e-12, "{a}");
        // Allocating the authority puts one rotor pair exactly on T_min.
        let t = r.allocate(8.0, &Vec3::new(a[0], 0.0, 0.0));
        assert!((t[0] - 0.01).abs() < 1e-12 && (t[1] - 3.99).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_rotor_parameters() {
        // Ranges come from the registry through PlantParams; the cross-field check is here.
        let e = RotorParams { speed_max: 50.0, ..easy() }.validate().unwrap_err();
        assert_eq!(e.name, "rotors.speed_max");
        let plant = |rotors| crate::PlantParams { rotors, ..Default::default() }.validate();
        let e = plant(RotorParams { stuck_rotor: 5, ..easy() }).unwrap_err();
        assert_eq!(e.name, "rotors.stuck_rotor");
        let mut p = easy();
        p.effectiveness[2] = f64::NAN;
        assert_eq!(plant(p).unwrap_err().name, "rotors.effectiveness[2]");
    }
}
