// The README/docs screenshot: the page running a Case 1 preset, taken in headless Chromium.
//
//   node web/bench/screenshot.mjs [out.png]     (default docs/img/demo.png; after `cargo xtask web`)
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, rmSync, existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join, dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const SITE = join(ROOT, 'target', 'web');
const out = resolve(process.argv[2] ?? join(ROOT, 'docs', 'img', 'demo.png'));
if (!existsSync(join(SITE, 'index.html'))) {
  console.error('screenshot: target/web is missing; run `cargo xtask web` first');
  process.exit(2);
}
const port = await new Promise((res, rej) => {
  const s = createServer();
  s.once('error', rej);
  s.listen(0, '127.0.0.1', () => {
    const p = s.address().port;
    s.close(() => res(p));
  });
});
const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '-d', SITE], { stdio: 'ignore' });
const userDir = mkdtempSync(join(tmpdir(), 'ftc-shot-'));
try {
  for (let k = 0; k < 50; k++) {
    try {
      if ((await fetch(`http://127.0.0.1:${port}/`)).ok) break;
    } catch {
      await new Promise((r) => setTimeout(r, 100));
    }
  }
  const ctx = await chromium.launchPersistentContext(userDir, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1400, height: 940 },
  });
  const page = await ctx.newPage();
  await page.goto(`http://127.0.0.1:${port}/#preset=paper-case1-dx-p4.5cm&mode=both&speed=10`);
  await page.waitForFunction(() => Number(document.getElementById('status').dataset.time) >= 22, null, { timeout: 60000 });
  mkdirSync(dirname(out), { recursive: true });
  await page.screenshot({ path: out });
  await ctx.close();
  console.log(`screenshot: ${out}`);
} finally {
  server.kill();
  rmSync(userDir, { recursive: true, force: true });
}
