//! `fmu-harness run <fmu-dir> <platform-folder> --stop T --step H [--input IN.csv]
//! [--interval DT] [--outputs a,b,c] [--out REF.csv]`
//!
//! One FMU alone, the way a cross-check importer runs it: instantiate (FMI 2.0 or 3.0 by the
//! model description), set up the experiment [0, T] with a defined stop time and no
//! tolerance, enter initialisation mode, apply the inputs at t = 0, exit, record t = 0; then
//! for k = 0, 1, …, T/H − 1 at t_k = k·H: apply the inputs at t_k (the input file's rows,
//! interpolated as fmpy does, see [`crate::csv`]), step [t_k, t_(k+1)] with the step
//! t_(k+1) − t_k, and record the outputs at t_(k+1) when it is a multiple of DT (default H).
//! These are the times and steps of fmpy's Co-Simulation loop (`t = start + n·interval`),
//! so `fmpy.simulate_fmu(fmu, input=..., output_interval=H)` sees the same communication
//! points. The result is written in the cross-check CSV form (quoted names, shortest
//! round-trip numbers) to `--out` (default stdout).
//!
//! Every input column must be a continuous floating-point input of the FMU, every output a
//! floating-point variable; anything else is refused with the file or option named.

use crate::csv;
use crate::fmi::Unit;
use std::path::PathBuf;

pub const USAGE: &str = "usage: fmu-harness run <fmu-dir> <platform-folder> --stop T --step H \
                         [--input IN.csv] [--interval DT] [--outputs a,b,c] [--out REF.csv]";

#[derive(Debug)]
struct Options {
    dir: PathBuf,
    platform: String,
    stop: f64,
    step: f64,
    interval: Option<f64>,
    input: Option<String>,
    outputs: Option<Vec<String>>,
    out: Option<String>,
}

fn number(flag: &str, v: &str) -> Result<f64, String> {
    let x: f64 = v.parse().map_err(|e| format!("{flag} `{v}`: {e}"))?;
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{flag} `{v}`: must be a finite number > 0"))
    }
}

fn options(args: &[String]) -> Result<Options, String> {
    let [dir, platform, rest @ ..] = args else {
        return Err(USAGE.into());
    };
    let (mut stop, mut step, mut interval, mut input, mut outputs, mut out) =
        (None, None, None, None, None, None);
    let mut it = rest.iter();
    while let Some(flag) = it.next() {
        let value = it.next().ok_or_else(|| format!("{flag} needs a value ({USAGE})"))?;
        match flag.as_str() {
            "--stop" => stop = Some(number(flag, value)?),
            "--step" => step = Some(number(flag, value)?),
            "--interval" => interval = Some(number(flag, value)?),
            "--input" => input = Some(value.clone()),
            "--outputs" => {
                let names: Vec<String> = value.split(',').map(|s| s.trim().to_string()).collect();
                if names.iter().any(String::is_empty) {
                    return Err(format!("--outputs `{value}`: empty name"));
                }
                outputs = Some(names);
            }
            "--out" => out = Some(value.clone()),
            other => return Err(format!("unknown option `{other}` ({USAGE})")),
        }
    }
    Ok(Options {
        dir: PathBuf::from(dir),
        platform: platform.clone(),
        stop: stop.ok_or_else(|| format!("--stop is required ({USAGE})"))?,
        step: step.ok_or_else(|| format!("--step is required ({USAGE})"))?,
        interval,
        input,
        outputs,
        out,
    })
}

/// `a / b` as a whole number ≥ 1 when it is one to 1e-9, else None.
fn whole(a: f64, b: f64) -> Option<usize> {
    let r = a / b;
    let n = r.round();
    ((r - n).abs() <= 1e-9 * r.max(1.0) && (1.0..1e12).contains(&n)).then_some(n as usize)
}

pub fn run(args: &[String]) -> Result<(), String> {
    let o = options(args)?;
    let steps = whole(o.stop, o.step)
        .ok_or_else(|| format!("--stop {} is not a whole number of --step {}", o.stop, o.step))?;
    let every = match o.interval {
        Some(dt) => whole(dt, o.step)
            .ok_or_else(|| format!("--interval {dt} is not a whole number of --step {}", o.step))?,
        None => 1,
    };
    let dir = std::fs::canonicalize(&o.dir).map_err(|e| format!("{}: {e}", o.dir.display()))?;
    let unit = Unit::load(&dir, "run", &o.platform)?;

    // Inputs: column j of the table drives value reference wires[j].
    let table = match &o.input {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| format!("{path}: {e}"))?;
            Some(csv::parse(path, &text)?)
        }
        None => None,
    };
    let mut wires = Vec::new();
    if let (Some(t), Some(path)) = (&table, &o.input) {
        for (j, name) in t.names.iter().enumerate() {
            let v = unit.var(name).ok_or_else(|| {
                format!(
                    "{path}: column `{name}` is not a variable of the FMU in {}",
                    o.dir.display()
                )
            })?;
            if v.causality != "input" || !v.float || v.variability != "continuous" {
                return Err(format!(
                    "{path}: column `{name}` is not a continuous floating-point input (causality \
                     {}, variability {}); only those are applied",
                    v.causality, v.variability
                ));
            }
            wires.push((j, v.vr));
        }
    }
    let apply = |t: f64| -> Result<(), String> {
        if let Some(tab) = &table {
            for &(j, vr) in &wires {
                unit.set(vr, tab.at(j, t))?;
            }
        }
        Ok(())
    };

    // Outputs: the names asked for, or every floating-point output.
    let names: Vec<String> = match &o.outputs {
        Some(n) => n.clone(),
        None => unit.float_outputs().map(|v| v.name.clone()).collect(),
    };
    let mut recorded = Vec::new();
    for n in &names {
        let v =
            unit.var(n).ok_or_else(|| format!("--outputs: `{n}` is not a variable of the FMU"))?;
        if !v.float {
            return Err(format!("--outputs: `{n}` is not a floating-point variable"));
        }
        recorded.push(v.vr);
    }
    let sample = |t: f64| -> Result<Vec<f64>, String> {
        let mut row = vec![t];
        for &vr in &recorded {
            row.push(unit.get(vr)?);
        }
        Ok(row)
    };

    unit.enter_init(0.0, Some(o.stop))?;
    apply(0.0)?;
    unit.exit_init()?;
    let mut rows = vec![sample(0.0)?];
    for k in 0..steps {
        let t = k as f64 * o.step;
        let next = (k + 1) as f64 * o.step;
        apply(t)?;
        unit.do_step(t, next - t)?;
        if (k + 1) % every == 0 {
            rows.push(sample(next)?);
        }
    }
    unit.terminate()?;
    drop(unit);

    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let text = csv::write(&refs, &rows);
    match o.out.as_deref() {
        None | Some("-") => {
            use std::io::Write;
            let mut so = std::io::stdout().lock();
            so.write_all(text.as_bytes()).map_err(|e| format!("stdout: {e}"))
        }
        Some(path) => std::fs::write(path, text).map_err(|e| format!("{path}: {e}")),
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(str::to_string).collect()
    }

    #[test]
    fn options_are_checked() {
        let o =
            options(&args("d linux64 --stop 20 --step 0.001 --outputs a,b --out r.csv")).unwrap();
        assert_eq!(
            (o.stop, o.step, o.outputs.unwrap()),
            (20.0, 0.001, vec!["a".into(), "b".into()])
        );
        assert!(options(&args("d")).unwrap_err().contains("usage"));
        assert!(options(&args("d p --step 1")).unwrap_err().contains("--stop is required"));
        assert!(options(&args("d p --stop -1 --step 1")).unwrap_err().contains("--stop `-1`"));
        assert!(options(&args("d p --stop 1 --step x")).unwrap_err().contains("--step `x`"));
        assert!(options(&args("d p --stop 1 --step 1 --bogus 2")).unwrap_err().contains("--bogus"));
        assert!(options(&args("d p --stop 1 --step")).unwrap_err().contains("needs a value"));
        assert!(options(&args("d p --stop 1 --step 1 --outputs a,,b")).is_err());
    }

    #[test]
    fn step_counts_must_be_whole() {
        assert_eq!(whole(20.0, 0.001), Some(20000));
        assert_eq!(whole(0.025, 0.001), Some(25));
        assert_eq!(whole(1.0, 0.3), None);
        assert_eq!(whole(0.0005, 0.001), None);
    }
}
