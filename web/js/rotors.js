// The rotor panel of a rotor-level airframe: a top view of the four rotors (PX4 quad-X
// order, as ftc_core::rotor: 1 front-right CCW, 2 rear-left CCW, 3 front-left CW, 4
// rear-right CW; nose up), each a button that opens its fault, and each rotor's thrust as a
// live bar against its limit k_f ϖ²_max.
const $ = (id) => document.getElementById(id);
const SVG = 'http://www.w3.org/2000/svg';
/** Screen position of each rotor (x right, y down), nose up; and its spin. */
const LAYOUT = [
  { x: 1, y: -1, spin: 'CCW' },
  { x: -1, y: 1, spin: 'CCW' },
  { x: -1, y: -1, spin: 'CW' },
  { x: 1, y: 1, spin: 'CW' },
];

function el(tag, attrs, parent) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  parent?.append(e);
  return e;
}

export class RotorPanel {
  /** `inject(label, fn, tag)` applies a fault to every running run (the page's). */
  constructor({ inject }) {
    this.inject = inject;
    this.selected = null;
    this.build();
  }

  build() {
    const svg = $('rotor-view');
    svg.replaceChildren();
    el('line', { x1: 30, y1: 30, x2: 130, y2: 130, class: 'arm' }, svg);
    el('line', { x1: 130, y1: 30, x2: 30, y2: 130, class: 'arm' }, svg);
    el('rect', { x: 66, y: 66, width: 28, height: 28, rx: 6, class: 'body' }, svg);
    el('path', { d: 'M80 52 L72 64 L88 64 Z', class: 'nose' }, svg);
    this.rotors = LAYOUT.map((r, i) => {
      const g = el('g', { class: 'rotor', tabindex: 0, role: 'button', 'data-rotor': i + 1, 'aria-label': `Rotor ${i + 1} (${r.spin}): open its fault` }, svg);
      const cx = 80 + 50 * r.x;
      const cy = 80 + 50 * r.y;
      const disc = el('circle', { cx, cy, r: 24, class: 'disc' }, g);
      const t = el('text', { x: cx, y: cy + 4, 'text-anchor': 'middle' }, g);
      t.textContent = `${i + 1} ${r.spin}`;
      g.addEventListener('click', () => this.open(i));
      g.addEventListener('keydown', (ev) => {
        if (ev.key === 'Enter' || ev.key === ' ') {
          ev.preventDefault();
          this.open(i);
        }
      });
      return { g, disc };
    });
    const bars = $('rotor-bars');
    bars.replaceChildren();
    this.bars = LAYOUT.map((r, i) => {
      const row = document.createElement('div');
      row.className = 'rotor-bar';
      row.dataset.rotor = String(i + 1);
      const label = document.createElement('span');
      label.textContent = `T${i + 1}`;
      const track = document.createElement('div');
      track.className = 'track';
      const fill = document.createElement('div');
      fill.className = 'fill';
      const limit = document.createElement('div');
      limit.className = 'limit';
      limit.title = 'largest thrust now, eᵢ k_f ϖ²_max';
      track.append(fill, limit);
      const out = document.createElement('output');
      row.append(label, track, out);
      bars.append(row);
      return { row, fill, limit, out };
    });
    $('rotor-fault-apply').addEventListener('click', () => this.apply('loss'));
    $('rotor-fault-stuck').addEventListener('click', () => this.apply('stuck'));
    $('rotor-fault-lost').addEventListener('click', () => this.apply('lost'));
    $('rotor-fault-close').addEventListener('click', () => this.close());
    $('rotor-fault-remaining').addEventListener('input', () => {
      $('rotor-fault-remaining-value').textContent = `${Math.round(100 * Number($('rotor-fault-remaining').value))} %`;
    });
  }

  /** The airframe's healthy rotor thrust limit (N), for the bars' full scale. */
  setAirframe(af) {
    this.airframe = af;
    $('rotor-caption').textContent = af
      ? `${af.id}: bars are rotor thrust Tᵢ = eᵢ k_f ϖᵢ² (N) against k_f ϖ²_max = ${af.rotor_thrust_max.toPrecision(4)} N; hover needs ${(af.hover_thrust / 4).toPrecision(4)} N per rotor; the tick is the rotor's limit now.`
      : '';
    this.close();
  }

  open(i) {
    this.selected = i;
    $('rotor-fault').hidden = false;
    $('rotor-fault-title').textContent = `Rotor ${i + 1} (${LAYOUT[i].spin}) fault, from the current time`;
    this.rotors.forEach((r, j) => r.g.classList.toggle('selected', j === i));
    $('rotor-fault-remaining').focus();
  }

  close() {
    this.selected = null;
    $('rotor-fault').hidden = true;
    this.rotors?.forEach((r) => r.g.classList.remove('selected'));
  }

  apply(kind) {
    const i = this.selected;
    if (i === null) return;
    const n = i + 1;
    if (kind === 'loss') {
      const e = Number($('rotor-fault-remaining').value);
      this.inject(`rotor ${n} keeps ${Math.round(e * 100)} % of its thrust (e${n} = ${e})`, (r) => r.injectRotorEffectiveness(i, e), `rotor ${n} ${Math.round(e * 100)} %`);
    } else if (kind === 'lost') {
      this.inject(`rotor ${n} lost (e${n} = 0)`, (r) => r.injectRotorEffectiveness(i, 0), `rotor ${n} lost`);
    } else {
      this.inject(`rotor ${n} stuck at its speed`, (r) => r.injectRotorStuck(i), `rotor ${n} stuck`);
    }
  }

  /** Redraw the bars from a run (the main one). */
  update(run) {
    if (!run || !this.airframe) return;
    const t = run.rotorThrusts();
    const lim = run.rotorThrustLimits();
    const stuck = run.stuckRotor();
    const full = this.airframe.rotor_thrust_max;
    this.bars.forEach((b, i) => {
      b.fill.style.width = `${Math.min(100, (100 * t[i]) / full)}%`;
      b.limit.style.left = `${Math.min(100, (100 * lim[i]) / full)}%`;
      b.out.textContent = `${t[i].toPrecision(3)} N`;
      b.row.dataset.thrust = String(t[i]);
      b.row.dataset.limit = String(lim[i]);
      const atLimit = t[i] >= lim[i] * (1 - 1e-9) && lim[i] > 0;
      b.row.classList.toggle('at-limit', atLimit);
      const state = stuck === i + 1 ? 'stuck' : lim[i] === 0 ? 'lost' : lim[i] < full ? 'degraded' : 'healthy';
      b.row.dataset.state = state;
      this.rotors[i].g.dataset.state = state;
    });
  }
}
