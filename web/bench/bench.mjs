// WebAssembly benchmark (prints figures; asserts nothing). Run after `cargo xtask web`:
//
//   node web/bench/bench.mjs [--rounds N] [--fps-seconds S] [--json out.json]
//
// 1. The 30 s closed loop (paper-case1-dx-m4cm, 30 000 samples) in wasm under Node against
//    the same shell code natively (`cargo run --release -p ftc-wasm --example native_loop`).
//    Rounds alternate native and wasm so both see the same machine load; min and median of
//    wall time, and min of the loop's own CPU time (robust when the machine is shared). The
//    same loop also runs inside the Chromium page (wall time only).
// 2. The page's frame rate at ×10 in headless Chromium (free mode, 120 s horizon, so ×10
//    lasts 12 s): delivered frames per second and the main-thread work per frame.
// 3. Transfer size: .wasm + JS, gzipped (level 9), and the whole page.
// 4. The browser campaign against the native runner on the same spec: the page's 256-run
//    Sobol campaign (family-small-rotor30, rotor 1 effectiveness × onset) run in the page's
//    Web Workers, then the exported spec run by `ftc campaign` with as many threads; runs/s
//    of each, in this same run.
import { execFileSync, spawnSync } from 'node:child_process';
import { readFileSync, readdirSync, writeFileSync, existsSync, mkdtempSync, rmSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { cpus, loadavg, tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const SITE = join(ROOT, 'target', 'web');
const WASM = join(SITE, 'pkg', 'ftc_wasm_bg.wasm');
const PRESET = 'paper-case1-dx-m4cm';
const CAMPAIGN_PRESET = 'family-small-rotor30';
const CAMPAIGN_RUNS = 256;
const campaign = { preset: CAMPAIGN_PRESET, runs: CAMPAIGN_RUNS };

const args = process.argv.slice(2);
const opt = (name, dflt) => {
  const i = args.indexOf(name);
  return i < 0 ? dflt : args[i + 1];
};
const rounds = Number(opt('--rounds', 7));
const fpsSeconds = Number(opt('--fps-seconds', 6));
const jsonOut = opt('--json', null);
if (!(rounds > 0) || !(fpsSeconds > 0)) {
  console.error('bench: --rounds and --fps-seconds must be positive numbers');
  process.exit(2);
}
if (!existsSync(WASM)) {
  console.error(`bench: ${WASM} is missing; run \`cargo xtask web\` first`);
  process.exit(2);
}

const median = (v) => {
  const s = [...v].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const pct = (v, p) => [...v].sort((a, b) => a - b)[Math.min(v.length - 1, Math.floor((p / 100) * v.length))];

// ---- 1. closed loop: wasm (Node) vs native ------------------------------------------------
execFileSync('cargo', ['build', '--release', '--quiet', '-p', 'ftc-wasm', '--example', 'native_loop'], { cwd: ROOT, stdio: 'inherit' });
const nativeBin = join(ROOT, 'target', 'release', 'examples', 'native_loop');
const sim = await import(pathToFileURL(join(SITE, 'js', 'sim.js')).href);
sim.loadWasmSync(readFileSync(WASM));

function wasmOnce() {
  const c0 = process.cpuUsage();
  const t0 = performance.now();
  const r = new sim.Run(PRESET);
  while (!r.finished) r.step(1000);
  const ms = performance.now() - t0;
  const c = process.cpuUsage(c0);
  if (r.length !== 30000) throw new Error(`wasm run has ${r.length} samples`);
  r.free();
  return { ms, cpu: (c.user + c.system) / 1000 };
}
wasmOnce(); // warm-up (tier-up of the wasm code)
const wasmMs = [];
const nativeMs = [];
const wasmCpu = [];
const nativeCpu = [];
for (let i = 0; i < rounds; i++) {
  const out = JSON.parse(execFileSync(nativeBin, [PRESET, '3'], { encoding: 'utf8' }));
  nativeMs.push(out.min_ms);
  if (out.cpu_min_ms !== null) nativeCpu.push(out.cpu_min_ms);
  const w = [wasmOnce(), wasmOnce(), wasmOnce()];
  wasmMs.push(Math.min(...w.map((x) => x.ms)));
  wasmCpu.push(Math.min(...w.map((x) => x.cpu)));
}

// ---- 2. frame rate at ×10 in Chromium -----------------------------------------------------
const { openSite } = await import('./browser.mjs');
const site = await openSite(SITE, { viewport: { width: 1400, height: 1000 }, profilePrefix: 'ftc-bench-chromium-', acceptDownloads: true });
const ctx = site.ctx;
const fps = {};
const chromiumMs = [];
let chromiumCpuPerRun = null;
try {
  {
    // The same loop inside Chromium (its V8 is newer than Node's): wall time, min of 15.
    const page = await ctx.newPage();
    await page.goto(site.url(`/#preset=${PRESET}&speed=1`));
    await page.waitForSelector('#status[data-state="running"]');
    await page.click('#run-toggle');
    // Renderer CPU time around the loop (CDP SystemInfo, seconds per process).
    const browserCdp = await ctx.browser().newBrowserCDPSession();
    const rendererCpu = async () =>
      (await browserCdp.send('SystemInfo.getProcessInfo')).processInfo.filter((p) => p.type === 'renderer').reduce((a, p) => a + p.cpuTime, 0);
    const cpu0 = await rendererCpu();
    chromiumMs.push(
      ...(await page.evaluate(async (preset) => {
        const m = await import('./js/sim.js');
        await m.loadWasm();
        const out = [];
        for (let i = 0; i < 16; i++) {
          const t0 = performance.now();
          const r = new m.Run(preset);
          while (!r.finished) r.step(1000);
          out.push(performance.now() - t0);
          r.free();
        }
        return out.slice(1); // the first run includes tier-up
      }, PRESET)),
    );
    chromiumCpuPerRun = ((await rendererCpu()) - cpu0) * 1000 / 16;
    await page.close();
  }
  for (const mode of ['ftc', 'both']) {
    const page = await ctx.newPage();
    await page.goto(site.url(`/#preset=free&mode=${mode}&speed=10`));
    await page.waitForSelector('#status[data-state="running"]');
    await page.waitForTimeout(1500);
    const r = await page.evaluate(async (seconds) => {
      const st = window.ftcDemoStats;
      const w0 = st.workMs.length;
      const t0 = Number(document.getElementById('status').dataset.time);
      const gaps = [];
      await new Promise((resolve) => {
        let last = null;
        const start = performance.now();
        const f = (ts) => {
          if (last !== null) gaps.push(ts - last);
          last = ts;
          if (performance.now() - start < seconds * 1000) requestAnimationFrame(f);
          else resolve();
        };
        requestAnimationFrame(f);
      });
      const t1 = Number(document.getElementById('status').dataset.time);
      return { gaps, work: st.workMs.slice(w0), simSeconds: t1 - t0 };
    }, fpsSeconds);
    const total = r.gaps.reduce((a, b) => a + b, 0);
    fps[mode] = {
      fps: r.gaps.length / (total / 1000),
      gap_p95_ms: pct(r.gaps, 95),
      gap_max_ms: Math.max(...r.gaps),
      work_median_ms: median(r.work),
      work_p95_ms: pct(r.work, 95),
      sim_speed: r.simSeconds / fpsSeconds,
    };
    await page.close();
  }
  {
    const page = await ctx.newPage();
    await page.goto(site.url(`/#preset=${CAMPAIGN_PRESET}&mode=ftc&speed=1&cruns=${CAMPAIGN_RUNS}`));
    await page.waitForSelector('#status[data-state="running"]');
    await page.click('#run-toggle'); // the live run paused: the campaign has the page to itself
    campaign.workers = Number(await page.inputValue('#campaign-workers'));
    await page.click('#campaign-start');
    await page.waitForSelector('#campaign[data-done="true"]', { timeout: 900000 });
    const st = await page.evaluate(() => ({ ...window.ftcCampaignStats }));
    campaign.browser_runs_per_s = st.runsPerSecond;
    campaign.browser_seconds = st.seconds;
    const [d] = await Promise.all([page.waitForEvent('download'), page.click('#campaign-export-spec')]);
    campaign.spec = join(tmpdir(), `ftc-bench-campaign-${process.pid}.json`);
    await d.saveAs(campaign.spec);
    await page.close();
  }
} finally {
  await site.close();
}

// ---- 4. the same campaign, native -------------------------------------------------------
{
  execFileSync('cargo', ['build', '--release', '--quiet', '-p', 'ftc-cli'], { cwd: ROOT, stdio: 'inherit' });
  const outDir = mkdtempSync(join(tmpdir(), 'ftc-bench-campaign-'));
  try {
    const t0 = performance.now();
    const r = spawnSync(join(ROOT, 'target', 'release', 'ftc'), ['campaign', campaign.spec, '--out', join(outDir, 'out'), '--threads', String(campaign.workers), '--progress', 'off'], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`ftc campaign failed: ${r.stderr}`);
    const text = r.stderr;
    campaign.native_wall_s = (performance.now() - t0) / 1000;
    const m = /= ([0-9.]+) runs\/s/.exec(text);
    campaign.native_runs_per_s = m ? Number(m[1]) : CAMPAIGN_RUNS / campaign.native_wall_s;
  } finally {
    rmSync(outDir, { recursive: true, force: true });
    rmSync(campaign.spec, { force: true });
  }
}

// ---- 3. sizes -----------------------------------------------------------------------------
const gz = (path) => gzipSync(readFileSync(path), { level: 9 }).length;
const files = (dir) => readdirSync(join(SITE, dir)).map((f) => join(SITE, dir, f));
const wasmGz = gz(WASM);
const glueGz = gz(join(SITE, 'pkg', 'ftc_wasm.js'));
const pageJs = files('js');
const pageJsGz = pageJs.reduce((a, f) => a + gz(f), 0);
const uplotGz = gz(join(SITE, 'vendor', 'uPlot.esm.js'));
const allGz = [join(SITE, 'index.html'), ...files('css'), ...files('vendor'), ...files('pkg'), ...pageJs].filter((f) => !f.endsWith('LICENSE')).reduce((a, f) => a + gz(f), 0);

const result = {
  machine: { cpus: cpus().length, model: cpus()[0]?.model, loadavg_1min: loadavg()[0], node: process.version },
  loop: {
    preset: PRESET,
    samples: 30000,
    rounds,
    native_min_ms: Math.min(...nativeMs),
    native_median_ms: median(nativeMs),
    wasm_min_ms: Math.min(...wasmMs),
    wasm_median_ms: median(wasmMs),
    ratio_min: Math.min(...wasmMs) / Math.min(...nativeMs),
    ratio_median: median(wasmMs) / median(nativeMs),
    native_cpu_min_ms: nativeCpu.length ? Math.min(...nativeCpu) : null,
    wasm_cpu_min_ms: Math.min(...wasmCpu),
    ratio_cpu_min: nativeCpu.length ? Math.min(...wasmCpu) / Math.min(...nativeCpu) : null,
    chromium_wall_min_ms: Math.min(...chromiumMs),
    chromium_wall_median_ms: median(chromiumMs),
    ratio_chromium_min: Math.min(...chromiumMs) / Math.min(...nativeMs),
    chromium_cpu_mean_ms: chromiumCpuPerRun,
    ratio_chromium_cpu: nativeCpu.length ? chromiumCpuPerRun / Math.min(...nativeCpu) : null,
  },
  fps_x10: fps,
  campaign: { preset: campaign.preset, runs: campaign.runs, workers_and_threads: campaign.workers, browser_runs_per_s: campaign.browser_runs_per_s, native_runs_per_s: campaign.native_runs_per_s, ratio_native_over_browser: campaign.native_runs_per_s / campaign.browser_runs_per_s },
  size_bytes: {
    wasm_raw: readFileSync(WASM).length,
    wasm_gz: wasmGz,
    bindgen_js_gz: glueGz,
    page_js_gz: pageJsGz,
    wasm_plus_js_gz: wasmGz + glueGz + pageJsGz,
    uplot_gz: uplotGz,
    whole_page_gz: allGz,
  },
};

const f1 = (v) => v.toFixed(1);
const kb = (b) => `${(b / 1024).toFixed(1)} KB`;
console.log(`WebAssembly benchmark (${result.machine.cpus} cores, load ${result.machine.loadavg_1min.toFixed(2)}, Node ${process.version})`);
console.log('');
console.log('| figure | value | target |');
console.log('|---|---|---|');
console.log(`| 30 s closed loop, native (min / median of ${rounds}) | ${f1(result.loop.native_min_ms)} / ${f1(result.loop.native_median_ms)} ms | |`);
console.log(`| 30 s closed loop, wasm in Node (min / median of ${rounds}) | ${f1(result.loop.wasm_min_ms)} / ${f1(result.loop.wasm_median_ms)} ms | |`);
console.log(`| wasm / native, wall time (min / median) | ${result.loop.ratio_min.toFixed(2)}× / ${result.loop.ratio_median.toFixed(2)}× | ≤ 1.5× |`);
if (result.loop.ratio_cpu_min !== null) {
  console.log(`| CPU time of the loop, native / wasm (min) | ${f1(result.loop.native_cpu_min_ms)} / ${f1(result.loop.wasm_cpu_min_ms)} ms | |`);
  console.log(`| wasm / native, CPU time (min) | ${result.loop.ratio_cpu_min.toFixed(2)}× | ≤ 1.5× |`);
}
console.log(`| 30 s closed loop, wasm in Chromium, wall (min / median of ${chromiumMs.length}) | ${f1(result.loop.chromium_wall_min_ms)} / ${f1(result.loop.chromium_wall_median_ms)} ms | |`);
console.log(`| wasm in Chromium / native, wall time (min) | ${result.loop.ratio_chromium_min.toFixed(2)}× | ≤ 1.5× |`);
if (result.loop.ratio_chromium_cpu !== null) {
  console.log(`| renderer CPU time per loop in Chromium (mean of 16, incl. tier-up) | ${f1(chromiumCpuPerRun)} ms | |`);
  console.log(`| wasm in Chromium / native, CPU time | ${result.loop.ratio_chromium_cpu.toFixed(2)}× | ≤ 1.5× |`);
}
for (const [mode, v] of Object.entries(fps)) {
  console.log(`| page at ×10, ${mode === 'ftc' ? 'FTC' : 'both overlaid'}: frame rate | ${f1(v.fps)} fps (p95 gap ${f1(v.gap_p95_ms)} ms, max ${f1(v.gap_max_ms)} ms) | steady 60 fps |`);
  console.log(`| page at ×10, ${mode === 'ftc' ? 'FTC' : 'both overlaid'}: work per frame (median / p95) | ${v.work_median_ms.toFixed(2)} / ${v.work_p95_ms.toFixed(2)} ms, sim at ×${f1(v.sim_speed)} | < 16.7 ms |`);
}
console.log(`| campaign ${campaign.runs} runs (${campaign.preset}), browser, ${campaign.workers} Web Worker(s) | ${f1(campaign.browser_runs_per_s)} runs/s | |`);
console.log(`| same spec, \`ftc campaign --threads ${campaign.workers}\` (native) | ${f1(campaign.native_runs_per_s)} runs/s | |`);
console.log(`| native / browser campaign throughput | ${(campaign.native_runs_per_s / campaign.browser_runs_per_s).toFixed(2)}× | |`);
console.log(`| .wasm + JS gzipped (wasm ${kb(wasmGz)}, bindgen JS ${kb(glueGz)}, page JS ${kb(pageJsGz)}) | ${kb(result.size_bytes.wasm_plus_js_gz)} | < 300 KB |`);
console.log(`| whole page gzipped (with uPlot ${kb(uplotGz)}, HTML, CSS) | ${kb(allGz)} | |`);
if (jsonOut) writeFileSync(jsonOut, JSON.stringify(result, null, 2) + '\n');
