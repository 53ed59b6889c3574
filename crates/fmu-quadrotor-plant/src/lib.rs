//! `QuadrotorPlant.fmu`: value references → [`ftc_core::Plant`] fields. No formula lives here.
//!
//! `fmi2DoStep(t, h)` sets the plant clock to the communication point t and integrates
//! over [t, t + h] with the commanded moments Mx My Mz held (zero-order hold), RK4 with
//! `substeps` substeps; fault, offset and stuck onsets inside a step split it there.
//! With `rotor_level` the moments go through the rotors of `ftc_core::rotor` (allocation,
//! speed limits, motor lag, per-rotor faults) with the collective `thrust` input.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]
// Variable tables index per-axis name arrays and fields together; indices read best.
#![allow(clippy::needless_range_loop, clippy::too_many_arguments, clippy::type_complexity)]

use fmu_glue::{params_from, Model, ModelError, StateReader, StateWriter, Var};
use ftc_core::inertia::GRAVITY;
use ftc_core::registry;
use ftc_core::{Plant, PlantParams, Vec3};

pub struct QuadrotorPlant {
    pub params: PlantParams,
    /// Commanded moments Mx, My, Mz (N·m).
    pub command: [f64; 3],
    /// Collective thrust input (N); `None` until set = hover m g of the current `mass`.
    pub thrust: Option<f64>,
    pub plant: Plant,
}

/// Parameters the rotor-level outputs' initial values depend on.
const ROTOR_DEPS: [&str; 17] = [
    "rotor_level",
    "mass",
    "arm_length",
    "arm_angle",
    "thrust_coefficient",
    "drag_coefficient",
    "rotor_speed_min",
    "rotor_speed_max",
    "rotor_effectiveness_1",
    "rotor_effectiveness_2",
    "rotor_effectiveness_3",
    "rotor_effectiveness_4",
    "rotor_fault_time_1",
    "rotor_fault_time_2",
    "rotor_fault_time_3",
    "rotor_fault_time_4",
    "stuck_rotor",
];

const AX: [&str; 3] = ["x", "y", "z"];
const ANG: [&str; 3] = ["roll", "pitch", "yaw"];
const RATE: [&str; 3] = ["p", "q", "r"];

type M = QuadrotorPlant;

impl Model for QuadrotorPlant {
    const MODEL_NAME: &'static str = "QuadrotorPlant";
    const DESCRIPTION: &'static str = "Quadrotor attitude dynamics with CoM-offset inertia \
        uncertainty, eccentric moment, actuator faults, saturation and disturbances, Yang et al., \
        Drones 2023, 7, 107, eqs. (1)-(9)";

    fn new() -> Result<Self, String> {
        let params = PlantParams::default();
        Ok(QuadrotorPlant {
            params,
            command: [0.0; 3],
            thrust: None,
            plant: Plant::new(params).map_err(|e| e.to_string())?,
        })
    }

    fn variables() -> Vec<Var<M>> {
        let mut v: Vec<Var<M>> = Vec::new();
        for i in 0..3 {
            v.push(Var::input(
                &format!("M{}", AX[i]),
                "N.m",
                &format!("Commanded body moment τ{} (held over the step), eq. (8)", i + 1),
                (
                    Box::new(move |m: &M| m.command[i]),
                    Box::new(move |m: &mut M, x| m.command[i] = x),
                ),
            ));
        }
        v.push(Var::input(
            "thrust",
            "N",
            "Collective thrust T (held over the step), rotor-level mode only. Until set: hover \
             m·g of the current mass (the start value is m·g for the default mass).",
            (
                Box::new(|m: &M| m.thrust.unwrap_or(m.params.mass * GRAVITY)),
                Box::new(|m: &mut M, x| m.thrust = Some(x)),
            ),
        ));
        let init_att = ["initial_roll", "initial_pitch", "initial_yaw"];
        let init_rate = ["initial_p", "initial_q", "initial_r"];
        for i in 0..3 {
            v.push(
                Var::output(
                    ANG[i],
                    "rad",
                    &format!("Euler angle γ{} ({}), eq. (1)", i + 1, ANG[i]),
                    Box::new(move |m: &M| m.plant.output().attitude[i]),
                )
                .depends_on(&[init_att[i]]),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    RATE[i],
                    "rad/s",
                    &format!("Body rate ω{} ({}), eq. (3)", i + 1, RATE[i]),
                    Box::new(move |m: &M| m.plant.output().rates[i]),
                )
                .depends_on(&[init_rate[i]]),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("M{}_applied", AX[i]),
                    "N.m",
                    &format!(
                        "Applied moment v{} = l{}·sat(τ{}) + ū{} during the last step, eq. (8)",
                        i + 1,
                        i + 1,
                        i + 1,
                        i + 1
                    ),
                    Box::new(move |m: &M| m.plant.output().applied[i]),
                )
                .depends_on(
                    &[format!("stuck_moment_{}", AX[i]), "stuck_time".to_string()]
                        .into_iter()
                        .chain(ROTOR_DEPS.iter().map(|s| s.to_string()))
                        .collect::<Vec<_>>(),
                ),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("eccentric_{}", AX[i]),
                    "N.m",
                    &format!("Eccentric moment Λ{} during the last step, eq. (7)", i + 1),
                    Box::new(move |m: &M| m.plant.output().eccentric[i]),
                )
                .depends_on(&[] as &[&str]),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output(
                    &format!("disturbance_{}", AX[i]),
                    "N.m",
                    &format!("External disturbance d{} at the end of the step, eq. (3)", i + 1),
                    Box::new(move |m: &M| m.plant.output().disturbance[i]),
                )
                .depends_on(&[
                    format!("disturbance_amplitude_{}", AX[i]),
                    format!("disturbance_frequency_{}", AX[i]),
                    format!("disturbance_phase_{}", AX[i]),
                    "disturbance_scale".to_string(),
                ]),
            );
        }
        let inertia_deps = [
            "inertia_xx",
            "inertia_yy",
            "inertia_zz",
            "inertia_xy",
            "inertia_xz",
            "inertia_yz",
            "mass",
            "com_offset_x",
            "com_offset_y",
            "com_offset_z",
            "com_offset_time",
        ];
        for (name, (a, b)) in ["J_xx", "J_yy", "J_zz", "J_xy", "J_xz", "J_yz"].iter().zip([
            (0, 0),
            (1, 1),
            (2, 2),
            (0, 1),
            (0, 2),
            (1, 2),
        ]) {
            v.push(
                Var::output(
                    name,
                    "kg.m2",
                    &format!(
                        "Effective inertia (J* + ΔJ)[{},{}] in force, eqs. (3), (5)-(6)",
                        a + 1,
                        b + 1
                    ),
                    Box::new(move |m: &M| m.plant.output().inertia[(a, b)]),
                )
                .depends_on(&inertia_deps),
            );
        }
        for i in 0..3 {
            v.push(
                Var::output_bool(
                    &format!("saturated_{}", AX[i]),
                    &format!(
                        "|τ{}| exceeded its limit u_max,{} in the last step, eq. (9)",
                        i + 1,
                        i + 1
                    ),
                    Box::new(move |m: &M| m.plant.output().saturated[i]),
                )
                .depends_on(&[] as &[&str]),
            );
        }
        for i in 0..4 {
            v.push(
                Var::output(
                    &format!("rotor_speed_{}", i + 1),
                    "rad/s",
                    &format!(
                        "Rotor {} speed at the end of the step (rotor-level mode; 0 otherwise)",
                        i + 1
                    ),
                    Box::new(move |m: &M| m.plant.output().rotor_speed[i]),
                )
                .depends_on(&ROTOR_DEPS),
            );
        }
        for i in 0..4 {
            v.push(
                Var::output(
                    &format!("rotor_thrust_{}", i + 1),
                    "N",
                    &format!(
                        "Rotor {} thrust e·k_f·ϖ² at the end of the step (rotor-level mode; \
                         0 otherwise)",
                        i + 1
                    ),
                    Box::new(move |m: &M| m.plant.output().rotor_thrust[i]),
                )
                .depends_on(&ROTOR_DEPS),
            );
        }
        for i in 0..4 {
            v.push(
                Var::output_bool(
                    &format!("rotor_clipped_{}", i + 1),
                    &format!(
                        "Rotor {} speed command was clipped to its limits in the last step",
                        i + 1
                    ),
                    Box::new(move |m: &M| m.plant.output().rotor_clipped[i]),
                )
                .depends_on(&[] as &[&str]),
            );
        }
        v.push(
            Var::output(
                "thrust_applied",
                "N",
                "Collective thrust ΣTᵢ of the rotors at the end of the step (rotor-level mode; \
                 0 otherwise)",
                Box::new(|m: &M| m.plant.output().thrust),
            )
            .depends_on(&ROTOR_DEPS),
        );
        v.push(
            Var::output_bool(
                "kinematics_guard",
                "The θ = ±90° guard of eq. (2) is active",
                Box::new(|m: &M| m.plant.output().kinematics_guard),
            )
            .depends_on(&init_att),
        );
        // ---- parameters
        v.extend(params_from(&registry::PLANT, |m: &M| &m.params, |m: &mut M| &mut m.params));
        v
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.plant = Plant::new(self.params)?;
        self.plant.set_time(start_time);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        // The per-axis model has no thrust: the input is read in rotor-level mode only, so a
        // master that leaves it unconnected (or writes noise into it) changes nothing there.
        if self.params.rotor_level {
            self.plant.set_thrust(self.thrust).map_err(|e| e.to_string())?;
        }
        self.plant.set_time(t);
        let out = self.plant.step(h, &Vec3::from(self.command)).map_err(|e| e.to_string())?;
        if out.attitude.iter().chain(out.rates.iter()).all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(format!("plant state is not finite at t = {}", t + h).into())
        }
    }

    fn save_state(&self, w: &mut StateWriter) {
        w.save(|w| self.plant.save_state(w));
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String> {
        self.plant.load_state(r)
    }

    fn documentation() -> String {
        "<h2>Stepping</h2><p><code>fmi2DoStep(t, h)</code> sets the plant clock to t and \
         integrates over [t, t + h] with the commanded moments Mx My Mz held (zero-order hold): \
         classic RK4 with <code>substeps</code> equal substeps; a fault, CoM-offset or stuck onset \
         inside the step splits it at the onset. Outputs after the step are the state at t + h, \
         the applied moment and eccentric moment during the step, the disturbance at t + h and the \
         effective inertia in force. Variable communication steps are allowed. A non-finite state \
         ends the step with fmi2Error.</p>\
         <h2>Rotor-level actuators</h2><p>With <code>rotor_level</code> = true the commanded \
         moments and the collective <code>thrust</code> input are allocated to four rotor \
         speeds of an X quadrotor (rotors 1 front-right CCW, 2 rear-left CCW, 3 front-left CW, \
         4 rear-right CW; body x forward, y right, z down), clipped to [rotor_speed_min, \
         rotor_speed_max]; each rotor follows an exact first-order lag (motor_time_constant) \
         towards its command; rotor i keeps rotor_effectiveness_i of its thrust and torque from \
         rotor_fault_time_i, and stuck_rotor keeps its speed from stuck_rotor_time. The applied \
         moments are those of the actual rotor thrusts and drag torques, evaluated at every RK4 \
         stage. The rotors start at the hover trim for m·g; until the master sets \
         <code>thrust</code> it is m·g of the current mass. The per-axis effectiveness, stuck \
         moment and moment limit are not used in this mode. Defaults: the paper's 4.34 kg \
         vehicle (see docs/paper-map.md).</p>\
         <p>The defaults reproduce the paper's Section 6 scenario, Case 1 with Δx = -4 cm at \
         10 s; set <code>com_offset_x</code> for the other offsets.</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::QuadrotorPlant);
fmu_glue::export_fmi3!(crate::QuadrotorPlant);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn table_consistent_and_every_parameter_from_the_registry() {
        fmu_glue::xml::check_table::<QuadrotorPlant>().unwrap();
        let vars = QuadrotorPlant::variables();
        for e in &registry::PLANT {
            for (flat, core) in e.spec.flat.iter().zip(e.spec.elements) {
                let v = vars.iter().find(|v| v.name == *flat).unwrap();
                assert_eq!(v.core_name.as_deref(), Some(*core));
                if let fmu_glue::Kind::Real { range, unit, .. } = &v.kind {
                    assert_eq!((*range, *unit), (Some(e.spec.range), e.spec.unit), "{flat}");
                }
            }
        }
    }

    #[test]
    fn checked_in_model_description_has_not_drifted() {
        if let Err(e) = fmu_glue::xml::check_no_drift::<QuadrotorPlant>(env!("CARGO_MANIFEST_DIR"))
        {
            panic!("{e}");
        }
    }

    #[test]
    fn checked_in_fmi3_model_description_has_not_drifted() {
        if let Err(e) = fmu_glue::xml3::check_no_drift::<QuadrotorPlant>(env!("CARGO_MANIFEST_DIR"))
        {
            panic!("{e}");
        }
    }
}
