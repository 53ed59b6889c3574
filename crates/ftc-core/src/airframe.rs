//! Four published quadrotor airframes for the rotor-level plant, from 27 g to 4.34 kg.
//! Every value is cited at its airframe; `docs/paper-map.md` ("Airframes") tabulates them.
//! Each is flown as the X quadrotor of `rotor.rs`; mass is body plus rotors.

use crate::disturbance::Disturbance;
use crate::inertia::GRAVITY;
use crate::plant::PlantParams;
use crate::rotor::RotorParams;
use crate::types::Vec3;
use core::f64::consts::FRAC_PI_4;
use serde::{Deserialize, Serialize};

/// rad/s per rpm, to convert coefficients published per rpm².
const RAD_PER_RPM: f64 = core::f64::consts::PI / 30.0;

/// A published airframe; the serde name is its id.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Airframe {
    /// Bitcraze Crazyflie 2.0, 27 g. The CrazyS model file `crazyflie2.xacro`
    /// (G. Silano, E. Aucone, L. Iannelli, "CrazyS: a software-in-the-loop platform for the
    /// Crazyflie 2.0 nano-quadcopter", MED 2018), whose rotor values come from J. Förster,
    /// "System identification of the Crazyflie 2.0 nano quadrocopter", ETH Zürich, 2015:
    /// body 25 g + 4 × 0.5 g rotors, J = diag(1.657171, 1.657171, 2.9261652)·10⁻⁵ kg·m²,
    /// arm 0.046 m at 45°, k_f = 1.28192·10⁻⁸ N/(rad/s)², moment constant
    /// k_m/k_f = 5.964552·10⁻³ m, time constant (up) 0.0125 s, ϖ_max = 2618 rad/s.
    Crazyflie,
    /// AscTec Hummingbird, 0.5 kg. N. Michael, D. Mellinger, Q. Lindsey, V. Kumar, "The GRASP
    /// multiple micro-UAV testbed", IEEE Robotics & Automation Magazine 17(3), 2010:
    /// m = 0.5 kg, L = 0.175 m, k_F = 6.11·10⁻⁸ N/rpm², k_M = 1.5·10⁻⁹ N·m/rpm², motor
    /// response k_m = 20 s⁻¹, rotor speeds 1200–7800 rpm. J = diag(2.32, 2.32, 4.00)·10⁻³
    /// kg·m² as quoted with these values in public course models of the same vehicle (not
    /// checked against the article here). The vehicle flies "+"; modelled as an X of arm L.
    Small,
    /// 3DR Iris, 1.52 kg. The RotorS model file `iris.xacro` (F. Furrer, M. Burri,
    /// M. Achtelik, R. Siegwart, "RotorS — a modular Gazebo MAV simulator framework", Robot
    /// Operating System (ROS), Springer, 2016): body 1.5 kg + 4 × 5 g rotors,
    /// J = diag(0.0347563, 0.0458929, 0.0977) kg·m², rotors at x = ±0.13 m,
    /// y = ±0.22 m (front) and ±0.20 m (rear), modelled with ly = 0.21 m (the mean);
    /// k_f = 8.54858·10⁻⁶ N/(rad/s)², moment constant 0.016 m, time constant (up)
    /// 0.0125 s, ϖ_max = 838 rad/s.
    Iris,
    /// The paper's vehicle: T. Lee, M. Leok, N. H. McClamroch, "Geometric tracking control of a
    /// quadrotor UAV on SE(3)", IEEE CDC 2010: m = 4.34 kg, J = diag(0.0820, 0.0845, 0.1377)
    /// kg·m², d = 0.315 m, c_τf = 8.004·10⁻⁴ m. Lee et al. give rotor forces, not rotor
    /// data; assumed here: thrust-to-weight 2 (k_f ϖ²_max = m g/2 per rotor) at
    /// ϖ_max = 1000 rad/s (the speed scale itself is immaterial: only k_f ϖ² enters),
    /// ϖ_min = 0, τ_m = 0.05 s (the Hummingbird's). Flown "+" in the article; an X here.
    Lee,
}

impl Airframe {
    pub const ALL: [Airframe; 4] =
        [Airframe::Crazyflie, Airframe::Small, Airframe::Iris, Airframe::Lee];

    /// The id used in scenario names and JSON.
    pub fn id(&self) -> &'static str {
        match self {
            Airframe::Crazyflie => "crazyflie",
            Airframe::Small => "small",
            Airframe::Iris => "iris",
            Airframe::Lee => "lee",
        }
    }

    pub fn from_id(id: &str) -> Option<Airframe> {
        Airframe::ALL.into_iter().find(|a| a.id() == id)
    }

    /// One line naming the source of the values.
    pub fn source(&self) -> &'static str {
        match self {
            Airframe::Crazyflie => "CrazyS crazyflie2.xacro (Silano et al. 2018; Förster 2015)",
            Airframe::Small => "AscTec Hummingbird (Michael, Mellinger, Lindsey, Kumar 2010)",
            Airframe::Iris => "RotorS iris.xacro (Furrer et al. 2016)",
            Airframe::Lee => "Lee, Leok, McClamroch 2010; rotor data assumed",
        }
    }

    /// m (kg).
    pub fn mass(&self) -> f64 {
        match self {
            Airframe::Crazyflie => 0.025 + 4.0 * 0.0005,
            Airframe::Small => 0.5,
            Airframe::Iris => 1.5 + 4.0 * 0.005,
            Airframe::Lee => 4.34,
        }
    }

    /// Diagonal of J* (kg·m²).
    pub fn inertia(&self) -> [f64; 3] {
        match self {
            Airframe::Crazyflie => [1.657171e-5, 1.657171e-5, 2.9261652e-5],
            Airframe::Small => [2.32e-3, 2.32e-3, 4.00e-3],
            Airframe::Iris => [0.0347563, 0.0458929, 0.0977],
            Airframe::Lee => [0.0820, 0.0845, 0.1377],
        }
    }

    /// Rotor data, healthy (no fault scheduled).
    pub fn rotors(&self) -> RotorParams {
        let healthy = RotorParams {
            arm_length: 1.0,
            arm_angle: FRAC_PI_4,
            thrust_coefficient: 1.0,
            drag_coefficient: 1.0,
            speed_min: 0.0,
            speed_max: 1.0,
            time_constant: 0.0,
            effectiveness: [1.0; 4],
            effectiveness_time: [0.0; 4],
            stuck_rotor: 0,
            stuck_time: 0.0,
        };
        match self {
            Airframe::Crazyflie => RotorParams {
                arm_length: 0.046,
                thrust_coefficient: 1.28192e-8,
                drag_coefficient: 1.28192e-8 * 5.964552e-3,
                speed_max: 2618.0,
                time_constant: 0.0125,
                ..healthy
            },
            Airframe::Small => RotorParams {
                arm_length: 0.175,
                thrust_coefficient: 6.11e-8 / (RAD_PER_RPM * RAD_PER_RPM),
                drag_coefficient: 1.5e-9 / (RAD_PER_RPM * RAD_PER_RPM),
                speed_min: 1200.0 * RAD_PER_RPM,
                speed_max: 7800.0 * RAD_PER_RPM,
                time_constant: 1.0 / 20.0,
                ..healthy
            },
            Airframe::Iris => RotorParams {
                arm_length: libm::hypot(0.13, 0.21),
                arm_angle: libm::atan2(0.21, 0.13),
                thrust_coefficient: 8.54858e-6,
                drag_coefficient: 8.54858e-6 * 0.016,
                speed_max: 838.0,
                time_constant: 0.0125,
                ..healthy
            },
            Airframe::Lee => {
                let w_max = 1000.0;
                let k_f = 4.34 * GRAVITY / 2.0 / (w_max * w_max);
                RotorParams {
                    arm_length: 0.315,
                    thrust_coefficient: k_f,
                    drag_coefficient: k_f * 8.004e-4,
                    speed_max: w_max,
                    time_constant: 0.05,
                    ..healthy
                }
            }
        }
    }

    /// Hover thrust m g (N).
    pub fn hover_thrust(&self) -> f64 {
        self.mass() * GRAVITY
    }

    /// Largest |Mx|, |My|, |Mz| (N·m), each alone, at hover thrust: the limits the
    /// controller presets use.
    pub fn moment_authority(&self) -> Vec3 {
        self.rotors().moment_authority(self.hover_thrust())
    }

    /// A rotor-level plant of this airframe: its mass, inertia and rotors, no CoM offset,
    /// no disturbance (scenarios scale their own), per-axis limit = the authority (unused in
    /// rotor-level mode, kept consistent for a switch back), the paper's initial attitude.
    pub fn plant_params(&self) -> PlantParams {
        let a = self.moment_authority();
        PlantParams {
            rotor_level: true,
            rotors: self.rotors(),
            inertia: self.inertia(),
            mass: self.mass(),
            com_offset: [0.0; 3],
            effectiveness: [1.0; 3],
            moment_limit: [a[0], a[1], a[2]],
            disturbance: Disturbance { scale: 0.0, ..Disturbance::default() },
            ..PlantParams::default()
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn every_airframe_validates_and_hovers_inside_its_speed_limits() {
        for a in Airframe::ALL {
            let p = a.plant_params();
            p.validate().unwrap_or_else(|e| panic!("{}: {e}", a.id()));
            let r = a.rotors();
            let (w, clipped) = r.speeds_for(&r.allocate(a.hover_thrust(), &Vec3::zeros()));
            assert_eq!(clipped, [false; 4], "{} hovers at {:?}", a.id(), w);
            assert_eq!(Airframe::from_id(a.id()), Some(a));
        }
    }

    #[test]
    fn hummingbird_units_converted_from_rpm() {
        // 6.11e-8 N/rpm² · (30/π)² = 5.5717e-6 N/(rad/s)²; 7800 rpm = 816.81 rad/s.
        let r = Airframe::Small.rotors();
        assert!((r.thrust_coefficient - 5.571_7e-6).abs() < 1e-10, "{}", r.thrust_coefficient);
        assert!((r.speed_max - 816.814).abs() < 1e-3);
        // Hover: m g / 4 = 1.22583 N per rotor → √(1.22583/5.5717e-6) = 469.05 rad/s.
        let (w, _) = r.speeds_for(&r.allocate(Airframe::Small.hover_thrust(), &Vec3::zeros()));
        assert!((w[0] - 469.05).abs() < 0.05, "{}", w[0]);
    }

    #[test]
    fn crazyflie_authority_hand_computed() {
        // T_max = 1.28192e-8 · 2618² = 0.087862 N; hover T/4 = 0.027 · 9.80665 / 4 = 0.066195 N;
        // room = 0.021667 N (T_min = 0); Mx = 4 · 0.046 sin 45° · room = 2.8190e-3 N·m.
        let a = Airframe::Crazyflie.moment_authority();
        assert!((a[0] - 2.8190e-3).abs() < 1e-6, "{a}");
        assert!((a[0] - a[1]).abs() < 1e-15, "symmetric X: {a}");
        assert!((a[2] - 4.0 * 5.964552e-3 * 0.021667).abs() < 1e-7, "{a}");
    }
}
