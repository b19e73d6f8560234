// The Rerun web viewer inside the control page's 3D-view frame (viewer_frame.html, opened by
// framed_viewer.js). The control page loads this frame from another site of the same server
// (127.0.0.1 vs localhost), so Chromium runs it in its own renderer process: the viewer's
// rendering (WebAssembly and WebGL, heavy when the GPU is emulated in software) no longer holds
// up the control page's main thread, where the e-stop's input events are handled.
// Protocol (window.postMessage, both ways checked against the other side's origin):
//   page → frame  {ptnav: "viewer-call", method, args}   one WebViewer call (see ALLOWED)
//   frame → page  {ptnav: "viewer-event", name, event}   one WebViewer event, JSON-cloned
//                 {ptnav: "viewer-started"} / {ptnav: "viewer-failed", error}
// Query: ?parent=ORIGIN (the control page's origin; required), ?backend=webgl|webgpu.
import { WebViewer } from "./node_modules/@rerun-io/web-viewer/index.js";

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
  for (const name of EVENTS) {
    viewer.on(name, (event) => tell({ ptnav: "viewer-event", name, event: event === undefined ? null : JSON.parse(JSON.stringify(event)) }));
  }
  try {
    await viewer.start(null, document.getElementById("viewer"), {
      render_backend: params.get("backend") || undefined, hide_welcome_screen: true, width: "100%", height: "100%",
    });
    started = true;
    while (queue.length) call(queue.shift());
    tell({ ptnav: "viewer-started" });
  } catch (e) {
    tell({ ptnav: "viewer-failed", error: String(e) });
  }
}
