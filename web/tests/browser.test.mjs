// The page in real Chromium (Debian's /usr/bin/chromium through playwright-core), served by
// `python3 -m http.server -d target/web` on a free local port.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';
import { ROOT, SITE, requireSite, nativeRun, parseCsv, clickAtTime, pauseAt } from './native.mjs';

export const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync'];
const ARTIFACTS = join(ROOT, 'target', 'web-test');
const PRESET = 'paper-case1-dx-m4cm';

let server;
let base;
let context;
let userDir;
const consoleErrors = [];
let native;

function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

async function waitForServer(url, ms) {
  const end = Date.now() + ms;
  for (;;) {
    try {
      const r = await fetch(url);
      if (r.ok) return;
    } catch {
      // not up yet
    }
    if (Date.now() > end) throw new Error(`${url} did not answer within ${ms} ms`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

before(async () => {
  requireSite();
  mkdirSync(ARTIFACTS, { recursive: true });
  native = nativeRun(PRESET);
  const port = await freePort();
  server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '-d', SITE], { stdio: 'ignore' });
  base = `http://127.0.0.1:${port}/`;
  await waitForServer(base, 15000);
  userDir = mkdtempSync(join(tmpdir(), 'ftc-chromium-'));
  context = await chromium.launchPersistentContext(userDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1400, height: 1000 },
    acceptDownloads: true,
  });
});

after(async () => {
  await context?.close();
  server?.kill();
  if (userDir) rmSync(userDir, { recursive: true, force: true });
});

async function open(hash, viewport) {
  const page = await context.newPage();
  if (viewport) await page.setViewportSize(viewport);
  page.on('console', (m) => {
    if (m.type() === 'error') consoleErrors.push(`${m.text()} (${m.location().url})`);
  });
  page.on('pageerror', (e) => consoleErrors.push(`page error: ${e.message}`));
  await page.goto(base + hash);
  await page.waitForSelector('#status[data-state="running"], #status[data-state="finished"], #status[data-state="paused"]');
  return page;
}

const simTime = (page) => page.$eval('#status', (el) => Number(el.dataset.time));
const finished = (page) => page.waitForSelector('#metrics[data-finished="true"]', { timeout: 120000 });

async function exportCsv(page) {
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const path = join(ARTIFACTS, download.suggestedFilename());
  await download.saveAs(path);
  return parseCsv(readFileSync(path, 'utf8'));
}

/** First sample where any of `channels` differs between the page's run and the native one. */
function firstDifference(run, channels) {
  const n = native.columns.get('time').length;
  for (let k = 0; k < n; k++) for (const ch of channels) if (run.get(ch)[k] !== native.columns.get(ch)[k]) return k;
  return -1;
}

test('a Case 1 preset run to the end in fast mode shows the native metrics in #metrics', async () => {
  const page = await open(`#preset=${PRESET}&mode=ftc&speed=max`);
  await finished(page);
  const d = await page.$eval('#metrics', (el) => ({ ...el.dataset }));
  const s = native.summary;
  ['roll', 'pitch', 'yaw'].forEach((a, i) => {
    const cap = a[0].toUpperCase() + a.slice(1);
    assert.equal(Number(d[`rms${cap}`]), s.rms_error[i], `RMS ${a}`);
    assert.equal(Number(d[`max${cap}`]), s.max_error[i], `max ${a}`);
  });
  assert.equal(Number(d.timeOutside), s.time_outside_constraint);
  assert.equal(Number(d.steps), s.steps);
  assert.equal(d.controller, 'ftc');
  // The exported CSV is the native trajectory, every sample.
  const run = await exportCsv(page);
  assert.equal(firstDifference(run, [...native.columns.keys()]), -1);
  await page.screenshot({ path: join(ARTIFACTS, 'case1-finished.png'), fullPage: true });
  await page.close();
});

test('a loss-of-effectiveness fault clicked mid-run changes the trajectory from that time on', async () => {
  const page = await open(`#preset=${PRESET}&mode=ftc&speed=10`);
  await page.fill('#loe-remaining', '0.4');
  await clickAtTime(page, 6, '#fault-loe-0');
  const event = await page.textContent('#events li');
  const tFault = Number(/t = ([0-9.]+) s/.exec(event)[1]);
  assert.ok(tFault >= 6 && tFault < 30, event);
  await page.check('input[name=speed][value=max]');
  await finished(page);
  await page.screenshot({ path: join(ARTIFACTS, 'fault.png'), fullPage: true });
  const run = await exportCsv(page);
  const k = firstDifference(run, ['roll', 'pitch', 'yaw', 'Mx', 'My', 'Mz']);
  const kFault = Math.round(tFault / 0.001);
  assert.equal(k, kFault, `the first differing sample is the fault's (${k} vs ${kFault})`);
  // Applied roll moment = 0.4 · sat(commanded) from the fault on.
  const mx = run.get('Mx')[kFault + 10];
  const cmd = run.get('Mx_cmd')[kFault + 10];
  assert.ok(Math.abs(mx - 0.4 * Math.max(-10, Math.min(10, cmd))) < 1e-12, `${mx} vs 0.4·${cmd}`);
  let worst = 0;
  for (let j = kFault; j < run.get('roll').length; j++) worst = Math.max(worst, Math.abs(run.get('roll')[j] - native.columns.get('roll')[j]));
  assert.ok(worst > 1e-3, `roll changed by ${worst} rad`);
  await page.close();
});

test('moving a gain slider with the keyboard changes the running controller and the shared URL', async () => {
  const page = await open(`#preset=${PRESET}&mode=ftc&speed=10`);
  await pauseAt(page, 3);
  const tChange = await simTime(page);
  await page.focus('#gain-k1');
  await page.keyboard.press('End'); // k1 to its maximum, 10
  assert.equal(await page.inputValue('#gain-k1'), '10');
  assert.match(await page.textContent('#gain-k1-value'), /^10 1\/s/);
  assert.match(page.url(), /k1=10(&|$)/);
  await page.click('#run-toggle'); // resume
  await page.check('input[name=speed][value=max]');
  await finished(page);
  const run = await exportCsv(page);
  const k = firstDifference(run, ['Mx_cmd', 'My_cmd', 'Mz_cmd']);
  assert.equal(k, Math.round(tChange / 0.001), 'the commanded moments change at the sample after the change');
  const d = await page.$eval('#metrics', (el) => ({ ...el.dataset }));
  assert.notEqual(Number(d.rmsRoll), native.summary.rms_error[0]);
  // The shared link reproduces the gains from t = 0.
  const link = await page.inputValue('#share-url');
  const again = await open(new URL(link).hash);
  assert.equal(await again.inputValue('#gain-k1'), '10');
  await again.close();
  await page.close();
});

function assertMetrics(d, prefix, summary, what) {
  const key = (k) => (prefix ? prefix + k[0].toUpperCase() + k.slice(1) : k);
  ['Roll', 'Pitch', 'Yaw'].forEach((a, i) => {
    assert.equal(Number(d[key(`rms${a}`)]), summary.rms_error[i], `${what}: RMS ${a}`);
    assert.equal(Number(d[key(`max${a}`)]), summary.max_error[i], `${what}: max ${a}`);
  });
  assert.equal(Number(d[key('timeOutside')]), summary.time_outside_constraint, `${what}: time outside`);
}

test('comparison mode runs both controllers on the same plant and disturbances; the page fits a phone screen', async () => {
  const smcNative = nativeRun('paper-case1-smc-ndo-dx-m4cm').summary;
  const page = await open(`#preset=${PRESET}&mode=both&speed=max`, { width: 390, height: 844 });
  await finished(page);
  const d = await page.$eval('#metrics', (el) => ({ ...el.dataset }));
  assert.equal(d.controller, 'ftc');
  assert.equal(d.smcController, 'smc_ndo');
  // Each equals its own native preset: the overlay compares like with like.
  assertMetrics(d, '', native.summary, 'FTC');
  assertMetrics(d, 'smc', smcNative, 'SMC+NDO');
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 0, `page is ${overflow}px wider than a 390px screen`);
  const legends = await page.$$eval('#chart-roll .u-legend .u-label', (els) => els.map((e) => e.textContent));
  assert.ok(legends.includes('φ FTC') && legends.includes('φ SMC+NDO'), legends.join(', '));
  await page.screenshot({ path: join(ARTIFACTS, 'phone-both.png'), fullPage: true });
  await page.close();
});

test('the disturbance-scale slider acts on both runs', async () => {
  const page = await open(`#preset=${PRESET}&mode=both&speed=10`);
  await page.waitForFunction(() => Number(document.getElementById('status').dataset.time) >= 2, null, { timeout: 60000 });
  await page.focus('#gain-ds');
  await page.keyboard.press('Home'); // s_d = 0: no disturbance from now on
  assert.match(page.url(), /ds=0(&|$)/);
  await page.check('input[name=speed][value=max]');
  await finished(page);
  const d = await page.$eval('#metrics', (el) => ({ ...el.dataset }));
  const smcNative = nativeRun('paper-case1-smc-ndo-dx-m4cm').summary;
  // Without the disturbance both track better than their native runs with it.
  assert.ok(Number(d.rmsRoll) < native.summary.rms_error[0], `FTC ${d.rmsRoll} vs ${native.summary.rms_error[0]}`);
  assert.ok(Number(d.smcRmsPitch) < smcNative.rms_error[1], `SMC+NDO ${d.smcRmsPitch} vs ${smcNative.rms_error[1]}`);
  await page.close();
});

test('a bad URL hash is reported on the page, not thrown', async () => {
  const page = await open('#preset=no-such&k1=-3');
  const err = await page.textContent('#error');
  assert.match(err, /unknown preset `no-such`/);
  assert.match(err, /k₁/);
  await page.close();
});

test('no console errors on any page', () => {
  assert.deepEqual(consoleErrors, []);
});
