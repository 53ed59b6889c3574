// The live charts (uPlot): attitude vs reference with the constraint boundary per axis, the
// moments commanded and applied, χ and N(χ), ĥ and Γ̂ (or, for the baseline alone, its
// observer estimate). Every chart reads decimated views of the runs' logged channels.
import uPlot from '../vendor/uPlot.esm.js';
import { Decimator } from './decimate.js';

const AXIS = [
  { key: 'roll', sym: 'φ', ref: 'roll_ref', sub: 'x' },
  { key: 'pitch', sym: 'θ', ref: 'pitch_ref', sub: 'y' },
  { key: 'yaw', sym: 'ψ', ref: 'yaw_ref', sub: 'z' },
];
const AXIS_COLOR = ['#c0392b', '#1f77b4', '#2e8b57'];
const FTC_COLOR = '#1f4e9e';
const SMC_COLOR = '#d35400';
const REF_COLOR = '#444';
const BOUND_COLOR = '#9b59b6';
const HEIGHT = 210;
const BUCKETS = 600; // ≥ the plot width in px on most screens; 1200 points per series

/** The chart list for a comparison mode. A series is `{ run, channel }` (a logged channel of
 * the FTC or SMC+NDO run) or `{ boundary: axis, sign }` (±k_b√c_κ). */
export function chartSpecs(mode) {
  const hasFtc = mode !== 'smc_ndo';
  const hasSmc = mode !== 'ftc';
  const primary = hasFtc ? 'ftc' : 'smc';
  const specs = [];
  AXIS.forEach((a, i) => {
    const series = [];
    if (hasFtc) series.push({ run: 'ftc', channel: a.key, label: `${a.sym} FTC`, stroke: FTC_COLOR, width: 1.6 });
    if (hasSmc) series.push({ run: 'smc', channel: a.key, label: `${a.sym} SMC+NDO`, stroke: SMC_COLOR, width: 1.6 });
    series.push({ run: primary, channel: a.ref, label: `${a.sym}c reference`, stroke: REF_COLOR, width: 1, dash: [6, 4] });
    series.push({ boundary: i, sign: 1, label: `+k_b√c_κ`, stroke: BOUND_COLOR, width: 1, dash: [2, 3] });
    series.push({ boundary: i, sign: -1, label: `−k_b√c_κ`, stroke: BOUND_COLOR, width: 1, dash: [2, 3] });
    specs.push({ id: `chart-${a.key}`, title: `${a.key[0].toUpperCase() + a.key.slice(1)} ${a.sym} vs ${a.sym}c (rad)`, series });
  });
  const moments = [];
  AXIS.forEach((a, i) => {
    moments.push({ run: primary, channel: `M${a.sub}_cmd`, label: `M${a.sub} commanded`, stroke: AXIS_COLOR[i], width: 1, dash: [5, 3] });
    moments.push({ run: primary, channel: `M${a.sub}`, label: `M${a.sub} applied`, stroke: AXIS_COLOR[i], width: 1.6 });
  });
  AXIS.forEach((a, i) => {
    moments.push({ limit: i, sign: 1, label: `+u_max,${a.sub}`, stroke: AXIS_COLOR[i], width: 1, dash: [1, 3] });
    moments.push({ limit: i, sign: -1, label: `−u_max,${a.sub}`, stroke: AXIS_COLOR[i], width: 1, dash: [1, 3] });
  });
  specs.push({ id: 'chart-moments', title: `Moments τ commanded and v applied, ±u_max dotted (N·m)${hasFtc && hasSmc ? ', main run' : ''}`, series: moments });
  if (hasFtc) {
    const chi = [];
    AXIS.forEach((a, i) => chi.push({ run: 'ftc', channel: `chi_${a.sub}`, label: `χ${a.sub}`, stroke: AXIS_COLOR[i], width: 1.6 }));
    AXIS.forEach((a, i) => chi.push({ run: 'ftc', channel: `N_${a.sub}`, label: `N(χ${a.sub})`, stroke: AXIS_COLOR[i], width: 1, dash: [5, 3], scale: 'right' }));
    specs.push({ id: 'chart-nussbaum', title: 'Nussbaum states χ (left) and gains N(χ) (right), eq. (15), (41)', series: chi, right: 'N(χ)' });
    const h = [{ run: 'ftc', channel: 'h_hat', label: 'ĥ', stroke: '#000', width: 1.8 }];
    AXIS.forEach((a, i) => h.push({ run: 'ftc', channel: `gamma_hat_${a.sub}`, label: `Γ̂${a.sub}`, stroke: AXIS_COLOR[i], width: 1.2, scale: 'right' }));
    specs.push({ id: 'chart-adaptive', title: 'Adaptive bound ĥ (left, eq. 41) and critic output Γ̂ (right, eq. 22)', series: h, right: 'critic Γ̂' });
    // The hardened law's governor: 1 while it changes that axis's reference (the log's
    // reference_limited_* columns; always 0 under the paper's law).
    const g = [];
    AXIS.forEach((a, i) => g.push({ run: 'ftc', channel: `reference_limited_${a.sub}`, label: `cut ${a.sub}`, stroke: AXIS_COLOR[i], width: 1.4 }));
    specs.push({ id: 'chart-governor', title: 'Reference cut by the hardened law\'s governor (1 = cut; yaw only with hardened.yaw_bound)', series: g });
  } else {
    const d = [];
    AXIS.forEach((a, i) => d.push({ run: 'smc', channel: `dist_est_${a.sub}`, label: `J*δ̂${a.sub}`, stroke: AXIS_COLOR[i], width: 1.4 }));
    specs.push({ id: 'chart-observer', title: 'SMC+NDO observer estimate J*δ̂ (N·m); χ, ĥ and Γ̂ belong to the FTC only', series: d });
  }
  return specs;
}

function seriesOpts(s) {
  const o = { label: s.label, stroke: s.stroke, width: s.width, spanGaps: false, points: { show: false } };
  if (s.dash) o.dash = s.dash;
  if (s.scale === 'right') o.scale = 'right';
  return o;
}

export class Charts {
  constructor(container) {
    this.container = container;
    this.plots = [];
    this.runs = null;
    this.markers = []; // [{ t, label }]: fault onsets drawn as vertical lines
    this.limits = [Infinity, Infinity, Infinity]; // u_max per axis (N·m), eq. (9)
    this.resize = new ResizeObserver(() => this.fit());
    this.resize.observe(container);
    // Charts scrolled out of view are not redrawn; one that comes into view catches up.
    this.seen = new IntersectionObserver((entries) => {
      let catchUp = false;
      for (const e of entries) {
        const p = this.plots.find((x) => x.fig === e.target);
        if (!p) continue;
        p.visible = e.isIntersecting;
        catchUp ||= e.isIntersecting;
      }
      if (catchUp && this.runs) this.update(this.runs);
    });
  }

  /** Drop the old charts and make the ones for `mode` over a horizon of `duration` s with
   * `total` samples. */
  rebuild(mode, duration, total) {
    for (const p of this.plots) {
      this.seen.unobserve(p.fig);
      p.plot.destroy();
    }
    this.runs = null;
    this.container.replaceChildren();
    this.plots = [];
    for (const spec of chartSpecs(mode)) {
      const fig = document.createElement('figure');
      fig.className = 'chart';
      fig.id = spec.id;
      const cap = document.createElement('figcaption');
      cap.textContent = spec.title;
      fig.append(cap);
      const host = document.createElement('div');
      host.className = 'plot';
      fig.append(host);
      this.container.append(fig);
      const axes = [{ label: 't (s)', size: 36 }, { size: 56, space: 24 }];
      const scales = { x: { time: false, auto: false, range: [0, duration] } };
      if (spec.right) {
        axes.push({ side: 1, scale: 'right', label: spec.right, size: 56, space: 24, grid: { show: false } });
        scales.right = { auto: true };
      }
      const opts = {
        width: Math.max(200, host.clientWidth || this.container.clientWidth || 600),
        height: HEIGHT,
        scales,
        axes,
        legend: { live: false },
        cursor: { drag: { x: false, y: false } },
        series: [{ label: 't' }, ...spec.series.map(seriesOpts)],
        hooks: { draw: [(u) => this.drawMarkers(u)] },
      };
      const empty = [[], ...spec.series.map(() => [])];
      const plot = new uPlot(opts, empty, host);
      this.plots.push({ spec, plot, host, fig, visible: true, dec: new Decimator(total, BUCKETS, spec.series.length) });
      this.seen.observe(fig);
    }
  }

  /** The actuator limit u_max per axis (N·m), drawn as ±lines on the moment chart. */
  setLimits(limits) {
    this.limits = limits;
    const p = this.plots.find((x) => x.spec.id === 'chart-moments');
    if (p) p.fig.dataset.limits = limits.join(',');
  }

  /** Fault onsets to mark; redrawn at once. */
  setMarkers(markers) {
    this.markers = markers;
    for (const p of this.plots) p.plot.redraw(false, false);
  }

  drawMarkers(u) {
    const ctx = u.ctx;
    const { top, height } = u.bbox;
    ctx.save();
    ctx.strokeStyle = 'rgba(120, 120, 120, 0.8)';
    ctx.fillStyle = 'rgba(80, 80, 80, 0.95)';
    ctx.lineWidth = 1;
    ctx.setLineDash([3, 3]);
    ctx.font = `${Math.round(10 * devicePixelRatio)}px system-ui, sans-serif`;
    for (const m of this.markers) {
      const x = Math.round(u.valToPos(m.t, 'x', true));
      ctx.beginPath();
      ctx.moveTo(x, top);
      ctx.lineTo(x, top + height);
      ctx.stroke();
      ctx.fillText(m.label, x + 3, top + 11 * devicePixelRatio);
    }
    ctx.restore();
  }

  fit() {
    for (const p of this.plots) {
      const w = Math.max(200, p.host.clientWidth);
      if (w !== p.plot.width) p.plot.setSize({ width: w, height: HEIGHT });
    }
  }

  /** Redraw from the runs (`{ ftc, smc }`, either may be null). */
  update(runs) {
    this.runs = runs;
    const longest = [runs.ftc, runs.smc].filter(Boolean).sort((a, b) => b.length - a.length)[0];
    if (!longest) return;
    const t = longest.view('time');
    const views = new Map();
    const view = (run, ch) => {
      const r = runs[run];
      if (!r) return null;
      const k = run + ':' + ch;
      if (!views.has(k)) views.set(k, r.view(ch));
      return views.get(k);
    };
    const bounds = (runs.ftc ?? runs.smc).boundary();
    for (const p of this.plots) {
      if (!p.visible) continue;
      // Boundary and limit series are constants: left out of the decimation and filled to
      // the x length.
      const constant = (s) => s.boundary !== undefined || s.limit !== undefined;
      const series = p.spec.series.map((s) => (constant(s) ? null : view(s.run, s.channel)));
      const data = p.dec.update(t, series);
      p.spec.series.forEach((s, j) => {
        if (s.boundary !== undefined) data[j + 1] = new Array(data[0].length).fill(s.sign * bounds[s.boundary]);
        if (s.limit !== undefined) data[j + 1] = new Array(data[0].length).fill(s.sign * this.limits[s.limit]);
      });
      p.plot.setData(data);
    }
  }
}
