// Same numbers: the built wasm module (initSync with the .wasm bytes) against the native core.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { SITE, WASM, requireSite, nativeRun } from './native.mjs';

requireSite();
const sim = await import(pathToFileURL(join(SITE, 'js', 'sim.js')).href);
sim.loadWasmSync(readFileSync(WASM));

const TOL = 1e-9;

function compare(preset) {
  const native = nativeRun(preset);
  const run = new sim.Run(preset);
  while (!run.finished) run.step(1000);
  assert.equal(run.length, native.columns.get('time').length, 'sample count');
  let worst = { d: 0, ch: '', k: -1 };
  let exact = 0;
  let total = 0;
  for (const ch of sim.channelList()) {
    const w = run.view(ch);
    const n = native.columns.get(ch);
    assert.ok(n, `native CSV has channel ${ch}`);
    for (let k = 0; k < n.length; k++) {
      const d = Math.abs(w[k] - n[k]);
      if (!(d <= worst.d)) worst = { d, ch, k };
      if (w[k] === n[k]) exact++;
      total++;
    }
  }
  assert.ok(worst.d <= TOL, `${preset}: largest difference ${worst.d} in ${worst.ch} at sample ${worst.k}`);
  const m = run.metrics();
  for (const key of ['rms_error', 'max_error', 'time_outside_constraint', 'steps', 'bounded']) {
    assert.deepEqual(m[key], native.summary[key], `${preset}: metrics.${key}`);
  }
  run.free();
  return { exact, total };
}

test('paper-case1-dx-m4cm (FTC): every channel equals the native run to 1e-9', () => {
  const { exact, total } = compare('paper-case1-dx-m4cm');
  // libm everywhere: the trajectories are expected to be bit-identical, not just close.
  assert.equal(exact, total, `${total - exact} of ${total} samples differ in the last bits`);
});

test('paper-case2-smc-ndo (baseline): every channel equals the native run to 1e-9', () => {
  compare('paper-case2-smc-ndo');
});

test('a scenario file and a preset name give the same run; bad input is a clear Error', () => {
  const a = new sim.Run('paper-case1-dx-p3cm');
  const b = new sim.Run(sim.presetObject('paper-case1-dx-p3cm'));
  a.step(2000);
  b.step(2000);
  assert.deepEqual(Array.from(a.view('roll')), Array.from(b.view('roll')));
  assert.throws(() => new sim.Run('no-such-preset'), /unknown preset `no-such-preset`/);
  assert.throws(() => new sim.Run({ name: 'x', step: -1 }), /step/);
  assert.throws(() => new sim.Run({ name: 'x', plant: { masss: 1 } }), /masss/);
  assert.throws(() => a.injectEffectiveness(5, 0.5), /axis 5/);
  assert.throws(() => a.setControllerParams({ ...a.controllerParams(), ka: -1 }), /ka/);
  assert.throws(() => a.view('nope'), /unknown channel/);
  assert.throws(() => a.step(-1), /must be an integer/);
  assert.throws(() => a.step(1.5), /must be an integer/);
  assert.equal(a.length, 2000);
  a.free();
  b.free();
});
