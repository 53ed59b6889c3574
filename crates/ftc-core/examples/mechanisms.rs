//! Which parts of the hardened law act: each mechanism switched off alone, in the four
//! scenarios where one of them should matter, all under real sensors (gyro 0.01 rad/s and
//! attitude 0.002 rad, 1 σ at 1 kHz) and from the law's defaults plus the vehicle's values
//! (`hardened_for`):
//! - noise: `family-lee-nominal` with 50 ms motors;
//! - J₀ × 2: `family-small-nominal`, 50 ms motors, the controller told twice the inertia;
//! - rotor loss: `family-iris-rotor30` (30 % loss of one rotor), its own motors;
//! - τ_m × 2: `family-small-nominal`, 50 ms motors, the controller told 100 ms;
//! - 2.5 b: `hardened-case2-constrained` with a roll step to 0.3 rad (2.5 b) at 1 s, where
//!   the constraint set must hold.
//!
//! Per cell: bounded, the largest axis's RMS error after the transient (rad) and command
//! variation (1/s); for 2.5 b the time outside the set after 2 s (s) in place of the RMS.
//! A mechanism "acts" where its removal moves either figure by more than 10 % or changes
//! boundedness.
//! `cargo run --release -p ftc-core --example mechanisms`.

use ftc_core::input_stage::InputStageParams;
use ftc_core::scenario::{hardened_for, resolve_preset, Scenario};
use ftc_core::sensor::SensorParams;
use ftc_core::sim::simulate;
use ftc_core::{ControllerParams, FtcParams};

/// (name, what switching it off does).
const MECHANISMS: [(&str, &str); 10] = [
    ("every mechanism", "—"),
    ("disturbance observer", "`disturbance_observer` = false"),
    ("adaptive bound ĥ", "`ablation.no_adaptive_bound`"),
    ("Nussbaum gain", "`ablation.fixed_gain` = 1 (N held at its start)"),
    ("actor", "`ablation.no_actor`"),
    ("critic penalty", "`penalty_gain` = 1e-9"),
    ("reference governor", "`reference_governor` = false"),
    ("motor lead", "`motor_lead` = false"),
    ("input stage", "`input_stage` off"),
    ("noise cap (N1)", "`gyro_noise` = 0"),
];

fn switch_off(p: &mut FtcParams, k: usize) {
    let h = &mut p.hardened;
    match k {
        1 => h.disturbance_observer = false,
        2 => p.ablation.no_adaptive_bound = true,
        3 => p.ablation.fixed_gain = 1.0,
        4 => p.ablation.no_actor = true,
        5 => h.penalty_gain = 1e-9,
        6 => h.reference_governor = false,
        7 => h.motor_lead = false,
        8 => h.input_stage = InputStageParams::OFF,
        9 => h.gyro_noise = 0.0,
        _ => {}
    }
}

/// (preset, motors τ_m (None: the file's), inertia factor told, τ_m factor told).
const SCENARIOS: [(&str, &str, Option<f64>, f64, f64); 5] = [
    ("noise", "family-lee-nominal", Some(0.05), 1.0, 1.0),
    ("J₀ × 2", "family-small-nominal", Some(0.05), 2.0, 1.0),
    ("rotor loss", "family-iris-rotor30", None, 1.0, 1.0),
    ("τ_m × 2", "family-small-nominal", Some(0.05), 1.0, 2.0),
    ("2.5 b", "hardened-case2-constrained", None, 1.0, 1.0),
];

fn fly(s: &Scenario) -> Result<(bool, f64, f64), Box<dyn std::error::Error>> {
    let run = simulate(s)?;
    let m = ftc_core::metrics::compute(&run, s);
    let max = |v: [f64; 3]| v.iter().fold(0.0_f64, |a, b| a.max(*b));
    let first = if s.name.starts_with("hardened-case2") {
        m.time_outside_constraint
    } else {
        max(m.rms_error)
    };
    Ok((m.bounded && run.stopped_early.is_none(), first, max(m.command_variation)))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut cells = vec![Vec::new(); MECHANISMS.len()];
    for (_, preset, tau, j_factor, tau_factor) in SCENARIOS {
        let mut base = resolve_preset(preset)?.remove(0);
        if let Some(t) = tau {
            base.plant.rotors.time_constant = t;
        }
        if preset.starts_with("hardened-case2") {
            let steps = ftc_core::reference::StepList::from_slice(&[(1.0, 0.3)]);
            if let Some(steps) = steps {
                base.reference.roll = ftc_core::reference::Signal::Steps { initial: 0.0, steps };
            }
        }
        base.plant.sensors =
            SensorParams { gyro_noise: 0.01, attitude_noise: 0.002, seed: 5, ..Default::default() };
        let mut told = base.plant;
        told.inertia = told.inertia.map(|j| j * j_factor);
        told.rotors.time_constant *= tau_factor;
        for (k, cell) in cells.iter_mut().enumerate() {
            let mut p = hardened_for(&told);
            switch_off(&mut p, k);
            let mut s = base.clone();
            s.controller = ControllerParams::Ftc { params: p };
            cell.push(fly(&s)?);
        }
    }
    let names: Vec<&str> = SCENARIOS.iter().map(|s| s.0).collect();
    let head: Vec<String> = names
        .iter()
        .map(|n| {
            let first = if *n == "2.5 b" { "outside (s)" } else { "RMS (rad)" };
            format!("{n}: bounded, {first}, variation (1/s)")
        })
        .collect();
    println!("| mechanism off | how | {} | acts in |", head.join(" | "));
    println!("|---|---|{}---|", "---|".repeat(names.len()));
    for (k, (name, how)) in MECHANISMS.iter().enumerate() {
        let row: Vec<String> = cells[k]
            .iter()
            .map(|(b, r, v)| format!("{}, {r:.4}, {v:.2}", if *b { "yes" } else { "**no**" }))
            .collect();
        let acts: Vec<&str> = (0..names.len())
            .filter(|&c| {
                let (b0, r0, v0) = cells[0][c];
                let (b, r, v) = cells[k][c];
                k > 0 && (b != b0 || (r - r0).abs() > 0.1 * r0 || (v - v0).abs() > 0.1 * v0)
            })
            .map(|c| names[c])
            .collect();
        let acts = if k == 0 {
            "—".to_string()
        } else if acts.is_empty() {
            "**inactive**".to_string()
        } else {
            acts.join(", ")
        };
        println!("| {name} | {how} | {} | {acts} |", row.join(" | "));
    }
    Ok(())
}
