// The static book's live explorers (dualarm.views.browser_explorers inlines this after uPlot,
// dashboard.js and the browser kernels' worker script). dualarmBrowserExplorer(root) reads the
// JSON data inside root: the kernel input of the base scenario, built in Python, and what each
// slider changes in it. A slider's release builds the kernel input of the values chosen
// (dualarmGainInput / dualarmReachingInput), runs it in the page's Web Worker
// (window.dualarmKernels, one run in flight: a newer release supersedes it), computes the
// dashboard's curves from the rows (dualarmDashboardCurves, min-max decimated as
// dualarm.views.live_dashboard.dashboard_curves does) and swaps them into the same uPlot panels
// as the JupyterLab explorer's (dualarmDashboard of dashboard.js). The functions above
// dualarmBrowserExplorer are plain (no page) and tested in node against Python.

// The value of a slider at position pos (the exponent of 10 on a log slider).
function dualarmSliderValue(spec, pos) {
  "use strict";
  return spec.scale === "log" ? Math.pow(10, pos) : pos;
}

// Samples t_k = k Ts up to tFinal (dualarm.sim.result.sample_count).
function dualarmSampleCount(tFinal, Ts) {
  "use strict";
  return Math.round(tFinal / Ts) + 1;
}

// t_max of (26), (2 / c3) ln(1 + (c3 / c4) sqrt(V0)), with c3 = 2 lambda_min(R) / k_r'' and
// c4 = eps sqrt(2 / k_r'') (dualarm.studies.bounds.reaching_time_bound).
function dualarmTmax(lamR, eps, kHi, V0) {
  "use strict";
  const c3 = (2.0 * lamR) / kHi;
  const c4 = eps * Math.sqrt(2.0 / kHi);
  return (2.0 / c3) * Math.log1p((c3 / c4) * Math.sqrt(V0));
}

// The kernel input of the gain explorer's slider values v (dualarm.views.sliders
// .scenario_from_values, then browser_kernel.kernel_input), and t_max (26) of its initial error.
function dualarmGainInput(D, v) {
  "use strict";
  const inp = JSON.parse(JSON.stringify(D.base));
  inp.Ts = v.Ts;
  inp.n = dualarmSampleCount(v.t_final, v.Ts);
  inp.z0[0] = D.rpD[0] + v.dx;
  inp.z0[1] = D.rpD[1] + v.dtheta;
  const c = inp.ctrl;
  const r = [v.R_f, v.R_f, v.R_f, v.R_f, v.R_p, v.R_p];
  c.R = new Array(36).fill(0.0);
  for (let i = 0; i < 6; i++) c.R[7 * i] = r[i];
  c.eps = v.eps;
  c.Delta = D.Delta0.map((d, i) => d * (i < 4 ? v.Delta_f_scale : v.Delta_p_scale));
  c.Kf = [v.Kf, v.Kf, v.Kf, v.Kf];
  c.Kp = [v.Kp, v.Kp];
  // V0 = s(0)' H(q0) s(0) / 2: only s_p(0) is non-zero, so only H's motion block (computed in
  // Python for the start's initial error)
  const sp = [0, 1].map((i) => (0.0 - D.rpDDot[i]) + v.Kp * (inp.z0[i] - D.rpD[i]));
  const h = dualarmInertiaAt(D, v.dx, v.dtheta);
  const w4 = sp[0] * h[0] + sp[1] * h[1];
  const w5 = sp[0] * h[1] + sp[1] * h[2];
  const V0 = 0.5 * (w4 * sp[0] + w5 * sp[1]);
  const lam = Math.min(v.R_f, v.R_p);
  return { input: inp, tMax: V0 === 0 ? 0.0 : dualarmTmax(lam, v.eps, h[3], V0) };
}

// [H_44, H_45, H_55] of H(q(0)) and k_r'' of (26) at the initial error (dx, dtheta): computed
// in Python for the start's initial error, NaN for another one.
function dualarmInertiaAt(D, dx, dth) {
  "use strict";
  const T = D.inertia;
  if (dx === T.start[0] && dth === T.start[1]) return T.startH.concat([D.kHi]);
  return [NaN, NaN, NaN, NaN];
}

// The kernel input of the reaching explorer's slider values v (dualarm.views.sliders
// .reaching_scenario, run for reaching_horizon(t_max)), and its t_max (26).
function dualarmReachingInput(D, v) {
  "use strict";
  const inp = JSON.parse(JSON.stringify(D.base));
  const c = inp.ctrl;
  c.R = D.R0.map((r) => r * v.R_scale);
  c.eps = v.eps;
  c.Delta = D.Delta0.map((d) => d * v.Delta_scale);
  const lamR = D.lamR0 * v.R_scale;
  const tMax = D.V0 === 0 ? 0.0 : dualarmTmax(lamR, v.eps, D.kHi, D.V0);
  const horizon = Number.isFinite(tMax) ? Math.min(Math.max(1.1 * tMax, D.tMin), D.tCap) : D.tCap;
  inp.n = dualarmSampleCount(horizon, inp.Ts);
  return { input: inp, tMax, lamR, c3: (2.0 * lamR) / D.kHi, c4: v.eps * Math.sqrt(2.0 / D.kHi) };
}

// The envelope (28) of ||s(t)||, corrected (k = k_r') or as printed (k = k_r''), clipped at 0
// (dualarm.studies.bounds.reaching_envelope).
function dualarmEnvelope(t, c3, c4, V0, k) {
  "use strict";
  const r = c4 / c3;
  return Math.max(Math.sqrt(2.0 / k) * ((Math.sqrt(V0) + r) * Math.exp(-0.5 * c3 * t) - r), 0.0);
}

// The reaching explorer's figure: ||s(t)|| at every sample, the envelopes (28), and the largest
// ||s|| / envelope (corrected) over the reaching phase (NaN when there is none).
function dualarmReachingCurves(D, run, built, tReach) {
  "use strict";
  const L = D.layout, W = run.width, N = run.rows, out = run.out;
  const t = [], norm = [], env = [], envp = [];
  let ratio = -Infinity, positive = true;
  const end = Number.isFinite(tReach) ? tReach : out[(N - 1) * W + L.t];
  for (let k = 0; k < N; k++) {
    const tk = out[k * W + L.t];
    let ss = 0;
    for (let i = 0; i < 6; i++) ss += out[k * W + L.s + i] ** 2;
    const e = dualarmEnvelope(tk, built.c3, built.c4, D.V0, D.kLo);
    const ep = dualarmEnvelope(tk, built.c3, built.c4, D.V0, D.kHi);
    t.push(tk);
    norm.push(Math.sqrt(ss));
    env.push(e > 0 ? e : null);
    envp.push(ep > 0 ? ep : null);
    if (tk <= end) {
      if (!(e > 0)) positive = false;
      ratio = Math.max(ratio, Math.sqrt(ss) / e);
    }
  }
  return { t, norm, env, envp, ratio: built.tMax > 0 && positive ? ratio : NaN };
}

// The dashboard's curves of a run's rows (kernel.mjs simulate's {out, rows, width}): the time
// and each curve of D.curves (dualarm.views.charts.RUN_CURVES) min-max decimated to at most
// D.buckets buckets, buckets with no sample left out; f32 as the kernel's dashboard sends them.
function dualarmDashboardCurves(D, run, Delta) {
  "use strict";
  const L = D.layout, W = run.width, N = run.rows, out = run.out;
  // each curve as [column, column subtracted from it (-1: none), factor, divisor]
  const how = { e_x: [L.p, L.p_des, 1e3, 1], e_th: [L.p + 2, L.p_des + 2, 1e3, 1],
    f_int_x: [L.f, -1, 1, 1], f_int_y: [L.f + 1, -1, 1, 1], m_int_z: [L.f + 2, -1, 1, 1],
    f_n: [L.f + 3, -1, 1, 1], f_nd: [L.f_des + 3, -1, 1, 1] };
  for (let i = 0; i < 6; i++) how["s" + (i + 1)] = [L.s + i, -1, 1, Delta[i]];
  for (let i = 0; i < 6; i++) {
    how["tau" + (1 + Math.floor(i / 3)) + (1 + (i % 3))] = [L.tau + i, -1, 1, 1];
  }
  const t = (k) => out[k * W + L.t];
  const nb = Math.min(D.buckets, Math.max(1, Math.floor(N / 2)));
  const t0 = t(0), t1 = t(N - 1), step = (t1 - t0) / nb;
  const edges = new Float64Array(nb + 1);
  for (let b = 0; b <= nb; b++) edges[b] = b * step + t0;
  edges[nb] = t1;
  const idx = new Int32Array(nb + 1); // numpy's searchsorted: left, and right for the last edge
  let k = 0;
  for (let b = 0; b <= nb; b++) {
    while (k < N && (b < nb ? t(k) < edges[b] : t(k) <= edges[b])) k++;
    idx[b] = k;
  }
  const keep = [];
  for (let b = 0; b < nb; b++) if (idx[b + 1] > idx[b]) keep.push(b);
  const f32 = Math.fround;
  const res = { t: [] };
  for (const b of keep) res.t.push(f32(edges[b]), f32(0.5 * (edges[b] + edges[b + 1])));
  const v = new Float64Array(N); // one curve's samples, then its buckets' extremes
  for (const key of D.curves) {
    const [c, minus, factor, divisor] = how[key];
    for (let i = 0; i < N; i++) {
      const o = i * W;
      v[i] = minus >= 0 ? (out[o + c] - out[o + minus]) * factor : out[o + c] / divisor;
    }
    const y = new Array(2 * keep.length);
    let n = 0;
    for (const b of keep) {
      const lo = idx[b], hi = idx[b + 1];
      let imin = lo, imax = lo, vmin = v[lo], vmax = vmin;
      for (let i = lo + 1; i < hi; i++) {
        const x = v[i];
        if (x < vmin) { vmin = x; imin = i; }
        if (x > vmax) { vmax = x; imax = i; }
      }
      if (imin <= imax) { y[n++] = f32(vmin); y[n++] = f32(vmax); }
      else { y[n++] = f32(vmax); y[n++] = f32(vmin); }
    }
    res[key] = y;
  }
  return res;
}

// The run's figures for the status line: outcome, reaching time, errors.
function dualarmRunFigures(D, run, input) {
  "use strict";
  const L = D.layout, W = run.width, N = run.rows, out = run.out, Delta = input.ctrl.Delta;
  const ok = run.status === D.completed;
  let tReach = Infinity;
  for (let k = 0; k < N && tReach === Infinity; k++) {
    let inside = true;
    for (let i = 0; i < 6; i++) if (!(Math.abs(out[k * W + L.s + i]) <= Delta[i])) inside = false;
    if (inside) tReach = out[k * W + L.t];
  }
  const half = Math.floor(N / 2);
  const peak = (fn, from) => {
    let m = 0;
    for (let k = from; k < N; k++) m = Math.max(m, Math.abs(fn(k)));
    return m;
  };
  const ex = (k) => out[k * W + L.p] - out[k * W + L.p_des];
  const eth = (k) => out[k * W + L.p + 2] - out[k * W + L.p_des + 2];
  const efn = (k) => out[k * W + L.f + 3] - out[k * W + L.f_des + 3];
  const tStop = N < input.n ? N * input.Ts : (input.n - 1) * input.Ts;
  return {
    ok, tReach, exLate: ok ? peak(ex, half) : NaN, ethLate: ok ? peak(eth, half) : NaN,
    fn: N ? peak(efn, 0) : NaN, fnLate: ok ? peak(efn, half) : NaN,
    outcome: ok ? "completed" : "DIVERGED: stopped at t = " + tStop.toFixed(4) + " s: " +
      D.stops[String(run.status)],
  };
}

// A number as Python's format(value, fmt) prints it, for fmt ".Ng" or ".Nf" (trailing zeros
// after the point dropped, as dualarm.views.sliders.SliderSpec.number does).
function dualarmNumber(value, fmt) {
  "use strict";
  const p = Number(fmt.slice(1, -1));
  if (fmt.endsWith("f")) return String(Number(value.toFixed(p)));
  return String(Number(value.toPrecision(p)));
}

// Which slider values are the paper's (dualarm.views.sliders.values_note).
function dualarmValuesNote(D, v) {
  "use strict";
  const same = [], changed = [], own = [];
  const show = (s, x) => {
    const unit = s.unit ? " " + s.unit : "";
    const sign = s.symbol.endsWith("×") ? " × " : " = ";
    return s.symbol.replace(/ ×$/, "") + sign + dualarmNumber(x, s.fmt) + unit;
  };
  for (const s of D.sliders) {
    const x = v[s.key];
    if (s.paper === null) own.push(show(s, x));
    else if (Math.abs(x - s.paper) <= Math.max(1e-9 * Math.abs(s.paper), 1e-12))
      same.push(s.symbol.replace(/ ×$/, ""));
    else changed.push(show(s, x) + " (paper: " + dualarmNumber(s.paper, s.fmt) + ")");
  }
  const parts = [];
  if (same.length) parts.push("the paper's " + same.join(", "));
  if (changed.length) parts.push("changed: " + changed.join(", "));
  if (own.length) parts.push("not in the paper: " + own.join(", "));
  return parts.join("; ");
}

function dualarmBrowserExplorer(root) {
  "use strict";
  if (!root || root.dataset.ready) return;
  root.dataset.ready = "1";
  // In JupyterLab (or the classic notebook) the kernel's explorer is the one shown.
  if (root.closest(".jp-OutputArea, .output_area, .jp-Cell")) return;
  const D = JSON.parse(root.querySelector("script.dbe-data").textContent);
  const cell = root.closest(".cell") || root.parentElement;
  if (cell) cell.classList.add("dualarm-in-browser");
  root.hidden = false;
  const status = root.querySelector(".dualarm-status");
  const title = root.querySelector(".dld-title");
  const board = dualarmDashboard(uPlot, root.querySelector(".dld-charts"), D.colors,
    { logSwitching: D.logSwitching, syncKey: root.id });
  const kernel = window.dualarmKernels.client("vsc");
  const marks = { tMax: null, tReach: null }; // the vertical lines of the reaching figure
  const sChart = D.kind === "reaching" ? reachingChart() : null;
  const values = Object.assign({}, D.start);
  const inputs = Array.from(root.querySelectorAll('input[type="range"]'));
  const spec = Object.fromEntries(D.sliders.map((s) => [s.key, s]));
  const fmt = (x, d) => (Number.isFinite(x) ? x.toFixed(d) : "–");
  const g3 = (x) => (Number.isFinite(x) ? String(Number(x.toPrecision(3))) : "–");
  let revision = 0;

  // The reaching figure of JupyterLab's explorer as a chart of the board (first of them).
  function reachingChart() {
    const palette = board.palette;
    const el = document.createElement("div");
    el.className = "dualarm-chart";
    el.setAttribute("role", "img");
    el.setAttribute("aria-label", "‖s(t)‖ against the envelope (28), with t_max (26) and the " +
      "time the run enters its boundary layer");
    const charts = root.querySelector(".dld-charts");
    charts.insertBefore(el, charts.firstChild);
    const vlines = (u) => dualarmTimeMarks(u, marks, palette());
    const series = [{ label: "t [s]" },
      { label: "‖s(t)‖ (simulated)", stroke: () => palette().actual, width: 1.2 },
      { label: "(28), corrected: √(2/k_r')", stroke: () => palette().bound, width: 1.2, dash: [6, 4] },
      { label: "(28) as printed: √(2/k_r'')", stroke: () => palette().cycle[1], width: 1.2,
        dash: [2, 3] }];
    return board.adopt(new uPlot({
      title: "‖s(t)‖ against the envelope (28) (dashed: t_max, green: reached)",
      width: board.width(), height: 190, scales: { x: { time: false }, y: { distr: 3 } },
      series, axes: dualarmAxes(palette, "t [s]", "‖s‖ [m/s]"), legend: { live: false },
      hooks: { draw: [vlines] },
    }, [[0, 1], [null, null], [null, null], [null, null]], el));
  }
  root.dualarmCharts = { board, reaching: sChart }; // what a test reads the drawn curves from

  function readout(inp) {
    const s = spec[inp.dataset.key], x = values[s.key];
    inp.nextElementSibling.textContent = dualarmNumber(x, s.fmt);
    inp.setAttribute("aria-valuetext", s.symbol.replace(/ ×$/, "") + " " + dualarmNumber(x, s.fmt));
  }
  function message(fig, tMax, v) {
    const reach = Number.isFinite(fig.tReach) ? fig.tReach.toFixed(3) + " s" : "not reached";
    const bound = Number.isFinite(tMax)
      ? "t_max (26) = " + fmt(tMax, 3) + " s" + (tMax === 0 ? " (s(0) = 0: no reaching phase)" : "")
      : "t_max (26) for this initial error is computed in JupyterLab, not in the page (its V0 " +
        "and k_r'' need the inertia at the new initial pose)";
    let text = dualarmValuesNote(D, v) + ": " + fig.outcome + "; " + bound +
      " (a bound for the ideal sgn law to reach s = 0); time to enter the layer |s_i| ≤ Δ_i " +
      reach + " (sat: not what (26) bounds, and that s stays there is observed, not proven)";
    if (fig.ok && D.kind === "gain")
      text += "; max |e_x| = " + g3(fig.exLate * 1e3) + " mm, max |e_θ| = " +
        g3(fig.ethLate * 1e3) + " mrad over the second half";
    if (D.kind === "reaching") {
      text += "; max ‖s‖ / envelope (28) = " + fmt(fig.ratio, 3) + " (the envelope is proven " +
        "for the ideal sgn law; for this sat run it is observed)";
      return text.replace(": ", " (λ_min(R) = " + String(Number(fig.lamR.toPrecision(4))) + "): ");
    }
    if (Number.isFinite(fig.fn)) text += "; max |f_n − f_nd| = " + g3(fig.fn) + " N over the run";
    if (fig.ok) text += ", " + g3(fig.fnLate) + " N over the second half";
    return text;
  }
  async function simulate() {
    const v = Object.assign({}, values);
    const t0 = performance.now();
    const built = D.kind === "gain" ? dualarmGainInput(D, v) : dualarmReachingInput(D, v);
    status.innerHTML = "<i>simulating in your browser…</i>";
    let run;
    try {
      run = await kernel.run(built.input);
    } catch (err) {
      status.textContent = "✗ failed: the browser kernel stopped: " + err.message;
      status.classList.add("dualarm-failed");
      return;
    }
    if (run === null) return; // a newer release took over
    const t1 = performance.now();
    const inp = built.input, Delta = inp.ctrl.Delta;
    const fig = dualarmRunFigures(D, run, inp);
    let t2 = t1;
    if (run.rows > 1) {
      const c = dualarmDashboardCurves(D, run, Delta);
      t2 = performance.now();
      c.band = (Delta[4] / inp.ctrl.Kp[0]) * 1e3;
      c.bandTh = (Delta[5] / inp.ctrl.Kp[1]) * 1e3;
      const tLog = D.logSwitching ? c.t.map((t) => Math.max(t, D.tLogMin)) : c.t;
      marks.tMax = Number.isFinite(built.tMax) ? built.tMax : null;
      marks.tReach = Number.isFinite(fig.tReach) ? fig.tReach : null;
      board.set(c.t, tLog, c, { tMax: marks.tMax, tReach: marks.tReach });
      if (sChart) {
        const r = dualarmReachingCurves(D, run, built, fig.tReach);
        fig.ratio = r.ratio;
        fig.lamR = built.lamR;
        sChart.setData([r.t, r.norm, r.env, r.envp]);
      }
    }
    const ok = fig.ok && (D.kind === "gain" || Number.isFinite(fig.tReach));
    status.classList.toggle("dualarm-failed", !ok);
    status.textContent = (ok ? "✓ ok: " : "✗ failed: ") + message(fig, built.tMax, v) +
      " (in your browser: " + (run.ms / 1000).toFixed(2) + " s)";
    title.textContent = D.title + ": " + (fig.ok ? "completed" : fig.outcome);
    root.setAttribute("aria-label", D.alt + ". " + status.textContent);
    root.dataset.revision = String(++revision);
    root.dataset.drawnAt = String(performance.now());
    root.dataset.runMs = String(run.ms);
    root.dataset.updateMs = String(performance.now() - t0);
    root.dataset.waitMs = String(t1 - t0); // to the worker's answer
    root.dataset.curvesMs = String(t2 - t1); // the figures and the decimated curves
    root.dataset.drawMs = String(performance.now() - t2); // the panels' setData and the status
    root.dataset.samples = String(run.rows);
    root.dataset.tMax = String(built.tMax);
    // uPlot draws a chart's new data in a microtask queued by setData: this one runs after them
    queueMicrotask(() => { root.dataset.paintedAt = String(performance.now()); });
  }
  for (const inp of inputs) {
    readout(inp);
    inp.addEventListener("input", () => {
      values[inp.dataset.key] = dualarmSliderValue(spec[inp.dataset.key], Number(inp.value));
      readout(inp);
    });
    inp.addEventListener("change", () => {
      values[inp.dataset.key] = dualarmSliderValue(spec[inp.dataset.key], Number(inp.value));
      readout(inp);
      simulate();
    });
  }
  root.querySelector(".dbe-reset").addEventListener("click", () => {
    Object.assign(values, D.start);
    for (const inp of inputs) {
      const s = spec[inp.dataset.key];
      inp.value = String(s.scale === "log" ? Math.log10(values[s.key]) : values[s.key]);
      readout(inp);
    }
    simulate();
  });
  simulate();
}
