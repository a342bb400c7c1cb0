"""Browser tests of the static book's live explorers (:mod:`dualarm.views.browser_explorers`), on
pages written from the chapter cells' HTML and opened from ``file://`` in headless Chromium,
offline: every slider and the reset button re-simulate in the page's Web Worker, and the panels
then hold the run at the values chosen (compared with :func:`dualarm.simulate` at the same
values); the time from a slider's release to the redrawn dashboard of chapter 09's 8 s run is
printed (the median) and held under a generous ceiling."""

from __future__ import annotations

import math
import os
import statistics

import numpy as np
import pytest

from dualarm.sim.loop import simulate
from dualarm.sim.scenario import paper_scenario
from dualarm.studies.bounds import reaching_time_bound
from dualarm.views import browser_explorers as be
from dualarm.views.live_dashboard import dashboard_curves
from dualarm.views.sliders import (
    REACHING_SLIDERS,
    SLIDERS,
    reaching_base,
    reaching_horizon,
    reaching_scenario,
    scenario_from_values,
)

pytestmark = pytest.mark.browser

#: Ceiling of the median release-to-redraw time of the 8 s run, ms, while the machine is no
#: busier than a CI run makes it (:data:`CI_LOAD`): generous (medians of 0.24-0.35 s were
#: measured at loads of 5-9.5); the figure itself is printed.
LATENCY_CEILING_MS = 500.0
#: The ceiling on a busier machine, ms (medians up to 0.57 s were measured at loads of 6-10,
#: where the worker, the page and the other processes all wait for one of the two cores).
BUSY_CEILING_MS = 1000.0
#: The load average (1 min, two cores) up to which :data:`LATENCY_CEILING_MS` is held.
CI_LOAD = 4.0


@pytest.fixture(scope="module")
def pages(tmp_path_factory):
    """{kind: file:// URL} of a page holding the twin as the chapter's cell shows it."""
    folder = tmp_path_factory.mktemp("live")
    out = {}
    for kind, data in (("gain", be.gain_data(paper_scenario(), 8.0)),
                       ("reaching", be.reaching_data(reaching_base()))):  # fmt: skip
        path = folder / f"{kind}.html"
        path.write_text('<!doctype html><meta charset="utf-8"><title>live explorer</title>'
                        f'<div class="cell">{be.explorer_html(data)}</div>')  # fmt: skip
        out[kind] = path.as_uri()
    return out


# Moves slider ``key`` to position ``pos`` (or clicks reset when key is null) as a reader's
# release does, and resolves once the run at that value is drawn: the page's e_x curve, the
# samples, the status line, the time from the release to the next frame after the redraw.
RELEASE = """async ([key, pos]) => {
  const root = document.querySelector('.dualarm-browser-explorer');
  const before = root.dataset.revision;
  const drawn = new Promise((resolve) => {
    const seen = new MutationObserver(() => {
      if (root.dataset.revision !== before) { seen.disconnect(); resolve(); }
    });
    seen.observe(root, { attributes: true, attributeFilter: ['data-revision'] });
  });
  const t0 = performance.now();
  if (key === null) {
    root.querySelector('.dbe-reset').click();
  } else {
    const inp = root.querySelector(`input[data-key="${key}"]`);
    inp.value = String(pos);
    inp.dispatchEvent(new Event('input', { bubbles: true }));
    inp.dispatchEvent(new Event('change', { bubbles: true }));
  }
  await drawn;
  await new Promise((r) => requestAnimationFrame(() => r()));
  const ms = performance.now() - t0;
  const ch = root.dualarmCharts;
  const d = root.dataset;
  return { ms, runMs: Number(d.runMs), waitMs: Number(d.waitMs), curvesMs: Number(d.curvesMs),
           drawMs: Number(d.drawMs), setMs: Number(d.drawnAt) - t0,
           paintMs: Number(d.paintedAt) - t0, samples: Number(d.samples), tMax: Number(d.tMax),
           ex: ch.board.charts.ex.data[1], t: ch.board.charts.ex.data[0],
           norm: ch.reaching ? ch.reaching.data[1] : null,
           status: root.querySelector('.dualarm-status').textContent,
           disabled: [...root.querySelectorAll('input, button')].filter((e) => e.disabled).length };
}"""

READY = """() => { const r = document.querySelector('.dualarm-browser-explorer');
  return r && !r.hidden && r.dataset.revision === '1'; }"""


def _check_run(got: dict, result, where) -> None:
    """The page's e_x panel holds the run ``result`` (its dashboard_curves, float32)."""
    py = dashboard_curves(result)
    assert got["samples"] == len(result.t), where
    assert len(got["ex"]) == py.shape[1], where
    ex = np.array([np.nan if v is None else v for v in got["ex"]], dtype=float)
    peak = np.nanmax(np.abs(py[1]))
    assert np.nanmax(np.abs(ex - py[1])) <= 1e-5 * peak, where
    assert got["disabled"] == 0, where


#: Where each gain slider is moved (its position: an exponent of 10 on a log slider), one after
#: the other, t_final first so that the runs are short.
GAIN_MOVES = {"t_final": 2.0, "R_f": 3.0, "R_p": 3.5, "eps": 0.5, "Delta_f_scale": -0.3,
              "Delta_p_scale": 0.3, "Kf": -1.5, "Kp": 20.0, "Ts": 0.002, "dx": 0.02,
              "dtheta": -0.05}  # fmt: skip


def test_every_gain_control_reruns_at_its_value(offline_page, pages):
    """Each of the eleven sliders in turn, then the reset button: the page re-simulates and its
    panels hold the run of :func:`dualarm.simulate` at the values chosen, and its status line
    gives Python's t_max (26) for them (after the initial errors' moves too)."""
    assert set(GAIN_MOVES) == set(SLIDERS)
    values = {}
    with offline_page(pages["gain"]) as page:
        page.wait_for_function(READY, timeout=120_000)
        for key, pos in GAIN_MOVES.items():
            got = page.evaluate(RELEASE, [key, pos])
            values[key] = 10.0**pos if SLIDERS[key].scale == "log" else pos
            scenario = scenario_from_values({k: v for k, v in values.items() if k != "t_final"})
            _check_run(got, simulate(scenario, values["t_final"]), key)
            t_max = reaching_time_bound(scenario).t_max  # the initial errors' moves too
            assert math.isclose(got["tMax"], t_max, rel_tol=1e-9, abs_tol=1e-12), key
            assert f"t_max (26) = {t_max:.3f} s" in got["status"], (key, got["status"])
        assert "changed: R_f = 1000 (paper: 2000)" in got["status"], got["status"]
        got = page.evaluate(RELEASE, [None, None])
        _check_run(got, simulate(paper_scenario(), 8.0), "reset")
        assert got["status"].startswith("✓ ok: the paper's R_f, R_p"), got["status"]
        assert page.outside == []


def test_every_reaching_control_reruns_at_its_value(offline_page, pages):
    """The reaching explorer's three sliders, then reset: the run at those values, for the
    horizon its t_max gives, and its ||s(t)|| in the reaching figure."""
    values = {}
    with offline_page(pages["reaching"]) as page:
        page.wait_for_function(READY, timeout=120_000)
        for key, pos in (("R_scale", 0.3), ("eps", 1.0), ("Delta_scale", -0.5), (None, None)):
            got = page.evaluate(RELEASE, [key, pos])
            if key is None:
                values = {}
            else:
                values[key] = 10.0**pos
            scenario = reaching_scenario(values)
            horizon = reaching_horizon(reaching_time_bound(scenario, "path").t_max)
            result = simulate(scenario, horizon)
            _check_run(got, result, key)
            norm = np.linalg.norm(result.s, axis=1)
            assert np.allclose(got["norm"], norm, rtol=1e-8, atol=1e-12), key
        assert set(REACHING_SLIDERS) == {"R_scale", "eps", "Delta_scale"}
        assert page.outside == []


def _latency(page) -> dict:
    """Ten releases of K_p (15 and 15.5 in turn) on the 8 s run; the medians of the last nine."""
    page.wait_for_function(READY, timeout=120_000)
    load = os.getloadavg()[0]
    runs = [page.evaluate(RELEASE, ["Kp", 15.5 if i % 2 else 15.0]) for i in range(10)][1:]
    assert all(r["samples"] == 8001 and r["disabled"] == 0 for r in runs)
    keys = ("ms", "runMs", "waitMs", "curvesMs", "setMs", "paintMs")
    out = {k: statistics.median(r[k] for r in runs) for k in keys}
    out["load"] = max(load, os.getloadavg()[0])  # the higher of before and after the releases
    out["min"], out["max"] = min(r["ms"] for r in runs), max(r["ms"] for r in runs)
    return out


def test_release_to_redraw_of_the_8_s_run(offline_page, pages):
    """Chapter 09's explorer at the paper's 8 s run: the median time from a slider's release to
    the frame after the redrawn dashboard, printed with its parts (the worker's run, the answer,
    the curves, the panels' data set, their canvases drawn) and the machine's load, and held
    under LATENCY_CEILING_MS (BUSY_CEILING_MS above CI_LOAD) in the browser tests' Chromium,
    which draws its canvases on the CPU (``CPU_DRAWING``), as a reader's browser draws them on
    its GPU."""
    with offline_page(pages["gain"]) as page:
        m = _latency(page)
        assert page.outside == []
    print(f"\nrelease to redrawn dashboard, 8 s run: median {m['ms']:.0f} ms (min "
          f"{m['min']:.0f}, max {m['max']:.0f}; load {m['load']:.1f}); worker's run "
          f"{m['runMs']:.0f} ms, answer at {m['waitMs']:.0f} ms, curves {m['curvesMs']:.0f} "
          f"ms, panels' data set at {m['setMs']:.0f} ms, drawn at {m['paintMs']:.0f} "
          "ms")  # fmt: skip
    limit = LATENCY_CEILING_MS if m["load"] <= CI_LOAD else BUSY_CEILING_MS
    assert m["ms"] < limit, f"median {m['ms']:.0f} ms at a load of {m['load']:.1f}"
