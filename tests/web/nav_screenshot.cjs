#!/usr/bin/env node
// Takes the README's picture: a `ptnav run` recording opened in our viewer page (Rerun 0.33 web
// viewer) in Debian's chromium (playwright-core, WebGL through SwiftShader, the recipe of
// viewer_test.cjs and tests/web/browser_support.cjs), saved as a PNG.
//   node tests/web/nav_screenshot.cjs --rrd run.rrd --out assets/readme/indoor-run.png [--wait 25]
//        [--panels expanded|collapsed] [--width 1280] [--height 720] [--zoom 0]
// It waits until the viewer has ingested the whole recording (the sim_time range stops growing),
// pauses at its end, then waits --wait seconds more. --panels collapsed (the default) folds the
// blueprint, selection and time panels (the time controls stay) so that the 3D view gets the room,
// and the 3D camera is reset to the whole scene.
'use strict';
const fs = require('fs');
const path = require('path');
const { root, arg, sleep, Ptnav, launchChromium, openRecording } = require('./browser_support.cjs');
const ptnav = path.resolve(arg('ptnav', path.join(root, 'build/release/app/ptnav')));
const rrd = path.resolve(arg('rrd', 'run.rrd'));
const out = path.resolve(arg('out', 'screenshot.png'));
const waitS = Number(arg('wait', '25'));
const panels = arg('panels', 'collapsed');
const width = Number(arg('width', '1280')), height = Number(arg('height', '720'));  // viewport [px]
const zoom = Number(arg('zoom', '0'));  // mouse-wheel zoom into the 3D view [wheel pixels]

(async () => {
  const procs = new Ptnav(ptnav);
  const { url } = await procs.serve(['view', rrd, '--port', '0']);
  const browser = await launchChromium({ width, height }, 'ptnav-shot-');
  const { page } = browser;
  await openRecording(browser, url);
  const range = async () => page.evaluate(() => {
    const v = window.ptnavViewer, rec = v.get_active_recording_id();
    return rec ? JSON.stringify(v.get_time_range(rec, 'sim_time')) : null;
  });
  let last = null, stable = 0;
  for (let i = 0; i < 600 && stable < 10; i++) {  // 5 s without growth (the viewer ingests in bursts)
    await sleep(500);
    const now = await range();
    stable = now && now === last ? stable + 1 : 0;
    last = now;
  }
  console.log(`sim_time range ${last}`);
  await page.evaluate((collapse) => {
    const v = window.ptnavViewer, rec = v.get_active_recording_id();
    const r = v.get_time_range(rec, 'sim_time');
    v.set_playing(rec, false);
    v.set_current_time(rec, 'sim_time', r.max);
    if (collapse) {
      v.override_panel_state('blueprint', 'collapsed');
      v.override_panel_state('selection', 'collapsed');
      v.override_panel_state('time', 'collapsed');
    }
  }, panels === 'collapsed');
  // Reset the 3D camera to the whole scene in the view's new size (double-click on empty sky).
  await sleep(2000);
  await page.mouse.dblclick(30, 70);
  await sleep(2000);
  if (zoom > 0) {  // zoom towards the view's centre (mouse wheel), for a closer look at the scene
    await page.mouse.move(Math.round(0.31 * width), Math.round(0.55 * height));
    await page.mouse.wheel(0, -zoom);
    await sleep(1000);
  }
  await page.mouse.move(Math.round(0.45 * width), 12);  // park the pointer on the empty top bar
  await sleep(waitS * 1000);
  fs.mkdirSync(path.dirname(out), { recursive: true });
  await page.screenshot({ path: out });
  console.log(`saved ${out}`);
  await browser.close();
  procs.killAll('SIGINT');
  process.exit(0);
})().catch((e) => { console.error(e); process.exit(1); });
