// The README/docs screenshot: the page running a Case 1 preset, taken in headless Chromium.
//
//   node web/bench/screenshot.mjs [out.png]     (default docs/img/demo.png; after `cargo xtask web`)
import { mkdirSync, existsSync } from 'node:fs';
import { join, dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openSite } from './browser.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const SITE = join(ROOT, 'target', 'web');
const out = resolve(process.argv[2] ?? join(ROOT, 'docs', 'img', 'demo.png'));
if (!existsSync(join(SITE, 'index.html'))) {
  console.error('screenshot: target/web is missing; run `cargo xtask web` first');
  process.exit(2);
}
const site = await openSite(SITE, { viewport: { width: 1400, height: 940 }, profilePrefix: 'ftc-shot-' });
try {
  const page = await site.ctx.newPage();
  await page.goto(site.url('/#preset=paper-case1-dx-p4.5cm&mode=both&speed=10'));
  await page.waitForFunction(() => Number(document.getElementById('status').dataset.time) >= 22, null, { timeout: 60000 });
  mkdirSync(dirname(out), { recursive: true });
  await page.screenshot({ path: out });
  console.log(`screenshot: ${out}`);
} finally {
  await site.close();
}
