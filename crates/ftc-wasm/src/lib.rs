//! # ftc-wasm
//!
//! The browser shell of `ftc-core`: a [`Simulation`] built from a scenario file or a preset
//! name, stepped from JavaScript, with live gain, plant and fault setters. The logged
//! channels stay in wasm memory (struct of arrays, capacity reserved for the whole horizon)
//! and JavaScript reads them through `Float64Array` views at [`Simulation::channel_ptr`],
//! without copies. `web/js/sim.js` wraps this into a friendlier object.
//!
//! Errors come back as JavaScript `Error`s whose message names the bad field, its value and
//! the allowed range (the core's messages). Nothing here panics on bad input.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used, clippy::panic))]

pub mod campaign;
pub mod catalogue;
pub mod session;

use campaign::CampaignSession;
use session::Session;
use wasm_bindgen::prelude::*;

fn js(e: String) -> JsError {
    JsError::new(&e)
}

/// A closed loop run step by step.
#[wasm_bindgen]
pub struct Simulation {
    inner: Session,
}

#[wasm_bindgen]
impl Simulation {
    /// From a scenario file's JSON text (the CLI's format; unknown fields are errors).
    #[wasm_bindgen(constructor)]
    pub fn new(scenario_json: &str) -> Result<Simulation, JsError> {
        Session::from_json(scenario_json).map(|inner| Simulation { inner }).map_err(js)
    }

    /// From a single preset name, e.g. `paper-case1-dx-m4cm`.
    #[wasm_bindgen(js_name = fromPreset)]
    pub fn from_preset(name: &str) -> Result<Simulation, JsError> {
        Session::from_preset(name).map(|inner| Simulation { inner }).map_err(js)
    }

    /// Advance up to `n` controller samples; returns how many were taken.
    pub fn step(&mut self, n: u32) -> u32 {
        self.inner.step(n as usize) as u32
    }

    pub fn finished(&self) -> bool {
        self.inner.finished()
    }

    /// Samples logged so far (the length of every channel).
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> u32 {
        self.inner.len() as u32
    }

    /// Samples in the whole horizon.
    #[wasm_bindgen(js_name = totalSteps)]
    pub fn total_steps(&self) -> u32 {
        self.inner.total_steps() as u32
    }

    /// Time of the next sample (s); injected faults begin here.
    pub fn now(&self) -> f64 {
        self.inner.now()
    }

    /// Why the loop stopped before the horizon, if it did.
    #[wasm_bindgen(js_name = stoppedEarly)]
    pub fn stopped_early(&self) -> Option<String> {
        self.inner.stopped_early()
    }

    /// `ftc` or `smc_ndo`.
    #[wasm_bindgen(js_name = controllerKind)]
    pub fn controller_kind(&self) -> String {
        self.inner.controller_kind().to_string()
    }

    /// k_b √c_κ per axis (rad), the set the metrics judge against.
    pub fn boundary(&self) -> Vec<f64> {
        self.inner.boundary().to_vec()
    }

    /// Address in wasm memory of channel `index` (see `channels()`); JavaScript views
    /// `length` doubles there. Views must be re-made after memory grows.
    #[wasm_bindgen(js_name = channelPtr)]
    pub fn channel_ptr(&self, index: u32) -> Result<usize, JsError> {
        self.inner.channel(index as usize).map(|s| s.as_ptr() as usize).map_err(js)
    }

    /// A copy of one channel by name (for callers that want to keep it).
    #[wasm_bindgen(js_name = channelCopy)]
    pub fn channel_copy(&self, name: &str) -> Result<Vec<f64>, JsError> {
        let i = Session::channel_index(name).map_err(js)?;
        self.inner.channel(i).map(<[f64]>::to_vec).map_err(js)
    }

    /// The scenario as it now stands, live changes included (a scenario file).
    #[wasm_bindgen(js_name = scenarioJson)]
    pub fn scenario_json(&self) -> String {
        self.inner.scenario_json()
    }

    /// `ftc_core::metrics::Metrics` of the run so far, as JSON.
    #[wasm_bindgen(js_name = metricsJson)]
    pub fn metrics_json(&self) -> Result<String, JsError> {
        self.inner.metrics_json().map_err(js)
    }

    /// The run so far as CSV, columns in channel order (the CLI's format).
    pub fn csv(&self) -> String {
        self.inner.csv()
    }

    #[wasm_bindgen(js_name = plantParamsJson)]
    pub fn plant_params_json(&self) -> String {
        self.inner.plant_params_json()
    }

    /// Replace every plant parameter live (JSON of `PlantParams`); state and clock are kept.
    #[wasm_bindgen(js_name = setPlantParams)]
    pub fn set_plant_params(&mut self, json: &str) -> Result<(), JsError> {
        self.inner.set_plant_params_json(json).map_err(js)
    }

    /// The running controller's parameters (`FtcParams` or `SmcNdoParams`) as JSON.
    #[wasm_bindgen(js_name = controllerParamsJson)]
    pub fn controller_params_json(&self) -> String {
        self.inner.controller_params_json()
    }

    /// Replace the running controller's parameters live; adaptive states are kept.
    #[wasm_bindgen(js_name = setControllerParams)]
    pub fn set_controller_params(&mut self, json: &str) -> Result<(), JsError> {
        self.inner.set_controller_params_json(json).map_err(js)
    }

    /// Loss of effectiveness from now on: axis 0/1/2 keeps `remaining` ∈ [0, 1].
    #[wasm_bindgen(js_name = injectEffectiveness)]
    pub fn inject_effectiveness(&mut self, axis: u32, remaining: f64) -> Result<(), JsError> {
        self.inner.inject_effectiveness(axis, remaining).map_err(js)
    }

    /// A stuck (bias) moment (N·m) on one axis from now on.
    #[wasm_bindgen(js_name = injectStuck)]
    pub fn inject_stuck(&mut self, axis: u32, moment: f64) -> Result<(), JsError> {
        self.inner.inject_stuck(axis, moment).map_err(js)
    }

    /// Replace the controller now (a scenario file's `controller` as JSON); the new one
    /// starts from its own initial states, plant and clock are kept.
    #[wasm_bindgen(js_name = setController)]
    pub fn set_controller(&mut self, json: &str) -> Result<(), JsError> {
        self.inner.set_controller_json(json).map_err(js)
    }

    /// The running controller as a scenario file's `controller` (JSON).
    #[wasm_bindgen(js_name = controllerJson)]
    pub fn controller_json(&self) -> String {
        self.inner.controller_json()
    }

    /// Rotor-level plant: rotor thrusts after the last step (N), rotors 1–4.
    #[wasm_bindgen(js_name = rotorThrusts)]
    pub fn rotor_thrusts(&self) -> Vec<f64> {
        self.inner.rotor_thrusts().to_vec()
    }

    /// Rotor-level plant: rotor speeds after the last step (rad/s).
    #[wasm_bindgen(js_name = rotorSpeeds)]
    pub fn rotor_speeds(&self) -> Vec<f64> {
        self.inner.rotor_speeds().to_vec()
    }

    /// Rotor-level plant: each rotor's largest thrust now, eᵢ k_f ϖ²_max (N).
    #[wasm_bindgen(js_name = rotorThrustLimits)]
    pub fn rotor_thrust_limits(&self) -> Vec<f64> {
        self.inner.rotor_thrust_limits().to_vec()
    }

    /// The rotor stuck now (1–4), or 0.
    #[wasm_bindgen(js_name = stuckRotor)]
    pub fn stuck_rotor(&self) -> u32 {
        self.inner.stuck_rotor()
    }

    /// Rotor 0–3 keeps `remaining` ∈ [0, 1] of its thrust from now on (0 = lost).
    #[wasm_bindgen(js_name = injectRotorEffectiveness)]
    pub fn inject_rotor_effectiveness(
        &mut self,
        rotor: u32,
        remaining: f64,
    ) -> Result<(), JsError> {
        self.inner.inject_rotor_effectiveness(rotor, remaining).map_err(js)
    }

    /// Rotor 0–3 sticks at its present speed from now on.
    #[wasm_bindgen(js_name = injectRotorStuck)]
    pub fn inject_rotor_stuck(&mut self, rotor: u32) -> Result<(), JsError> {
        self.inner.inject_rotor_stuck(rotor).map_err(js)
    }

    /// The centre of mass moves to [dx, dy, dz] (m) now.
    #[wasm_bindgen(js_name = injectComShift)]
    pub fn inject_com_shift(&mut self, dx: f64, dy: f64, dz: f64) -> Result<(), JsError> {
        self.inner.inject_com_shift(dx, dy, dz).map_err(js)
    }
}

/// Every single-run preset as JSON: `[{name, description, controller}]`.
#[wasm_bindgen]
pub fn presets() -> String {
    catalogue::presets_json()
}

/// One preset as a scenario file (JSON text).
#[wasm_bindgen(js_name = presetScenario)]
pub fn preset_scenario(name: &str) -> Result<String, JsError> {
    catalogue::preset_scenario_json(name).map_err(js)
}

/// Channel names in storage order, as JSON.
#[wasm_bindgen]
pub fn channels() -> String {
    catalogue::channels_json()
}

/// k_b √c_κ for FTC parameters given as JSON (rad).
#[wasm_bindgen(js_name = constraintBoundary)]
pub fn constraint_boundary(ftc_params_json: &str) -> Result<Vec<f64>, JsError> {
    catalogue::boundary_for_json(ftc_params_json).map(|b| b.to_vec()).map_err(js)
}

/// The core's parameter registry as JSON (`ftc_core::registry::to_json`): the sliders'
/// spans, every range, unit, symbol and equation.
#[wasm_bindgen]
pub fn registry() -> String {
    ftc_core::registry::to_json()
}

/// The laws of the main run's selector, as JSON `[{id, description, controller}]`.
#[wasm_bindgen]
pub fn laws() -> String {
    catalogue::laws_json()
}

/// The controller of a law for a plant (JSON of `PlantParams`), as a scenario file's
/// `controller` (JSON); the hardened law's gains and limits follow the plant.
#[wasm_bindgen(js_name = lawController)]
pub fn law_controller(law: &str, plant_json: &str) -> Result<String, JsError> {
    catalogue::law_controller_json(law, plant_json).map_err(js)
}

/// The airframes of the vehicle family with their published parameters, as JSON.
#[wasm_bindgen]
pub fn airframes() -> String {
    catalogue::airframes_json()
}

/// A fault campaign (`ftc campaign`'s file format), run one id at a time.
#[wasm_bindgen]
pub struct Campaign {
    inner: CampaignSession,
}

#[wasm_bindgen]
impl Campaign {
    /// From a campaign file's JSON text; errors name the JSON path and what is allowed.
    #[wasm_bindgen(constructor)]
    pub fn new(spec_json: &str) -> Result<Campaign, JsError> {
        CampaignSession::from_json(spec_json).map(|inner| Campaign { inner }).map_err(js)
    }

    /// Number of runs.
    pub fn total(&self) -> f64 {
        self.inner.total() as f64
    }

    /// `{factors: [..], metrics: [..]}`: the row's column names.
    #[wasm_bindgen(js_name = columnsJson)]
    pub fn columns_json(&self) -> String {
        self.inner.columns_json()
    }

    /// Run `id` and return its row as JSON (`{id, seed, factors, failed, failure_time,
    /// metrics}`, the seed as a decimal string).
    #[wasm_bindgen(js_name = runJson)]
    pub fn run_json(&self, id: u32) -> Result<String, JsError> {
        self.inner.run_json(u64::from(id)).map_err(js)
    }

    /// The scenario of run `id` (a scenario file), to replay it.
    #[wasm_bindgen(js_name = scenarioJson)]
    pub fn scenario_json(&self, id: u32) -> Result<String, JsError> {
        self.inner.scenario_json(u64::from(id)).map_err(js)
    }

    /// The campaign file as checked, defaults filled in.
    #[wasm_bindgen(js_name = specJson)]
    pub fn spec_json(&self) -> String {
        self.inner.spec_json()
    }
}
