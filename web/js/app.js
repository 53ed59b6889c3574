// The demo page: wires the controls to the wasm runs and the charts.
import { loadWasm, presetList, presetObject, registry, Run } from './sim.js';
import { GAINS, useRegistry, MODES, SPEEDS, FREE, parseHash, formatHash, family, freeScenario, buildScenarios, stepsDue, readGain, applyGains } from './state.js';
import { Charts } from './charts.js';

const $ = (id) => document.getElementById(id);
const AXES = ['roll', 'pitch', 'yaw'];
const MAX_BUDGET_MS = 12; // "as fast as possible": wasm time per frame
const METRICS_EVERY_MS = 250;

const state = { preset: 'paper-case1-dx-m4cm', mode: 'ftc', speed: '1', gains: {}, paused: false };
let presets = [];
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

function presetScenarioFor(name) {
  if (name === FREE) return freeScenario(presetObject('paper-case1-dx-m4cm'));
  return presetObject(name);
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
    scenario = presetScenarioFor(state.preset);
    const fam = state.preset === FREE ? 'paper' : family(state.preset);
    const ftcRef = presetObject(`${fam}-case2-constrained`).controller;
    ftcDefaults = ftcRef.params;
    const smcRef = presetObject(`${fam}-case2-smc-ndo`).controller;
    const sc = buildScenarios(scenario, state.mode, state.gains, ftcRef, smcRef);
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
  simTime = 0;
  lastFrame = null;
  $('events').replaceChildren();
  $('preset-description').textContent = scenario.description;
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
  return m;
}

function syncSliders() {
  const ftcParams = runs.ftc ? runs.ftc.controllerParams() : null;
  const plant = active()[0].plantParams();
  for (const g of GAINS) {
    const s = sliders.get(g.key);
    const disabled = g.target === 'ftc' && !ftcParams;
    s.input.disabled = disabled;
    const v = state.gains[g.key] ?? readGain(g, ftcParams ?? ftcDefaults, plant);
    s.input.value = String(v);
    s.output.textContent = disabled ? 'FTC only' : `${fmt(v)} ${g.unit === '—' ? '' : g.unit}`;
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
function writeHash() {
  const h = formatHash(state);
  history.replaceState(null, '', h);
  $('share-url').value = location.href;
}

function readHash() {
  const parsed = parseHash(location.hash, presets.map((p) => p.name));
  if (parsed.preset) state.preset = parsed.preset;
  state.mode = parsed.mode ?? defaultModeOf(state.preset);
  if (parsed.speed) state.speed = parsed.speed;
  state.gains = parsed.gains;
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
    d[camel(`${prefix}time-outside`)] = String(m.time_outside_constraint);
    d[camel(`${prefix}steps`)] = String(m.steps);
    d[camel(`${prefix}controller`)] = m.controller;
  };
  for (const k of Object.keys(d)) delete d[k];
  put('', m0);
  if (ms.length > 1) put('smc-', ms[1][1]);
  d.finished = String(allFinished());
  const head = ms.map(([k]) => `<th scope="col">${k === 'ftc' ? 'FTC' : 'SMC+NDO'}</th>`).join('');
  const row = (label, f) => `<tr><th scope="row">${label}</th>${ms.map(([, m]) => `<td>${f(m)}</td>`).join('')}</tr>`;
  const rows = [];
  AXES.forEach((a, i) => rows.push(row(`RMS error ${a} (rad)`, (m) => fmt(m.rms_error[i]))));
  AXES.forEach((a, i) => rows.push(row(`Max error ${a} (rad)`, (m) => fmt(m.max_error[i]))));
  rows.push(row('Time outside the constraint set (s)', (m) => fmt(m.time_outside_constraint)));
  rows.push(row('Largest excursion beyond it (rad)', (m) => fmt(m.largest_excursion)));
  rows.push(row('Saturated samples', (m) => `${(100 * m.saturated_fraction).toFixed(1)} %`));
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
  const li = document.createElement('li');
  li.textContent = `t = ${t.toFixed(3)} s: ${label}`;
  $('events').append(li);
  charts.setMarkers([...charts.markers, { t, label: tag }]);
  updateMetrics();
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
    ['Case 1, paper gains (CoM offset at 10 s)', (n) => /^paper-case1-dx/.test(n)],
    ['Case 2, paper gains (Δx = 4.5 cm)', (n) => /^paper-case2/.test(n)],
    ['Case 1, tuned gains', (n) => /^tuned-case1-dx/.test(n)],
    ['Case 2, tuned gains', (n) => /^tuned-case2/.test(n)],
    ['Case 1, SMC+NDO baseline', (n) => /-case1-smc-ndo-/.test(n)],
  ];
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
    state.mode = defaultModeOf(state.preset);
    state.gains = {};
    syncRadios();
    start();
  });

  for (const el of document.querySelectorAll('input[name=mode]')) {
    el.addEventListener('change', () => {
      state.mode = el.value;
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
    if (location.hash === formatHash(state)) return;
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
