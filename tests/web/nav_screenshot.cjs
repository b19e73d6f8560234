#!/usr/bin/env node
// Takes the README's picture: a `ptnav run` recording opened in our viewer page (Rerun 0.33 web
// viewer) in Debian's chromium (playwright-core, WebGL through SwiftShader, the recipe of
// viewer_test.cjs and RRD-FORMAT.md §12), saved as a PNG.
//   node tests/web/nav_screenshot.cjs --rrd run.rrd --out assets/readme/indoor-run.png [--wait 25]
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { createRequire } = require('module');
const root = path.resolve(__dirname, '..', '..');
const { chromium } = createRequire(path.join(root, 'assets', 'web', 'package.json'))('playwright-core');
const arg = (n, d) => { const i = process.argv.indexOf(`--${n}`); return i > 0 ? process.argv[i + 1] : d; };
const ptnav = path.resolve(arg('ptnav', path.join(root, 'build/release/app/ptnav')));
const rrd = path.resolve(arg('rrd', 'run.rrd'));
const out = path.resolve(arg('out', 'screenshot.png'));
const waitS = Number(arg('wait', '25'));

(async () => {
  const child = spawn(ptnav, ['view', rrd, '--port', '0'], { cwd: root, stdio: ['ignore', 'ignore', 'pipe'] });
  const url = await new Promise((resolve, reject) => {
    let err = '';
    child.stderr.on('data', (d) => { err += d; const m = err.match(/viewer page: (http:\/\/[0-9.]+:[0-9]+\/)/); if (m) resolve(m[1]); });
    child.on('exit', (c) => reject(new Error(`ptnav view exited ${c}: ${err}`)));
  });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'ptnav-shot-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1600, height: 900 },
    args: ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  await context.addInitScript(() => { console.debug = () => {}; });
  const page = context.pages()[0] || (await context.newPage());
  await page.goto(`${url}?backend=webgl`, { waitUntil: 'load' });
  for (let i = 0; i < 240; i++) {
    const opened = await page.evaluate(() => !!(window.ptnavEvents && window.ptnavEvents.some((e) => e.name === 'recording_open')));
    if (opened) break;
    await new Promise((r) => setTimeout(r, 500));
  }
  await new Promise((r) => setTimeout(r, waitS * 1000));
  fs.mkdirSync(path.dirname(out), { recursive: true });
  await page.screenshot({ path: out });
  console.log(`saved ${out}`);
  await context.close();
  child.kill('SIGINT');
  process.exit(0);
})().catch((e) => { console.error(e); process.exit(1); });
