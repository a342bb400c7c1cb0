"""Tests of the static book's browser explorers (:mod:`dualarm.views.browser_explorers`): the page's
script, run in node, builds from slider values the kernel input that Python builds for the same
values (:func:`dualarm.views.sliders.scenario_from_values` / ``reaching_scenario``, then
:func:`dualarm.views.browser_kernel.kernel_input`) and the same t_max (26), and draws from the
browser kernel's rows the curves :func:`dualarm.views.live_dashboard.dashboard_curves` draws
from the Python run."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from dataclasses import replace

import numpy as np
import pytest

import dualarm
from dualarm.sim.loop import start_run
from dualarm.sim.result import result_from_rows
from dualarm.studies.bounds import reaching_time_bound
from dualarm.views import browser_explorers as be
from dualarm.views.browser_kernel import BOUNDS_MODULE, KERNEL_MODULE, kernel_input
from dualarm.views.live_dashboard import dashboard_curves
from dualarm.views.sliders import (
    REACHING_SLIDERS,
    SLIDERS,
    reaching_horizon,
    reaching_scenario,
    scenario_from_values,
)

pytestmark = pytest.mark.skipif(shutil.which("node") is None, reason="needs node")

_SCRIPT = """
import { simulate } from %s;
import { reachingInertia } from %s;
const S = new Function(%s + "\\nreturn { dualarmSliderValue, dualarmGainInput, " +
  "dualarmReachingInput, dualarmDashboardCurves, dualarmRunFigures, dualarmReachingCurves };")();
let data = '';
process.stdin.on('data', (c) => (data += c));
process.stdin.on('end', () => {
  const { D, cases, run } = JSON.parse(data);
  const out = cases.map((pos) => {
    const v = Object.assign({}, D.start);
    for (const s of D.sliders) {
      if (pos[s.key] !== undefined) v[s.key] = S.dualarmSliderValue(s, pos[s.key]);
    }
    // the gain explorer's inertia figures as the page's worker computes them (js/bounds.mjs)
    const inertia = D.kind === "gain" ? reachingInertia({ inp: S.dualarmGainInput(D, v).input,
      dx: v.dx, dtheta: v.dtheta, n: D.pathSamples }) : null;
    const built = D.kind === "gain" ? S.dualarmGainInput(D, v, inertia)
      : S.dualarmReachingInput(D, v);
    if (!run) return { v, input: built.input, tMax: built.tMax };
    const r = simulate(built.input);
    const c = S.dualarmDashboardCurves(D, r, built.input.ctrl.Delta);
    const f = S.dualarmRunFigures(D, r, built.input);
    const ratio = D.kind === "reaching"
      ? S.dualarmReachingCurves(D, r, built, f.tReach).ratio : null;
    return { v, input: built.input, tMax: built.tMax, curves: c, status: r.status, rows: r.rows,
             tReach: Number.isFinite(f.tReach) ? f.tReach : null, ratio };
  });
  process.stdout.write(JSON.stringify(out));
});
"""


def _node(data: dict, cases: list[dict], run: bool = False) -> list[dict]:
    script = _SCRIPT % (json.dumps(KERNEL_MODULE.as_uri()), json.dumps(BOUNDS_MODULE.as_uri()),
                        json.dumps(be.EXPLORER_SCRIPT.read_text()))  # fmt: skip
    proc = subprocess.run(["node", "--input-type=module", "-e", script],
                          input=json.dumps({"D": data, "cases": cases, "run": run}),
                          capture_output=True, text=True, timeout=300)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def _random_positions(specs: dict, rng, n: int) -> list[dict]:
    """``n`` sets of slider stops, each slider at a random stop (the first set: the start)."""
    stops = {k: be.slider_positions(s) for k, s in specs.items()}
    return [{}] + [{k: float(rng.choice(p)) for k, p in stops.items()} for _ in range(n - 1)]


def _same_input(js: dict, py: dict, where: str) -> None:
    assert js.keys() == py.keys(), where
    for key, want in py.items():
        if isinstance(want, dict):
            _same_input(js[key], want, f"{where}.{key}")
        else:
            got = js[key]
            assert np.allclose(got, want, rtol=1e-15, atol=0.0), (f"{where}.{key}", got, want)


@pytest.fixture(scope="module")
def gain():
    return be.gain_data()


def test_gain_input_equals_python_at_random_slider_values(gain):
    """40 random sets of the eleven sliders' stops (each within its limits: h, the initial
    errors and t_final too, which change n and z(0)), the same at the start's initial error, and
    the start values: the kernel input the page builds equals Python's for the same values, and
    so does t_max (26), its inertia figures computed by the page's worker (js/bounds.mjs) at
    every initial error, and taken from Python's at the start's."""
    rng = np.random.default_rng(8)
    cases = _random_positions(SLIDERS, rng, 21)
    cases += [{**c, "dx": 0.0, "dtheta": 0.0} for c in cases[1:]]  # the start's initial error
    got = _node(gain, cases)
    ns, errors = set(), set()
    for case, js in zip(cases, got, strict=True):
        values = js["v"]
        scenario = scenario_from_values({k: v for k, v in values.items() if k != "t_final"})
        py = json.loads(json.dumps(kernel_input(scenario, values["t_final"])))
        _same_input(js["input"], py, str(case))
        t_max = reaching_time_bound(scenario).t_max
        assert math.isclose(js["tMax"], t_max, rel_tol=1e-9, abs_tol=1e-12), (case, t_max)
        ns.add(py["n"])
        errors.add((values["dx"], values["dtheta"]))
    assert len(ns) > 5 and len(errors) > 15  # the runs differ in length and in initial error


def test_page_inertia_figures_equal_pythons_at_the_start(gain):
    """The worker's inertia figures at the start's initial error equal the ones Python embeds
    for it (the page uses the embedded ones there)."""
    script = (
        f"import {{ reachingInertia }} from {json.dumps(BOUNDS_MODULE.as_uri())};\n"
        "let d = ''; process.stdin.on('data', (c) => (d += c));\n"
        "process.stdin.on('end', () => process.stdout.write(JSON.stringify("
        "reachingInertia(JSON.parse(d)))));"
    )
    start = gain["start"]
    inp = {"inp": gain["base"], "dx": start["dx"], "dtheta": start["dtheta"],
           "n": gain["pathSamples"]}  # fmt: skip
    proc = subprocess.run(["node", "--input-type=module", "-e", script], input=json.dumps(inp),
                          capture_output=True, text=True, timeout=120)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    js = json.loads(proc.stdout)
    want = [*gain["inertia"]["startH"], gain["kHi"]]
    got = [js["H44"], js["H45"], js["H55"], js["kHi"]]
    assert np.allclose(got, want, rtol=1e-12, atol=0.0), (got, want)


def test_reaching_input_equals_python_at_random_slider_values():
    """The same for the reaching explorer's three sliders: its input (with the horizon
    reaching_horizon(t_max), so n) and t_max equal Python's."""
    data = be.reaching_data()
    rng = np.random.default_rng(7)
    cases = _random_positions(REACHING_SLIDERS, rng, 16)
    for case, js in zip(cases, _node(data, cases), strict=True):
        scenario = reaching_scenario(js["v"])
        bound = reaching_time_bound(scenario, "path")
        py = json.loads(json.dumps(kernel_input(scenario, reaching_horizon(bound.t_max))))
        _same_input(js["input"], py, str(case))
        assert math.isclose(js["tMax"], bound.t_max, rel_tol=1e-9), case


def test_page_curves_equal_the_live_dashboards(gain):
    """The paper's 8 s run, one with h = 5 ms and an initial error, and one whose force loop
    diverges: the curves the page computes from the browser kernel's rows equal
    dashboard_curves of the Python run (float32, to 1e-6 of each curve's peak), with the same
    stop code, the same samples and the same reaching time."""
    cases = [{}, {"Ts": 0.005, "dx": 0.05, "dtheta": -0.1, "t_final": 2.0},
             {"Kf": -1.0, "t_final": 1.0}]  # fmt: skip
    for case, js in zip(cases, _node(gain, cases, run=True), strict=True):
        values = js["v"]
        scenario = scenario_from_values({k: v for k, v in values.items() if k != "t_final"})
        run = start_run(scenario, values["t_final"])
        run.run()
        res = result_from_rows(run.out, int(run.rows), int(run.status), run.n, scenario, True)
        assert (js["status"], js["rows"]) == (int(run.status), int(run.rows)), case
        py = dashboard_curves(res)
        keys = ["t", *gain["curves"]]
        got = np.array([js["curves"][k] for k in keys], dtype=float)
        assert got.shape == py.shape, case
        peak = np.maximum(np.abs(py).max(axis=1, keepdims=True), 1e-30)
        assert np.all(np.abs(got - py) <= 1e-6 * peak), case
        t_reach = res.reaching_time()
        assert (js["tReach"] is None) == (not math.isfinite(t_reach)), case
        if js["tReach"] is not None:
            assert js["tReach"] == t_reach, case
    assert js["status"] != 0  # the last case diverges


def test_reaching_figure_equals_python():
    """Three settings of the reaching explorer: the page's entry time and largest ||s|| over
    the envelope (28) (over the reaching phase) equal those of
    :func:`dualarm.views.reaching_explorer.reaching_update`."""
    from dualarm.views.reaching_explorer import reaching_update

    data = be.reaching_data()
    cases = [{}, {"R_scale": 0.3, "eps": 1.0}, {"eps": -1.0, "Delta_scale": 0.5}]
    for case, js in zip(cases, _node(data, cases, run=True), strict=True):
        py = reaching_update({k: js["v"][k] for k in REACHING_SLIDERS}, draw=False)
        assert js["tReach"] == py.t_reach, case
        assert math.isclose(js["ratio"], py.envelope_ratio, rel_tol=1e-9), case


def test_data_refuses_what_is_not_a_scenario():
    with pytest.raises(TypeError, match="base_scenario"):
        be.gain_data({"Ts": 1e-3})
    with pytest.raises(TypeError, match="base_scenario"):
        be.reaching_data(replace)


def test_cell_object_shows_the_twin_as_html():
    """What a chapter cell displays: an IPython HTML object whose HTML is the twin."""
    from IPython.core.formatters import DisplayFormatter

    out = be.browser_reaching_explorer()
    html_text = DisplayFormatter().format(out)[0].get("text/html")
    assert isinstance(html_text, str) and html_text.startswith('<div class="dualarm-browser-')
    assert out.explorer_data["kind"] == "reaching"


def test_twin_html_is_hidden_until_its_script_runs(gain):
    """The fragment starts hidden (in JupyterLab the kernel's explorer is shown), has a slider
    per key and the reset button, and carries the worker once."""
    page = be.explorer_html(gain)
    assert page.startswith('<div class="dualarm-browser-explorer"')
    assert " hidden>" in page.split("<style>")[0]
    assert page.count('<input type="range"') == len(SLIDERS)
    assert page.count('class="dbe-reset"') == 1
    assert page.count('class="dualarm-kernels"') == 1
    assert dualarm.paper_scenario().Ts == gain["base"]["Ts"]
