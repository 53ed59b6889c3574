//! Every law under real sensors, on every family airframe and motor time constant: gyro
//! white noise 0.01 rad/s and attitude noise 0.002 rad (1 σ, at the 1 kHz loop), with the
//! flight-stack input stage and without it. Each controller is built as a user would: its
//! defaults plus the vehicle's moment limit, inertia and motor time constant
//! (`hardened_for`, `pid_for`, and the same values for the SMC+NDO and the paper's law).
//! Per run, on the `nominal` preset and with a 30 % loss of one rotor: bounded, the largest
//! axis's RMS error after the transient, time at the limit and command variation
//! Σ|Δτᵢ|/(limitᵢ·T) (`ftc_core::metrics`).
//!
//! `cargo run --release -p ftc-core --example sensor_grid [-- --mismatch] [-- --law L]`
//! (`--mismatch`: the controller told half and twice the motors' τ_m; `--law`: one of
//! hardened, pid, smc_ndo, paper). `-- --heading`: the hardened law's heading steps (0.5,
//! 1.5 rad and 3.0 → −3.0 at 1 s, level, no disturbance, the airframes' own motors, with
//! the sensors above): 2 % settling of the wrapped yaw error against the least time
//! 2√(Δψ/α_z), α_z = u_z/J_z, roll/pitch RMS, and whether the governor cut the yaw
//! reference.

use ftc_core::input_stage::InputStageParams;
use ftc_core::scenario::{hardened_for, pid_for, resolve_preset, Scenario};
use ftc_core::sensor::SensorParams;
use ftc_core::sim::simulate;
use ftc_core::{ControllerParams, FtcParams, PidParams, SmcNdoParams};

const TIME_CONSTANTS: [f64; 5] = [0.005, 0.02, 0.05, 0.072, 0.08];
const LAWS: [&str; 4] = ["hardened", "pid", "smc_ndo", "paper"];

/// The sensors of the targets: a MEMS gyro and an attitude estimator, 1 σ at 1 kHz.
pub fn noisy() -> SensorParams {
    SensorParams { gyro_noise: 0.01, attitude_noise: 0.002, seed: 7, ..SensorParams::default() }
}

/// The law `law` for the scenario's plant, told the motor time constant `told`.
fn controller(s: &Scenario, law: &str, told: f64, stage: bool) -> ControllerParams {
    let mut plant = s.plant;
    plant.rotors.time_constant = told;
    let mut st = if stage { InputStageParams::flight_stack() } else { InputStageParams::OFF };
    if stage {
        if let Some(v) = env("BLEND") {
            st.attitude_blend = v;
        }
        if let Some(v) = env("CUTOFF") {
            st.gyro_cutoff = v;
        }
    }
    match law {
        "hardened" => {
            let mut params = hardened_for(&plant);
            params.hardened.input_stage = st;
            if let Some(v) = env("LEADG") {
                params.hardened.lead_max_gain = v;
            }
            if let Some(v) = env("NOISEV") {
                params.hardened.noise_variation = v;
            }
            if let Some(v) = env("MAXN") {
                params.hardened.max_gain = v;
            }
            ControllerParams::Ftc { params }
        }
        "pid" => ControllerParams::Pid { params: PidParams { input_stage: st, ..pid_for(&plant) } },
        "smc_ndo" => ControllerParams::SmcNdo {
            params: SmcNdoParams {
                inertia: plant.inertia,
                inertia_products: plant.inertia_products,
                actuator_time_constant: told,
                input_stage: st,
                ..SmcNdoParams::default()
            },
        },
        _ => ControllerParams::Ftc {
            params: FtcParams { moment_limit: plant.moment_limit, ..FtcParams::default() },
        },
    }
}

/// An override from the environment, for exploring the defaults.
fn env(name: &str) -> Option<f64> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

/// (bounded, max RMS, max at-limit, max variation) of one run.
fn fly(s: &Scenario) -> Result<(bool, f64, f64, f64), Box<dyn std::error::Error>> {
    let run = simulate(s)?;
    let m = ftc_core::metrics::compute(&run, s);
    let max = |v: [f64; 3]| v.iter().fold(0.0_f64, |a, b| a.max(*b));
    let ok = m.bounded && run.stopped_early.is_none();
    Ok((ok, max(m.rms_error), max(m.time_at_limit), max(m.command_variation)))
}

fn heading() -> Result<(), Box<dyn std::error::Error>> {
    use ftc_core::ftc::wrap_angle;
    use ftc_core::reference::{Signal, StepList};
    println!(
        "| airframe | τ_m (ms) | step (rad) | least time (s) | settled in (s) | × least | \
         roll/pitch RMS (rad) | yaw reference cut |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for a in ftc_core::Airframe::ALL {
        for (from, to) in [(0.0, 0.5), (0.0, 1.5), (3.0, -3.0)] {
            let mut s = resolve_preset(&format!("family-{}-roll-step", a.id()))?.remove(0);
            s.plant.initial_attitude = [0.0, 0.0, from];
            s.plant.disturbance.scale = 0.0;
            s.plant.sensors = noisy();
            s.reference.roll = Signal::Constant { value: 0.0 };
            s.reference.pitch = Signal::Constant { value: 0.0 };
            if let Some(steps) = StepList::from_slice(&[(1.0, to)]) {
                s.reference.yaw = Signal::Steps { initial: from, steps };
            }
            s.duration = s.duration.max(15.0);
            s.controller = ControllerParams::Ftc { params: hardened_for(&s.plant) };
            let run = simulate(&s)?;
            let (t, yaw) = (run.col("time"), run.col("yaw"));
            let step = wrap_angle(to - from).abs();
            let mut last_out = 1.0;
            for (ti, y) in t.iter().zip(yaw) {
                if *ti >= 1.0 && wrap_angle(y - to).abs() > 0.02 * step {
                    last_out = *ti;
                }
            }
            let rms = |c: &str| {
                let v = run.col(c);
                (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
            };
            let cut = run.col("reference_limited_z").iter().any(|v| *v != 0.0);
            let least = 2.0 * (step / (a.moment_authority()[2] / a.inertia()[2])).sqrt();
            let settle = last_out - 1.0;
            println!(
                "| {} | {:.1} | {from} → {to} | {least:.3} | {settle:.3} | {:.2} | {:.5} | {} |",
                a.id(),
                s.plant.rotors.time_constant * 1e3,
                settle / least,
                rms("roll").max(rms("pitch")),
                if cut { "yes" } else { "no" },
            );
        }
    }
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.iter().any(|a| a == "--heading") {
        return heading();
    }
    let mismatch = args.iter().any(|a| a == "--mismatch");
    let only: Option<&str> =
        args.iter().position(|a| a == "--law").and_then(|i| args.get(i + 1)).map(|s| &s[..]);
    let factors: &[f64] = if mismatch { &[0.5, 2.0] } else { &[1.0] };
    println!(
        "| law | airframe | τ_m (ms) | told | stage | nominal: RMS (rad), at limit, variation \
         (1/s) | 30 % loss: bounded, RMS (rad), at limit, variation (1/s) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for law in LAWS.iter().filter(|l| only.is_none_or(|o| o == **l)) {
        for a in ftc_core::Airframe::ALL {
            let id = a.id();
            let get =
                |n: &str| resolve_preset(&format!("family-{id}-{n}")).map(|mut v| v.remove(0));
            let (nominal, loss) = (get("nominal")?, get("rotor30")?);
            for tau in TIME_CONSTANTS {
                for f in factors {
                    for stage in [true, false] {
                        let set = |mut s: Scenario| {
                            s.plant.rotors.time_constant = tau;
                            s.plant.sensors = noisy();
                            s.controller = controller(&s, law, tau * f, stage);
                            s
                        };
                        let (_, rms, at, var) = fly(&set(nominal.clone()))?;
                        let (ok, frms, fat, fvar) = fly(&set(loss.clone()))?;
                        println!(
                            "| {law} | {id} | {:.0} | {f}× | {} | {rms:.4}, {:.1} %, {var:.2} | \
                             {ok}, {frms:.4}, {:.1} %, {fvar:.2} |",
                            tau * 1e3,
                            if stage { "on" } else { "off" },
                            100.0 * at,
                            100.0 * fat,
                        );
                    }
                }
            }
        }
    }
    Ok(())
}
