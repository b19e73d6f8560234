// ptnav's viewer page: the Rerun 0.33 web viewer (npm @rerun-io/web-viewer), opening the
// recording the ptnav server offers at ./recording.rrd — a file (`ptnav view`) or the live
// stream of a running command (`--serve`), followed as it grows.
// Query parameters: ?url=OTHER.rrd to open another recording; ?backend=webgl|webgpu.
import { WebViewer } from "./node_modules/@rerun-io/web-viewer/index.js";

const params = new URLSearchParams(window.location.search);
const url = new URL(params.get("url") || "recording.rrd", window.location.href).href;
const backend = params.get("backend") || undefined;
const status = document.getElementById("status");

// Events are kept for tests and debugging: window.ptnavEvents.
window.ptnavEvents = [];
const viewer = new WebViewer();
window.ptnavViewer = viewer;
for (const name of ["ready", "recording_open", "selection_change", "timeline_change", "play", "pause"]) {
  viewer.on(name, (event) => {
    window.ptnavEvents.push({ name, event: event === undefined ? null : JSON.parse(JSON.stringify(event)) });
    if (name === "recording_open") status.textContent = "";
  });
}

try {
  await viewer.start(null, document.getElementById("viewer"), {
    render_backend: backend,
    hide_welcome_screen: true,
    width: "100%",
    height: "100%",
  });
  status.textContent = "waiting for the recording…";
  viewer.open(url, { follow_if_http: true });
} catch (e) {
  status.textContent = `the viewer failed to start: ${e}`;
  throw e;
}
