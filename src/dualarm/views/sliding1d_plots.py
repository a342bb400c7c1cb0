"""Figures of the one-degree-of-freedom warm-up (:mod:`dualarm.sliding1d`).

Each function takes one or more :class:`~dualarm.sliding1d.SlidingRun` and returns a
matplotlib Figure in the book style (Okabe-Ito colours, white faces, symbols with units).
:class:`RunPanel1D` is the explorers' panel, built once and redrawn in place for run after run.
"""

from __future__ import annotations

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from dualarm.sliding1d import SlidingRun, guaranteed_precision
from dualarm.sliding1d.model import MODES
from dualarm.views import style
from dualarm.views.png_dashboards import canvas_png

__all__ = ["phase_plane", "position_time_plots", "force_time_plots", "run_panel", "RunPanel1D"]

#: The explorers' panel: its size and resolution (a PNG in the page).
PANEL_SIZE = (8.0, 3.2)  # in
PANEL_DPI = 72
#: The sliding line s = 0 and the bounds (boundary layer, guaranteed precision) of the figures.
_SLIDING_LINE = {"color": style.ROLE["desired"], "lw": 1.2}
_BOUND = {"color": style.ROLE["bound"], "ls": "--", "lw": 1.0}


def _figure(nrows: int, ncols: int = 1, width: float = 7.0, height: float = 2.2, **kw):
    with style.context():
        fig = Figure(figsize=(width, height * nrows), layout="constrained")
        axes = fig.subplots(nrows, ncols, squeeze=False, **kw)
    return fig, axes


def _phase_range(e_mm: np.ndarray) -> tuple[float, float]:
    """The phase plane's e range [mm]: the runs' errors and at least +-1 mm, padded by 8 %."""
    lo, hi = min(e_mm.min(), -1.0), max(e_mm.max(), 1.0)
    pad = 0.08 * (hi - lo)
    return lo - pad, hi + pad


def _draw_phase(ax, runs, labels) -> None:
    g = runs[0].case.gains
    e_lo, e_hi = _phase_range(np.concatenate([r.e for r in runs]) * 1e3)
    e_line = np.linspace(e_lo, e_hi, 2)
    ax.plot(e_line, -g.lam * e_line, **_SLIDING_LINE, label=r"$s = 0$")
    if g.switching == "sat":
        for sign in (1, -1):
            ax.plot(
                e_line,
                -g.lam * e_line + sign * g.Delta * 1e3,
                **_BOUND,
                label=r"$s = \pm\Delta$" if sign > 0 else None,
            )
    for k, (r, lab) in enumerate(zip(runs, labels, strict=True)):
        color = style.OKABE_ITO[("blue", "vermillion", "bluish_green", "orange")[k % 4]]
        ax.plot(r.e * 1e3, r.e_dot * 1e3, color=color, lw=1.4, label=lab)
        ax.plot(r.e[0] * 1e3, r.e_dot[0] * 1e3, "o", color=color, ms=5)
    ax.set_xlim(e_lo, e_hi)
    ax.set_xlabel(r"$e = x - x_d$ [mm]")
    ax.set_ylabel(r"$\dot e$ [mm/s]")


def phase_plane(runs, labels=None) -> Figure:
    """The phase plane (e, e'): trajectories of ``runs``, the sliding line e' = -lambda e
    (s = 0) and, with sat, the boundary layer s = +-Delta. Dots mark the starts.

    Parameters
    ----------
    runs : SlidingRun or sequence of SlidingRun
        Position-control runs with the same gains.
    labels : sequence of str, optional
        One per run (default: the initial error).
    """
    runs = [runs] if isinstance(runs, SlidingRun) else list(runs)
    if not runs:
        raise ValueError("runs must hold at least one SlidingRun")
    if labels is None:
        labels = [f"$e(0)$ = {r.e[0] * 1e3:.0f} mm" for r in runs]
    fig, ax = _figure(1, height=4.0, width=6.5)
    _draw_phase(ax[0, 0], runs, labels)
    g = runs[0].case.gains
    ax[0, 0].legend(loc="upper right", fontsize=9)
    ax[0, 0].set_title(rf"phase plane, $\lambda$ = {g.lam:g} 1/s, {g.switching}", fontsize=11)
    return fig


def position_time_plots(run: SlidingRun, t_reach: float | None = None) -> Figure:
    """e(t) with the guaranteed precision +-Delta/lambda, s(t) with +-Delta, and u(t) against
    the equivalent control's trend (a moving average of u over 20 samples)."""
    fig, ax = _figure(3, sharex=True)
    g = run.case.gains
    t = run.t
    a = ax[0, 0]
    a.plot(t, run.e * 1e3, color=style.ROLE["actual"], label="$e$")
    if g.switching == "sat":
        prec = guaranteed_precision(g) * 1e3
        for sign in (1, -1):
            a.axhline(sign * prec, **_BOUND)
        a.plot([], [], **_BOUND, label=r"$\pm\Delta/\lambda$")
    a.set_ylabel(r"$e$ [mm]")
    a.legend(loc="lower right", fontsize=9)
    a = ax[1, 0]
    a.plot(t, run.s, color=style.ROLE["actual"], label="$s$")
    if g.switching == "sat":
        for sign in (1, -1):
            a.axhline(sign * g.Delta, **_BOUND)
    if t_reach is not None and np.isfinite(t_reach):
        a.axvline(t_reach, color=style.ROLE["highlight"], lw=1.2, label=r"bound $t_r$")
        a.legend(loc="lower right", fontsize=9)
    a.set_ylabel(r"$s$ [m/s]")
    a = ax[2, 0]
    a.plot(t, run.u, color=style.OKABE_ITO["sky_blue"], lw=0.8, label="$u$")
    n = min(20, len(t))
    avg = np.convolve(run.u, np.ones(n) / n, mode="same")
    a.plot(t, avg, color=style.ROLE["desired"], lw=1.2, label="$u$, 20-sample mean")
    a.set_ylabel("$u$ [N]")
    a.set_xlabel("$t$ [s]")
    a.legend(loc="upper right", fontsize=9)
    return fig


def force_time_plots(runs, labels=None) -> Figure:
    """Contact force f(t) against f_d, the switching function s_f(t) and the input u(t) of one
    or several force-control runs."""
    runs = [runs] if isinstance(runs, SlidingRun) else list(runs)
    if not runs:
        raise ValueError("runs must hold at least one SlidingRun")
    labels = labels or [f"$K_f$ = {r.case.gains.K_f:g} 1/kg" for r in runs]
    fig, ax = _figure(3, sharex=True)
    for k, (r, lab) in enumerate(zip(runs, labels, strict=True)):
        color = style.OKABE_ITO[("blue", "vermillion", "bluish_green", "orange")[k % 4]]
        ax[0, 0].plot(r.t, r.f, color=color, lw=1.2, label=lab)
        ax[1, 0].plot(r.t, r.s, color=color, lw=1.2)
        ax[2, 0].plot(r.t, r.u, color=color, lw=1.0)
    ax[0, 0].axhline(
        runs[0].case.task.f_d, color=style.ROLE["desired"], ls="--", lw=1.0, label="$f_d$"
    )
    ax[0, 0].set_ylabel("$f$ [N]")
    ax[0, 0].legend(loc="lower right", fontsize=9)
    ax[1, 0].set_ylabel(r"$s_f = K_f \int e_f$ [m/s]")
    ax[2, 0].set_ylabel("$u$ [N]")
    ax[2, 0].set_xlabel("$t$ [s]")
    return fig


def run_panel(run: SlidingRun) -> Figure:
    """One compact panel for the explorers: the phase plane and e(t) (position), or f(t) and
    s_f(t) (force), side by side. No legends (the explorers draw dozens of panels, and text is
    most of the drawing time): the sliding line is black, the bounds dashed purple.

    A new figure each call; the explorers keep a :class:`RunPanel1D` and redraw it instead.
    """
    return RunPanel1D(run.case.task.mode).update(run)


class RunPanel1D:
    """The explorers' panel (:func:`run_panel`) of one mode, built once and redrawn in place.

    :meth:`update` moves the curves, the sliding line, the bounds and the axis limits of the
    figure built at the first call; :meth:`png` renders it (Agg, 72 dpi). The
    layout is recomputed at every render, since the tick labels change with the run; a redraw
    still costs less than half of a new figure saved with ``savefig`` (0.12-0.13 s against
    0.26-0.27 s of CPU per panel here), as the figure, its axes and its labels are made once.

    Parameters
    ----------
    mode : str
        One of ``dualarm.sliding1d.model.MODES``: ``"position"`` (phase plane, e(t)), or a
        force mode (f(t), s_f(t)).

    Attributes
    ----------
    figure : matplotlib Figure
    """

    def __init__(self, mode: str) -> None:
        if mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {mode!r}")
        self.mode = mode
        with style.context():
            fig = Figure(figsize=PANEL_SIZE, dpi=PANEL_DPI, layout="constrained")
            FigureCanvasAgg(fig)
            ax = fig.subplots(1, 2, squeeze=False)
        self.figure = fig
        self._a, self._b = a, b = ax[0, 0], ax[0, 1]
        if mode == "position":
            (self._sliding,) = a.plot([], [], **_SLIDING_LINE, label="$s = 0$")
            self._layer = [a.plot([], [], **_BOUND)[0] for _ in (1, -1)]
            (self._path,) = a.plot([], [], color=style.OKABE_ITO["blue"], lw=1.4)
            (self._start,) = a.plot([], [], "o", color=style.OKABE_ITO["blue"], ms=5)
            a.set_xlabel(r"$e = x - x_d$ [mm]")
            a.set_ylabel(r"$\dot e$ [mm/s]")
            (self._e,) = b.plot([], [], color=style.ROLE["actual"], label="$e$")
            self._band = [b.axhline(0.0, **_BOUND) for _ in (1, -1)]
            b.set_ylabel("$e$ [mm]")
        else:
            (self._f,) = a.plot([], [], color=style.ROLE["actual"], lw=1.0, label="$f$")
            self._f_d = a.axhline(0.0, color=style.ROLE["desired"], ls="--", lw=1.0, label="$f_d$")
            a.set_ylabel("$f$ [N]")
            a.set_xlabel("$t$ [s]")
            (self._s,) = b.plot([], [], color=style.ROLE["actual"], lw=1.0)
            b.set_ylabel(r"$s_f$ [m/s]")
        b.set_xlabel("$t$ [s]")

    def update(self, run: SlidingRun) -> Figure:
        """Show ``run`` (of this panel's mode); returns the figure."""
        if not isinstance(run, SlidingRun):
            raise TypeError(f"run must be a SlidingRun, got {type(run).__name__}")
        mode = run.case.task.mode
        if (mode == "position") != (self.mode == "position"):  # the force modes share a panel
            raise ValueError(f"run is a {mode} run; this panel shows {self.mode} runs")
        a, b = self._a, self._b
        if self.mode == "position":
            g = run.case.gains
            e, e_dot = run.e * 1e3, run.e_dot * 1e3
            e_lo, e_hi = _phase_range(e)
            e_line = np.array([e_lo, e_hi])
            self._sliding.set_data(e_line, -g.lam * e_line)
            sat = g.switching == "sat"
            prec = guaranteed_precision(g) * 1e3 if sat else 0.0
            for sign, layer, band in zip((1, -1), self._layer, self._band, strict=True):
                layer.set_visible(sat)
                band.set_visible(sat)
                layer.set_data(e_line, -g.lam * e_line + sign * g.Delta * 1e3)
                band.set_ydata([sign * prec] * 2)
            self._path.set_data(e, e_dot)
            self._start.set_data(e[:1], e_dot[:1])
            self._e.set_data(run.t, e)
            a.set_xlim(e_lo, e_hi)
            a.relim(visible_only=True)
            a.autoscale_view(scalex=False)
        else:
            self._f.set_data(run.t, run.f)
            self._f_d.set_ydata([run.case.task.f_d] * 2)
            self._s.set_data(run.t, run.s)
            a.relim(visible_only=True)
            a.autoscale_view()
        b.relim(visible_only=True)
        b.autoscale_view()
        return self.figure

    def png(self) -> bytes:
        """The figure as PNG (one Agg render; the layout is recomputed for the new labels)."""
        canvas = self.figure.canvas
        canvas.draw()
        return canvas_png(canvas)
