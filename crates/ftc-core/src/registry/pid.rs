//! [`PidParams`]: the PX4-style cascaded PID baseline.

use super::{elements, flat, ours, registry_path, scalar, spec, tuning_opt, vector, Origin};
use super::{Param, Tuning};
use crate::error::Range;
use crate::pid::PidParams;

/// The PID baseline is not in the paper.
const PX4: Origin = ours("PX4-style baseline, not in the paper");

/// Every parameter of [`PidParams`], in FMU order.
pub static PID: [Param<PidParams>; 17] = [
    vector! { attitude_gain, 3, flat!("attitude_gain", "x", "y", "z"), "K_att", "(P1)", "1/s",
    Range::left_open(0.0, 1e4), PX4,
    "K_att{n}, attitude P gain (attitude-loop bandwidth).",
    Tuning { key: "katt", label: "attitude gain", min: 0.5, max: 40.0, step: 0.1 } },
    vector! { rate_p, 3, flat!("rate_p", "x", "y", "z"), "K_p", "(P4)", "1/s",
    Range::left_open(0.0, 1e5), PX4,
    "K_p{n}, rate P gain (rate-loop bandwidth).",
    Tuning { key: "kp", label: "rate P gain", min: 1.0, max: 200.0, step: 0.5 } },
    vector! { rate_i, 3, flat!("rate_i", "x", "y", "z"), "K_i", "(P5)", "1/s2",
    Range::closed(0.0, 1e7), PX4,
    "K_i{n}, rate I gain.",
    Tuning { key: "ki", label: "rate I gain", min: 0.0, max: 2000.0, step: 1.0 } },
    vector! { rate_d, 3, flat!("rate_d", "x", "y", "z"), "K_d", "(P4)", "",
    Range::closed(0.0, 100.0), PX4,
    "K_d{n}, rate D gain on the filtered measured angular acceleration.",
    Tuning { key: "kd", label: "rate D gain", min: 0.0, max: 2.0, step: 0.01 } },
    scalar! { derivative_cutoff, flat!("derivative_cutoff"), "f_d", "(P3)", "Hz",
    Range::left_open(0.0, 1e5), PX4,
    "f_d, cutoff frequency of the low-pass on the measured angular acceleration." },
    vector! { rate_limit, 3, flat!("rate_limit", "x", "y", "z"), "ω̄", "(P1)", "rad/s",
    Range::left_open(0.0, 1e3), PX4,
    "ω̄{n}, limit of the body-rate setpoint." },
    scalar! { integrator_limit, flat!("integrator_limit"), "f_I", "(P5)", "", Range::UNIT, PX4,
    "f_I, the integrator limit as a fraction of the moment limit." },
    vector! { moment_limit, 3, flat!("moment_limit", "x", "y", "z"), "u_max", "(P4)", "N.m",
    Range::left_open(0.0, 1e4), PX4,
    "u_max{n}, output limit (the airframe's moment authority about hover)." },
    vector! { inertia, 3, flat!("inertia", "xx", "yy", "zz"), "J*", "(P4)", "kg.m2",
    Range::left_open(0.0, 1e3), PX4,
    "Nominal inertia J* the law uses, diagonal entry {n}." },
    vector! { inertia_products, 3, flat!("inertia", "xy", "xz", "yz"), "J*", "(P4)", "kg.m2",
    Range::closed(-1e3, 1e3), PX4,
    "Nominal inertia J*, product of inertia {n} (J12, J13, J23)." },
    scalar! { actuator_time_constant, flat!("actuator_time_constant"), "τ_m", "(P4)", "s",
    Range::closed(0.0, 10.0), PX4,
    "The vehicle's motor time constant: K_p is held to tan 30°/(τ_m + the input stage's \
    delay + h/2), the rate bandwidth ftc airframe check prints (K_att scaled with it, K_i by \
    its square); 0 = no cap." },
    scalar! { input_stage.gyro_cutoff, flat!("gyro_cutoff"), "f_c", "(F1)", "Hz",
    Range::closed(0.0, 1e4), PX4,
    "Input stage: cut-off of the 2nd-order Butterworth gyro low-pass (PX4 IMU_GYRO_CUTOFF \
    40 Hz); 0 = off. Below half the sample rate." },
    scalar! { input_stage.notch_frequency, flat!("notch_frequency"), "f_0", "(F2)", "Hz",
    Range::closed(0.0, 1e4), PX4,
    "Input stage: centre of the gyro notch (PX4 IMU_GYRO_NF0_FRQ); 0 = off (PX4's default)." },
    scalar! { input_stage.notch_bandwidth, flat!("notch_bandwidth"), "Δf", "(F2)", "Hz",
    Range::left_open(0.0, 1e4), PX4,
    "Input stage: bandwidth of the gyro notch (PX4 IMU_GYRO_NF0_BW 20 Hz)." },
    scalar! { input_stage.attitude_blend, flat!("attitude_blend"), "τ_c", "(F3)", "s",
    Range::closed(0.0, 10.0), PX4,
    "Input stage: time constant of the complementary filter that blends the attitude \
    estimate with the integrated filtered gyro; 0 = off." },
    scalar! { gyro_noise, flat!("gyro_noise"), "σ_ω", "(N1)", "rad/s",
    Range::closed(0.0, 10.0), PX4,
    "The gyro's white noise per sample (1 σ) the gains are sized for: where gyro noise \
    through the input stage would move the command by more than noise_variation limits per \
    second, K_att, K_p and K_d are scaled down together, K_i by the square (docs/paper-map.md, \
    Input stage). Default 0.01, a MEMS gyro at 1 kHz; 0 = no cap." },
    scalar! { noise_variation, flat!("noise_variation"), "V", "(N1)", "1/s",
    Range::left_open(0.0, 1e6), PX4,
    "The command variation Σ|Δτ|/(u·T) the gyro noise may cause per axis (limits per second)." },
];

/// The PID's sample time: like the SMC+NDO law it has none of its own, so its shells hold it
/// (the same entry).
pub const PID_SAMPLE_TIME: super::Spec = super::SMC_SAMPLE_TIME;
