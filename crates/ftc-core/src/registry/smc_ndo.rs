//! [`SmcNdoParams`]: the Case 2 baseline (sliding mode + disturbance observer).

use super::{elements, flat, ours, registry_path, scalar, spec, tuning_opt, vector};
use super::{Param, Spec};
use crate::error::Range;
use crate::smc_ndo::SmcNdoParams;

/// The sensor-side entries of the baseline are ours.
const SMC: super::Origin = ours("not in the paper: the vehicle's motor lag and sensors");

/// Every parameter of [`SmcNdoParams`], in FMU order.
pub static SMC_NDO: [Param<SmcNdoParams>; 13] = [
    vector! { surface_slope, 3, flat!("surface_slope", "x", "y", "z"), "c_s", "", "1/s",
    Range::left_open(0.0, 1e6),
    ours("paper gives no SMC+NDO gains; paper-equivalent = the FTC's k1"),
    "c_s{n}, sliding-surface slope on the attitude error." },
    vector! { reaching_gain, 3, flat!("reaching_gain", "x", "y", "z"), "K", "", "1/s",
    Range::left_open(0.0, 1e6), ours("paper-equivalent = the FTC's k_a"),
    "K{n}, linear reaching gain on s." },
    vector! { switching_gain, 3, flat!("switching_gain", "x", "y", "z"), "k_sw", "", "rad/s2",
    Range::closed(0.0, 1e6), ours("boundary-layer switching term"),
    "k_sw{n}, switching gain of the boundary-layer term." },
    scalar! { boundary_layer, flat!("boundary_layer"), "φ", "", "rad/s", Range::left_open(0.0, 1e3),
    ours("tanh boundary layer"),
    "φ, boundary-layer width of tanh(s/φ)." },
    scalar! { observer_gain, flat!("observer_gain"), "L", "", "1/s", Range::closed(0.0, 1e5),
    ours("observer bandwidth well above the disturbance frequencies (Chen's NDO rule)"),
    "L, observer gain (bandwidth) of the disturbance observer." },
    vector! { inertia, 3, flat!("inertia", "xx", "yy", "zz"), "J*", "", "kg.m2",
    Range::left_open(0.0, 1e3), ours("the nominal J* (the baseline relies on it)"),
    "Nominal inertia J* the law and observer use, diagonal entry {n}." },
    vector! { inertia_products, 3, flat!("inertia", "xy", "xz", "yz"), "J*", "", "kg.m2",
    Range::closed(-1e3, 1e3), ours("nominal J* diagonal"),
    "Nominal inertia J*, product of inertia {n} (J12, J13, J23)." },
    scalar! { filter_time_constant, flat!("filter_time_constant"), "τ_f", "", "s",
    Range::left_open(0.0, 10.0), ours("same command filter as the FTC"),
    "Time constant of the command filter that gives ω̇r (same filter as the FTC)." },
    scalar! { actuator_time_constant, flat!("actuator_time_constant"), "τ_m", "", "s",
    Range::closed(0.0, 10.0), SMC,
    "The vehicle's motor time constant: K and L are held to tan 30°/(τ_m + the input \
    stage's delay + h/2); 0 = no cap (the paper's baseline)." },
    scalar! { input_stage.gyro_cutoff, flat!("gyro_cutoff"), "f_c", "(F1)", "Hz",
    Range::closed(0.0, 1e4), SMC,
    "Input stage: cut-off of the 2nd-order Butterworth gyro low-pass (PX4 IMU_GYRO_CUTOFF \
    40 Hz); 0 = off (the default: the paper's baseline has no filter)." },
    scalar! { input_stage.notch_frequency, flat!("notch_frequency"), "f_0", "(F2)", "Hz",
    Range::closed(0.0, 1e4), SMC,
    "Input stage: centre of the gyro notch (PX4 IMU_GYRO_NF0_FRQ); 0 = off (PX4's default)." },
    scalar! { input_stage.notch_bandwidth, flat!("notch_bandwidth"), "Δf", "(F2)", "Hz",
    Range::left_open(0.0, 1e4), SMC,
    "Input stage: bandwidth of the gyro notch (PX4 IMU_GYRO_NF0_BW 20 Hz)." },
    scalar! { input_stage.attitude_blend, flat!("attitude_blend"), "τ_c", "(F3)", "s",
    Range::closed(0.0, 10.0), SMC,
    "Input stage: time constant of the complementary filter that blends the attitude \
    estimate with the integrated filtered gyro; 0 = off." },
];

/// The baseline's sample time: the law has none, so its shells (FMU, simulator step) hold it.
pub const SMC_SAMPLE_TIME: Spec = Spec {
    name: "sample_time",
    elements: &["sample_time"],
    flat: &["sample_time"],
    symbol: "h",
    equation: "",
    unit: "s",
    description: "Controller sample time: a communication step is split into \
                  ceil(step/sample_time) updates.",
    range: Range::left_open(0.0, 1.0),
    tuning: None,
    origin: ours("sample time never given"),
};
