"""The live explorer's dashboard, drawn in the browser: an anywidget with uPlot.

The gain explorer (:func:`dualarm.views.gain_explorer.gain_explorer`) re-simulates in the kernel on
every slider release. Drawing the eight panels with matplotlib and sending a PNG cost about as
much as the simulation itself; here the kernel only sends the run, and the browser draws it.
:class:`LiveDashboard` is an `anywidget <https://anywidget.dev>`_ (a well-kept library for
widgets whose front end is one JavaScript module, with no build step): its module is the
vendored uPlot, the panels the static explorer also draws (``dashboard.js``) and a small
``render`` (``live_dashboard.js``). A run travels as float32 curves in one binary message (the
time and then :data:`~dualarm.views.charts.RUN_CURVES`), min-max decimated
(:func:`dualarm.views.charts.minmax_decimate`) to at most :data:`BUCKETS` buckets, so
chattering keeps its envelope.

The same panels as the PNG dashboard (:class:`dualarm.views.png_dashboards.Dashboard`, Figs. 3-8):
tracking errors e_x, e_theta with the precision band +-Delta_i/K_p,i; internal force; contact
force f_n against f_nd; the switching functions s_i / Delta_i with the layer +-1, t_max (26) and
the measured reaching time; the torques of both robots.

uPlot is package data of ``dualarm.views`` (:data:`dualarm.views.charts.VENDOR_DIR`), so an
installed package draws in the browser as a checkout does;
:func:`dualarm.views.charts.uplot_vendored` says whether it is there, and without it the
explorer falls back to the PNG.
"""

from __future__ import annotations

import dataclasses
import math
import threading
from pathlib import Path

import anywidget
import numpy as np
import traitlets

from dualarm.sim.loop import SimResult
from dualarm.views import style
from dualarm.views.charts import (
    DASHBOARD_ALT,
    DASHBOARD_SCRIPT,
    RUN_CURVES,
    decimated_time,
    json_number,
    minmax_decimate,
    run_curves,
    uplot_assets,
)

__all__ = ["BUCKETS", "CurveStream", "FLUSH_TIMEOUT", "LiveDashboard", "dashboard_curves"]

#: Longest wait of :meth:`LiveDashboard.flush`, s.
FLUSH_TIMEOUT = 0.05

#: Time buckets of a run on the page; each gives its minimum and maximum (two points). A panel's
#: plot area is about 380 px wide: at least one bucket per pixel column keeps every extreme.
BUCKETS = 500

_HERE = Path(__file__).parent

# The page's own background and text (see static_explorer), charts that shrink to the box.
_CSS = """
.dualarm-live-dashboard{background:var(--pst-color-background,var(--jp-layout-color0,#fff));
color:var(--pst-color-text-base,var(--jp-ui-font-color0,#000));padding:.4em;font-size:14px;
max-width:100%;box-sizing:border-box;overflow-wrap:anywhere}
.dualarm-live-dashboard .dld-title{font-size:14px;font-weight:600;margin:.2em 0 .4em}
.dualarm-live-dashboard .dld-charts{display:flex;flex-wrap:wrap;gap:4px;max-width:100%}
.dualarm-live-dashboard .u-title{font-size:13px;font-weight:600}
.dualarm-live-dashboard .u-legend{font-size:11px;color:inherit}
.dualarm-live-dashboard .u-select{background:rgba(127,127,127,.25)}
"""


def _module() -> tuple[str, str]:
    """The widget's JavaScript module and stylesheet: uPlot, the panels, ``render``."""
    js_lib, css_lib = uplot_assets()
    parts = (js_lib, DASHBOARD_SCRIPT.read_text(encoding="utf-8"))
    render = (_HERE / "live_dashboard.js").read_text(encoding="utf-8")
    return "\n".join(parts) + "\n" + render, css_lib + _CSS


def dashboard_curves(result: SimResult, buckets: int = BUCKETS) -> np.ndarray:
    """The time and the curves of :data:`~dualarm.views.charts.RUN_CURVES` for ``result``,
    min-max decimated, in the page's units.

    Parameters
    ----------
    result : SimResult
        The run (at least two samples).
    buckets : int
        Time buckets; each keeps its minimum and maximum in the order they occur.

    Returns
    -------
    numpy.ndarray
        Shape (1 + len(RUN_CURVES), 2 * buckets) at most, float32: row 0 the time (s), then one
        row per curve; buckets that hold no sample are left out.
    """
    t = result.t
    n = min(buckets, max(1, len(t) // 2))
    edges = np.linspace(float(t[0]), float(t[-1]), n + 1)
    dec = minmax_decimate(t, run_curves(result), edges)
    tt = decimated_time(edges)
    keep = ~np.isnan(dec).all(axis=1)  # buckets with no sample at all
    return np.vstack([tt[keep], dec[keep].T]).astype(np.float32)


def _rows(result: SimResult, start: int, stop: int) -> SimResult:
    """``result`` cut to its rows ``start:stop`` (views, not copies)."""
    cut = {
        f.name: getattr(result, f.name)[start:stop]
        for f in dataclasses.fields(result)
        if isinstance(getattr(result, f.name), np.ndarray)
    }
    return dataclasses.replace(result, **cut)


class CurveStream:
    """The decimated curves of a run that grows slice by slice
    (:func:`dualarm.sim.loop.run_in_slices`).

    The buckets span the whole run, 0 .. t_final, from the start, so the page's time axis is
    fixed and the curves grow like a scope trace; :meth:`extend` decimates only the buckets the
    new rows complete, so each bucket is computed once. When the run is complete the curves
    equal :func:`dashboard_curves` of the result.

    Parameters
    ----------
    n : int
        Samples of the whole run (t_k = k Ts, k < n).
    Ts : float
        Control period, s.
    buckets : int
        Time buckets, as :func:`dashboard_curves`.

    Attributes
    ----------
    edges : ndarray
        The bucket edges, s.
    done : int
        Buckets decimated so far.
    """

    def __init__(self, n: int, Ts: float, buckets: int = BUCKETS) -> None:
        nb = min(buckets, max(1, n // 2))
        self.edges = np.linspace(0.0, (n - 1) * Ts, nb + 1)
        self.curves = np.full((1 + len(RUN_CURVES), 2 * nb), np.nan, dtype=np.float32)
        self.curves[0] = decimated_time(self.edges)
        self.done = 0
        self._row = 0  # the first row of bucket ``done``

    def extend(self, result: SimResult, final: bool = False) -> None:
        """Decimate the buckets the rows of ``result`` (the run so far) complete; ``final``:
        the run is over, so its last bucket is complete too."""
        t = result.t
        if len(t) == 0:
            return
        nb = len(self.edges) - 1
        upto = nb if final else int(np.searchsorted(self.edges, t[-1], side="right")) - 1
        upto = min(max(upto, self.done), nb)
        if upto == self.done:
            return
        edges = self.edges[self.done : upto + 1]
        # the rows of these buckets only: a sample on the last edge belongs to the next bucket
        # (only the run's last bucket is closed on the right)
        end = len(t) if upto == nb else int(np.searchsorted(t, edges[-1], side="left"))
        rows = _rows(result, self._row, end)  # only the new rows: each is computed once
        dec = minmax_decimate(rows.t, run_curves(rows), edges)
        self.curves[1:, 2 * self.done : 2 * upto] = dec.T
        self._row = end
        self.done = upto

    def payload(self) -> np.ndarray:
        """The curves to send: every bucket of the run (NaN where not decimated yet)."""
        return self.curves


def _iopub_thread():
    """The Jupyter kernel's IOPub thread (which sends the kernel's messages to the page), or
    None outside a kernel."""
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with ipywidgets
        return None
    kernel = getattr(get_ipython(), "kernel", None)
    return getattr(kernel, "iopub_thread", None)


class LiveDashboard(anywidget.AnyWidget):
    """The eight panels of a run, drawn by uPlot in the browser; :meth:`update` sends a run.

    Attributes
    ----------
    curves : bytes
        The last run's curves (:func:`dashboard_curves`), float32, one curve after the other.
    meta : dict
        What the page needs besides the curves: the curve names, their length, the precision
        bands (mm, mrad), t_max (26) and the reaching time (s, or None), the title, the alt
        text, the colours, and a revision number that grows with every run shown.
    """

    _esm = traitlets.Unicode().tag(sync=True)
    _css = traitlets.Unicode().tag(sync=True)
    curves = traitlets.Bytes(b"").tag(sync=True)
    meta = traitlets.Dict().tag(sync=True)

    def __init__(self) -> None:
        esm, css = _module()
        super().__init__(_esm=esm, _css=css, meta={"colors": style.chart_colors(), "revision": 0})
        self.add_class("dualarm-live-dashboard-widget")

    def update(
        self,
        result: SimResult,
        t_max: float = math.nan,
        t_reach: float = math.inf,
        title: str = "Gain explorer",
    ) -> None:
        """Send ``result`` (with t_max (26) and the measured reaching time) to the page.

        The same call as :meth:`dualarm.views.png_dashboards.Dashboard.update`, so that
        :func:`dualarm.views.gain_explorer.explorer_update` draws on either; it returns None, as no
        figure is drawn in the kernel. ``title`` heads the dashboard, followed by whether the
        run completed.
        """
        self.show(dashboard_curves(result), result, t_max, t_reach, title)

    def flush(self, timeout: float = FLUSH_TIMEOUT) -> bool:
        """Wait (at most ``timeout`` s) until the kernel has sent what this widget sent so far.

        A run streamed from a thread goes on computing right after a send, holding the
        interpreter lock most of the time, and the kernel's IOPub thread, which sends the
        message, then waits for the lock at each of its steps: tens of milliseconds on a busy
        machine. Waiting here leaves it the lock, as ``sys.stdout.flush()`` does in a kernel.

        Returns
        -------
        bool
            True when the messages are on their way; False outside a kernel, or after
            ``timeout``.
        """
        io = _iopub_thread()
        if io is None or threading.current_thread() is io.thread:
            return False
        sent = threading.Event()
        io.schedule(sent.set)  # runs after the sends queued before it
        return sent.wait(timeout)

    def show(
        self,
        curves: np.ndarray,
        result: SimResult,
        t_max: float = math.nan,
        t_reach: float = math.inf,
        title: str = "Gain explorer",
        complete: bool = True,
        new_run: bool = True,
    ) -> None:
        """Send ``curves`` (:func:`dashboard_curves`, or a :class:`CurveStream`'s) of ``result``:
        ``complete`` False while the run is still growing (the page's ``data-complete`` says
        so); ``new_run`` says it is another run than the last one shown (its revision grows)."""
        c = curves
        g = result.scenario.gains
        band = g.precision_band * 1e3
        if complete:
            outcome = "completed" if result.success else result.message
        else:
            outcome = f"running, t = {result.t[-1]:.2f} s" if len(result.t) else "running"
        head = f"{title}: {outcome}"
        revision = int(self.meta.get("revision", 0)) + (1 if new_run else 0)
        with self.hold_sync():
            self.curves = c.tobytes()
            self.meta = {
                "series": ["t", *(c.key for c in RUN_CURVES)],
                "n": int(c.shape[1]),
                "band": float(band[0]),
                "bandTh": float(band[1]),
                "tMax": json_number(t_max),
                "tReach": json_number(t_reach),
                "title": head,
                "alt": f"{DASHBOARD_ALT}. {head}",
                "colors": style.chart_colors(),
                "revision": revision,
                "complete": bool(complete),
            }
