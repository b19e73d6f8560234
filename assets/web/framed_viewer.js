// The control page's 3D view in a frame of its own process (viewer_frame.html): FramedViewer
// offers the part of Rerun's WebViewer API that our pages use (on, start, open,
// override_panel_state, set_active_recording_id, set_active_timeline) and forwards it to the
// frame with postMessage; the frame's viewer events come back to on() handlers.
//
// Why a frame: the viewer renders on the main thread of whatever page holds it. On a machine
// without a GPU (WebGL emulated in software) that thread was busy for 160-280 ms at a time, so an
// e-stop press waited that long for its handler. Chromium puts a frame of another *site* in
// another renderer process; 127.0.0.1 and localhost are different sites, so the page served at one
// name loads its frame from the other (or from ?viewer_origin=ORIGIN, e.g. the robot computer's
// name when the page is opened by its IP address). When neither name applies the frame stays on
// the page's own origin (same process; `crossSite` tells).
const otherName = { "127.0.0.1": "localhost", localhost: "127.0.0.1", "[::1]": "127.0.0.1" };

// The origin the frame is loaded from.
export function viewerOrigin(loc = window.location) {
  const override = new URLSearchParams(loc.search).get("viewer_origin");
  if (override) return new URL(override).origin;
  const other = otherName[loc.hostname];
  return other ? `${loc.protocol}//${other}${loc.port ? `:${loc.port}` : ""}` : loc.origin;
}

export class FramedViewer {
  constructor() {
    this.handlers = new Map();  // event name -> [callback]
    this.origin = viewerOrigin();
    this.crossSite = this.origin !== window.location.origin;
    this.frame = null;
    this.ready = false;
    this.queue = [];
    this.renderer = "";     // WebGL's renderer string in the frame (after start)
    this.software = false;  // no GPU: the frame's WebGL is a software rasteriser
  }
  on(name, callback) {
    if (!this.handlers.has(name)) this.handlers.set(name, []);
    this.handlers.get(name).push(callback);
  }
  // Puts the frame into `container`; resolves when the viewer in it has started (rejects when it
  // failed to). `options.render_backend` is passed on; the frame fills the container.
  start(_src, container, options = {}) {
    const frame = document.createElement("iframe");
    const q = new URLSearchParams({ parent: window.location.origin });
    if (options.render_backend) q.set("backend", options.render_backend);
    frame.src = `${this.origin}/viewer_frame.html?${q}`;
    frame.title = "3D view";
    frame.style.cssText = "border:0;width:100%;height:100%;display:block";
    this.frame = frame;
    return new Promise((resolve, reject) => {
      window.addEventListener("message", (e) => {
        if (e.source !== frame.contentWindow || e.origin !== this.origin) return;
        const m = e.data || {};
        if (m.ptnav === "viewer-event") for (const cb of this.handlers.get(m.name) || []) cb(m.event);
        else if (m.ptnav === "viewer-key" && (m.type === "keydown" || m.type === "keyup")) {
          // the page's own key handlers (on window) see the key as if pressed here
          const { type, ...init } = m;
          delete init.ptnav;
          window.dispatchEvent(new KeyboardEvent(type, { ...init, bubbles: true, cancelable: true }));
        }
        else if (m.ptnav === "viewer-started") {
          this.ready = true;
          this.renderer = m.renderer || "";
          this.software = !!m.software;
          while (this.queue.length) frame.contentWindow.postMessage(this.queue.shift(), this.origin);
          resolve();
        } else if (m.ptnav === "viewer-failed") reject(new Error(m.error));
      });
      container.append(frame);
    });
  }
  call(method, ...args) {
    const msg = { ptnav: "viewer-call", method, args };
    if (this.ready) this.frame.contentWindow.postMessage(msg, this.origin);
    else this.queue.push(msg);
  }
  open(url, options) { this.call("open", url, options); }
  override_panel_state(panel, state) { this.call("override_panel_state", panel, state); }
  set_active_recording_id(id) { this.call("set_active_recording_id", id); }
  set_active_timeline(id, timeline) { this.call("set_active_timeline", id, timeline); }
  // Caps the view's frame rate (0: no cap); not a WebViewer call (the frame spaces its frames).
  set_max_fps(fps) {
    if (fps === this.maxFps) return;
    this.maxFps = fps;
    this.call("set_max_fps", fps);
  }
}
