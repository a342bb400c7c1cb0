"""Tests of the browser kernel (src/dualarm/views/js/): its generated model terms are the symbolic
model's text and compute the Python model's numbers, and its loop, run in node and in headless
Chromium, equals :func:`dualarm.simulate` (the compiled loop) on a set of scenarios; the 1-D
warm-up's loop, run in node, equals :func:`dualarm.sliding1d.simulate_1d`."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from dataclasses import replace

import numpy as np
import pytest

import dualarm
from dualarm.checks import codegen
from dualarm.checks.kernel_model import javascript_kernels
from dualarm.control.controllers import CONTROLLERS
from dualarm.model import arm as arm_model
from dualarm.model import manifold_plant
from dualarm.model.generated import arm_terms, joint_terms, manifold_terms
from dualarm.sim.loop import start_run
from dualarm.sim.result import ROW_LAYOUT, STOP_COMPLETED, STOP_FORCE_LIMIT, result_from_rows
from dualarm.sliding1d import SlidingGains, Task1D, contact_case, free_motion_case, simulate_1d
from dualarm.views import browser_kernel as bk
from dualarm.views.sliders import SLIDERS, scenario_from_values
from tests.chromium import serve

needs_node = pytest.mark.skipif(shutil.which("node") is None, reason="needs node")

#: Relative tolerance on every signal, normalised by its peak over the run.
RTOL = 1e-9


def test_generated_module_is_current():
    """``python -m dualarm.checks.codegen`` would write exactly the committed model.mjs."""
    assert bk.MODEL_MODULE.read_text() == codegen.javascript_module(), (
        "src/dualarm/views/js/model.mjs is stale: run python -m dualarm.checks.codegen"
    )


def _node(script: str, payload) -> object:
    proc = subprocess.run(["node", "--input-type=module", "-e", script], input=json.dumps(payload),
                          capture_output=True, text=True, timeout=120)  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


#: The generated Python modules, where a kernel or a record type of the ES module is looked up.
GENERATED = (arm_terms, manifold_terms, joint_terms)


def _generated(name: str):
    return next((getattr(m, name) for m in GENERATED if hasattr(m, name)), None)


def _record_type(name: str):
    return _generated(name) or getattr(manifold_plant, name)


def _random_call(kernel, rng):
    """Random scalar and record arguments of ``kernel``: trig atoms of random joint angles,
    positive lengths and parameters (every square root and division stays defined)."""
    q = rng.uniform(-1.5, 1.5, 3) + np.array([0.0, 0.8, 0.0])
    angle = {"1": q[0], "12": q[0] + q[1], "123": q.sum(), "2": q[1], "3": q[2],
             "23": q[1] + q[2]}  # fmt: skip
    scalars = []
    for name in kernel.scalars:
        if name[0] in "cs" and name[1:] in angle:
            scalars.append(float((math.cos if name[0] == "c" else math.sin)(angle[name[1:]])))
        else:
            scalars.append(float(rng.uniform(0.2, 1.5)))
    records = []
    for _, rtype, fields in kernel.records:
        values = {f: float(rng.uniform(-1, 1)) for f in _record_type(rtype)._fields}
        for f in fields:
            values[f] = float(rng.uniform(0.3, 1.5)) * rng.choice([-1, 1])
        records.append(values)
    return q, scalars, records


_KERNEL_SCRIPT = """
import * as G from %s;
let data = '';
process.stdin.on('data', (c) => (data += c));
process.stdin.on('end', () => {
  const out = JSON.parse(data).map(({name, scalars, records, arrays}) => {
    const arrs = arrays.map((n) => new Float64Array(n));
    const r = G[name](...arrs, scalars, ...records);
    return arrs.length ? arrs.map((a) => Array.from(a)) : r;
  });
  process.stdout.write(JSON.stringify(out));
});
"""


@needs_node
def test_every_generated_kernel_computes_the_python_numbers():
    """Each kernel of model.mjs at 25 random states equals the Python generated kernel (the
    plant's terms) or, for the regressor and the joint points, the hand-written
    :func:`dualarm.model.arm.arm_regressor` and :func:`dualarm.model.arm.joint_positions`, to
    round-off."""
    rng = np.random.default_rng(28)
    cases, expected = [], []
    for kernel in javascript_kernels():
        for _ in range(25):
            q, scalars, records = _random_call(kernel, rng)
            shapes = [shape for _, shape in kernel.arrays]
            cases.append({"name": kernel.name, "scalars": dict(zip(kernel.scalars, scalars,
                                                                   strict=True)),
                          "records": records,
                          "arrays": [int(np.prod(s)) for s in shapes]})  # fmt: skip
            if kernel.name == "arm_regressor_terms":
                sc = dict(zip(kernel.scalars, scalars, strict=True))
                qd = np.array([sc["qd1"], sc["qd2"], sc["qd3"]])
                a = np.array([sc["a1"], sc["a2"], sc["a3"]])
                v = np.array([sc["v1"], sc["v2"], sc["v3"]])
                L = np.array([sc["L1"], sc["L2"], sc["L3"]])
                Y = arm_model.arm_regressor(q, qd, a, v, L, sc["g"])
                expected.append(("Y", Y.ravel()))
                continue
            if kernel.name == "arm_points_terms":  # the drawing's joint_positions
                sc = dict(zip(kernel.scalars, scalars, strict=True))
                qa = np.array([sc["q1"], sc["q2"], sc["q3"]])
                L = np.array([sc["L1"], sc["L2"], sc["L3"]])
                P = arm_model.joint_positions(qa, L)
                expected.append(("points", P[1:].ravel()))
                continue
            fn = _generated(kernel.name).py_func
            recs = [_record_type(t)(**r) for (_, t, _), r in zip(kernel.records, records,
                                                                  strict=True)]  # fmt: skip
            arrays = [np.zeros(s) for s in shapes]
            out = fn(*arrays, *scalars, *recs)
            if arrays:
                expected.append(("arrays", np.concatenate([a.ravel() for a in arrays])))
            else:
                expected.append((type(out)._fields, np.array(list(out))))
    got = _node(_KERNEL_SCRIPT % json.dumps(bk.MODEL_MODULE.as_uri()), cases)
    assert len(got) == len(expected)
    for case, js, (fields, py) in zip(cases, got, expected, strict=True):
        if fields == "arrays":
            mine = np.concatenate([np.asarray(a) for a in js])
        elif fields == "Y":
            mine = np.array([js[f"Y{i}{j}"] for i in (1, 2, 3) for j in range(1, 7)])
        elif fields == "points":
            mine = np.array([js[f"{p}_{c}"] for p in ("elbow", "wrist", "hand") for c in "xy"])
        else:
            mine = np.array([js[f] for f in fields])
        scale = max(1.0, np.abs(py).max())
        assert np.abs(mine - py).max() <= 1e-13 * scale, case["name"]


# ------------------------------------------------------------------------------------ the loop


def _slider_values(end: str) -> dict:
    """Every slider of the gain explorer at its lower (``"lo"``) or upper (``"hi"``) limit,
    but the initial error and t_final."""
    out = {}
    for name, spec in SLIDERS.items():
        if name in ("dx", "dtheta", "t_final"):
            continue
        v = spec.lo if end == "lo" else spec.hi
        out[name] = 10.0**v if spec.scale == "log" else v
    return out


def _scenarios():
    paper = dualarm.paper_scenario()
    sgn = replace(paper.gains, switching="sgn")
    return {
        "paper": (paper, 8.0),
        "initial error": (replace(paper, initial_error=(0.05, -0.1)), 1.0),
        "Ts 0.2 ms": (replace(paper, Ts=2e-4), 0.3),
        "Ts 2 ms": (replace(paper, Ts=2e-3), 2.0),
        "Ts 5 ms": (replace(paper, Ts=5e-3), 2.0),
        "substeps 3": (replace(paper, substeps=3), 0.5),
        "sliders at lower limits": (scenario_from_values(_slider_values("lo")), 1.0),
        "sliders at upper limits": (scenario_from_values(_slider_values("hi")), 1.0),
        "sgn (diverges at once)": (replace(paper, gains=sgn), 0.5),
        "nominal": (replace(paper, controller="nominal"), 1.0),
        "exact": (replace(paper, controller="exact"), 1.0),
        "hybrid": (replace(paper, controller="hybrid"), 1.0),
        "Ts 6 ms (the force loop diverges)": (replace(paper, Ts=6e-3), 0.5),
        "force limit of 60 N": (replace(paper, force_limit=60.0), 0.5),
    }  # fmt: skip


def _headline(result) -> tuple[str, str]:
    """max |e_x| (mm) and max |f_n - f_nd| (N) as the book prints them."""
    ex = 1e3 * np.abs(result.e_p[:, 0]).max()
    fn = np.abs(result.e_f[:, 3]).max()
    return f"{ex:.6f}", f"{fn:.6f}"


@pytest.fixture(scope="module")
def runs():
    """{name: (scenario, python rows, python status, node run)} over :func:`_scenarios`."""
    scenarios = _scenarios()
    node_runs = bk.run_in_node([bk.kernel_input(s, t) for s, t in scenarios.values()])
    out = {}
    for (name, (s, t)), nr in zip(scenarios.items(), node_runs, strict=True):
        run = start_run(s, t)
        run.run()
        out[name] = (s, run.out[: run.rows].copy(), int(run.status), nr)
    return out


#: Columns compared to RTOL (the constraint residual is round-off, compared absolutely).
_COMPARED = [name for name, _ in ROW_LAYOUT if name != "constraint_residual"]


def _largest_difference(py: np.ndarray, js: np.ndarray) -> float:
    worst = 0.0
    start = 0
    for name, width in ROW_LAYOUT:
        if name in _COMPARED:
            for c in range(start, start + width):
                peak = np.abs(py[:, c]).max()
                if peak > 0:
                    worst = max(worst, np.abs(js[:, c] - py[:, c]).max() / peak)
                else:
                    worst = max(worst, np.abs(js[:, c]).max())
        start += width
    return worst


@needs_node
def test_node_kernel_equals_the_python_kernel(runs):
    """Every scenario: the same samples, the same stop code (a diverging run stops at the same
    sample with the same cause), every signal within RTOL of its peak, the constraint residual at
    round-off in both, and the headline figures equal at their printed precision."""
    worst = {}
    for name, (s, py, status, nr) in runs.items():
        assert nr.status == status, name
        assert nr.rows.shape == py.shape, name
        worst[name] = _largest_difference(py, nr.rows)
        assert worst[name] <= RTOL, (name, worst[name])
        assert np.abs(nr.rows[:, -1]).max() < 1e-12, name
        py_res = result_from_rows(py, len(py), status, len(py), s, copy=True)
        assert _headline(nr.result(s)) == _headline(py_res), name
    print("largest relative difference per scenario:",
          {k: f"{v:.1e}" for k, v in worst.items()})  # fmt: skip


@needs_node
def test_the_scenarios_cover_completed_and_diverged_runs(runs):
    """At least ten scenarios, the paper's completes, and one diverges after a stretch of samples
    (so that the stop rule is compared where the two kernels have had time to drift apart)."""
    statuses = {name: r[2] for name, r in runs.items()}
    assert len(statuses) >= 10
    assert statuses["paper"] == STOP_COMPLETED
    _, py, status, _ = runs["Ts 6 ms (the force loop diverges)"]
    assert status == STOP_FORCE_LIMIT and len(py) > 10


def test_the_scenarios_run_every_law(runs):
    """Every law of the registry runs in the equality test (a law added to
    :data:`dualarm.control.controllers.LAWS` needs its branch in kernel.mjs)."""
    assert {s.controller for s, *_ in runs.values()} == set(CONTROLLERS)


@needs_node
def test_node_kernel_refuses_a_law_it_does_not_have():
    inp = bk.kernel_input(dualarm.paper_scenario(), 0.01)
    inp["ctrl"]["code"] = len(CONTROLLERS)
    with pytest.raises(RuntimeError, match="no law with code"):
        bk.run_in_node([inp])


def test_kernel_input_refuses_what_is_not_a_scenario():
    with pytest.raises(TypeError, match="scenario must be a dualarm Scenario"):
        bk.kernel_input({"Ts": 1e-3}, 1.0)
    with pytest.raises(ValueError, match="t_final"):
        bk.kernel_input(dualarm.paper_scenario(), -1.0)


_PAGE = """<!doctype html><meta charset="utf-8"><title>browser kernel</title>
<script type="module">
import { simulate } from "./kernel.mjs";
window.runKernel = (input, repeat) => {
  const seconds = [];
  let run;
  for (let i = 0; i < repeat; i++) {
    const t0 = performance.now();
    run = simulate(input);
    seconds.push((performance.now() - t0) / 1000);
  }
  return { rows: Array.from(run.out.subarray(0, run.rows * run.width)), status: run.status,
           seconds };
};
window.kernelReady = true;
</script>"""


def test_chromium_runs_the_kernel_as_node_does(runs, offline_page, tmp_path):
    """The ES modules loaded in headless Chromium (offline, a local page beside copies of them)
    give the paper's 8 s run as node does, to RTOL of each signal's peak and with the same stop
    code; prints the run's time in Chromium and in node."""
    for path in (bk.KERNEL_MODULE, bk.MODEL_MODULE):
        shutil.copy(path, tmp_path / path.name)
    (tmp_path / "index.html").write_text(_PAGE)
    scenario, py, status, nr = runs["paper"]
    with serve(tmp_path) as url, offline_page(url + "index.html") as page:
        page.wait_for_function("window.kernelReady === true", timeout=30_000)
        got = page.evaluate("([input, repeat]) => window.runKernel(input, repeat)",
                            [bk.kernel_input(scenario, 8.0), 3])  # fmt: skip
        assert page.outside == []
    rows = np.asarray(got["rows"]).reshape(-1, py.shape[1])
    assert got["status"] == nr.status == status
    assert rows.shape == nr.rows.shape
    assert _largest_difference(nr.rows, rows) <= RTOL
    assert _largest_difference(py, rows) <= RTOL
    print(f"paper 8 s run: Chromium {[round(s, 3) for s in got['seconds']]} s, node "
          f"{[round(s, 3) for s in nr.seconds]} s; Chromium equals node bit for bit: "
          f"{bool(np.array_equal(rows, nr.rows))}")  # fmt: skip


# ------------------------------------------------------------------------------- the 1-D loop


def _cases_1d():
    """{name: (case, t_final, rtol)}: free motion and force control with sat and sgn, the
    direct force law, and a free motion into the wall (an impact)."""
    return {
        "free motion": (free_motion_case(), 2.0, RTOL),
        "free motion, sgn": (free_motion_case(gains=SlidingGains(switching="sgn")), 1.0, RTOL),
        "force control": (contact_case(), 1.0, RTOL),
        "force control from 5 N": (contact_case(5.0), 1.0, RTOL),
        "force control, sgn": (contact_case(gains=SlidingGains(switching="sgn")), 1.0, RTOL),
        "direct force law": (contact_case(task=Task1D(mode="force_direct", f_d=10.0)), 1.0, RTOL),
        # At the impact the force is k_w xi with xi ~ 1e-9 m left by a cancellation: one ulp of
        # the positions involved (~1e-17 m) is ~1e-8 N at k_w = 1e9 N/m, and the two kernels'
        # 7 x 7 matrix products (numpy's BLAS here, plain sums there) differ at that level.
        "free motion into the wall": (free_motion_case(task=Task1D(x_d=0.12)), 1.0, 1e-7),
    }


@needs_node
def test_node_1d_kernel_equals_simulate_1d():
    """sliding1d.mjs in node equals :func:`dualarm.sliding1d.simulate_1d`: the same samples and
    every column within its tolerance of the column's peak (the contact force, where there is
    one, too)."""
    cases = _cases_1d()
    runs = bk.run_1d_in_node([bk.sliding1d_input(c, t) for c, t, _ in cases.values()])
    for (name, (case, t, rtol)), nr in zip(cases.items(), runs, strict=True):
        py = simulate_1d(case, t)
        cols = np.column_stack([py.t, py.x, py.v, py.x_d, py.f, py.I_ef, py.s, py.u])
        assert nr.rows.shape == cols.shape, name
        peak = np.abs(cols).max(axis=0)
        diff = np.abs(nr.rows - cols).max(axis=0)
        assert np.all(diff <= rtol * np.where(peak > 0, peak, 1.0)), (name, diff / peak)
    in_contact = simulate_1d(*_cases_1d()["free motion into the wall"][:2]).in_contact
    assert in_contact.any() and not in_contact[0]  # the impact case does hit the wall


def test_sliding1d_input_refuses_bad_input():
    with pytest.raises(TypeError, match="case must be a SlidingCase"):
        bk.sliding1d_input(dualarm.paper_scenario(), 1.0)
    with pytest.raises(ValueError, match="t_final"):
        bk.sliding1d_input(free_motion_case(), 200.0)
