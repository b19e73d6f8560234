// What the real-viewer scripts share (viewer_test.cjs, run_viewer_test.cjs, nav_screenshot.cjs):
// the repository root and its npm packages (assets/web), command-line options, a timed log, the
// ptnav child processes (spawned, awaited, or serving a viewer page), and Debian's chromium with
// a SwiftShader WebGL recipe: headless chromium through playwright-core's launchPersistentContext
// (a fresh temporary profile; --user-data-dir cannot be passed to launch()), render_backend "webgl"
// (WebGPU finds no adapter without a GPU), --use-angle=swiftshader --enable-unsafe-swiftshader, and
// console.debug silenced before the page loads (the viewer's debug log halves its load speed).
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { createRequire } = require('module');

const root = path.resolve(__dirname, '..', '..');
const requireWeb = createRequire(path.join(root, 'assets', 'web', 'package.json'));

// The value after --name on the command line, or def.
function arg(name, def) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 && i + 1 < process.argv.length ? process.argv[i + 1] : def;
}
const t0 = Date.now();
const log = (...a) => console.log(`[${((Date.now() - t0) / 1000).toFixed(1)}s]`, ...a);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// The ptnav processes a script starts; killAll() ends those still running.
class Ptnav {
  constructor(binary) { this.binary = binary; this.children = []; }
  // Starts ptnav; child.err collects its stderr, child.exited / child.code tell how it ended.
  spawn(args) {
    const child = spawn(this.binary, args, { cwd: root, stdio: ['ignore', 'ignore', 'pipe'] });
    this.children.push(child);
    child.exited = false;
    child.err = '';
    child.stderr.on('data', (d) => { child.err += d.toString(); });
    child.on('exit', (code) => { child.exited = true; child.code = code; });
    return child;
  }
  // Runs ptnav to its end; resolves with its stderr when the exit code is one of okCodes.
  run(args, okCodes = [0]) {
    return new Promise((resolve, reject) => {
      const child = this.spawn(args);
      child.on('exit', (code) => (okCodes.includes(code) ? resolve(child.err)
                                                        : reject(new Error(`ptnav ${args.join(' ')} -> ${code}\n${child.err}`))));
    });
  }
  // Starts ptnav serving a viewer page; resolves with the child (child.url) once it prints
  // "viewer page: URL", rejects if it exits first.
  serve(args) {
    return new Promise((resolve, reject) => {
      const child = this.spawn(args);
      const poll = setInterval(() => {
        const m = child.err.match(/viewer page: (http:\/\/[0-9.]+:[0-9]+\/)/);
        if (m) { clearInterval(poll); child.url = m[1]; resolve(child); }
        if (child.exited) { clearInterval(poll); reject(new Error(`ptnav ${args.join(' ')} exited with ${child.code}:\n${child.err}`)); }
      }, 50);
    });
  }
  killAll(signal = 'SIGTERM') { for (const c of this.children) if (!c.exited) c.kill(signal); }
}

// Lowers the CPU priority (nice +N) of this browser's GPU process. Without a GPU that process *is*
// the GPU: SwiftShader rasterises the 3D view on the CPU and takes a core or more of a 2-core
// machine. On an operator's computer that work runs on graphics hardware, beside the CPU that
// handles input events; niceness is the nearest this machine gets to that. Returns the pids.
function deprioritiseSoftwareGpu(profile, nice = 10) {
  const pids = [];
  for (const d of fs.readdirSync('/proc')) {
    if (!/^[0-9]+$/.test(d)) continue;
    let cmd = '';
    try { cmd = fs.readFileSync(`/proc/${d}/cmdline`, 'utf8'); } catch (_) { continue; }
    if (cmd.includes('--type=gpu-process') && cmd.includes(`--user-data-dir=${profile}`)) {
      try { os.setPriority(Number(d), nice); pids.push(Number(d)); } catch (_) { /* not ours to change */ }
    }
  }
  return pids;
}

// Debian's chromium, headless, WebGL through SwiftShader, in a fresh profile. Returns
// { context, page, consoleLog, consoleErrors, close(), deprioritiseGpu(nice) }; close() also removes the profile.
async function launchChromium(viewport, profilePrefix = 'ptnav-chromium-') {
  const { chromium } = requireWeb('playwright-core');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), profilePrefix));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true, viewport,
    args: ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
  // The viewer logs tens of thousands of DEBUG lines; dropping them halves the load time.
  await context.addInitScript(() => { console.debug = () => {}; });
  const page = context.pages()[0] || (await context.newPage());
  const deprioritiseGpu = (nice) => deprioritiseSoftwareGpu(profile, nice);
  // Everything the page prints (consoleLog) and its errors (consoleErrors), from the start.
  const consoleLog = [], consoleErrors = [];
  page.on('console', (msg) => {
    consoleLog.push(`${msg.type()}: ${msg.text()}`);
    if (msg.type() === 'error') consoleErrors.push(msg.text());
  });
  page.on('pageerror', (e) => consoleErrors.push(`pageerror: ${e.message}`));
  const close = async () => {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return { context, page, consoleLog, consoleErrors, close, deprioritiseGpu };
}

// Opens our viewer page at url (WebGL backend) and waits for the viewer's recording_open event
// (our page records the viewer's events in window.ptnavEvents); gives up early on a console
// error, or after 90 s. Returns that event.
async function openRecording(browser, url) {
  const { page, consoleErrors } = browser;
  await page.goto(`${url}?backend=webgl`, { waitUntil: 'load' });
  for (let i = 0; ; i++) {
    const opened = await page.evaluate(() => !!(window.ptnavEvents && window.ptnavEvents.some((e) => e.name === 'recording_open')));
    if (opened) break;
    if (consoleErrors.length) throw new Error(`viewer error before recording_open: ${consoleErrors[0]}`);
    if (i > 180) throw new Error('no recording_open within 90 s');
    await sleep(500);
  }
  return page.evaluate(() => window.ptnavEvents.find((e) => e.name === 'recording_open').event);
}

// Finds the largest blob of pixels whose colour is near `rgb` (same hue, shading allowed) in a
// decoded PNG ({width, height, data}) and returns its most interior pixel {x, y, score, pixels},
// or null. `region` = {x0, y0, x1, y1} limits the search.
function findColour(png, target, region = null) {
  const { width: w, height: h, data } = png;
  const hsv = (r, g, b) => {
    const mx = Math.max(r, g, b), mn = Math.min(r, g, b), d = mx - mn;
    let hue = 0;
    if (d > 0) {
      if (mx === r) hue = ((g - b) / d) % 6; else if (mx === g) hue = (b - r) / d + 2; else hue = (r - g) / d + 4;
      hue *= 60; if (hue < 0) hue += 360;
    }
    return [hue, mx === 0 ? 0 : d / mx, mx / 255];
  };
  const [th, ts] = hsv(...target);
  const grey = ts < 0.15;  // a greyish target: match value and low saturation instead of hue
  const [, , tv] = hsv(...target);
  const r0 = region || { x0: 0, y0: 0, x1: w, y1: h };
  const mask = new Uint8Array(w * h);
  for (let y = r0.y0; y < r0.y1; y++) {
    for (let x = r0.x0; x < r0.x1; x++) {
      const i = 4 * (y * w + x);
      const [hh, ss, vv] = hsv(data[i], data[i + 1], data[i + 2]);
      if (grey) {
        if (ss < 0.2 && Math.abs(vv - tv) < 0.12) mask[y * w + x] = 1;
      } else {
        const dh = Math.min(Math.abs(hh - th), 360 - Math.abs(hh - th));
        if (dh < 7 && ss > ts * 0.6 && vv > 0.2) mask[y * w + x] = 1;
      }
    }
  }
  let best = null, bestScore = 0, count = 0;
  for (let y = r0.y0; y < r0.y1; y += 2) {
    for (let x = r0.x0; x < r0.x1; x += 2) {
      if (!mask[y * w + x]) continue;
      count++;
      let s = 40;
      for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
        let k = 0;
        while (k < 40) {
          const xx = x + dx * (k + 1), yy = y + dy * (k + 1);
          if (xx < 0 || yy < 0 || xx >= w || yy >= h || !mask[yy * w + xx]) break;
          k++;
        }
        s = Math.min(s, k);
      }
      if (s > bestScore) { bestScore = s; best = { x, y, score: s }; }
    }
  }
  return best ? { ...best, pixels: count * 4 } : null;
}

module.exports = { root, requireWeb, arg, log, sleep, Ptnav, launchChromium, openRecording, findColour };
