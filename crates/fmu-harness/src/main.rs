//! `fmu-harness <extracted-dir> <platform-folder> <controller> [steps]`
//!
//! A test-only FMI 2.0 Co-Simulation importer. It is cross-built for every platform the
//! FMUs ship (linux64, win64, aarch64-linux) and run natively, under Wine and under
//! qemu-user, so each platform's binary is proven to run, not just linked.
//!
//! `<extracted-dir>` holds the extracted FMUs `AttitudeReference/`, `<controller>/` and
//! `QuadrotorPlant/` (each with modelDescription.xml and binaries/). For each one the harness
//! reads the GUID, model identifier and variables from modelDescription.xml, loads
//! `binaries/<platform-folder>/<id>.<so|dll>` with dlopen/LoadLibrary, and calls
//! fmi2Instantiate, fmi2SetupExperiment, fmi2Enter/ExitInitializationMode. It then runs
//! `steps` (default 1000) communication steps of 1 ms, Gauss-Seidel in the order controller,
//! plant, reference (the order of examples/cosim.py): before an FMU steps, each of its Real
//! inputs gets the current value of the output of the same name of another FMU. After every
//! step it prints one CSV row of every Real output (`{:e}`, the shortest representation that
//! reads back to the same f64), then fmi2Terminate and fmi2FreeInstance.
//!
//! Exit status 0 only if every FMI call returned fmi2OK.

use libloading::Library;
use std::ffi::{c_char, c_void, CStr, CString};
use std::io::Write;
use std::path::{Path, PathBuf};

use fmu_support::md::{self, Ty};
use fmu_support::status::{status_name, Status, OK};

type Component = *mut c_void;
type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char);

#[repr(C)]
struct Callbacks {
    logger: Option<Logger>,
    allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    env: *mut c_void,
}

extern "C" {
    fn calloc(n: usize, size: usize) -> *mut c_void;
    fn free(p: *mut c_void);
}

unsafe extern "C" fn alloc_cb(n: usize, size: usize) -> *mut c_void {
    // SAFETY: plain C calloc.
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn free_cb(p: *mut c_void) {
    // SAFETY: p came from alloc_cb (or is NULL).
    unsafe { free(p) }
}

/// The FMI logger is variadic in C; the fixed arguments are passed the same way on every
/// target this harness is built for, and the message is printed as it comes (no formatting).
unsafe extern "C" fn logger_cb(
    _env: *mut c_void,
    name: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    let s = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings alive for the call (FMI 2.0
            // logger contract), and `p` is non-null here; the text is copied at once.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    if status != OK {
        let st = status_name(status);
        eprintln!("fmu-harness: [{}] {st} {}: {}", s(name), s(category), s(message));
    }
}

type Instantiate = unsafe extern "C" fn(
    *const c_char,
    i32,
    *const c_char,
    *const c_char,
    *const Callbacks,
    i32,
    i32,
) -> Component;
type SetupExperiment = unsafe extern "C" fn(Component, i32, f64, f64, i32, f64) -> Status;
type OneArg = unsafe extern "C" fn(Component) -> Status;
type Free = unsafe extern "C" fn(Component);
type GetReal = unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status;
type SetReal = unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status;
type DoStep = unsafe extern "C" fn(Component, f64, f64, i32) -> Status;

struct Api {
    instantiate: Instantiate,
    setup: SetupExperiment,
    enter_init: OneArg,
    exit_init: OneArg,
    terminate: OneArg,
    free: Free,
    get_real: GetReal,
    set_real: SetReal,
    do_step: DoStep,
}

/// One loaded, instantiated FMU.
struct Unit {
    name: String,
    md: md::ModelDescription,
    api: Api,
    comp: Component,
    /// Keeps the library mapped while `api` is in use; dropped (dlclose/FreeLibrary) last.
    _lib: Library,
}

fn sym<T: Copy>(lib: &Library, name: &str) -> Result<T, String> {
    // SAFETY: T is the FMI 2.0 signature of `name`.
    unsafe { lib.get::<T>(name.as_bytes()).map(|s| *s).map_err(|e| format!("{name}: {e}")) }
}

fn file_uri(dir: &Path) -> String {
    let s = dir.to_string_lossy().replace('\\', "/");
    let s = s.strip_prefix("//?/").unwrap_or(&s).to_string();
    if s.starts_with('/') {
        format!("file://{s}")
    } else {
        format!("file:///{s}")
    }
}

fn check(what: &str, unit: &str, st: Status) -> Result<(), String> {
    if st == OK {
        Ok(())
    } else {
        Err(format!("{unit}: {what} returned {} ({st})", status_name(st)))
    }
}

impl Unit {
    fn load(root: &Path, name: &str, platform: &str, cb: &Callbacks) -> Result<Unit, String> {
        let dir = root.join(name);
        let xml_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path)
            .map_err(|e| format!("{}: {e}", xml_path.display()))?;
        let md = md::parse(&xml).map_err(|e| format!("{}: {e}", xml_path.display()))?;
        let ext = if platform.starts_with("win") || platform.ends_with("-windows") {
            "dll"
        } else {
            "so"
        };
        let lib_path =
            dir.join("binaries").join(platform).join(format!("{}.{ext}", md.model_identifier));
        // SAFETY: loading an FMU binary runs its initialisers; that is what an importer does.
        let lib = unsafe { Library::new(&lib_path) }
            .map_err(|e| format!("loading {}: {e}", lib_path.display()))?;
        let api = Api {
            instantiate: sym(&lib, "fmi2Instantiate")?,
            setup: sym(&lib, "fmi2SetupExperiment")?,
            enter_init: sym(&lib, "fmi2EnterInitializationMode")?,
            exit_init: sym(&lib, "fmi2ExitInitializationMode")?,
            terminate: sym(&lib, "fmi2Terminate")?,
            free: sym(&lib, "fmi2FreeInstance")?,
            get_real: sym(&lib, "fmi2GetReal")?,
            set_real: sym(&lib, "fmi2SetReal")?,
            do_step: sym(&lib, "fmi2DoStep")?,
        };
        let c = |s: &str| CString::new(s).map_err(|e| e.to_string());
        let (iname, guid, res) = (c(name)?, c(&md.guid)?, c(&file_uri(&dir.join("resources")))?);
        // SAFETY: valid C strings and callback struct, alive for the call (the FMU copies them).
        let comp =
            unsafe { (api.instantiate)(iname.as_ptr(), 1, guid.as_ptr(), res.as_ptr(), cb, 0, 0) };
        if comp.is_null() {
            return Err(format!("{name}: fmi2Instantiate returned NULL"));
        }
        Ok(Unit { name: name.to_string(), md, api, comp, _lib: lib })
    }

    fn get(&self, vr: u32) -> Result<f64, String> {
        let mut v = 0.0;
        // SAFETY: one value reference, one value.
        check("fmi2GetReal", &self.name, unsafe {
            (self.api.get_real)(self.comp, &vr, 1, &mut v)
        })?;
        Ok(v)
    }

    fn set(&self, vr: u32, v: f64) -> Result<(), String> {
        // SAFETY: one value reference, one value.
        check("fmi2SetReal", &self.name, unsafe { (self.api.set_real)(self.comp, &vr, 1, &v) })
    }
}

impl Drop for Unit {
    fn drop(&mut self) {
        // SAFETY: comp came from this library's fmi2Instantiate and is freed once.
        unsafe { (self.api.free)(self.comp) };
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let [root, platform, controller, rest @ ..] = args else {
        return Err(
            "usage: fmu-harness <extracted-dir> <platform-folder> <controller> [steps]".into()
        );
    };
    let steps: usize = match rest.first() {
        Some(s) => s.parse().map_err(|e| format!("steps `{s}`: {e}"))?,
        None => 1000,
    };
    let root = std::fs::canonicalize(PathBuf::from(root)).map_err(|e| format!("{root}: {e}"))?;
    let cb = Callbacks {
        logger: Some(logger_cb),
        allocate_memory: Some(alloc_cb),
        free_memory: Some(free_cb),
        step_finished: None,
        env: std::ptr::null_mut(),
    };
    // Step order: controller, plant, reference (see the module comment).
    let units = [controller.as_str(), "QuadrotorPlant", "AttitudeReference"]
        .iter()
        .map(|n| Unit::load(&root, n, platform, &cb))
        .collect::<Result<Vec<_>, _>>()?;
    let h = 1e-3;
    let stop = h * steps as f64;
    for u in &units {
        // SAFETY: live component.
        unsafe {
            check("fmi2SetupExperiment", &u.name, (u.api.setup)(u.comp, 0, 0.0, 0.0, 1, stop))?;
            check("fmi2EnterInitializationMode", &u.name, (u.api.enter_init)(u.comp))?;
            check("fmi2ExitInitializationMode", &u.name, (u.api.exit_init)(u.comp))?;
        }
    }
    // Wiring by name: input (unit, vr) <- output (unit, vr) of the same name in another unit.
    let mut wires: Vec<Vec<(u32, usize, u32)>> = Vec::new();
    for (i, u) in units.iter().enumerate() {
        let mut w = Vec::new();
        for inp in u.md.vars.iter().filter(|v| v.causality == "input") {
            let src = units.iter().enumerate().filter(|(j, _)| *j != i).find_map(|(j, o)| {
                o.md.vars
                    .iter()
                    .find(|v| v.causality == "output" && v.name == inp.name && v.ty == Ty::Real)
                    .map(|v| (j, v.vr))
            });
            match src {
                Some((j, vr)) if inp.ty == Ty::Real => w.push((inp.vr, j, vr)),
                // An input no other FMU provides keeps its start value (the plant's
                // collective `thrust` defaults to hover).
                None => {}
                Some(_) => {
                    return Err(format!(
                        "{}: input `{}` is not Real, so it cannot take a Real output",
                        u.name, inp.name
                    ))
                }
            }
        }
        wires.push(w);
    }
    let outputs: Vec<(usize, &md::Variable)> = units
        .iter()
        .enumerate()
        .flat_map(|(i, u)| {
            u.md.vars
                .iter()
                .filter(|v| v.causality == "output" && v.ty == Ty::Real)
                .map(move |v| (i, v))
        })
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
            // SAFETY: live component.
            check("fmi2DoStep", &u.name, unsafe { (u.api.do_step)(u.comp, t, h, 1) })?;
        }
        let row: Vec<String> = outputs
            .iter()
            .map(|(i, v)| units[*i].get(v.vr).map(|x| format!("{x:e}")))
            .collect::<Result<_, _>>()?;
        writeln!(out, "{:e},{}", t + h, row.join(",")).map_err(|e| e.to_string())?;
    }
    out.flush().map_err(|e| e.to_string())?;
    for u in &units {
        // SAFETY: live component.
        check("fmi2Terminate", &u.name, unsafe { (u.api.terminate)(u.comp) })?;
    }
    drop(units);
    Ok(())
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fmu-harness: {e}");
            std::process::ExitCode::FAILURE
        }
    }
}
