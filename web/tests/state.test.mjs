// The page's pure logic: URL hash, gain overrides, scenario building, pacing, decimation.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { GAINS, useRegistry, parseHash, formatHash, applyGains, buildScenarios, freeScenario, family, stepsDue, readGain } from '../js/state.js';
import { Decimator } from '../js/decimate.js';
import { nativeRegistry } from './native.mjs';

const REGISTRY = nativeRegistry();
useRegistry(REGISTRY);

/** `v` inside a registry range object ({min, max, *_inclusive}; null = unbounded). */
function inside(r, v) {
  const lo = r.min === null || (r.min_inclusive ? v >= r.min : v > r.min);
  const hi = r.max === null || (r.max_inclusive ? v <= r.max : v < r.max);
  return lo && hi;
}

test('the sliders are the registry entries with a tuning, inside their allowed ranges', () => {
  const tuned = ['ftc', 'plant'].flatMap((t) => REGISTRY[t].filter((e) => e.tuning));
  assert.deepEqual(GAINS.map((g) => g.key), tuned.map((e) => e.tuning.key));
  assert.deepEqual(GAINS.map((g) => g.key), ['k1', 'ka', 'kN', 'lG', 'cK', 'kb', 'ds']);
  for (const e of tuned) {
    assert.ok(inside(e.range, e.tuning.min) && inside(e.range, e.tuning.max), `${e.name}: ${e.range.text}`);
  }
  const k1 = GAINS.find((g) => g.key === 'k1');
  assert.equal(k1.symbol, REGISTRY.ftc.find((e) => e.name === 'k1').symbol);
  assert.equal(k1.vector, true);
  assert.equal(GAINS.find((g) => g.key === 'ds').field, 'disturbance.scale');
});

const PRESETS = ['paper-case1-dx-m4cm', 'paper-case2-smc-ndo'];

test('hash round-trips preset, mode, speed and gains exactly', () => {
  const st = { preset: 'paper-case1-dx-m4cm', mode: 'both', speed: '10', gains: { k1: 2.5, kb: 0.3, ds: 0.1 + 0.2 } };
  const h = formatHash(st);
  const back = parseHash(h, PRESETS);
  assert.deepEqual(back.errors, []);
  assert.equal(back.preset, st.preset);
  assert.equal(back.mode, 'both');
  assert.equal(back.speed, '10');
  assert.deepEqual(back.gains, st.gains); // 0.30000000000000004 survives
});

test('bad hash entries are reported and skipped, the rest applies', () => {
  const p = parseHash('#preset=nope&mode=fast&k1=abc&ka=1e9&kN=0.5&zz=1&speed=3', PRESETS);
  assert.equal(p.preset, null);
  assert.equal(p.mode, null);
  assert.equal(p.speed, null);
  assert.deepEqual(p.gains, { kN: 0.5 });
  assert.equal(p.errors.length, 6);
  assert.match(p.errors.join('\n'), /unknown preset `nope`/);
  assert.match(p.errors.join('\n'), /k₁ = `abc`/);
  assert.match(p.errors.join('\n'), /unknown URL field `zz`/);
  assert.deepEqual(parseHash('', PRESETS).errors, []);
  assert.deepEqual(parseHash('#k1=', PRESETS).gains, {});
});

const ftcParams = { k1: [1.23, 1.23, 1.23], ka: 1.23, kn: 0.8, ell_gamma: 0.15, c_kappa: [0.23, 0.23, 0.23], kb: [0.25, 0.25, 0.25] };
const smcParams = { surface_slope: [1.23, 1.23, 1.23] };
const plant = { com_offset: [-0.04, 0, 0], effectiveness: [0.8, 0.83, 0.8], disturbance: { scale: 1 } };
const preset = { name: 'paper-case1-dx-m4cm', description: 'd', duration: 30, step: 0.001, plant, controller: { type: 'ftc', params: ftcParams } };
const smcPreset = { ...preset, name: 'paper-case2-smc-ndo', controller: { type: 'smc_ndo', params: smcParams } };

test('gain overrides set the vector gains on all axes and leave the inputs untouched', () => {
  const { ftc, plant: p } = applyGains(ftcParams, plant, { k1: 3, ka: 4, kb: 0.5, ds: 0 });
  assert.deepEqual(ftc.k1, [3, 3, 3]);
  assert.equal(ftc.ka, 4);
  assert.deepEqual(ftc.kb, [0.5, 0.5, 0.5]);
  assert.equal(p.disturbance.scale, 0);
  assert.equal(ftcParams.k1[0], 1.23);
  assert.equal(plant.disturbance.scale, 1);
  assert.throws(() => applyGains(ftcParams, plant, { nope: 1 }), /unknown gain/);
  for (const g of GAINS) assert.ok(Number.isFinite(readGain(g, ftcParams, plant)), g.key);
});

test('scenarios: own controller kept, the other from the family; both share plant and disturbance', () => {
  const ftcRef = { type: 'ftc', params: { ...ftcParams, ka: 9 } };
  const smcRef = { type: 'smc_ndo', params: { surface_slope: [7, 7, 7] } };
  const only = buildScenarios(preset, 'ftc', {}, ftcRef, smcRef);
  assert.equal(only.smc, null);
  assert.deepEqual(only.ftc, preset); // unchanged preset: the run equals the native one
  const both = buildScenarios(preset, 'both', { ds: 2, k1: 2 }, ftcRef, smcRef);
  assert.deepEqual(both.ftc.plant, both.smc.plant);
  assert.equal(both.smc.plant.disturbance.scale, 2);
  assert.deepEqual(both.smc.controller, smcRef);
  assert.deepEqual(both.ftc.controller.params.k1, [2, 2, 2]);
  const s = buildScenarios(smcPreset, 'both', {}, ftcRef, smcRef);
  assert.deepEqual(s.smc.controller.params, smcParams);
  assert.equal(s.ftc.controller.params.ka, 9);
  assert.equal(buildScenarios(smcPreset, 'smc_ndo', { k1: 5 }, ftcRef, smcRef).ftc, null);
});

test('free mode has no scheduled fault; families', () => {
  const f = freeScenario(preset);
  assert.deepEqual(f.plant.effectiveness, [1, 1, 1]);
  assert.deepEqual(f.plant.com_offset, [0, 0, 0]);
  assert.equal(f.duration, 120);
  assert.deepEqual(preset.plant.effectiveness, [0.8, 0.83, 0.8]);
  assert.equal(family('tuned-case2-constrained'), 'tuned');
  assert.equal(family('paper-case1-dx-m1cm'), 'paper');
});

test('pacing: the samples due at a simulated time', () => {
  assert.equal(stepsDue(0.0105, 0.001, 0, 30000), 10);
  assert.equal(stepsDue(0.0105, 0.001, 10, 30000), 0);
  assert.equal(stepsDue(0.003, 0.001, 0, 30000), 3); // 0.003/0.001 = 2.9999999999999996
  assert.equal(stepsDue(100, 0.001, 29990, 30000), 10);
});

test('decimation keeps each bucket’s extremes in time order, only recomputes the open bucket', () => {
  const n = 1000;
  const t = Float64Array.from({ length: n }, (_, k) => k * 0.001);
  const y = Float64Array.from({ length: n }, (_, k) => Math.sin(k / 50));
  y[123] = 5; // a spike must survive
  y[700] = -5;
  const d = new Decimator(n, 10, 2);
  let out = d.update(t.subarray(0, 450), [y.subarray(0, 450), null]);
  assert.equal(out[0].length, 10); // 4 complete buckets + 1 open, 2 points each
  assert.equal(d.complete, 4);
  out = d.update(t, [y, y.subarray(0, 150)]);
  assert.equal(out[0].length, 20);
  assert.equal(Math.max(...out[1]), 5);
  assert.equal(Math.min(...out[1]), -5);
  // Bucket 1 = samples 100..199: the spike at k = 123 comes before the bucket's minimum.
  assert.deepEqual(out[1].slice(2, 4), [5, Math.min(...y.subarray(100, 200))]);
  // A series that was absent, then present, fills in; past its end it gives gaps.
  assert.equal(out[2][1], Math.max(...y.subarray(0, 100)));
  assert.equal(out[2][2], 5);
  assert.equal(out[2][4], null);
  // Each bucket's x pair spans its first and last sample.
  assert.deepEqual(out[0].slice(0, 2), [0, 0.099]);
});
