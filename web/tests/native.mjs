// Helpers shared by the tests: paths, the native CLI's run of a preset, CSV parsing.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
export const SITE = join(ROOT, 'target', 'web');
export const WASM = join(SITE, 'pkg', 'ftc_wasm_bg.wasm');
const CLI = join(ROOT, 'target', 'release', 'ftc');

/** Fails with a clear message when the site has not been built. */
export function requireSite() {
  if (!existsSync(WASM)) throw new Error(`${WASM} is missing: run \`cargo xtask web\` first`);
}

let cliBuilt = false;

function buildCli() {
  if (!cliBuilt) {
    execFileSync('cargo', ['build', '--release', '-p', 'ftc-cli', '--quiet'], { cwd: ROOT, stdio: 'inherit' });
    cliBuilt = true;
  }
}

/** The core's parameter registry, from `ftc registry` (the JSON wasm's `registry()` returns). */
export function nativeRegistry() {
  buildCli();
  return JSON.parse(execFileSync(CLI, ['registry'], { encoding: 'utf8' }));
}

/** Run a preset (or a scenario file) with the native CLI (built first, so it is never older than the core);
 * returns { columns: Map(name -> Float64Array), summary }. */
export function nativeRun(preset) {
  buildCli();
  const dir = mkdtempSync(join(tmpdir(), 'ftc-native-'));
  const csv = join(dir, 'run.csv');
  const sum = join(dir, 'summary.json');
  try {
    execFileSync(CLI, ['simulate', preset, '--out', csv, '--summary', sum], { stdio: ['ignore', 'ignore', 'pipe'] });
    return { columns: parseCsv(readFileSync(csv, 'utf8')), summary: JSON.parse(readFileSync(sum, 'utf8')) };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** `ftc show PRESET`: the native core's scenario of a preset, as an object. */
export function nativeShow(preset) {
  buildCli();
  return JSON.parse(execFileSync(CLI, ['show', preset], { encoding: 'utf8' }));
}

/** `ftc campaign SPEC --show ID`: the scenario of one campaign run, as an object. */
export function campaignScenarioNative(specPath, id) {
  buildCli();
  return JSON.parse(execFileSync(CLI, ['campaign', specPath, '--show', String(id)], { encoding: 'utf8' }));
}

/** `ftc simulate` of a scenario object (written to a file first); as `nativeRun`. */
export function nativeRunScenario(scenario) {
  const dir = mkdtempSync(join(tmpdir(), 'ftc-scenario-'));
  try {
    const path = join(dir, 'scenario.json');
    writeFileSync(path, JSON.stringify(scenario));
    return nativeRun(path);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

export function parseCsv(text) {
  const lines = text.trimEnd().split('\n');
  const names = lines[0].split(',');
  const cols = names.map(() => new Float64Array(lines.length - 1));
  for (let k = 1; k < lines.length; k++) {
    const cells = lines[k].split(',');
    for (let i = 0; i < names.length; i++) cols[i][k - 1] = Number(cells[i]);
  }
  return new Map(names.map((n, i) => [n, cols[i]]));
}

/** `ftc campaign SPEC --out DIR` with the native CLI, its Parquet rows read by pyarrow (the
 * project's .venv): an array of row objects sorted by id, floats exact (Python's repr). */
export function campaignRowsNative(specPath) {
  buildCli();
  const dir = mkdtempSync(join(tmpdir(), 'ftc-campaign-'));
  const py = join(ROOT, '.venv', 'bin', 'python');
  if (!existsSync(py)) throw new Error(`${py} is missing: run \`bash scripts/setup.sh\` (pyarrow reads the CLI's Parquet)`);
  try {
    execFileSync(CLI, ['campaign', specPath, '--out', join(dir, 'out'), '--progress', 'off'], { stdio: ['ignore', 'ignore', 'pipe'] });
    const code = [
      'import json, sys, math, pyarrow.dataset as ds',
      't = ds.dataset(sys.argv[1], format="parquet").to_table().sort_by("id").to_pylist()',
      'f = lambda v: None if isinstance(v, float) and math.isnan(v) else (str(v) if isinstance(v, int) and not isinstance(v, bool) and v > 2**53 else v)',
      'print(json.dumps([{k: f(v) for k, v in r.items()} for r in t]))',
    ].join('\n');
    return JSON.parse(execFileSync(py, ['-c', code, join(dir, 'out')], { encoding: 'utf8', maxBuffer: 1 << 28 }));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** Click `selector` in the page at the first moment its run's simulated time is at least `t`
 * (`#status`'s data-time): the check and the click are one task in the page, so a busy
 * machine cannot let the run go on, or end, between them. */
export async function clickAtTime(page, t, selector, timeout = 120000) {
  await page.waitForFunction(([t, selector]) => {
    if (!(Number(document.getElementById('status').dataset.time) >= t)) return false;
    document.querySelector(selector).click();
    return true;
  }, [t, selector], { timeout, polling: 'raf' });
}

/** Pause the page's run at the first frame with simulated time at least `t`. */
export async function pauseAt(page, t) {
  await clickAtTime(page, t, '#run-toggle');
  await page.waitForSelector('#status[data-state="paused"]');
}
