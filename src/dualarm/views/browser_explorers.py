"""The gain and reaching explorers of the static book, run in the reader's browser.

In JupyterLab the explorers of :mod:`dualarm.views.gain_explorer` and
:mod:`dualarm.views.reaching_explorer` re-simulate in Python. A static page has no Python
behind it, so each has a browser twin here, shown in its place in the static book (and
hidden in JupyterLab, where the kernel's explorer is the one shown): the same sliders and
reset button, and the same uPlot panels (``dashboard.js``), re-simulated in the page by the
browser kernel (``js/kernel.mjs``, the same model as the library: its terms are generated from
the same sympy model) in a Web Worker (:mod:`dualarm.views.browser_worker`).

What the page computes and what is computed here:

* Here, at build time: the kernel input of the base scenario
  (:func:`dualarm.views.browser_kernel.kernel_input`), the desired pose and velocity at t = 0,
  the base boundary layer, k_r'' of (26) (path method) and, for the gain explorer, the motion
  block of H(q(0)) at the start's initial error (V0 of (26)).
* In the page's worker (``js/bounds.mjs``, on the loop's model): the same two inertia figures
  for any other initial error the reader sets (both depend on it: H at the new initial pose, and
  k_r'' over the path widened to it), so that the gain explorer gives t_max (26) at every
  setting; the tests hold them against Python's.
* In the page (``browser_explorers.js``): the slider values' kernel input (as
  :func:`dualarm.views.sliders.scenario_from_values` or
  :func:`~dualarm.views.sliders.reaching_scenario` and then ``kernel_input`` would give it; the
  tests hold the two against each other), t_max (26) and the run's horizon, the run, and the
  curves of :data:`dualarm.views.charts.RUN_CURVES`, min-max decimated as
  :func:`dualarm.views.live_dashboard.dashboard_curves` does.

:func:`browser_gain_explorer` and :func:`browser_reaching_explorer` give the cell's HTML;
:func:`gain_data` and :func:`reaching_data` the data it embeds.
"""

from __future__ import annotations

import hashlib
import html
import json
import math
import re
from pathlib import Path

import numpy as np

from dualarm.model.params import GEOM_D3
from dualarm.model.reduced import reduced_dynamics
from dualarm.sim.result import ROW_LAYOUT, STOP_COMPLETED, STOP_REASONS
from dualarm.sim.scenario import Scenario, desired_motion, paper_scenario
from dualarm.studies.bounds import PATH_SAMPLES, inertia_bounds, initial_switching_function
from dualarm.views import style
from dualarm.views.browser_kernel import kernel_input
from dualarm.views.browser_worker import WORKER_KERNELS, worker_script_html
from dualarm.views.charts import DASHBOARD_ALT, DASHBOARD_SCRIPT, RUN_CURVES, uplot_assets
from dualarm.views.explorer_ui import check_base_scenario
from dualarm.views.live_dashboard import BUCKETS
from dualarm.views.sliders import (
    REACHING_SLIDERS,
    REACHING_T_CAP,
    REACHING_T_MIN,
    SLIDERS,
    SliderSpec,
    at_paper,
    base_values,
    paper_values,
    reaching_base,
)
from dualarm.views.static_explorer import EXPLORER_CSS

__all__ = [
    "EXPLORER_SCRIPT",
    "EXPLORER_KERNELS",
    "slider_positions",
    "gain_data",
    "reaching_data",
    "explorer_html",
    "browser_gain_explorer",
    "browser_reaching_explorer",
]

#: The page's script of the twins (plain functions tested in node, and the page's explorer).
#:
#: :meta hide-value:
EXPLORER_SCRIPT = Path(__file__).with_name("browser_explorers.js")


#: The worker kernels the explorers use: the loop, and t_max (26)'s inertia figures.
EXPLORER_KERNELS = {kind: WORKER_KERNELS[kind] for kind in ("vsc", "bounds")}


def slider_positions(spec: SliderSpec) -> np.ndarray:
    """The stops of slider ``spec`` (exponents of 10 for a log slider), as a range input of
    that min, max and step gives them."""
    count = int(round((spec.hi - spec.lo) / spec.step)) + 1
    return np.round(spec.lo + spec.step * np.arange(count), 12)


def _sliders(specs: dict, start: dict, paper: dict) -> list[dict]:
    return [
        {"key": k, "label": s.label, "lo": s.lo, "hi": s.hi, "step": s.step, "scale": s.scale,
         "fmt": s.fmt, "symbol": s.symbol or s.label, "unit": s.unit, "start": start[k],
         "paper": paper.get(k)}
        for k, s in specs.items()
    ]  # fmt: skip


def _common(base: Scenario, t_final: float) -> dict:
    """What both twins embed: the base input, the layout of a row, the stop causes."""
    d3 = float(base.system.geom[GEOM_D3])
    rp_d, rp_d_dot, _ = desired_motion(0.0, base.trajectory.vector, d3)
    k_hi = inertia_bounds(base).kr("path")[1]
    offsets, start = {}, 0
    for name, width in ROW_LAYOUT:
        offsets[name] = start
        start += width
    return {
        "base": kernel_input(base, t_final),
        "rpD": [float(v) for v in rp_d],
        "rpDDot": [float(v) for v in rp_d_dot],
        "Delta0": [float(v) for v in base.gains.Delta_vector],
        "kHi": float(k_hi),
        "layout": offsets,
        "curves": [c.key for c in RUN_CURVES],
        "buckets": BUCKETS,
        "completed": STOP_COMPLETED,
        "stops": {str(k): v for k, v in STOP_REASONS.items()},
        "colors": style.chart_colors(),
        "alt": DASHBOARD_ALT,
    }


def _motion_inertia(scenario: Scenario) -> list[float]:
    """[H_44, H_45, H_55] of H(q(0)) (the motion block that V0 of (26) uses, as
    :func:`dualarm.studies.bounds.reaching_time_bound` computes it)."""
    _, q0 = initial_switching_function(scenario)
    system = scenario.system
    H0 = reduced_dynamics(q0, np.zeros(6), system.beta, system.lengths, system.geom)[0]
    return [float(H0[4, 4]), float(H0[4, 5]), float(H0[5, 5])]


def gain_data(base_scenario: Scenario | None = None, t_final: float = 8.0) -> dict:
    """What the gain explorer's twin embeds (see the module's text).

    Parameters
    ----------
    base_scenario : Scenario, optional
        The scenario the sliders start at (default: the paper's).
    t_final : float
        Start value of the t_final slider, s.
    """
    check_base_scenario(base_scenario)
    base = paper_scenario() if base_scenario is None else base_scenario
    start = base_values(base, t_final)
    paper = paper_values(SLIDERS, base)
    data = _common(base, t_final)
    data.update(
        kind="gain",
        title="Gain explorer",
        logSwitching=False,
        start=start,
        sliders=_sliders(SLIDERS, start, paper),
        reset=at_paper(start, paper),
        # V0's H and k_r'' of (26) at the start's initial error (for another one the page
        # computes them: js/bounds.mjs, on path_configurations' PATH_SAMPLES poses)
        inertia={"start": [start["dx"], start["dtheta"]], "startH": _motion_inertia(base)},
        pathSamples=PATH_SAMPLES,
    )
    return data


def reaching_data(base_scenario: Scenario | None = None) -> dict:
    """What the reaching explorer's twin embeds (see the module's text).

    Parameters
    ----------
    base_scenario : Scenario, optional
        Default :func:`dualarm.views.sliders.reaching_base` (the paper's, 5 cm off in x).
    """
    check_base_scenario(base_scenario)
    base = reaching_base(base_scenario)
    start = {k: (base.gains.eps if k == "eps" else 1.0) for k in REACHING_SLIDERS}
    paper = paper_values(REACHING_SLIDERS, base)
    data = _common(base, REACHING_T_CAP)
    s0, q0 = initial_switching_function(base)
    system = base.system
    H0 = reduced_dynamics(q0, np.zeros(6), system.beta, system.lengths, system.geom)[0]
    R = base.gains.R_matrix
    data.update(
        kind="reaching",
        title="Reaching explorer",
        logSwitching=True,
        tLogMin=1e-4,
        start=start,
        sliders=_sliders(REACHING_SLIDERS, start, paper),
        reset=at_paper(start, paper),
        R0=[float(v) for v in np.asarray(R, dtype=float).ravel()],
        lamR0=float(np.linalg.eigvalsh(R)[0]),
        kLo=float(inertia_bounds(base).kr("path")[0]),
        V0=0.5 * float(s0 @ H0 @ s0),
        tMin=REACHING_T_MIN,
        tCap=REACHING_T_CAP,
    )
    return data


def _slider_html(uid: str, s: dict) -> str:
    x = s["start"]
    pos = math.log10(x) if s["scale"] == "log" else x
    mark = "not in the paper" if s["paper"] is None else f"paper: {s['paper']:g}"
    label = html.escape(s["label"])
    return (
        f'<label class="dse-slider"><span class="dse-name">{label}</span>'
        f'<input type="range" min="{s["lo"]}" max="{s["hi"]}" step="{s["step"]}" '
        f'value="{pos!r}" data-key="{s["key"]}" aria-label="{label}">'
        f'<output class="dse-readout"></output><span class="dse-mark">{html.escape(mark)}</span>'
        "</label>"
    )


def explorer_html(data: dict, vendor_dir: Path | None = None) -> str:
    """The twin of ``data`` (:func:`gain_data` or :func:`reaching_data`) as one
    self-contained HTML fragment: its sliders, reset button, status line and panels, the
    data, uPlot, the panels' script and the browser kernels' worker (with the closed loop's
    kernel only: the page's weight). Hidden until its script
    runs outside JupyterLab; the root has the class ``dualarm-browser-explorer``."""
    js_lib, css_lib = uplot_assets(vendor_dir)
    text = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    uid = "dbe-" + hashlib.sha1(text.encode()).hexdigest()[:10]
    to = "the paper's values" if data["reset"] else "the start values"
    sliders = "".join(_slider_html(uid, s) for s in data["sliders"])
    script = DASHBOARD_SCRIPT.read_text(encoding="utf-8") + EXPLORER_SCRIPT.read_text("utf-8")
    script = re.sub(r"^[ \t]*//.*\n", "", script, flags=re.M)  # comment lines: page bytes only
    css = EXPLORER_CSS.replace(".dualarm-static-explorer", ".dualarm-browser-explorer")
    return (
        f'<div class="dualarm-browser-explorer" id="{uid}" '
        f'data-kind="{data["kind"]}" role="group" aria-label="{html.escape(data["title"])}" hidden>'
        f"<style>{css_lib}{css}{_CSS}</style>"
        f'<div class="dse-controls">{sliders}'
        f'<button type="button" class="dbe-reset">back to {to}</button></div>'
        '<p class="dualarm-status" aria-live="polite">loading…</p>'
        '<div class="dld-title"></div><div class="dld-charts dse-charts"></div>'
        f'<script type="application/json" class="dbe-data">{text}</script>'
        f"<script>{js_lib}</script>{worker_script_html(EXPLORER_KERNELS)}"
        f'<script>{script}\ndualarmBrowserExplorer(document.getElementById("{uid}"));</script>'
        "</div>"
    )


# The kernel's twin is hidden in the cell whose browser twin runs.
_CSS = """
.dualarm-in-browser .dualarm-explorer,.dualarm-in-browser .dualarm-reaching-explorer{
display:none !important}
.dualarm-browser-explorer .dld-title{font-size:14px;font-weight:600;margin:.2em 0 .4em}
.dualarm-browser-explorer .dbe-reset{margin:.2em 0}
"""


def _display(data: dict):
    from IPython.display import HTML  # IPython only for this display object

    out = HTML(explorer_html(data))
    out.explorer_data = data  # (HTML keeps its markup in ``data``)
    return out


def browser_gain_explorer(base_scenario: Scenario | None = None, t_final: float = 8.0):
    """The gain explorer's browser twin for a chapter cell (see the module's text).

    Returns
    -------
    IPython.display.HTML
        Shown in the static book in place of :func:`dualarm.views.gain_explorer.gain_explorer`
        (display both in the cell); hidden in JupyterLab. Its ``explorer_data`` attribute
        holds :func:`gain_data`.
    """
    return _display(gain_data(base_scenario, t_final))


def browser_reaching_explorer(base_scenario: Scenario | None = None):
    """The reaching explorer's browser twin for a chapter cell (see the module's text).

    Returns
    -------
    IPython.display.HTML
        Shown in the static book in place of
        :func:`dualarm.views.reaching_explorer.reaching_explorer`; hidden in JupyterLab.
    """
    return _display(reaching_data(base_scenario))
