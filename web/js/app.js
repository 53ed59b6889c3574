// The demo page: wires the controls to the wasm runs and the charts.
import { loadWasm, presetList, presetObject, registry, Run, lawList, lawController, airframeList } from './sim.js';
import { GAINS, useRegistry, MODES, SPEEDS, FREE, PAPER_PLANT, parseHash, formatHash, family, presetGroup, presetForAirframe, lawOf, freeScenario, buildScenarios, stepsDue, readGain, applyGains } from './state.js';
import { Charts } from './charts.js';
import { RotorPanel } from './rotors.js';
import { CampaignPanel } from './campaign.js';

const $ = (id) => document.getElementById(id);
const AXES = ['roll', 'pitch', 'yaw'];
const MAX_BUDGET_MS = 12; // "as fast as possible": wasm time per frame
const METRICS_EVERY_MS = 250;

// `law`: the user's pick for the main run (null: the preset's own); `replay`: a campaign
// run's scenario being replayed instead of the preset.
const state = { preset: 'paper-case1-dx-m4cm', law: null, airframe: PAPER_PLANT, mode: 'ftc', speed: '1', gains: {}, paused: false, replay: null };
let presets = [];
let laws = [];
let airframes = [];
let rotorPanel = null;
let campaignPanel = null;
let wantedCampaign = {};
let refs = null; // { ftcRef, smcRef, ownLaw }: the comparison controllers of the scenario
let runs = { ftc: null, smc: null };
let charts = null;
let scenario = null; // the preset (or free) scenario the runs were built from
let ftcDefaults = null; // the family's FTC gains, shown on the sliders when no FTC runs
let simTime = 0; // target simulated time for ×1 / ×10
let lastFrame = null;
let lastMetrics = 0;
const sliders = new Map();
// Per-frame work, read by web/bench/bench.mjs (frame rate and cost at ×10).
const stats = { frames: 0, workMs: [] };
window.ftcDemoStats = stats;

function showError(msg) {
  const el = $('error');
  el.textContent = msg;
  el.hidden = !msg;
}

function active() {
  return [runs.ftc, runs.smc].filter(Boolean);
}

function presetScenarioFor(name, airframe) {
  if (name === FREE) return freeScenario(presetObject(airframe === PAPER_PLANT ? 'paper-case1-dx-m4cm' : `family-${airframe}-nominal`));
  return presetObject(name);
}

function airframeOf(name) {
  return presets.find((p) => p.name === name)?.airframe ?? PAPER_PLANT;
}

/** The law the main run flies: the user's pick, else the scenario's own (the paper's law
 * for an SMC+NDO preset, whose comparison FTC is the paper's). */
function effectiveLaw() {
  if (state.law) return state.law;
  const own = refs?.ownLaw ?? 'paper';
  return own === 'smc_ndo' ? 'paper' : own;
}

/** The main run's controller of the selected law, or null when it is the scenario's own. */
function lawControllerFor(sc) {
  const law = effectiveLaw();
  const own = lawOf(sc.controller);
  if (law === own || (own === 'smc_ndo' && law === 'paper')) return null;
  return lawController(law, sc.plant);
}

/** The scenarios of the current state: `{ ftc, smc }` (either null). */
function currentScenarios(mode = state.mode) {
  return buildScenarios(scenario, mode, state.gains, refs.ftcRef, refs.smcRef, lawControllerFor(scenario));
}

function defaultModeOf(name) {
  if (name === FREE) return 'ftc';
  const p = presets.find((x) => x.name === name);
  return p && p.controller === 'smc_ndo' ? 'smc_ndo' : 'ftc';
}

// ---- building the runs ---------------------------------------------------------------
function start() {
  for (const r of active()) r.free();
  runs = { ftc: null, smc: null };
  showError('');
  try {
    scenario = state.replay ? structuredClone(state.replay) : presetScenarioFor(state.preset, state.airframe);
    const fam = state.preset === FREE || state.replay ? 'paper' : family(state.preset);
    const ftcRef = presetObject(`${fam}-case2-constrained`).controller;
    const smcRef = presetObject(`${fam}-case2-smc-ndo`).controller;
    refs = { ftcRef, smcRef, ownLaw: lawOf(scenario.controller) };
    const sc = currentScenarios();
    // The FTC sliders show the main run's FTC gains, or the family's when it flies another law.
    const main = currentScenarios('ftc').ftc.controller;
    ftcDefaults = main.type === 'ftc' ? main.params : ftcRef.params;
    runs.ftc = sc.ftc ? new Run(sc.ftc) : null;
    runs.smc = sc.smc ? new Run(sc.smc) : null;
  } catch (e) {
    for (const r of active()) r.free();
    runs = { ftc: null, smc: null };
    showError(`Could not start: ${e.message}`);
    setStatus('error', 'Stopped: the scenario was refused.');
    return;
  }
  const first = active()[0];
  charts.rebuild(state.mode, first.scenario.duration, first.total);
  charts.setMarkers(scheduledFaults(first.scenario));
  charts.setLimits(first.scenario.plant.moment_limit);
  simTime = 0;
  lastFrame = null;
  $('events').replaceChildren();
  $('preset-description').textContent = state.replay ? `Replaying ${scenario.name} of the campaign below: ${replayNote}` : scenario.description;
  const rotorLevel = !!scenario.plant.rotor_level;
  $('rotors').hidden = !rotorLevel;
  $('faults').hidden = rotorLevel;
  rotorPanel.setAirframe(rotorLevel ? airframes.find((a) => a.id === state.airframe) ?? airframeFromPlant(scenario.plant) : null);
  rotorPanel.update(first);
  syncLaw();
  showAirframe();
  campaignPanel.setBase(campaignBase(), wantedCampaign);
  wantedCampaign = {};
  syncSliders();
  writeHash();
  updateMetrics();
  charts.update(runs);
  setStatus(state.paused ? 'paused' : 'running');
}

/** The scenario's own fault onsets inside the horizon, for the chart markers. */
function scheduledFaults(sc) {
  const p = sc.plant;
  const m = [];
  if (p.effectiveness.some((l) => l !== 1) && p.fault_time < sc.duration) m.push({ t: p.fault_time, label: 'loss' });
  if (p.com_offset.some((d) => d !== 0) && p.com_offset_time < sc.duration) m.push({ t: p.com_offset_time, label: 'CoM' });
  if (p.stuck_moment.some((u) => u !== 0) && p.stuck_time < sc.duration) m.push({ t: p.stuck_time, label: 'stuck' });
  if (p.rotor_level) {
    p.rotors.effectiveness.forEach((e, i) => {
      if (e !== 1 && p.rotors.effectiveness_time[i] < sc.duration) m.push({ t: p.rotors.effectiveness_time[i], label: `rotor ${i + 1}` });
    });
    if (p.rotors.stuck_rotor > 0 && p.rotors.stuck_time < sc.duration) m.push({ t: p.rotors.stuck_time, label: `rotor ${p.rotors.stuck_rotor} stuck` });
  }
  return m;
}

let replayNote = '';

/** The airframe whose rotors a plant has (a replayed run's), if any. */
function airframeFromPlant(plant) {
  return airframes.find((a) => a.rotors.arm_length === plant.rotors.arm_length && a.rotors.thrust_coefficient === plant.rotors.thrust_coefficient) ?? null;
}

/** The scenario a campaign varies: the main run as it starts (law, gains, scheduled faults). */
function campaignBase() {
  const sc = currentScenarios(state.mode === 'smc_ndo' ? 'smc_ndo' : 'ftc');
  const b = structuredClone(sc.ftc ?? sc.smc);
  b.name = state.replay ? scenario.name : state.preset;
  return b;
}

// ---- law and airframe ----------------------------------------------------------------
function syncLaw() {
  const sel = $('law');
  const law = effectiveLaw();
  sel.value = law;
  const noMain = state.mode === 'smc_ndo';
  sel.disabled = noMain;
  const l = laws.find((x) => x.id === law);
  $('law-description').textContent = noMain ? 'SMC+NDO alone: choose “The selected law” or “Both” to fly a law.' : `${l ? l.description : law}. Changing it starts that law now, from its own initial states; Reset starts it at t = 0.`;
}

function onLaw() {
  const law = $('law').value;
  state.law = law;
  if (!runs.ftc) return syncLaw();
  try {
    const ctl = currentScenarios('ftc').ftc.controller;
    const t = runs.ftc.now();
    runs.ftc.setController(ctl);
    addEvent(t, `law → ${law}`, `law ${law}`);
    showError('');
  } catch (e) {
    showError(`Law ${law}: ${e.message}`);
  }
  syncLaw();
  syncSliders();
  campaignPanel.setBase(campaignBase());
  updateMetrics();
  writeHash();
}

function showAirframe() {
  $('airframe').value = state.replay ? airframeFromPlant(scenario.plant)?.id ?? PAPER_PLANT : state.airframe;
  const el = $('airframe-params');
  const a = airframes.find((x) => x.id === $('airframe').value);
  const num = (v) => fmt(v);
  if (!a) {
    const p = scenario.plant;
    el.innerHTML = `The paper's plant: per-axis actuators of eqs. (8)–(9), J* = diag(${p.inertia.map(num).join(', ')}) kg·m², m = ${num(p.mass)} kg, u_max = ${p.moment_limit.map(num).join(', ')} N·m.`;
    return;
  }
  const r = a.rotors;
  const rows = [
    ['m', `${num(a.mass)} kg`],
    ['J', `diag(${a.inertia.map(num).join(', ')}) kg·m²`],
    ['arm l, angle α', `${num(r.arm_length)} m, ${num((r.arm_angle * 180) / Math.PI)}°`],
    ['k_f', `${num(r.thrust_coefficient)} N/(rad/s)²`],
    ['k_m', `${num(r.drag_coefficient)} N·m/(rad/s)²`],
    ['ϖ range', `${num(r.speed_min)}–${num(r.speed_max)} rad/s`],
    ['τ_m', `${num(r.time_constant)} s`],
    ['moment authority at hover', `${a.moment_authority.map(num).join(', ')} N·m`],
  ];
  el.innerHTML = `<table data-airframe="${a.id}"><tbody>${rows.map(([k, v]) => `<tr><th scope="row">${k}</th><td>${v}</td></tr>`).join('')}</tbody></table><span>Source: ${a.source}.</span>`;
}

function syncSliders() {
  const ftcParams = runs.ftc && runs.ftc.kind === 'ftc' ? runs.ftc.controllerParams() : null;
  const plant = active()[0].plantParams();
  for (const g of GAINS) {
    const s = sliders.get(g.key);
    const notRead = g.paperOnly && ftcParams && ftcParams.law !== 'paper';
    const disabled = (g.target === 'ftc' && !ftcParams) || notRead;
    s.input.disabled = disabled;
    const v = state.gains[g.key] ?? readGain(g, ftcParams ?? ftcDefaults, plant);
    s.input.value = String(v);
    s.output.textContent = notRead ? 'paper law only' : disabled ? 'FTC only' : `${fmt(v)} ${g.unit === '—' ? '' : g.unit}`;
  }
  updateBoundaryNote();
}

function updateBoundaryNote() {
  const el = $('boundary-note');
  if (!el) return;
  if (!runs.ftc) {
    el.textContent = 'Constraint set (judged for both controllers): the FTC defaults’ k_b√c_κ.';
    return;
  }
  const b = runs.ftc.boundary();
  el.textContent = `Constraint set |γᵢ| < k_b√c_κ = ${b.map((v) => fmt(v)).join(', ')} rad (${b.map((v) => fmt((v * 180) / Math.PI)).join(', ')}°).`;
}

function fmt(v) {
  if (v === 0) return '0';
  const a = Math.abs(v);
  return a >= 1000 || a < 1e-3 ? v.toExponential(3) : String(Number(v.toPrecision(4)));
}

// ---- hash ------------------------------------------------------------------------------
function hashState() {
  return { ...state, law: runs.ftc || state.law ? effectiveLaw() : null, campaign: campaignPanel?.hashState() };
}

function writeHash() {
  const h = formatHash(hashState());
  history.replaceState(null, '', h);
  $('share-url').value = location.href;
}

function readHash() {
  const names = presets.map((p) => p.name);
  const parsed = parseHash(location.hash, names, { laws: laws.map((l) => l.id), airframes: airframes.map((a) => a.id) });
  state.replay = null;
  if (parsed.preset) state.preset = parsed.preset;
  if (parsed.airframe) {
    if (!parsed.preset) state.preset = presetForAirframe(state.preset, parsed.airframe, parsed.law, names);
    const flies = state.preset === FREE ? parsed.airframe : airframeOf(state.preset);
    if (flies !== parsed.airframe) parsed.errors.push(`airframe \`${parsed.airframe}\` in the URL does not match preset \`${state.preset}\`, which flies \`${flies}\``);
    state.airframe = flies;
  } else {
    state.airframe = state.preset === FREE ? PAPER_PLANT : airframeOf(state.preset);
  }
  state.law = parsed.law;
  state.mode = parsed.mode ?? defaultModeOf(state.preset);
  if (parsed.speed) state.speed = parsed.speed;
  state.gains = parsed.gains;
  wantedCampaign = parsed.campaign;
  return parsed.errors;
}

// ---- the loop --------------------------------------------------------------------------
function setStatus(kind, text) {
  const st = $('status');
  const r = active()[0];
  st.dataset.state = kind;
  if (text) {
    st.textContent = text;
    return;
  }
  const t = r ? r.length * r.scenario.step : 0;
  st.dataset.time = String(t);
  const speed = state.speed === 'max' ? 'as fast as possible' : `×${state.speed}`;
  const what = { running: `running ${speed}`, paused: 'paused', finished: 'finished' }[kind] ?? kind;
  st.textContent = `t = ${t.toFixed(2)} s of ${r ? r.scenario.duration : 0} s — ${what}`;
  $('run-toggle').textContent = state.paused ? 'Resume' : 'Pause';
  $('run-toggle').disabled = kind === 'finished';
}

function allFinished() {
  return active().every((r) => r.finished);
}

function advance(n) {
  for (const r of active()) r.step(n);
}

function frame(ts) {
  requestAnimationFrame(frame);
  const rs = active();
  if (rs.length === 0) return;
  const dt = lastFrame === null ? 0 : Math.min(0.1, (ts - lastFrame) / 1000);
  lastFrame = ts;
  if (state.paused || allFinished()) return;
  const w0 = performance.now();
  const first = rs[0];
  const h = first.scenario.step;
  if (state.speed === 'max') {
    const t0 = performance.now();
    do advance(250);
    while (!allFinished() && performance.now() - t0 < MAX_BUDGET_MS);
  } else {
    // Paced by the run that is furthest on (the other may have stopped early).
    const furthest = Math.max(...rs.map((r) => r.length));
    simTime += dt * Number(state.speed);
    const n = stepsDue(simTime, h, furthest, first.total);
    if (n > 0) advance(n);
    simTime = Math.min(simTime, first.total * h);
  }
  charts.update(runs);
  if (!$('rotors').hidden) rotorPanel.update(rs[0]);
  const done = allFinished();
  if (done || ts - lastMetrics > METRICS_EVERY_MS) {
    updateMetrics();
    lastMetrics = ts;
  }
  setStatus(done ? 'finished' : 'running');
  stats.frames++;
  // uPlot draws in a microtask queued by setData; this one runs after it, so drawing counts.
  queueMicrotask(() => {
    if (stats.workMs.length < 100000) stats.workMs.push(performance.now() - w0);
  });
  if (done) {
    const why = rs.map((r) => r.stoppedEarly()).filter(Boolean);
    if (why.length) showError(`The run stopped early: ${why.join('; ')}`);
  }
}

// ---- metrics ---------------------------------------------------------------------------
function updateMetrics() {
  const el = $('metrics');
  const rs = [['ftc', runs.ftc], ['smc', runs.smc]].filter(([, r]) => r);
  if (rs.length === 0) return;
  const ms = rs.map(([k, r]) => [k, r.metrics()]);
  const [, m0] = ms[0];
  const d = el.dataset;
  const put = (prefix, m) => {
    AXES.forEach((a, i) => {
      d[camel(`${prefix}rms-${a}`)] = String(m.rms_error[i]);
      d[camel(`${prefix}max-${a}`)] = String(m.max_error[i]);
    });
    AXES.forEach((a, i) => {
      d[camel(`${prefix}at-limit-${a}`)] = String(m.time_at_limit[i]);
      d[camel(`${prefix}tv-${a}`)] = String(m.command_variation[i]);
    });
    d[camel(`${prefix}time-outside`)] = String(m.time_outside_constraint);
    d[camel(`${prefix}steps`)] = String(m.steps);
    d[camel(`${prefix}controller`)] = m.controller;
  };
  for (const k of Object.keys(d)) delete d[k];
  put('', m0);
  if (runs.ftc) d.law = lawOf(runs.ftc.controller());
  if (ms.length > 1) put('smc-', ms[1][1]);
  d.finished = String(allFinished());
  const KIND = { pid: 'PID (PX4-style)', smc_ndo: 'SMC+NDO' };
  const mainLabel = runs.ftc ? (runs.ftc.kind === 'ftc' ? `FTC, ${lawOf(runs.ftc.controller())} law` : KIND[runs.ftc.kind] ?? runs.ftc.kind) : '';
  const head = ms.map(([k]) => `<th scope="col">${k === 'ftc' ? mainLabel : 'SMC+NDO'}</th>`).join('');
  const row = (label, f) => `<tr><th scope="row">${label}</th>${ms.map(([, m]) => `<td>${f(m)}</td>`).join('')}</tr>`;
  const rows = [];
  AXES.forEach((a, i) => rows.push(row(`RMS error ${a} (rad)`, (m) => fmt(m.rms_error[i]))));
  AXES.forEach((a, i) => rows.push(row(`Max error ${a} (rad)`, (m) => fmt(m.max_error[i]))));
  rows.push(row('Time outside the constraint set (s)', (m) => fmt(m.time_outside_constraint)));
  rows.push(row('Largest excursion beyond it (rad)', (m) => fmt(m.largest_excursion)));
  rows.push(row('Saturated samples', (m) => `${(100 * m.saturated_fraction).toFixed(1)} %`));
  AXES.forEach((a, i) => rows.push(row(`Time at the limit (${a})`, (m) => `${(100 * m.time_at_limit[i]).toFixed(1)} %`)));
  AXES.forEach((a, i) => rows.push(row(`Command variation Σ|Δτ${'xyz'[i]}|/(u_max·T) (1/s)`, (m) => fmt(m.command_variation[i]))));
  el.innerHTML = `<table><caption>Errors are |γᵢ − γcᵢ| after the ${fmt(rs[0][1].scenario.transient)} s transient; ${m0.steps} samples so far.</caption><thead><tr><td></td>${head}</tr></thead><tbody>${rows.join('')}</tbody></table><p class="note" id="boundary-note"></p>`;
  updateBoundaryNote();
}

function camel(s) {
  return s.replace(/-([a-z])/g, (_, c) => c.toUpperCase());
}

// ---- live changes ----------------------------------------------------------------------
function onSlider(g, input) {
  const v = Number(input.value);
  state.gains[g.key] = v;
  try {
    const one = { [g.key]: v };
    if (g.target === 'plant') {
      for (const r of active()) r.setPlantParams(applyGains(null, r.plantParams(), one).plant);
    } else if (runs.ftc) {
      runs.ftc.setControllerParams(applyGains(runs.ftc.controllerParams(), runs.ftc.plantParams(), one).ftc);
    }
    showError('');
  } catch (e) {
    showError(`${g.symbol}: ${e.message}`);
  }
  sliders.get(g.key).output.textContent = `${fmt(v)} ${g.unit === '—' ? '' : g.unit}`;
  updateBoundaryNote();
  writeHash();
}

function inject(label, fn, tag) {
  const rs = active();
  if (rs.length === 0) return;
  const t = rs[0].now();
  try {
    for (const r of rs) fn(r);
    showError('');
  } catch (e) {
    showError(`${label}: ${e.message}`);
    return;
  }
  addEvent(t, label, tag);
  if (!$('rotors').hidden) rotorPanel.update(rs[0]);
  updateMetrics();
}

function addEvent(t, label, tag) {
  const li = document.createElement('li');
  li.textContent = `t = ${t.toFixed(3)} s: ${label}`;
  $('events').append(li);
  charts.setMarkers([...charts.markers, { t, label: tag }]);
}

function numberInput(id, min, max) {
  const el = $(id);
  const v = Number(el.value);
  if (el.value.trim() === '' || !Number.isFinite(v) || v < min || v > max) {
    throw new Error(`${el.labels?.[0]?.textContent ?? id} must be a number in [${min}, ${max}]`);
  }
  return v;
}

function guarded(label, f) {
  return () => {
    try {
      f();
    } catch (e) {
      showError(`${label}: ${e.message}`);
    }
  };
}

function exportCsv() {
  for (const [k, r] of [['ftc', runs.ftc], ['smc_ndo', runs.smc]]) {
    if (!r) continue;
    const blob = new Blob([r.csv()], { type: 'text/csv' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = `${state.preset}.${k}.csv`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }
}

// ---- setup -----------------------------------------------------------------------------
function buildControls() {
  const sel = $('preset');
  const groups = [
    ['Paper: the article’s law and gains, Cases 1 and 2', 'paper'],
    ['Tuned: the paper’s law, our tuned gains', 'tuned'],
    ['Hardened: the law with the engineering repairs', 'hardened'],
    ['PID: the PX4-style cascaded baseline, default gains', 'pid'],
    ['Family: four airframes, rotor-level, hardened law', 'family'],
  ].map(([label, g]) => [label, (n) => presetGroup(n) === g]);
  for (const [label, test] of groups) {
    const og = document.createElement('optgroup');
    og.label = label;
    for (const p of presets.filter((x) => test(x.name))) {
      const o = document.createElement('option');
      o.value = p.name;
      o.textContent = p.description;
      og.append(o);
    }
    sel.append(og);
  }
  const free = document.createElement('option');
  free.value = FREE;
  free.textContent = 'Free mode: no scheduled fault, 120 s; inject your own';
  sel.append(free);
  sel.addEventListener('change', () => {
    state.preset = sel.value;
    state.replay = null;
    state.law = null;
    if (state.preset !== FREE) state.airframe = airframeOf(state.preset);
    state.mode = defaultModeOf(state.preset);
    state.gains = {};
    syncRadios();
    start();
  });
  const lawSel = $('law');
  for (const l of laws) lawSel.append(new Option(l.id === 'paper' ? 'paper — eqs. (17)–(43) as printed' : `${l.id} — ${l.description}`, l.id));
  lawSel.addEventListener('change', onLaw);
  const afSel = $('airframe');
  afSel.append(new Option('paper’s plant — per-axis actuators, eqs. (8)–(9)', PAPER_PLANT));
  for (const a of airframes) afSel.append(new Option(`${a.id} — ${Number(a.mass.toPrecision(3))} kg, rotor-level (${a.source})`, a.id));
  afSel.addEventListener('change', () => {
    state.airframe = afSel.value;
    state.replay = null;
    state.preset = presetForAirframe(state.preset, state.airframe, effectiveLaw(), presets.map((p) => p.name));
    state.mode = state.mode === 'ftc' || state.mode === 'both' ? state.mode : defaultModeOf(state.preset);
    state.gains = {};
    syncRadios();
    start();
  });
  rotorPanel = new RotorPanel({ inject });
  campaignPanel = new CampaignPanel({
    getBase: campaignBase,
    onReplay: (sc, id, row) => {
      state.replay = sc;
      replayNote = row.failed ? `failed (left the envelope) at t = ${row.failure_time} s` : 'stayed in the envelope';
      state.mode = sc.controller.type === 'smc_ndo' ? 'smc_ndo' : 'ftc';
      state.law = null;
      state.paused = false;
      if (state.speed === '1') state.speed = 'max';
      syncRadios();
      start();
      document.getElementById('plots').scrollIntoView({ block: 'start' });
    },
    onChange: () => writeHash(),
    showError,
  });

  for (const el of document.querySelectorAll('input[name=mode]')) {
    el.addEventListener('change', () => {
      state.mode = el.value;
      state.replay = null;
      start();
    });
  }
  for (const el of document.querySelectorAll('input[name=speed]')) {
    el.addEventListener('change', () => {
      state.speed = el.value;
      simTime = active()[0] ? active()[0].length * active()[0].scenario.step : 0;
      writeHash();
    });
  }

  const box = $('gains');
  for (const g of GAINS) {
    const row = document.createElement('div');
    row.className = 'slider';
    const id = `gain-${g.key}`;
    const label = document.createElement('label');
    label.htmlFor = id;
    // `k_N` is written k<sub>N</sub> on the page (the plain form stays in messages and the URL).
    const sym = g.symbol.replace(/_(.+)$/, '<sub>$1</sub>');
    label.innerHTML = `<span class="sym">${sym}</span> ${g.name.replace(/_b/g, '<sub>b</sub>')} <span class="eq">eq. ${g.eq}</span>`;
    const input = document.createElement('input');
    Object.assign(input, { type: 'range', id, min: g.min, max: g.max, step: g.step });
    input.dataset.gain = g.key;
    const output = document.createElement('output');
    output.htmlFor = id;
    output.id = `${id}-value`;
    input.setAttribute('aria-describedby', output.id);
    input.addEventListener('input', () => onSlider(g, input));
    row.append(label, input, output);
    box.append(row);
    sliders.set(g.key, { input, output });
  }

  $('run-toggle').addEventListener('click', togglePause);
  $('reset').addEventListener('click', () => start());
  for (let i = 0; i < 3; i++) {
    $(`fault-loe-${i}`).addEventListener(
      'click',
      guarded('Loss of effectiveness', () => {
        const l = numberInput('loe-remaining', 0, 1);
        inject(`${AXES[i]} actuator keeps ${Math.round(l * 100)} % (l${'xyz'[i]} = ${l})`, (r) => r.injectEffectiveness(i, l), `loss ${'xyz'[i]}`);
      }),
    );
  }
  $('fault-stuck').addEventListener(
    'click',
    guarded('Stuck fault', () => {
      const axis = Number($('stuck-axis').value);
      const m = numberInput('stuck-moment', -10, 10);
      inject(`${AXES[axis]} actuator stuck, ū${'xyz'[axis]} = ${m} N·m`, (r) => r.injectStuck(axis, m), `stuck ${'xyz'[axis]}`);
    }),
  );
  $('fault-com').addEventListener(
    'click',
    guarded('CoM shift', () => {
      const d = ['com-dx', 'com-dy', 'com-dz'].map((id) => numberInput(id, -20, 20) / 100);
      inject(`CoM moves to ρ̄ = [${d.map((v) => fmt(v * 100)).join(', ')}] cm`, (r) => r.injectComShift(d[0], d[1], d[2]), 'CoM');
    }),
  );
  $('export-csv').addEventListener('click', exportCsv);
  $('copy-link').addEventListener('click', async () => {
    writeHash();
    try {
      await navigator.clipboard.writeText(location.href);
    } catch {
      $('share-url').select();
    }
  });
  window.addEventListener('keydown', (ev) => {
    const tag = ev.target?.tagName;
    if (ev.ctrlKey || ev.metaKey || ev.altKey || tag === 'INPUT' || tag === 'SELECT' || tag === 'TEXTAREA') return;
    if (ev.key === 'p' || ev.key === 'P') togglePause();
    else if (ev.key === 'r' || ev.key === 'R') start();
  });
  window.addEventListener('hashchange', () => {
    if (location.hash === formatHash(hashState())) return;
    const errors = readHash();
    syncRadios();
    start();
    if (errors.length) showError(errors.join('; '));
  });
}

function togglePause() {
  if (allFinished()) return;
  state.paused = !state.paused;
  lastFrame = null;
  setStatus(state.paused ? 'paused' : 'running');
  if (state.paused) updateMetrics();
}

function syncRadios() {
  $('preset').value = state.preset;
  for (const el of document.querySelectorAll('input[name=mode]')) el.checked = el.value === state.mode;
  for (const el of document.querySelectorAll('input[name=speed]')) el.checked = el.value === state.speed;
}

async function main() {
  try {
    await loadWasm();
    useRegistry(registry());
  } catch (e) {
    showError(`The WebAssembly core did not load: ${e.message}`);
    setStatus('error', 'Not running.');
    return;
  }
  presets = presetList();
  laws = lawList();
  airframes = airframeList();
  charts = new Charts($('plots'));
  buildControls();
  const errors = readHash();
  if (!MODES.includes(state.mode)) state.mode = 'ftc';
  if (!SPEEDS.includes(state.speed)) state.speed = '1';
  syncRadios();
  start();
  if (errors.length) showError(errors.join('; '));
  requestAnimationFrame(frame);
}

main();
