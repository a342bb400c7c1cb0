"""The gain explorer: the VSC gains on sliders that re-simulate on release, in a running kernel.

:func:`gain_explorer` (a :class:`GainExplorer`) puts the gains of (22)-(25), the control period,
the initial error and the simulated time on sliders (:data:`~dualarm.views.sliders.SLIDERS`). A
release re-runs :func:`dualarm.simulate` and redraws one dashboard in place: drawn in the browser
by uPlot (:class:`~dualarm.views.live_dashboard.LiveDashboard`: the kernel sends the run's
curves, not a picture), or, where uPlot is not vendored, a matplotlib PNG
(:class:`~dualarm.views.png_dashboards.Dashboard`) with its alt text.

The explorer starts at its base scenario's values (the paper's, by default), marks the paper's
value beside each slider and says in its status line which values are the paper's. The work is
done by a plain function of the slider values, testable without a kernel,
:func:`explorer_update`; it never raises for a bad setting (an invalid value or a diverging run
gives ``ok = False`` and a message).
"""

from __future__ import annotations

import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import ipywidgets as w
import numpy as np
from matplotlib.figure import Figure

from dualarm.base import validate as _validate
from dualarm.base.cold_start import compile_notice
from dualarm.sim.loop import SimResult, simulate, start_run
from dualarm.sim.result import RUNNING, result_from_rows, sample_count
from dualarm.sim.scenario import Scenario, paper_scenario
from dualarm.studies.bounds import measured_reaching_time, reaching_time_bound
from dualarm.views.charts import uplot_vendored
from dualarm.views.explorer_ui import (
    SliderExplorer,
    check_base_scenario,
    check_run,
    full_width,
    reset_button,
    slider_rows,
    slider_widget,
    status_html,
)
from dualarm.views.live_dashboard import CurveStream, LiveDashboard
from dualarm.views.plots import variant_label
from dualarm.views.png_dashboards import ALT, Dashboard
from dualarm.views.sliders import (
    SLIDERS,
    at_paper,
    base_values,
    paper_values,
    scenario_from_values,
    values_note,
)

__all__ = ["ExplorerOutput", "explorer_update", "GainExplorer", "gain_explorer"]


@dataclass
class ExplorerOutput:
    """What one gain-explorer update produced.

    Attributes
    ----------
    values : dict
        The slider values used.
    scenario : Scenario or None
        None when the values were invalid.
    result : SimResult or None
    figure : matplotlib Figure or None
        The dashboard (:class:`~dualarm.views.png_dashboards.Dashboard`); None when it is drawn
        in the browser.
    png : bytes
        The figure as PNG (what the UI shows), empty without a figure.
    message : str
        One line for the reader: which values are the paper's, the run's outcome, t_max (26),
        the measured reaching time, the errors.
    ok : bool
        True when the values were valid and the run completed.
    t_max : float
        Reaching-time bound (26) for the initial error (nan when it could not be computed).
    t_reach : float
        Measured reaching time (first instant inside the boundary layer; inf if never).
    elapsed : float
        Wall time of the simulation and the drawing, s.
    timings : dict
        Wall time to the end of the simulation ("simulate") and in all ("total"), s; for a run
        streamed to the live dashboard "simulate" is the compiled loop's time alone, and
        there are also "first_curve" (from the call to the first slice on its way to the
        page), "decimate" and "send" (summed over the sends) and "bounds" (t_max (26)).
    superseded : bool
        True when a newer release stopped this run between two slices.
    stream : CurveStream or None
        The decimated curves of a run streamed to the live dashboard.
    """

    values: dict
    scenario: Scenario | None = None
    result: SimResult | None = None
    figure: Figure | None = None
    png: bytes = b""
    message: str = ""
    ok: bool = False
    t_max: float = math.nan
    t_reach: float = math.inf
    elapsed: float = 0.0
    timings: dict = field(default_factory=dict)
    superseded: bool = False
    stream: CurveStream | None = None


def _run_summary(result: SimResult, t_max: float, t_reach: float) -> str:
    """The numbers of a run: outcome, t_max, reaching time, errors."""
    head = "completed" if result.success else f"DIVERGED: {result.message}"
    reach = f"{t_reach:.3f} s" if math.isfinite(t_reach) else "not reached"
    half = len(result.t) // 2
    tail = ""
    if result.success:
        e_max = np.abs(result.e_p[half:]).max(axis=0)
        tail = (
            f"; max |e_x| = {e_max[0] * 1e3:.3g} mm, max |e_θ| = {e_max[1] * 1e3:.3g} mrad "
            "over the second half"
        )
    if len(result.t):
        err_fn = np.abs(result.e_f[:, 3])
        tail += f"; max |f_n − f_nd| = {err_fn.max():.3g} N over the run"
        if result.success:
            tail += f", {err_fn[half:].max():.3g} N over the second half"
    note = " (s(0) = 0: no reaching phase)" if t_max == 0.0 else ""
    return (
        f"{head}; t_max (26) = {t_max:.3f} s{note} (a bound for the ideal sgn law to reach"
        f" s = 0); time to enter the layer |s_i| ≤ Δ_i {reach} (sat: not what (26) bounds, and"
        f" that s stays there is observed, not proven){tail}"
    )


def explorer_update(
    values: dict,
    base_scenario: Scenario | None = None,
    *,
    draw: bool = True,
    view: Dashboard | LiveDashboard | None = None,
    title: str = "Gain explorer",
    superseded: Callable[[], bool] | None = None,
) -> ExplorerOutput:
    """Re-simulate with exactly the slider ``values`` and redraw; never raises for bad values.

    Parameters
    ----------
    values : dict
        Slider values (keys of :data:`~dualarm.views.sliders.SLIDERS`; missing keys keep the
        base scenario's values).
    base_scenario : Scenario, optional
        Default: the paper's.
    draw : bool
        Draw the dashboard and its PNG (False: only simulate, e.g. in tests).
    view : Dashboard or LiveDashboard, optional
        Redraw this dashboard in place (what the explorer does); default a new
        :class:`~dualarm.views.png_dashboards.Dashboard`. A
        :class:`~dualarm.views.live_dashboard.LiveDashboard` draws in the browser, so the output
        then has no figure and no PNG. The live dashboard gets the run as it grows: the
        curves after the first slice of the compiled loop (:func:`dualarm.sim.loop.run_in_slices`)
        and then at most every ``SEND_INTERVAL`` (0.1 s), decimated by a
        :class:`~dualarm.views.live_dashboard.CurveStream`, so that the page starts drawing the
        new run after its first slice and completes it like a scope trace.
    title : str
        Head of the figure's title; the gains that differ from the paper's follow it
        (:func:`dualarm.views.plots.variant_label`), then the run's outcome.
    superseded : callable, optional
        Asked between two slices of a run streamed to a live dashboard: True stops the run
        (a newer release took over); the output then has ``superseded`` True and no result.

    Returns
    -------
    ExplorerOutput
    """
    t0 = time.perf_counter()
    base = paper_scenario() if base_scenario is None else base_scenario
    values = {**base_values(base), **dict(values)}
    out = ExplorerOutput(values=values)
    try:
        scenario = scenario_from_values(values, base)
        t_final = float(values["t_final"])
        if not (math.isfinite(t_final) and t_final > 0):
            raise ValueError(f"t_final must be > 0, got {t_final!r}")
    except (ValueError, TypeError) as exc:
        out.message = f"invalid setting: {exc}"
        out.elapsed = time.perf_counter() - t0
        return out
    out.scenario = scenario
    live = draw and isinstance(view, LiveDashboard)
    if not live:  # a streamed run computes t_max (26) after its first slice is on its way
        _bound(out)
    variant = variant_label(scenario)
    head_title = f"{title} ({variant})" if variant else f"{title} (the paper's gains)"
    try:
        if live:
            result = _stream_run(scenario, t_final, view, out, head_title, superseded, t0)
        else:
            result = simulate(scenario, t_final)
            out.timings["simulate"] = time.perf_counter() - t0
    except Exception as exc:  # noqa: BLE001 - shown to the reader instead of raising
        out.message = f"the simulation failed: {type(exc).__name__}: {exc}"
        out.elapsed = time.perf_counter() - t0
        return out
    if result is None:  # a newer release took over
        out.superseded = True
        out.message = "superseded by a newer setting"
        out.elapsed = time.perf_counter() - t0
        return out
    out.result = result
    out.ok = bool(result.success)
    out.t_reach = measured_reaching_time(result)
    note = values_note(values, SLIDERS, paper_values(SLIDERS, base))
    out.message = f"{note}: {_run_summary(result, out.t_max, out.t_reach)}"
    if live:  # the curves are on the page already: the reaching time and the outcome are new
        t1 = time.perf_counter()
        view.show(out.stream.payload(), result, out.t_max, out.t_reach, head_title,
                  complete=True, new_run=False)  # fmt: skip
        out.timings["send"] += time.perf_counter() - t1
    elif draw and len(result.t) > 1:
        view = Dashboard() if view is None else view
        out.figure = view.update(result, out.t_max, out.t_reach, head_title)
        out.png = view.png()
    out.elapsed = time.perf_counter() - t0
    out.timings["total"] = out.elapsed
    return out


#: Least wall time between two sends of a growing run to the page, s: the page redraws eight
#: charts per message (and draws only the newest of those that came in during a redraw), and a
#: slice of a fast run takes a few milliseconds.
SEND_INTERVAL = 0.1

#: Simulated time of a streamed run's first slice, s: short, so that the page gets the new run's
#: first curves a few milliseconds after a release (a few buckets of an 8 s run's 16 ms); the
#: slices after it are :data:`dualarm.sim.slices.SLICE_TIME` long. Where a run is cut into
#: slices changes none of its operations, so the run is the same.
FIRST_SLICE_TIME = 0.05


def _bound(out: ExplorerOutput) -> None:
    """Set ``out.t_max``, the reaching-time bound (26) of ``out.scenario`` (nan when it cannot
    be computed), and its time in ``out.timings["bounds"]``."""
    t1 = time.perf_counter()
    try:
        out.t_max = float(reaching_time_bound(out.scenario).t_max)
    except (ValueError, ArithmeticError, np.linalg.LinAlgError):
        out.t_max = math.nan
    out.timings["bounds"] = time.perf_counter() - t1


def _slices(scenario, t_final):
    """The run of ``scenario`` (its :class:`dualarm.sim.slices.SliceRunner`) after each slice,
    as :func:`dualarm.sim.loop.run_in_slices` runs it, with a first slice of
    :data:`FIRST_SLICE_TIME`."""
    with compile_notice("simulate", "the closed loop of Section IV"):  # its setup compiles too
        run = start_run(scenario, t_final)
        per_slice = run.per_slice
        run.per_slice = min(per_slice, max(1, round(FIRST_SLICE_TIME / run.Ts)))
        going = run.advance()
        run.per_slice = per_slice
    while True:
        yield run
        if not going:
            return
        going = run.advance()


def _stream_run(scenario, t_final, view, out, title, superseded, t0) -> SimResult | None:
    """Run ``scenario`` slice by slice, sending the curves so far to the live ``view`` after
    the first (short) slice and then at most every :data:`SEND_INTERVAL`; None when
    ``superseded()`` said so between two slices. Nothing waits before the first send: t_max
    (26) is computed after it. The rows are decimated only when they are sent (the stream
    decimates each bucket once, whenever it is asked). The times go to ``out.timings``."""
    _, n = sample_count(t_final, float(scenario.Ts))
    stream = out.stream = CurveStream(n, float(scenario.Ts))
    tm = out.timings
    tm.update(simulate=0.0, decimate=0.0, send=0.0)
    sent = -math.inf
    slices = _slices(scenario, t_final)
    while True:
        t1 = time.perf_counter()
        run = next(slices)  # the last one yielded has finished
        t2 = time.perf_counter()
        tm["simulate"] += t2 - t1
        final = int(run.status) != RUNNING
        if not final and superseded is not None and superseded():
            slices.close()
            return None
        if not final and t2 - sent < SEND_INTERVAL:
            continue
        result = result_from_rows(run.out, int(run.rows), int(run.status), run.n, scenario,
                                  copy=False)  # fmt: skip
        stream.extend(result, final=final)
        t3 = time.perf_counter()
        tm["decimate"] += t3 - t2
        if final:
            break
        view.show(stream.payload(), result, out.t_max, math.inf, title, complete=False,
                  new_run="first_curve" not in tm)  # fmt: skip
        sent = time.perf_counter()
        tm["send"] += sent - t3
        if "first_curve" not in tm:
            tm["first_curve"] = sent - t0
            view.flush()  # the first curves leave the kernel before the run goes on
            tm["send"] += time.perf_counter() - sent
            _bound(out)
    if "first_curve" not in tm:  # a run of one slice: it is sent once more, complete
        view.show(stream.payload(), result, out.t_max, math.inf, title, complete=False)
        tm["first_curve"] = time.perf_counter() - t0
    if "bounds" not in tm:
        _bound(out)
    return result  # views of the run's own buffer, which nothing writes any more


def _in_kernel() -> bool:
    """True inside a Jupyter kernel (where a thread's widget changes reach the page)."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with ipywidgets
        return False
    shell = get_ipython()
    return shell is not None and getattr(shell, "kernel", None) is not None


class GainExplorer(SliderExplorer[ExplorerOutput]):
    """The gain explorer (an ipywidgets ``VBox``); see :func:`gain_explorer`.

    Attributes
    ----------
    sliders : dict[str, ipywidgets widget]
        By key of :data:`~dualarm.views.sliders.SLIDERS`, released-only.
    paper : dict
        The paper's value of each slider it sets (:func:`~dualarm.views.sliders.paper_values`).
    image : LiveDashboard or ipywidgets.HTML
        The dashboard, redrawn in place on every update: drawn in the browser by uPlot
        (:class:`~dualarm.views.live_dashboard.LiveDashboard`), or, where uPlot is not vendored
        or ``browser_drawing`` is False, a PNG drawn by matplotlib, with its alt text.
    status : ipywidgets.HTML
        The message of the last update.
    reset_button : ipywidgets.Button
        Back to the start values (the base scenario's; the paper's by default).
    last : ExplorerOutput or None
    background : bool
        A release runs in a thread of its own (:meth:`start_update`); see :func:`gain_explorer`.
    """

    def __init__(
        self,
        base_scenario: Scenario | None = None,
        t_final: float = 8.0,
        run: bool = True,
        browser_drawing: bool | None = None,
        background: bool | None = None,
    ):
        base = paper_scenario() if base_scenario is None else base_scenario
        start = base_values(base, t_final)
        self.paper = paper_values(SLIDERS, base)
        if browser_drawing is None:
            browser_drawing = uplot_vendored()
        self._board = LiveDashboard() if browser_drawing else Dashboard()
        self.background = (
            bool(browser_drawing and _in_kernel()) if background is None else background
        )
        self._generation = 0  # grows with every update: a run of an older one is superseded
        self._worker: threading.Thread | None = None
        super().__init__(
            base,
            start,
            {k: slider_widget(SLIDERS[k], v) for k, v in start.items()},
            reset_button(at_paper(start, self.paper)),
            image_max_width="900px",
            css_class="dualarm-explorer",
            run=run,
            image=self._board if browser_drawing else None,
        )

    def controls(self) -> w.Box:
        rows = slider_rows(self.sliders, SLIDERS, self.paper)
        half = (len(rows) + 1) // 2
        column = {"width": "100%", "max_width": "36em", "min_width": "0", "flex": "1 1 20em"}
        return w.HBox(
            [
                w.VBox(rows[:half], layout=w.Layout(**column)),
                w.VBox(rows[half:] + [self.reset_button], layout=w.Layout(**column)),
            ],
            layout=full_width(flex_flow="row wrap"),
        )

    def compute(self, values: dict, superseded: Callable[[], bool] | None = None) -> ExplorerOutput:
        return explorer_update(values, self.base_scenario, view=self._board, superseded=superseded)

    def _on_change(self, _change) -> None:
        if self._hold:
            return
        if self.background:
            self.start_update()
        else:
            self.update()

    def update(self) -> ExplorerOutput:
        """Re-simulate with the slider values and redraw in place, in this thread (a run in
        flight in the background is superseded first); the output is also kept in ``last``."""
        self._generation += 1
        self.wait()
        return super().update()

    def start_update(self) -> threading.Thread:
        """Re-simulate with the slider values in a thread of its own and return at once: what a
        release does when ``background`` is True. The live dashboard draws the run as its slices
        arrive; a run still in flight is superseded (it stops after its current slice, and its
        output is not kept). :meth:`wait` waits for the run.

        Returns
        -------
        threading.Thread
            The thread of the run.
        """
        self._generation += 1
        generation, values, previous = self._generation, self.values(), self._worker
        self.status.value = "<i>simulating…</i>"

        def superseded() -> bool:
            return self._generation != generation

        def work() -> None:
            if previous is not None:
                previous.join()  # it stops after its current slice: superseded() is True now
            if superseded():
                return
            try:
                out = self.compute(values, superseded)
            except Exception as exc:  # noqa: BLE001 - an error in a thread would go unseen
                self.status.value = status_html(f"the update failed: {exc!r}", False)
                return
            if not out.superseded and not superseded():
                self.show_output(out)

        self._worker = threading.Thread(target=work, name="dualarm-explorer-run", daemon=True)
        self._worker.start()
        return self._worker

    def wait(self, timeout: float | None = None) -> ExplorerOutput | None:
        """Wait for the run in flight (:meth:`start_update`), if any; returns ``last``."""
        worker = self._worker
        if worker is not None and worker is not threading.current_thread():
            worker.join(timeout)
        return self.last

    def alt(self, out: ExplorerOutput) -> str:
        return f"{ALT['dashboard']}. {out.message}"


def gain_explorer(
    base_scenario: Scenario | None = None,
    t_final: float = 8.0,
    run: bool = True,
    browser_drawing: bool | None = None,
    background: bool | None = None,
) -> GainExplorer:
    """An ipywidgets UI to vary the gains of ``base_scenario`` (default: the paper's) and
    re-simulate.

    Parameters
    ----------
    base_scenario : Scenario, optional
        The scenario the sliders start at; the reset button returns to it. Beside each slider
        a mark gives the paper's value (or says that the paper gives none).
    t_final : float
        Start value of the t_final slider, s, in (0, 8].
    run : bool
        Simulate and draw once at construction.
    browser_drawing : bool, optional
        Draw the dashboard in the browser with uPlot (True; the kernel then only simulates and
        sends the curves) or as a matplotlib PNG (False). Default: in the browser whenever
        uPlot is vendored (:func:`dualarm.views.charts.uplot_vendored`).
    background : bool, optional
        Run a release's simulation in a thread of its own (True), so that the kernel answers
        the next release at once and a newer release supersedes a run in flight; the live
        dashboard draws the run as its slices arrive. Default: True in a Jupyter kernel with
        the live dashboard, else False (a release then runs before the call returns).

    Returns
    -------
    GainExplorer
        An ``ipywidgets.VBox``: display it (last line of a cell). Its ``last`` attribute holds
        the latest :class:`ExplorerOutput`.
    """
    check_base_scenario(base_scenario)
    check_run(run)
    t_final = _validate.real(t_final, "t_final", lo=0.0, lo_open=True, hi=SLIDERS["t_final"].hi)
    for name, flag in (("browser_drawing", browser_drawing), ("background", background)):
        if flag is not None and not isinstance(flag, bool):
            raise TypeError(f"{name} must be True, False or None, got {flag!r}")
    return GainExplorer(base_scenario, t_final=t_final, run=run, browser_drawing=browser_drawing,
                        background=background)  # fmt: skip
