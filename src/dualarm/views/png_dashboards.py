"""The explorers' figures drawn in the kernel with matplotlib, redrawn in place as PNG.

Two figures, each built once and then redrawn by moving its artists (no new figure), so that
a slider release costs a fraction of drawing anew:

* :class:`Dashboard`, the gain explorer's 4 x 2 panels (Figs. 3-8 of the paper) where uPlot is
  not vendored, and the panels of the precomputed grids (:mod:`dualarm.views.static_grids`);
  :func:`dashboard` draws one new. After its first draw it keeps its layout and pictures of
  its legends;
* :class:`ReachingView`, the reaching explorer's ||s(t)|| against the envelope (28) and t_max
  (26) (:func:`dualarm.views.plots.reaching_phase`), and the panels of the reaching grid. It
  lays out every redraw, as its legend's numbers change: a redraw is the figure drawn anew.

:func:`canvas_png` and :func:`figure_png` turn a figure into PNG bytes, and :func:`palette_png`
makes a PNG that a page stores a third of the size; :data:`ALT` holds the alt text that goes
with each figure wherever its PNG is shown.
"""

from __future__ import annotations

import io
import math
from dataclasses import replace

import numpy as np
import PIL.Image
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.ticker import MaxNLocator

from dualarm.base import validate as _validate
from dualarm.sim.loop import SimResult
from dualarm.studies.bounds import ReachingBound, reaching_envelope
from dualarm.views import style
from dualarm.views.charts import DASHBOARD_ALT
from dualarm.views.plots import reaching_phase, variant_label

__all__ = [
    "ALT",
    "Dashboard",
    "dashboard",
    "ReachingView",
    "canvas_png",
    "figure_png",
    "palette_png",
]

#: Alt text of the figures, by kind: ``"dashboard"`` (:class:`Dashboard`), ``"reaching"``
#: (:class:`ReachingView`). A panel adds its run's status line to it.
ALT = {
    "dashboard": DASHBOARD_ALT,
    "reaching": "Norm of the switching function ||s(t)|| during the reaching phase against the "
    "envelope (28), with the bound t_max of (26) and the measured reaching time marked",
}


def _decimated(result: SimResult, step: int) -> SimResult:
    if step == 1:
        return result
    keep = {"t", "q", "qd", "p", "p_des", "f", "f_des", "s", "tau", "int_ef", "constraint_residual"}
    return replace(result, **{k: getattr(result, k)[::step] for k in keep})


def _autoscale(ax) -> None:
    ax.relim(visible_only=True)
    ax.autoscale_view()


def _vline(ax, **kw):
    """A vertical line to move with ``set_xdata`` (visible once it has a finite place)."""
    return ax.axvline(0.0, **kw)


def _place_vline(line, t: float) -> None:
    ok = math.isfinite(t) and t > 0
    line.set_visible(ok)
    if ok:
        line.set_xdata([t, t])


class Dashboard:
    """The gain explorer's figure (4 x 2 panels), built once and redrawn in place.

    Tracking errors e_x, e_theta with the precision band +-Delta_i/K_p,i (Fig. 3); internal
    force (Fig. 4); contact force f_n against f_nd (Fig. 5); switching functions s_i / Delta_i
    with the boundary layer +-1, t_max (26) and the measured reaching time (Fig. 6); the torques
    of both robots (Figs. 7-8). :meth:`update` only moves the artists (``set_data``, axis
    limits, the title): no new figure. :meth:`png` renders it (Agg, 72 dpi).

    Parameters
    ----------
    relayout : bool
        Lay out every render, as a new figure would be (what a precomputed grid does: each
        panel is then the figure drawn anew for its run). Default False, for the live
        explorer: after the first render the layout is kept and the legends become pictures
        of themselves, which halves a redraw (about 0.17 against 0.33 s of CPU here), but the
        labels stay where the first run's tick labels put them, so a run whose tick labels
        are much wider (a diverged run's torques) may push its axis label off the figure.

    Attributes
    ----------
    figure : matplotlib Figure
    """

    def __init__(self, relayout: bool = False) -> None:
        if not isinstance(relayout, bool):
            raise TypeError(f"relayout must be True or False, got {relayout!r}")
        self.relayout = relayout
        with style.context():
            fig = Figure(figsize=(10.0, 9.0), dpi=72, layout="constrained")
            FigureCanvasAgg(fig)
            ax = fig.subplots(4, 2, sharex=True)
            self.figure, self._ax = fig, ax
            self._lines: dict[str, list] = {}
            L = self._lines
            L["e"], L["band"] = [], []
            for k, lab in enumerate(("$e_x$ [mm]", r"$e_\theta$ [mrad]")):
                a = ax[0, k]
                L["e"] += a.plot([], [], color=style.ROLE["actual"])
                L["band"] += [
                    a.axhline(sgn, color=style.ROLE["bound"], ls="--", lw=1.0) for sgn in (1, -1)
                ]
                a.set_ylabel(lab)
            a = ax[1, 0]
            labels = (r"$f_{int,x}$ [N]", r"$f_{int,y}$ [N]", r"$m_{int,z}$ [N m]")
            L["fint"] = [a.plot([], [], label=lab, lw=1.2)[0] for lab in labels]
            a.set_ylabel("internal force [N, N m]")
            a.legend(loc="upper right", fontsize=8, ncols=3, framealpha=1.0)
            a = ax[1, 1]
            L["fn"] = a.plot([], [], color=style.ROLE["actual"], label="$f_n$")
            L["fn"] += a.plot(
                [], [], color=style.ROLE["desired"], ls="--", lw=1.2, label="$f_{nd}$"
            )
            a.set_ylabel("$f_n$ [N]")
            a.legend(loc="upper right", fontsize=8, framealpha=1.0)
            L["s"], L["tmax"], L["treach"] = [], [], []
            for col, idx, name in ((0, range(4), "f"), (1, range(4, 6), "p")):
                a = ax[2, col]
                L["s"] += [
                    a.plot([], [], lw=1.0, label=f"$s_{{{name},{k % 4 + 1}}}$")[0] for k in idx
                ]
                for sgn in (1, -1):
                    a.axhline(sgn, color=style.ROLE["bound"], ls="--", lw=1.0)
                L["tmax"].append(
                    _vline(a, color=style.ROLE["desired"], ls="-.", lw=1.0, label="$t_{max}$ (26)")
                )
                L["treach"].append(
                    _vline(a, color=style.OKABE_ITO["bluish_green"], lw=1.0, label="reached")
                )
                a.set_ylabel(rf"$s_{{{name},i}} / \Delta_i$ [1]")
                a.legend(loc="upper right", fontsize=7, ncols=3, framealpha=1.0)
                for line in (L["tmax"][-1], L["treach"][-1]):
                    line.set_visible(False)  # (after the legend took its handles)
            L["tau"] = []
            for col in (0, 1):
                a = ax[3, col]
                L["tau"] += [
                    a.plot([], [], lw=1.0, label=rf"$\tau_{{{col + 1}{j + 1}}}$")[0]
                    for j in range(3)
                ]
                a.set_ylabel(f"robot {col + 1} τ [N m]")
                a.set_xlabel("t [s]")
                # at most six time ticks: a run stopped within milliseconds has labels such as
                # 0.0015 that would run into each other at the automatic count
                a.xaxis.set_major_locator(MaxNLocator(nbins=5))
                a.legend(loc="upper right", fontsize=8, ncols=3, framealpha=1.0)
            # wrapped to the figure's width: a diverged run's message is longer than a line
            self._title = fig.suptitle("", fontsize=11, wrap=True)
        self._laid_out = False

    def update(
        self,
        result: SimResult,
        t_max: float = math.nan,
        t_reach: float = math.inf,
        title: str = "Gain explorer",
    ) -> Figure:
        """Show ``result`` (with t_max (26) and the measured reaching time); returns the figure.

        ``title`` heads the figure, followed by whether the run completed.
        """
        g = result.scenario.gains
        # At most ~2000 points per curve: the image looks the same and draws several times faster.
        result = _decimated(result, max(1, len(result.t) // 2000))
        t, L = result.t, self._lines
        prec = g.precision_band * 1e3
        for k in range(2):
            L["e"][k].set_data(t, result.e_p[:, k] * 1e3)
            L["band"][2 * k].set_ydata([prec[k]] * 2)
            L["band"][2 * k + 1].set_ydata([-prec[k]] * 2)
        for k in range(3):
            L["fint"][k].set_data(t, result.f[:, k])
        L["fn"][0].set_data(t, result.f[:, 3])
        L["fn"][1].set_data(t, result.f_des[:, 3])
        sn = result.s / g.Delta_vector
        for k in range(6):
            L["s"][k].set_data(t, sn[:, k])
        for line in L["tmax"]:
            _place_vline(line, t_max)
        for line in L["treach"]:
            _place_vline(line, t_reach)
        for j in range(6):
            L["tau"][j].set_data(t, result.tau[:, j])
        t_end = float(t[-1]) if len(t) > 1 and t[-1] > 0 else 1.0
        self._ax[0, 0].set_xlim(0.0, t_end)  # shared by every panel
        for a in self._ax.flat:
            _autoscale(a)
        outcome = "completed" if result.success else result.message
        self._title.set_text(f"{title}:\n{outcome}")  # two lines for every run (see png)
        return self.figure

    def png(self) -> bytes:
        """The figure as PNG. The layout is computed at the first call, then kept (unless
        ``relayout``)."""
        canvas = self.figure.canvas
        canvas.draw()  # one Agg render (savefig would render twice and re-encode slower)
        if not self._laid_out and not self.relayout:
            self.figure.set_layout_engine("none")
            self._freeze_legends(canvas)
            self._laid_out = True
        return canvas_png(canvas)

    def _freeze_legends(self, canvas: FigureCanvasAgg) -> None:
        """Replace every legend by a picture of itself (its text never changes, and laying
        out six legends is a quarter of a redraw). Legends are opaque, so the picture holds
        no trace of the curves behind them."""
        pixels = np.asarray(canvas.buffer_rgba())
        height = pixels.shape[0]
        renderer = canvas.get_renderer()
        for ax in self._ax.flat:
            leg = ax.get_legend()
            if leg is None:
                continue
            box = leg.get_window_extent(renderer)
            x0, x1 = int(math.floor(box.x0)), int(math.ceil(box.x1))
            y0, y1 = int(math.floor(box.y0)), int(math.ceil(box.y1))
            crop = pixels[height - y1 : height - y0, x0:x1].copy()
            self.figure.figimage(crop, xo=x0, yo=y0, origin="upper", zorder=10)
            leg.set_visible(False)


def dashboard(
    result: SimResult,
    t_max: float = math.nan,
    t_reach: float = math.inf,
    title: str = "Gain explorer",
) -> Figure:
    """One new figure with the quantities of Figs. 3-8 for the explorer (4 x 2 panels).

    See :class:`Dashboard`, which the explorer keeps and redraws in place.
    """
    return Dashboard().update(result, t_max, t_reach, title)


def figure_png(fig: Figure, dpi: float = 72) -> bytes:
    """A matplotlib figure as PNG bytes (``savefig``, at ``dpi``)."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


def canvas_png(canvas: FigureCanvasAgg) -> bytes:
    """The Agg canvas's last render as PNG (fast zlib level: the image is sent, not archived)."""
    buf = io.BytesIO()
    w_px, h_px = canvas.get_width_height(physical=True)
    img = PIL.Image.frombuffer("RGBA", (w_px, h_px), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    img.convert("RGB").save(buf, format="png", compress_level=1)
    return buf.getvalue()


def palette_png(png: bytes, colours: int = 256) -> bytes:
    """``png`` re-encoded with a palette of at most ``colours`` colours and zlib's best
    compression, for an image that a page stores (a precomputed panel).

    The book's charts are lines and text on a plain background: a few hundred distinct
    colours, nearly all of them the anti-aliased edges. Median cut without dithering keeps the
    background, the grid, the text and each line's own colour (to 1 of 255) and gives the edges
    the nearest colour of the palette; on the paper's dashboard the mean error is 0.09 of 255
    per channel and the file about a third of the size of :func:`canvas_png`'s. It costs about
    0.1 s of CPU per dashboard, so a live redraw, shown once and never stored, is sent as
    :func:`canvas_png` made it.

    Parameters
    ----------
    png : bytes
        A PNG image.
    colours : int
        Size of the palette, in [2, 256].
    """
    if not isinstance(png, bytes | bytearray):
        raise TypeError(f"png must be the bytes of a PNG image, got {type(png).__name__}")
    colours = _validate.integer(colours, "colours", lo=2, hi=256)
    try:
        img = PIL.Image.open(io.BytesIO(png))
        img.load()
    except (OSError, SyntaxError, ValueError) as err:
        raise ValueError(f"png must be the bytes of a PNG image: {err}") from None
    if img.format != "PNG":
        raise ValueError(f"png must be the bytes of a PNG image, got a {img.format} image")
    quantized = img.convert("RGB").quantize(
        colours, method=PIL.Image.Quantize.MEDIANCUT, dither=PIL.Image.Dither.NONE
    )
    buf = io.BytesIO()
    quantized.save(buf, format="png", optimize=True)
    return buf.getvalue()


class ReachingView:
    """The reaching explorer's figure (:func:`dualarm.views.plots.reaching_phase`), drawn
    once and then redrawn in place: :meth:`update` moves the curves, the two vertical lines
    and the legend's numbers and rescales the axes as the figure drawn anew would, and
    :meth:`png` renders it (Agg, 72 dpi) with its layout recomputed, since the legend's numbers
    and the tick labels change from run to run. A redraw is the figure drawn anew for that run.

    Attributes
    ----------
    figure : matplotlib Figure
    """

    def __init__(self) -> None:
        self.figure: Figure | None = None

    def update(self, result: SimResult, bound: ReachingBound, t_reach: float) -> Figure:
        """Show ``result`` against ``bound`` (t_max (26), envelope (28)); returns the figure."""
        if self.figure is None:
            with style.context():
                fig = Figure(figsize=(7.0, 3.6), dpi=72, layout="constrained")
                FigureCanvasAgg(fig)
                ax = fig.subplots()
            # The first draw is the book's figure itself; later ones move its artists.
            reaching_phase(result, bound, t_reach if math.isfinite(t_reach) else None, ax=ax)
            self.figure, self._ax = fig, ax
            self._lines = list(ax.get_lines())
            if len(self._lines) == 4:  # no reaching-time line yet: add a hidden one
                line = ax.axvline(0.0, color=style.OKABE_ITO["bluish_green"], lw=1.0)
                line.set_visible(False)
                self._lines.append(line)
                ax.legend(loc="upper right", fontsize=9)
            return fig
        t = result.t
        norm, env, envp, vmax, vreach = self._lines
        norm.set_data(t, np.linalg.norm(result.s, axis=1))
        for line, printed in ((env, False), (envp, True)):
            e = reaching_envelope(t, bound, printed=printed)
            line.set_data(t[e > 0], e[e > 0])
        vmax.set_xdata([bound.t_max] * 2)
        reached = bool(math.isfinite(t_reach))
        vreach.set_visible(reached)
        if reached:
            vreach.set_xdata([t_reach] * 2)
        texts = self._ax.get_legend().get_texts()
        texts[3].set_text(f"$t_{{max}}$ = {bound.t_max:.3f} s (26)")
        if len(texts) > 4:
            texts[4].set_text(f"measured reaching {t_reach:.3f} s" if reached else "not reached")
        self._ax.relim(visible_only=True)
        self._ax.autoscale_view()
        variant = variant_label(result.scenario)
        title = "Reaching phase: $\\|s(t)\\|$ against the bound of Theorem 1"
        self._ax.set_title(f"{title}\n{variant}" if variant else title, fontsize=10)
        return self.figure

    def png(self) -> bytes:
        """The figure as PNG (one Agg render, its layout recomputed)."""
        canvas = self.figure.canvas
        canvas.draw()
        return canvas_png(canvas)
