"""Figures of the one-degree-of-freedom warm-up (:mod:`dualarm.sliding1d`).

Each function takes one or more :class:`~dualarm.sliding1d.SlidingRun` and returns a
matplotlib Figure in the book style (Okabe-Ito colours, white faces, symbols with units).
"""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dualarm.sliding1d import SlidingRun, guaranteed_precision
from dualarm.views import style

__all__ = ["phase_plane", "position_time_plots", "force_time_plots", "run_panel"]


def _figure(nrows: int, ncols: int = 1, width: float = 7.0, height: float = 2.2, **kw):
    with style.context():
        fig = Figure(figsize=(width, height * nrows), layout="constrained")
        axes = fig.subplots(nrows, ncols, squeeze=False, **kw)
    return fig, axes


def _draw_phase(ax, runs, labels) -> None:
    g = runs[0].case.gains
    e_all = np.concatenate([r.e for r in runs]) * 1e3
    lo, hi = min(e_all.min(), -1.0), max(e_all.max(), 1.0)
    pad = 0.08 * (hi - lo)
    e_line = np.linspace(lo - pad, hi + pad, 2)
    ax.plot(e_line, -g.lam * e_line, color=style.ROLE["desired"], lw=1.2, label=r"$s = 0$")
    if g.switching == "sat":
        for sign in (1, -1):
            ax.plot(
                e_line,
                -g.lam * e_line + sign * g.Delta * 1e3,
                color=style.ROLE["bound"],
                ls="--",
                lw=1.0,
                label=r"$s = \pm\Delta$" if sign > 0 else None,
            )
    for k, (r, lab) in enumerate(zip(runs, labels, strict=True)):
        color = style.OKABE_ITO[("blue", "vermillion", "bluish_green", "orange")[k % 4]]
        ax.plot(r.e * 1e3, r.e_dot * 1e3, color=color, lw=1.4, label=lab)
        ax.plot(r.e[0] * 1e3, r.e_dot[0] * 1e3, "o", color=color, ms=5)
    ax.set_xlim(lo - pad, hi + pad)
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
            a.axhline(sign * prec, color=style.ROLE["bound"], ls="--", lw=1.0)
        a.plot([], [], color=style.ROLE["bound"], ls="--", lw=1.0, label=r"$\pm\Delta/\lambda$")
    a.set_ylabel(r"$e$ [mm]")
    a.legend(loc="lower right", fontsize=9)
    a = ax[1, 0]
    a.plot(t, run.s, color=style.ROLE["actual"], label="$s$")
    if g.switching == "sat":
        for sign in (1, -1):
            a.axhline(sign * g.Delta, color=style.ROLE["bound"], ls="--", lw=1.0)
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
    most of the drawing time): the sliding line is black, the bounds dashed purple."""
    fig, ax = _figure(1, 2, width=8.0, height=3.2)
    a, b = ax[0, 0], ax[0, 1]
    if run.case.task.mode == "position":
        _draw_phase(a, [run], ["trajectory"])
        g = run.case.gains
        b.plot(run.t, run.e * 1e3, color=style.ROLE["actual"], label="$e$")
        if g.switching == "sat":
            prec = guaranteed_precision(g) * 1e3
            for sign in (1, -1):
                b.axhline(sign * prec, color=style.ROLE["bound"], ls="--", lw=1.0)
        b.set_ylabel("$e$ [mm]")
    else:
        a.plot(run.t, run.f, color=style.ROLE["actual"], lw=1.0, label="$f$")
        a.axhline(run.case.task.f_d, color=style.ROLE["desired"], ls="--", lw=1.0, label="$f_d$")
        a.set_ylabel("$f$ [N]")
        a.set_xlabel("$t$ [s]")
        b.plot(run.t, run.s, color=style.ROLE["actual"], lw=1.0)
        b.set_ylabel(r"$s_f$ [m/s]")
    b.set_xlabel("$t$ [s]")
    return fig
