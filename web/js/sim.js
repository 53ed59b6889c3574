// The wasm core, wrapped: load it (browser: fetch; Node: bytes), list presets, and run a
// scenario with typed-array views straight into wasm memory (no copies).
import init, { initSync, Simulation, Campaign, presets, presetScenario, channels, registry as registryJson, laws as lawsJson, lawController as lawControllerJson, airframes as airframesJson } from '../pkg/ftc_wasm.js';

let wasm = null;
let channelNames = null;
let channelIndex = null;

function ready(exports) {
  wasm = exports;
  channelNames = JSON.parse(channels());
  channelIndex = new Map(channelNames.map((n, i) => [n, i]));
  return exports;
}

/** Browser: fetch and instantiate `pkg/ftc_wasm_bg.wasm` next to the module. */
export async function loadWasm(source) {
  if (wasm) return wasm;
  return ready(await init(source === undefined ? undefined : { module_or_path: source }));
}

/** Node or tests: instantiate from the .wasm bytes. */
export function loadWasmSync(bytes) {
  if (wasm) return wasm;
  return ready(initSync({ module: bytes }));
}

export function channelList() {
  if (!channelNames) throw new Error('the wasm module is not loaded yet');
  return channelNames.slice();
}

/** The core's parameter registry: `{ftc, smc_ndo, plant, scenario, signal}` (names, symbols,
 * units, ranges, sliders). */
export function registry() {
  return JSON.parse(registryJson());
}

/** The laws of the main run's selector: `[{id, description, controller}]`. */
export function lawList() {
  return JSON.parse(lawsJson());
}

/** The controller of `law` for a plant (parameter object), as a scenario's `controller`. */
export function lawController(law, plant) {
  return JSON.parse(lawControllerJson(law, JSON.stringify(plant)));
}

/** The vehicle family's airframes with their published parameters. */
export function airframeList() {
  return JSON.parse(airframesJson());
}

/** A campaign (`ftc campaign`'s file format) run id by id on the wasm core. */
export class CampaignRun {
  constructor(spec) {
    if (!wasm) throw new Error('the wasm module is not loaded yet');
    this.c = new Campaign(typeof spec === 'string' ? spec : JSON.stringify(spec));
    this.total = this.c.total();
    this.columns = JSON.parse(this.c.columnsJson());
  }
  run(id) {
    return JSON.parse(this.c.runJson(id));
  }
  scenario(id) {
    return JSON.parse(this.c.scenarioJson(id));
  }
  specText() {
    return this.c.specJson();
  }
  free() {
    this.c.free();
  }
}

export function presetList() {
  return JSON.parse(presets());
}

/** A preset as a scenario object (parsed scenario file). */
export function presetObject(name) {
  return JSON.parse(presetScenario(name));
}

/** One closed loop. `scenario` is a scenario object or a preset name. */
export class Run {
  constructor(scenario) {
    if (!wasm) throw new Error('the wasm module is not loaded yet');
    this.sim = typeof scenario === 'string' ? Simulation.fromPreset(scenario) : new Simulation(JSON.stringify(scenario));
    this.scenario = JSON.parse(this.sim.scenarioJson());
    this.kind = this.sim.controllerKind();
  }

  /** Advance up to `n` samples (a non-negative integer); returns how many were taken. */
  step(n) {
    if (!Number.isInteger(n) || n < 0 || n > 0xffffffff) throw new Error(`step(n): n = ${n} must be an integer in [0, 4294967295]`);
    return this.sim.step(n);
  }
  get length() {
    return this.sim.length;
  }
  get total() {
    return this.sim.totalSteps();
  }
  get finished() {
    return this.sim.finished();
  }
  now() {
    return this.sim.now();
  }
  stoppedEarly() {
    return this.sim.stoppedEarly() ?? null;
  }

  /** A Float64Array over the channel's samples in wasm memory. Valid until the next call
   * into wasm that may grow memory; take a fresh one each frame. */
  view(name) {
    const i = channelIndex.get(name);
    if (i === undefined) throw new Error(`unknown channel \`${name}\`; channels: ${channelNames.join(', ')}`);
    return new Float64Array(wasm.memory.buffer, this.sim.channelPtr(i), this.sim.length);
  }

  metrics() {
    return JSON.parse(this.sim.metricsJson());
  }
  boundary() {
    return Array.from(this.sim.boundary());
  }
  csv() {
    return this.sim.csv();
  }
  controllerParams() {
    return JSON.parse(this.sim.controllerParamsJson());
  }
  setControllerParams(p) {
    this.sim.setControllerParams(JSON.stringify(p));
  }
  plantParams() {
    return JSON.parse(this.sim.plantParamsJson());
  }
  setPlantParams(p) {
    this.sim.setPlantParams(JSON.stringify(p));
  }
  injectEffectiveness(axis, remaining) {
    this.sim.injectEffectiveness(axis, remaining);
  }
  injectStuck(axis, moment) {
    this.sim.injectStuck(axis, moment);
  }
  injectComShift(dx, dy, dz) {
    this.sim.injectComShift(dx, dy, dz);
  }
  /** Replace the controller now (`{type, params}`); it starts from its own initial states. */
  setController(c) {
    this.sim.setController(JSON.stringify(c));
    this.kind = this.sim.controllerKind();
  }
  controller() {
    return JSON.parse(this.sim.controllerJson());
  }
  rotorThrusts() {
    return Array.from(this.sim.rotorThrusts());
  }
  rotorThrustLimits() {
    return Array.from(this.sim.rotorThrustLimits());
  }
  stuckRotor() {
    return this.sim.stuckRotor();
  }
  injectRotorEffectiveness(rotor, remaining) {
    this.sim.injectRotorEffectiveness(rotor, remaining);
  }
  injectRotorStuck(rotor) {
    this.sim.injectRotorStuck(rotor);
  }
  free() {
    this.sim.free();
  }
}
