//! [`PlantParams`]: the attitude plant of eqs. (1)–(9), disturbance d of (3) included.

use super::{choice, count, elements, flag, flat, registry_path, scalar, single, spec};
use super::{ours, paper, tuning_opt, vector, Origin};
use super::{Choices, Param, Tuning};
use crate::error::Range;
use crate::inertia::EccentricModel;
use crate::plant::{PlantParams, MAX_SUBSTEPS};
use crate::rotor::MAX_SPEED;

/// The rotor-level actuators and their `rotors.*` parameters are ours.
const ROTORS: Origin =
    ours("rotor-level actuators (lee airframe); the paper's are per axis, eqs. (8)-(9)");

/// The sensor model and its `sensors.*` parameters are ours (the paper's controller reads the
/// true state).
const SENSORS: Origin = ours("sensor model (docs/paper-map.md, Sensors); the paper has none");

const TIME: Range = Range::closed(0.0, 1e9);

/// Models of the eccentric moment Λ of (7).
pub static ECCENTRIC: Choices = Choices {
    name: "EccentricModel",
    description: "Model of the eccentric moment Λ of eq. (7)",
    items: &[
        ("as_printed", "Eq. (7) as printed: Λ = v^× ρ̄ (applied moment × CoM offset)"),
        (
            "thrust",
            "Physical reading: hover thrust m·g acting at the geometric centre, \
             Λ = ρ̄ × [0, 0, m g]",
        ),
        ("none", "No eccentric moment (ablation)"),
    ],
};

/// Every parameter of [`PlantParams`], in FMU order.
pub static PLANT: [Param<PlantParams>; 39] = [
    vector! { inertia, 3, flat!("inertia", "xx", "yy", "zz"), "J*", "(3)", "kg.m2",
    Range::left_open(0.0, 1e3), ours("Lee et al. multirotor model (paper gives no J*)"),
    "Nominal inertia J*, diagonal entry {n} (eq. 3). Default: Lee et al. multirotor." },
    vector! { inertia_products, 3, flat!("inertia", "xy", "xz", "yz"), "J*", "(3)", "kg.m2",
    Range::closed(-1e3, 1e3),
    ours("J* diagonal; products of inertia come only from ΔJ, eqs. (5)–(6)"),
    "Nominal inertia J*, product of inertia {n} (matrix entries J12, J13, J23). \
     J* must be positive definite." },
    scalar! { mass, flat!("mass"), "m", "(6)", "kg", Range::left_open(0.0, 1e4),
    ours("Lee et al. multirotor model (m appears in eq. (6), the paper gives no value)"),
    "m, vehicle mass, used by ΔJ of eq. (6) and the thrust reading of eq. (7). Ours: 4.34 \
     (Lee et al.; the paper gives no value)." },
    vector! { com_offset, 3, flat!("com_offset", "x", "y", "z"), "ρ̄", "(5)", "m",
    Range::closed(-1.0, 1.0),
    paper("Section 6, Case 1; Case 2 uses the largest ('similar conditions', ours)"),
    "CoM offset ρ̄ component {n} (Δx, Δy, Δz), eqs. (5)-(7). Paper Case 1: Δx = -0.04." },
    scalar! { com_offset_time, flat!("com_offset_time"), "", "", "s", TIME,
    paper("Section 6: 'in the 10th second'"),
    "When the CoM offset appears. Paper: 10 s." },
    vector! { effectiveness, 3, flat!("effectiveness", "x", "y", "z"), "l", "(8)", "", Range::UNIT,
    paper("Section 6: λ = diag{0.2, 0.17, 0.2}, read as the lost fraction (docs/readings.md)"),
    "Remaining effectiveness l{n} ∈ [0, 1] after fault_time (F of eq. 8). \
     Paper: 0.8, 0.83, 0.8." },
    scalar! { fault_time, flat!("fault_time"), "", "", "s", TIME,
    paper("Section 6: 'as the 5th second'"),
    "Onset of the loss-of-effectiveness fault. Paper: 5 s." },
    vector! { stuck_moment, 3, flat!("stuck_moment", "x", "y", "z"), "ū", "(8)", "N.m",
    Range::closed(-1e4, 1e4), ours("no stuck fault in the paper's simulations"),
    "Stuck/bias moment ū{n} of eq. (8), active from stuck_time." },
    scalar! { stuck_time, flat!("stuck_time"), "", "", "s", TIME, ours("unused (no stuck fault)"),
    "Onset of the stuck fault." },
    vector! { moment_limit, 3, flat!("moment_limit", "x", "y", "z"), "u_max", "(9)", "N.m",
    Range::left_open(0.0, 1e4),
    ours("u_max of (9) never given; above the disturbance over the remaining effectiveness"),
    "Saturation limit u_max,{n} of eq. (9)." },
    vector! { disturbance.amplitude, 3, flat!("disturbance_amplitude", "x", "y", "z"), "A", "(3)",
    "N.m", Range::closed(0.0, 1e4), paper("Section 6, d_f1..d_f3"),
    "Disturbance amplitude A{n} of d{n} = s·A·sin(ω t + φ), eq. (3). Paper: 2.5, 5.5, 5.5." },
    vector! { disturbance.frequency, 3, flat!("disturbance_frequency", "x", "y", "z"), "ω", "(3)",
    "rad/s", Range::closed(0.0, 1e4), paper("Section 6, d_f1..d_f3"),
    "Disturbance angular frequency ω{n}. Paper: 3, 4, 4." },
    vector! { disturbance.phase, 3, flat!("disturbance_phase", "x", "y", "z"), "φ", "(3)", "rad",
    Range::closed(-1e3, 1e3), paper("Section 6, d_f1..d_f3"),
    "Disturbance phase φ{n}. Paper: 0.2, -0.2, 0.2." },
    scalar! { disturbance.scale, flat!("disturbance_scale"), "s_d", "(3)", "",
    Range::closed(0.0, 100.0), ours("one scale factor on d; 1 = the paper's"),
    "s, one scale factor on all three disturbance amplitudes (1 = the paper's).",
    Tuning {
    key: "ds",
    label: "disturbance scale on d of (3)",
    min: 0.0,
    max: 3.0,
    step: 0.05
    } },
    choice! { eccentric, flat!("eccentric_model"), "Λ", "(7)",
    paper("Eq. (7) read literally; the thrust form is the alternative"),
    "Model of the eccentric moment Λ, eq. (7): 1 = as printed, 2 = thrust, 3 = none.",
    &ECCENTRIC,
    |p| match p.eccentric {
    EccentricModel::AsPrinted => 0,
    EccentricModel::Thrust => 1,
    EccentricModel::None => 2,
    },
    |p, i| p.eccentric = match i {
    1 => EccentricModel::Thrust,
    2 => EccentricModel::None,
    _ => EccentricModel::AsPrinted,
    } },
    vector! { initial_attitude, 3, flat!("initial", "roll", "pitch", "yaw"), "γ(0)", "(1)", "rad",
    Range::closed(-3.2, 3.2), paper("Section 6"),
    "Initial Euler angle γ{n}(0). Paper: 0.017, 0.026, 0.017." },
    vector! { initial_rates, 3, flat!("initial", "p", "q", "r"), "ω(0)", "(3)", "rad/s",
    Range::closed(-100.0, 100.0), paper("Section 6"),
    "Initial body rate ω{n}(0)." },
    count! { substeps, flat!("substeps"), "", "", Range::closed(1.0, MAX_SUBSTEPS as f64),
    ours("RK4 substeps per communication step"),
    "RK4 substeps per communication step." },
    flag! { rotor_level, flat!("rotor_level"), "", "(8)", ROTORS,
    "Actuators: false = the paper's per-axis loss of effectiveness and saturation, \
     eqs. (8)-(9); true = an X quadrotor's four rotors (allocation, speed limits, motor \
     lag, per-rotor faults), which ignores effectiveness_*, fault_time, stuck_moment_*, \
     stuck_time and moment_limit_*." },
    scalar! { rotors.arm_length, flat!("arm_length"), "l", "", "m", Range::left_open(0.0, 10.0),
    ROTORS,
    "Rotor-level: distance l from the body centre to each rotor axis. Default: the \
     lee airframe (Lee et al. d = 0.315 m)." },
    scalar! { rotors.arm_angle, flat!("arm_angle"), "α", "", "rad",
    Range {
    min: 0.0,
    min_inclusive: false,
    max: core::f64::consts::FRAC_PI_2,
    max_inclusive: false,
    },
    ROTORS,
    "Rotor-level: angle α of the front arms from the body x axis (π/4 = symmetric \
     X); lever arms lx = l cos α, ly = l sin α." },
    scalar! { rotors.thrust_coefficient, flat!("thrust_coefficient"), "k_f", "", "N.s2/rad2",
    Range::left_open(0.0, 1.0), ROTORS,
    "Rotor-level: k_f, rotor thrust T = k_f ϖ²." },
    scalar! { rotors.drag_coefficient, flat!("drag_coefficient"), "k_m", "", "N.m.s2/rad2",
    Range::left_open(0.0, 1.0), ROTORS,
    "Rotor-level: k_m, rotor drag torque Q = k_m ϖ²." },
    scalar! { rotors.speed_min, flat!("rotor_speed_min"), "ϖ_min", "", "rad/s",
    Range::closed(0.0, MAX_SPEED), ROTORS,
    "Rotor-level: lower limit of every rotor speed." },
    scalar! { rotors.speed_max, flat!("rotor_speed_max"), "ϖ_max", "", "rad/s",
    Range::left_open(0.0, MAX_SPEED), ROTORS,
    "Rotor-level: upper limit of every rotor speed; above rotor_speed_min." },
    scalar! { rotors.time_constant, flat!("motor_time_constant"), "τ_m", "", "s",
    Range::closed(0.0, 10.0), ROTORS,
    "Rotor-level: τ_m of the first-order motor lag dϖ/dt = (ϖ_c − ϖ)/τ_m; 0 = no lag." },
    vector! { rotors.effectiveness, 4, flat!("rotor_effectiveness", "1", "2", "3", "4"), "e", "",
    "", Range::UNIT, ROTORS,
    "Rotor-level: remaining effectiveness of rotor {n} (thrust and torque) from its \
     fault time. Rotors: 1 front-right CCW, 2 rear-left CCW, 3 front-left CW, 4 \
     rear-right CW." },
    vector! { rotors.effectiveness_time, 4, flat!("rotor_fault_time", "1", "2", "3", "4"), "", "",
    "s", TIME, ROTORS,
    "Rotor-level: onset of rotor {n}'s loss of effectiveness." },
    count! { rotors.stuck_rotor, flat!("stuck_rotor"), "", "", Range::closed(0.0, 4.0), ROTORS,
    "Rotor-level: rotor (1-4) that keeps its speed from stuck_rotor_time; 0 = none." },
    scalar! { rotors.stuck_time, flat!("stuck_rotor_time"), "", "", "s", TIME, ROTORS,
    "Rotor-level: onset of the stuck rotor." },
    scalar! { sensors.gyro_noise, flat!("gyro_noise"), "σ_ω", "(S2)", "rad/s",
    Range::closed(0.0, 10.0), SENSORS,
    "Sensors: gyro white noise per plant step, 1 σ; 0 = off. A MEMS gyro at 1 kHz: about \
    0.002-0.015 (PX4 EKF2_GYR_NOISE 0.015).",
    Tuning { key: "gn", label: "gyro noise", min: 0.0, max: 0.05, step: 0.001 } },
    // rad·s^-3/2 has no FMI unit (base-unit exponents are integers): the unit is in the text.
    scalar! { sensors.gyro_bias_walk, flat!("gyro_bias_walk"), "σ_b", "(S1)", "",
    Range::closed(0.0, 1.0), SENSORS,
    "Sensors: gyro bias random walk in rad/s per √s; 0 = off (PX4 EKF2_GYR_B_NOISE 0.001)." },
    vector! { sensors.gyro_bias, 3, flat!("gyro_bias", "x", "y", "z"), "b(0)", "(S1)", "rad/s",
    Range::closed(-1.0, 1.0), SENSORS,
    "Sensors: gyro bias {n} at start." },
    scalar! { sensors.attitude_noise, flat!("attitude_noise"), "σ_γ", "(S4)", "rad",
    Range::closed(0.0, 1.0), SENSORS,
    "Sensors: attitude-estimate white noise per plant step, 1 σ; 0 = off.",
    Tuning { key: "an", label: "attitude noise", min: 0.0, max: 0.01, step: 0.0005 } },
    scalar! { sensors.estimator_lag, flat!("estimator_lag"), "τ_e", "(S3)", "s",
    Range::closed(0.0, 10.0), SENSORS,
    "Sensors: first-order lag of the attitude estimate; 0 = none." },
    count! { sensors.delay, flat!("sensor_delay"), "k", "(S5)", Range::closed(0.0, 32.0), SENSORS,
    "Sensors: plant steps of delay on the measured attitude and rates." },
    scalar! { sensors.gyro_quantum, flat!("gyro_quantum"), "", "(S2)", "rad/s",
    Range::closed(0.0, 1.0), SENSORS,
    "Sensors: gyro resolution (one LSB; ICM-20602 at ±2000 °/s: 1.06e-3); 0 = none." },
    scalar! { sensors.attitude_quantum, flat!("attitude_quantum"), "", "(S4)", "rad",
    Range::closed(0.0, 1.0), SENSORS,
    "Sensors: attitude-estimate resolution; 0 = none." },
    count! { sensors.seed, flat!("sensor_seed"), "", "", Range::closed(0.0, 4294967295.0),
    SENSORS, "Sensors: seed of the noise generator (a run is bit-reproducible)." },
];
