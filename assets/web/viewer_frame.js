// The Rerun web viewer inside the control page's 3D-view frame (viewer_frame.html, opened by
// framed_viewer.js). The control page loads this frame from another site of the same server
// (127.0.0.1 vs localhost), so Chromium runs it in its own renderer process: the viewer's
// rendering (WebAssembly and WebGL, heavy when the GPU is emulated in software) no longer holds
// up the control page's main thread, where the e-stop's input events are handled.
// Protocol (window.postMessage, both ways checked against the other side's origin):
//   page → frame  {ptnav: "viewer-call", method, args}   one WebViewer call (see ALLOWED), or
//                                                        set_max_fps(n) (0: no cap)
//   frame → page  {ptnav: "viewer-event", name, event}   one WebViewer event, JSON-cloned
//                 {ptnav: "viewer-key", type, key, code, …}     a key pressed in the view
//                 {ptnav: "viewer-started", renderer, software} / {ptnav: "viewer-failed", error}
// Query: ?parent=ORIGIN (the control page's origin; required), ?backend=webgl|webgpu.
import { WebViewer } from "./node_modules/@rerun-io/web-viewer/index.js";

// The viewer's text input asks for autofocus; Chromium refuses that in a cross-origin frame and
// logs an error for it. The frame asks for nothing it cannot get (focus() still works on a click).
const autofocus = Object.getOwnPropertyDescriptor(HTMLElement.prototype, "autofocus");
Object.defineProperty(HTMLElement.prototype, "autofocus", { get: autofocus.get, set() {}, configurable: true });

// A frame-rate cap (set_max_fps): the viewer draws through requestAnimationFrame, so spacing its
// frames spaces the rendering work. While a robot is armed the control page caps the view (the
// operator still sees it move) to leave the machine's cores to the page and the robot link.
let minFrameMs = 0;  // 0: no cap
let lastFrame = 0;
let nextId = 1;
const pending = new Map();  // our id -> {timer} or {raf}
const raf = window.requestAnimationFrame.bind(window);
const caf = window.cancelAnimationFrame.bind(window);
window.requestAnimationFrame = (callback) => {
  const id = nextId++;
  const draw = () => {
    pending.set(id, { raf: raf((t) => { pending.delete(id); lastFrame = performance.now(); callback(t); }) });
  };
  const wait = minFrameMs ? lastFrame + minFrameMs - performance.now() : 0;
  if (wait > 0) pending.set(id, { timer: setTimeout(draw, wait) });
  else draw();
  return id;
};
// Frames drawn (tests: the cap holds), counted once per browser frame in which the view ran.
window.ptnavFramesDrawn = 0;
let counted = -1;
const rafCapped = window.requestAnimationFrame;
window.requestAnimationFrame = (callback) => rafCapped((t) => {
  if (t !== counted) { counted = t; window.ptnavFramesDrawn++; }
  callback(t);
});
window.cancelAnimationFrame = (id) => {
  const p = pending.get(id);
  if (!p) return;
  pending.delete(id);
  if (p.timer) clearTimeout(p.timer);
  else caf(p.raf);
};
function setMaxFps(fps) { minFrameMs = fps > 0 ? 1000 / fps : 0; }

// What draws the view: WebGL's unmasked renderer string, and whether it is a software rasteriser
// (no GPU: SwiftShader, llvmpipe). Software rendering of the view takes a core or more of a
// 2-core machine, so the control page caps the view harder while the robot may walk.
function glRenderer() {
  try {
    const gl = document.createElement("canvas").getContext("webgl2") || document.createElement("canvas").getContext("webgl");
    if (!gl) return { renderer: "none", software: true };
    const info = gl.getExtension("WEBGL_debug_renderer_info");
    const renderer = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension("WEBGL_lose_context")?.loseContext();
    return { renderer, software: /swiftshader|llvmpipe|softpipe|software/i.test(renderer) };
  } catch (_) {
    return { renderer: "unknown", software: false };
  }
}

const params = new URLSearchParams(window.location.search);
const parentOrigin = params.get("parent") || "";
const ALLOWED = new Set(["open", "override_panel_state", "set_active_recording_id", "set_active_timeline", "close"]);
const EVENTS = ["ready", "recording_open", "selection_change", "timeline_change", "play", "pause"];

// Only a page of this same server (same port; its loopback name or ours) may drive the frame.
function trusted(origin) {
  try {
    const u = new URL(origin);
    return u.port === location.port && u.protocol === location.protocol &&
           ["127.0.0.1", "localhost", "[::1]", location.hostname].includes(u.hostname);
  } catch (_) {
    return false;
  }
}
const tell = (msg) => window.parent.postMessage({ ptnav: msg.ptnav, ...msg }, parentOrigin);

if (window.parent === window || !trusted(parentOrigin)) {
  document.body.textContent = "this page is the control page's 3D view; open editor.html instead";
} else {
  const viewer = new WebViewer();
  const queue = [];  // calls before the viewer started
  let started = false;
  const call = ({ method, args }) => {
    if (method === "set_max_fps") { setMaxFps(Number(args[0]) || 0); return; }
    if (!ALLOWED.has(method)) return;
    // a relative recording URL is this frame's (same server, this origin: no cross-origin fetch)
    if (method === "open" && typeof args[0] === "string") args[0] = new URL(args[0], location.href).href;
    try {
      viewer[method](...args);
    } catch (e) {
      console.warn(`viewer.${method}: ${e}`);
    }
  };
  window.addEventListener("message", (e) => {
    if (e.source !== window.parent || e.origin !== parentOrigin || e.data?.ptnav !== "viewer-call") return;
    if (started) call(e.data);
    else queue.push(e.data);
  });
  // Keys pressed while the 3D view has the focus go to the control page too (Space: e-stop; Esc,
  // the tool keys, Ctrl+Z): the page's shortcuts work wherever the operator clicked last.
  for (const type of ["keydown", "keyup"]) {
    window.addEventListener(type, (e) => {
      tell({ ptnav: "viewer-key", type, key: e.key, code: e.code, repeat: e.repeat, ctrlKey: e.ctrlKey,
             shiftKey: e.shiftKey, altKey: e.altKey, metaKey: e.metaKey });
    }, true);
  }
  for (const name of EVENTS) {
    viewer.on(name, (event) => tell({ ptnav: "viewer-event", name, event: event === undefined ? null : JSON.parse(JSON.stringify(event)) }));
  }
  try {
    await viewer.start(null, document.getElementById("viewer"), {
      render_backend: params.get("backend") || undefined, hide_welcome_screen: true, width: "100%", height: "100%",
    });
    started = true;
    while (queue.length) call(queue.shift());
    tell({ ptnav: "viewer-started", ...glRenderer() });
  } catch (e) {
    tell({ ptnav: "viewer-failed", error: String(e) });
  }
}
