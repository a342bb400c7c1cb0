"""The live explorer's dashboard (dualarm.views.live_dashboard): what the kernel sends.

The curves it sends for a run keep the run's extremes (min-max decimation, compared with the
run itself), on an increasing time axis, in the order of the one curve table; the page's
numbers (bands, t_max, reaching time) are the run's. A run that grows slice by slice: a
:class:`CurveStream` fed by :func:`dualarm.sim.loop.run_in_slices` ends with exactly the curves
:func:`dashboard_curves` decimates from the finished run in one go; a release streams its run
(the page gets it after its first slice, ``complete`` False and a new revision, more buckets with
every send, last the complete run under the same revision; the kernel's work beyond the
simulation is printed with ``-s``); a release while a run is in flight supersedes it. The
browser side runs in JupyterLab (tests/lab/test_explorer.py) and in the static book
(tests/browser/test_explorers.py).
"""

from __future__ import annotations

import math
import time

import numpy as np
import pytest

from dualarm import paper_scenario, simulate
from dualarm.sim.loop import run_in_slices
from dualarm.sim.result import RUNNING
from dualarm.views import charts, gain_explorer
from dualarm.views.live_dashboard import CurveStream, LiveDashboard, dashboard_curves

T_RUN = 1.2  # s: five slices of 0.25 s


@pytest.fixture(scope="module")
def run():
    return simulate(paper_scenario(), 0.5)


def test_curves_keep_each_runs_extremes(run):
    c = dashboard_curves(run, buckets=100)
    names = ["t", *(k.key for k in charts.RUN_CURVES)]
    assert c.dtype == np.float32 and c.shape == (len(names), 200)
    t = c[0]
    assert t[0] == 0.0 and np.all(np.diff(t) > 0) and t[-1] <= run.t[-1]
    e_x = run.e_p[:, 0] * 1e3
    row = c[names.index("e_x")]
    assert row.max() == pytest.approx(e_x.max(), rel=1e-6)
    assert row.min() == pytest.approx(e_x.min(), rel=1e-6)
    s4 = run.s[:, 3] / run.scenario.gains.Delta_vector[3]
    assert np.abs(c[names.index("s4")]).max() == pytest.approx(np.abs(s4).max(), rel=1e-6)


def test_update_sends_the_run_and_its_numbers(run, tmp_path, monkeypatch):
    dist = tmp_path / "uplot" / "dist"
    dist.mkdir(parents=True)
    (dist / "uPlot.iife.min.js").write_text("var uPlot = function () {};")
    (dist / "uPlot.min.css").write_text(".uplot{}")
    monkeypatch.setattr(charts, "VENDOR_DIR", tmp_path)  # a stand-in for the vendored uPlot
    board = LiveDashboard()
    assert board.update(run, 0.25, math.inf, "Gain explorer") is None  # drawn in the browser
    meta = board.meta
    curves = np.frombuffer(board.curves, dtype=np.float32).reshape(len(meta["series"]), -1)
    assert meta["series"] == ["t", *(k.key for k in charts.RUN_CURVES)]
    assert meta["n"] == curves.shape[1] and meta["revision"] == 1
    g = run.scenario.gains
    assert meta["band"] == pytest.approx(g.Delta_vector[4] / g.Kp_vector[0] * 1e3)
    assert meta["tMax"] == 0.25 and meta["tReach"] is None
    assert meta["title"] == "Gain explorer: completed"
    assert meta["alt"] == f"{charts.DASHBOARD_ALT}. Gain explorer: completed"
    board.update(run)
    assert board.meta["revision"] == 2 and board.meta["tMax"] is None


@pytest.fixture
def stand_in_uplot(tmp_path, monkeypatch):
    """A stand-in for the vendored uPlot, so that the live dashboard is built without a build."""
    dist = tmp_path / "uplot" / "dist"
    dist.mkdir(parents=True)
    (dist / "uPlot.iife.min.js").write_text("var uPlot = function () {}; // stand-in")
    (dist / "uPlot.min.css").write_text(".uplot{}")
    monkeypatch.setattr(charts, "VENDOR_DIR", tmp_path)
    assert charts.uplot_vendored()


def _page(board) -> list[dict]:
    """Every message the page gets: meta and the curves, at each change of ``meta``."""
    seen = []

    def record(change):
        m = change["new"]
        c = np.frombuffer(board.curves, dtype=np.float32).reshape(len(m["series"]), -1)
        seen.append({**m, "curves": c.copy()})

    board.observe(record, names="meta")
    return seen


def test_curve_stream_equals_one_decimation_of_the_finished_run():
    sc = paper_scenario()
    stream = CurveStream(round(T_RUN / sc.Ts) + 1, sc.Ts)
    slices = 0
    for r in run_in_slices(sc, T_RUN):
        stream.extend(r, final=r.status != RUNNING)
        slices += 1
        assert stream.done > 0  # a slice of 0.25 s completes buckets of 2.4 ms
        assert not np.isnan(stream.payload()[1:, : 2 * stream.done]).any()
    assert slices >= 4
    np.testing.assert_array_equal(stream.payload(), dashboard_curves(r))


def test_a_release_streams_the_run_slice_by_slice(stand_in_uplot, monkeypatch):
    monkeypatch.setattr(gain_explorer, "SEND_INTERVAL", 0.0)  # every slice sent, however fast
    ui = gain_explorer.gain_explorer(t_final=T_RUN, background=False)
    board = ui.image
    assert isinstance(board, LiveDashboard)
    revision = board.meta["revision"]
    page = _page(board)
    ui.sliders["Kp"].value = 12.0  # what a release sends
    out = ui.last
    assert out.ok and out.result.scenario.gains.Kp == (12.0, 12.0)
    assert len(page) >= 4 and [p["complete"] for p in page] == [False] * (len(page) - 1) + [True]
    assert {p["revision"] for p in page} == {revision + 1}  # one new run, grown in place
    shown = [int((~np.isnan(p["curves"][1])).sum()) for p in page]
    assert shown == sorted(shown) and shown[0] < shown[-1]  # the trace grows
    assert page[0]["curves"].shape == page[-1]["curves"].shape  # the time axis spans the run
    np.testing.assert_array_equal(page[-1]["curves"], dashboard_curves(out.result))
    assert "running, t = " in page[0]["title"] and "completed" in page[-1]["title"]
    # the first slice is short, and nothing waits before it: t_max (26) comes after it
    assert f"running, t = {gain_explorer.FIRST_SLICE_TIME:.2f} s" in page[0]["title"]
    assert page[0]["tMax"] is None and page[-1]["tMax"] == pytest.approx(out.t_max, rel=1e-5)
    # cut into slices where it may be, the run is the unsliced one, bit for bit
    whole = simulate(out.result.scenario, T_RUN)
    for name in ("t", "q", "qd", "f", "s", "tau", "int_ef", "constraint_residual"):
        np.testing.assert_array_equal(getattr(out.result, name), getattr(whole, name))
    tm = out.timings
    beyond = tm["bounds"] + tm["decimate"] + tm["send"]
    print(
        f"\nstreamed release ({T_RUN:g} s run): first curves sent after "
        f"{tm['first_curve'] * 1e3:.1f} ms; simulation {tm['simulate'] * 1e3:.1f} ms; "
        f"the kernel's work beyond it {beyond * 1e3:.1f} ms (bounds {tm['bounds'] * 1e3:.1f}, "
        f"decimation {tm['decimate'] * 1e3:.1f}, sending {tm['send'] * 1e3:.1f}; {len(page)} sends)"
    )
    assert tm["first_curve"] < tm["total"]


def test_a_release_in_flight_is_superseded_by_the_next(stand_in_uplot):
    ui = gain_explorer.gain_explorer(t_final=T_RUN, background=True)
    page = _page(ui.image)
    ui.sliders["Kp"].value = 12.0
    ui.sliders["Kp"].value = 13.0  # at once: the run for 12 is still in flight (or not started)
    ui.wait(timeout=120)
    assert ui.last.ok and ui.last.values["Kp"] == 13.0
    assert ui.last.result.scenario.gains.Kp == (13.0, 13.0)
    # the run for 12 may have sent its first slices, but it never completed on the page
    assert not [p for p in page if p["complete"] and "K_p = 12" in p["title"]]
    assert page[-1]["complete"] and "K_p = 13" in page[-1]["title"]
    assert len([p for p in page if p["complete"]]) == 1


def test_update_supersedes_a_run_in_flight(stand_in_uplot):
    ui = gain_explorer.gain_explorer(t_final=T_RUN, background=True)
    ui.sliders["Kp"].value = 12.0  # a run in the background
    out = ui.reset()  # in this thread: supersedes the run in flight, then runs the start values
    assert out is ui.last and out.ok and out.result.scenario == paper_scenario()
    assert ui.wait() is out


def test_flush_outside_a_kernel_returns_at_once(stand_in_uplot):
    board = LiveDashboard()
    t0 = time.perf_counter()
    assert board.flush(timeout=5.0) is False  # no kernel, no IOPub thread to wait for
    assert time.perf_counter() - t0 < 1.0
