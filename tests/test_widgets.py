"""The gain explorer (dualarm.widgets): its callbacks are plain functions, tested without a kernel.

* ``explorer_update`` re-runs with exactly the slider values (checked on the result's
  scenario), draws the dashboard and reports t_max (26) and the measured reaching time;
* a diverging setting (K_f = 0.2, past the force-loop limit) and an invalid one give a message,
  never an exception;
* the UI: every slider is released-only (``continuous_update=False``), R is on a log scale, a
  slider change re-simulates and replaces the one image in place, and the reset button returns
  to the paper's values with a single re-run;
* the static grid: precomputed panels switched by a slider through a front-end link (so it
  works in the static HTML book without a kernel).
"""

from __future__ import annotations

import math

import ipywidgets as w
import numpy as np
import pytest
from ipywidgets.widgets.widget_link import Link

from dualarm import paper_scenario, reaching_time_bound
from dualarm.widgets import (
    SLIDERS,
    ExplorerOutput,
    base_values,
    explorer_update,
    gain_explorer,
    scenario_from_values,
    static_grid,
)

T_SHORT = 0.5  # s: long enough for the start-up transient, short enough for a quick test

VALUES = {
    "R_f": 500.0,
    "R_p": 300.0,
    "eps": 2.0,
    "Delta_f_scale": 2.0,
    "Delta_p_scale": 0.5,
    "Kf": 0.01,
    "Kp": 10.0,
    "Ts": 0.002,
    "dx": 0.03,
    "dtheta": 0.01,
    "t_final": T_SHORT,
}


def test_base_values_reproduce_the_paper():
    sc = paper_scenario()
    assert scenario_from_values(base_values(sc), sc) == sc
    assert set(base_values()) == set(SLIDERS)


def test_update_reruns_with_exactly_the_slider_values():
    out = explorer_update(VALUES)
    assert isinstance(out, ExplorerOutput)
    assert out.ok, out.message
    sc = out.result.scenario
    assert sc is out.scenario
    g, paper = sc.gains, paper_scenario().gains
    np.testing.assert_array_equal(np.diag(g.R_matrix), [500.0] * 4 + [300.0] * 2)
    assert g.eps == 2.0
    np.testing.assert_array_equal(
        g.Delta_vector, np.r_[paper.Delta_vector[:4] * 2.0, paper.Delta_vector[4:] * 0.5]
    )
    np.testing.assert_array_equal(g.Kf_vector, [0.01] * 4)
    np.testing.assert_array_equal(g.Kp_vector, [10.0] * 2)
    assert sc.Ts == 0.002
    assert tuple(sc.initial_error) == (0.03, 0.01)
    assert out.result.t[-1] == pytest.approx(T_SHORT)
    assert np.diff(out.result.t) == pytest.approx(0.002)
    # The reported t_max is the bound (26) of this scenario; the reaching time is measured.
    assert out.t_max == pytest.approx(reaching_time_bound(sc).t_max)
    assert 0.0 < out.t_reach < T_SHORT
    assert f"{out.t_max:.3f}" in out.message and f"{out.t_reach:.3f}" in out.message
    assert out.png.startswith(b"\x89PNG") and out.figure is not None
    assert len(out.figure.axes) == 8


def test_diverging_setting_shows_the_message():
    out = explorer_update({"Kf": 0.2, "t_final": T_SHORT})
    assert not out.ok
    assert out.result is not None and not out.result.success
    assert "DIVERGED" in out.message and out.result.message in out.message
    assert out.result.scenario.gains.Kf_vector[0] == 0.2


@pytest.mark.parametrize(
    ("values", "word"),
    [({"dx": 2.0}, "initial_error"), ({"Kp": -1.0}, "Kp"), ({"nonsense": 1.0}, "unknown")],
)
def test_invalid_setting_shows_the_message(values, word):
    out = explorer_update(values)
    assert not out.ok and out.result is None
    assert out.message.startswith("invalid setting") and word in out.message


def test_ui_release_reruns_in_place_and_reset():
    ui = gain_explorer(t_final=T_SHORT)
    assert isinstance(ui, w.VBox)
    assert all(not s.continuous_update for s in ui.sliders.values())
    assert isinstance(ui.sliders["R_f"], w.FloatLogSlider)
    assert isinstance(ui.sliders["R_p"], w.FloatLogSlider)
    first, image = ui.last, ui.image
    assert first.ok and image.value == first.png

    ui.sliders["Kp"].value = 12.0  # what a release sends
    assert ui.last is not first
    assert ui.last.result.scenario.gains.Kp == (12.0, 12.0)
    assert ui.image is image and image.value == ui.last.png != first.png
    assert ui.last.values == ui.values()

    ui.sliders["Kf"].value = 0.2
    assert "DIVERGED" in ui.status.value and not ui.last.ok

    runs = []
    original = ui.update
    ui.update = lambda: runs.append(1) or original()
    ui.reset_button.click()
    assert len(runs) == 1
    assert ui.values() == base_values(t_final=T_SHORT)
    assert ui.last.result.scenario == paper_scenario()
    assert ui.last.ok


def test_slider_values_round_trip_exactly():
    ui = gain_explorer(run=False)
    out = ui.set_values({"Ts": 0.00075, "R_f": 1234.5}, update=False)
    assert out is None
    sc = scenario_from_values(ui.values())
    assert sc.Ts == 0.00075 and sc.gains.R_matrix[0, 0] == 1234.5


def test_static_grid_links_slider_and_panels():
    grid = static_grid("Kf", (0.02, 0.2), t_final=T_SHORT)
    assert len(grid.outputs) == 2
    assert grid.outputs[0].ok and not grid.outputs[1].ok
    assert [o.result.scenario.gains.Kf_vector[0] for o in grid.outputs] == [0.02, 0.2]
    assert len(grid.stack.children) == 2
    # The switch is a front-end link (jslink): it needs no kernel in the static book.
    link = grid.link
    assert isinstance(link, Link)
    assert link.source == (grid.selector, "index") and link.target == (grid.stack, "selected_index")
    assert not math.isnan(grid.outputs[0].t_max)
