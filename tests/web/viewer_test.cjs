#!/usr/bin/env node
// Real-viewer test: a ptnav recording opened in the Rerun 0.33 web viewer (our page,
// assets/web) in Debian's chromium driven by playwright-core, WebGL through SwiftShader
// (tests/web/browser_support.cjs). Asserts: the viewer's recording_open event, no error in the console, and
// that clicking the 3D view where a known logged object is drawn selects that object's entity.
//
//   node tests/web/viewer_test.cjs --ptnav build/release/app/ptnav --mode file|live
//        [--producer "rrd-demo --duration 40"] ({tmp} = a scratch folder) [--entity /world/obstacles]
//        [--rgb 214,96,42] [--seek min|max]
//        [--out DIR]  (screenshot + log of a failing run; default build/browser-test-output)
//
// mode file: `ptnav PRODUCER --rrd F`, then `ptnav view F --port 0`; the page opens it by URL.
// mode live: `ptnav PRODUCER --serve 0 --realtime`; the page connects while the run is being
//            written, and the test checks that the producer was still running and data kept coming.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { root, requireWeb, arg, log, sleep, Ptnav, launchChromium, openRecording } = require('./browser_support.cjs');
const { PNG } = requireWeb('pngjs');

const ptnav = path.resolve(arg('ptnav', path.join(root, 'build/release/app/ptnav')));
const mode = arg('mode', 'file');
const producerArg = arg('producer', mode === 'live' ? 'rrd-demo --duration 150' : 'rrd-demo --duration 10');
const seek = arg('seek', 'max');  // pause at the first (min) or last (max) sim_time before the click
const entity = arg('entity', '/world/obstacles');
const rgb = arg('rgb', '214,96,42').split(',').map(Number);
const outDir = path.resolve(arg('out', path.join(root, 'build', 'browser-test-output')));
const ptnavProcs = new Ptnav(ptnav);

// Finds the largest blob of pixels whose colour is near `rgb` (same hue, shading allowed) and
// returns its most interior pixel, or null.
function findColour(png, target) {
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
  const mask = new Uint8Array(w * h);
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      const i = 4 * (y * w + x);
      const [hh, ss, vv] = hsv(data[i], data[i + 1], data[i + 2]);
      const dh = Math.min(Math.abs(hh - th), 360 - Math.abs(hh - th));
      if (dh < 7 && ss > ts * 0.6 && vv > 0.2) mask[y * w + x] = 1;
    }
  }
  // Interior score: the smallest run of mask pixels in the 4 directions (capped).
  let best = null, bestScore = 0, count = 0;
  for (let y = 0; y < h; y += 2) {
    for (let x = 0; x < w; x += 2) {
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

async function main() {
  fs.mkdirSync(outDir, { recursive: true });
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'ptnav-viewer-'));
  const producer = producerArg.replace(/\{tmp\}/g, tmp).split(/\s+/);
  let server;
  if (mode === 'file') {
    const file = path.join(tmp, 'recording.rrd');
    await ptnavProcs.run([...producer, '--rrd', file]);
    log(`recorded ${file} (${fs.statSync(file).size} bytes)`);
    server = await ptnavProcs.serve(['view', file, '--port', '0']);
  } else {
    const pace = producer.includes('--realtime') ? [] : ['--realtime', '1'];
    server = await ptnavProcs.serve([...producer, '--serve', '0', ...pace, '--serve-linger', '0']);
  }
  log(`page at ${server.url}`);

  const browser = await launchChromium({ width: 1280, height: 800 });
  const { page, consoleLog, consoleErrors } = browser;
  const failures = [];
  const check = (ok, what) => { if (!ok) failures.push(what); log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); };
  try {
    const open = await openRecording(browser, server.url);
    log('recording_open', JSON.stringify(open));
    check(open && open.version === '0.33.0', `recording_open reports version 0.33.0 (got ${open && open.version})`);
    check(open && typeof open.application_id === 'string' && open.application_id === 'ptnav',
          `recording_open application_id is ptnav (got ${open && open.application_id})`);
    if (mode === 'live') check(!server.exited, 'the producer was still running when the recording opened');

    // Wait until the timelines are known and (live) keep growing.
    const range = async () => page.evaluate(() => {
      const v = window.ptnavViewer, rec = v.get_active_recording_id();
      return rec ? v.get_time_range(rec, 'sim_time') : null;
    });
    let r1 = null;
    for (let i = 0; i < 60 && !r1; i++) { r1 = await range(); if (!r1) await sleep(500); }
    check(r1 !== null, 'the sim_time timeline is known');
    if (mode === 'live') {
      // The viewer ingests slowly under software rendering: allow it up to 20 s to show growth.
      let r2 = r1;
      for (let i = 0; i < 40 && !(r2 && Number(r2.max) > Number(r1.max)); i++) { await sleep(500); r2 = await range(); }
      log('sim_time range', JSON.stringify(r1), '->', JSON.stringify(r2));
      check(r2 && r1 && Number(r2.max) > Number(r1.max), 'live data keeps arriving (sim_time max grows)');
    } else {
      // Wait until everything is ingested: the range stops growing.
      let last = JSON.stringify(r1), stable = 0;
      for (let i = 0; i < 120 && stable < 3; i++) {
        await sleep(500);
        const now = JSON.stringify(await range());
        stable = now === last ? stable + 1 : 0;
        last = now;
      }
      log('sim_time range', last);
    }
    // Deterministic picture: pause at the newest time.
    await page.evaluate((where) => {
      const v = window.ptnavViewer, rec = v.get_active_recording_id();
      const r = v.get_time_range(rec, 'sim_time');
      v.set_playing(rec, false);
      if (r) v.set_current_time(rec, 'sim_time', where === 'min' ? r.min : r.max);
    }, seek);
    await sleep(1500);
    // Reset the 3D camera to the whole scene (double-click on empty sky, as a user would): the
    // viewer framed the scene when the first data arrived, which may have been only part of it.
    await page.mouse.dblclick(230, 75);
    await sleep(4000);
    const shot = await page.screenshot();
    fs.writeFileSync(path.join(outDir, `${mode}-last.png`), shot);
    const png = PNG.sync.read(shot);
    const spot = findColour(png, rgb);
    log('colour blob', JSON.stringify(spot));
    check(spot && spot.score >= 4, `an object of colour ${rgb} is drawn (${entity})`);
    if (spot) {
      const before = await page.evaluate(() => window.ptnavEvents.length);
      // Hover first: the viewer picks what is under the pointer over a few (software-rendered,
      // slow) frames. Then press and release at once, so that both land in one frame (egui
      // ignores a press longer than its click time, and one SwiftShader frame can take longer).
      let sel = null;
      for (let attempt = 0; attempt < 3 && !sel; attempt++) {
        await page.mouse.move(spot.x - 5, spot.y - 5);
        await sleep(300);
        await page.mouse.move(spot.x, spot.y, { steps: 5 });
        await sleep(2000);
        await page.mouse.click(spot.x, spot.y);
        for (let i = 0; i < 16 && !sel; i++) {
          await sleep(250);
          sel = await page.evaluate((n) => window.ptnavEvents.slice(n).filter((e) => e.name === 'selection_change').pop(), before);
        }
      }
      log('selection_change', JSON.stringify(sel && sel.event));
      const items = (sel && sel.event && sel.event.items) || [];
      check(items.some((it) => it.type === 'entity' && it.entity_path === entity),
            `clicking (${spot.x}, ${spot.y}) selects ${entity}`);
    }
    await sleep(500);
    check(consoleErrors.length === 0, `no error in the viewer console (${consoleErrors.length}: ${consoleErrors.slice(0, 5).join(' | ')})`);
    if (mode === 'live') check(!server.exited, 'the producer was still running at the end of the checks');
  } catch (e) {
    failures.push(String(e && e.stack || e));
    log('ERROR', e);
  }
  if (failures.length) {
    const shotPath = path.join(outDir, `${mode}-failure.png`);
    try { fs.writeFileSync(shotPath, await page.screenshot()); } catch (e) { /* page gone */ }
    fs.writeFileSync(path.join(outDir, `${mode}-console.log`), consoleLog.join('\n'));
    fs.writeFileSync(path.join(outDir, `${mode}-ptnav.log`), server.err);
    log(`FAILED (${failures.length}); screenshot ${shotPath}`);
  }
  await browser.close();
  ptnavProcs.killAll();
  fs.rmSync(tmp, { recursive: true, force: true });
  log(failures.length ? 'FAIL' : 'PASS');
  process.exit(failures.length ? 1 : 0);
}
main().catch((e) => { console.error(e); ptnavProcs.killAll('SIGKILL'); process.exit(1); });
