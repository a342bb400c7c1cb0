"""Precomputed panels switched by sliders in the browser: the explorers of the static book.

Without a kernel (the static HTML book) a slider cannot re-simulate. These widgets precompute
a few runs when the chapter runs and switch between their panels with front-end links
(``jslink``), which the static page keeps working:

* :func:`static_grid`: runs along one gain-explorer slider
  (:data:`~dualarm.views.sliders.SLIDERS`), each panel the dashboard and the status line of
  :func:`~dualarm.views.gain_explorer.explorer_update`;
* :func:`reaching_grid`: reaching runs on an R x eps grid, each panel the figure and the
  status line of :func:`~dualarm.views.reaching_explorer.reaching_update`.

Both start at the panel of the base scenario's values (the paper's, by default) when the grid
holds them, and mark the paper's value beside each slider. Each panel's image carries alt text.
A long grid can report its progress through a ``progress(done, total)`` callback (for example
:func:`dualarm.views.progress.progress_bar`), as the core's batch functions do.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import ipywidgets as w

from dualarm.base import validate as _validate
from dualarm.sim.scenario import Scenario, paper_scenario
from dualarm.views.explorer_ui import (
    check_base_scenario,
    check_grid_size,
    full_width,
    grid_values,
    panel,
    slider_row,
)
from dualarm.views.gain_explorer import ExplorerOutput, explorer_update
from dualarm.views.png_dashboards import ALT, Dashboard, ReachingView
from dualarm.views.reaching_explorer import ReachingOutput, reaching_update
from dualarm.views.sliders import (
    REACHING_SLIDERS,
    SLIDERS,
    SliderSpec,
    base_values,
    paper_values,
    reaching_base,
    slider_mark,
)

__all__ = ["StaticGrid", "static_grid", "ReachingStaticGrid", "reaching_grid"]


def _start_index(grid: list[float], value: float) -> int:
    """The index of ``value`` in ``grid`` (to a relative 1e-9), else 0."""
    for i, v in enumerate(grid):
        if math.isclose(v, value, rel_tol=1e-9, abs_tol=1e-12):
            return i
    return 0


def _selector(spec: SliderSpec, grid: list[float], index: int) -> w.SelectionSlider:
    return w.SelectionSlider(
        options=[(format(v, spec.fmt), v) for v in grid],
        index=index,
        description=spec.label,
        continuous_update=True,
        style={"description_width": "11em"},
        layout=full_width(max_width="32em"),
    )


def _check_progress(progress) -> None:
    if progress is not None and not callable(progress):
        raise TypeError(
            f"progress must be a callable progress(done, total) or None, got {progress!r}"
        )


class StaticGrid(w.VBox):
    """Precomputed explorer panels along one slider; see :func:`static_grid`.

    Attributes
    ----------
    selector : ipywidgets.SelectionSlider
        Picks a value; its ``index`` is linked in the browser to ``stack.selected_index``.
    stack : ipywidgets.Stack
        One panel (status line and dashboard image) per value.
    link : ipywidgets.Link
        The front-end link (works in the static HTML page, no kernel needed).
    outputs : list[ExplorerOutput]
    """

    def __init__(
        self,
        key: str,
        grid: list[float],
        base_scenario: Scenario | None,
        t_final: float,
        progress: Callable[[int, int], object] | None = None,
    ):
        spec = SLIDERS[key]
        view = Dashboard(relayout=True)  # one figure, each panel as it would be drawn anew
        self.outputs: list[ExplorerOutput] = []
        for i, v in enumerate(grid):
            title = f"Precomputed {spec.label} grid, panel {i + 1} of {len(grid)}"
            self.outputs.append(
                explorer_update({key: v, "t_final": t_final}, base_scenario, view=view, title=title)
            )
            if progress is not None:
                progress(i + 1, len(grid))
        base = paper_scenario() if base_scenario is None else base_scenario
        start = _start_index(grid, base_values(base, t_final)[key])
        panels = [panel(o.message, o.ok, o.png, ALT["dashboard"]) for o in self.outputs]
        self.stack = w.Stack(panels, selected_index=start, layout=full_width())
        self.selector = _selector(spec, grid, start)
        self.link = w.jslink((self.selector, "index"), (self.stack, "selected_index"))
        mark = slider_mark(key, SLIDERS, paper_values(SLIDERS, base))
        super().__init__([slider_row(self.selector, mark), self.stack], layout=full_width())
        self.add_class("dualarm-static-grid")


def static_grid(
    key: str,
    grid,
    base_scenario: Scenario | None = None,
    t_final: float = 8.0,
    progress: Callable[[int, int], object] | None = None,
) -> StaticGrid:
    """Precomputed runs along one slider ``key`` (values ``grid``), switched in the browser.

    Every other value stays at ``base_scenario``'s (default: the paper's). The switch is a
    front-end link, so it keeps working in the static HTML book, where no kernel can re-run a
    simulation; each panel shows the dashboard and the status line of
    :func:`~dualarm.views.gain_explorer.explorer_update`. The slider starts at the base scenario's
    value when ``grid`` holds it (else at the first value); a mark beside it gives the paper's.

    Parameters
    ----------
    key : str
        A key of :data:`~dualarm.views.sliders.SLIDERS`.
    grid : sequence of float
        1 to :data:`~dualarm.views.explorer_ui.MAX_PANELS` finite values.
    base_scenario : Scenario, optional
    t_final : float
        Simulated time of each run, s, in (0, 8].
    progress : callable, optional
        ``progress(done, total)`` after each run.
    """
    if not isinstance(key, str) or key not in SLIDERS:
        raise (TypeError if not isinstance(key, str) else ValueError)(
            f"key must be one of {list(SLIDERS)}, got {key!r}"
        )
    check_grid_size("grid", grid)
    grid = grid_values(grid, "grid")
    check_base_scenario(base_scenario)
    t_final = _validate.real(t_final, "t_final", lo=0.0, lo_open=True, hi=SLIDERS["t_final"].hi)
    _check_progress(progress)
    return StaticGrid(key, grid, base_scenario, t_final, progress)


class ReachingStaticGrid(w.VBox):
    """Precomputed reaching runs on an R x eps grid; see :func:`reaching_grid`.

    Attributes
    ----------
    R_selector, eps_selector : ipywidgets.SelectionSlider
    stack : ipywidgets.Stack
        One child per R scale, itself a ``Stack`` with one panel per eps.
    links : list of ipywidgets.Link
        Front-end links: R selector -> ``stack``, eps selector -> every inner stack.
    outputs : list of list of ReachingOutput
        ``outputs[i][j]`` for ``R_scale[i]``, ``eps[j]``, each with its own PNG; their
        ``figure`` is the grid's one figure, which shows the last run.
    """

    def __init__(
        self,
        R_scale: list[float],
        eps: list[float],
        base_scenario: Scenario,
        Delta_scale: float,
        progress: Callable[[int, int], object] | None = None,
    ):
        self.outputs: list[list[ReachingOutput]] = []
        done, total = 0, len(R_scale) * len(eps)
        view = ReachingView()  # one figure, redrawn for each panel as it would be drawn anew
        for r in R_scale:
            row = []
            for e in eps:
                values = {"R_scale": r, "eps": e, "Delta_scale": Delta_scale}
                row.append(reaching_update(values, base_scenario, view=view))
                done += 1
                if progress is not None:
                    progress(done, total)
            self.outputs.append(row)
        start_r = _start_index(R_scale, 1.0)
        start_e = _start_index(eps, base_scenario.gains.eps)
        inner = [
            w.Stack(
                [panel(o.message, o.ok, o.png, ALT["reaching"], "760px") for o in row],
                selected_index=start_e,
                layout=full_width(),
            )
            for row in self.outputs
        ]
        self.stack = w.Stack(inner, selected_index=start_r, layout=full_width())
        self.R_selector = _selector(REACHING_SLIDERS["R_scale"], R_scale, start_r)
        self.eps_selector = _selector(REACHING_SLIDERS["eps"], eps, start_e)
        self.links = [w.jslink((self.R_selector, "index"), (self.stack, "selected_index"))]
        self.links += [w.jslink((self.eps_selector, "index"), (s, "selected_index")) for s in inner]
        paper = paper_values(REACHING_SLIDERS, base_scenario)
        rows = [
            slider_row(self.R_selector, slider_mark("R_scale", REACHING_SLIDERS, paper)),
            slider_row(self.eps_selector, slider_mark("eps", REACHING_SLIDERS, paper)),
        ]
        super().__init__([*rows, self.stack], layout=full_width())
        self.add_class("dualarm-reaching-grid")


def reaching_grid(
    R_scale=(0.5, 1.0, 2.0),
    eps=(0.1, 1.0, 10.0, 100.0),
    base_scenario: Scenario | None = None,
    Delta_scale: float = 1.0,
    progress: Callable[[int, int], object] | None = None,
) -> ReachingStaticGrid:
    """Reaching runs precomputed on an R x eps grid, switched by two sliders in the browser.

    One :func:`~dualarm.views.reaching_explorer.reaching_update` per pair (``R_scale[i]``,
    ``eps[j]``); the two selection sliders are linked to the panels in the front end
    (``jslink``), so they keep working in the static HTML book, where no kernel can
    re-simulate. The sliders start at the base scenario's values (R x 1 and its eps) where the
    grid holds them; a mark beside each gives the paper's value.

    Parameters
    ----------
    R_scale, eps : sequences of float in (0, inf)
        The grid: factors on the base R, and values of epsilon. At most
        :data:`~dualarm.views.explorer_ui.MAX_PANELS` pairs.
    base_scenario : Scenario, optional
        Default :func:`~dualarm.views.sliders.reaching_base`.
    Delta_scale : float in (0, inf)
        Factor on the base Delta, the same for every panel.
    progress : callable, optional
        ``progress(done, total)`` after each run.
    """
    check_grid_size("R_scale x eps", R_scale, eps)
    R_scale = grid_values(R_scale, "R_scale", positive=True)
    eps = grid_values(eps, "eps", positive=True)
    check_base_scenario(base_scenario)
    Delta_scale = _validate.real(Delta_scale, "Delta_scale", lo=0.0, lo_open=True, hi_open=True)
    _check_progress(progress)
    return ReachingStaticGrid(R_scale, eps, reaching_base(base_scenario), Delta_scale, progress)
