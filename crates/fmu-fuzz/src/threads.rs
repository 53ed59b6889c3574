//! Thread identity: N instances of one FMU, each with its own start time and input signals,
//! stepped in N parallel threads, must give bit-identical outputs to the same N runs done
//! one after another. Every Real output at every step goes into a per-run fingerprint;
//! the final outputs are compared too.

use crate::ffi::Fmu;
use crate::md::Ty;
use crate::Fingerprint;

/// Result of one run: fingerprint of every Real output at every step, and the final ones.
#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    pub fingerprint: Fingerprint,
    pub last: Vec<u64>,
}

/// Input k of run `run` at time t: smooth, bounded, different per run and per input.
fn input(model: &str, run: usize, k: usize, t: f64) -> f64 {
    let phase = 0.37 * run as f64 + 1.1 * k as f64;
    let w = 0.5 + 0.13 * k as f64 + 0.05 * run as f64;
    match model {
        // Moments: small, so the open-loop plant stays far from ±90° pitch.
        "QuadrotorPlant" => 0.004 * (w * t + phase).sin(),
        // Measured and commanded angles and rates.
        _ => 0.2 * (w * t + phase).sin(),
    }
}

/// Inputs a run leaves at their start value instead of driving them with `input`.
fn is_held_input(model: &str, name: &str) -> bool {
    model == "QuadrotorPlant" && name == "thrust"
}

/// One run of `steps` steps of h = 1 ms through the C ABI.
pub fn one_run(fmu: &Fmu, run: usize, steps: usize) -> Result<RunResult, String> {
    let md = &fmu.md;
    // The plant's collective `thrust` input (N, must be >= 0) is left at its start value
    // (hover m·g): the signals below are small signed moments/angles, not thrusts.
    let inputs: Vec<u32> = md
        .vars
        .iter()
        .filter(|v| v.is_input() && v.ty == Ty::Real && !is_held_input(&md.model, &v.name))
        .map(|v| v.vr)
        .collect();
    let outputs: Vec<u32> = md
        .vars
        .iter()
        .filter(|v| v.causality == "output" && v.ty == Ty::Real)
        .map(|v| v.vr)
        .collect();
    let inst = fmu.instance(&format!("run{run}"))?;
    if inputs.is_empty() {
        // A source (AttitudeReference): make each run differ through a parameter.
        if let (Ok(kind), Ok(amp), Ok(freq)) = (
            inst.vr("pitch_kind"),
            inst.vr("pitch_sine_amplitude"),
            inst.vr("pitch_sine_frequency"),
        ) {
            inst.set_integers(&[kind], &[4])?;
            inst.set_reals(&[amp, freq], &[0.01 * (1 + run) as f64, 2.0])?;
        }
    }
    let start = 0.25 * run as f64;
    inst.initialize(start)?;
    let mut fp = Fingerprint::default();
    let mut u = vec![0.0; inputs.len()];
    let mut y = vec![0.0; outputs.len()];
    let h = 0.001;
    // The communication point, advanced by h after each step.
    let mut time = start;
    for n in 0..steps {
        let t = start + n as f64 * h;
        for (k, x) in u.iter_mut().enumerate() {
            *x = input(&md.model, run, k, t);
        }
        if !inputs.is_empty() {
            inst.set_reals(&inputs, &u)?;
        }
        inst.do_step(time, h)?;
        time += h;
        inst.get_reals(&outputs, &mut y)?;
        for x in &y {
            fp.add(*x);
        }
    }
    Ok(RunResult { fingerprint: fp, last: y.iter().map(|x| x.to_bits()).collect() })
}

/// (sequential, parallel) results of `n` runs.
pub fn compare(
    fmu: &Fmu,
    n: usize,
    steps: usize,
) -> Result<(Vec<RunResult>, Vec<RunResult>), String> {
    let mut seq = Vec::new();
    for run in 0..n {
        seq.push(one_run(fmu, run, steps)?);
    }
    let par: Vec<Result<RunResult, String>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..n).map(|run| s.spawn(move || one_run(fmu, run, steps))).collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|_| Err("thread panicked".into())))
            .collect()
    });
    let par = par.into_iter().collect::<Result<Vec<_>, _>>()?;
    Ok((seq, par))
}
