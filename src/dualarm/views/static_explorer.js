// The static explorer's drawing script (dualarm.views.static_explorer inlines it after uPlot).
// dualarmStaticExplorer(root) reads the JSON data inside root, builds one uPlot chart per
// panel and, on every slider input, swaps the chosen run's curves in with setData (no new
// chart, no layout): a step redraws in a few milliseconds.
function dualarmStaticExplorer(root) {
  "use strict";
  if (!root || root.dataset.ready) return;
  root.dataset.ready = "1";
  const D = JSON.parse(root.querySelector("script.dse-data").textContent);
  const C = D.colors;
  const nR = D.R.length, nE = D.eps.length, nD = D.Delta.length;
  const S = {};
  D.series.forEach((k, i) => (S[k] = i));
  const M = D.t.length;
  const TMIN = Math.max(D.t[1] / 2, 1e-4); // first point of the log-time axis
  const tLog = D.t.map((t) => Math.max(t, TMIN));
  const cache = new Map();

  function decode(idx) {
    // A run's curves: int16 per point, one scale per curve, -32768 = no sample (null).
    if (cache.has(idx)) return cache.get(idx);
    const run = D.runs[idx];
    const bin = atob(run.data);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    const q = new Int16Array(bytes.buffer);
    const curves = run.scales.map((sc, c) => {
      const out = new Array(M);
      for (let i = 0; i < M; i++) {
        const v = q[c * M + i];
        out[i] = v === -32768 ? null : v * sc;
      }
      return out;
    });
    cache.set(idx, curves);
    return curves;
  }
  const idxOf = (i, j, k) => (i * nE + j) * nD + k;
  const constant = (v) => new Array(M).fill(v);
  const fmt = (v, d) => (v === null || v === undefined ? "–" : Number(v).toPrecision(d));

  // Vertical lines at t_max (26) and at the measured reaching time.
  let marks = { tMax: null, tReach: null };
  const vlines = {
    hooks: {
      draw: [
        (u) => {
          const ctx = u.ctx, top = u.bbox.top, h = u.bbox.height;
          const lines = [
            [marks.tMax, C.desired, [6, 4]],
            [marks.tReach, C.reach, []],
          ];
          ctx.save();
          ctx.lineWidth = 1.5 * devicePixelRatio;
          for (const [t, col, dash] of lines) {
            if (t === null || t < u.scales.x.min || t > u.scales.x.max) continue;
            const x = Math.round(u.valToPos(t, "x", true));
            ctx.strokeStyle = col;
            ctx.setLineDash(dash.map((d) => d * devicePixelRatio));
            ctx.beginPath();
            ctx.moveTo(x, top);
            ctx.lineTo(x, top + h);
            ctx.stroke();
          }
          ctx.restore();
        },
      ],
    },
  };

  const charts = root.querySelector(".dse-charts");
  const width = Math.max(280, Math.floor((root.clientWidth || 760) / 2) - 12);
  const line = (label, stroke, extra) => Object.assign({ label, stroke, width: 1.2 }, extra || {});
  const bandLine = (label) => ({ label, stroke: C.bound, width: 1, dash: [5, 4] });
  const sync = uPlot.sync(root.id);

  function chart(title, ylabel, series, opts) {
    const el = document.createElement("div");
    charts.appendChild(el);
    const o = Object.assign(
      {
        title,
        width,
        height: 190,
        scales: { x: { time: false } },
        series: [{ label: "t [s]" }, ...series],
        axes: [{ label: "t [s]", size: 34, labelSize: 16 }, { label: ylabel, size: 56, labelSize: 16 }],
        cursor: { sync: { key: sync.key } },
        legend: { live: false },
      },
      opts || {}
    );
    const empty = [D.t, ...series.map(() => constant(null))];
    return new uPlot(o, empty, el);
  }

  const cyc = C.cycle;
  const P = {
    ex: chart("Tracking error e_x with the precision band", "e_x [mm]", [
      line("e_x", C.actual),
      bandLine("+Δ_x/K_p,x"),
      bandLine("−Δ_x/K_p,x"),
    ]),
    eth: chart("Tracking error e_θ with the precision band", "e_θ [mrad]", [
      line("e_θ", C.actual),
      bandLine("+Δ_θ/K_p,θ"),
      bandLine("−Δ_θ/K_p,θ"),
    ]),
    fint: chart("Internal force", "f_int [N], m_int [N m]", [
      line("f_int,x", cyc[0]),
      line("f_int,y", cyc[1]),
      line("m_int,z", cyc[2]),
    ]),
    fn: chart("Contact force", "f_n [N]", [
      line("f_n", C.actual),
      line("f_nd", C.desired, { dash: [6, 4] }),
    ]),
    sf: chart(
      "Switching functions s_f,i / Δ_i, layer ±1",
      "s_f,i / Δ_i",
      [1, 2, 3, 4].map((i) => line("s_f," + i, cyc[i - 1])).concat([bandLine("+1"), bandLine("−1")]),
      { scales: { x: { time: false, distr: 3 } }, plugins: [vlines],
        axes: [{ label: "t [s], log scale (dashed: t_max, green: reached)", size: 34, labelSize: 16 },
               { label: "s_f,i / Δ_i", size: 56, labelSize: 16 }] }
    ),
    sp: chart(
      "Switching functions s_p,i / Δ_i, layer ±1",
      "s_p,i / Δ_i",
      [line("s_p,1", cyc[0]), line("s_p,2", cyc[1]), bandLine("+1"), bandLine("−1")],
      { scales: { x: { time: false, distr: 3 } }, plugins: [vlines],
        axes: [{ label: "t [s], log scale (dashed: t_max, green: reached)", size: 34, labelSize: 16 },
               { label: "s_p,i / Δ_i", size: 56, labelSize: 16 }] }
    ),
    tau1: chart("Torques of robot 1", "τ [N m]", [1, 2, 3].map((j) => line("τ_1" + j, cyc[j - 1]))),
    tau2: chart("Torques of robot 2", "τ [N m]", [1, 2, 3].map((j) => line("τ_2" + j, cyc[j - 1]))),
  };

  // Reaching time against t_max over the grid: x = t_max of each (R, ε) pair (sorted), one
  // point series per Δ, the chosen run ringed, and the line t_reach = t_max.
  const pairs = [];
  for (let i = 0; i < nR; i++) for (let j = 0; j < nE; j++) pairs.push([i, j]);
  pairs.sort((a, b) => D.runs[idxOf(a[0], a[1], 0)].tMax - D.runs[idxOf(b[0], b[1], 0)].tMax);
  const xs = pairs.map(([i, j]) => D.runs[idxOf(i, j, 0)].tMax);
  const dots = (label, col, size) => ({
    label, stroke: col, fill: col, width: 0, paths: () => null, points: { show: true, size },
  });
  const scatterSeries = D.Delta.map((d, k) => dots("Δ × " + d, cyc[k % cyc.length], 6));
  scatterSeries.push({ label: "this run", stroke: "#000", width: 0, paths: () => null,
    points: { show: true, size: 14, width: 2, fill: "rgba(0,0,0,0)" } });
  scatterSeries.push({ label: "t_reach = t_max", stroke: C.desired, width: 1, dash: [6, 4],
    points: { show: false } });
  const scatterEl = document.createElement("div");
  charts.appendChild(scatterEl);
  const scatter = new uPlot(
    {
      title: "Measured reaching time against t_max (26), all runs",
      width, height: 190,
      scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
      series: [{ label: "t_max [s]" }, ...scatterSeries],
      axes: [{ label: "t_max (26) [s]", size: 34, labelSize: 16 },
             { label: "reaching time [s]", size: 56, labelSize: 16 }],
      cursor: { drag: { x: false, y: false } },
      legend: { live: false },
    },
    [xs, ...scatterSeries.map(() => xs.map(() => null))],
    scatterEl
  );
  const scatterBase = D.Delta.map((_, k) =>
    pairs.map(([i, j]) => D.runs[idxOf(i, j, k)].tReach));

  const inputs = Array.from(root.querySelectorAll('input[type="range"]'));
  const status = root.querySelector(".dualarm-status");

  function update() {
    const v = {};
    for (const inp of inputs) {
      const key = inp.dataset.key, i = Number(inp.value);
      v[key] = i;
      const vals = key === "R" ? D.R : key === "eps" ? D.eps : D.Delta;
      inp.nextElementSibling.textContent = String(vals[i]);
    }
    const idx = idxOf(v.R, v.eps, v.Delta);
    const run = D.runs[idx];
    const c = decode(idx);
    marks = { tMax: run.tMax, tReach: run.tReach };
    P.ex.setData([D.t, c[S.e_x], constant(run.band), constant(-run.band)]);
    P.eth.setData([D.t, c[S.e_th], constant(run.bandTh), constant(-run.bandTh)]);
    P.fint.setData([D.t, c[S.f_int_x], c[S.f_int_y], c[S.m_int_z]]);
    P.fn.setData([D.t, c[S.f_n], D.fnd]);
    P.sf.setData([tLog, c[S.s1], c[S.s2], c[S.s3], c[S.s4], constant(1), constant(-1)]);
    P.sp.setData([tLog, c[S.s5], c[S.s6], constant(1), constant(-1)]);
    P.tau1.setData([D.t, c[S.tau11], c[S.tau12], c[S.tau13]]);
    P.tau2.setData([D.t, c[S.tau21], c[S.tau22], c[S.tau23]]);
    const pos = pairs.findIndex(([i, j]) => i === v.R && j === v.eps);
    const here = xs.map((_, p) => (p === pos ? run.tReach : null));
    scatter.setData([xs, ...scatterBase, here, xs]);
    const head = run.ok ? "completed" : "DIVERGED: " + run.msg;
    const reach = run.tReach === null ? "not reached" : fmt(run.tReach, 3) + " s";
    status.style.color = run.ok ? "#006400" : "#B22222";
    status.textContent =
      "R × " + D.R[v.R] + " (λ_min(R) = " + fmt(run.lamR, 4) + "), ε = " + D.eps[v.eps] +
      ", Δ × " + D.Delta[v.Delta] + ": " + head +
      "; for t ≥ 1 s max |e_x| = " + fmt(run.exMax, 3) + " mm (precision band Δ_x/K_p,x = " +
      fmt(run.band, 3) + " mm); max |f_n − f_nd| = " + fmt(run.fnMax, 3) + " N over the run, " +
      fmt(run.fnLate, 3) + " N for t ≥ 1 s; reaching time " + reach +
      ", t_max (26) = " + fmt(run.tMax, 3) + " s.";
  }
  for (const inp of inputs) inp.addEventListener("input", update);
  update();
}
