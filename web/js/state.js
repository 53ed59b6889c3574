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
      // The registry says which gains only the paper's law reads (the hardened law has its own).
      const paperOnly = /Paper law only/.test(e.description);
      out.push({ key: t.key, symbol: e.symbol, name: t.label, unit: e.unit || '—', eq: e.equation, min: t.min, max: t.max, step: t.step, target, field: e.name, vector: e.elements.length > 1, paperOnly });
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

/** The paper's per-axis plant, beside the airframes of the vehicle family. */
export const PAPER_PLANT = 'paper';

/** A campaign factor in the URL: `id:lo:hi` (numbers in shortest round-trip form). */
export function formatFactor(f) {
  return `${f.id}:${String(f.lo)}:${String(f.hi)}`;
}

export function parseFactor(raw) {
  const [id, lo, hi, extra] = raw.split(':');
  const a = Number(lo);
  const b = Number(hi);
  if (!id || extra !== undefined || lo === undefined || hi === undefined || lo.trim() === '' || hi.trim() === '' || !Number.isFinite(a) || !Number.isFinite(b) || !(a < b)) return null;
  return { id, lo: a, hi: b };
}

/** Parse `#preset=…&law=…&airframe=…&mode=…&speed=…&k1=…&cx=…&cy=…&cruns=…`. Unknown or
 * malformed entries are reported in `errors` and ignored; the rest still applies.
 * `known` lists what is allowed: `{laws, airframes}` (ids). */
export function parseHash(hash, knownPresets, known = { laws: [], airframes: [] }) {
  const out = { preset: null, mode: null, speed: null, law: null, airframe: null, campaign: {}, gains: {}, errors: [] };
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
    } else if (key === 'law') {
      if (known.laws.includes(raw)) out.law = raw;
      else out.errors.push(`law \`${raw}\` in the URL is not one of ${known.laws.join(', ')}`);
    } else if (key === 'airframe') {
      const all = [PAPER_PLANT, ...known.airframes];
      if (all.includes(raw)) out.airframe = raw;
      else out.errors.push(`airframe \`${raw}\` in the URL is not one of ${all.join(', ')}`);
    } else if (key === 'cx' || key === 'cy') {
      const f = parseFactor(raw);
      if (f) out.campaign[key] = f;
      else out.errors.push(`campaign factor ${key} = \`${raw}\` in the URL is not id:min:max with min < max`);
    } else if (key === 'cruns') {
      const n = Number(raw);
      if (CAMPAIGN_RUNS.includes(n)) out.campaign.runs = n;
      else out.errors.push(`campaign runs \`${raw}\` in the URL is not one of ${CAMPAIGN_RUNS.join(', ')}`);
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
export function formatHash({ preset, law, airframe, mode, speed, gains, campaign }) {
  const parts = [`preset=${encodeURIComponent(preset)}`];
  if (law) parts.push(`law=${law}`);
  if (airframe) parts.push(`airframe=${airframe}`);
  parts.push(`mode=${mode}`);
  if (speed) parts.push(`speed=${speed}`);
  for (const g of GAINS) if (gains[g.key] !== undefined) parts.push(`${g.key}=${String(gains[g.key])}`);
  if (campaign?.cx) parts.push(`cx=${formatFactor(campaign.cx)}`);
  if (campaign?.cy) parts.push(`cy=${formatFactor(campaign.cy)}`);
  if (campaign?.runs) parts.push(`cruns=${campaign.runs}`);
  return '#' + parts.join('&');
}

/** Campaign sizes the page offers (a Sobol design is best at powers of two). */
export const CAMPAIGN_RUNS = [64, 128, 256, 512, 1024];

/** `paper` or `tuned`: which gain family a preset belongs to (the SMC+NDO and paper-law
 * references of the comparison are that family's). */
export function family(name) {
  return name.startsWith('tuned-') ? 'tuned' : 'paper';
}

/** What a preset shows, for the grouped preset list: `paper`, `tuned`, `hardened`, `pid`,
 * `family`. */
export function presetGroup(name) {
  for (const g of ['paper', 'tuned', 'hardened', 'pid', 'family']) if (name.startsWith(g + '-')) return g;
  return null;
}

/** The preset to switch to when the airframe selector changes: the same scenario on the
 * other airframe for a family preset; otherwise the family's rotor-fault scenario, or back
 * to Case 1 on the paper's plant (the hardened or PID one when that law is selected). */
export function presetForAirframe(current, airframe, law, knownPresets) {
  if (current === FREE) return FREE;
  const m = /^family-[a-z0-9]+-(.+)$/.exec(current);
  if (airframe === PAPER_PLANT) {
    const p = law === 'hardened' || law === 'pid' ? `${law}-case1-dx-m4cm` : 'paper-case1-dx-m4cm';
    return m ? p : current;
  }
  const want = `family-${airframe}-${m ? m[1] : 'rotor30'}`;
  return knownPresets.includes(want) ? want : `family-${airframe}-nominal`;
}

/** The free-mode scenario: the base's plant (the paper's, or an airframe's) and reference
 * with no scheduled fault, 120 s. */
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
  if (s.plant.rotors) {
    s.plant.rotors.effectiveness = [1, 1, 1, 1];
    s.plant.rotors.effectiveness_time = [0, 0, 0, 0];
    s.plant.rotors.stuck_rotor = 0;
    s.plant.rotors.stuck_time = 0;
  }
  return s;
}

/** The law a scenario's controller runs: `paper`/`hardened` for the FTC, else its type. */
export function lawOf(controller) {
  return controller.type === 'ftc' ? (controller.params?.law ?? 'paper') : controller.type;
}

/**
 * The scenarios to run. `preset` is the preset's scenario object; `ftcRef`/`smcRef` are the
 * family's FTC and SMC+NDO controllers (used when the preset's own controller is the other
 * kind); `lawCtl`, when given, is the main run's controller of the selected law (it replaces
 * the preset's own). Both runs share the plant, reference and disturbances. Returns
 * `{ ftc, smc }`, either null when not run; `ftc` is the main run, whatever its law.
 */
export function buildScenarios(preset, mode, gains, ftcRef, smcRef, lawCtl = null) {
  const own = preset.controller;
  const ftcCtl = lawCtl ?? (own.type === 'ftc' ? own : ftcRef);
  const smcCtl = own.type === 'smc_ndo' ? own : smcRef;
  const isFtc = ftcCtl.type === 'ftc';
  const { ftc: ftcParams, plant } = applyGains(isFtc ? ftcCtl.params : null, preset.plant, gains);
  const mainCtl = isFtc ? { type: 'ftc', params: ftcParams } : structuredClone(ftcCtl);
  const make = (controller, suffix) => ({ ...structuredClone(preset), name: preset.name + suffix, plant: structuredClone(plant), controller });
  return {
    ftc: mode === 'smc_ndo' ? null : make(mainCtl, own.type === 'ftc' && !lawCtl ? '' : ` (${lawOf(mainCtl)})`),
    smc: mode === 'ftc' ? null : make(structuredClone(smcCtl), own.type === 'smc_ndo' ? '' : ' (SMC+NDO)'),
  };
}

/** Steps to take this frame at speed ×1 or ×10: the sample due at `simTarget` seconds. */
export function stepsDue(simTarget, step, done, total) {
  const due = Math.min(total, Math.floor(simTarget / step + 1e-9));
  return Math.max(0, due - done);
}
