"""The figures drawn in the kernel (dualarm.views.png_dashboards), redrawn in place.

* the gain explorer's dashboard: its curves are the run's own (its e_x against the run's
  e_p, its s against s / Delta), its title names the variant, a second run moves the same
  artists of the same figure;
* the reaching figure: ||s(t)|| is the norm of the run's s, its legend states t_max;
* both render as PNG;
* a stored panel's palette PNG shows the same pixels as the full-colour one, in fewer bytes.
"""

from __future__ import annotations

import io
import math
import re
from dataclasses import replace

import numpy as np
import PIL.Image
import pytest

from dualarm import paper_scenario, reaching_time_bound, simulate
from dualarm.studies.bounds import measured_reaching_time
from dualarm.views.png_dashboards import (
    ALT,
    Dashboard,
    ReachingView,
    canvas_png,
    dashboard,
    figure_png,
    palette_png,
)

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def runs():
    sc = paper_scenario()
    variant = replace(sc, gains=replace(sc.gains, Kp=(12.0, 12.0)))
    return simulate(sc, 0.3), simulate(variant, 0.3)


def test_dashboard_shows_the_runs_curves_and_redraws_in_place(runs):
    paper, variant = runs
    board = Dashboard()
    fig = board.update(paper, 0.2, 0.05, "Gain explorer (the paper's gains)")
    assert len(fig.axes) == 8
    assert fig.get_suptitle() == "Gain explorer (the paper's gains):\ncompleted"
    first = board.png()
    e_x = fig.axes[0].get_lines()[0]
    np.testing.assert_allclose(e_x.get_ydata(), paper.e_p[:, 0] * 1e3)
    again = board.update(variant, title="Gain explorer (K_p = 12 (paper 15))")
    assert again is fig and fig.axes[0].get_lines()[0] is e_x  # the same artists, moved
    np.testing.assert_allclose(e_x.get_ydata(), variant.e_p[:, 0] * 1e3)
    s_f1 = fig.axes[4].get_lines()[0]
    delta = variant.scenario.gains.Delta_vector
    np.testing.assert_allclose(s_f1.get_ydata(), variant.s[:, 0] / delta[0])
    assert "K_p = 12 (paper 15)" in fig.get_suptitle()
    second = board.png()
    assert first.startswith(PNG) and second.startswith(PNG) and first != second
    assert dashboard(paper).get_suptitle() == "Gain explorer:\ncompleted"


def test_reaching_view_draws_the_norm_of_s_and_states_t_max():
    sc = replace(paper_scenario(), initial_error=(0.05, 0.0))
    run = simulate(sc, 0.3)
    bound = reaching_time_bound(sc, "path")
    view = ReachingView()
    fig = view.update(run, bound, measured_reaching_time(run))
    fig = view.update(run, bound, math.inf)  # redrawn in place: "not reached"
    ax = fig.axes[0]
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), np.linalg.norm(run.s, axis=1))
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert f"{bound.t_max:.3f} s" in texts[3] and texts[4] == "not reached"
    assert view.png().startswith(PNG)


def test_a_reaching_view_redrawn_in_place_is_the_figure_drawn_anew():
    """ReachingView rescales and lays out a redraw as reaching_phase draws a new figure: the
    PNG of a run shown after another (its t_max, its reaching time, its legend's numbers) is
    pixel for pixel the one of a view that shows it first."""
    runs = []
    for eps in (1.0, 100.0):
        sc = replace(paper_scenario(), initial_error=(0.05, 0.0))
        sc = replace(sc, gains=replace(sc.gains, eps=eps))
        run = simulate(sc, 0.4)
        runs.append((run, reaching_time_bound(sc, "path"), measured_reaching_time(run)))
    for first, second in (runs, runs[::-1]):
        view = ReachingView()
        view.update(*first)
        view.png()
        view.update(*second)
        fresh = ReachingView()
        fresh.update(*second)
        assert (_pixels(view.png()) == _pixels(fresh.png())).all()


def test_a_dashboard_that_lays_out_every_render_redraws_the_figure_drawn_anew(runs):
    """Dashboard(relayout=True), as the precomputed grids use it: a run shown after another
    whose tick labels and title differ (a run stopped within milliseconds, by a diverging
    force loop) is the dashboard drawn first for it: the same pixels, but for a few shades of
    anti-aliasing (constrained layout, started from the last run's, settles within 1e-8 of
    the figure's size of where it settles from scratch)."""
    paper = paper_scenario()
    stopped = simulate(replace(paper, gains=replace(paper.gains, Kf=(0.2,) * 4)), 0.1)
    assert not stopped.success
    for first, second in ((runs[0], stopped), (stopped, runs[0])):
        board = Dashboard(relayout=True)
        board.update(first, 0.2, 0.05, "A grid")
        board.png()
        board.update(second, 0.2, 0.05, "A grid")
        fresh = Dashboard(relayout=True)
        fresh.update(second, 0.2, 0.05, "A grid")
        off = np.abs(_pixels(board.png()) - _pixels(fresh.png()))
        assert off.max() <= 8, (off.max(), (off > 8).sum())  # of 255
    with pytest.raises(TypeError, match="relayout"):
        Dashboard(relayout=1)


def test_png_helpers_and_alt_texts(runs):
    fig = dashboard(runs[0])
    assert figure_png(fig).startswith(PNG)
    fig.canvas.draw()
    assert canvas_png(fig.canvas).startswith(PNG)
    assert set(ALT) == {"dashboard", "reaching"}
    assert "tracking errors" in ALT["dashboard"] and "envelope (28)" in ALT["reaching"]


def _pixels(png: bytes) -> np.ndarray:
    return np.asarray(PIL.Image.open(io.BytesIO(png)).convert("RGB"), dtype=int)


def test_a_palette_png_shows_the_same_dashboard_in_fewer_bytes(runs):
    board = Dashboard()
    board.update(runs[0], 0.2, 0.05, "Gain explorer (the paper's gains)")
    full = board.png()
    small = palette_png(full)
    assert small.startswith(PNG) and len(small) < 0.6 * len(full), (len(small), len(full))
    a, b = _pixels(full), _pixels(small)
    assert a.shape == b.shape
    err = np.abs(a - b)
    assert err.mean() < 0.5, err.mean()  # of 255, per channel
    # every colour that covers 100 pixels or more (the background, the grid, each line's
    # own colour, the text) keeps its shade to 2 of 255
    flat, shown = a.reshape(-1, 3), b.reshape(-1, 3)
    colours, which, counts = np.unique(flat, axis=0, return_inverse=True, return_counts=True)
    which = which.ravel()
    for k in np.flatnonzero(counts >= 100):
        off = np.abs(shown[which == k] - colours[k]).max()
        assert off <= 2, (colours[k], counts[k], off)
    kept = np.unique(shown, axis=0)
    assert len(kept) <= 256
    assert len(np.unique(_pixels(palette_png(full, colours=4)).reshape(-1, 3), axis=0)) <= 4


@pytest.mark.parametrize(
    "args, exc, words",
    [
        (("not a png",), TypeError, "png must be the bytes"),
        ((b"GIF89a not a png",), ValueError, "png must be the bytes"),
        ((PNG + b"truncated",), ValueError, "png must be the bytes"),
        ((PNG, 1), ValueError, "colours must be an integer in [2, 256]"),
        ((PNG, 257), ValueError, "colours must be an integer in [2, 256]"),
        ((PNG, 16.0), TypeError, "colours must be an integer"),
    ],
)
def test_palette_png_rejects_what_is_not_a_png_or_a_palette_size(args, exc, words):
    with pytest.raises(exc, match=re.escape(words)):
        palette_png(*args)
