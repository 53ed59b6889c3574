//! `fmu-harness <extracted-dir> <platform-folder> <controller> [steps]`
//! `fmu-harness run <fmu-dir> <platform-folder> --stop T --step H [--input IN.csv] ...`
//!
//! A test-only FMI 2.0 / FMI 3.0 Co-Simulation importer. It is cross-built for every
//! platform the FMUs ship (linux64, win64, aarch64-linux; FMI 3.0: x86_64-linux,
//! x86_64-windows, aarch64-linux) and run natively, under Wine and under qemu-user, so each
//! platform's binary is proven to run, not just linked. Each FMU's modelDescription.xml
//! says which FMI version it is; [`fmi`] calls that version's functions.
//!
//! **Closed loop** (first form). `<extracted-dir>` holds the extracted FMUs
//! `AttitudeReference/`, `<controller>/` and `QuadrotorPlant/` (each with
//! modelDescription.xml and binaries/). For each one the harness reads the instantiation
//! token (GUID), model identifier and variables, loads
//! `binaries/<platform-folder>/<id>.<so|dll>` with dlopen/LoadLibrary, instantiates it for
//! Co-Simulation (FMI 3.0 without event mode) and initialises it. It then runs `steps`
//! (default 1000) communication steps of 1 ms, Gauss-Seidel in the order controller, plant,
//! reference (the order of examples/cosim.py): before an FMU steps, each of its
//! floating-point inputs gets the current value of the output of the same name of another
//! FMU. After every step it prints one CSV row of every floating-point output (`{:e}`, the
//! shortest representation that reads back to the same f64), then terminates and frees.
//!
//! **One FMU with an input file** (`run`, see [`run`]): the reference results of the
//! cross-check tree and of the FMUs' fmi-ls-ref files.
//!
//! Exit status 0 only if every FMI call returned OK.

use fmu_harness::fmi::{self, Unit};
use fmu_harness::run;
use std::io::Write;
use std::path::PathBuf;

fn closed_loop(args: &[String]) -> Result<(), String> {
    let [root, platform, controller, rest @ ..] = args else {
        return Err(format!(
            "usage: fmu-harness <extracted-dir> <platform-folder> <controller> [steps]\n       {}",
            run::USAGE
        ));
    };
    let steps: usize = match rest.first() {
        Some(s) => s.parse().map_err(|e| format!("steps `{s}`: {e}"))?,
        None => 1000,
    };
    let root = std::fs::canonicalize(PathBuf::from(root)).map_err(|e| format!("{root}: {e}"))?;
    // Step order: controller, plant, reference (see the module comment).
    let units = [controller.as_str(), "QuadrotorPlant", "AttitudeReference"]
        .iter()
        .map(|n| Unit::load(&root.join(n), n, platform))
        .collect::<Result<Vec<_>, _>>()?;
    let h = 1e-3;
    let stop = h * steps as f64;
    for u in &units {
        u.enter_init(0.0, Some(stop))?;
        u.exit_init()?;
    }
    // Wiring by name: input (unit, vr) <- output (unit, vr) of the same name in another unit.
    let mut wires: Vec<Vec<(u32, usize, u32)>> = Vec::new();
    for (i, u) in units.iter().enumerate() {
        let mut w = Vec::new();
        for inp in u.vars.iter().filter(|v| v.causality == "input") {
            let src = units.iter().enumerate().filter(|(j, _)| *j != i).find_map(|(j, o)| {
                o.float_outputs().find(|v| v.name == inp.name).map(|v| (j, v.vr))
            });
            match src {
                Some((j, vr)) if inp.float => w.push((inp.vr, j, vr)),
                // An input no other FMU provides keeps its start value (the plant's
                // collective `thrust` defaults to hover).
                None => {}
                Some(_) => {
                    return Err(format!(
                        "{}: input `{}` is not floating-point, so it cannot take a \
                         floating-point output",
                        u.name, inp.name
                    ))
                }
            }
        }
        wires.push(w);
    }
    let outputs: Vec<(usize, &fmi::Var)> = units
        .iter()
        .enumerate()
        .flat_map(|(i, u)| u.float_outputs().map(move |v| (i, v)))
        .collect();
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let header: Vec<String> =
        outputs.iter().map(|(i, v)| format!("{}.{}", units[*i].name, v.name)).collect();
    writeln!(out, "time,{}", header.join(",")).map_err(|e| e.to_string())?;
    for k in 0..steps {
        let t = k as f64 * h;
        for (i, u) in units.iter().enumerate() {
            for &(vr, j, src) in &wires[i] {
                u.set(vr, units[j].get(src)?)?;
            }
            u.do_step(t, h)?;
        }
        let row: Vec<String> = outputs
            .iter()
            .map(|(i, v)| units[*i].get(v.vr).map(|x| format!("{x:e}")))
            .collect::<Result<_, _>>()?;
        writeln!(out, "{:e},{}", t + h, row.join(",")).map_err(|e| e.to_string())?;
    }
    out.flush().map_err(|e| e.to_string())?;
    for u in &units {
        u.terminate()?;
    }
    drop(units);
    Ok(())
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.split_first() {
        Some((cmd, rest)) if cmd == "run" => run::run(rest),
        _ => closed_loop(&args),
    };
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-harness: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
