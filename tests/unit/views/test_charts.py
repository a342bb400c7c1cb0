"""The browser charts' common ground (dualarm.views.charts).

* the one table of a run's curves: each curve against the SimResult field it is read from
  (independently indexed here), and the same names as the panels' script reads;
* min-max decimation against a plain per-bucket search;
* the page's 16-bit curves: decoded as the page's script does, within a quantum of each row,
  nan and inf where they were, an all-zero row exact;
* the page's JSON numbers: rounded to six digits, None where not finite, valid strict JSON;
* the vendored uPlot: found where tools/vendor_assets.py puts it, a clear error where not.
"""

from __future__ import annotations

import base64
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dualarm import paper_scenario, simulate
from dualarm.views import charts


@pytest.fixture(scope="module")
def run():
    return simulate(paper_scenario(), 0.2)


def test_every_curve_is_the_field_it_names(run):
    got = charts.run_curves(run)
    names = [c.key for c in charts.RUN_CURVES]
    assert got.shape == (len(run.t), len(names)) == (len(run.t), 19)
    delta = run.scenario.gains.Delta_vector
    want = {
        "e_x": (run.p[:, 0] - run.p_des[:, 0]) * 1e3,
        "f_n": run.f[:, 3],
        "f_nd": run.f_des[:, 3],
        "m_int_z": run.f[:, 2],
        "s3": run.s[:, 2] / delta[2],
        "s6": run.s[:, 5] / delta[5],
        "tau12": run.tau[:, 1],
        "tau23": run.tau[:, 5],
    }
    for key, column in want.items():
        np.testing.assert_allclose(got[:, names.index(key)], column, rtol=1e-12, atol=1e-12)
    # a chosen subset, in the order asked
    two = charts.run_curves(run, ["tau23", "e_x"])
    np.testing.assert_array_equal(two, got[:, [names.index("tau23"), names.index("e_x")]])
    with pytest.raises(ValueError, match="unknown curves"):
        charts.run_curves(run, ["e_z"])


def test_the_panels_script_reads_exactly_the_table():
    script = charts.DASHBOARD_SCRIPT.read_text(encoding="utf-8")
    read = set(re.findall(r"\bc\.(\w+)", script)) - {"band", "bandTh"}  # bands come per run
    assert read == {c.key for c in charts.RUN_CURVES}
    labels = [c.label for c in charts.RUN_CURVES]
    assert all("[" in lab or "/ Δ" in lab for lab in labels), labels  # a unit, or scaled by Δ


def test_minmax_decimate_keeps_each_buckets_extremes_in_order():
    rng = np.random.default_rng(3)
    t = np.arange(0.0, 1.0, 0.01)
    y = rng.normal(size=(len(t), 2))
    edges = np.array([0.0, 0.105, 0.5, 0.7, 1.2, 2.0])  # the last bucket holds no sample
    out = charts.minmax_decimate(t, y, edges)
    assert out.shape == (2 * (len(edges) - 1), 2)
    for b in range(len(edges) - 1):
        last = b == len(edges) - 2
        inside = (t >= edges[b]) & ((t <= edges[b + 1]) if last else (t < edges[b + 1]))
        for c in range(2):
            seg = list(y[inside, c])
            if not seg:
                assert np.isnan(out[2 * b : 2 * b + 2, c]).all()
                continue
            lo, hi = seg.index(min(seg)), seg.index(max(seg))
            want = [seg[lo], seg[hi]] if lo <= hi else [seg[hi], seg[lo]]
            assert list(out[2 * b : 2 * b + 2, c]) == want
    tt = charts.decimated_time(edges)
    assert np.all(np.diff(tt) > 0) and tt[0] == 0.0 and tt[1] == pytest.approx(0.0525)


def _decimated_bucket_by_bucket(t, y, edges):
    """Each bucket's extremes, in the order they occur, one bucket and one curve at a time
    (the first of equal extremes, nan for a bucket without samples)."""
    out = np.full((2 * (len(edges) - 1), y.shape[1]), np.nan)
    for b in range(len(edges) - 1):
        last = b == len(edges) - 2
        inside = (t >= edges[b]) & ((t <= edges[b + 1]) if last else (t < edges[b + 1]))
        for c in range(y.shape[1]):
            seg = list(y[inside, c])
            if seg:
                lo, hi = seg.index(min(seg)), seg.index(max(seg))
                out[2 * b : 2 * b + 2, c] = [seg[lo], seg[hi]] if lo <= hi else [seg[hi], seg[lo]]
    return out


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(1, 80),
    curves=st.integers(1, 3),
    buckets=st.integers(1, 25),
    seed=st.integers(0, 2**32 - 1),
    ties=st.booleans(),
    span=st.sampled_from([(0.0, 1.0), (-0.2, 1.0), (0.0, 1.3), (0.3, 0.6)]),
)
def test_minmax_decimate_equals_a_bucket_by_bucket_reference(n, curves, buckets, seed, ties, span):
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(0.0, 1.0, n))
    # small integers repeat: the first of equal extremes is the one kept
    y = rng.integers(-2, 3, (n, curves)).astype(float) if ties else rng.normal(size=(n, curves))
    edges = np.linspace(*span, buckets + 1)
    np.testing.assert_array_equal(
        charts.minmax_decimate(t, y, edges), _decimated_bucket_by_bucket(t, y, edges)
    )


def test_encode_curves_decodes_within_a_quantum_of_each_row():
    rng = np.random.default_rng(3)
    curves = rng.normal(size=(3, 200)) * np.array([[1e-3], [2e3], [0.0]])
    curves[0, 7] = np.nan
    curves[1, 9] = np.inf  # no number the page can show: sent as a gap, like nan
    scales, b64 = charts.encode_curves(curves)
    q = np.frombuffer(base64.b64decode(b64), dtype="<i2").reshape(curves.shape)
    back = np.where(q == -32768, np.nan, q * np.array(scales)[:, None])  # as the scripts do
    assert np.isnan(back[0, 7]) and np.isnan(back[1, 9]) and np.isnan(back).sum() == 2
    assert np.array_equal(back[2], np.zeros(200))
    ok = np.isfinite(curves)
    peak = np.nanmax(np.abs(np.where(ok, curves, np.nan)), axis=1, keepdims=True)
    # half a quantum from rounding, plus the scale's own rounding to six digits
    bound = np.broadcast_to(peak * (0.5 / 32767 + 5e-6), curves.shape)
    assert np.all(np.abs(back - curves)[ok] <= bound[ok])


@pytest.mark.parametrize(
    ("x", "want"),
    [
        (1.0 / 3.0, 0.333333),
        (np.float64(1234567.8), 1234570.0),
        (2.5e-300, 2.5e-300),
        (-0.0471234567, -0.0471235),
        (7, 7.0),
        (math.inf, None),
        (-math.inf, None),
        (math.nan, None),
    ],
)
def test_json_number_rounds_and_drops_what_json_cannot_hold(x, want):
    got = charts.json_number(x)
    assert got == want and (got is None or type(got) is float)
    assert json.loads(json.dumps({"v": got}, allow_nan=False)) == {"v": want}


def test_uplot_is_found_where_vendored_and_named_where_not(tmp_path):
    assert not charts.uplot_vendored(tmp_path)
    with pytest.raises(FileNotFoundError, match="package data"):
        charts.uplot_assets(tmp_path)
    dist = tmp_path / "uplot" / "dist"
    dist.mkdir(parents=True)
    (dist / "uPlot.iife.min.js").write_text("var uPlot = 1;")
    (dist / "uPlot.min.css").write_text(".uplot{}")
    assert charts.uplot_vendored(tmp_path)
    assert charts.uplot_assets(tmp_path) == ("var uPlot = 1;", ".uplot{}")


def test_uplot_ships_in_the_package():
    """The default folder is package data of dualarm.views (an installed wheel has it, see
    tests/repo/test_wheel.py), not a folder of the repository around the package."""
    views = Path(charts.__file__).resolve().parent
    assert charts.VENDOR_DIR.resolve().parent == views
    assert charts.uplot_vendored()
    js, css = charts.uplot_assets()
    assert "uPlot" in js[:2000] and ".uplot" in css
    licence = (charts.VENDOR_DIR / "uplot" / "LICENSE").read_text()
    assert licence.startswith("The MIT License") and "Leon Sorokin" in licence
