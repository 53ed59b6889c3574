// The page's law and airframe selectors, rotor faults, command limits and the browser
// campaign, in Debian's Chromium (playwright-core), against the native CLI.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { openSite } from '../bench/browser.mjs';
import { ROOT, SITE, requireSite, nativeRun, nativeRunScenario, nativeShow, campaignScenarioNative, parseCsv, campaignRowsNative, pauseAt } from './native.mjs';

const ARTIFACTS = join(ROOT, 'target', 'web-test');
let site;
const consoleErrors = [];

before(async () => {
  requireSite();
  mkdirSync(ARTIFACTS, { recursive: true });
  site = await openSite(SITE, { viewport: { width: 1400, height: 1000 }, profilePrefix: 'ftc-features-', acceptDownloads: true });
});

after(async () => {
  await site?.close();
});

async function open(hash) {
  const page = await site.ctx.newPage();
  page.on('console', (m) => {
    if (m.type() === 'error') consoleErrors.push(`${m.text()} (${m.location().url})`);
  });
  page.on('pageerror', (e) => consoleErrors.push(`page error: ${e.message}`));
  await page.goto(site.url('/' + hash));
  await page.waitForSelector('#status[data-state="running"], #status[data-state="finished"], #status[data-state="paused"]');
  return page;
}

const finished = (page) => page.waitForSelector('#metrics[data-finished="true"]', { timeout: 180000 });
const metrics = (page) => page.$eval('#metrics', (el) => ({ ...el.dataset }));
const simTime = (page) => page.$eval('#status', (el) => Number(el.dataset.time));
const waitTime = (page, t) => page.waitForFunction((t) => Number(document.getElementById('status').dataset.time) >= t, t, { timeout: 120000 });

async function download(page, selector) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
  const path = join(ARTIFACTS, d.suggestedFilename());
  await d.saveAs(path);
  return path;
}

function firstDifference(a, b, channels) {
  const n = Math.min(a.get('time').length, b.get('time').length);
  for (let k = 0; k < n; k++) for (const ch of channels) if (a.get(ch)[k] !== b.get(ch)[k]) return k;
  return -1;
}

test('selecting the hardened law runs the core’s hardened controller: the numbers of preset hardened-case1', async () => {
  const paper = nativeRun('paper-case1-dx-m4cm').summary;
  const hardened = nativeRun('hardened-case1-dx-m4cm').summary;
  const page = await open('#preset=paper-case1-dx-m4cm&mode=ftc&speed=10');
  assert.equal(await page.inputValue('#law'), 'paper');
  await pauseAt(page, 3);
  const tSwitch = await simTime(page);
  await page.selectOption('#law', 'hardened');
  assert.match(page.url(), /law=hardened/);
  assert.match(await page.textContent('#events'), /law → hardened/);
  await page.click('#run-toggle');
  await page.check('input[name=speed][value=max]');
  await finished(page);
  const d = await metrics(page);
  assert.equal(d.law, 'hardened');
  assert.notEqual(Number(d.rmsRoll), paper.rms_error[0], 'the live switch changed the numbers');
  const run = parseCsv(readFileSync(await download(page, '#export-csv'), 'utf8'));
  const native = nativeRun('paper-case1-dx-m4cm').columns;
  assert.equal(firstDifference(run, native, ['Mx_cmd', 'My_cmd', 'Mz_cmd']), Math.round(tSwitch / 0.001), 'the command changes at the switch');
  // Reset starts the hardened law at t = 0: the core's hardened preset, bit for bit.
  await page.click('#reset');
  await finished(page);
  const r = await metrics(page);
  ['Roll', 'Pitch', 'Yaw'].forEach((a, i) => assert.equal(Number(r[`rms${a}`]), hardened.rms_error[i], `RMS ${a}`));
  assert.equal(Number(r.atLimitRoll), hardened.time_at_limit[0]);
  assert.equal(Number(r.tvRoll), hardened.command_variation[0]);
  await page.close();
});

/** The law of a campaign spec's base controller. */
function lawOfSpec(spec) {
  const c = spec.base?.controller ?? spec.scenario?.controller;
  return c?.type === 'ftc' ? (c.params?.law ?? 'paper') : c?.type;
}

/** Every figure of the metrics table equals the native summary's, exactly. */
function sameMetrics(d, s, what) {
  ['Roll', 'Pitch', 'Yaw'].forEach((a, i) => {
    assert.equal(Number(d[`rms${a}`]), s.rms_error[i], `${what}: RMS ${a}`);
    assert.equal(Number(d[`max${a}`]), s.max_error[i], `${what}: max ${a}`);
    assert.equal(Number(d[`atLimit${a}`]), s.time_at_limit[i], `${what}: at limit ${a}`);
    assert.equal(Number(d[`tv${a}`]), s.command_variation[i], `${what}: TV ${a}`);
  });
}

test('the law selector offers the core’s PID, which runs live and equals the native PID runs', async () => {
  const pid = nativeRun('pid-case1-dx-m4cm').summary;
  const page = await open('#preset=paper-case1-dx-m4cm&mode=ftc&speed=10');
  assert.deepEqual(await page.$$eval('#law option', (els) => els.map((e) => e.value)), ['paper', 'hardened', 'pid']);
  await pauseAt(page, 2);
  const tSwitch = await simTime(page);
  await page.selectOption('#law', 'pid');
  assert.match(page.url(), /law=pid/);
  assert.match(await page.textContent('#events'), /law → pid/);
  assert.match(await page.textContent('#law-description'), /PID/);
  await page.click('#run-toggle');
  await page.check('input[name=speed][value=max]');
  await finished(page);
  const d = await metrics(page);
  assert.equal(d.controller, 'pid');
  assert.equal(d.law, 'pid');
  assert.match(await page.textContent('#metrics thead'), /PID/);
  const run = parseCsv(readFileSync(await download(page, '#export-csv'), 'utf8'));
  const native = nativeRun('paper-case1-dx-m4cm').columns;
  assert.equal(firstDifference(run, native, ['Mx_cmd', 'My_cmd', 'Mz_cmd']), Math.round(tSwitch / 0.001), 'the command changes at the switch');
  // Reset flies the PID from t = 0: the core's preset pid-case1, bit for bit.
  await page.click('#reset');
  await finished(page);
  sameMetrics(await metrics(page), pid, 'pid-case1-dx-m4cm');
  // On a family airframe the PID takes that airframe's J* and moment authority: the native
  // run of a scenario naming the airframe file with a default PID.
  const preset = 'family-iris-nominal';
  const base = nativeShow(preset);
  const onIris = nativeRunScenario({ ...base, name: 'iris-pid', airframe: join(ROOT, 'examples', 'airframes', 'iris.json'), controller: { type: 'pid' } }).summary;
  const fam = await open(`#preset=${preset}&law=pid&mode=ftc&speed=max`);
  await finished(fam);
  assert.equal((await metrics(fam)).controller, 'pid');
  sameMetrics(await metrics(fam), onIris, `${preset} with the PID`);
  await fam.close();
  await page.close();
});

test('the hardened law on a family airframe is the family’s: motor lag and allocation limit, as natively', async () => {
  // A campaign of the paper's law on small, one run replayed, then the hardened law selected:
  // the page builds the hardened controller for that plant (the run's own law is paper).
  const page = await open('#preset=family-small-rotor30&law=paper&mode=ftc&speed=max&cruns=64');
  await page.click('#campaign-start');
  await page.waitForSelector('#campaign[data-done="true"]', { timeout: 300000 });
  const specPath = await download(page, '#campaign-export-spec');
  const id = 3;
  const [x, y] = await page.evaluate((id) => window.ftcCampaignPanel.pointOf(id), id);
  const box = await page.locator('#campaign-map').boundingBox();
  await page.mouse.click(box.x + x, box.y + y);
  await page.waitForFunction(() => /Replaying/.test(document.getElementById('preset-description').textContent));
  const spec = JSON.parse(readFileSync(specPath, 'utf8'));
  assert.equal(lawOfSpec(spec), 'paper', 'the campaign flies the paper law');
  const replayed = Number(new RegExp(`${spec.name}-(\\d+)`).exec(await page.textContent('#preset-description'))[1]);
  assert.equal(await page.inputValue('#law'), 'paper');
  await page.selectOption('#law', 'hardened');
  await page.click('#reset');
  await finished(page);
  const d = await metrics(page);
  assert.equal(d.law, 'hardened');
  // Natively: the same run's scenario flown by the law of the family presets of small.
  const sc = campaignScenarioNative(specPath, replayed);
  const want = nativeRunScenario({ ...sc, controller: nativeShow('family-small-nominal').controller }).summary;
  sameMetrics(d, want, `run ${replayed}, hardened`);
  await page.close();
});

test('the airframe selector flies the family and shows each airframe’s published parameters', async () => {
  const page = await open('#preset=paper-case1-dx-m4cm&mode=ftc&speed=10');
  assert.equal(await page.inputValue('#airframe'), 'paper');
  assert.ok(await page.isHidden('#rotors'), 'no rotor view for the paper plant');
  assert.ok(await page.isVisible('#faults'));
  for (const [id, mass] of [['crazyflie', '0.027 kg'], ['small', '0.5 kg'], ['iris', '1.52 kg'], ['lee', '4.34 kg']]) {
    await page.selectOption('#airframe', id);
    await page.waitForSelector(`#airframe-params table[data-airframe="${id}"]`);
    const text = await page.textContent('#airframe-params');
    assert.ok(text.includes(mass), `${id}: ${text}`);
    assert.match(text, /k_f/);
    assert.equal(await page.inputValue('#preset'), `family-${id}-rotor30`);
    assert.match(page.url(), new RegExp(`airframe=${id}(&|$)`));
    assert.ok(await page.isVisible('#rotors'));
    assert.ok(await page.isHidden('#faults'), 'per-axis faults stay with the paper plant');
  }
  await page.selectOption('#airframe', 'paper');
  assert.equal(await page.inputValue('#preset'), 'hardened-case1-dx-m4cm');
  await page.close();
});

test('a rotor fault clicked on the top view changes the rotor bars and the trajectory', async () => {
  const preset = 'family-small-nominal';
  const native = nativeRun(preset).columns;
  const page = await open(`#preset=${preset}&mode=ftc&speed=1`);
  await pauseAt(page, 3);
  const bars = () => page.$$eval('.rotor-bar', (els) => els.map((e) => ({ thrust: Number(e.dataset.thrust), limit: Number(e.dataset.limit), state: e.dataset.state })));
  const before = await bars();
  assert.ok(before.every((b) => b.state === 'healthy' && b.thrust > 0 && b.thrust < b.limit), JSON.stringify(before));
  await page.click('#rotor-view [data-rotor="2"]');
  assert.match(await page.textContent('#rotor-fault-title'), /Rotor 2/);
  await page.fill('#rotor-fault-remaining', '0.3');
  await page.click('#rotor-fault-apply');
  const tFault = Number(/t = ([0-9.]+) s: rotor 2 keeps 30 %/.exec(await page.textContent('#events'))[1]);
  const after = await bars();
  assert.equal(after[1].state, 'degraded');
  assert.ok(Math.abs(after[1].limit - 0.3 * before[1].limit) < 1e-12 * before[1].limit, `limit ${after[1].limit} vs 0.3 × ${before[1].limit}`);
  assert.equal(await page.getAttribute('#rotor-view [data-rotor="2"]', 'data-state'), 'degraded');
  await page.click('#run-toggle');
  await waitTime(page, tFault + 0.5);
  const later = await bars();
  // The bars are live: rotor 2's thrust moved (the law spins it faster to make up for the
  // loss) and stays under its new limit.
  assert.notEqual(later[1].thrust, before[1].thrust);
  assert.ok(later[1].thrust <= later[1].limit * (1 + 1e-12), `rotor 2 thrust ${later[1].thrust} vs limit ${later[1].limit}`);
  assert.ok(later.some((b, i) => i !== 1 && b.thrust !== before[i].thrust), 'the other rotors react');
  await page.check('input[name=speed][value=max]');
  await finished(page);
  const run = parseCsv(readFileSync(await download(page, '#export-csv'), 'utf8'));
  assert.equal(firstDifference(run, native, ['roll', 'pitch', 'yaw', 'Mx', 'My', 'Mz']), Math.round(tFault / 0.001), 'the trajectory changes from the fault on');
  await page.screenshot({ path: join(ARTIFACTS, 'rotor-fault.png'), fullPage: true });
  await page.close();
});

test('the moment chart draws ±u_max and the metrics show the time at the limit and the total variation', async () => {
  const preset = 'family-crazyflie-rotor50';
  const s = nativeRun(preset).summary;
  const page = await open(`#preset=${preset}&mode=ftc&speed=max`);
  await finished(page);
  const labels = await page.$$eval('#chart-moments .u-legend .u-label', (els) => els.map((e) => e.textContent));
  for (const l of ['+u_max,x', '−u_max,x', '+u_max,z', '−u_max,z']) assert.ok(labels.includes(l), labels.join(', '));
  const limits = (await page.getAttribute('#chart-moments', 'data-limits')).split(',').map(Number);
  const want = await page.evaluate(async (p) => (await import('./js/sim.js')).presetObject(p).plant.moment_limit, preset);
  assert.deepEqual(limits, want);
  const d = await metrics(page);
  ['Roll', 'Pitch', 'Yaw'].forEach((a, i) => {
    assert.equal(Number(d[`atLimit${a}`]), s.time_at_limit[i], `at limit ${a}`);
    assert.equal(Number(d[`tv${a}`]), s.command_variation[i], `TV ${a}`);
  });
  const table = await page.textContent('#metrics table');
  assert.match(table, /Time at the limit/);
  assert.match(table, /Command variation Σ\|Δτx\|\/\(u_max·T\) \(1\/s\)/);
  await page.close();
});

test('a 64-run campaign in the page equals `ftc campaign` on the exported spec, run by run', async () => {
  const page = await open('#preset=family-small-rotor30&mode=ftc&speed=1&cruns=64');
  assert.equal(await page.inputValue('#campaign-x'), 'rotor1_effectiveness');
  assert.equal(await page.inputValue('#campaign-y'), 'rotor1_time');
  await page.click('#campaign-start');
  await page.waitForSelector('#campaign[data-done="true"]', { timeout: 300000 });
  assert.match(await page.textContent('#campaign-status'), /^64 runs, \d+ failed/);
  assert.equal(await page.getAttribute('#campaign-map', 'data-points'), '64');
  const specPath = await download(page, '#campaign-export-spec');
  const rowsPath = await download(page, '#campaign-export-rows');
  const spec = JSON.parse(readFileSync(specPath, 'utf8'));
  assert.equal(spec.design.type, 'sobol');
  assert.equal(spec.design.runs, 64);
  const page_ = parseRows(readFileSync(rowsPath, 'utf8'));
  const cli = campaignRowsNative(specPath);
  assert.equal(page_.length, 64);
  assert.equal(cli.length, 64);
  let failed = 0;
  for (let i = 0; i < 64; i++) {
    const [a, b] = [page_[i], cli[i]];
    assert.equal(a.id, String(b.id), `row ${i}: id`);
    assert.equal(a.seed, String(b.seed), `run ${b.id}: seed`);
    assert.equal(a.failed, String(b.failed), `run ${b.id}: failed`);
    if (b.failed) failed++;
    for (const [k, v] of Object.entries(b)) {
      if (['id', 'seed', 'failed'].includes(k)) continue;
      const x = a[k] === '' ? null : Number(a[k]);
      if (v === null) assert.equal(x, null, `run ${b.id}: ${k}`);
      else assert.ok(Math.abs(x - v) <= 1e-12 * Math.max(1, Math.abs(v)), `run ${b.id}: ${k} page ${x} vs cli ${v}`);
    }
  }
  assert.equal(await page.getAttribute('#campaign', 'data-failed'), String(failed));
  // Clicking a point replays that run in the main charts.
  const id = 5;
  const [x, y] = await page.evaluate((id) => window.ftcCampaignPanel.pointOf(id), id);
  const box = await page.locator('#campaign-map').boundingBox();
  await page.mouse.click(box.x + x, box.y + y);
  await page.waitForFunction(() => /Replaying/.test(document.getElementById('preset-description').textContent));
  const desc = await page.textContent('#preset-description');
  assert.ok(desc.includes(`${spec.name}-`), desc);
  const replayed = Number(new RegExp(`${spec.name}-(\\d+)`).exec(desc)[1]);
  await page.check('input[name=speed][value=max]');
  await finished(page);
  const d = await metrics(page);
  const row = cli.find((r) => r.id === replayed);
  if (!row.failed) assert.ok(Math.abs(Number(d.rmsRoll) - row.rms_error_x) <= 1e-12, `replay of ${replayed}: ${d.rmsRoll} vs ${row.rms_error_x}`);
  else assert.ok(d.steps > 0);
  await page.close();
});

/** The page's rows CSV as objects of strings. */
function parseRows(text) {
  const [head, ...lines] = text.trimEnd().split('\n');
  const names = head.split(',');
  return lines.map((l) => Object.fromEntries(l.split(',').map((c, i) => [names[i], c])));
}

test('the page stays responsive while the campaign runs in workers', async () => {
  // Free mode at ×10: 120 s of flight, so the live run keeps the main thread busy throughout.
  const page = await open('#preset=free&mode=ftc&speed=10&cruns=256');
  await page.click('#campaign-start');
  await page.waitForSelector('#campaign-status[data-state="running"]');
  const r = await page.evaluate(async () => {
    const gaps = [];
    let last = performance.now();
    const t0 = last;
    // Frames and key presses for up to 3 s of the campaign.
    await new Promise((resolve) => {
      const f = (ts) => {
        gaps.push(ts - last);
        last = ts;
        if (performance.now() - t0 < 3000 && document.getElementById('campaign').dataset.done !== 'true') requestAnimationFrame(f);
        else resolve();
      };
      requestAnimationFrame(f);
    });
    const stats = window.ftcCampaignStats;
    return { gaps, ran: stats.finished, total: stats.total, running: document.getElementById('campaign-status').dataset.state };
  });
  // Input latency: from the key event's creation to its handler on the main thread (the
  // page's pause handler runs too) while the campaign still runs.
  await page.evaluate(() => {
    window.keyLatency = new Promise((resolve) => window.addEventListener('keydown', (ev) => resolve(performance.now() - ev.timeStamp), { once: true }));
  });
  await page.keyboard.press('p');
  const latency = await page.evaluate(() => window.keyLatency);
  await page.waitForSelector('#status[data-state="paused"]', { timeout: 5000 });
  const running = await page.getAttribute('#campaign-status', 'data-state');
  await page.click('#campaign-cancel').catch(() => {});
  const maxGap = Math.max(...r.gaps);
  console.log(`responsiveness: ${r.gaps.length} frames in the measured window, longest gap ${maxGap.toFixed(0)} ms, key latency ${latency.toFixed(0)} ms, ${r.ran}/${r.total} runs done`);
  assert.equal(r.running, 'running', 'the campaign was still running while frames were measured');
  assert.equal(running, 'running', 'the key was pressed during the campaign');
  // A campaign on the main thread would freeze the page for its whole length (seconds).
  assert.ok(r.gaps.length >= 10, `${r.gaps.length} frames`);
  assert.ok(maxGap < 1000, `longest frame gap ${maxGap} ms`);
  assert.ok(latency < 1000, `key latency ${latency.toFixed(0)} ms`);
  await page.close();
});

test('the URL hash round-trips law, airframe and the campaign factors', async () => {
  const hash = '#preset=family-iris-com-shift&law=paper&airframe=iris&mode=ftc&speed=10&cx=com_offset_x:-0.01:0.02&cy=disturbance_scale:0:2&cruns=128';
  const page = await open(hash);
  assert.equal(await page.inputValue('#law'), 'paper');
  assert.equal(await page.inputValue('#airframe'), 'iris');
  assert.equal(await page.inputValue('#campaign-x'), 'com_offset_x');
  assert.equal(await page.inputValue('#campaign-x-lo'), '-0.01');
  assert.equal(await page.inputValue('#campaign-x-hi'), '0.02');
  assert.equal(await page.inputValue('#campaign-y'), 'disturbance_scale');
  assert.equal(await page.inputValue('#campaign-runs'), '128');
  assert.equal(decodeURIComponent(new URL(page.url()).hash), hash);
  assert.equal((await metrics(page)).law, 'paper');
  // A change in the page goes into the hash, and the hash brings it back.
  await page.selectOption('#campaign-y', 'rotor1_time');
  await page.selectOption('#law', 'hardened');
  const link = new URL(await page.inputValue('#share-url')).hash;
  assert.match(link, /cy=rotor1_time:/);
  assert.match(link, /law=hardened/);
  const again = await open(link);
  assert.equal(await again.inputValue('#campaign-y'), 'rotor1_time');
  assert.equal(await again.inputValue('#law'), 'hardened');
  assert.equal(decodeURIComponent(new URL(again.url()).hash), decodeURIComponent(link));
  // The PID too, on an airframe.
  const pidHash = '#preset=family-lee-rotor50&law=pid&airframe=lee&mode=ftc&speed=10&cx=rotor1_effectiveness:0.2:0.9&cy=rotor1_time:3:7&cruns=64';
  const pidPage = await open(pidHash);
  assert.equal(await pidPage.inputValue('#law'), 'pid');
  assert.equal(await pidPage.inputValue('#airframe'), 'lee');
  assert.equal((await metrics(pidPage)).controller, 'pid');
  assert.equal(decodeURIComponent(new URL(pidPage.url()).hash), pidHash);
  await pidPage.close();
  const bad = await open('#preset=paper-case1-dx-m4cm&airframe=iris&law=pd');
  const err = await bad.textContent('#error');
  assert.match(err, /airframe `iris` in the URL does not match preset `paper-case1-dx-m4cm`/);
  assert.match(err, /law `pd`/);
  await again.close();
  await bad.close();
  await page.close();
});

test('web/bench/screenshot.mjs writes a screenshot of each new panel', () => {
  const dir = mkdtempSync(join(tmpdir(), 'ftc-shots-'));
  try {
    execFileSync('node', [join(ROOT, 'web', 'bench', 'screenshot.mjs'), '--out-dir', dir], { stdio: ['ignore', 'inherit', 'inherit'] });
    for (const f of ['demo.png', 'law-airframe.png', 'rotors.png', 'moments-limits.png', 'campaign.png']) {
      const p = join(dir, f);
      assert.ok(existsSync(p), `${f} written`);
      const b = readFileSync(p);
      assert.equal(b.subarray(1, 4).toString(), 'PNG', `${f} is a PNG`);
      assert.ok(statSync(p).size > 5000, `${f}: ${statSync(p).size} bytes`);
    }
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test('no console errors on any page of these tests', () => {
  assert.deepEqual(consoleErrors, []);
});
