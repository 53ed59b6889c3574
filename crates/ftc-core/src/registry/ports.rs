//! The FMUs' inputs and outputs: per model, every port (a group of FMU variables) with its
//! causality, type, unit, description, whether it is a diagnostic and its [`Origin`], in the
//! FMU's value-reference order (inputs first). The FMU variable tables, the fmi-ls-ref input
//! files (xtask), the FMU co-simulation bridge (examples/cosim_bridge.py, through `ftc
//! registry`) and the controllers' input check read them here.

use super::{ours, paper, Origin};

/// Whether the master writes or reads the port.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Input,
    Output,
}

/// The FMI type of every element of a port.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Real,
    Boolean,
    Integer,
}

/// A group of FMU variables of one meaning (`chi_x`, `chi_y`, `chi_z`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Port {
    /// The group's key (`chi`), unique within its model.
    pub name: &'static str,
    /// The FMU variable of each element.
    pub elements: &'static [&'static str],
    pub causality: Causality,
    pub kind: Kind,
    /// FMI unit of a Real port; empty for dimensionless, booleans and integers.
    pub unit: &'static str,
    /// One sentence per element: `{n}` is the element number 1…N, `{e}` its variable name,
    /// `{a}` its axis (roll, pitch, yaw) and `{ij}` its entry of the inertia matrix.
    pub description: &'static str,
    /// A controller's internal state or health, not its command.
    pub diagnostic: bool,
    pub origin: Origin,
}

/// One FMU's ports.
#[derive(Debug)]
pub struct Interface {
    /// `modelName` of the FMU.
    pub model: &'static str,
    pub ports: &'static [Port],
}

impl Interface {
    pub fn inputs(&self) -> impl Iterator<Item = &'static Port> {
        self.ports.iter().filter(|p| p.causality == Causality::Input)
    }
    pub fn outputs(&self) -> impl Iterator<Item = &'static Port> {
        self.ports.iter().filter(|p| p.causality == Causality::Output)
    }
    /// The port named `name`.
    pub fn port(&self, name: &str) -> Option<&'static Port> {
        self.ports.iter().find(|p| p.name == name)
    }
}

const AXES: [&str; 3] = ["roll", "pitch", "yaw"];
/// Entries of the inertia matrix in the order J_xx, J_yy, J_zz, J_xy, J_xz, J_yz.
#[cfg(feature = "alloc")]
const INERTIA_ENTRIES: [&str; 6] = ["1,1", "2,2", "3,3", "1,2", "1,3", "2,3"];

#[cfg(feature = "alloc")]
impl Port {
    /// The description of element `i`, placeholders filled.
    pub fn describe(&self, i: usize) -> alloc::string::String {
        let n = alloc::format!("{}", i + 1);
        self.description
            .replace("{n}", &n)
            .replace("{e}", self.elements.get(i).copied().unwrap_or(""))
            .replace("{a}", AXES.get(i).copied().unwrap_or(""))
            .replace("{ij}", INERTIA_ENTRIES.get(i).copied().unwrap_or(""))
    }
}

/// Measured Euler angles γ.
pub const ATTITUDE: [&str; 3] = AXES;
/// Measured body rates ω.
pub const RATES: [&str; 3] = ["p", "q", "r"];
/// Commanded attitude γc.
pub const REFERENCE: [&str; 3] = ["roll_ref", "pitch_ref", "yaw_ref"];
/// Its rate γ̇c.
pub const REFERENCE_RATE: [&str; 3] = ["roll_ref_rate", "pitch_ref_rate", "yaw_ref_rate"];
/// Body moments.
pub const MOMENT: [&str; 3] = ["Mx", "My", "Mz"];
/// The moment the allocator realised from the command (the saturation feedback).
pub const ALLOCATED: [&str; 3] = ["Mx_allocated", "My_allocated", "Mz_allocated"];
/// [`ALLOCATED`] as one list, for messages.
pub const ALLOCATED_LIST: &str = "Mx_allocated, My_allocated, Mz_allocated";

/// Every controller's twelve inputs in FMU order: γ, ω, γc, γ̇c (also the field names of
/// the controllers' input check).
pub const CONTROLLER_INPUTS: [&str; 12] = {
    let mut v = [""; 12];
    let mut i = 0;
    while i < 3 {
        v[i] = ATTITUDE[i];
        v[3 + i] = RATES[i];
        v[6 + i] = REFERENCE[i];
        v[9 + i] = REFERENCE_RATE[i];
        i += 1;
    }
    v
};

/// What a port is to the master.
#[derive(Clone, Copy)]
enum Role {
    Input,
    /// An output that is not a diagnostic: a command or the plant's state.
    Output,
    /// A controller's internal state or health.
    Diagnostic,
}

const fn port(
    name: &'static str,
    elements: &'static [&'static str],
    role: Role,
    kind: Kind,
    unit: &'static str,
    origin: Origin,
    description: &'static str,
) -> Port {
    let causality = if let Role::Input = role { Causality::Input } else { Causality::Output };
    let diagnostic = matches!(role, Role::Diagnostic);
    Port { name, elements, causality, kind, unit, description, diagnostic, origin }
}

use Kind::{Boolean, Integer, Real};

/// `port! { name, elements, role, kind, unit, origin, description }`: [`port`], written one
/// port to two lines (rustfmt leaves a brace macro as written).
macro_rules! port {
    ($($arg:expr),+ $(,)?) => {
        port($($arg),+)
    };
}

const MEASURED: Origin = paper("Eq. (1): the measured γ and ω");
const COMMANDED: Origin = paper("Section 6: the commanded attitude");
const COMMAND_RATE: Origin = paper("Eq. (28): γ̇c");
const GUARD: Origin = ours("a guard of ours: a non-finite update is refused, not applied");
const BASELINE: Origin = ours("the baseline's design (docs/paper-map.md); the paper names it only");
const PX4: Origin = ours("PX4-style baseline, not in the paper");
const ROTORS: Origin = ours("rotor-level actuators (lee airframe); not in the paper");
const SATURATION_FEEDBACK: Origin =
    ours("saturation feedback of the allocator (as PX4's), for the hardened anti-windup");

/// The twelve inputs of the SMC+NDO and PID controllers.
const BASELINE_INPUTS: [Port; 4] = [
    port! { "attitude", &ATTITUDE, Role::Input, Real, "rad", MEASURED,
    "Measured Euler angle γ{n} ({e})" },
    port! { "rates", &RATES, Role::Input, Real, "rad/s", MEASURED,
    "Measured body rate ω{n} ({e})" },
    port! { "reference", &REFERENCE, Role::Input, Real, "rad", COMMANDED,
    "Commanded {a} γc{n}" },
    port! { "reference_rate", &REFERENCE_RATE, Role::Input, Real, "rad/s", COMMAND_RATE,
    "Time derivative γ̇c{n} of the commanded {a} (0 for steps)" },
];

const REJECTED: &str = "State updates refused because a new value was not finite (cumulative)";

/// FtcController.fmu.
pub static FTC: Interface = Interface {
    model: "FtcController",
    ports: &[
        port! { "attitude", &ATTITUDE, Role::Input, Real, "rad", MEASURED,
        "Measured Euler angle γ{n} ({e}), eq. (1)" },
        port! { "rates", &RATES, Role::Input, Real, "rad/s", MEASURED,
        "Measured body rate ω{n} ({e}), eq. (1)" },
        port! { "reference", &REFERENCE, Role::Input, Real, "rad", COMMANDED,
        "Commanded {a} γc{n}" },
        port! { "reference_rate", &REFERENCE_RATE, Role::Input, Real, "rad/s", COMMAND_RATE,
        "Time derivative of the commanded {a}, γ̇c{n} (0 for steps)" },
        port! { "moment", &MOMENT, Role::Output, Real, "N.m", paper("Eq. (41)"),
        "Commanded body moment τ{n}, eq. (41)" },
        port! { "chi", &["chi_x", "chi_y", "chi_z"], Role::Diagnostic, Real, "", paper("Eq. (41)"),
        "Nussbaum state χ{n}, eq. (41)" },
        port! { "nussbaum_gain", &["N_x", "N_y", "N_z"], Role::Diagnostic, Real, "",
        paper("Eq. (15)"),
        "Nussbaum gain N(χ{n}), eq. (15)" },
        port! { "h_hat", &["h_hat"], Role::Diagnostic, Real, "", paper("Eq. (41)"),
        "Adaptive bound ĥ, eq. (41)" },
        port! { "gamma_hat", &["gamma_hat_x", "gamma_hat_y", "gamma_hat_z"], Role::Diagnostic, Real,
        "", paper("Eq. (22)"),
        "Critic output Γ̂{n} = Ŵcᵀ Hc, eq. (22)" },
        port! { "kappa_hat", &["kappa_hat_x", "kappa_hat_y", "kappa_hat_z"], Role::Diagnostic, Real,
        "", paper("Eq. (25)"),
        "κ̂c{n}, estimated interval cost, eq. (25)" },
        port! { "constraint_measure", &["constraint_measure"], Role::Diagnostic, Real, "",
        paper("Eq. (18)"),
        "z1ᵀz1 with z1 = γ/kb; the constraint set is z1i² ≤ c_κi, eq. (18)" },
        port! { "violation", &["violation_x", "violation_y", "violation_z"], Role::Diagnostic,
        Boolean, "", paper("Eq. (18)"),
        "κ(z1{n}) of eq. (18): true while z1{n}² > c_κ{n} (state constraint violated)" },
        port! { "penalty_norm", &["penalty_norm"], Role::Diagnostic, Real, "rad/s",
        paper("Eq. (28)"),
        "‖lΓ Γ̂ (pᵀκ̂c)‖, the penalty term of eq. (28)" },
        port! { "rejected_updates", &["rejected_updates"], Role::Diagnostic, Integer, "", GUARD,
        "Adaptive-state updates refused because a new value was not finite (cumulative)" },
        // Added after the published variables (the shell puts it after the parameters), so
        // their value references stay.
        port! { "allocated", &ALLOCATED, Role::Input, Real, "N.m", SATURATION_FEEDBACK,
        "Saturation feedback: the {a} moment your allocator realised from this controller's \
        last command, before faults and motor lag; read only with \
        hardened_saturation_feedback = true" },
        port! { "reference_limited", &["reference_limited_x", "reference_limited_y",
        "reference_limited_z"], Role::Diagnostic, Boolean, "",
        ours("the hardened law's reference governor (docs/paper-map.md, Heading)"),
        "true while the hardened law's governor changes the {a} reference to keep the attitude \
        inside the constraint set (roll and pitch; yaw only with hardened_yaw_bound = true)" },
    ],
};

/// SmcNdoController.fmu.
pub static SMC_NDO: Interface = Interface {
    model: "SmcNdoController",
    ports: &[
        BASELINE_INPUTS[0],
        BASELINE_INPUTS[1],
        BASELINE_INPUTS[2],
        BASELINE_INPUTS[3],
        port! { "moment", &MOMENT, Role::Output, Real, "N.m", BASELINE,
        "Commanded body moment τ{n} = J*(-f0 + ω̇r - K s - k_sw tanh(s/φ) - δ̂)" },
        port! { "disturbance_estimate", &["dist_est_x", "dist_est_y", "dist_est_z"],
        Role::Diagnostic, Real, "N.m", BASELINE,
        "Observer disturbance estimate J*δ̂ component {n}" },
        port! { "sliding_variable", &["sliding_x", "sliding_y", "sliding_z"], Role::Diagnostic,
        Real, "rad/s", BASELINE,
        "Sliding variable s{n} = ω{n} - ωr{n}" },
        port! { "rejected_updates", &["rejected_updates"], Role::Diagnostic, Integer, "", GUARD,
        REJECTED },
    ],
};

/// PidController.fmu.
pub static PID: Interface = Interface {
    model: "PidController",
    ports: &[
        BASELINE_INPUTS[0],
        BASELINE_INPUTS[1],
        BASELINE_INPUTS[2],
        BASELINE_INPUTS[3],
        port! { "moment", &MOMENT, Role::Output, Real, "N.m", PX4,
        "Commanded body moment τ{n} = sat(J*(K_p e_ω - K_d α̂) + ι)" },
        port! { "rate_setpoint", &["rate_setpoint_x", "rate_setpoint_y", "rate_setpoint_z"],
        Role::Diagnostic, Real, "rad/s", PX4,
        "Body-rate setpoint ω_sp{n} of the attitude loop" },
        port! { "integrator", &["integrator_x", "integrator_y", "integrator_z"], Role::Diagnostic,
        Real, "N.m", PX4,
        "Rate-loop integrator ι{n} (anti-windup, clamped)" },
        port! { "rejected_updates", &["rejected_updates"], Role::Diagnostic, Integer, "", GUARD,
        REJECTED },
    ],
};

const ROTOR_SPEED: [&str; 4] = ["rotor_speed_1", "rotor_speed_2", "rotor_speed_3", "rotor_speed_4"];
const ROTOR_THRUST: [&str; 4] =
    ["rotor_thrust_1", "rotor_thrust_2", "rotor_thrust_3", "rotor_thrust_4"];
const ROTOR_CLIPPED: [&str; 4] =
    ["rotor_clipped_1", "rotor_clipped_2", "rotor_clipped_3", "rotor_clipped_4"];

/// QuadrotorPlant.fmu.
pub static PLANT: Interface = Interface {
    model: "QuadrotorPlant",
    ports: &[
        port! { "moment", &MOMENT, Role::Input, Real, "N.m", paper("Eq. (8): τ"),
        "Commanded body moment τ{n} (held over the step), eq. (8)" },
        port! { "thrust", &["thrust"], Role::Input, Real, "N", ROTORS,
        "Collective thrust T (held over the step), rotor-level mode only. Until set: hover \
             m·g of the current mass (the start value is m·g for the default mass)." },
        port! { "attitude", &ATTITUDE, Role::Output, Real, "rad", paper("Eq. (1)"),
        "Measured Euler angle γ{n} ({e}), eq. (1): the attitude estimate the sensor model \
        reports (noise, lag, delay, quantisation; the true angle with the sensors off). \
        Named as the controllers' input, so connect-by-name wires the measurement" },
        port! { "rates", &RATES, Role::Output, Real, "rad/s", paper("Eq. (3)"),
        "Measured body rate ω{n} ({e}), eq. (3): the gyro the sensor model reports (noise, \
        bias, delay, quantisation; the true rate with the sensors off)" },
        port! { "applied", &["Mx_applied", "My_applied", "Mz_applied"], Role::Diagnostic, Real,
        "N.m", paper("Eq. (8)"),
        "Applied moment v{n} = l{n}·sat(τ{n}) + ū{n} during the last step, eq. (8)" },
        port! { "eccentric", &["eccentric_x", "eccentric_y", "eccentric_z"], Role::Diagnostic, Real,
        "N.m", paper("Eq. (7)"),
        "Eccentric moment Λ{n} during the last step, eq. (7)" },
        port! { "disturbance", &["disturbance_x", "disturbance_y", "disturbance_z"],
        Role::Diagnostic, Real, "N.m", paper("Section 6: d_f1..d_f3"),
        "External disturbance d{n} at the end of the step, eq. (3)" },
        port! { "inertia", &["J_xx", "J_yy", "J_zz", "J_xy", "J_xz", "J_yz"], Role::Diagnostic,
        Real, "kg.m2", paper("Eqs. (5)-(6)"),
        "Effective inertia (J* + ΔJ)[{ij}] in force, eqs. (3), (5)-(6)" },
        port! { "saturated", &["saturated_x", "saturated_y", "saturated_z"], Role::Diagnostic,
        Boolean, "", paper("Eq. (9)"),
        "|τ{n}| exceeded its limit u_max,{n} in the last step, eq. (9)" },
        port! { "rotor_speed", &ROTOR_SPEED,
        Role::Diagnostic, Real, "rad/s", ROTORS,
        "Rotor {n} speed at the end of the step (rotor-level mode; 0 otherwise)" },
        port! { "rotor_thrust", &ROTOR_THRUST,
        Role::Diagnostic, Real, "N", ROTORS,
        "Rotor {n} thrust e·k_f·ϖ² at the end of the step (rotor-level mode; 0 otherwise)" },
        port! { "rotor_clipped", &ROTOR_CLIPPED,
        Role::Diagnostic, Boolean, "", ROTORS,
        "Rotor {n} speed command was clipped to its limits in the last step" },
        port! { "thrust_applied", &["thrust_applied"], Role::Diagnostic, Real, "N", ROTORS,
        "Collective thrust ΣTᵢ of the rotors at the end of the step (rotor-level mode; \
             0 otherwise)" },
        port! { "kinematics_guard", &["kinematics_guard"], Role::Diagnostic, Boolean, "",
        ours("a guard of ours at the singularity of eq. (2)"),
        "The θ = ±90° guard of eq. (2) is active" },
        // After the parameters in the FMU, so their value references stay.
        port! { "allocated", &ALLOCATED, Role::Output, Real, "N.m", SATURATION_FEEDBACK,
        "The {a} moment the allocator realised from the command over the last step, before \
        faults and motor lag: sat(τ{n}) of eq. (9); rotor-level, that of the clipped rotor \
        commands. Connect to FtcController's input of the same name." },
        port! { "attitude_true", &["roll_true", "pitch_true", "yaw_true"], Role::Diagnostic,
        Real, "rad", paper("Eq. (1)"),
        "True Euler angle γ{n} at the end of the step, eq. (1), before the sensors" },
        port! { "rates_true", &["p_true", "q_true", "r_true"], Role::Diagnostic, Real, "rad/s",
        paper("Eq. (3)"),
        "True body rate ω{n} at the end of the step, eq. (3), before the sensors" },
    ],
};

/// AttitudeReference.fmu.
pub static REFERENCE_FMU: Interface = Interface {
    model: "AttitudeReference",
    ports: &[
        port! { "reference", &REFERENCE, Role::Output, Real, "rad", COMMANDED,
        "Commanded {a} γc{n}(t)" },
        port! { "reference_rate", &REFERENCE_RATE, Role::Output, Real, "rad/s", COMMAND_RATE,
        "γ̇c{n}(t), rate of the commanded {a} (0 for steps)" },
    ],
};

/// Every FMU's interface.
pub static INTERFACES: [&Interface; 5] = [&FTC, &SMC_NDO, &PID, &PLANT, &REFERENCE_FMU];

/// The interface of the FMU `model`.
pub fn interface(model: &str) -> Option<&'static Interface> {
    INTERFACES.iter().copied().find(|i| i.model == model)
}
