// The README/docs screenshots, taken in headless Chromium from the built site:
//   demo.png            the page running Case 1 (+4.5 cm), both controllers overlaid
//   law-airframe.png    the scenario panel: preset groups, airframe (published parameters), law
//   rotors.png          a rotor-level airframe with rotor 1 failed: top view and thrust bars
//   moments-limits.png  the moment chart with the limits ±u_max dotted
//   campaign.png        a 256-run browser campaign's failure map
//
//   node web/bench/screenshot.mjs [--out-dir DIR]   (default docs/img; after `cargo xtask web`)
import { mkdirSync, existsSync } from 'node:fs';
import { join, dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { openSite } from './browser.mjs';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const SITE = join(ROOT, 'target', 'web');
const args = process.argv.slice(2);
const at = args.indexOf('--out-dir');
if (args.length && (at !== 0 || args.length !== 2)) {
  console.error('usage: node web/bench/screenshot.mjs [--out-dir DIR]');
  process.exit(2);
}
const out = resolve(at === 0 ? args[1] : join(ROOT, 'docs', 'img'));
if (!existsSync(join(SITE, 'index.html'))) {
  console.error('screenshot: target/web is missing; run `cargo xtask web` first');
  process.exit(2);
}
mkdirSync(out, { recursive: true });
const site = await openSite(SITE, { viewport: { width: 1400, height: 940 }, profilePrefix: 'ftc-shot-' });
const time = (page, t) => page.waitForFunction((t) => Number(document.getElementById('status').dataset.time) >= t, t, { timeout: 120000 });
const shot = async (locator, name) => {
  await locator.screenshot({ path: join(out, name) });
  console.log(`screenshot: ${join(out, name)}`);
};
try {
  const page = await site.ctx.newPage();
  await page.goto(site.url('/#preset=paper-case1-dx-p4.5cm&mode=both&speed=10'));
  await time(page, 22);
  await page.screenshot({ path: join(out, 'demo.png') });
  console.log(`screenshot: ${join(out, 'demo.png')}`);

  // The vehicle family: Crazyflie, the hardened law, rotor 1 keeps 40 % from 4 s.
  await page.goto(site.url('/#preset=family-crazyflie-nominal&law=hardened&airframe=crazyflie&mode=ftc&speed=1'));
  await page.reload();
  await page.waitForSelector('#airframe-params table[data-airframe="crazyflie"]');
  await shot(page.locator('#controls fieldset').first(), 'law-airframe.png');
  await time(page, 4);
  await page.click('#rotor-view [data-rotor="1"]');
  await page.fill('#rotor-fault-remaining', '0.4');
  await page.click('#rotor-fault-apply');
  await time(page, 5);
  await page.click('#run-toggle');
  await shot(page.locator('#rotors'), 'rotors.png');
  await page.check('input[name=speed][value=max]');
  await page.click('#run-toggle');
  await page.waitForSelector('#metrics[data-finished="true"]', { timeout: 120000 });
  await page.locator('#chart-moments').scrollIntoViewIfNeeded();
  await shot(page.locator('#chart-moments'), 'moments-limits.png');

  // Where the paper's plant fails: effectiveness × CoM offset, 256 Sobol runs.
  await page.goto(site.url('/#preset=paper-case1-dx-m4cm&law=hardened&mode=ftc&speed=1&cruns=256'));
  await page.reload();
  await page.waitForSelector('#status[data-state="running"]');
  await page.click('#campaign-start');
  await page.waitForSelector('#campaign[data-done="true"]', { timeout: 600000 });
  await page.locator('#campaign').scrollIntoViewIfNeeded();
  await shot(page.locator('#campaign'), 'campaign.png');
} finally {
  await site.close();
}
