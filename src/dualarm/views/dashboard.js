// The run's panels drawn with uPlot, shared by the static explorer (static_explorer.js) and
// the live explorer's dashboard (live_dashboard.js): tracking errors with the precision band,
// internal and contact forces, the switching functions with the layer and the marks t_max (26)
// and "reached", the torques of both robots. dualarmDashboard builds the charts once;
// set(...) swaps a run's curves in with setData (no new chart, no new layout).
function dualarmDashboard(uPlot, charts, C, opts) {
  "use strict";
  const width = opts.width;
  const switchAxis = opts.logSwitching
    ? "t [s], log scale (dashed: t_max, green: reached)"
    : "t [s] (dashed: t_max, green: reached)";
  let marks = { tMax: null, tReach: null };
  let M = 0;
  const constant = (v) => new Array(M).fill(v);

  // Vertical lines at t_max (26) and at the measured reaching time.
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

  const line = (label, stroke, extra) => Object.assign({ label, stroke, width: 1.2 }, extra || {});
  const bandLine = (label) => ({ label, stroke: C.bound, width: 1, dash: [5, 4] });
  const sync = uPlot.sync(opts.syncKey);

  function chart(title, ylabel, series, extra) {
    const el = document.createElement("div");
    el.setAttribute("role", "img");
    el.setAttribute("aria-label", title + " against time (" + ylabel + ")");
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
      extra || {}
    );
    return new uPlot(o, [[0, 1], ...series.map(() => [null, null])], el);
  }
  const switching = (title, ylabel, series) =>
    chart(title, ylabel, series.concat([bandLine("+1"), bandLine("−1")]), {
      scales: { x: { time: false, distr: opts.logSwitching ? 3 : 1 } },
      plugins: [vlines],
      axes: [{ label: switchAxis, size: 34, labelSize: 16 }, { label: ylabel, size: 56, labelSize: 16 }],
    });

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
    sf: switching(
      "Switching functions s_f,i / Δ_i, layer ±1",
      "s_f,i / Δ_i",
      [1, 2, 3, 4].map((i) => line("s_f," + i, cyc[i - 1]))
    ),
    sp: switching("Switching functions s_p,i / Δ_i, layer ±1", "s_p,i / Δ_i", [
      line("s_p,1", cyc[0]),
      line("s_p,2", cyc[1]),
    ]),
    tau1: chart("Torques of robot 1", "τ [N m]", [1, 2, 3].map((j) => line("τ_1" + j, cyc[j - 1]))),
    tau2: chart("Torques of robot 2", "τ [N m]", [1, 2, 3].map((j) => line("τ_2" + j, cyc[j - 1]))),
  };

  // t: the samples' times; tSwitch: the switching panels' times (t, or t kept above 0 for a
  // log axis); c: the curves by name and the bands band, bandTh; m: {tMax, tReach} or nulls.
  function set(t, tSwitch, c, m) {
    M = t.length;
    marks = m;
    P.ex.setData([t, c.e_x, constant(c.band), constant(-c.band)]);
    P.eth.setData([t, c.e_th, constant(c.bandTh), constant(-c.bandTh)]);
    P.fint.setData([t, c.f_int_x, c.f_int_y, c.m_int_z]);
    P.fn.setData([t, c.f_n, c.f_nd]);
    P.sf.setData([tSwitch, c.s1, c.s2, c.s3, c.s4, constant(1), constant(-1)]);
    P.sp.setData([tSwitch, c.s5, c.s6, constant(1), constant(-1)]);
    P.tau1.setData([t, c.tau11, c.tau12, c.tau13]);
    P.tau2.setData([t, c.tau21, c.tau22, c.tau23]);
  }
  return { set, charts: P };
}
