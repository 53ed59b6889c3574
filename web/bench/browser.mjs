// The served page in headless Chromium, shared by bench.mjs and screenshot.mjs: target/web
// served by `python3 -m http.server` on a free local port, and Debian's /usr/bin/chromium
// launched through playwright-core with a throw-away profile.
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { createServer } from 'node:net';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

/** A free TCP port on 127.0.0.1 (bound once, then released for the server). */
function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.once('error', reject);
    s.listen(0, '127.0.0.1', () => {
      const p = s.address().port;
      s.close(() => resolve(p));
    });
  });
}

/**
 * Serve `site` and launch Chromium; returns { ctx, url, close }. `url(path)` is the served
 * address of `path` (e.g. '/#preset=x'); `close()` stops Chromium and the server and deletes
 * the profile; call it in a `finally`.
 */
export async function openSite(site, { viewport, profilePrefix = 'ftc-chromium-', acceptDownloads = false }) {
  const port = await freePort();
  const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '-d', site], {
    stdio: 'ignore',
  });
  const userDir = mkdtempSync(join(tmpdir(), profilePrefix));
  let ctx = null;
  const close = async () => {
    try {
      if (ctx) await ctx.close();
    } finally {
      server.kill();
      rmSync(userDir, { recursive: true, force: true });
    }
  };
  try {
    // The server needs a moment to bind: poll for up to 5 s.
    for (let k = 0; k < 50; k++) {
      try {
        if ((await fetch(`http://127.0.0.1:${port}/`)).ok) break;
      } catch {
        await new Promise((r) => setTimeout(r, 100));
      }
    }
    ctx = await chromium.launchPersistentContext(userDir, {
      executablePath: '/usr/bin/chromium',
      headless: true,
      args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
      viewport,
      acceptDownloads,
    });
  } catch (e) {
    await close();
    throw e;
  }
  return { ctx, url: (path) => `http://127.0.0.1:${port}${path}`, close };
}
