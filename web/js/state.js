// Page state without the DOM: the gain sliders' definitions, the URL hash, and how a preset,
// a comparison mode and gain overrides become the scenario(s) to run. Pure functions, so
// `node --test` checks them directly.

/** The sliders: every entry of the core's parameter registry that has a `tuning` (its URL
 * key, label and span), with the registry's symbol, unit and equation. `target` is the FTC
 * parameter object or the plant's, `field` the registry's path in it; vector gains are set
 * equal on the three axes. Empty until `useRegistry` is given the registry (wasm
 * `registry()` or `ftc registry`): the page keeps no copy of any range. */
export let GAINS = [];
let gainByKey = new Map();

/** The slider definitions of a registry object. */
export function gainsFrom(registry) {
  const out = [];
  for (const target of ['ftc', 'plant']) {
    for (const e of registry[target]) {
      if (!e.tuning) continue;
      const t = e.tuning;
      out.push({ key: t.key, symbol: e.symbol, name: t.label, unit: e.unit || '—', eq: e.equation, min: t.min, max: t.max, step: t.step, target, field: e.name, vector: e.elements.length > 1 });
    }
  }
  return out;
}

/** Make `GAINS` the registry's sliders; returns them. */
export function useRegistry(registry) {
  GAINS = gainsFrom(registry);
  gainByKey = new Map(GAINS.map((g) => [g.key, g]));
  return GAINS;
}

const getPath = (obj, path) => path.split('.').reduce((o, k) => o[k], obj);
function setPath(obj, path, value) {
  const keys = path.split('.');
  const last = keys.pop();
  keys.reduce((o, k) => o[k], obj)[last] = value;
}

export const MODES = ['ftc', 'smc_ndo', 'both'];
export const SPEEDS = ['1', '10', 'max'];
export const FREE = 'free';

/** Read a gain's value from FTC params (`ftc`) or plant params (`plant`). */
export function readGain(g, ftc, plant) {
  const v = getPath(g.target === 'plant' ? plant : ftc, g.field);
  return g.vector ? v[0] : v;
}

/** A copy of the parameter objects with the overrides applied. */
export function applyGains(ftc, plant, gains) {
  const f = ftc ? structuredClone(ftc) : null;
  const p = structuredClone(plant);
  for (const [key, value] of Object.entries(gains)) {
    const g = gainByKey.get(key);
    if (!g) throw new Error(`unknown gain \`${key}\``);
    const obj = g.target === 'plant' ? p : f;
    if (obj) setPath(obj, g.field, g.vector ? [value, value, value] : value);
  }
  return { ftc: f, plant: p };
}

/** Parse `#preset=…&mode=…&speed=…&k1=…`. Unknown or malformed entries are reported in
 * `errors` and ignored; the rest still applies. */
export function parseHash(hash, knownPresets) {
  const out = { preset: null, mode: null, speed: null, gains: {}, errors: [] };
  const text = (hash || '').replace(/^#/, '');
  if (!text) return out;
  for (const part of text.split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    const key = decodeURIComponent(eq < 0 ? part : part.slice(0, eq));
    const raw = eq < 0 ? '' : decodeURIComponent(part.slice(eq + 1));
    if (key === 'preset') {
      if (raw === FREE || knownPresets.includes(raw)) out.preset = raw;
      else out.errors.push(`unknown preset \`${raw}\` in the URL`);
    } else if (key === 'mode') {
      if (MODES.includes(raw)) out.mode = raw;
      else out.errors.push(`mode \`${raw}\` in the URL is not one of ${MODES.join(', ')}`);
    } else if (key === 'speed') {
      if (SPEEDS.includes(raw)) out.speed = raw;
      else out.errors.push(`speed \`${raw}\` in the URL is not one of ${SPEEDS.join(', ')}`);
    } else if (gainByKey.has(key)) {
      const g = gainByKey.get(key);
      const v = raw.trim() === '' ? NaN : Number(raw);
      if (Number.isFinite(v) && v >= g.min && v <= g.max) out.gains[key] = v;
      else out.errors.push(`${g.symbol} = \`${raw}\` in the URL is outside [${g.min}, ${g.max}] ${g.unit}`);
    } else {
      out.errors.push(`unknown URL field \`${key}\``);
    }
  }
  return out;
}

/** The hash for a state; numbers in shortest round-trip form, so a shared link reproduces the run. */
export function formatHash({ preset, mode, speed, gains }) {
  const parts = [`preset=${encodeURIComponent(preset)}`, `mode=${mode}`];
  if (speed) parts.push(`speed=${speed}`);
  for (const g of GAINS) if (gains[g.key] !== undefined) parts.push(`${g.key}=${String(gains[g.key])}`);
  return '#' + parts.join('&');
}

/** `paper` or `tuned`: which gain family a preset belongs to. */
export function family(name) {
  return name.startsWith('tuned-') ? 'tuned' : 'paper';
}

/** The free-mode scenario: the paper's plant and reference with no scheduled fault, 120 s. */
export function freeScenario(base) {
  const s = structuredClone(base);
  s.name = FREE;
  s.description = 'Free mode: no scheduled fault; inject your own';
  s.duration = 120;
  s.plant.com_offset = [0, 0, 0];
  s.plant.com_offset_time = 0;
  s.plant.effectiveness = [1, 1, 1];
  s.plant.fault_time = 0;
  s.plant.stuck_moment = [0, 0, 0];
  s.plant.stuck_time = 0;
  return s;
}

/**
 * The scenarios to run. `preset` is the preset's scenario object; `ftcRef`/`smcRef` are the
 * family's FTC and SMC+NDO controllers (used when the preset's own controller is the other
 * kind). Both runs share the plant, reference and disturbances. Returns `{ ftc, smc }`,
 * either null when not run.
 */
export function buildScenarios(preset, mode, gains, ftcRef, smcRef) {
  const own = preset.controller;
  const ftcCtl = own.type === 'ftc' ? own : ftcRef;
  const smcCtl = own.type === 'smc_ndo' ? own : smcRef;
  const { ftc: ftcParams, plant } = applyGains(ftcCtl.params, preset.plant, gains);
  const make = (controller, suffix) => ({ ...structuredClone(preset), name: preset.name + suffix, plant: structuredClone(plant), controller });
  return {
    ftc: mode === 'smc_ndo' ? null : make({ type: 'ftc', params: ftcParams }, own.type === 'ftc' ? '' : ' (FTC)'),
    smc: mode === 'ftc' ? null : make(structuredClone(smcCtl), own.type === 'smc_ndo' ? '' : ' (SMC+NDO)'),
  };
}

/** Steps to take this frame at speed ×1 or ×10: the sample due at `simTarget` seconds. */
export function stepsDue(simTarget, step, done, total) {
  const due = Math.min(total, Math.floor(simTarget / step + 1e-9));
  return Math.max(0, due - done);
}
