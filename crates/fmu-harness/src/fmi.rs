//! One FMU binary, loaded and instantiated for Co-Simulation: FMI 2.0 (`fmi2*`) or FMI 3.0
//! (`fmi3*`), chosen by the `fmiVersion` of the FMU's modelDescription.xml. Only the calls
//! the harness makes are declared, with their C signatures (fmi2FunctionTypes.h,
//! fmi3FunctionTypes.h): instantiate, initialise, set/get floating-point values, step,
//! terminate, free.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::Path;

use fmu_support::loader::{open, sym};
use fmu_support::md::{self, Ty};
use fmu_support::md3;
use fmu_support::status::{status_name, Status, OK};
use libloading::Library;

/// One model variable as both versions describe it.
#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub causality: String,
    pub variability: String,
    /// FMI 2.0 Real or FMI 3.0 Float64: the only type the harness sets and reads.
    pub float: bool,
}

impl Var {
    fn new(name: &str, vr: u32, causality: &str, variability: &str, float: bool) -> Var {
        let (name, causality, variability) = (name.into(), causality.into(), variability.into());
        Var { name, vr, causality, variability, float }
    }
}

impl From<&md::Variable> for Var {
    fn from(v: &md::Variable) -> Var {
        Var::new(&v.name, v.vr, &v.causality, &v.variability, v.ty == Ty::Real)
    }
}

impl From<&md3::Variable> for Var {
    fn from(v: &md3::Variable) -> Var {
        Var::new(&v.name, v.vr, &v.causality, &v.variability, v.ty == "Float64")
    }
}

type Component = *mut c_void;

// --- FMI 2.0 ---

type Logger2 =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char);

#[repr(C)]
struct Callbacks2 {
    logger: Option<Logger2>,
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

/// Copy of a C string the FMU passed (NULL gives "").
///
/// # Safety
/// `p` is NULL or a NUL-terminated string alive for the call.
unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: non-null and NUL-terminated by the caller's contract; copied at once.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The FMI 2.0 logger is variadic in C; the fixed arguments are passed the same way on every
/// target this harness is built for, and the message is printed as it comes (no formatting).
unsafe extern "C" fn logger2(
    _env: *mut c_void,
    name: *const c_char,
    status: Status,
    category: *const c_char,
    message: *const c_char,
) {
    if status != OK {
        let st = status_name(status);
        // SAFETY: the FMU passes NUL-terminated strings alive for the call (FMI 2.0 logger).
        let (n, c, m) = unsafe { (text(name), text(category), text(message)) };
        eprintln!("fmu-harness: [{n}] {st} {c}: {m}");
    }
}

type Instantiate2 = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const Callbacks2,
    c_int,
    c_int,
) -> Component;
type SetupExperiment2 = unsafe extern "C" fn(Component, c_int, f64, f64, c_int, f64) -> Status;
type OneArg = unsafe extern "C" fn(Component) -> Status;
type Free = unsafe extern "C" fn(Component);
type GetReal2 = unsafe extern "C" fn(Component, *const u32, usize, *mut f64) -> Status;
type SetReal2 = unsafe extern "C" fn(Component, *const u32, usize, *const f64) -> Status;
type DoStep2 = unsafe extern "C" fn(Component, f64, f64, c_int) -> Status;

type Api2 = Fns<OneArg, OneArg, GetReal2, SetReal2, DoStep2>;

// --- FMI 3.0 ---

/// `fmi3LogMessageCallback`: not variadic in 3.0; `fmi3Status` is a C enum (int).
type Logger3 = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

unsafe extern "C" fn logger3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if status != 0 {
        // SAFETY: env is the unit's boxed CString (alive until after fmi3FreeInstance), the
        // strings are NUL-terminated and alive for the call (FMI 3.0 logMessage contract).
        let (n, c, m) = unsafe { (text(env as *const c_char), text(category), text(message)) };
        eprintln!("fmu-harness: [{n}] {} {c}: {m}", status_name3(status));
    }
}

/// `fmi3InstantiateCoSimulation`; fmi3Boolean is C `bool` (Rust `bool` has its ABI).
type Instantiate3 = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    bool,
    bool,
    *const u32,
    usize,
    *mut c_void,
    Option<Logger3>,
    *const c_void,
) -> Component;
type EnterInit3 = unsafe extern "C" fn(Component, bool, f64, f64, bool, f64) -> c_int;
type OneArg3 = unsafe extern "C" fn(Component) -> c_int;
type GetFloat64 = unsafe extern "C" fn(Component, *const u32, usize, *mut f64, usize) -> c_int;
type SetFloat64 = unsafe extern "C" fn(Component, *const u32, usize, *const f64, usize) -> c_int;
type DoStep3 = unsafe extern "C" fn(
    Component,
    f64,
    f64,
    bool,
    *mut bool,
    *mut bool,
    *mut bool,
    *mut f64,
) -> c_int;

type Api3 = Fns<EnterInit3, OneArg3, GetFloat64, SetFloat64, DoStep3>;

/// The functions the harness calls, of either version (`E`: enter initialisation, `O`: the
/// one-argument calls, `G`/`S`: get/set the float type, `D`: step).
struct Fns<E, O, G, S, D> {
    enter_init: E,
    exit_init: O,
    terminate: O,
    free: Free,
    get: G,
    set: S,
    do_step: D,
}

impl<E: Copy, O: Copy, G: Copy, S: Copy, D: Copy> Fns<E, O, G, S, D> {
    /// `fmi<v>EnterInitializationMode`, ..., `fmi<v>Get<float>`, `fmi<v>Set<float>`.
    ///
    /// # Safety
    /// The type parameters are the C signatures of those functions of FMI `v`.
    unsafe fn load(lib: &Library, v: u8, float: &str) -> Result<Self, String> {
        let f = |name: &str| format!("fmi{v}{name}");
        // SAFETY: the caller names the types.
        unsafe {
            Ok(Fns {
                enter_init: sym(lib, &f("EnterInitializationMode"))?,
                exit_init: sym(lib, &f("ExitInitializationMode"))?,
                terminate: sym(lib, &f("Terminate"))?,
                free: sym(lib, &f("FreeInstance"))?,
                get: sym(lib, &f(&format!("Get{float}")))?,
                set: sym(lib, &f(&format!("Set{float}")))?,
                do_step: sym(lib, &f("DoStep"))?,
            })
        }
    }
}

fn status_name3(s: c_int) -> &'static str {
    match s {
        0 => "fmi3OK",
        1 => "fmi3Warning",
        2 => "fmi3Discard",
        3 => "fmi3Error",
        4 => "fmi3Fatal",
        _ => "out-of-range status",
    }
}

enum Api {
    /// With fmi2SetupExperiment.
    V2(Api2, SetupExperiment2),
    V3(Api3),
}

/// One loaded, instantiated FMU.
pub struct Unit {
    pub name: String,
    pub vars: Vec<Var>,
    api: Api,
    comp: Component,
    /// FMI 2.0 callback struct, kept at a fixed address for the instance's lifetime.
    _callbacks: Box<Callbacks2>,
    /// FMI 3.0 instance environment (the instance name for the logger).
    _env: Box<CString>,
    /// Keeps the library mapped while `api` is in use; dropped (dlclose/FreeLibrary) last.
    _lib: Library,
}

/// The native path form of `dir` (Windows verbatim prefix `\\?\` removed).
fn native(dir: &Path) -> String {
    let s = dir.to_string_lossy();
    s.strip_prefix(r"\\?\").unwrap_or(&s).to_string()
}

fn file_uri(dir: &Path) -> String {
    let s = native(dir).replace('\\', "/");
    if s.starts_with('/') {
        format!("file://{s}")
    } else {
        format!("file:///{s}")
    }
}

fn cstring(s: &str) -> Result<CString, String> {
    CString::new(s).map_err(|e| format!("`{s}`: {e}"))
}

impl Unit {
    /// Load `<dir>/binaries/<platform>/<modelIdentifier>.<so|dll>` and instantiate it for
    /// Co-Simulation as `instance` (FMI 3.0: eventModeUsed = false, earlyReturnAllowed =
    /// false, so a step is a plain step with the inputs sampled at its start).
    pub fn load(dir: &Path, instance: &str, platform: &str) -> Result<Unit, String> {
        let xml_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path)
            .map_err(|e| format!("{}: {e}", xml_path.display()))?;
        let at = |e: String| format!("{}: {e}", xml_path.display());
        let fmi_version = md3::fmi_version(&xml).map_err(at)?;
        let (identifier, token, vars) = if fmi_version == "2.0" {
            let m = md::parse(&xml).map_err(at)?;
            (m.model_identifier, m.guid, m.vars.iter().map(Var::from).collect())
        } else if fmi_version.starts_with("3.") {
            let m = md3::parse(&xml).map_err(at)?;
            (m.model_identifier, m.instantiation_token, m.vars.iter().map(Var::from).collect())
        } else {
            return Err(at(format!("fmiVersion `{fmi_version}` is neither 2.0 nor 3.x")));
        };
        let windows = platform.starts_with("win") || platform.ends_with("-windows");
        let ext = if windows { "dll" } else { "so" };
        let lib_path = dir.join("binaries").join(platform).join(format!("{identifier}.{ext}"));
        let lib = open(&lib_path)?;
        let callbacks = Box::new(Callbacks2 {
            logger: Some(logger2),
            allocate_memory: Some(alloc_cb),
            free_memory: Some(free_cb),
            step_finished: None,
            env: std::ptr::null_mut(),
        });
        let env = Box::new(cstring(instance)?);
        let iname = cstring(instance)?;
        let token = cstring(&token)?;
        let resources = dir.join("resources");
        let (api, comp) = if fmi_version == "2.0" {
            // SAFETY: the types are fmi2FunctionTypes.h's.
            let (instantiate, setup): (Instantiate2, SetupExperiment2) =
                unsafe { (sym(&lib, "fmi2Instantiate")?, sym(&lib, "fmi2SetupExperiment")?) };
            // SAFETY: as above.
            let api = unsafe { Api2::load(&lib, 2, "Real")? };
            let uri = cstring(&file_uri(&resources))?;
            let cb: *const Callbacks2 = &*callbacks;
            // SAFETY: valid C strings alive for the call (the FMU copies them); the callback
            // struct is boxed in the Unit and outlives the instance. 1 = fmi2CoSimulation.
            let comp =
                unsafe { instantiate(iname.as_ptr(), 1, token.as_ptr(), uri.as_ptr(), cb, 0, 0) };
            (Api::V2(api, setup), comp)
        } else {
            // SAFETY: the types are fmi3FunctionTypes.h's.
            let instantiate: Instantiate3 = unsafe { sym(&lib, "fmi3InstantiateCoSimulation")? };
            // SAFETY: as above.
            let api = unsafe { Api3::load(&lib, 3, "Float64")? };
            // FMI 3.0 passes a native path with a trailing separator, not a URI.
            let path = format!("{}{}", native(&resources), std::path::MAIN_SEPARATOR);
            let path = cstring(&path)?;
            let env_ptr = env.as_ptr() as *mut c_void;
            // SAFETY: valid C strings alive for the call; env points to the boxed CString,
            // alive until after fmi3FreeInstance; no intermediate variables or callback.
            let comp = unsafe {
                instantiate(
                    iname.as_ptr(),
                    token.as_ptr(),
                    path.as_ptr(),
                    false,
                    false,
                    false,
                    false,
                    std::ptr::null(),
                    0,
                    env_ptr,
                    Some(logger3),
                    std::ptr::null(),
                )
            };
            (Api::V3(api), comp)
        };
        if comp.is_null() {
            return Err(format!("{instance}: instantiation (FMI {fmi_version}) returned NULL"));
        }
        Ok(Unit {
            name: instance.to_string(),
            vars,
            api,
            comp,
            _callbacks: callbacks,
            _env: env,
            _lib: lib,
        })
    }

    fn check2(&self, what: &str, st: Status) -> Result<(), String> {
        if st == OK {
            Ok(())
        } else {
            Err(format!("{}: {what} returned {} ({st})", self.name, status_name(st)))
        }
    }

    fn check3(&self, what: &str, st: c_int) -> Result<(), String> {
        if st == 0 {
            Ok(())
        } else {
            Err(format!("{}: {what} returned {} ({st})", self.name, status_name3(st)))
        }
    }

    /// FMI 2.0: fmi2SetupExperiment (no tolerance, stop time defined) and
    /// fmi2EnterInitializationMode; FMI 3.0: fmi3EnterInitializationMode with the same.
    pub fn enter_init(&self, start: f64, stop: f64) -> Result<(), String> {
        match &self.api {
            Api::V2(a, setup) => {
                // SAFETY: live component.
                let st = unsafe { (setup)(self.comp, 0, 0.0, start, 1, stop) };
                self.check2("fmi2SetupExperiment", st)?;
                // SAFETY: live component.
                self.check2("fmi2EnterInitializationMode", unsafe { (a.enter_init)(self.comp) })
            }
            Api::V3(a) => {
                // SAFETY: live instance.
                let st = unsafe { (a.enter_init)(self.comp, false, 0.0, start, true, stop) };
                self.check3("fmi3EnterInitializationMode", st)
            }
        }
    }

    pub fn exit_init(&self) -> Result<(), String> {
        match &self.api {
            Api::V2(a, _) => {
                // SAFETY: live component.
                let st = unsafe { (a.exit_init)(self.comp) };
                self.check2("fmi2ExitInitializationMode", st)
            }
            Api::V3(a) => {
                // SAFETY: live instance.
                let st = unsafe { (a.exit_init)(self.comp) };
                self.check3("fmi3ExitInitializationMode", st)
            }
        }
    }

    pub fn get(&self, vr: u32) -> Result<f64, String> {
        let mut v = 0.0;
        match &self.api {
            Api::V2(a, _) => {
                // SAFETY: one value reference, one value.
                let st = unsafe { (a.get)(self.comp, &vr, 1, &mut v) };
                self.check2("fmi2GetReal", st)?;
            }
            Api::V3(a) => {
                // SAFETY: one (scalar) value reference, one value.
                let st = unsafe { (a.get)(self.comp, &vr, 1, &mut v, 1) };
                self.check3("fmi3GetFloat64", st)?;
            }
        }
        Ok(v)
    }

    pub fn set(&self, vr: u32, v: f64) -> Result<(), String> {
        match &self.api {
            Api::V2(a, _) => {
                // SAFETY: one value reference, one value.
                let st = unsafe { (a.set)(self.comp, &vr, 1, &v) };
                self.check2("fmi2SetReal", st)
            }
            Api::V3(a) => {
                // SAFETY: one (scalar) value reference, one value.
                let st = unsafe { (a.set)(self.comp, &vr, 1, &v, 1) };
                self.check3("fmi3SetFloat64", st)
            }
        }
    }

    /// One communication step [t, t + h]; FMI 3.0 must neither ask for event handling nor
    /// return early (event mode is off), which is checked.
    pub fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        match &self.api {
            Api::V2(a, _) => {
                // SAFETY: live component.
                self.check2("fmi2DoStep", unsafe { (a.do_step)(self.comp, t, h, 1) })
            }
            Api::V3(a) => {
                let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
                // SAFETY: live instance; the four out-pointers are valid locals.
                let st = unsafe {
                    (a.do_step)(
                        self.comp,
                        t,
                        h,
                        true,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                self.check3("fmi3DoStep", st)?;
                if event || terminate || early {
                    return Err(format!(
                        "{}: fmi3DoStep({t}, {h}) set eventHandlingNeeded = {event}, \
                         terminateSimulation = {terminate}, earlyReturn = {early} \
                         (last successful time {last})",
                        self.name
                    ));
                }
                Ok(())
            }
        }
    }

    pub fn terminate(&self) -> Result<(), String> {
        match &self.api {
            // SAFETY: live component.
            Api::V2(a, _) => self.check2("fmi2Terminate", unsafe { (a.terminate)(self.comp) }),
            // SAFETY: live instance.
            Api::V3(a) => self.check3("fmi3Terminate", unsafe { (a.terminate)(self.comp) }),
        }
    }

    pub fn var(&self, name: &str) -> Option<&Var> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// The floating-point outputs, in model-description order.
    pub fn float_outputs(&self) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(|v| v.causality == "output" && v.float)
    }
}

impl Drop for Unit {
    fn drop(&mut self) {
        let free = match &self.api {
            Api::V2(a, _) => a.free,
            Api::V3(a) => a.free,
        };
        // SAFETY: comp came from this library's instantiate and is freed once; the callback
        // struct and the environment are dropped after this.
        unsafe { free(self.comp) };
    }
}
