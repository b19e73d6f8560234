#!/usr/bin/env node
// Real-viewer test of a `ptnav run` recording (issue 6 item 5): `ptnav run indoor --headless --fast
// --rrd F --timeout 10` is opened by URL (`ptnav view F`) in our page (Rerun 0.33 web viewer,
// assets/web) in Debian's chromium driven by playwright-core, WebGL through SwiftShader (the
// recipe of viewer_test.cjs and tests/web/browser_support.cjs). Asserts:
//   - recording_open (version 0.33.0, application ptnav) and no error in the viewer console;
//   - the whole run is ingested (the sim_time range reaches the run's end);
//   - the 3D view is not blank (many distinct colours) and, with a checked-in golden PNG, looks
//     like it: the fraction of pixels of the 3D view whose colour differs by > 32 in some channel
//     stays under 5 % (tolerant: SwiftShader and the viewer's anti-aliasing move a few pixels);
//   - the viewer knows the expected entities: the test expands the World view in the blueprint
//     panel and clicks its entity rows one by one; each click must raise selection_change, and
//     the selected paths must include the robot (/world/robot, /world/a1), the trajectory, the
//     local target, the terrain cost layer and the occupied-voxel map.
// The screenshot (run-indoor.png), and on failure the console and ptnav logs, go to --out.
//
//   node tests/web/run_viewer_test.cjs --ptnav build/release/app/ptnav [--out DIR]
//        [--golden tests/golden/run_indoor_viewer.png]
// Regenerate the golden (after a deliberate change of what the run shows; review the picture):
//   UPDATE_GOLDEN=1 ctest --preset release -R run_viewer_browser
// (or UPDATE_GOLDEN=1 node tests/web/run_viewer_test.cjs …), then commit it with the reason.
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const { root, requireWeb, arg, log, sleep, Ptnav, launchChromium, openRecording } = require('./browser_support.cjs');
const { PNG } = requireWeb('pngjs');

const ptnav = path.resolve(arg('ptnav', path.join(root, 'build/release/app/ptnav')));
const outDir = path.resolve(arg('out', path.join(root, 'build', 'browser-test-output')));
const golden = path.resolve(arg('golden', path.join(root, 'tests', 'golden', 'run_indoor_viewer.png')));
const updateGolden = process.env.UPDATE_GOLDEN === '1';
const runSeconds = 10;  // --timeout of the run: the recording ends at this sim time

// Viewport and the 3D view's region in it with the default blueprint (app/rerun/blueprint.cpp).
const viewport = { width: 1280, height: 800 };
const view3d = { x0: 202, y0: 54, x1: 680, y1: 598 };
// Blueprint panel rows at this viewport: the World view's row, its expand arrow, the first entity
// row under it once expanded, and the row pitch [px]; and the Log view's maximise button.
const tree = { maximiseLogX: 964, maximiseLogY: 441, viewRowY: 248, viewArrowX: 18, worldArrowX: 37, worldRowY: 272, labelX: 110, pitch: 24, lastY: 590 };

const ptnavProcs = new Ptnav(ptnav);

// Pixels of `png` inside region r.
function crop(png, r) {
  const w = r.x1 - r.x0, h = r.y1 - r.y0;
  const out = new PNG({ width: w, height: h });
  for (let y = 0; y < h; y++) png.data.copy(out.data, 4 * y * w, 4 * ((r.y0 + y) * png.width + r.x0), 4 * ((r.y0 + y) * png.width + r.x1));
  return out;
}
function distinctColours(png) {  // quantised to 4 bits a channel
  const s = new Set();
  for (let i = 0; i < png.data.length; i += 4) s.add(((png.data[i] >> 4) << 8) | ((png.data[i + 1] >> 4) << 4) | (png.data[i + 2] >> 4));
  return s.size;
}
function differingFraction(a, b) {  // pixels whose colour differs by > 32 in some channel
  if (a.width !== b.width || a.height !== b.height) return 1;
  let n = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if (Math.abs(a.data[i] - b.data[i]) > 32 || Math.abs(a.data[i + 1] - b.data[i + 1]) > 32 ||
        Math.abs(a.data[i + 2] - b.data[i + 2]) > 32) n++;
  }
  return n / (a.width * a.height);
}
// Fraction of pixels near colour c (each channel within 40).
function colourFraction(png, c) {
  let n = 0;
  for (let i = 0; i < png.data.length; i += 4) {
    if (Math.abs(png.data[i] - c[0]) < 40 && Math.abs(png.data[i + 1] - c[1]) < 40 && Math.abs(png.data[i + 2] - c[2]) < 40) n++;
  }
  return n / (png.width * png.height);
}

async function main() {
  fs.mkdirSync(outDir, { recursive: true });
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'ptnav-run-viewer-'));
  const file = path.join(tmp, 'run.rrd');
  // The run ends by its timeout (exit 6) before the first goal; that is the point: a short run.
  await ptnavProcs.run(['run', 'indoor', '--headless', '--fast', '--timeout', String(runSeconds), '--rrd', file], [0, 6]);
  log(`recorded ${file} (${fs.statSync(file).size} bytes)`);
  const server = await ptnavProcs.serve(['view', file, '--port', '0']);
  log(`page at ${server.url}`);

  const browser = await launchChromium(viewport);
  const { page, consoleLog, consoleErrors } = browser;
  const failures = [];
  const check = (ok, what) => { if (!ok) failures.push(what); log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); };
  try {
    const open = await openRecording(browser, server.url);
    check(open && open.version === '0.33.0' && open.application_id === 'ptnav',
          `recording_open: version 0.33.0, application ptnav (got ${JSON.stringify(open)})`);

    // Ingested: the sim_time range reaches the run's end (the viewer ingests in bursts, so a
    // range that merely stops growing for a while is not enough).
    const range = async () => page.evaluate(() => {
      const v = window.ptnavViewer, rec = v.get_active_recording_id();
      return rec ? v.get_time_range(rec, 'sim_time') : null;
    });
    const endNs = runSeconds * 1e9;
    let r = null;
    for (let i = 0; i < 240 && !(r && Number(r.max) >= endNs - 1e6); i++) { await sleep(500); r = await range(); }
    check(r && Number(r.max) >= endNs - 1e6, `the whole run is ingested (sim_time ${JSON.stringify(r)} reaches ${runSeconds} s)`);
    // A deterministic picture: paused at the end, the 3D camera reset to the whole scene
    // (double-click on empty sky, as a user would), and time to render.
    await page.evaluate(() => {
      const v = window.ptnavViewer, rec = v.get_active_recording_id();
      const rr = v.get_time_range(rec, 'sim_time');
      v.set_playing(rec, false);
      v.set_current_time(rec, 'sim_time', rr.max);
    });
    await sleep(1500);
    await page.mouse.dblclick(view3d.x0 + 30, view3d.y0 + 20);
    await page.mouse.move(viewport.width - 5, viewport.height - 5);  // no hover highlight
    await sleep(5000);
    const shot = PNG.sync.read(await page.screenshot());
    fs.writeFileSync(path.join(outDir, 'run-indoor.png'), PNG.sync.write(shot));
    const view = crop(shot, view3d);
    fs.writeFileSync(path.join(outDir, 'run-indoor-3d.png'), PNG.sync.write(view));
    const colours = distinctColours(view);
    check(colours > 200, `the 3D view is not blank (${colours} distinct colours > 200)`);
    // The terrain cost layer's crimson (non-traversable cells, app/viz/terrain_layer.cpp) is drawn.
    const crimson = colourFraction(view, [200, 20, 60]);
    check(crimson > 0.0005, `the terrain cost layer is drawn (crimson pixels ${(100 * crimson).toFixed(2)} % > 0.05 %)`);
    if (updateGolden) {
      fs.mkdirSync(path.dirname(golden), { recursive: true });
      fs.writeFileSync(golden, PNG.sync.write(view));
      log(`golden written: ${golden}`);
    } else if (fs.existsSync(golden)) {
      const diff = differingFraction(view, PNG.sync.read(fs.readFileSync(golden)));
      check(diff < 0.05, `the 3D view matches the golden ${path.relative(root, golden)} (${(100 * diff).toFixed(2)} % of pixels differ by > 32, limit 5 %)`);
    } else {
      check(false, `golden ${golden} exists (UPDATE_GOLDEN=1 writes it)`);
    }

    // The entity tree: expand the World view and its /world entity in the blueprint panel, then
    // click the rows below one by one and collect what each selects. The Log view is maximised
    // first, so that the software renderer does not redraw the 3D view for every click.
    // The tree's state is not fixed when the test starts: the viewer sometimes has the World view,
    // /world and /world/a1 expanded already (seen once in CI: toggling then collapsed the view), so
    // each row is clicked and what it selects decides whether to expand or collapse.
    await page.mouse.click(tree.maximiseLogX, tree.maximiseLogY);
    await sleep(1500);
    // The entity paths the click on the row at y selects (empty: none, or not an entity).
    const selectRow = async (y) => {
      const before = await page.evaluate(() => window.ptnavEvents.length);
      await page.mouse.move(tree.labelX, y);
      await sleep(200);
      await page.mouse.click(tree.labelX, y);
      let sel = null;
      for (let i = 0; i < 20 && !sel; i++) {
        await sleep(200);
        sel = await page.evaluate((n) => window.ptnavEvents.slice(n).filter((e) => e.name === 'selection_change').pop(), before);
      }
      const items = (sel && sel.event && sel.event.items) || [];
      return items.filter((it) => it.type === 'entity').map((it) => it.entity_path);
    };
    const under = (paths, parent) => paths.some((p) => p.startsWith(parent + '/'));
    if (!(await selectRow(tree.worldRowY)).includes('/world')) {  // the World view collapsed: expand it
      log('tree: expanding the World view');
      await page.mouse.click(tree.viewArrowX, tree.viewRowY);
      await sleep(1500);
    }
    const first = await selectRow(tree.worldRowY + tree.pitch);
    if (!under(first, '/world')) {  // /world collapsed: expand it
      log('tree: expanding /world');
      await page.mouse.click(tree.worldArrowX, tree.worldRowY);
      await sleep(1500);
    } else if (under(await selectRow(tree.worldRowY + 2 * tree.pitch), first[0])) {
      // the first child (the A1 model, 17 rows of links) expanded: collapse it
      log(`tree: collapsing ${first[0]}`);
      await page.mouse.click(tree.worldArrowX + (tree.worldArrowX - tree.viewArrowX), tree.worldRowY + tree.pitch);
      await sleep(1500);
    }
    const selected = [];
    const wanted = ['/world/robot', '/world/a1', '/world/plan/trajectory', '/world/plan/local_target',
                    '/world/map/terrain_cost', '/world/map/occupied'];
    const rows = [];  // {y, paths} of every row clicked
    const scan = async (from) => {
      for (let y = from; y <= tree.lastY; y += tree.pitch) {
        const paths = await selectRow(y);
        log(`row y=${y}: ${paths.join(', ') || '(no selection)'}`);
        rows.push({ y, paths });
        selected.push(...paths);
        if (wanted.every((w) => selected.includes(w))) break;
      }
    };
    await scan(tree.worldRowY + tree.pitch);
    // A second-level entity the viewer left collapsed (it varies from run to run which ones it
    // expands: seen in CI with /world/plan open and /world/map closed): expand its parent's row
    // (its arrow one indent right of /world's) and click the rows below it again.
    for (const w of wanted) {
      if (selected.includes(w)) continue;
      const parent = w.substring(0, w.lastIndexOf('/'));
      const row = rows.find((r) => r.paths.includes(parent));
      if (!row) continue;
      log(`tree: expanding ${parent}`);
      await page.mouse.click(tree.worldArrowX + (tree.worldArrowX - tree.viewArrowX), row.y);
      await sleep(1500);
      await scan(row.y + tree.pitch);
    }
    for (const w of wanted) check(selected.includes(w), `the blueprint tree lists ${w} and clicking it selects it`);
    await sleep(500);
    check(consoleErrors.length === 0, `no error in the viewer console (${consoleErrors.length}: ${consoleErrors.slice(0, 5).join(' | ')})`);
  } catch (e) {
    failures.push(String(e && e.stack || e));
    log('ERROR', e);
  }
  if (failures.length) {
    try { fs.writeFileSync(path.join(outDir, 'run-indoor-failure.png'), await page.screenshot()); } catch (e) { /* page gone */ }
    fs.writeFileSync(path.join(outDir, 'run-indoor-console.log'), consoleLog.join('\n'));
    fs.writeFileSync(path.join(outDir, 'run-indoor-ptnav.log'), server.err);
    log(`FAILED (${failures.length}); output in ${outDir}`);
  }
  await browser.close();
  ptnavProcs.killAll();
  fs.rmSync(tmp, { recursive: true, force: true });
  log(failures.length ? 'FAIL' : 'PASS');
  process.exit(failures.length ? 1 : 0);
}
main().catch((e) => { console.error(e); ptnavProcs.killAll('SIGKILL'); process.exit(1); });
