// The supervision panel of ptnav's control page (editor.html): e-stop (button and the Space key),
// arm/disarm, the lease (one controlling page; take-over with a confirm) with its heartbeat, and
// the robot's link health and telemetry, greyed as STALE when older than 200 ms (never shown as
// a fresh zero). Talks to ptnav over its own WebSocket to /api/ws (protocol: app/net/PROTOCOL.md,
// "Supervising a robot"). The panel shows itself once ptnav pushes supervision state (a run with
// its page served; `ptnav edit` has none).
// For tests and scripts: window.ptnavSupervise (state, send(), estop(), stopHeartbeat()).
const $ = (id) => document.getElementById(id);
const STALE_MS = 200;  // a value older than this is STALE
// The 3D view's frame-rate cap while the robot may walk (framed_viewer.js): 10 fps with a GPU;
// 2 fps when the view is rendered in software (no GPU: the browser's GPU process then used 90-145 %
// of a 2-core machine while the robot walked and drew only 1-1.5 frames a second, so the cap is a
// bound for slow machines more than a saving here; the e-stop's input events waited 10-28 ms).
const ARMED_VIEW_FPS = 10;
const ARMED_VIEW_FPS_SOFTWARE = 2;
// ?armed_view_fps=N on the page's address overrides both (e.g. 1 on a slow laptop; 0: no cap).
const armedFpsParam = new URLSearchParams(location.search).get("armed_view_fps");
const armedViewFps = () => (armedFpsParam !== null && Number.isFinite(Number(armedFpsParam)) ? Math.max(0, Number(armedFpsParam))
                            : window.ptnavViewer?.software ? ARMED_VIEW_FPS_SOFTWARE : ARMED_VIEW_FPS);
const page = `tab-${Math.random().toString(16).slice(2, 8)}`;

const sv = {
  page,
  lease: "",            // our lease token ("" = we watch read-only)
  status: null,         // the newest {"type": "supervision"} push
  telemetry: null,      // the newest {"type": "telemetry"} push
  telemetryAt: 0,       // performance.now() when it arrived [ms]
  heartbeats: 0,        // check-ins sent
  heartbeatPaused: false,
  lastHeartbeatEpochMs: 0,  // when the newest check-in was sent (ms since 1970)
  heartbeatTimes: [],       // when the recent check-ins were sent (ms since 1970)
  heartbeatServerTimes: [], // when the server counted them (from the answers; ms since 1970)
  estops: [],           // {t_page_ms, answer} per e-stop (tests: latency)
  answers: [],
  longTasks: [],        // this page's main-thread tasks over 50 ms: {start_epoch_ms, ms} (diagnosis)
};
if (typeof PerformanceObserver !== "undefined" && PerformanceObserver.supportedEntryTypes?.includes("longtask")) {
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) {
      sv.longTasks.push({ start_epoch_ms: performance.timeOrigin + e.startTime, ms: e.duration, name: e.name });
      if (sv.longTasks.length > 500) sv.longTasks.shift();
    }
  }).observe({ entryTypes: ["longtask"] });
}
window.ptnavSupervise = sv;

// ---- the channel ----
let ws = null;
let nextReq = 1;
const waiting = new Map();
function connect() {
  ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/api/ws`);
  ws.onclose = () => setTimeout(connect, 1000);
  ws.onmessage = (e) => {
    const m = JSON.parse(e.data);
    if (m.type === "answer") {
      sv.answers.push(m);
      const w = waiting.get(m.req);
      if (w) { waiting.delete(m.req); w(m); }
    } else if (m.type === "supervision") {
      showStatus(m);
    } else if (m.type === "telemetry") {
      sv.telemetry = m;
      sv.telemetryAt = performance.now();
      if (m.supervision) showStatus(m.supervision);  // renders
      else render();
    }
  };
}
function send(msg) {
  return new Promise((resolve) => {
    if (!ws || ws.readyState !== WebSocket.OPEN) { resolve({ ok: false, error: "not connected to ptnav" }); return; }
    const req = nextReq++;
    waiting.set(req, resolve);
    ws.send(JSON.stringify({ v: 1, req, ...msg }));
  });
}
sv.send = send;

function note(text, error = false) {
  $("sv-note").textContent = text;
  $("sv-note").className = error ? "error" : "";
}

// ---- e-stop: any page may stop the robot ----
function estop(level = "stop", tPage = performance.timeOrigin + performance.now()) {
  const msg = { op: "estop", level, t_page_ms: tPage };
  if (sv.lease) msg.lease = sv.lease;
  // when the input event happened (tPage), when our handler ran and sent it (t_sent_ms)
  const entry = { t_page_ms: tPage, t_sent_ms: performance.timeOrigin + performance.now(), answer: null };
  sv.estops.push(entry);
  return send(msg).then((a) => {
    entry.answer = a;
    if (!a.ok) note(a.error, true);
    return a;
  });
}
sv.estop = estop;

// ---- the lease and its heartbeat ----
let beat = null;
function startHeartbeat() {
  stopHeartbeat();
  const period = (sv.status?.heartbeat_period_s ?? 0.25) * 1000;
  beat = setInterval(() => {
    if (!sv.lease || sv.heartbeatPaused) return;
    sv.heartbeats++;
    sv.lastHeartbeatEpochMs = performance.timeOrigin + performance.now();
    sv.heartbeatTimes.push(sv.lastHeartbeatEpochMs);
    if (sv.heartbeatTimes.length > 2000) sv.heartbeatTimes.shift();
    send({ op: "heartbeat", lease: sv.lease }).then((a) => {
      if (a.ok && a.server_epoch_ms) {  // when the server counted it (the watchdog's clock)
        sv.heartbeatServerTimes.push(a.server_epoch_ms);
        if (sv.heartbeatServerTimes.length > 2000) sv.heartbeatServerTimes.shift();
      }
      if (!a.ok && a.error?.startsWith("lease")) { sv.lease = ""; stopHeartbeat(); note(a.error, true); render(); }
    });
  }, period);
}
function stopHeartbeat() { if (beat) { clearInterval(beat); beat = null; } }
sv.stopHeartbeat = () => { sv.heartbeatPaused = true; };  // tests: the page hangs (no more check-ins)
sv.resumeHeartbeat = () => { sv.heartbeatPaused = false; };

async function take() {
  let a = await send({ op: "lease_take", page });
  if (!a.ok && a.error?.startsWith("lease: held by")) {
    if (!confirm(`${a.error.replace(/^lease: /, "")}.\n\nTake over control of the robot from that page?`)) return a;
    a = await send({ op: "lease_take", page, force: true });
  }
  if (a.ok) { sv.lease = a.lease; sv.heartbeatPaused = false; startHeartbeat(); note("this page controls the robot"); }
  else note(a.error, true);
  render();
  return a;
}
sv.take = take;
async function release() {
  const a = await send({ op: "lease_release", lease: sv.lease });
  sv.lease = "";
  stopHeartbeat();
  note(a.ok ? "released: this page watches read-only" : a.error, !a.ok);
  render();
}
async function leaseOp(op) {
  const a = await send({ op, lease: sv.lease });
  note(a.ok ? `${op.replace("_", " ")}: ${a.gate}` : a.error, !a.ok);
  return a;
}
sv.arm = () => leaseOp("arm");
sv.disarm = () => leaseOp("disarm");
sv.resetStop = () => leaseOp("reset_stop");

// ---- what ptnav pushed ----
function showStatus(s) {
  if (!s) return;
  sv.status = s;
  flag("supervise", "hidden", false);
  // while the robot may walk, the 3D view draws at most ARMED_VIEW_FPS frames a second
  const cap = s.gate === "walk" ? armedViewFps() : 0;
  window.ptnavViewer?.set_max_fps?.(cap);
  put("sv-view", cap ? `3D view at ≤ ${cap} fps while the robot may walk${window.ptnavViewer?.software ? " (software rendering, no GPU)" : ""}` : "");
  // our lease was taken over by another page
  if (sv.lease && s.lease && s.lease.page !== page) { sv.lease = ""; stopHeartbeat(); note(`page '${s.lease.page}' took over`, true); }
  render();
}

const fmt = (v, d = 2) => (v === null || v === undefined || Number.isNaN(v) ? "–" : Number(v).toFixed(d));
const MODES = { 0: "idle", 1: "stand", 2: "walk", 3: "walk to", 5: "stand down", 6: "stand up", 7: "damping", 8: "recovery" };
const GAITS = { 0: "idle", 1: "trot", 2: "trot run", 3: "stairs" };

// One value cell: its text, and STALE (greyed) when `stale`.
// Written only when it changed: every DOM write costs this page's main thread style, layout and
// paint work, and that thread must stay free for the e-stop's input events.
function cell(id, text, stale) {
  const el = $(id);
  if (!el) return;
  const shown = stale ? `${text} STALE` : text;
  if (el.textContent !== shown) el.textContent = shown;
  if (el.dataset.stale !== (stale ? "1" : "0")) {  // (also the first time: then it is unset)
    el.classList.toggle("stale", stale);
    el.dataset.stale = stale ? "1" : "0";
  }
}
// The same for a plain element's text, class, hidden and disabled state.
function put(id, text, className) {
  const el = $(id);
  if (text !== undefined && el.textContent !== text) el.textContent = text;
  if (className !== undefined && el.className !== className) el.className = className;
}
function flag(id, prop, value) {
  const el = $(id);
  if (el[prop] !== value) el[prop] = value;
}

function render() {
  const s = sv.status;
  if (s) {
    const l = s.lease || {};
    const mine = sv.lease && l.page === page;
    put("sv-gate", s.gate.toUpperCase(), `gate-${s.gate}`);
    put("sv-stop", s.stop === "none" ? "no stop latched" : `${s.stop.toUpperCase()} latched: ${s.stop_cause}`);
    put("sv-lease", !l.held ? "no page controls the robot"
      : mine ? `this page controls the robot${l.stale ? " (heartbeat stale)" : ""}`
      : `page ${l.page} controls the robot${l.stale ? " (stale)" : ""}; this page watches read-only`);
    flag("sv-take", "hidden", !!mine);
    flag("sv-release", "hidden", !mine);
    flag("sv-arm", "disabled", !mine || s.stop !== "none" || s.armed);
    flag("sv-disarm", "disabled", !mine || !s.armed);
    flag("sv-reset", "disabled", !mine);
  }
  const t = sv.telemetry;
  const age = t ? performance.now() - sv.telemetryAt : Infinity;  // since the push arrived [ms]
  const link = t?.link || {};
  const robot = t?.robot || {};
  const linkStale = age > STALE_MS || link.state_age_ms === null || link.state_age_ms === undefined || link.state_age_ms > STALE_MS;
  const robotStale = age > STALE_MS || robot.age_ms === null || robot.age_ms === undefined || robot.age_ms > STALE_MS;
  cell("sv-backend", link.backend ?? "–", age > STALE_MS);
  cell("sv-rate", `${fmt(link.state_rate_hz, 0)} Hz`, linkStale);
  cell("sv-age", `${fmt(link.state_age_ms, 1)} ms`, linkStale);
  cell("sv-rejects", `${link.rejected_crc ?? "–"} / ${link.rejected_length ?? "–"} / ${link.lost_cycles ?? "–"}`, age > STALE_MS);
  cell("sv-jitter", `${fmt(link.send_jitter_p50_ms, 3)} / ${fmt(link.send_jitter_p99_ms, 3)} ms`, age > STALE_MS);
  cell("sv-link-stops", link.stops || "none", age > STALE_MS);
  cell("sv-mode", `${MODES[robot.mode_sent] ?? robot.mode_sent ?? "–"} (robot: ${MODES[robot.mode_reported] ?? robot.mode_reported ?? "–"})`, linkStale);
  cell("sv-gait", GAITS[robot.gait] ?? String(robot.gait ?? "–"), linkStale);
  cell("sv-rpy", `${fmt(robot.roll)} / ${fmt(robot.pitch)} / ${fmt(robot.yaw)} rad`, robotStale);
  const feet = robot.foot_force ? robot.foot_force.join(" ") : robot.foot_contacts ? robot.foot_contacts.map((c) => (c ? "■" : "□")).join(" ") : "–";
  cell("sv-feet", feet, robot.foot_force ? linkStale : robotStale);
  const c = robot.commanded || [], m = robot.measured || [];
  cell("sv-cmd", `${fmt(c[0])} ${fmt(c[1])} ${fmt(c[2])}`, robotStale);
  cell("sv-sent", `${fmt(robot.sent?.[0])} ${fmt(robot.sent?.[1])} ${fmt(robot.sent?.[2])}`, age > STALE_MS);
  cell("sv-meas", `${fmt(m[0])} ${fmt(m[1])} ${fmt(m[2])}`, robotStale);
}
setInterval(render, 100);  // staleness grows without pushes (a STALE mark is at most 100 ms late)

// ---- buttons and keys ----
$("sv-estop").addEventListener("pointerdown", (e) => { e.preventDefault(); estop("stop", performance.timeOrigin + e.timeStamp); });
$("sv-settle").onclick = (e) => estop("settle", performance.timeOrigin + e.timeStamp);
$("sv-take").onclick = () => take();
$("sv-release").onclick = () => release();
$("sv-arm").onclick = () => sv.arm();
$("sv-disarm").onclick = () => sv.disarm();
$("sv-reset").onclick = () => sv.resetStop();
window.addEventListener("keydown", (e) => {
  if (e.code !== "Space" || e.target instanceof HTMLInputElement || e.target instanceof HTMLTextAreaElement) return;
  if ($("supervise").hidden) return;
  e.preventDefault();
  e.stopPropagation();
  if (!e.repeat) estop("stop", performance.timeOrigin + e.timeStamp);
}, true);

connect();
