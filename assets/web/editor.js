// ptnav's scenario editor page: the Rerun 0.33 web viewer showing the scenario (served live at
// ./recording.rrd) and our own controls, talking to ptnav over the control channel
// (WebSocket /api/ws, protocol in app/net/PROTOCOL.md). The viewer cannot call back into the
// application; we listen to its selection_change events, whose items carry the picked 3D point
// when a click lands on a logged entity (the scenario's ground is one), and draw our own
// selection overlay through ptnav (there is no API to select from the page).
// The viewer runs in a frame of its own process (framed_viewer.js: its rendering must not delay
// the e-stop's input events on this page).
// For tests and scripts: window.ptnavEditor (state, send()), window.ptnavEvents (viewer events).
import { FramedViewer } from "./framed_viewer.js";

const params = new URLSearchParams(window.location.search);
const backend = params.get("backend") || undefined;
const $ = (id) => document.getElementById(id);
const GRID = 0.25;                 // snapping grid [m]
const ANGLE = Math.PI / 12;        // snapping angle (15°) [rad]
const TOOL_KEYS = { g: "goal", b: "box", c: "cylinder", r: "ramp", p: "plank", t: "start", m: "measure", x: "delete" };
const HINTS = {
  select: "Click an item to select it; Shift+click the ground to move the selected item there; Del removes it.",
  goal: "Click the goal's position (it is added at once), then click again for its heading (optional).",
  box: "Click the ground to place a 1 m box.",
  cylinder: "Click the ground to place a cylinder.",
  ramp: "Click the low end, then the high end.",
  plank: "Click one end, then the other.",
  start: "Click the robot's start (set at once), then click again for its heading (optional).",
  measure: "Click two points.",
  delete: "Click an item to delete it.",
};

const state = {
  tool: "select",
  scenario: null,     // the last state pushed by ptnav: {revision, dirty, path, scenario}
  revision: -1,
  selected: "",
  pending: null,      // first click of a two-click tool: [x, y, z]
  lastPoint: null,
  shift: false,
  run: { state: "idle" },
  answers: [],        // every answer (tests: latency)
};
window.ptnavEditor = state;

// ---- the control channel ----
let ws = null;
let nextReq = 1;
const waiting = new Map();
const outbox = [];  // messages sent before the channel is open
function connect() {
  ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/api/ws`);
  ws.onopen = () => {
    status("connected");
    while (outbox.length) ws.send(outbox.shift());
  };
  ws.onclose = () => { status("connection to ptnav lost; retrying…", true); setTimeout(connect, 1000); };
  ws.onmessage = (e) => {
    const m = JSON.parse(e.data);
    if (m.type === "answer") {
      state.answers.push({ ...m, t: performance.now() });
      const w = waiting.get(m.req);
      if (w) { waiting.delete(m.req); w(m); }
      if (!m.ok) status(m.error, true);
    } else if (m.type === "hello" || m.type === "scenario") {
      if (m.revision >= state.revision || m.type === "hello") show(m);
    } else if (m.type === "selection") {
      state.selected = m.id || "";
      renderProps();
    } else if (m.type === "run") {
      state.run = m;
      renderRun();
      if (m.state === "idle" && state.editorRecording) viewer.set_active_recording_id(state.editorRecording);
    }
  };
}
// Sends one message; resolves with its answer.
function send(msg) {
  return new Promise((resolve) => {
    const req = nextReq++;
    waiting.set(req, resolve);
    const text = JSON.stringify({ v: 1, req, ...msg });
    if (ws.readyState === WebSocket.OPEN) ws.send(text);
    else outbox.push(text);
  });
}
state.send = send;

function status(text, error = false) {
  $("status").textContent = text;
  $("status").className = error ? "error" : "";
}

// ---- what ptnav pushed ----
function show(m) {
  state.scenario = m;
  state.revision = m.revision;
  $("dirty").textContent = m.dirty ? "● unsaved" : "saved";
  $("dirty").className = m.dirty ? "" : "clean";
  document.title = `${m.dirty ? "● " : ""}ptnav editor — ${m.scenario.name}`;
  $("file").textContent = m.path || "no file yet (Save asks for a name)";
  if (m.path && !$("path").value) $("path").value = m.path.split("/").pop();
  if (state.selected && !findItem(state.selected)) state.selected = "";
  renderProps();
  renderStart();
}

function allItems() {
  const s = state.scenario?.scenario;
  if (!s) return [];
  return [...s.goals.map((g) => ["goal", g]), ...s.obstacles.map((o) => ["obstacle", o]),
          ...s.terrain.map((t) => ["terrain", t]), ...s.disturbances.map((d) => ["disturbance", d])];
}
function findItem(id) { return allItems().find(([, it]) => it.id === id) || null; }
function kindOf(item) { return Object.keys(item).find((k) => k !== "id" && k !== "position" && k !== "yaw") || "goal"; }

// ---- the property panel ----
function numberField(label, value, onchange, step = 0.05) {
  const row = document.createElement("div");
  row.className = "field";
  const span = document.createElement("span");
  span.textContent = label;
  const input = document.createElement("input");
  input.type = "number";
  input.step = String(step);
  input.value = value === null || value === undefined ? "" : String(+(+value).toFixed(4));
  input.dataset.field = label;
  input.addEventListener("change", () => onchange(input.value === "" ? null : Number(input.value)));
  row.append(span, input);
  return row;
}

function renderProps() {
  const box = $("props");
  box.replaceChildren();
  const found = state.selected ? findItem(state.selected) : null;
  if (!found) {
    box.innerHTML = '<span style="color:#7b878b">nothing selected</span>';
    return;
  }
  const [, item] = found;
  const title = document.createElement("div");
  title.style.marginBottom = "4px";
  title.innerHTML = `<b>${item.id}</b>`;
  box.append(title);
  if (kindOf(item) === "goal") {
    const value = { position: [...item.position], yaw: item.yaw };
    const commit = () => send({ op: "update", id: item.id, value: value.yaw === null ? { position: value.position } : value });
    box.append(numberField("x", item.position[0], (v) => { value.position[0] = v; commit(); }));
    box.append(numberField("y", item.position[1], (v) => { value.position[1] = v; commit(); }));
    box.append(numberField("yaw", item.yaw, (v) => { value.yaw = v; commit(); }, 0.1));
  } else {
    const kind = kindOf(item);
    const value = JSON.parse(JSON.stringify(item[kind]));
    const commit = () => send({ op: "update", id: item.id, value });
    for (const [k, v] of Object.entries(value)) {
      if (Array.isArray(v)) {
        v.forEach((x, i) => box.append(numberField(`${k}[${i}]`, x, (nv) => { value[k][i] = nv; commit(); })));
      } else if (typeof v === "number") {
        box.append(numberField(k, v, (nv) => { value[k] = nv; commit(); }));
      } else {
        const row = document.createElement("div");
        row.className = "field";
        row.innerHTML = `<span>${k}</span><span>${v}</span>`;
        box.append(row);
      }
    }
  }
  const del = document.createElement("button");
  del.textContent = "Delete";
  del.onclick = () => removeSelected();
  box.append(del);
}

function renderStart() {
  const s = state.scenario?.scenario;
  const box = $("start-props");
  box.replaceChildren();
  if (!s) return;
  const pose = [...s.robot.start];
  const commit = () => send({ op: "set_start", pose });
  ["x", "y", "yaw"].forEach((n, i) => box.append(numberField(`start ${n}`, pose[i], (v) => { pose[i] = v ?? 0; commit(); })));
}

function renderRun() {
  const r = state.run;
  const parts = [r.state];
  if (r.t !== undefined) parts.push(`t ${r.t.toFixed(1)} s`);
  if (r.replans !== undefined) parts.push(`replans ${r.replans}`);
  if (r.edits !== undefined) parts.push(`edits ${r.edits}`);
  if (r.reason) parts.push(r.reason);
  $("run-state").textContent = parts.join(" · ");
}

// ---- tools ----
function setTool(tool) {
  state.tool = tool;
  state.pending = null;
  for (const b of document.querySelectorAll("#toolbar button")) b.classList.toggle("active", b.dataset.tool === tool);
  $("hint").textContent = HINTS[tool];
  if (tool !== "measure") send({ op: "measure" });
}
const snapOn = () => $("snap").checked;
const snap = (v) => (snapOn() ? Math.round(v / GRID) * GRID : Math.round(v * 1000) / 1000);
const snapAngle = (a) => (snapOn() ? Math.round(a / ANGLE) * ANGLE : a);
const fmt = (p) => p.map((v) => v.toFixed(2)).join(", ");

async function removeSelected() {
  if (!state.selected) return;
  const id = state.selected;
  const a = await send({ op: "remove", id });
  if (a.ok) { status(`removed ${id}`); select(""); }
}
function select(id) {
  state.selected = id;
  renderProps();
  send({ op: "select", id });
}

// The id of a scenario item from a viewer entity path, e.g. /world/scenario/obstacles/box-3.
function itemOf(path) {
  const m = /^\/world\/scenario\/(goals|obstacles|terrain|disturbances)\/([^/]+)/.exec(path || "");
  return m ? m[2] : "";
}

async function answer(p, msg, what) {
  const a = await send(msg);
  if (a.ok) {
    status(`${what} ${a.id || ""} (revision ${a.revision})`);
    if (a.id && msg.op === "add") select(a.id);
  }
  return a;
}

// One click in the 3D view: the picked entity and point.
async function onPick(item) {
  const p = item.position;
  const id = itemOf(item.entity_path);
  if (p) {
    state.lastPoint = p;
    $("point").textContent = `${fmt(p)}  (${item.entity_path})`;
  }
  const tool = state.tool;
  if (tool === "select") {
    if (state.shift && state.selected && p) {
      await answer(p, { op: "move", id: state.selected, position: [snap(p[0]), snap(p[1])] }, "moved");
      return;
    }
    select(id);
    return;
  }
  if (tool === "delete") {
    if (id) { state.selected = id; await removeSelected(); }
    return;
  }
  if (!p) { status("click on the ground or an item (the background gives no position)", true); return; }
  const x = snap(p[0]), y = snap(p[1]);
  if (tool === "box") {
    await answer(p, { op: "add", kind: "box", value: { center: [x, y, 0.5], size: [1, 1, 1], yaw: 0 } }, "added");
  } else if (tool === "cylinder") {
    await answer(p, { op: "add", kind: "cylinder", value: { center: [x, y], radius: 0.3, height: 1.2 } }, "added");
  } else if (tool === "goal" || tool === "start") {
    // The first click places the item at once; the heading click is optional, so a second click
    // that the viewer does not report (a click on the very same spot gives no new selection_change)
    // loses nothing.
    if (state.pending && state.pending.tool === tool) {
      const { x0, y0, id } = state.pending;
      const dx = x - x0, dy = y - y0;
      if (Math.hypot(dx, dy) > 0.2) {
        state.pending = null;
        const yaw = snapAngle(Math.atan2(dy, dx));
        if (tool === "goal") await answer(p, { op: "rotate", id, yaw }, "heading of");
        else await answer(p, { op: "set_start", pose: [x0, y0, yaw] }, "start heading set");
        return;
      }
      state.pending = null;  // the same spot: no heading
      status(tool === "goal" ? `${id}: no heading` : "start: heading kept");
      return;
    }
    const yaw0 = tool === "start" ? (state.scenario?.scenario?.robot?.start?.[2] ?? 0) : 0;
    const a = tool === "goal" ? await answer(p, { op: "add", kind: "goal", value: [x, y] }, "added")
                              : await answer(p, { op: "set_start", pose: [x, y, yaw0] }, "start set");
    state.pending = a.ok ? { tool, x0: x, y0: y, id: a.id } : null;
    if (a.ok) status(`${tool === "goal" ? `added ${a.id}` : "start set"}; click again for its heading (optional)`);
  } else if (tool === "ramp" || tool === "plank" || tool === "measure") {
    if (!state.pending) {
      state.pending = [x, y, p[2]];
      status("now click the other end");
      return;
    }
    const [x0, y0, z0] = state.pending;
    state.pending = null;
    const dx = x - x0, dy = y - y0, far = Math.hypot(dx, dy) > 0.2;
    if (tool === "measure") {
      const d = Math.hypot(p[0] - x0, p[1] - y0, p[2] - z0);
      $("measure").textContent = `distance ${d.toFixed(3)} m`;
      send({ op: "measure", from: [x0, y0, z0], to: [x, y, p[2]] });
    } else {
      if (!far) { status("the two ends must be apart", true); return; }
      const value = tool === "ramp" ? { start: [x0, y0], end: [x, y], width: 1.0, height: 0.3 }
                                    : { start: [x0, y0], end: [x, y], width: 0.35, height: 0.3 };
      await answer(p, { op: "add", kind: tool, value }, "added");
    }
  }
}

// ---- buttons and keys ----
for (const b of document.querySelectorAll("#toolbar button")) b.addEventListener("click", () => setTool(b.dataset.tool));
$("undo").onclick = () => send({ op: "undo" }).then((a) => a.ok && status(`undone (revision ${a.revision})`));
$("redo").onclick = () => send({ op: "redo" }).then((a) => a.ok && status(`redone (revision ${a.revision})`));
$("save").onclick = () => {
  const path = $("path").value.trim();
  send(path ? { op: "save", path } : { op: "save" }).then((a) => a.ok && status(`saved ${path}`));
};
$("load").onclick = () => send({ op: "load", path: $("path").value.trim() }).then((a) => a.ok && status("loaded"));
$("new").onclick = () => {
  if (state.scenario?.dirty && !confirm("Discard the unsaved changes? (Undo brings them back.)")) return;
  send({ op: "new" }).then((a) => a.ok && status("new scenario"));
};
for (const op of ["run", "stop", "reset"]) $(op).onclick = () => send({ op }).then((a) => a.ok && status(op));

window.addEventListener("keydown", (e) => {
  if (e.key === "Shift") state.shift = true;
  const typing = e.target instanceof HTMLInputElement;
  if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "z") {
    if (typing) return;
    e.preventDefault();
    e.stopPropagation();
    (e.shiftKey ? $("redo") : $("undo")).click();
  } else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "y") {
    e.preventDefault();
    $("redo").click();
  } else if ((e.ctrlKey || e.metaKey) && e.key.toLowerCase() === "s") {
    e.preventDefault();
    $("save").click();
  } else if (typing || e.ctrlKey || e.metaKey || e.altKey) {
    return;
  } else if (e.key === "Escape") {
    setTool("select");
  } else if (e.key === "Delete" || e.key === "Backspace") {
    removeSelected();
  } else if (e.key.toLowerCase() === "n") {
    $("snap").checked = !$("snap").checked;
  } else if (TOOL_KEYS[e.key.toLowerCase()]) {
    e.stopPropagation();
    setTool(TOOL_KEYS[e.key.toLowerCase()]);
  }
}, true);
window.addEventListener("keyup", (e) => { if (e.key === "Shift") state.shift = false; }, true);

// ---- the viewer ----
window.ptnavEvents = [];
const viewer = new FramedViewer();
window.ptnavViewer = viewer;
for (const name of ["ready", "recording_open", "selection_change", "timeline_change"]) {
  viewer.on(name, (event) => {
    window.ptnavEvents.push({ name, t: performance.now(), event: event === undefined ? null : JSON.parse(JSON.stringify(event)) });
    if (name === "recording_open") {
      // The first recording is the editor's; each Run adds one (shown while it runs).
      if (!state.editorRecording) state.editorRecording = event.recording_id;
      else state.runRecording = event.recording_id;
      try {
        viewer.set_active_recording_id(event.recording_id);
        viewer.set_active_timeline(event.recording_id, "sim_time");
      } catch (e) { console.warn(e); }
    }
    if (name === "selection_change") {
      const item = (event.items || []).find((i) => i.type === "entity");
      if (item) onPick(item);
    }
  });
}

connect();
setTool("select");
try {
  await viewer.start(null, $("viewer"), { render_backend: backend, hide_welcome_screen: true, width: "100%", height: "100%" });
  // 3D view dominant: the viewer's own panels folded away (the controls are ours).
  viewer.override_panel_state("blueprint", "hidden");
  viewer.override_panel_state("selection", "hidden");
  viewer.override_panel_state("time", "collapsed");
  viewer.override_panel_state("top", "collapsed");
  viewer.open("recording.rrd", { follow_if_http: true });  // the frame's own origin (same server)
} catch (e) {
  status(`the viewer failed to start: ${e}`, true);
  throw e;
}
