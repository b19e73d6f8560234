#!/usr/bin/env node
// Real-browser test of the scenario editor (`ptnav edit`): Debian's chromium + playwright-core,
// WebGL through SwiftShader. Clicks the box tool, then the ground in the 3D view, and checks that
// the box is in GET /api/scenario (where it was clicked, on the 0.25 m grid) and drawn in the
// viewer at that spot; then selects it by clicking it, undoes with Ctrl+Z, and checks the page's
// controls (data-tool buttons, dirty marker). Prints the click-to-visible latency.
//
//   node tests/web/editor_test.cjs --ptnav build/release/app/ptnav [--out DIR] [--screenshot FILE]
'use strict';
const fs = require('fs');
const os = require('os');
const path = require('path');
const http = require('http');
const { root, requireWeb, arg, log, sleep, Ptnav, launchChromium, openRecording, findColour } = require('./browser_support.cjs');
const { PNG } = requireWeb('pngjs');

const ptnav = path.resolve(arg('ptnav', path.join(root, 'build/release/app/ptnav')));
const outDir = path.resolve(arg('out', path.join(root, 'build', 'browser-test-output')));
const screenshotFile = arg('screenshot', '');
const procs = new Ptnav(ptnav);
const ORANGE = [214, 96, 42];   // obstacles (app/rerun/entities.hpp kObstacle)
const GROUND = [110, 105, 80];  // the editor's ground (app/editor/scenario_viewer.cpp, kGroundColor)

function getJson(url) {
  return new Promise((resolve, reject) => {
    http.get(url, (res) => {
      let body = '';
      res.on('data', (d) => { body += d; });
      res.on('end', () => { try { resolve(JSON.parse(body)); } catch (e) { reject(e); } });
    }).on('error', reject);
  });
}

async function main() {
  fs.mkdirSync(outDir, { recursive: true });
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'ptnav-editor-'));
  const file = path.join(tmp, 'hall.yaml');
  fs.writeFileSync(file, 'name: hall\nbounds: {min: [-6, -6], max: [6, 6]}\nrobot: {start: [-4, -4, 0]}\n' +
                         'goals: [[4, 4]]\nobstacles: []\n');
  const server = await procs.serve(['edit', file, '--port', '0']);
  const base = server.url;
  log(`editor at ${base}editor.html`);
  const browser = await launchChromium({ width: 1280, height: 800 });
  const { page, consoleErrors } = browser;
  const failures = [];
  const check = (ok, what) => { if (!ok) failures.push(what); log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); };
  try {
    await openRecording(browser, `${base}editor.html`);
    // the page's controls
    for (const tool of ['select', 'goal', 'box', 'cylinder', 'ramp', 'plank', 'start', 'measure', 'delete']) {
      check(await page.$(`[data-tool="${tool}"]`) !== null, `toolbar button data-tool="${tool}"`);
    }
    check((await page.textContent('#dirty')).includes('saved'), 'opens clean (no dirty marker)');
    await sleep(4000);
    // the viewer framed the scene; find the ground in the 3D view (left of our panel)
    let shot = PNG.sync.read(await page.screenshot());
    const region = { x0: 0, y0: 0, x1: 1280 - 300, y1: 800 };
    const ground = findColour(shot, GROUND, region);
    log('ground blob', JSON.stringify(ground));
    check(ground && ground.score >= 10, 'the pickable ground is drawn');
    if (!ground) throw new Error('no ground to click');
    // box tool, then hover the ground, wait, press and release at once (SwiftShader recipe)
    await page.click('[data-tool="box"]');
    check(await page.evaluate(() => window.ptnavEditor.tool) === 'box', 'the box tool is active');
    const nEvents = await page.evaluate(() => window.ptnavEvents.length);
    let added = null, tClick = 0, pick = null;
    for (let attempt = 0; attempt < 3 && !added; attempt++) {
      await page.mouse.move(ground.x - 5, ground.y - 5);
      await sleep(300);
      await page.mouse.move(ground.x, ground.y, { steps: 5 });
      await sleep(2000);
      tClick = Date.now();
      await page.mouse.click(ground.x, ground.y);
      for (let i = 0; i < 40 && !added; i++) {
        await sleep(100);
        const s = await getJson(`${base}api/scenario`);
        if (s.scenario.obstacles.length > 0) added = { s, t: Date.now() };
      }
    }
    pick = await page.evaluate((n) => window.ptnavEvents.slice(n).filter((e) => e.name === 'selection_change').map((e) => e.event), nEvents);
    log('selection_change', JSON.stringify(pick));
    const item = pick.flatMap((e) => e.items || []).find((i) => i.type === 'entity' && i.position);
    check(item && item.entity_path === '/world/scenario/ground', `the click picks the ground with a 3D position (${item && item.entity_path})`);
    check(added !== null, 'the box is in GET /api/scenario');
    if (added && item) {
      const box = added.s.scenario.obstacles[0];
      log('box', JSON.stringify(box));
      const snap = (v) => Math.round(v / 0.25) * 0.25;
      check(box.id.startsWith('box-') && box.box.center[0] === snap(item.position[0]) && box.box.center[1] === snap(item.position[1]),
            `the box sits at the clicked point on the 0.25 m grid (${box.box.center} vs picked ${item.position})`);
      check(added.s.revision === 1 && added.s.dirty === true, 'revision 1, dirty');
      log(`click -> in /api/scenario: ${added.t - tClick} ms`);
      // in the page: the viewer's selection_change -> ptnav's answer over the WebSocket
      const pageMs = await page.evaluate(() => {
        const ev = window.ptnavEvents.filter((e) => e.name === 'selection_change').pop();
        const ans = window.ptnavEditor.answers.find((a) => a.ok && a.id && a.id.startsWith('box-'));
        return ev && ans ? ans.t - ev.t : null;
      });
      log(`page: selection_change -> add answered: ${pageMs && pageMs.toFixed(1)} ms`);
    }
    // the box drawn in the viewer at the clicked spot
    let visibleAt = 0;
    for (let i = 0; i < 60 && !visibleAt; i++) {
      shot = PNG.sync.read(await page.screenshot());
      const near = findColour(shot, ORANGE, { x0: Math.max(0, ground.x - 40), y0: Math.max(0, ground.y - 60),
                                              x1: Math.min(980, ground.x + 40), y1: Math.min(800, ground.y + 40) });
      if (near && near.score >= 3) visibleAt = Date.now();
      else await sleep(100);
    }
    check(visibleAt > 0, 'the box is drawn in the 3D view where it was clicked');
    if (visibleAt) log(`CLICK-TO-VISIBLE ${visibleAt - tClick} ms (click to orange pixels at the spot, screenshot-polled)`);
    check((await page.textContent('#dirty')).includes('unsaved'), 'the dirty marker shows');
    const answered = await page.evaluate(() => window.ptnavEditor.answers.filter((a) => a.ok && a.id && a.id.startsWith('box-')).length);
    check(answered >= 1, 'the page got the add answer over the WebSocket');
    // the property panel shows the new box (selected after adding)
    await sleep(500);
    check(await page.$('#props input[data-field="size[0]"]') !== null, 'the property panel shows the box\'s size fields');
    fs.writeFileSync(path.join(outDir, 'editor-box.png'), PNG.sync.write(shot));
    if (screenshotFile) fs.writeFileSync(screenshotFile, PNG.sync.write(shot));
    // Ctrl+Z undoes it (focus on the page, not an input)
    await page.mouse.click(1280 - 150, 790);
    await page.keyboard.press('Control+z');
    let undone = false;
    for (let i = 0; i < 30 && !undone; i++) {
      await sleep(100);
      const s = await getJson(`${base}api/scenario`);
      undone = s.scenario.obstacles.length === 0 && s.revision === 2;
    }
    check(undone, 'Ctrl+Z undoes the add (revision 2, no obstacle)');
    await page.keyboard.press('Control+Shift+z');
    await sleep(1000);
    const redone = await getJson(`${base}api/scenario`);
    check(redone.scenario.obstacles.length === 1 && redone.revision === 3, 'Ctrl+Shift+Z redoes it');
    // goal tool: the first click adds the goal at once, a second click elsewhere gives its heading
    const clickAt = async (x, y) => {
      await page.mouse.move(x - 5, y - 5);
      await sleep(300);
      await page.mouse.move(x, y, { steps: 5 });
      await sleep(1500);
      await page.mouse.click(x, y);
    };
    await page.click('[data-tool="goal"]');
    const gx = ground.x, gy = Math.min(780, ground.y + 70);
    let goal = null;
    for (let attempt = 0; attempt < 3 && !goal; attempt++) {
      await clickAt(gx + 15 * attempt, gy);
      for (let i = 0; i < 30 && !goal; i++) {
        await sleep(100);
        const s = await getJson(`${base}api/scenario`);
        if (s.scenario.goals.length === 2) goal = s.scenario.goals[1];
      }
    }
    check(goal !== null && goal.yaw === null, `the goal is added at the first click, without a heading (${JSON.stringify(goal)})`);
    let headed = null;
    if (goal) {
      for (let attempt = 0; attempt < 3 && !headed; attempt++) {
        await clickAt(Math.min(970, gx + 90 + 10 * attempt), gy);
        for (let i = 0; i < 30 && !headed; i++) {
          await sleep(100);
          const s = await getJson(`${base}api/scenario`);
          const g = s.scenario.goals.find((x) => x.id === goal.id);
          if (g && g.yaw !== null) headed = g;
        }
      }
    }
    check(headed !== null && Math.abs(headed.position[0] - goal.position[0]) < 1e-9,
          `the second click gives the goal its heading and keeps its place (${JSON.stringify(headed)})`);
    await page.keyboard.press('Escape');
    // the last click gave the 3D view (its own frame and process) the focus: the frame hands keys to
    // the page by postMessage, so the tool changes a moment later
    let tool = null;
    for (let i = 0; i < 40 && tool !== 'select'; i++) {
      tool = await page.evaluate(() => window.ptnavEditor.tool);
      if (tool !== 'select') await sleep(50);
    }
    check(tool === 'select', `Esc goes back to the select tool (${tool})`);
    check(consoleErrors.length === 0, `no error in the console (${consoleErrors.slice(0, 3).join(' | ')})`);
  } catch (e) {
    failures.push(String(e && e.stack || e));
    log('ERROR', e);
  }
  if (failures.length) {
    try { fs.writeFileSync(path.join(outDir, 'editor-fail.png'), await page.screenshot()); } catch (e) { /* closed */ }
    log(`ptnav stderr:\n${server.err.slice(-3000)}`);
  }
  await browser.close();
  procs.killAll();
  fs.rmSync(tmp, { recursive: true, force: true });
  if (failures.length) {
    console.error(`FAILED (${failures.length}):\n  ${failures.join('\n  ')}`);
    process.exit(1);
  }
  log('PASS');
}

main().catch((e) => { console.error(e); procs.killAll(); process.exit(1); });
