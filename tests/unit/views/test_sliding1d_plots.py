"""The figures of the one-degree-of-freedom warm-up (dualarm.views.sliding1d_plots)."""

from __future__ import annotations

from dataclasses import replace

import pytest

from dualarm.sliding1d import contact_case, free_motion_case, simulate_1d
from dualarm.views.sliding1d_plots import (
    RunPanel1D,
    force_time_plots,
    phase_plane,
    position_time_plots,
    run_panel,
)


@pytest.fixture(scope="module")
def runs():
    pos = simulate_1d(free_motion_case(), 0.6)
    force = simulate_1d(contact_case(), 0.2)
    return pos, force


def _labelled(fig):
    assert fig.get_facecolor()[:3] == (1.0, 1.0, 1.0)
    for ax in fig.axes:
        assert "[" in ax.get_ylabel(), ax.get_ylabel()  # a unit on every y axis


def test_figures_have_units_and_white_faces(runs):
    pos, force = runs
    for fig in (phase_plane([pos]), position_time_plots(pos, 0.3), force_time_plots(force)):
        _labelled(fig)
    _labelled(run_panel(pos))
    _labelled(run_panel(force))
    assert "[mm]" in phase_plane(pos).axes[0].get_xlabel()
    with pytest.raises(ValueError, match="runs"):
        phase_plane([])


def _pixels(png: bytes):
    import io

    import numpy as np
    import PIL.Image

    return np.asarray(PIL.Image.open(io.BytesIO(png)).convert("RGB"))


def test_a_panel_redrawn_in_place_is_the_panel_drawn_anew(runs):
    """RunPanel1D.update moves the artists of the figure it built for another run: the PNG is
    pixel for pixel the one of a panel built for this run alone (the layout follows the new
    tick labels), in both modes and across sat and sgn (whose bounds it hides)."""
    pos, force = runs
    sgn_gains = replace(pos.case.gains, switching="sgn")
    sgn = simulate_1d(replace(free_motion_case(), gains=sgn_gains), 0.6)
    stiff = simulate_1d(replace(contact_case(), gains=replace(force.case.gains, K_f=1.9)), 0.2)
    for first, second in ((pos, sgn), (sgn, pos), (force, stiff)):
        panel = RunPanel1D(first.case.task.mode)
        panel.update(first)
        panel.png()
        panel.update(second)
        fresh = RunPanel1D(second.case.task.mode)
        fresh.update(second)
        assert (_pixels(panel.png()) == _pixels(fresh.png())).all()


def test_a_panel_refuses_a_run_of_the_other_mode(runs):
    pos, force = runs
    with pytest.raises(ValueError, match="force runs"):
        RunPanel1D("force").update(pos)
    with pytest.raises(ValueError, match="mode"):
        RunPanel1D("speed")
    with pytest.raises(TypeError, match="SlidingRun"):
        RunPanel1D("position").update(None)
