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

use fmu_glue::{probe_range, rw, EnumType, Model, StateReader, StateWriter, Var};
use ftc_core::inertia::GRAVITY;
use ftc_core::plant::MAX_SUBSTEPS;
use ftc_core::{EccentricModel, Plant, PlantOutput, PlantParams, Vec3};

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

pub static ECCENTRIC: EnumType = EnumType {
    name: "EccentricModel",
    description: "Model of the eccentric moment Λ of eq. (7)",
    items: &[
        ("as_printed", "Eq. (7) as printed: Λ = v^× ρ̄ (applied moment × CoM offset)"),
        ("thrust", "Physical reading: hover thrust m·g acting at the geometric centre, Λ = ρ̄ × [0, 0, m g]"),
        ("none", "No eccentric moment (ablation)"),
    ],
};

const AX: [&str; 3] = ["x", "y", "z"];
const ANG: [&str; 3] = ["roll", "pitch", "yaw"];
const RATE: [&str; 3] = ["p", "q", "r"];

fn range(core: &str, poison: impl FnOnce(&mut PlantParams)) -> Option<ftc_core::Range> {
    probe_range(core, poison, PlantParams::validate)
}

/// A 3-vector parameter `field[i]` as three FMU parameters `<prefix>_<suffix[i]>`.
macro_rules! vec3 {
    ($v:ident, $prefix:literal, $suffix:expr, $unit:literal, $desc:literal, $($f:tt)+) => {
        for i in 0..3 {
            let core: String = format!("{}[{i}]", stringify!($($f)+).replace(' ', ""));
            let name = format!("{}_{}", $prefix, $suffix[i]);
            let r = range(&core, |p| p.$($f)+[i] = f64::NAN);
            $v.push(Var::param(&name, $unit, &format!($desc, i + 1), (Box::new(move |m: &M| m.params.$($f)+[i]), Box::new(move |m: &mut M, x| m.params.$($f)+[i] = x))).range(r, &core));
        }
    };
}
macro_rules! scalar {
    ($v:ident, $name:literal, $unit:literal, $desc:literal, $($f:tt)+) => {
        let core: String = stringify!($($f)+).replace(' ', "");
        $v.push(Var::param($name, $unit, $desc, rw!(M, params.$($f)+)).range(range(&core, |p| p.$($f)+ = f64::NAN), &core));
    };
}

type M = QuadrotorPlant;

impl Model for QuadrotorPlant {
    const MODEL_NAME: &'static str = "QuadrotorPlant";
    const DESCRIPTION: &'static str = "Quadrotor attitude dynamics with CoM-offset inertia uncertainty, eccentric moment, actuator faults, saturation and disturbances, Yang et al., Drones 2023, 7, 107, eqs. (1)-(9)";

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
        vec3!(
            v,
            "inertia",
            ["xx", "yy", "zz"],
            "kg.m2",
            "Nominal inertia J*, diagonal entry {} (eq. 3). Default: Lee et al. multirotor.",
            inertia
        );
        vec3!(v, "inertia", ["xy", "xz", "yz"], "kg.m2", "Nominal inertia J*, product of inertia {} (matrix entries J12, J13, J23). J* must be positive definite.", inertia_products);
        scalar!(v, "mass", "kg", "m, vehicle mass, used by ΔJ of eq. (6) and the thrust reading of eq. (7). Paper: 4.34.", mass);
        vec3!(
            v,
            "com_offset",
            AX,
            "m",
            "CoM offset ρ̄ component {} (Δx, Δy, Δz), eqs. (5)-(7). Paper Case 1: Δx = -0.04.",
            com_offset
        );
        scalar!(
            v,
            "com_offset_time",
            "s",
            "When the CoM offset appears. Paper: 10 s.",
            com_offset_time
        );
        vec3!(v, "effectiveness", AX, "", "Remaining effectiveness l{} ∈ [0, 1] after fault_time (F of eq. 8). Paper: 0.8, 0.83, 0.8.", effectiveness);
        scalar!(
            v,
            "fault_time",
            "s",
            "Onset of the loss-of-effectiveness fault. Paper: 5 s.",
            fault_time
        );
        vec3!(
            v,
            "stuck_moment",
            AX,
            "N.m",
            "Stuck/bias moment ū{} of eq. (8), active from stuck_time.",
            stuck_moment
        );
        scalar!(v, "stuck_time", "s", "Onset of the stuck fault.", stuck_time);
        vec3!(v, "moment_limit", AX, "N.m", "Saturation limit u_max,{} of eq. (9).", moment_limit);
        vec3!(
            v,
            "disturbance_amplitude",
            AX,
            "N.m",
            "Disturbance amplitude A{0} of d{0} = s·A·sin(ω t + φ), eq. (3). Paper: 2.5, 5.5, 5.5.",
            disturbance.amplitude
        );
        vec3!(
            v,
            "disturbance_frequency",
            AX,
            "rad/s",
            "Disturbance angular frequency ω{}. Paper: 3, 4, 4.",
            disturbance.frequency
        );
        vec3!(
            v,
            "disturbance_phase",
            AX,
            "rad",
            "Disturbance phase φ{}. Paper: 0.2, -0.2, 0.2.",
            disturbance.phase
        );
        scalar!(
            v,
            "disturbance_scale",
            "",
            "s, one scale factor on all three disturbance amplitudes (1 = the paper's).",
            disturbance.scale
        );
        v.push(
            Var::param_enum(
                "eccentric_model",
                "Model of the eccentric moment Λ, eq. (7): 1 = as printed, 2 = thrust, 3 = none.",
                &ECCENTRIC,
                (
                    Box::new(|m: &M| match m.params.eccentric {
                        EccentricModel::AsPrinted => 1,
                        EccentricModel::Thrust => 2,
                        EccentricModel::None => 3,
                    }),
                    Box::new(|m: &mut M, x| {
                        m.params.eccentric = match x {
                            2 => EccentricModel::Thrust,
                            3 => EccentricModel::None,
                            _ => EccentricModel::AsPrinted,
                        }
                    }),
                ),
            )
            .core("eccentric"),
        );
        for i in 0..3 {
            let core = format!("initial_attitude[{i}]");
            let r = range(&core, |p| p.initial_attitude[i] = f64::NAN);
            v.push(
                Var::param(
                    init_att[i],
                    "rad",
                    &format!("Initial Euler angle γ{}(0). Paper: 0.017, 0.026, 0.017.", i + 1),
                    (
                        Box::new(move |m: &M| m.params.initial_attitude[i]),
                        Box::new(move |m: &mut M, x| m.params.initial_attitude[i] = x),
                    ),
                )
                .range(r, &core),
            );
        }
        for i in 0..3 {
            let core = format!("initial_rates[{i}]");
            let r = range(&core, |p| p.initial_rates[i] = f64::NAN);
            v.push(
                Var::param(
                    init_rate[i],
                    "rad/s",
                    &format!("Initial body rate ω{}(0).", i + 1),
                    (
                        Box::new(move |m: &M| m.params.initial_rates[i]),
                        Box::new(move |m: &mut M, x| m.params.initial_rates[i] = x),
                    ),
                )
                .range(r, &core),
            );
        }
        v.push(
            Var::param_int(
                "substeps",
                "RK4 substeps per communication step.",
                1,
                MAX_SUBSTEPS as i32,
                (
                    Box::new(|m: &M| m.params.substeps as i32),
                    Box::new(|m: &mut M, x| m.params.substeps = x.max(1) as u32),
                ),
            )
            .core("substeps"),
        );
        v.push(Var::param_bool(
            "rotor_level",
            "Actuators: false = the paper's per-axis loss of effectiveness and saturation, \
             eqs. (8)-(9); true = an X quadrotor's four rotors (allocation, speed limits, motor \
             lag, per-rotor faults), which ignores effectiveness_*, fault_time, stuck_moment_*, \
             stuck_time and moment_limit_*.",
            rw!(M, params.rotor_level),
        ));
        scalar!(
            v,
            "arm_length",
            "m",
            "Rotor-level: distance l from the body centre to each rotor axis. Default: the \
             lee airframe (Lee et al. d = 0.315 m).",
            rotors.arm_length
        );
        scalar!(
            v,
            "arm_angle",
            "rad",
            "Rotor-level: angle α of the front arms from the body x axis (π/4 = symmetric \
             X); lever arms lx = l cos α, ly = l sin α.",
            rotors.arm_angle
        );
        scalar!(
            v,
            "thrust_coefficient",
            "N.s2/rad2",
            "Rotor-level: k_f, rotor thrust T = k_f ϖ².",
            rotors.thrust_coefficient
        );
        scalar!(
            v,
            "drag_coefficient",
            "N.m.s2/rad2",
            "Rotor-level: k_m, rotor drag torque Q = k_m ϖ².",
            rotors.drag_coefficient
        );
        scalar!(
            v,
            "rotor_speed_min",
            "rad/s",
            "Rotor-level: lower limit of every rotor speed.",
            rotors.speed_min
        );
        scalar!(
            v,
            "rotor_speed_max",
            "rad/s",
            "Rotor-level: upper limit of every rotor speed.",
            rotors.speed_max
        );
        scalar!(
            v,
            "motor_time_constant",
            "s",
            "Rotor-level: τ_m of the first-order motor lag dϖ/dt = (ϖ_c − ϖ)/τ_m; 0 = no lag.",
            rotors.time_constant
        );
        for i in 0..4 {
            let core = format!("rotors.effectiveness[{i}]");
            let r = range(&core, |p| p.rotors.effectiveness[i] = f64::NAN);
            v.push(
                Var::param(
                    &format!("rotor_effectiveness_{}", i + 1),
                    "",
                    &format!(
                        "Rotor-level: remaining effectiveness of rotor {} (thrust and torque) \
                         from rotor_fault_time_{}. Rotors: 1 front-right CCW, 2 rear-left CCW, \
                         3 front-left CW, 4 rear-right CW.",
                        i + 1,
                        i + 1
                    ),
                    (
                        Box::new(move |m: &M| m.params.rotors.effectiveness[i]),
                        Box::new(move |m: &mut M, x| m.params.rotors.effectiveness[i] = x),
                    ),
                )
                .range(r, &core),
            );
        }
        for i in 0..4 {
            let core = format!("rotors.effectiveness_time[{i}]");
            let r = range(&core, |p| p.rotors.effectiveness_time[i] = f64::NAN);
            v.push(
                Var::param(
                    &format!("rotor_fault_time_{}", i + 1),
                    "s",
                    &format!("Rotor-level: onset of rotor {}'s loss of effectiveness.", i + 1),
                    (
                        Box::new(move |m: &M| m.params.rotors.effectiveness_time[i]),
                        Box::new(move |m: &mut M, x| m.params.rotors.effectiveness_time[i] = x),
                    ),
                )
                .range(r, &core),
            );
        }
        v.push(
            Var::param_int(
                "stuck_rotor",
                "Rotor-level: rotor (1-4) that keeps its speed from stuck_rotor_time; 0 = none.",
                0,
                4,
                (
                    Box::new(|m: &M| m.params.rotors.stuck_rotor as i32),
                    Box::new(|m: &mut M, x| m.params.rotors.stuck_rotor = x.clamp(0, 4) as u32),
                ),
            )
            .core("rotors.stuck_rotor"),
        );
        scalar!(
            v,
            "stuck_rotor_time",
            "s",
            "Rotor-level: onset of the stuck rotor.",
            rotors.stuck_time
        );
        v
    }

    fn initialize(&mut self, start_time: f64) -> Result<(), String> {
        self.plant = Plant::new(self.params).map_err(|e| e.to_string())?;
        self.plant.set_time(start_time);
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.plant.set_thrust(self.thrust).map_err(|e| e.to_string())?;
        self.plant.set_time(t);
        let out = self.plant.step(h, &Vec3::from(self.command)).map_err(|e| e.to_string())?;
        if out.attitude.iter().chain(out.rates.iter()).all(|x| x.is_finite()) {
            Ok(())
        } else {
            Err(format!("plant state is not finite at t = {}", t + h))
        }
    }

    fn save_state(&self, w: &mut StateWriter) {
        let o = self.plant.output();
        w.f64(self.plant.time());
        let meas = self.plant.measurement();
        w.f64s(meas.attitude.iter());
        w.f64s(meas.rates.iter());
        for x in [&o.attitude, &o.rates, &o.applied, &o.eccentric, &o.disturbance] {
            w.f64s(x.iter());
        }
        w.f64s(o.inertia.iter());
        w.bools(&o.saturated);
        w.bool(o.kinematics_guard);
        w.f64s(self.plant.rotor_speeds().iter());
        w.f64s(o.rotor_speed.iter());
        w.f64s(o.rotor_thrust.iter());
        w.bools(&o.rotor_clipped);
        w.f64(o.thrust);
    }

    fn load_state(&mut self, r: &mut StateReader) -> Result<(), String> {
        let time = r.f64()?;
        let mut att = Vec3::zeros();
        let mut rates = Vec3::zeros();
        r.f64s(att.iter_mut())?;
        r.f64s(rates.iter_mut())?;
        let mut o: PlantOutput = *self.plant.output();
        for x in
            [&mut o.attitude, &mut o.rates, &mut o.applied, &mut o.eccentric, &mut o.disturbance]
        {
            r.f64s(x.iter_mut())?;
        }
        r.f64s(o.inertia.iter_mut())?;
        r.bools(&mut o.saturated)?;
        o.kinematics_guard = r.bool()?;
        let mut speeds = [0.0; 4];
        r.f64s(speeds.iter_mut())?;
        r.f64s(o.rotor_speed.iter_mut())?;
        r.f64s(o.rotor_thrust.iter_mut())?;
        r.bools(&mut o.rotor_clipped)?;
        o.thrust = r.f64()?;
        self.plant.set_state(time, att, rates);
        self.plant.set_rotor_speeds(speeds);
        self.plant.set_last_output(o);
        Ok(())
    }

    fn documentation() -> String {
        "<h2>Stepping</h2><p><code>fmi2DoStep(t, h)</code> sets the plant clock to t and integrates over [t, t + h] with the \
         commanded moments Mx My Mz held (zero-order hold): classic RK4 with <code>substeps</code> equal substeps; a fault, \
         CoM-offset or stuck onset inside the step splits it at the onset. Outputs after the step are the state at t + h, the \
         applied moment and eccentric moment during the step, the disturbance at t + h and the effective inertia in force. \
         Variable communication steps are allowed. A non-finite state ends the step with fmi2Error.</p>\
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
         <p>The defaults reproduce the paper's Section 6 scenario, Case 1 with Δx = -4 cm at 10 s; set <code>com_offset_x</code> for the other offsets.</p>"
            .to_string()
    }
}

fmu_glue::export_fmi2!(crate::QuadrotorPlant);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn table_consistent_and_every_range_probe_matches() {
        fmu_glue::xml::check_table::<QuadrotorPlant>().unwrap();
        for v in QuadrotorPlant::variables() {
            if let (fmu_glue::Kind::Real { range, .. }, fmu_glue::Causality::Parameter) =
                (&v.kind, v.causality)
            {
                assert!(range.is_some(), "no range probed for `{}`", v.name);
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
}
