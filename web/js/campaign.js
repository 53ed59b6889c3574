// The campaign panel: two factors, a Sobol design of 64–1024 runs of the page's scenario,
// run in Web Workers on the wasm core; the failure map fills in as rows arrive, a click on
// a point replays that run in the main charts. The spec is an `ftc campaign` file.
import { CampaignRun } from './sim.js';
import { factorsFor, defaultFactors, buildSpec, rowRms, rowsCsv } from './campaign-spec.js';
import { CAMPAIGN_RUNS } from './state.js';

const $ = (id) => document.getElementById(id);
const PAD = { left: 56, right: 12, top: 10, bottom: 40 };

/** Colour of an RMS value on [0, top]: blue (small) to yellow (large). */
function rmsColour(v, top) {
  const u = top > 0 ? Math.min(1, Math.max(0, v / top)) : 0;
  const h = 230 - 180 * u;
  return `hsl(${h}, 75%, ${38 + 18 * u}%)`;
}

export class CampaignPanel {
  /**
   * `getBase()` returns the scenario object the campaign varies (the page's main run as it
   * starts); `onReplay(scenario, id)` replays one run; `onChange()` is told when the picked
   * factors or size change (for the URL); `showError(msg)` reports in the page.
   */
  constructor({ getBase, onReplay, onChange, showError }) {
    Object.assign(this, { getBase, onReplay, onChange, showError });
    this.workers = [];
    this.rows = new Map();
    this.campaign = null;
    this.running = false;
    this.picks = null;
    this.runs = 64;
    this.stats = { started: 0, finished: 0, total: 0, seconds: 0 };
    window.ftcCampaignStats = this.stats;
    window.ftcCampaignPanel = this;
    this.build();
  }

  build() {
    const hw = Math.max(1, navigator.hardwareConcurrency || 1);
    const sel = $('campaign-runs');
    for (const n of CAMPAIGN_RUNS) sel.append(new Option(`${n} runs`, String(n)));
    const wk = $('campaign-workers');
    for (let n = 1; n <= hw; n++) wk.append(new Option(`${n} worker${n > 1 ? 's' : ''}`, String(n)));
    // One core is left to the page when there is more than one.
    wk.value = String(Math.max(1, hw - 1));
    $('campaign-workers-note').textContent = `navigator.hardwareConcurrency = ${hw}`;
    for (const axis of ['x', 'y']) {
      $(`campaign-${axis}`).addEventListener('change', () => {
        const f = this.known.find((k) => k.id === $(`campaign-${axis}`).value);
        $(`campaign-${axis}-lo`).value = String(f.lo);
        $(`campaign-${axis}-hi`).value = String(f.hi);
        this.readPicks();
      });
      for (const end of ['lo', 'hi']) $(`campaign-${axis}-${end}`).addEventListener('change', () => this.readPicks());
    }
    sel.addEventListener('change', () => {
      this.runs = Number(sel.value);
      this.onChange();
    });
    $('campaign-start').addEventListener('click', () => this.start());
    $('campaign-cancel').addEventListener('click', () => this.cancel('cancelled'));
    $('campaign-export-spec').addEventListener('click', () => this.exportSpec());
    $('campaign-export-rows').addEventListener('click', () => this.exportRows());
    const canvas = $('campaign-map');
    canvas.addEventListener('click', (ev) => this.pick(ev));
    canvas.addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter' && this.rows.size) this.replayId(this.selected ?? Math.min(...this.rows.keys()));
    });
    new ResizeObserver(() => this.draw()).observe(canvas);
  }

  /** Offer the factors of a base scenario; keep `wanted` picks (from the URL) that fit. */
  setBase(base, wanted = {}) {
    this.known = factorsFor(base);
    const dflt = defaultFactors(base);
    const keep = (w, d) => (w && this.known.some((k) => k.id === w.id) ? w : { id: d.id, lo: d.lo, hi: d.hi });
    // The user's picks stay while the factors on offer do (same kind of plant and horizon).
    const signature = JSON.stringify(this.known);
    const cur = signature === this.signature ? (this.picks ?? []) : [];
    this.signature = signature;
    const px = keep(wanted.cx ?? cur[0], dflt[0]);
    let py = keep(wanted.cy ?? cur[1], dflt[1]);
    if (py.id === px.id) py = keep(null, this.known.find((k) => k.id !== px.id));
    if (wanted.runs) this.runs = wanted.runs;
    $('campaign-runs').value = String(this.runs);
    for (const [axis, p] of [['x', px], ['y', py]]) {
      const s = $(`campaign-${axis}`);
      s.replaceChildren(...this.known.map((k) => new Option(`${k.label}${k.unit ? ` (${k.unit})` : ''}`, k.id)));
      s.value = p.id;
      $(`campaign-${axis}-lo`).value = String(p.lo);
      $(`campaign-${axis}-hi`).value = String(p.hi);
    }
    this.picks = [px, py];
  }

  readPicks() {
    this.picks = ['x', 'y'].map((a) => ({ id: $(`campaign-${a}`).value, lo: Number($(`campaign-${a}-lo`).value), hi: Number($(`campaign-${a}-hi`).value) }));
    this.onChange();
  }

  /** What the URL keeps: `{cx, cy, runs}`. */
  hashState() {
    return this.picks ? { cx: this.picks[0], cy: this.picks[1], runs: this.runs } : {};
  }

  spec() {
    return buildSpec(this.getBase(), this.picks, this.runs);
  }

  setStatus(kind, text) {
    const st = $('campaign-status');
    st.dataset.state = kind;
    st.textContent = text;
  }

  start() {
    if (this.running) return;
    let spec;
    let text;
    try {
      this.readPicks();
      spec = this.spec();
      text = JSON.stringify(spec);
      this.campaign?.free();
      this.campaign = new CampaignRun(text); // checks the spec here, errors named by path
    } catch (e) {
      this.showError(`Campaign: ${e.message}`);
      this.setStatus('error', 'Not started: the campaign file was refused.');
      return;
    }
    this.showError('');
    this.specText = this.campaign.specText();
    this.envelope = JSON.parse(this.specText).envelope;
    this.rows = new Map();
    this.selected = null;
    this.pickedAxes = this.picks.map((p) => ({ ...p, ...this.known.find((k) => k.id === p.id) }));
    const total = this.campaign.total;
    const ids = Array.from({ length: total }, (_, i) => i);
    const n = Math.min(Number($('campaign-workers').value), total);
    this.running = true;
    this.t0 = performance.now();
    Object.assign(this.stats, { started: this.t0, finished: 0, total, seconds: 0, workers: n });
    $('campaign-start').disabled = true;
    $('campaign-cancel').disabled = false;
    $('campaign-export-rows').disabled = true;
    $('campaign').dataset.done = 'false';
    this.setStatus('running', `0 / ${total} runs on ${n} worker${n > 1 ? 's' : ''}…`);
    this.draw();
    // Small batches: the map fills in evenly and Cancel stops within one batch.
    const batch = Math.max(1, Math.min(8, Math.floor(total / (8 * n))));
    const next = () => ids.splice(0, batch);
    this.workers = [];
    for (let w = 0; w < n; w++) {
      const worker = new Worker(new URL('./campaign-worker.js', import.meta.url), { type: 'module' });
      worker.onmessage = (ev) => {
        const m = ev.data;
        if (!this.running) return;
        if (m.error) return this.fail(m.error);
        if (m.row) return this.add(m.row);
        if (m.ready) return undefined;
        const more = next();
        if (more.length) worker.postMessage({ ids: more });
        else if (this.rows.size === total) this.finish();
      };
      worker.onerror = (ev) => this.fail(ev.message || 'a campaign worker failed to start');
      worker.postMessage({ spec: text });
      const first = next();
      if (first.length) worker.postMessage({ ids: first });
      this.workers.push(worker);
    }
  }

  add(row) {
    this.rows.set(row.id, row);
    const total = this.campaign.total;
    const secs = (performance.now() - this.t0) / 1000;
    const failed = [...this.rows.values()].filter((r) => r.failed).length;
    this.stats.finished = this.rows.size;
    this.setStatus('running', `${this.rows.size} / ${total} runs, ${failed} failed, ${(this.rows.size / secs).toFixed(1)} runs/s…`);
    $('campaign-progress').value = this.rows.size / total;
    this.drawSoon();
    if (this.rows.size === total) this.finish();
  }

  stopWorkers() {
    for (const w of this.workers) w.terminate();
    this.workers = [];
    this.running = false;
    $('campaign-start').disabled = false;
    $('campaign-cancel').disabled = true;
  }

  finish() {
    if (!this.running) return;
    const secs = (performance.now() - this.t0) / 1000;
    this.stopWorkers();
    const failed = [...this.rows.values()].filter((r) => r.failed).length;
    Object.assign(this.stats, { seconds: secs, runsPerSecond: this.rows.size / secs });
    this.setStatus('finished', `${this.rows.size} runs, ${failed} failed, in ${secs.toFixed(2)} s = ${(this.rows.size / secs).toFixed(1)} runs/s. Click a point to replay it.`);
    $('campaign').dataset.done = 'true';
    $('campaign').dataset.failed = String(failed);
    $('campaign-export-rows').disabled = false;
    this.draw();
  }

  cancel(why) {
    if (!this.running) return;
    this.stopWorkers();
    this.setStatus('cancelled', `Cancelled after ${this.rows.size} of ${this.campaign.total} runs (${why}).`);
    $('campaign-export-rows').disabled = this.rows.size === 0;
    this.draw();
  }

  fail(msg) {
    this.stopWorkers();
    this.showError(`Campaign: ${msg}`);
    this.setStatus('error', `Stopped after ${this.rows.size} runs: a run failed to start.`);
  }

  download(name, text, type) {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob([text], { type }));
    a.download = name;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }

  exportSpec() {
    try {
      const text = new CampaignRun(this.spec()).specText();
      this.download('campaign.json', text + '\n', 'application/json');
      this.showError('');
    } catch (e) {
      this.showError(`Campaign: ${e.message}`);
    }
  }

  exportRows() {
    if (!this.campaign || this.rows.size === 0) return;
    this.download('campaign-rows.csv', rowsCsv([...this.rows.values()], this.campaign.columns), 'text/csv');
  }

  drawSoon() {
    if (this.pending) return;
    this.pending = requestAnimationFrame(() => {
      this.pending = null;
      this.draw();
    });
  }

  /** Canvas position of a row's factors. */
  at(row, w, h) {
    const [fx, fy] = this.pickedAxes;
    const x = PAD.left + ((row.factors[0] - fx.lo) / (fx.hi - fx.lo)) * (w - PAD.left - PAD.right);
    const y = h - PAD.bottom - ((row.factors[1] - fy.lo) / (fy.hi - fy.lo)) * (h - PAD.top - PAD.bottom);
    return [x, y];
  }

  draw() {
    const canvas = $('campaign-map');
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    if (!w || !h) return;
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    ctx.strokeStyle = '#999';
    ctx.strokeRect(PAD.left, PAD.top, w - PAD.left - PAD.right, h - PAD.top - PAD.bottom);
    ctx.fillStyle = '#333';
    ctx.font = '12px system-ui, sans-serif';
    if (!this.pickedAxes) {
      ctx.fillText('Pick two factors and press Run campaign.', PAD.left + 8, PAD.top + 20);
      return;
    }
    const [fx, fy] = this.pickedAxes;
    const unit = (f) => (f.unit ? ` (${f.unit})` : '');
    ctx.textAlign = 'center';
    ctx.fillText(`${fx.label}${unit(fx)}`, (PAD.left + w - PAD.right) / 2, h - 8);
    for (const v of [fx.lo, (fx.lo + fx.hi) / 2, fx.hi]) {
      const [x] = this.at({ factors: [v, fy.lo] }, w, h);
      ctx.fillText(String(Number(v.toPrecision(3))), x, h - PAD.bottom + 14);
    }
    ctx.textAlign = 'right';
    for (const v of [fy.lo, (fy.lo + fy.hi) / 2, fy.hi]) {
      const [, y] = this.at({ factors: [fx.lo, v] }, w, h);
      ctx.fillText(String(Number(v.toPrecision(3))), PAD.left - 4, y + 4);
    }
    ctx.save();
    ctx.translate(12, (PAD.top + h - PAD.bottom) / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textAlign = 'center';
    ctx.fillText(`${fy.label}${unit(fy)}`, 0, 0);
    ctx.restore();
    const rows = [...this.rows.values()];
    const passed = rows.filter((r) => !r.failed).map((r) => rowRms(r, this.campaign.columns));
    const top = passed.length ? Math.max(...passed) : 0;
    this.rmsTop = top;
    for (const r of rows) {
      const [x, y] = this.at(r, w, h);
      if (r.failed) {
        ctx.strokeStyle = '#a4161a';
        ctx.lineWidth = 2;
        ctx.beginPath();
        ctx.moveTo(x - 4, y - 4);
        ctx.lineTo(x + 4, y + 4);
        ctx.moveTo(x + 4, y - 4);
        ctx.lineTo(x - 4, y + 4);
        ctx.stroke();
      } else {
        ctx.fillStyle = rmsColour(rowRms(r, this.campaign.columns), top);
        ctx.beginPath();
        ctx.arc(x, y, 4, 0, 2 * Math.PI);
        ctx.fill();
      }
      if (r.id === this.selected) {
        ctx.strokeStyle = '#000';
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.arc(x, y, 8, 0, 2 * Math.PI);
        ctx.stroke();
      }
    }
    const fail = rows.filter((r) => r.failed).length;
    $('campaign-legend').textContent = rows.length
      ? `${rows.length} runs: ${fail} failed (×, left the envelope |γᵢ − γcᵢ| ≥ ${this.envelope.max_angle_error} rad or |ωᵢ| ≥ ${this.envelope.max_rate} rad/s, the default of ftc campaign), ${rows.length - fail} passed (●, colour = largest per-axis RMS error after the transient, 0 to ${Number(top.toPrecision(3))} rad, blue to yellow).`
      : '';
    canvas.dataset.points = String(rows.length);
  }

  /** The run nearest to a click (within 10 px) is replayed. */
  pick(ev) {
    if (!this.pickedAxes || this.rows.size === 0) return;
    const canvas = $('campaign-map');
    const rect = canvas.getBoundingClientRect();
    const cx = ev.clientX - rect.left;
    const cy = ev.clientY - rect.top;
    let best = null;
    let bestD = 100;
    for (const r of this.rows.values()) {
      const [x, y] = this.at(r, rect.width, rect.height);
      const d = (x - cx) ** 2 + (y - cy) ** 2;
      if (d <= bestD) [best, bestD] = [r, d];
    }
    if (best) this.replayId(best.id);
  }

  /** Where run `id` is drawn, in CSS pixels of the canvas (for tests and the keyboard). */
  pointOf(id) {
    const canvas = $('campaign-map');
    const r = this.rows.get(id);
    return r ? this.at(r, canvas.clientWidth, canvas.clientHeight) : null;
  }

  replayId(id) {
    try {
      this.selected = id;
      const r = this.rows.get(id);
      this.draw();
      this.onReplay(this.campaign.scenario(id), id, r);
    } catch (e) {
      this.showError(`Replay: ${e.message}`);
    }
  }
}
