"""Figures of the chapter on discrete-time sliding mode: the switching function at the sampling
instants against its quasi-sliding band (:mod:`dualarm.sliding1d.discrete`)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from dualarm.sliding1d import SlidingRun
from dualarm.views import style

__all__ = ["quasi_sliding_plot"]


def quasi_sliding_plot(runs, bands, titles, t_from: float = 0.0, samples: int = 40) -> Figure:
    """s_n of each run at its sampling instants, one panel per run, with the predicted band.

    Parameters
    ----------
    runs : sequence of SlidingRun
        Position-control runs.
    bands : sequence of (float, float)
        The lower and upper edge of the predicted band of each run [m/s] (a two-sample cycle
        gives its two values, the quasi-sliding band -B and +B).
    titles : sequence of str
        One title per panel.
    t_from : float
        Show ``samples`` samples from this time on [s].
    samples : int
        How many samples each panel shows.
    """
    runs = list(runs)
    if not runs or not all(isinstance(r, SlidingRun) for r in runs):
        raise ValueError("runs must be a non-empty sequence of SlidingRun")
    if not len(bands) == len(titles) == len(runs):
        raise ValueError("runs, bands and titles must have the same length")
    with style.context():
        fig = Figure(figsize=(7.0, 2.1 * len(runs)), layout="constrained")
        axes = fig.subplots(len(runs), 1, squeeze=False)[:, 0]
    for ax, run, (lo, hi), title in zip(axes, runs, bands, titles, strict=True):
        k0 = int(np.searchsorted(run.t, t_from))
        t, s = run.t[k0 : k0 + samples] * 1e3, run.s[k0 : k0 + samples] * 1e3
        ax.plot(t, s, "-", color=style.ROLE["actual"], lw=0.8, alpha=0.6)
        ax.plot(t, s, "o", color=style.ROLE["actual"], ms=3.5, label=r"$s_n$")
        for edge, lab in ((hi, "predicted"), (lo, None)):
            ax.axhline(edge * 1e3, color=style.ROLE["bound"], ls="--", lw=1.1, label=lab)
        ax.axhline(0.0, color=style.ROLE["desired"], lw=0.8)
        ax.set_ylabel(r"$s_n$ [mm/s]")
        ax.set_title(title, fontsize=10)
        ax.legend(loc="upper right", fontsize=8, ncol=2)
    axes[-1].set_xlabel(r"$t_n$ [ms]")
    return fig
