//! [`FtcParams`]: the controller of Section 4, eqs. (17)–(43), RBF layers included.

use super::{choice, elements, flag, flat, registry_path, scalar, single, spec, tuning_opt};
use super::{ours, paper, vector, Origin};
use super::{Choices, Param, Tuning};
use crate::error::Range;
use crate::ftc::{FtcParams, Law, PenaltyMode, MOMENT_LIMIT_MAX, NOMINAL_GAIN_MAX};
use crate::nussbaum::CHI_MAX_LIMIT;

/// Every `hardened.*` entry: the hardened law is ours.
const HARDENED: Origin = ours("a repair of the hardened law, read only when law = hardened");
/// Every `ablation.*` entry.
const ABLATION: Origin =
    ours("switches that remove one mechanism each, for the ablations; all off in every preset");

const GAIN: Range = Range::left_open(0.0, 1e6);
const RATE: Range = Range::closed(0.0, 1e6);
const CENTRE: Range = Range::closed(-1e3, 1e3);
const WIDTH: Range = Range::left_open(1e-6, 1e6);

/// Directions of the penalty term of (28).
pub static PENALTY: Choices = Choices {
    name: "PenaltyMode",
    description: "Direction of the penalty term of eq. (28)",
    items: &[
        ("as_printed", "As printed: -lΓ Γ̂ (pᵀκ̂c) on every axis"),
        ("signed", "Ours: -lΓ sign(z1i) Γ̂i (pᵀκ̂c), back toward the inside"),
    ],
};

/// The control laws.
pub static LAW: Choices = Choices {
    name: "Law",
    description: "Which control law",
    items: &[
        ("paper", "The paper's law, eqs. (17)-(43), as printed"),
        ("hardened", "The paper's structure with the engineering repairs (docs/paper-map.md)"),
    ],
};

/// The RBF layers' centres and widths: in the FMU their elements alternate node by node
/// (centre 1, width 1, centre 2, …), the order their value references were first published in.
pub const FTC_INTERLEAVED: [(&str, &str); 2] =
    [("critic_rbf.centres", "critic_rbf.widths"), ("actor_rbf.centres", "actor_rbf.widths")];

/// Every parameter of [`FtcParams`], in FMU order but for [`FTC_INTERLEAVED`] (later
/// additions at the end, so value references stay).
pub static FTC: [Param<FtcParams>; 78] = [
    vector! { k1, 3, flat!("k1", "x", "y", "z"), "k₁", "(28)", "1/s", GAIN, paper("Section 6"),
    "k1 (diagonal entry {n}), attitude gain of the virtual control, eq. (28). Paper: 1.23. \
    Paper law only (hardened: hardened_attitude_gain).",
    Tuning { key: "k1", label: "attitude gain", min: 0.1, max: 10.0, step: 0.01 } },
    scalar! { ka, flat!("ka"), "k_a", "(41)", "1/s", GAIN, paper("Section 6"),
    "k_a, rate-error gain in ω_a, eq. (41). Paper: 1.23. Paper law only (hardened: \
    hardened_rate_gain).",
    Tuning { key: "ka", label: "rate-error gain", min: 0.1, max: 20.0, step: 0.01 } },
    scalar! { kn, flat!("kn"), "k_N", "(41)", "", GAIN, paper("Section 6"),
    "k_N, Nussbaum adaptation gain, eq. (41). Paper: 0.8. Paper law only (hardened: \
    hardened_adaptation_gain).",
    Tuning { key: "kN", label: "Nussbaum adaptation gain", min: 0.01, max: 5.0, step: 0.01 } },
    scalar! { eta, flat!("eta"), "η", "(41)", "", RATE, paper("Section 6"),
    "η, adaptation rate of ĥ, eq. (41). Paper: 0.5." },
    scalar! { h_leakage, flat!("h_leakage"), "l_ĥ", "(41)", "", RATE, ours("leakage l_ĥ not given"),
    "l_ĥ, leakage of ĥ, eq. (41). Paper silent; ours." },
    scalar! { k_vartheta, flat!("k_vartheta"), "k_ϑ", "(41)", "", Range::left_open(0.0, 1e3),
    ours("k_ϑ not given"),
    "k_ϑ in ϑ = k_ϑ/(1 + ‖𝔖‖∞), eq. (41). Paper silent; ours." },
    scalar! { ell_gamma, flat!("ell_gamma"), "ℓ_Γ", "(28)", "", RATE, paper("Section 6"),
    "lΓ, penalty gain, eq. (28). Paper: 0.15. Paper law only (hardened: \
    hardened_penalty_gain).",
    Tuning { key: "lG", label: "constraint penalty gain", min: 0.0, max: 5.0, step: 0.01 } },
    vector! { c_kappa, 3, flat!("c_kappa", "x", "y", "z"), "c_κ", "(18)", "",
    Range::left_open(0.0, 1e3), paper("Section 6"),
    "c_κ{n}, reward threshold on z1{n}², eq. (18). Paper: 0.23.",
    Tuning { key: "cK", label: "reward threshold on z₁²", min: 0.01, max: 1.0, step: 0.01 } },
    vector! { kb, 3, flat!("kb", "x", "y", "z"), "k_b", "(18)", "rad", Range::left_open(0.0, 1e3),
    ours("k_b not given; puts the boundary above the references"),
    "k_b{n} in z1{n} = γ{n}/k_b{n}; the boundary is |γ{n}| < k_b{n}·√c_κ{n}. \
    Paper silent; ours.",
    Tuning {
    key: "kb",
    label: "constraint scale (z₁ = γ/k_b)",
    min: 0.05,
    max: 1.0,
    step: 0.01
    } },
    scalar! { discount, flat!("discount"), "λ", "(17)", "", Range::OPEN_UNIT, paper("Section 6"),
    "λ, discount factor, eq. (17). Paper: 0.97. Paper law only (hardened: hardened_discount)."
    },
    scalar! { interval, flat!("interval"), "T", "(17)", "s", Range::left_open(0.0, 100.0),
       ours("T not given"),
       "T, integral reinforcement interval, eq. (17); T/sample_time must lie in [1, 1024]. \
    Paper silent; ours." },
    scalar! { critic_rate, flat!("critic_rate"), "Λ_c", "(25)", "", RATE, paper("Section 6 (Λc)"),
       "Λc, critic learning rate, eq. (25). Paper: 0.75. Paper law only (hardened: \
    hardened_critic_rate)." },
    scalar! { critic_leakage, flat!("critic_leakage"), "ℓ_c", "(25)", "", RATE,
    ours("ℓc not given"),
    "lc, critic leakage, eq. (25). Paper silent; ours." },
    scalar! { eta_kappa, flat!("eta_kappa"), "η_κ", "(25)", "", RATE, paper("Section 6 (ηκ = Λc)"),
    "η_κ, rate of κ̂c, eq. (25). Paper: 0.75." },
    scalar! { kappa_leakage, flat!("kappa_leakage"), "l_κ", "(25)", "", RATE,
    ours("l_κ not given (κ̂c reading of (25), docs/readings.md)"),
    "l_κ, rate at which κ̂c tracks the measured interval cost, eq. (25). Paper silent; ours." },
    scalar! { actor_rate, flat!("actor_rate"), "Λ_a", "(43)", "", RATE, paper("Section 6 (Λa)"),
    "Λa, actor learning rate, eq. (43). Paper: 0.82." },
    scalar! { actor_leakage, flat!("actor_leakage"), "k_a", "(43)", "", RATE,
    paper("Eq. (43): k_a reused"),
    "Actor leakage, written k_a in eq. (43). Paper: 1.23." },
    vector! { critic_rbf.centres, 7, flat!("critic_rbf_centre", "1", "2", "3", "4", "5", "6", "7"),
    "c_j", "(21)", "", CENTRE, paper("Section 6: centres and b"),
    "Centre c{n} of node {n} of Hc, eq. (21) (repeated on the 3 inputs). Paper: -1.5…1.5." },
    vector! { critic_rbf.widths, 7, flat!("critic_rbf_width", "1", "2", "3", "4", "5", "6", "7"),
       "b_j", "(21)", "", WIDTH, paper("Section 6: centres and b"),
       "Width b{n} of node {n} of Hc, exp(-‖x - c‖²/b²), eq. (21). Paper: 10. Paper law only \
    (hardened: hardened_critic_width)." },
    vector! { actor_rbf.centres, 7, flat!("actor_rbf_centre", "1", "2", "3", "4", "5", "6", "7"),
    "c_j", "(38)", "", CENTRE, paper("Section 6: centres and b"),
    "Centre c{n} of node {n} of φa, eq. (38) (repeated on the 3 inputs). Paper: -1.5…1.5." },
    vector! { actor_rbf.widths, 7, flat!("actor_rbf_width", "1", "2", "3", "4", "5", "6", "7"),
    "b_j", "(38)", "", WIDTH, paper("Section 6: centres and b"),
    "Width b{n} of node {n} of φa, exp(-‖x - c‖²/b²), eq. (38). Paper: 10." },
    scalar! { filter_time_constant, flat!("filter_time_constant"), "τ_f", "", "s",
    Range::left_open(0.0, 10.0), ours("ω̇c is not available; first-order command filter"),
    "τf, time constant of the command filter that gives ω̇c. Ours." },
    scalar! { chi_max, flat!("chi_max"), "χ_max", "(41)", "", Range::left_open(0.0, CHI_MAX_LIMIT),
    ours("projection bound keeping N(χ) finite"),
    "χ_max, projection bound that keeps χ and N(χ) finite. Ours." },
    // The tighter bound |χᵢ(0)| ≤ χ_max is the cross-field check in `FtcParams::validate`.
    vector! { chi_initial, 3, flat!("chi_initial", "x", "y", "z"), "χ(0)", "(41)", "",
    Range::closed(-CHI_MAX_LIMIT, CHI_MAX_LIMIT), paper("Lemma 1: χ(0) = 0"),
    "χ{n}(0); Lemma 1 requires 0. Must lie in [-chi_max, chi_max]." },
    scalar! { h_initial, flat!("h_initial"), "ĥ(0)", "(41)", "", Range::closed(0.0, 1e6),
    ours("ĥ(0) not given"),
    "ĥ(0)." },
    scalar! { sample_time, flat!("sample_time"), "h", "", "s", Range::left_open(0.0, 1.0),
       ours("sample time never given"),
       "Controller sample time h. A communication step is split into n = ceil(step/h) \
    updates of step/n; the critic delay line holds T/(step/n) samples." },
    flag! { constraint_enabled, flat!("constraint_enabled"), "", "(28)",
       paper("Section 6, Case 2: on; off is the control group"),
       "State-constraint mechanism (critic and penalty) on. false = Case 2's unconstrained \
    control group." },
    choice! { penalty, flat!("penalty"), "", "(28)",
    paper("Eq. (28) as printed; signed is the alternative"),
    "Direction of the penalty term of eq. (28): 1 = as printed, 2 = signed (ours).",
    &PENALTY,
    |p| match p.penalty { PenaltyMode::AsPrinted => 0, PenaltyMode::Signed => 1 },
    |p, i| p.penalty = if i == 1 { PenaltyMode::Signed } else { PenaltyMode::AsPrinted } },
    choice! { law, flat!("law"), "", "",
    paper("Eqs. (17)-(43): `paper` is the printed law; `hardened` (ours) adds repairs"),
    "Control law: 1 = paper (eqs. (17)-(43) as printed), 2 = hardened (the paper's \
    structure with the repairs of docs/paper-map.md). The hardened law brings its own \
    gains (the hardened_* parameters; k1, ka, kn, ell_gamma, discount, critic_rate, the \
    critic widths and penalty are read by the paper law only): set only the vehicle's \
    moment_limit (required, the authority about hover), nominal_inertia and \
    actuator_time_constant. Under hardened, validate refuses nominal_inertia = 0 (unset) and \
    actuator_time_constant = 0 unless ideal_actuators = true says the motors have no lag.",
    &LAW,
    |p| match p.law { Law::Paper => 0, Law::Hardened => 1 },
    |p, i| p.law = if i == 1 { Law::Hardened } else { Law::Paper } },
    vector! { moment_limit, 3, flat!("moment_limit", "x", "y", "z"), "u_max", "(9)", "N.m",
    Range::left_open(0.0, MOMENT_LIMIT_MAX),
    ours("the controller's output limit; above u_max, so inactive in the paper presets"),
    "Limit on the commanded moment {n}: the output never exceeds it (both laws)." },
    vector! { nominal_inertia, 3, flat!("nominal_inertia", "x", "y", "z"), "J₀", "(3)", "kg.m2",
    Range::closed(0.0, 1e3), ours("used only by the hardened law's gain scaling"),
    "Nominal inertia J₀ entry {n}, from which the hardened law scales its gains. 0 = unset \
    (the default): law = hardened refuses it." },
    flag! { hardened.anti_windup, flat!("hardened_anti_windup"), "", "(41)", HARDENED,
    "Hardened repair: χ, Ŵa and ĥ held while the command is at its limit." },
    flag! { hardened.nussbaum_start, flat!("hardened_nussbaum_start"), "", "(15)", HARDENED,
    "Hardened repair: χ(0) = χ₀ with N(χ₀) = hardened_nominal_gain." },
    flag! { hardened.nussbaum_lobe, flat!("hardened_nussbaum_lobe"), "", "(15)", HARDENED,
    "Hardened repair: χ kept on the first lobe of N, where N > 0 and rises with χ." },
    flag! { hardened.chi_dead_zone, flat!("hardened_chi_dead_zone"), "", "(41)", HARDENED,
    "Hardened repair: χ and ĥ frozen while |z₃| is inside the dead zone." },
    flag! { hardened.critic_projection, flat!("hardened_critic_projection"), "", "(22)", HARDENED,
    "Hardened repair: Γ̂ ≥ 0 by projection of the critic weights." },
    flag! { hardened.critic_scaling, flat!("hardened_critic_scaling"), "", "(28)", HARDENED,
    "Hardened repair: penalty signed and scaled to the constraint boundary." },
    flag! { hardened.gain_scaling, flat!("hardened_gain_scaling"), "", "(41)", HARDENED,
    "Hardened repair: τ = J₀ N(χ) ω_a, gains as bandwidths, χ̇ scaled by J₀/u_max." },
    scalar! { hardened.nominal_gain, flat!("hardened_nominal_gain"), "N(χ₀)", "(15)", "",
    Range::left_open(0.0, NOMINAL_GAIN_MAX), HARDENED,
    "Hardened law: the Nussbaum gain at start, N(χ₀)." },
    scalar! { hardened.max_gain, flat!("hardened_max_gain"), "N_max", "(15)", "",
    Range::left_open(0.0, NOMINAL_GAIN_MAX), HARDENED,
    "Hardened law: N at the top of the lobe; not below hardened_nominal_gain." },
    scalar! { hardened.dead_zone, flat!("hardened_dead_zone"), "", "(41)", "rad/s",
    Range::closed(0.0, 1e3), HARDENED,
    "Hardened law: dead zone on |z₃ᵢ| for the χ and ĥ laws." },
    flag! { ablation.no_gamma_in_actor, flat!("ablation_no_gamma_in_actor"), "", "(43)", ABLATION,
    "Ablation: Γ̂ left out of the actor's error term of (42)-(43)." },
    flag! { ablation.no_actor, flat!("ablation_no_actor"), "", "(39)", ABLATION,
    "Ablation: no actor (f̂ = 0, Ŵa held at 0)." },
    flag! { ablation.no_adaptive_bound, flat!("ablation_no_adaptive_bound"), "", "(41)", ABLATION,
    "Ablation: ĥ held at ĥ(0) and the tanh robust term removed." },
    scalar! { ablation.fixed_gain, flat!("ablation_fixed_gain"), "", "(41)", "",
    Range::closed(0.0, 1e6), ABLATION,
    "Ablation: N(χ) replaced by this constant gain when > 0 (χ held); 0 = off." },
    scalar! { hardened.reward_margin, flat!("hardened_reward_margin"), "m", "(18)", "",
       Range::closed(0.0, 1.0), HARDENED,
       "Hardened law (critic_scaling): the reward κ rises from 0 at |γ| = m·b to 1 at b; 1 = as \
    printed." },
    vector! { hardened.attitude_gain, 3, flat!("hardened_attitude_gain", "x", "y", "z"), "k₁",
       "(28)", "1/s", GAIN, HARDENED,
       "Hardened law: k1 (entry {n}) of eq. (28), an attitude bandwidth with \
    hardened_gain_scaling." },
    vector! { hardened.rate_gain, 3, flat!("hardened_rate_gain", "x", "y", "z"), "k_a", "(41)",
    "1/s", GAIN, HARDENED,
    "Hardened law: k_a of eq. (41) on axis {n}, a rate bandwidth with hardened_gain_scaling." },
    scalar! { hardened.adaptation_gain, flat!("hardened_adaptation_gain"), "k_N", "(41)", "", GAIN,
    HARDENED,
    "Hardened law: k_N of eq. (41); χ̇ in fractions of the authority with gain scaling." },
    scalar! { hardened.penalty_gain, flat!("hardened_penalty_gain"), "ℓ_Γ", "(28)", "", RATE,
    HARDENED,
    "Hardened law: lΓ of eq. (28); 1 = the largest penalty is k1·b." },
    scalar! { hardened.discount, flat!("hardened_discount"), "λ", "(17)", "", Range::OPEN_UNIT,
    HARDENED,
    "Hardened law: λ, discount factor of eq. (17)." },
    scalar! { hardened.critic_rate, flat!("hardened_critic_rate"), "Λ_c", "(25)", "", RATE,
    HARDENED,
    "Hardened law: Λc, critic learning rate of eq. (25)." },
    scalar! { hardened.critic_width, flat!("hardened_critic_width"), "b_j", "(21)", "", WIDTH,
    HARDENED,
    "Hardened law: width of every Hc node of eq. (21), in units of the boundary." },
    scalar! { actuator_time_constant, flat!("actuator_time_constant"), "τ_m", "", "s",
       Range::closed(0.0, 10.0),
       ours("the vehicle's motor lag, read by the hardened law; the paper has none"),
       "The vehicle's motor time constant τ_m; the hardened law bounds its rate gain by the \
    phase margin this lag leaves. 0 = unset: law = hardened refuses it unless \
    ideal_actuators = true." },
    flag! { hardened.actuator_bandwidth, flat!("hardened_actuator_bandwidth"), "", "(41)", HARDENED,
       "Hardened repair: k_a (and k1 with it) within the phase margin the motor lag leaves, \
    N(χ) capped where half of it is left, robust slope at most 0.25 k_a." },
    scalar! { hardened.phase_margin, flat!("hardened_phase_margin"), "φ", "(41)", "",
       Range::left_open(0.0, 89.0), HARDENED,
       "Hardened law: the rate loop's phase margin at the nominal gain, in degrees \
    (actuator_bandwidth)." },
    flag! { hardened.gain_return, flat!("hardened_gain_return"), "", "(41)", HARDENED,
    "Hardened repair: χ̇ gets -σ(χ - χ0), so N comes back to its start." },
    scalar! { hardened.gain_return_rate, flat!("hardened_gain_return_rate"), "σ", "(41)", "1/s",
    Range::closed(0.0, 1e3), HARDENED,
    "Hardened law: σ of gain_return." },
    flag! { hardened.allocation_limit, flat!("hardened_allocation_limit"), "", "(9)", HARDENED,
       "Hardened repair: |τx|/ux + |τy|/uy ≤ 1 with roll and pitch first, yaw gets what is \
    left (the rotors' limit about hover). Off by default (a moment-level plant); on for a \
    rotor vehicle." },
    flag! { hardened.reference_shaping, flat!("hardened_reference_shaping"), "", "(28)", HARDENED,
       "Hardened repair: the reference passes a model (s + ω_r)³ from the measured attitude; \
    feedforward J0·(r̈ + τ_m·r⃛); yaw error wrapped." },
    scalar! { hardened.reference_bandwidth, flat!("hardened_reference_bandwidth"), "ω_r", "(28)",
       "1/s", Range::left_open(0.0, 1e3), HARDENED,
       "Hardened law: ω_r of reference_shaping, at most 1/actuator_time_constant and sized \
    to the authority." },
    flag! { hardened.disturbance_observer, flat!("hardened_disturbance_observer"), "", "(41)",
       HARDENED,
       "Hardened repair: an observer of J0·ω' = τ_a - ω×J0·ω + d (τ_a: the command through \
    the motor lag) and τ less its estimate d̂." },
    scalar! { hardened.observer_bandwidth, flat!("hardened_observer_bandwidth"), "L", "(41)", "1/s",
    Range::left_open(0.0, 1e3), HARDENED,
    "Hardened law: the disturbance observer's bandwidth, at most 1/τ of the lag left in the \
    rate loop and 0.5/sample_time." },
    scalar! { hardened.disturbance_share, flat!("hardened_disturbance_share"), "", "(41)", "",
    Range::UNIT, HARDENED,
    "Hardened law: largest |d̂| as a share of moment_limit." },
    flag! { hardened.reference_governor, flat!("hardened_reference_governor"), "", "(28)", HARDENED,
       "Hardened repair (with reference_shaping and the constraint on): the reference model's \
    target kept within ±0.95·b, so a reference outside the set is held inside it." },
    flag! { hardened.saturation_feedback, flat!("hardened_saturation_feedback"), "", "(41)",
       HARDENED,
       "Hardened repair (with anti_windup): connect the inputs Mx_allocated, My_allocated, \
    Mz_allocated to the moment your allocator realised from this controller's last Mx, My, Mz \
    (before rotor faults and motor lag; QuadrotorPlant's outputs of the same names, PX4's \
    achieved torque setpoint) and set true: an axis whose allocated moment fell short of the \
    command by more than 0.1 % of moment_limit counts as saturated, so χ, Ŵa and ĥ do not \
    wind up. false = not connected, the inputs are ignored." },
    flag! { hardened.motor_lead, flat!("hardened_motor_lead"), "", "(41)", HARDENED,
       "Hardened repair: the rate feedback passes a lead (1 + τ_m·s)/(1 + τ_d·s) that cancels \
    the motor lag, so the rate gain is bounded by τ_d instead of actuator_time_constant." },
    scalar! { hardened.lead_cutoff, flat!("hardened_lead_cutoff"), "", "(41)", "Hz",
    Range::left_open(0.0, 1e4), HARDENED,
    "Hardened law: cut-off of the motor lead's derivative filter, τ_d = 1/(2π·cutoff)." },
    flag! { hardened.reward_past_reference, flat!("hardened_reward_past_reference"), "",
       "(18)", HARDENED,
       "Hardened repair (with critic_scaling): for a reference inside the set the reward rises \
    from halfway between it and the boundary, so holding it is not penalised (no bias)." },
    flag! { ideal_actuators, flat!("ideal_actuators"), "", "", ours("a moment-level plant"),
       "The motors respond at once: actuator_time_constant = 0 on purpose (a moment-level \
    plant such as the paper's). false: law = hardened refuses actuator_time_constant = 0 as \
    a value left unset." },
    scalar! { hardened.lead_max_gain, flat!("hardened_lead_max_gain"), "G", "(41)", "",
    Range::closed(1.0, 100.0), HARDENED,
    "Hardened law: the motor lead's largest high-frequency gain, τ_d ≥ τ_m/G (the lead \
    multiplies measurement noise by τ_m/τ_d; docs/paper-map.md, Input stage)." },
    flag! { hardened.yaw_bound, flat!("hardened_yaw_bound"), "", "(28)", HARDENED,
       "Hardened law: the heading is constrained too (governor, critic, penalty on yaw). Off: \
    roll and pitch only, so the vehicle can turn." },
    scalar! { hardened.input_stage.gyro_cutoff, flat!("hardened_gyro_cutoff"), "f_c", "(F1)",
    "Hz", Range::closed(0.0, 1e4), HARDENED,
    "Input stage: cut-off of the 2nd-order Butterworth gyro low-pass (PX4 IMU_GYRO_CUTOFF \
    40 Hz); 0 = off. Below half the sample rate." },
    scalar! { hardened.input_stage.notch_frequency, flat!("hardened_notch_frequency"), "f_0",
    "(F2)", "Hz", Range::closed(0.0, 1e4), HARDENED,
    "Input stage: centre of the gyro notch (PX4 IMU_GYRO_NF0_FRQ); 0 = off (PX4's default)." },
    scalar! { hardened.input_stage.notch_bandwidth, flat!("hardened_notch_bandwidth"), "Δf",
    "(F2)", "Hz", Range::left_open(0.0, 1e4), HARDENED,
    "Input stage: bandwidth of the gyro notch (PX4 IMU_GYRO_NF0_BW 20 Hz)." },
    scalar! { hardened.input_stage.attitude_blend, flat!("hardened_attitude_blend"), "τ_c",
    "(F3)", "s", Range::closed(0.0, 10.0), HARDENED,
    "Input stage: time constant of the complementary filter that blends the attitude \
    estimate with the integrated filtered gyro; 0 = off." },
    scalar! { hardened.gyro_noise, flat!("hardened_gyro_noise"), "σ_ω", "(N1)", "rad/s",
    Range::closed(0.0, 10.0), HARDENED,
    "Hardened law: the gyro's white noise per sample (1 σ) the gains are sized for: each \
    axis's rate gain and observer bandwidth are capped so that this noise, through the input \
    stage and the lead, moves the command by at most hardened_noise_variation limits per \
    second (docs/paper-map.md, Input stage). Default 0.01, a MEMS gyro at 1 kHz; 0 = no cap." },
    scalar! { hardened.noise_variation, flat!("hardened_noise_variation"), "V", "(N1)", "1/s",
    Range::left_open(0.0, 1e6), HARDENED,
    "Hardened law: the command variation Σ|Δτ|/(u·T) the gyro noise may cause per axis \
    (limits per second)." },
];
