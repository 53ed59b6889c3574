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

use fmu_glue::ports::Value;
use fmu_glue::table::{Getter, Setter};
use fmu_glue::{params_from, Model, ModelError, StateReader, StateWriter, Var};
use ftc_core::inertia::GRAVITY;
use ftc_core::registry::{self, ports};
use ftc_core::{Plant, PlantOutput, PlantParams, Vec3};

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
const ANG: [&str; 3] = ports::ATTITUDE;
const RATE: [&str; 3] = ports::RATES;

type M = QuadrotorPlant;

/// The accessor of input element `i` of `port`.
fn input(port: &str, i: usize) -> (Getter<M, f64>, Setter<M, f64>) {
    match port {
        "thrust" => (
            Box::new(|m: &M| m.thrust.unwrap_or(m.params.mass * GRAVITY)),
            Box::new(|m: &mut M, x| m.thrust = Some(x)),
        ),
        _ => (Box::new(move |m: &M| m.command[i]), Box::new(move |m: &mut M, x| m.command[i] = x)),
    }
}

/// Element `i` of the output `port`, read from the plant's last output.
fn output(port: &str, i: usize) -> Value<M> {
    let real = |f: fn(&PlantOutput, usize) -> f64| {
        Value::Real(Box::new(move |m: &M| f(m.plant.output(), i)))
    };
    let boolean = |f: fn(&PlantOutput, usize) -> bool| {
        Value::Boolean(Box::new(move |m: &M| f(m.plant.output(), i)))
    };
    match port {
        "attitude" => real(|o, i| o.measured_attitude[i]),
        "rates" => real(|o, i| o.measured_rates[i]),
        "attitude_true" => real(|o, i| o.attitude[i]),
        "rates_true" => real(|o, i| o.rates[i]),
        "applied" => real(|o, i| o.applied[i]),
        "eccentric" => real(|o, i| o.eccentric[i]),
        "disturbance" => real(|o, i| o.disturbance[i]),
        "inertia" => real(|o, i| {
            let (a, b) = INERTIA_ENTRIES[i];
            o.inertia[(a, b)]
        }),
        "saturated" => boolean(|o, i| o.saturated[i]),
        "rotor_speed" => real(|o, i| o.rotor_speed[i]),
        "rotor_thrust" => real(|o, i| o.rotor_thrust[i]),
        "rotor_clipped" => boolean(|o, i| o.rotor_clipped[i]),
        "thrust_applied" => real(|o, _| o.thrust),
        "allocated" => real(|o, i| o.allocated[i]),
        _ => boolean(|o, _| o.kinematics_guard),
    }
}

/// The parameters the initial value of element `i` of the output `port` depends on.
fn depends(port: &str, i: usize) -> Vec<String> {
    let names = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    match port {
        "attitude" | "attitude_true" => {
            let own = format!("initial_{}", ANG[i]);
            [own].into_iter().chain(sensor_deps(port == "attitude", &ATTITUDE_SENSORS)).collect()
        }
        "rates" | "rates_true" => {
            let own = format!("initial_{}", RATE[i]);
            [own].into_iter().chain(sensor_deps(port == "rates", &RATE_SENSORS)).collect()
        }
        "applied" => [format!("stuck_moment_{}", AX[i]), "stuck_time".to_string()]
            .into_iter()
            .chain(names(&ROTOR_DEPS))
            .collect(),
        "disturbance" => ["amplitude", "frequency", "phase"]
            .iter()
            .map(|f| format!("disturbance_{f}_{}", AX[i]))
            .chain(["disturbance_scale".to_string()])
            .collect(),
        "inertia" => names(&INERTIA_DEPS),
        "rotor_speed" | "rotor_thrust" | "thrust_applied" | "allocated" => names(&ROTOR_DEPS),
        "kinematics_guard" => names(&["initial_roll", "initial_pitch", "initial_yaw"]),
        _ => Vec::new(),
    }
}

/// The sensor parameters a measured output's first value depends on (none for the truth).
fn sensor_deps(measured: bool, names: &'static [&'static str]) -> Vec<String> {
    let names = if measured { names } else { &[] };
    names.iter().map(|s| s.to_string()).collect()
}
const ATTITUDE_SENSORS: [&str; 3] = ["attitude_noise", "attitude_quantum", "sensor_seed"];
const RATE_SENSORS: [&str; 6] =
    ["gyro_noise", "gyro_bias_x", "gyro_bias_y", "gyro_bias_z", "gyro_quantum", "sensor_seed"];

/// Outputs added after the parameters were published, listed after them in the FMU.
const LATE: [&str; 3] = ["allocated", "attitude_true", "rates_true"];

/// Parameters the effective inertia depends on.
const INERTIA_DEPS: [&str; 11] = [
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

/// Matrix index of J_xx, J_yy, J_zz, J_xy, J_xz, J_yz.
const INERTIA_ENTRIES: [(usize, usize); 6] = [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)];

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
        let ports = &ports::PLANT;
        for p in ports.inputs() {
            for i in 0..p.elements.len() {
                v.push(fmu_glue::ports::input(p, i, input(p.name, i)));
            }
        }
        let push = |v: &mut Vec<Var<M>>, p: &ports::Port| {
            for i in 0..p.elements.len() {
                v.push(fmu_glue::ports::output(p, i, output(p.name, i), &depends(p.name, i)));
            }
        };
        // The allocated moment was added after the parameters: their value references stay.
        let (late, outputs): (Vec<_>, Vec<_>) =
            ports.outputs().partition(|p| LATE.contains(&p.name));
        outputs.into_iter().for_each(|p| push(&mut v, p));
        // ---- parameters
        v.extend(params_from(&registry::PLANT, |m: &M| &m.params, |m: &mut M| &mut m.params));
        late.into_iter().for_each(|p| push(&mut v, p));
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
         moment and moment limit are not used in this mode. Defaults: the 4.34 kg vehicle \
         of Lee et al. (ours: the paper gives no mass; see docs/paper-map.md).</p>\
         <p>The defaults reproduce the paper's Section 6 scenario, Case 1 with Δx = -4 cm at \
         10 s; set <code>com_offset_x</code> for the other offsets.</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::QuadrotorPlant);
fmu_glue::export_fmi3!(crate::QuadrotorPlant);

fmu_glue::model_tests!(QuadrotorPlant, registry::PLANT);
