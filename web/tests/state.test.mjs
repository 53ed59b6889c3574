// The page's pure logic: URL hash, gain overrides, scenario building, pacing, decimation.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { GAINS, useRegistry, parseHash, formatHash, applyGains, buildScenarios, freeScenario, family, stepsDue, readGain, presetGroup, presetForAirframe, lawOf } from '../js/state.js';
import { factorsFor, defaultFactors, buildSpec, rowsCsv } from '../js/campaign-spec.js';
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
  assert.deepEqual(GAINS.map((g) => g.key), ['k1', 'ka', 'kN', 'lG', 'cK', 'kb', 'ds', 'gn', 'an']);
  assert.equal(GAINS.find((g) => g.key === 'gn').field, 'sensors.gyro_noise');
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
const plant = { com_offset: [-0.04, 0, 0], effectiveness: [0.8, 0.83, 0.8], disturbance: { scale: 1 }, sensors: { gyro_noise: 0, attitude_noise: 0 } };
const preset = { name: 'paper-case1-dx-m4cm', description: 'd', duration: 30, step: 0.001, plant, controller: { type: 'ftc', params: ftcParams } };
const smcPreset = { ...preset, name: 'paper-case2-smc-ndo', controller: { type: 'smc_ndo', params: smcParams } };

test('gain overrides set the vector gains on all axes and leave the inputs untouched', () => {
  const { ftc, plant: p } = applyGains(ftcParams, plant, { k1: 3, ka: 4, kb: 0.5, ds: 0 });
  assert.deepEqual(ftc.k1, [3, 3, 3]);
  assert.equal(ftc.ka, 4);
  assert.deepEqual(ftc.kb, [0.5, 0.5, 0.5]);
  assert.equal(p.disturbance.scale, 0);
  const noisy = applyGains(ftcParams, plant, { gn: 0.01 }).plant;
  assert.equal(noisy.sensors.gyro_noise, 0.01);
  assert.equal(plant.sensors.gyro_noise, 0);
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

const KNOWN = { laws: ['paper', 'hardened'], airframes: ['crazyflie', 'small', 'iris', 'lee'] };

test('hash round-trips law, airframe and the campaign factors exactly', () => {
  const campaign = { cx: { id: 'rotor1_effectiveness', lo: 0, hi: 0.1 + 0.2 }, cy: { id: 'rotor1_time', lo: 1, hi: 9 }, runs: 256 };
  const st = { preset: 'family-iris-rotor30', law: 'paper', airframe: 'iris', mode: 'ftc', speed: 'max', gains: {}, campaign };
  const back = parseHash(formatHash(st), ['family-iris-rotor30'], KNOWN);
  assert.deepEqual(back.errors, []);
  assert.equal(back.law, 'paper');
  assert.equal(back.airframe, 'iris');
  assert.deepEqual(back.campaign, campaign);
  assert.equal(back.campaign.cx.hi, 0.1 + 0.2);
});

test('bad law, airframe and campaign entries in the hash are named, the rest applies', () => {
  const back = parseHash('#law=pd&airframe=boeing&cx=a:2:1&cy=b&cruns=65&mode=both', [], KNOWN);
  assert.equal(back.mode, 'both');
  assert.equal(back.law, null);
  assert.equal(back.airframe, null);
  assert.deepEqual(back.campaign, {});
  const text = back.errors.join('\n');
  for (const s of ['law `pd`', 'airframe `boeing`', 'cx = `a:2:1`', 'cy = `b`', 'campaign runs `65`']) assert.ok(text.includes(s), `${s} in ${text}`);
});

test('presets are grouped by what they show and the airframe selector maps presets', () => {
  assert.equal(presetGroup('paper-case2-smc-ndo'), 'paper');
  assert.equal(presetGroup('tuned-case1-dx-m1cm'), 'tuned');
  assert.equal(presetGroup('hardened-case1-dx-m4cm'), 'hardened');
  assert.equal(presetGroup('family-lee-rotor50'), 'family');
  assert.equal(presetGroup('pid-case2'), 'pid');
  const names = ['family-small-rotor30', 'family-small-com-shift', 'family-iris-com-shift', 'family-iris-nominal'];
  assert.equal(presetForAirframe('family-small-com-shift', 'iris', 'hardened', names), 'family-iris-com-shift');
  assert.equal(presetForAirframe('paper-case1-dx-m4cm', 'small', 'paper', names), 'family-small-rotor30');
  assert.equal(presetForAirframe('family-small-com-shift', 'paper', 'hardened', names), 'hardened-case1-dx-m4cm');
  assert.equal(presetForAirframe('family-small-com-shift', 'paper', 'paper', names), 'paper-case1-dx-m4cm');
  assert.equal(presetForAirframe('family-small-com-shift', 'paper', 'pid', names), 'pid-case1-dx-m4cm');
  assert.equal(presetForAirframe('free', 'iris', 'paper', names), 'free');
});

test('a law controller replaces the preset controller of the main run only', () => {
  const preset = { name: 'p', plant: { disturbance: { scale: 1 } }, controller: { type: 'ftc', params: { k1: [1, 1, 1], law: 'paper' } } };
  const hardened = { type: 'ftc', params: { k1: [12, 12, 12], law: 'hardened' } };
  const smc = { type: 'smc_ndo', params: { c: 1 } };
  const sc = buildScenarios(preset, 'both', { k1: 3 }, null, smc, hardened);
  assert.equal(sc.ftc.controller.params.law, 'hardened');
  assert.deepEqual(sc.ftc.controller.params.k1, [3, 3, 3]);
  assert.equal(sc.smc.controller.type, 'smc_ndo');
  assert.equal(lawOf(sc.ftc.controller), 'hardened');
  assert.equal(lawOf(smc), 'smc_ndo');
  assert.equal(lawOf({ type: 'ftc' }), 'paper');
});

test('the campaign spec names the factors by path and refuses bad picks', () => {
  const paper = { name: 'paper-case1-dx-m4cm', duration: 30, plant: { rotor_level: false } };
  const f = factorsFor(paper);
  assert.deepEqual(defaultFactors(paper).map((x) => x.id), ['effectiveness', 'com_offset_x']);
  const spec = buildSpec(paper, [{ id: 'effectiveness', lo: 0.2, hi: 0.9 }, { id: 'fault_time', lo: 1, hi: 20 }], 64);
  assert.deepEqual(spec.design, { type: 'sobol', runs: 64 });
  assert.deepEqual(spec.factors[0], { path: 'plant.effectiveness[0]', name: 'effectiveness', range: [0.2, 0.9], also: ['plant.effectiveness[1]', 'plant.effectiveness[2]'] });
  assert.equal(spec.factors[1].path, 'plant.fault_time');
  assert.equal(spec.base.name, paper.name);
  assert.ok(spec.metrics.includes('time_at_limit') && spec.metrics.includes('command_variation'));
  assert.equal(spec.envelope, undefined, 'the envelope is the crate default');
  assert.throws(() => buildSpec(paper, [f[0], f[0]], 64), /two different factors/);
  assert.throws(() => buildSpec(paper, [{ id: 'rotor1_time', lo: 0, hi: 1 }, f[1]], 64), /not one of/);
  assert.throws(() => buildSpec(paper, [{ id: 'effectiveness', lo: 1, hi: 0 }, f[1]], 64), /min < max/);
  const rotor = { name: 'family-small-nominal', duration: 10, plant: { rotor_level: true, rotors: { arm_length: 0.175 } } };
  assert.deepEqual(defaultFactors(rotor).map((x) => x.path), ['plant.rotors.effectiveness[0]', 'plant.rotors.effectiveness_time[0]']);
  const com = factorsFor(rotor).find((x) => x.id === 'com_offset_x');
  assert.deepEqual([com.lo, com.hi], [-0.0525, 0.0525]);
});

test('campaign rows become the Parquet columns as CSV, sorted by id', () => {
  const columns = { factors: ['a', 'b'], metrics: ['rms_error_x'] };
  const rows = [
    { id: 1, seed: '18446744073709551615', factors: [0.5, 0.25], failed: true, failure_time: 1.5, metrics: [null] },
    { id: 0, seed: '7', factors: [0.1, 0.2], failed: false, failure_time: null, metrics: [0.1 + 0.2] },
  ];
  assert.equal(rowsCsv(rows, columns), 'id,seed,a,b,failed,failure_time,rms_error_x\n0,7,0.1,0.2,false,,0.30000000000000004\n1,18446744073709551615,0.5,0.25,true,1.5,\n');
});
