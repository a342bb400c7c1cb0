"""The browser charts' common ground: the vendored uPlot, a run's curves, min-max decimation.

Two dashboards draw a run in the browser with uPlot, from the same panels (``dashboard.js``):
the static explorer (:mod:`dualarm.views.static_explorer`, precomputed, no kernel) and the live
explorer's dashboard (:mod:`dualarm.views.live_dashboard`, sent by the kernel on every slider
release). Both take from here, and this module imports neither (nor any widget or plotting
package):

* :data:`RUN_CURVES`, the one table of the curves a run puts on the page (name, label with its
  unit, how it is computed from a :class:`~dualarm.sim.result.SimResult`), and
  :func:`run_curves`, which computes them;
* :func:`minmax_decimate` and :func:`decimated_time`: two points per time bucket, the bucket's
  extremes, so that a chattering signal keeps its envelope on the page;
* :func:`encode_curves`, the page's 16-bit form of a run's curves (base64 in the JSON);
* :func:`json_number`, a number for the page's JSON (None where it is not finite);
* :func:`uplot_assets` and :func:`uplot_vendored`: the uPlot build shipped in this package
  (:data:`VENDOR_DIR`), and :data:`DASHBOARD_SCRIPT`, the shared panels.
"""

from __future__ import annotations

import base64
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

__all__ = [
    "RunCurve",
    "RUN_CURVES",
    "run_curves",
    "minmax_decimate",
    "decimated_time",
    "encode_curves",
    "json_number",
    "VENDOR_DIR",
    "DASHBOARD_SCRIPT",
    "DASHBOARD_ALT",
    "uplot_assets",
    "uplot_vendored",
]


@dataclass(frozen=True)
class RunCurve:
    """One curve of a run on the page.

    Attributes
    ----------
    key : str
        Its name in the page's data (what ``dashboard.js`` reads).
    label : str
        Symbol and unit as the page shows them.
    compute : callable
        ``compute(result) -> ndarray (N,)``: the curve of a SimResult, in the unit of ``label``.
    """

    key: str
    label: str
    compute: Callable[[object], np.ndarray]


def _s(i: int) -> Callable:
    return lambda r: r.s[:, i] / r.scenario.gains.Delta_vector[i]


def _tau(j: int) -> Callable:
    return lambda r: r.tau[:, j]


#: The curves of a run, in the order they are stored and sent: the tracking errors (mm, mrad),
#: the internal force, the contact force and its desired value (38), the switching functions
#: divided by their boundary layer (so the layer is +-1), the joint torques of both robots.
RUN_CURVES: tuple[RunCurve, ...] = (
    RunCurve("e_x", "e_x [mm]", lambda r: r.e_p[:, 0] * 1e3),
    RunCurve("e_th", "e_θ [mrad]", lambda r: r.e_p[:, 1] * 1e3),
    RunCurve("f_int_x", "f_int,x [N]", lambda r: r.f[:, 0]),
    RunCurve("f_int_y", "f_int,y [N]", lambda r: r.f[:, 1]),
    RunCurve("m_int_z", "m_int,z [N m]", lambda r: r.f[:, 2]),
    RunCurve("f_n", "f_n [N]", lambda r: r.f[:, 3]),
    RunCurve("f_nd", "f_nd [N]", lambda r: r.f_des[:, 3]),
    *(RunCurve(f"s{i + 1}", f"s_f,{i + 1} / Δ_{i + 1}", _s(i)) for i in range(4)),
    *(RunCurve(f"s{i + 5}", f"s_p,{i + 1} / Δ_{i + 5}", _s(i + 4)) for i in range(2)),
    *(
        RunCurve(f"tau{i}{j}", f"τ_{i}{j} [N m]", _tau(3 * (i - 1) + j - 1))
        for i in (1, 2)
        for j in (1, 2, 3)
    ),
)


def run_curves(result, keys=None) -> np.ndarray:
    """The curves of :data:`RUN_CURVES` for ``result``, in the page's units.

    Parameters
    ----------
    result : SimResult
    keys : sequence of str, optional
        Which curves, in this order (default: all of :data:`RUN_CURVES`).

    Returns
    -------
    numpy.ndarray
        Shape (len(result.t), number of curves), one column per curve.

    Raises
    ------
    ValueError
        For a key that is not in :data:`RUN_CURVES`.
    """
    table = {c.key: c for c in RUN_CURVES}
    keys = list(table) if keys is None else list(keys)
    unknown = [k for k in keys if k not in table]
    if unknown:
        raise ValueError(f"unknown curves {unknown}; known: {list(table)}")
    return np.column_stack([table[k].compute(result) for k in keys])


def minmax_decimate(t: np.ndarray, y: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Two values per time bucket: the bucket's extremes of ``y``, in the order they occur.

    Plotted against :func:`decimated_time` of the same ``edges`` the line keeps the envelope
    of a chattering signal, which taking every n-th sample would alias away.

    Parameters
    ----------
    t : ndarray (N,)
        Sampling instants, increasing, s.
    y : ndarray (N, m)
        Samples (m curves).
    edges : ndarray (B + 1,)
        Bucket edges, increasing; bucket b is [edges[b], edges[b+1]) (the last one closed).

    Returns
    -------
    ndarray (2B, m)
        nan for a bucket without samples (e.g. after a run stopped).
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float).reshape(len(t), -1)
    nb = len(edges) - 1
    out = np.full((2 * nb, y.shape[1]), np.nan)
    idx = np.searchsorted(t, edges, side="left")
    idx[-1] = np.searchsorted(t, edges[-1], side="right")
    start, count = idx[:-1], np.diff(idx)
    full = np.flatnonzero(count > 0)  # buckets that hold samples
    if len(full) == 0:
        return out
    # every bucket's rows side by side, padded to the longest: (bucket, row in it, curve)
    offset = np.arange(count[full].max())
    inside = offset[None, :] < count[full, None]
    rows = np.where(inside, start[full, None] + offset[None, :], 0)
    seg = y[rows]
    pad = ~inside[:, :, None]
    # the first occurrence of each extreme, as argmin and argmax of the bucket alone give it
    imin = np.argmin(np.where(pad, np.inf, seg), axis=1)
    imax = np.argmax(np.where(pad, -np.inf, seg), axis=1)
    lo = np.take_along_axis(seg, imin[:, None, :], axis=1)[:, 0]
    hi = np.take_along_axis(seg, imax[:, None, :], axis=1)[:, 0]
    min_first = imin <= imax
    out[2 * full] = np.where(min_first, lo, hi)
    out[2 * full + 1] = np.where(min_first, hi, lo)
    return out


def decimated_time(edges: np.ndarray) -> np.ndarray:
    """The time axis of :func:`minmax_decimate`: each bucket's start and middle, s."""
    start, stop = edges[:-1], edges[1:]
    return np.column_stack([start, 0.5 * (start + stop)]).ravel()


def encode_curves(curves: np.ndarray) -> tuple[list[float], str]:
    """The page's 16-bit form of a run's curves: each curve (a row of ``curves``) quantised to
    int16 on its own scale, nan as -32768; returns the scales and the base64 of the lot
    (little-endian, row by row), which the page multiplies back.

    Parameters
    ----------
    curves : ndarray, shape (n_curves, n_points)
    """
    peak = np.nanmax(np.abs(np.where(np.isfinite(curves), curves, np.nan)), axis=1, initial=0.0)
    scale = np.where(peak > 0, peak / 32767.0, 1.0)
    q = np.round(curves / scale[:, None])
    q = np.where(np.isfinite(q), np.clip(q, -32767, 32767), -32768).astype("<i2")
    return [float(f"{s:.6g}") for s in scale], base64.b64encode(q.tobytes()).decode("ascii")


def json_number(x) -> float | None:
    """``x`` for the page's JSON: rounded to 6 significant digits, None when not finite.

    JSON has no inf or nan, and the page's script reads None as "none" (a run that never
    reached its layer, a bound that could not be computed). Six digits are more than any
    status line states and keep a page of many runs short.
    """
    x = float(x)
    return float(f"{x:.6g}") if math.isfinite(x) else None


#: The front-end packages the views inline into their pages, shipped in this package
#: (``dualarm/views/assets/``, package data, so an installed wheel has them): uPlot's build,
#: stylesheet and licence under ``uplot/``, the files of the npm tarball that
#: ``tools/vendor_assets.py`` pins by version and sha512. The default folder of
#: :func:`uplot_assets`.
#:
#: :meta hide-value:
VENDOR_DIR = Path(__file__).with_name("assets")

#: The run's panels drawn with uPlot, shared by both dashboards (a script file of this package).
#:
#: :meta hide-value:
DASHBOARD_SCRIPT = Path(__file__).with_name("dashboard.js")


#: Alt text of a dashboard of one run (the panels of ``dashboard.js``, or the PNG dashboard of
#: :mod:`dualarm.views.png_dashboards`); a dashboard adds its run's title or status line.
DASHBOARD_ALT = (
    "Dashboard of one closed-loop run against time: tracking errors e_x and e_theta with the "
    "precision band, internal and contact forces against their desired values, the switching "
    "functions s_i / Delta_i with the boundary layer, t_max (26) and the measured reaching "
    "time, and the joint torques of both robots"
)


def uplot_assets(vendor_dir: Path | None = None) -> tuple[str, str]:
    """The vendored uPlot build and stylesheet (``<vendor_dir>/uplot/dist/``), as text.

    Parameters
    ----------
    vendor_dir : Path, optional
        Default :data:`VENDOR_DIR`.

    Raises
    ------
    FileNotFoundError
        When the files are not in ``vendor_dir`` (the message names the folder).
    """
    folder = (VENDOR_DIR if vendor_dir is None else Path(vendor_dir)) / "uplot" / "dist"
    js, css = folder / "uPlot.iife.min.js", folder / "uPlot.min.css"
    if not (js.exists() and css.exists()):
        raise FileNotFoundError(
            f"uPlot is not in {folder}: an installed dualarm carries it as package data "
            "(dualarm/views/assets/uplot/); in a checkout, `python tools/vendor_assets.py` "
            "writes it there"
        )
    return js.read_text(encoding="utf-8"), css.read_text(encoding="utf-8")


def uplot_vendored(vendor_dir: Path | None = None) -> bool:
    """True when :func:`uplot_assets` finds uPlot (default folder :data:`VENDOR_DIR`)."""
    try:
        uplot_assets(vendor_dir)
    except FileNotFoundError:
        return False
    return True
