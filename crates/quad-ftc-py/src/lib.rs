//! `quad_ftc._native`: the Python face of ftc-core and ftc-campaign. Only translation lives
//! here (JSON in, NumPy arrays and Parquet bytes out); the law, plant and loop are the core's,
//! so results are bit-identical to the `ftc` CLI.

use ftc_core::controller::AttitudeLaw;
use ftc_core::ftc::Ftc as CoreFtc;
use ftc_core::pid::Pid as CorePid;
use ftc_core::plant::{Plant as CorePlant, PlantParams};
use ftc_core::reference::ReferenceProfile;
use ftc_core::scenario::{load, Scenario};
use ftc_core::sim::{simulate as core_simulate, CHANNELS};
use ftc_core::smc_ndo::SmcNdo as CoreSmcNdo;
use ftc_core::types::{Measurement, Reference as CoreReference, Vec3};
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use serde::de::DeserializeOwned;

pyo3::create_exception!(
    quad_ftc,
    QuadFtcError,
    PyValueError,
    "A value refused by the core; the message names the parameter and its allowed range."
);

/// (attitude, rates) as NumPy arrays.
type ArrayPair<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

fn err(msg: impl ToString) -> PyErr {
    QuadFtcError::new_err(msg.to_string())
}

/// A dict (or JSON text) as JSON text.
fn json_text(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(s.to_str()?.to_string());
    }
    let dumps = obj.py().import("json")?.getattr("dumps")?;
    dumps.call1((obj,))?.extract()
}

/// Parse parameters (dict, JSON text or None for the defaults), naming a bad field's path.
fn parse_params<T: DeserializeOwned + Default>(
    obj: Option<&Bound<'_, PyAny>>,
    what: &str,
) -> PyResult<T> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else { return Ok(T::default()) };
    let text = json_text(obj)?;
    let de = &mut serde_json::Deserializer::from_str(&text);
    serde_path_to_error::deserialize(de)
        .map_err(|e| err(format!("{what}: field `{}`: {}", e.path(), e.inner())))
}

/// A scenario from a preset name, a file path, JSON text or a dict.
fn parse_scenario(obj: &Bound<'_, PyAny>) -> PyResult<Scenario> {
    if let Ok(s) = obj.cast::<PyString>() {
        let s = s.to_str()?;
        if !s.trim_start().starts_with('{') {
            let mut v = load(s).map_err(err)?;
            if v.len() != 1 {
                return Err(err(format!("`{s}` is a group of {} presets: name one", v.len())));
            }
            return Ok(v.remove(0));
        }
    }
    Scenario::from_json(&json_text(obj)?, "scenario").map_err(err)
}

fn vec3(a: &PyReadonlyArray1<'_, f64>, name: &str) -> PyResult<[f64; 3]> {
    let s = a.as_slice().map_err(|e| err(format!("{name}: {e}")))?;
    <[f64; 3]>::try_from(s)
        .map_err(|_| err(format!("{name}: expected 3 float64 values, got {}", s.len())))
}

/// The four arrays of a controller's `update`, each checked for length 3 by name.
fn update_inputs(
    attitude: &PyReadonlyArray1<'_, f64>,
    rates: &PyReadonlyArray1<'_, f64>,
    ref_attitude: &PyReadonlyArray1<'_, f64>,
    ref_rate: &PyReadonlyArray1<'_, f64>,
) -> PyResult<(Measurement, CoreReference)> {
    let m = Measurement { attitude: vec3(attitude, "attitude")?, rates: vec3(rates, "rates")? };
    let r = CoreReference {
        attitude: vec3(ref_attitude, "ref_attitude")?,
        rate: vec3(ref_rate, "ref_rate")?,
    };
    Ok((m, r))
}

fn array3<'py>(py: Python<'py>, v: [f64; 3]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, &v)
}

/// simulate(scenario) -> dict[str, numpy.ndarray]
///
/// Run a scenario (preset name, file path, JSON text or dict) to its end with the core's
/// closed loop; one float64 array per logged channel (the CSV columns of `ftc simulate`).
/// Key `stopped_early` holds the reason if the loop stopped (else it is absent).
#[pyfunction]
fn simulate<'py>(py: Python<'py>, scenario: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    let s = parse_scenario(scenario)?;
    let run = py.detach(|| core_simulate(&s)).map_err(err)?;
    let d = PyDict::new(py);
    for (name, col) in CHANNELS.iter().zip(run.data) {
        d.set_item(*name, col.into_pyarray(py))?;
    }
    if let Some(why) = run.stopped_early {
        d.set_item("stopped_early", why)?;
    }
    Ok(d)
}

/// metrics_json(run, scenario) -> str: the metrics (`ftc_core::metrics`) of a logged run, a
/// dict of one array per channel of `CHANNELS` (what `simulate` returns, or the same channels
/// logged by any simulator), as JSON. A `stopped_early` key marks a run that stopped early.
#[pyfunction]
fn metrics_json(run: &Bound<'_, PyDict>, scenario: &Bound<'_, PyAny>) -> PyResult<String> {
    let s = parse_scenario(scenario)?;
    let mut data = Vec::with_capacity(CHANNELS.len());
    for name in CHANNELS {
        let col = run.get_item(name)?.ok_or_else(|| {
            QuadFtcError::new_err(format!("metrics: run has no channel `{name}` (CHANNELS)"))
        })?;
        let col: Vec<f64> = col.extract().map_err(|e| {
            QuadFtcError::new_err(format!("metrics: channel `{name}`: not floats ({e})"))
        })?;
        if let Some(first) = data.first().map(Vec::len).filter(|n| *n != col.len()) {
            let n = col.len();
            return Err(QuadFtcError::new_err(format!(
                "metrics: channel `{name}` has {n} samples, `time` has {first}"
            )));
        }
        data.push(col);
    }
    let stopped_early = match run.get_item("stopped_early")? {
        Some(v) => Some(v.str()?.to_string()),
        None => None,
    };
    let r = ftc_core::sim::Run::of(&s, data, stopped_early);
    serde_json::to_string(&ftc_core::metrics::compute(&r, &s)).map_err(err)
}

/// scenario_json(scenario) -> str: the scenario with every default filled in (`ftc show`).
#[pyfunction]
fn scenario_json(scenario: &Bound<'_, PyAny>) -> PyResult<String> {
    Ok(parse_scenario(scenario)?.to_json())
}

/// airframe_presets_json(text) -> str: the five family scenarios of an airframe file's JSON
/// text (`family-<name>-nominal` …), as a JSON array.
#[pyfunction]
fn airframe_presets_json(text: &str) -> PyResult<String> {
    let spec = ftc_core::airframe_file::AirframeSpec::from_json(text).map_err(err)?;
    let v = ftc_core::scenario::airframe_presets(&spec).map_err(err)?;
    serde_json::to_string(&v).map_err(err)
}

/// registry_json() -> str: every parameter's name, FMU names, scenario paths, unit and range
/// (`ftc registry`).
#[pyfunction]
fn registry_json() -> String {
    ftc_core::registry::to_json()
}

/// campaign_parquet(spec, index, count, threads) -> bytes: one shard as a Parquet file.
#[pyfunction]
#[pyo3(signature = (spec, index=0, count=1, threads=None))]
fn campaign_parquet<'py>(
    py: Python<'py>,
    spec: &Bound<'py, PyAny>,
    index: u64,
    count: u64,
    threads: Option<usize>,
) -> PyResult<Vec<u8>> {
    let c = match spec.cast::<PyString>() {
        Ok(s) if !s.to_str()?.trim_start().starts_with('{') => {
            ftc_campaign::load_file(s.to_str()?).map_err(err)?
        }
        _ => ftc_campaign::load_str(&json_text(spec)?).map_err(err)?,
    };
    let shard = ftc_campaign::Shard::new(index, count).map_err(err)?;
    if threads == Some(0) {
        return Err(err("threads: 0 is not allowed: give 1 or more, or None"));
    }
    py.detach(|| ftc_campaign::shard_parquet(&c, shard, threads)).map_err(err)
}

/// campaign_size(spec) -> int: the number of runs of a campaign (after checking it).
#[pyfunction]
fn campaign_size(spec: &Bound<'_, PyAny>) -> PyResult<u64> {
    let c = match spec.cast::<PyString>() {
        Ok(s) if !s.to_str()?.trim_start().starts_with('{') => {
            ftc_campaign::load_file(s.to_str()?).map_err(err)?
        }
        _ => ftc_campaign::load_str(&json_text(spec)?).map_err(err)?,
    };
    Ok(c.total())
}

/// One Python class per core controller, all from this one definition: the class holds the
/// core's controller and forwards to its [`AttitudeLaw`] methods, nothing more.
macro_rules! law_class {
    ($class:ident, $core:ty, $params:literal, $doc:literal, $status_doc:literal) => {
        #[doc = concat!($doc, " Parameters: the fields of `", $params, "`.")]
        #[pyclass(module = "quad_ftc")]
        struct $class {
            inner: $core,
        }

        #[pymethods]
        impl $class {
            /// `Class(params=None)`: `params` a dict of the parameter fields named in the
            /// class's doc (missing ones: the defaults).
            #[new]
            #[pyo3(signature = (params=None))]
            fn new(params: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
                let p = parse_params(params, concat!(stringify!($class), " params"))?;
                Ok($class { inner: <$core as AttitudeLaw>::new(p).map_err(err)? })
            }

            /// update(attitude, rates, ref_attitude, ref_rate, dt) -> ndarray (3,): the
            /// commanded moments τ (N·m). Arrays are float64 of length 3; a non-finite input
            /// raises and keeps the state.
            fn update<'py>(
                &mut self,
                py: Python<'py>,
                attitude: PyReadonlyArray1<'py, f64>,
                rates: PyReadonlyArray1<'py, f64>,
                ref_attitude: PyReadonlyArray1<'py, f64>,
                ref_rate: PyReadonlyArray1<'py, f64>,
                dt: f64,
            ) -> PyResult<Bound<'py, PyArray1<f64>>> {
                let (m, r) = update_inputs(&attitude, &rates, &ref_attitude, &ref_rate)?;
                let tau = AttitudeLaw::update(&mut self.inner, &m, &r, dt).map_err(err)?;
                Ok(array3(py, tau.to_array()))
            }

            /// Back to the initial state.
            fn reset(&mut self) {
                AttitudeLaw::reset(&mut self.inner);
            }

            #[doc = $status_doc]
            fn status<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
                to_py(py, AttitudeLaw::status(&self.inner))
            }
        }
    };
}

law_class!(
    Ftc,
    CoreFtc,
    "FtcParams",
    "The adaptive fault-tolerant controller, eqs. (17)–(43), one sample per `update`.",
    "Diagnostics of the last update (χ, N(χ), ĥ, Γ̂, …) as a dict."
);
law_class!(
    SmcNdo,
    CoreSmcNdo,
    "SmcNdoParams",
    "The SMC + NDO baseline controller.",
    "Diagnostics of the last update (disturbance estimate, sliding variable) as a dict."
);
law_class!(
    Pid,
    CorePid,
    "PidParams",
    "The PX4-style cascaded PID baseline: attitude P → rate setpoint, rate PID → moment.",
    "Diagnostics of the last update (rate setpoint, rate error, integrator, …) as a dict."
);

/// The attitude plant, eqs. (1)–(9), integrated by fixed-step RK4.
#[pyclass(module = "quad_ftc")]
struct Plant {
    inner: CorePlant,
}

#[pymethods]
impl Plant {
    /// Plant(params=None): `params` a dict of PlantParams fields (faults, offsets, limits).
    #[new]
    #[pyo3(signature = (params=None))]
    fn new(params: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let p: PlantParams = parse_params(params, "Plant params")?;
        Ok(Plant { inner: CorePlant::new(p).map_err(err)? })
    }

    /// step(dt, command) -> (attitude, rates): hold τ = `command` (N·m) over `dt` seconds.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        dt: f64,
        command: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<ArrayPair<'py>> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(err(format!("dt = {dt} is not allowed: allowed (0, inf)")));
        }
        let c = vec3(&command, "command")?;
        let out = self.inner.step(dt, &Vec3::from(c)).map_err(err)?;
        Ok((array3(py, out.attitude.into()), array3(py, out.rates.into())))
    }

    /// Attitude γ = [φ, θ, ψ] (rad).
    #[getter]
    fn attitude<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array3(py, self.inner.output().attitude.into())
    }

    /// Body rates ω = [p, q, r] (rad/s).
    #[getter]
    fn rates<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array3(py, self.inner.output().rates.into())
    }

    /// Applied moment v of (8) during the last step (N·m).
    #[getter]
    fn applied<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array3(py, self.inner.output().applied.into())
    }

    /// Plant time (s); faults switch on by it.
    #[getter]
    fn time(&self) -> f64 {
        self.inner.time()
    }

    /// Set the plant time (s), as the closed loop does at each sample t_k = k·h.
    fn set_time(&mut self, t: f64) -> PyResult<()> {
        if !t.is_finite() {
            return Err(err(format!("t = {t} is not finite")));
        }
        self.inner.set_time(t);
        Ok(())
    }

    fn reset(&mut self) {
        self.inner.reset();
    }
}

/// The commanded attitude γc(t).
#[pyclass(module = "quad_ftc")]
struct Reference {
    inner: ReferenceProfile,
}

#[pymethods]
impl Reference {
    /// Reference(profile=None): a dict of ReferenceProfile fields (None: the paper's).
    #[new]
    #[pyo3(signature = (profile=None))]
    fn new(profile: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        let inner = match profile.filter(|p| !p.is_none()) {
            None => ReferenceProfile::paper(),
            Some(p) => {
                let text = json_text(p)?;
                let de = &mut serde_json::Deserializer::from_str(&text);
                let r: ReferenceProfile = serde_path_to_error::deserialize(de)
                    .map_err(|e| err(format!("Reference: field `{}`: {}", e.path(), e.inner())))?;
                r.validate().map_err(err)?;
                r
            }
        };
        Ok(Reference { inner })
    }

    /// at(t) -> (attitude, rate): γc(t) (rad) and γ̇c(t) (rad/s).
    fn at<'py>(
        &self,
        py: Python<'py>,
        t: f64,
    ) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let r = self.inner.at(t);
        (array3(py, r.attitude), array3(py, r.rate))
    }
}

fn to_py<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(v).map_err(err)?;
    py.import("json")?.getattr("loads")?.call1((text,))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(campaign_parquet, m)?)?;
    m.add_function(wrap_pyfunction!(campaign_size, m)?)?;
    m.add_function(wrap_pyfunction!(scenario_json, m)?)?;
    m.add_function(wrap_pyfunction!(metrics_json, m)?)?;
    m.add_function(wrap_pyfunction!(registry_json, m)?)?;
    m.add_function(wrap_pyfunction!(airframe_presets_json, m)?)?;
    m.add_class::<Ftc>()?;
    m.add_class::<SmcNdo>()?;
    m.add_class::<Pid>()?;
    m.add_class::<Plant>()?;
    m.add_class::<Reference>()?;
    m.add("QuadFtcError", m.py().get_type::<QuadFtcError>())?;
    m.add("CHANNELS", CHANNELS.to_vec())?;
    Ok(())
}
