//! [`PlantParams`]: the attitude plant of eqs. (1)–(9), disturbance d of (3) included.

use super::{choice, count, elements, flat, registry_path, scalar, tuning_opt, vector};
use super::{Choices, Param, Tuning};
use crate::error::Range;
use crate::inertia::EccentricModel;
use crate::plant::{PlantParams, MAX_SUBSTEPS};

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
pub static PLANT: [Param<PlantParams>; 18] =
    [
        vector!(
            inertia,
            3,
            flat!("inertia", "xx", "yy", "zz"),
            "J*",
            "(3)",
            "kg.m2",
            Range::left_open(0.0, 1e3),
            "Nominal inertia J*, diagonal entry {n} (eq. 3). Default: Lee et al. multirotor."
        ),
        vector!(
            inertia_products,
            3,
            flat!("inertia", "xy", "xz", "yz"),
            "J*",
            "(3)",
            "kg.m2",
            Range::closed(-1e3, 1e3),
            "Nominal inertia J*, product of inertia {n} (matrix entries J12, J13, J23). \
         J* must be positive definite."
        ),
        scalar!(mass, flat!("mass"), "m", "(6)", "kg", Range::left_open(0.0, 1e4),
        "m, vehicle mass, used by ΔJ of eq. (6) and the thrust reading of eq. (7). Paper: 4.34."),
        vector!(
            com_offset,
            3,
            flat!("com_offset", "x", "y", "z"),
            "ρ̄",
            "(5)",
            "m",
            Range::closed(-1.0, 1.0),
            "CoM offset ρ̄ component {n} (Δx, Δy, Δz), eqs. (5)-(7). Paper Case 1: Δx = -0.04."
        ),
        scalar!(
            com_offset_time,
            flat!("com_offset_time"),
            "",
            "",
            "s",
            TIME,
            "When the CoM offset appears. Paper: 10 s."
        ),
        vector!(
            effectiveness,
            3,
            flat!("effectiveness", "x", "y", "z"),
            "l",
            "(8)",
            "",
            Range::UNIT,
            "Remaining effectiveness l{n} ∈ [0, 1] after fault_time (F of eq. 8). \
         Paper: 0.8, 0.83, 0.8."
        ),
        scalar!(
            fault_time,
            flat!("fault_time"),
            "",
            "",
            "s",
            TIME,
            "Onset of the loss-of-effectiveness fault. Paper: 5 s."
        ),
        vector!(
            stuck_moment,
            3,
            flat!("stuck_moment", "x", "y", "z"),
            "ū",
            "(8)",
            "N.m",
            Range::closed(-1e4, 1e4),
            "Stuck/bias moment ū{n} of eq. (8), active from stuck_time."
        ),
        scalar!(stuck_time, flat!("stuck_time"), "", "", "s", TIME, "Onset of the stuck fault."),
        vector!(
            moment_limit,
            3,
            flat!("moment_limit", "x", "y", "z"),
            "u_max",
            "(9)",
            "N.m",
            Range::left_open(0.0, 1e4),
            "Saturation limit u_max,{n} of eq. (9)."
        ),
        vector!(
            disturbance.amplitude,
            3,
            flat!("disturbance_amplitude", "x", "y", "z"),
            "A",
            "(3)",
            "N.m",
            Range::closed(0.0, 1e4),
            "Disturbance amplitude A{n} of d{n} = s·A·sin(ω t + φ), eq. (3). Paper: 2.5, 5.5, 5.5."
        ),
        vector!(
            disturbance.frequency,
            3,
            flat!("disturbance_frequency", "x", "y", "z"),
            "ω",
            "(3)",
            "rad/s",
            Range::closed(0.0, 1e4),
            "Disturbance angular frequency ω{n}. Paper: 3, 4, 4."
        ),
        vector!(
            disturbance.phase,
            3,
            flat!("disturbance_phase", "x", "y", "z"),
            "φ",
            "(3)",
            "rad",
            Range::closed(-1e3, 1e3),
            "Disturbance phase φ{n}. Paper: 0.2, -0.2, 0.2."
        ),
        scalar!(
            disturbance.scale,
            flat!("disturbance_scale"),
            "s_d",
            "(3)",
            "",
            Range::closed(0.0, 100.0),
            "s, one scale factor on all three disturbance amplitudes (1 = the paper's).",
            Tuning {
                key: "ds",
                label: "disturbance scale on d of (3)",
                min: 0.0,
                max: 3.0,
                step: 0.05
            }
        ),
        choice!(
            eccentric,
            flat!("eccentric_model"),
            "Λ",
            "(7)",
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
            }
        ),
        vector!(
            initial_attitude,
            3,
            flat!("initial", "roll", "pitch", "yaw"),
            "γ(0)",
            "(1)",
            "rad",
            Range::closed(-3.2, 3.2),
            "Initial Euler angle γ{n}(0). Paper: 0.017, 0.026, 0.017."
        ),
        vector!(
            initial_rates,
            3,
            flat!("initial", "p", "q", "r"),
            "ω(0)",
            "(3)",
            "rad/s",
            Range::closed(-100.0, 100.0),
            "Initial body rate ω{n}(0)."
        ),
        count!(
            substeps,
            flat!("substeps"),
            "",
            "",
            Range::closed(1.0, MAX_SUBSTEPS as f64),
            "RK4 substeps per communication step."
        ),
    ];
