// The live explorer's dashboard: an anywidget module (dualarm.views.live_dashboard inlines
// uPlot and dashboard.js before it). The kernel sends a run as float32 curves (the binary
// trait "curves", one curve after the other) and their description (the trait "meta"); the
// browser draws them with uPlot and swaps each new run in with setData, so an update costs
// the simulation, not a new figure. A run in progress arrives slice by slice (meta.complete is
// false until its last slice): the time axis spans the whole run, and the curves grow.
function render({ model, el }) {
  const root = document.createElement("div");
  root.className = "dualarm-live-dashboard";
  const title = document.createElement("div");
  title.className = "dld-title";
  const charts = document.createElement("div");
  charts.className = "dld-charts";
  root.append(title, charts);
  el.appendChild(root);
  const C = model.get("meta").colors;
  const width = el.clientWidth || root.clientWidth || 900;
  const key = "dld-" + Math.random().toString(36).slice(2);
  const board = dualarmDashboard(uPlot, charts, C, { width, logSwitching: false, syncKey: key });

  function draw() {
    const t0 = performance.now();
    const m = model.get("meta");
    const dv = model.get("curves");
    if (!m.series || !dv || !dv.byteLength) return;
    const f = new Float32Array(dv.buffer, dv.byteOffset, dv.byteLength / 4);
    const n = m.n;
    const c = { band: m.band, bandTh: m.bandTh };
    m.series.forEach((name, k) => {
      const out = new Array(n);
      for (let i = 0; i < n; i++) {
        const v = f[k * n + i];
        out[i] = Number.isNaN(v) ? null : v;
      }
      c[name] = out;
    });
    const newRun = root.dataset.revision !== String(m.revision);
    board.set(c.t, c.t, c, { tMax: m.tMax, tReach: m.tReach });
    title.textContent = m.title;
    root.setAttribute("aria-label", m.alt);
    root.dataset.revision = String(m.revision);
    root.dataset.complete = String(m.complete !== false);
    // when the page got the message drawn last, and the draw's own time (ms, performance.now)
    root.dataset.received = String(received);
    root.dataset.drawMs = String(performance.now() - t0);
    // uPlot paints its canvases in microtasks that set() queued: these run after them. When
    // the first curves of this run were painted, when the frame that shows them ran its
    // callbacks (its own time stamp can be older than the paint), and when the complete run
    // was painted (performance.now, ms).
    if (newRun) {
      queueMicrotask(() => { root.dataset.firstDrawn = String(performance.now()); });
      requestAnimationFrame(() => { root.dataset.firstFrame = String(performance.now()); });
    }
    if (m.complete !== false) {
      queueMicrotask(() => { root.dataset.completeDrawn = String(performance.now()); });
    }
  }
  // The kernel sets curves and meta in one message; meta's change event comes after both. The
  // first message of a new run is drawn at once: a frame of a busy page can come long after.
  // A growing run then sends faster than a busy page redraws eight charts: draw the newest
  // message at the next frame, once, however many came in between.
  let frame = 0;
  let received = 0;
  function schedule() {
    received = performance.now();
    if (root.dataset.revision !== String(model.get("meta").revision)) {
      cancelAnimationFrame(frame);
      frame = 0;
      draw();
      return;
    }
    if (frame) return;
    frame = requestAnimationFrame(() => {
      frame = 0;
      draw();
    });
  }
  model.on("change:meta", schedule);
  draw();
  return () => model.off("change:meta", schedule);
}
export default { render };
