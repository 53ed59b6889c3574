//! Airframe files: a vehicle described in JSON (mass, inertia, rotor layout, spin directions,
//! rotor coefficients and limits, motor time constant, each value with its source), checked,
//! turned into a rotor-level [`PlantParams`], and the figures a user needs to set up a
//! controller ([`AirframeFigures`]). `examples/airframes/` holds the four family airframes;
//! `docs/paper-map.md` ("Airframe files") describes the format.
//!
//! The plant models the X quadrotor of `rotor.rs`, so a file must describe one: four rotors,
//! one per quadrant, diagonal pairs spinning alike, the front-right pair counter-clockwise
//! (PX4 quad-X). Everything else is refused with the JSON path of the field at fault.

use crate::error::ParamError;
use crate::inertia::GRAVITY;
use crate::plant::PlantParams;
use crate::rotor::RotorParams;
use crate::types::Vec3;
use alloc::format;
use alloc::string::{String, ToString};
use alloc::vec::Vec;
use core::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
use serde::{Deserialize, Serialize};

mod ssv;
pub use ssv::PLANT_FIELDS;

/// rad/s per rpm.
pub const RAD_PER_RPM: f64 = PI / 30.0;

/// A value, its unit (None: the field's SI unit) and where it comes from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quantity<T> {
    pub value: T,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    /// Publication, data sheet, measurement or "assumed: why".
    pub source: String,
}

/// The inertia: diagonal and products [J₁₂, J₁₃, J₂₃] (kg·m²).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InertiaQuantity {
    pub value: [f64; 3],
    #[serde(default)]
    pub products: [f64; 3],
    pub source: String,
}

/// Rotor spin seen from above.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Spin {
    Ccw,
    Cw,
}

/// The rotors: layout (arm length and angle, or positions), spins and coefficients.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorsSpec {
    /// l (m), centre to rotor axis; with `arm_angle`. Or give `positions`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arm_length: Option<Quantity<f64>>,
    /// α of the front arms from body x (unit `rad` or `deg`); default π/4.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arm_angle: Option<Quantity<f64>>,
    /// Rotor centres [x, y] (m), body x forward, y right, any order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub positions: Option<Quantity<[[f64; 2]; 4]>>,
    /// Spin of each rotor: in the order of `positions`, or in PX4 quad-X order (front-right,
    /// rear-left, front-left, rear-right) with `arm_length`.
    pub spin: Quantity<[Spin; 4]>,
    /// k_f, Tᵢ = k_f ϖᵢ² (unit `N/(rad/s)^2` or `N/rpm^2`). Or `thrust_to_weight`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thrust_coefficient: Option<Quantity<f64>>,
    /// 4 k_f ϖ_max² / (m g), when k_f itself is not known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thrust_to_weight: Option<Quantity<f64>>,
    /// k_m, Qᵢ = k_m ϖᵢ² (unit `N.m/(rad/s)^2` or `N.m/rpm^2`). Or `moment_constant`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_coefficient: Option<Quantity<f64>>,
    /// k_m/k_f (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub moment_constant: Option<Quantity<f64>>,
    /// ϖ_min (unit `rad/s` or `rpm`).
    pub speed_min: Quantity<f64>,
    /// ϖ_max (unit `rad/s` or `rpm`).
    pub speed_max: Quantity<f64>,
    /// τ_m (unit `s`, or `1/s` for a motor response rate 1/τ_m); 0 = no lag.
    pub motor_time_constant: Quantity<f64>,
}

/// One airframe file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AirframeSpec {
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// m (kg), body plus rotors.
    pub mass: Quantity<f64>,
    pub inertia: InertiaQuantity,
    pub rotors: RotorsSpec,
}

/// A refused airframe: the JSON path of the field and why.
#[derive(Debug, Clone, PartialEq)]
pub struct AirframeError {
    pub path: String,
    pub message: String,
}

impl core::fmt::Display for AirframeError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "field `{}`: {}", self.path, self.message)
    }
}

fn refuse<T>(path: &str, message: impl Into<String>) -> Result<T, AirframeError> {
    Err(AirframeError { path: path.to_string(), message: message.into() })
}

/// Accepted units of a field: (name, conversion to SI), the SI unit first.
type Units = &'static [(&'static str, fn(f64) -> f64)];

/// `q.value` in SI: `units` lists (name, conversion) with the SI unit first.
fn si(q: &Quantity<f64>, path: &str, units: Units) -> Result<f64, AirframeError> {
    if q.source.trim().is_empty() {
        return refuse(&format!("{path}.source"), "every value needs its source");
    }
    if !q.value.is_finite() {
        return refuse(&format!("{path}.value"), format!("{} is not finite", q.value));
    }
    let Some(unit) = q.unit.as_deref() else { return Ok((units[0].1)(q.value)) };
    match units.iter().find(|(n, _)| *n == unit) {
        Some((_, f)) => Ok(f(q.value)),
        None => {
            let names: Vec<&str> = units.iter().map(|(n, _)| *n).collect();
            refuse(
                &format!("{path}.unit"),
                format!("unknown unit `{unit}`; allowed: {}", names.join(", ")),
            )
        }
    }
}

fn positive(v: f64, path: &str, what: &str) -> Result<f64, AirframeError> {
    if v > 0.0 {
        Ok(v)
    } else {
        refuse(&format!("{path}.value"), format!("{what} = {v} must be positive"))
    }
}

const ID: fn(f64) -> f64 = |v| v;
const SPEED: Units = &[("rad/s", ID), ("rpm", |v| v * RAD_PER_RPM)];
const PER_SPEED2: Units = &[("N/(rad/s)^2", ID), ("N/rpm^2", |v| v / (RAD_PER_RPM * RAD_PER_RPM))];
const TORQUE_PER_SPEED2: Units =
    &[("N.m/(rad/s)^2", ID), ("N.m/rpm^2", |v| v / (RAD_PER_RPM * RAD_PER_RPM))];
const TIME: Units = &[("s", ID), ("1/s", |v| 1.0 / v)];
const ANGLE: Units = &[("rad", ID), ("deg", |v| v.to_radians())];
const LENGTH: Units = &[("m", ID)];
const MASS: Units = &[("kg", ID)];
const NONE: Units = &[("", ID)];

/// PX4 quad-X slots: sign of (x, y) and spin of rotors 1–4 (`rotor.rs`).
const SLOTS: [(f64, f64, Spin); 4] =
    [(1.0, 1.0, Spin::Ccw), (-1.0, -1.0, Spin::Ccw), (1.0, -1.0, Spin::Cw), (-1.0, 1.0, Spin::Cw)];

/// The spins in slot order: two of each, diagonals alike, front-right counter-clockwise.
fn check_spins(s: &[Spin; 4]) -> Result<(), AirframeError> {
    let ccw = s.iter().filter(|x| **x == Spin::Ccw).count();
    if ccw == 0 || ccw == 4 {
        return refuse(
            "rotors.spin.value",
            "all four rotors spin the same way: their drag torques never cancel, so the \
             rotors cannot produce a yaw moment at constant thrust",
        );
    }
    if ccw != 2 || s[0] != s[1] || s[2] != s[3] {
        return refuse(
            "rotors.spin.value",
            "an X quadrotor needs diagonal rotors spinning alike (two CCW, two CW); with this \
             pattern yaw is coupled to roll or pitch",
        );
    }
    if s[0] != Spin::Ccw {
        return refuse(
            "rotors.spin.value",
            "the front-right and rear-left rotors spin clockwise: the plant models PX4 quad-X \
             (front-right counter-clockwise); the mirrored pattern is not modelled",
        );
    }
    Ok(())
}

/// What `ftc airframe check` prints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AirframeFigures {
    pub mass: f64,
    /// Diagonal of J* (kg·m²).
    pub inertia: [f64; 3],
    /// Hover speed ϖ_h = √(m g / (4 k_f)) (rad/s).
    pub hover_speed: f64,
    /// T_max/(m g) = 4 k_f ϖ_max² / (m g).
    pub thrust_to_weight: f64,
    /// Largest |Mx|, |My|, |Mz| at hover, each alone (N·m): the moment limits to set.
    pub moment_authority: [f64; 3],
    /// Authority over J*ᵢᵢ (rad/s²).
    pub acceleration_authority: [f64; 3],
    /// 1/τ_m (rad/s); infinite without lag.
    pub motor_bandwidth: f64,
    /// tan 30°/τ_m (rad/s): the loop crossover at which the motor lag costs 30° of phase.
    pub rate_bandwidth: f64,
    /// The PID's K_p cap with its default input stage at a 1 ms sample (rad/s):
    /// [`crate::pid::lag_rate_bandwidth`](τ_m + the stage's delay + h/2); infinite without lag.
    pub pid_rate_cap: f64,
}

impl AirframeSpec {
    /// Parse and check a file's text.
    #[cfg(feature = "std")]
    pub fn from_json(text: &str) -> Result<Self, AirframeError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let a: AirframeSpec = serde_path_to_error::deserialize(de).map_err(|e| AirframeError {
            path: e.path().to_string(),
            message: e.inner().to_string(),
        })?;
        a.rotor_params()?;
        a.figures()?;
        Ok(a)
    }

    /// m (kg).
    pub fn mass(&self) -> Result<f64, AirframeError> {
        positive(si(&self.mass, "mass", MASS)?, "mass", "mass")
    }

    /// Diagonal of J* (kg·m²), checked with the products for positive definiteness.
    pub fn inertia(&self) -> Result<[f64; 3], AirframeError> {
        let q = &self.inertia;
        if q.source.trim().is_empty() {
            return refuse("inertia.source", "every value needs its source");
        }
        for (i, v) in q.value.iter().enumerate() {
            if !(v.is_finite() && *v > 0.0) {
                return refuse(&format!("inertia.value[{i}]"), format!("{v} must be positive"));
            }
        }
        for (i, v) in q.products.iter().enumerate() {
            if !v.is_finite() {
                return refuse(&format!("inertia.products[{i}]"), format!("{v} is not finite"));
            }
        }
        let p = PlantParams {
            inertia: q.value,
            inertia_products: q.products,
            ..PlantParams::default()
        };
        if p.nominal_inertia().cholesky().is_none() {
            return refuse("inertia.products", "J* is not positive definite");
        }
        Ok(q.value)
    }

    /// Lever arm length and angle, and the spins, in the plant's rotor order.
    fn layout(&self) -> Result<(f64, f64), AirframeError> {
        let r = &self.rotors;
        match (&r.arm_length, &r.positions) {
            (Some(_), Some(_)) => {
                refuse("rotors.positions", "give either `arm_length` or `positions`, not both")
            }
            (None, None) => refuse("rotors", "missing `arm_length` or `positions`"),
            (Some(l), None) => {
                let len = positive(si(l, "rotors.arm_length", LENGTH)?, "rotors.arm_length", "l")?;
                let angle = match &r.arm_angle {
                    Some(a) => si(a, "rotors.arm_angle", ANGLE)?,
                    None => FRAC_PI_4,
                };
                if !(angle > 0.0 && angle < FRAC_PI_2) {
                    return refuse(
                        "rotors.arm_angle.value",
                        format!(
                            "{angle} rad: the arms must lie off both body axes, in (0, π/2), \
                             or the rotors give no roll or no pitch moment"
                        ),
                    );
                }
                check_spins(&r.spin.value)?;
                Ok((len, angle))
            }
            (None, Some(p)) => {
                if r.arm_angle.is_some() {
                    return refuse("rotors.arm_angle", "`arm_angle` goes with `arm_length`");
                }
                if p.source.trim().is_empty() {
                    return refuse("rotors.positions.source", "every value needs its source");
                }
                let mut slot_of = [usize::MAX; 4];
                for (i, [x, y]) in p.value.iter().enumerate() {
                    let path = format!("rotors.positions.value[{i}]");
                    if !(x.is_finite() && y.is_finite() && *x != 0.0 && *y != 0.0) {
                        return refuse(
                            &path,
                            format!("[{x}, {y}]: every rotor must lie off both body axes (X)"),
                        );
                    }
                    let k = SLOTS.iter().position(|(sx, sy, _)| sx * x > 0.0 && sy * y > 0.0);
                    let Some(k) = k else { return refuse(&path, "no quadrant") };
                    if slot_of[k] != usize::MAX {
                        return refuse(&path, "two rotors in one quadrant: not an X quadrotor");
                    }
                    slot_of[k] = i;
                }
                let [x0, y0] = p.value[slot_of[0]];
                let (lx, ly) = (x0.abs(), y0.abs());
                for (i, [x, y]) in p.value.iter().enumerate() {
                    let tol = 1e-9 * (lx + ly);
                    if (x.abs() - lx).abs() > tol || (y.abs() - ly).abs() > tol {
                        return refuse(
                            &format!("rotors.positions.value[{i}]"),
                            format!(
                                "[{x}, {y}]: the plant models a symmetric X (every |x| = {lx}, \
                                 every |y| = {ly} m); average unequal arms"
                            ),
                        );
                    }
                }
                let spins = slot_of.map(|i| r.spin.value[i]);
                check_spins(&spins)?;
                Ok((libm::hypot(lx, ly), libm::atan2(ly, lx)))
            }
        }
    }

    /// The healthy rotors as the plant's [`RotorParams`].
    pub fn rotor_params(&self) -> Result<RotorParams, AirframeError> {
        let r = &self.rotors;
        if r.spin.source.trim().is_empty() {
            return refuse("rotors.spin.source", "every value needs its source");
        }
        let (arm_length, arm_angle) = self.layout()?;
        let mass = self.mass()?;
        let speed_min = si(&r.speed_min, "rotors.speed_min", SPEED)?;
        if speed_min < 0.0 {
            return refuse("rotors.speed_min.value", format!("{speed_min} rad/s is negative"));
        }
        let speed_max = si(&r.speed_max, "rotors.speed_max", SPEED)?;
        if speed_max <= speed_min {
            return refuse(
                "rotors.speed_max.value",
                format!("{speed_max} rad/s must exceed speed_min = {speed_min} rad/s"),
            );
        }
        let thrust_coefficient = match (&r.thrust_coefficient, &r.thrust_to_weight) {
            (Some(k), None) => positive(
                si(k, "rotors.thrust_coefficient", PER_SPEED2)?,
                "rotors.thrust_coefficient",
                "k_f",
            )?,
            (None, Some(tw)) => {
                let t = si(tw, "rotors.thrust_to_weight", NONE)?;
                positive(t, "rotors.thrust_to_weight", "thrust-to-weight")?;
                mass * GRAVITY * t / 4.0 / (speed_max * speed_max)
            }
            (Some(_), Some(_)) => {
                return refuse(
                    "rotors.thrust_to_weight",
                    "give either `thrust_coefficient` or `thrust_to_weight`, not both",
                )
            }
            (None, None) => {
                return refuse("rotors", "missing `thrust_coefficient` or `thrust_to_weight`")
            }
        };
        let drag_coefficient = match (&r.drag_coefficient, &r.moment_constant) {
            (Some(k), None) => positive(
                si(k, "rotors.drag_coefficient", TORQUE_PER_SPEED2)?,
                "rotors.drag_coefficient",
                "k_m",
            )?,
            (None, Some(c)) => {
                let c = si(c, "rotors.moment_constant", LENGTH)?;
                thrust_coefficient * positive(c, "rotors.moment_constant", "k_m/k_f")?
            }
            (Some(_), Some(_)) => {
                return refuse(
                    "rotors.moment_constant",
                    "give either `drag_coefficient` or `moment_constant`, not both",
                )
            }
            (None, None) => {
                return refuse("rotors", "missing `drag_coefficient` or `moment_constant`")
            }
        };
        let time_constant = si(&r.motor_time_constant, "rotors.motor_time_constant", TIME)?;
        if !(time_constant >= 0.0 && time_constant.is_finite()) {
            return refuse(
                "rotors.motor_time_constant.value",
                format!("τ_m = {time_constant} s must be finite and ≥ 0"),
            );
        }
        let rotors = RotorParams {
            arm_length,
            arm_angle,
            thrust_coefficient,
            drag_coefficient,
            speed_min,
            speed_max,
            time_constant,
            effectiveness: [1.0; 4],
            effectiveness_time: [0.0; 4],
            stuck_rotor: 0,
            stuck_time: 0.0,
        };
        // The registry's ranges, with the file's paths.
        let p = PlantParams { rotor_level: true, rotors, mass, ..PlantParams::default() };
        p.validate().map_err(|e| registry_error(&e))?;
        Ok(rotors)
    }

    /// A rotor-level plant of this airframe, as `Airframe::plant_params`: its mass, inertia
    /// and rotors, no CoM offset, no disturbance, per-axis limit = the authority, the
    /// paper's initial attitude.
    pub fn plant_params(&self) -> Result<PlantParams, AirframeError> {
        let rotors = self.rotor_params()?;
        let a = self.moment_authority()?;
        Ok(PlantParams {
            rotor_level: true,
            rotors,
            inertia: self.inertia()?,
            inertia_products: self.inertia.products,
            mass: self.mass()?,
            com_offset: [0.0; 3],
            effectiveness: [1.0; 3],
            moment_limit: a,
            disturbance: crate::disturbance::Disturbance {
                scale: 0.0,
                ..crate::disturbance::Disturbance::default()
            },
            ..PlantParams::default()
        })
    }

    /// Largest |Mx|, |My|, |Mz| (N·m), each alone, at hover thrust m g.
    pub fn moment_authority(&self) -> Result<[f64; 3], AirframeError> {
        let a = self.rotor_params()?.moment_authority(self.mass()? * GRAVITY);
        Ok([a[0], a[1], a[2]])
    }

    /// Hover speed, thrust-to-weight, authority and the bandwidth the motors allow; refuses
    /// an airframe that cannot hover.
    pub fn figures(&self) -> Result<AirframeFigures, AirframeError> {
        let r = self.rotor_params()?;
        let mass = self.mass()?;
        let inertia = self.inertia()?;
        let w = mass * GRAVITY;
        let hover_speed = libm::sqrt(w / (4.0 * r.thrust_coefficient));
        let thrust_to_weight = 4.0 * r.thrust_coefficient * r.speed_max * r.speed_max / w;
        if hover_speed >= r.speed_max {
            return refuse(
                "rotors.speed_max.value",
                format!(
                    "thrust-to-weight {thrust_to_weight:.3} ≤ 1: the rotors cannot hover the \
                     vehicle (hover speed {hover_speed:.1} rad/s ≥ speed_max)"
                ),
            );
        }
        if hover_speed <= r.speed_min {
            return refuse(
                "rotors.speed_min.value",
                format!(
                    "hover speed {hover_speed:.1} rad/s ≤ speed_min {} rad/s: the idle thrust \
                     alone lifts the vehicle",
                    r.speed_min
                ),
            );
        }
        let a: Vec3 = r.moment_authority(w);
        let motor_bandwidth =
            if r.time_constant > 0.0 { 1.0 / r.time_constant } else { f64::INFINITY };
        Ok(AirframeFigures {
            mass,
            inertia,
            hover_speed,
            thrust_to_weight,
            moment_authority: [a[0], a[1], a[2]],
            acceleration_authority: [0, 1, 2].map(|i| a[i] / inertia[i]),
            motor_bandwidth,
            rate_bandwidth: libm::tan(PI / 6.0) * motor_bandwidth,
            pid_rate_cap: if r.time_constant > 0.0 {
                let stage = crate::input_stage::InputStageParams::flight_stack().delay();
                crate::pid::lag_rate_bandwidth(r.time_constant + stage + 0.5e-3)
            } else {
                f64::INFINITY
            },
        })
    }
}

/// A registry error of the derived plant, with the file's path for the field.
fn registry_error(e: &ParamError) -> AirframeError {
    let path = match e.name {
        "mass" => "mass.value",
        "rotors.arm_length" => "rotors.arm_length.value",
        "rotors.arm_angle" => "rotors.arm_angle.value",
        "rotors.thrust_coefficient" => "rotors.thrust_coefficient.value",
        "rotors.drag_coefficient" => "rotors.drag_coefficient.value",
        "rotors.speed_min" => "rotors.speed_min.value",
        "rotors.speed_max" => "rotors.speed_max.value",
        "rotors.time_constant" => "rotors.motor_time_constant.value",
        other => other,
    };
    AirframeError { path: path.to_string(), message: e.to_string() }
}
