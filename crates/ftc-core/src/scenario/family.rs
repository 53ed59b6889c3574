//! The vehicle family: each airframe file flown by the family recipe (hardened law for its
//! plant, disturbance scaled to its hover authority, a seeded rotor fault, a CoM shift scaled
//! by arm length), and the per-plant controller defaults the recipe and the page share.

use super::presets::ftc;
use super::*;

/// Scenario suffixes of the vehicle-family presets `family-<airframe>-<scenario>`.
pub const FAMILY_SCENARIOS: [&str; 5] = ["nominal", "rotor30", "rotor50", "com-shift", "roll-step"];

/// Disturbance amplitude as a fraction of the hover moment authority, on every airframe.
/// The paper's 2.5–5.5 N·m do not fit even `lee` at rotor level: its yaw authority at hover
/// is 4 c_τf (m g/4) ≈ 0.035 N·m, so d₃ = 5.5 N·m would be 160 times what the rotors can hold.
pub const FAMILY_DISTURBANCE_FRACTION: f64 = 0.1;

/// Horizon of the family presets (s): the paper's profile up to its second switch and 2 s
/// after it.
pub const FAMILY_DURATION: f64 = 10.0;

/// One fixed seed per airframe for the rotor-fault time and rotor.
fn family_seed(a: Airframe) -> u64 {
    match a {
        Airframe::Crazyflie => 0x0c4a_f11e,
        Airframe::Small => 0x5a11_0001,
        Airframe::Iris => 0x1415_0002,
        Airframe::Lee => 0x1ee0_0003,
    }
}

/// SplitMix64 (Steele, Lea, Flood 2014): one pseudo-random draw from a seed.
fn splitmix64(seed: u64) -> u64 {
    let mut z = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The pseudo-random rotor fault of an airframe: rotor index 0–3 and onset time in
/// [3, 7) s (after the 2 s transient, before the 8 s reference switch ends the window).
pub fn family_rotor_fault(a: Airframe) -> (usize, f64) {
    rotor_fault_from(family_seed(a))
}

/// The rotor fault drawn from `seed`: rotor 0–3, onset in [3, 7) s (ms resolution).
fn rotor_fault_from(seed: u64) -> (usize, f64) {
    let r = splitmix64(seed);
    let rotor = (r & 3) as usize;
    let u = (r >> 11) as f64 / (1u64 << 53) as f64;
    (rotor, 3.0 + crate::math::round(4000.0 * u) / 1000.0)
}

/// The disturbance of an airframe's family presets: the paper's frequencies and phases,
/// amplitudes [`FAMILY_DISTURBANCE_FRACTION`] of the hover moment authority per axis.
pub fn family_disturbance(a: Airframe) -> crate::disturbance::Disturbance {
    let m = a.moment_authority();
    family_disturbance_for([m[0], m[1], m[2]])
}

/// [`family_disturbance`] for a hover moment authority `m` (N·m).
pub fn family_disturbance_for(m: [f64; 3]) -> crate::disturbance::Disturbance {
    use crate::disturbance::Disturbance;
    let f = FAMILY_DISTURBANCE_FRACTION;
    Disturbance { amplitude: [f * m[0], f * m[1], f * m[2]], scale: 1.0, ..Disturbance::default() }
}

/// CoM shift of an airframe (m, along x): the paper's Case 2 offset scaled by arm length.
pub fn family_com_shift(a: Airframe) -> f64 {
    CASE2_OFFSET * a.rotors().arm_length / Airframe::Lee.rotors().arm_length
}

fn roll_step_reference() -> ReferenceProfile {
    // One point always fits in a StepList (MAX_STEPS ≥ 1).
    let roll = match StepList::from_slice(&[(1.0, 0.087)]) {
        Some(steps) => Signal::Steps { initial: 0.0, steps },
        None => Signal::Constant { value: 0.0 },
    };
    ReferenceProfile {
        roll,
        pitch: Signal::Constant { value: 0.0 },
        yaw: Signal::Constant { value: 0.0 },
    }
}

/// The checked-in file of a family airframe (`examples/airframes/<id>.json`).
pub fn family_airframe_json(a: Airframe) -> &'static str {
    match a {
        Airframe::Crazyflie => include_str!("../../../../examples/airframes/crazyflie.json"),
        Airframe::Small => include_str!("../../../../examples/airframes/small.json"),
        Airframe::Iris => include_str!("../../../../examples/airframes/iris.json"),
        Airframe::Lee => include_str!("../../../../examples/airframes/lee.json"),
    }
}

/// A family airframe's plant, from its file.
fn family_airframe(a: Airframe) -> Result<PlantParams, AirframeError> {
    AirframeSpec::from_json(family_airframe_json(a))?.plant_params()
}

/// The hardened law for a plant: gains from its nominal inertia J*, its moment limit, and on
/// a rotor-level plant the motor time constant and the allocation-shaped limit (the law the
/// family presets fly; on the paper's plant, the `hardened-*` presets' law).
pub fn hardened_for(plant: &PlantParams) -> FtcParams {
    // The rate loop's bandwidth is capped by the motor lag (the moment-level plant has none);
    // the rotors' authority is shared between the axes, so the limit is the allocation's.
    let lag = if plant.rotor_level { plant.rotors.time_constant } else { 0.0 };
    let mut p = FtcParams::hardened(plant.inertia, plant.moment_limit, lag);
    p.hardened.allocation_limit = plant.rotor_level;
    p
}

/// The PID baseline for a plant: the default gains ([`PidParams::default`]) with its J* and
/// moment limit, as a scenario naming an airframe file gets it.
pub fn pid_for(plant: &PlantParams) -> PidParams {
    PidParams {
        inertia: plant.inertia,
        inertia_products: plant.inertia_products,
        moment_limit: plant.moment_limit,
        actuator_time_constant: if plant.rotor_level { plant.rotors.time_constant } else { 0.0 },
        ..PidParams::default()
    }
}

/// The vehicle family: each airframe's rotor-level plant (from its file under
/// `examples/airframes/`) flown by the hardened law with the airframe's inertia and hover
/// moment authority as its nominal values and limits.
pub(super) fn family_presets() -> Vec<Scenario> {
    let mut v = Vec::new();
    for a in Airframe::ALL {
        // A checked-in file that does not load leaves its presets out (tests/family.rs
        // counts them).
        let Ok(airframe_plant) = family_airframe(a) else { continue };
        v.extend(presets_for(a.id(), airframe_plant, family_rotor_fault(a), family_com_shift(a)));
    }
    v
}

/// The five family scenarios ([`FAMILY_SCENARIOS`], named `family-<name>-<scenario>`) for
/// any airframe file: the family recipe applied to the file's plant. The rotor fault is a
/// seeded draw from the name (rotor 0–3, onset in [3, 7) s), the CoM shift Case 2's offset
/// scaled by the file's arm length over `lee`'s.
pub fn airframe_presets(spec: &AirframeSpec) -> Result<Vec<Scenario>, AirframeError> {
    let plant = spec.plant_params()?;
    let dx = CASE2_OFFSET * plant.rotors.arm_length / Airframe::Lee.rotors().arm_length;
    // FNV-1a of the name: a fixed, platform-independent seed for the fault draw.
    let seed = spec.name.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    Ok(presets_for(&spec.name, plant, rotor_fault_from(seed), dx))
}

/// The family recipe: the hardened law for the airframe's plant ([`hardened_for`]: its
/// inertia, hover authority and motor time constant); disturbance
/// [`FAMILY_DISTURBANCE_FRACTION`] of the hover authority.
fn presets_for(
    id: &str,
    airframe_plant: PlantParams,
    (rotor, t): (usize, f64),
    dx: f64,
) -> Vec<Scenario> {
    let mut v = Vec::new();
    let c = ftc(hardened_for(&airframe_plant));
    let d = family_disturbance_for(airframe_plant.moment_limit);
    let plant = PlantParams { disturbance: d, ..airframe_plant };
    let dist = format!(
        "disturbance {:.3e}, {:.3e}, {:.3e} N·m",
        d.amplitude[0] * d.scale,
        d.amplitude[1] * d.scale,
        d.amplitude[2] * d.scale
    );
    let mk = |scenario: &str, description: String, plant: PlantParams| Scenario {
        name: format!("family-{id}-{scenario}"),
        description,
        duration: FAMILY_DURATION,
        step: 0.001,
        transient: 2.0,
        plant,
        controller: c,
        reference: ReferenceProfile::paper(),
    };
    v.push(mk("nominal", format!("{id}, hardened FTC, rotor-level, no fault, {dist}"), plant));
    for loss in [30u32, 50] {
        let mut p = plant;
        p.rotors.effectiveness[rotor] = 1.0 - f64::from(loss) / 100.0;
        p.rotors.effectiveness_time[rotor] = t;
        v.push(mk(
            &format!("rotor{loss}"),
            format!(
                "{id}, hardened FTC, rotor {} loses {loss} % of its thrust at {t} s \
                 (seeded draw), {dist}",
                rotor + 1
            ),
            p,
        ));
    }
    v.push(mk(
        "com-shift",
        format!(
            "{id}, hardened FTC, CoM shift Δx = {:.2} mm at 5 s (Case 2's 4.5 cm × arm / \
             lee's arm), {dist}",
            dx * 1000.0
        ),
        PlantParams { com_offset: [dx, 0.0, 0.0], com_offset_time: 5.0, ..plant },
    ));
    let mut s = mk(
        "roll-step",
        format!("{id}, hardened FTC, 0.087 rad roll step at 1 s, no fault, no disturbance"),
        PlantParams { initial_attitude: [0.0; 3], ..airframe_plant },
    );
    s.duration = 4.0;
    s.reference = roll_step_reference();
    v.push(s);
    v
}
