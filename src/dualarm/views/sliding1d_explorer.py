"""Sliders for the one-degree-of-freedom warm-up: live in JupyterLab and in the browser.

* :func:`explorer_update_1d` (slider values -> :class:`Explorer1DOutput`: the case, the run, the
  panel PNG and a line of numbers) does the work; it never raises for a bad value.
* :func:`live_explorer_1d` puts the gains on ipywidgets sliders (released-only); a release
  re-simulates and replaces the picture. Its sliders carry the class ``dualarm-live-only``; in
  the static HTML book the browser's explorer (next item) stands in its place.
  ``disabled=True`` creates them disabled, with a note, wherever a caller knows that no kernel
  will serve them.
* :func:`dualarm.views.sliding1d_browser.browser_explorer_1d` is the same explorer run in the
  reader's browser, for the static book (see :mod:`dualarm.views.sliding1d_browser`).
* :func:`static_grid_1d` precomputes the runs on a grid of slider values and returns plain HTML:
  one ``<input type="range">`` per axis and a few lines of JavaScript that show the panel of
  the selected values. It needs no kernel and no widget manager (root class
  ``dualarm-sliding1d-grid``, status line class ``dualarm-status``).

The slider keys (:data:`SLIDERS_1D`): ``lam`` (lambda, 1/s), ``eta`` (m/s^2), ``Delta`` (m/s),
``Ts`` (s), ``K_f`` (1/kg). Position-mode panels use lam, eta, Delta, Ts; force-mode panels use
K_f, eta, Delta, Ts. The system is the chapter's own (the paper has no one-degree-of-freedom
example): beside each live slider a mark gives the value of the chapter's case, where the
sliders start.
"""

from __future__ import annotations

import html
import itertools
import json
import math
import secrets
from dataclasses import dataclass, replace

import ipywidgets as w
import numpy as np

from dualarm.base import validate as _validate
from dualarm.sliding1d import (
    SlidingCase,
    SlidingRun,
    contact_case,
    force_loop_1d,
    free_motion_case,
    measured_reaching_time_1d,
    min_boundary_layer,
    reaching_time_bound_1d,
    simulate_1d,
)
from dualarm.sliding1d.predictions import (
    force_loop_gain_limit,
    force_run_converges,
    layer_chatters,
    layer_error_bound,
)
from dualarm.views.explorer_ui import (
    LIVE_ONLY,
    full_width,
    image_html,
    slider_row,
    status_html,
)
from dualarm.views.png_dashboards import palette_png
from dualarm.views.sliders import SliderSpec
from dualarm.views.sliding1d_plots import RunPanel1D

__all__ = [
    "SLIDERS_1D",
    "T_FINAL_1D",
    "Explorer1DOutput",
    "case_from_values",
    "explorer_update_1d",
    "LiveExplorer1D",
    "live_explorer_1d",
    "StaticGrid1D",
    "static_grid_1d",
]

#: The sliders, by value key (linear scale).
SLIDERS_1D: dict[str, SliderSpec] = {
    "lam": SliderSpec("λ [1/s]", 1.0, 40.0, 1.0, symbol="λ", unit="1/s"),
    "eta": SliderSpec("η [m/s²]", 0.0, 5.0, 0.1, symbol="η", unit="m/s²"),
    "Delta": SliderSpec("Δ [m/s]", 0.001, 0.3, 0.001, symbol="Δ", unit="m/s"),
    "Ts": SliderSpec("h [s]", 0.0002, 0.01, 0.0002, fmt=".4g", symbol="h", unit="s"),
    "K_f": SliderSpec("K_f [1/kg]", 0.05, 2.5, 0.05, symbol="K_f", unit="1/kg"),
}
_MODE_KEYS = {"position": ("lam", "eta", "Delta", "Ts"), "force": ("K_f", "eta", "Delta", "Ts")}

#: Simulated time of a panel, s, by mode.
T_FINAL_1D = {"position": 1.5, "force": 0.6}


def _check_mode(mode) -> str:
    if mode not in _MODE_KEYS:
        raise ValueError(f"mode must be one of {tuple(_MODE_KEYS)}, got {mode!r}")
    return mode


def _base(mode: str, base_case: SlidingCase | None) -> SlidingCase:
    if base_case is not None:
        if not isinstance(base_case, SlidingCase):
            raise TypeError(f"base_case must be a SlidingCase, got {type(base_case).__name__}")
        return base_case
    return free_motion_case() if mode == "position" else contact_case()


def case_from_values(
    values: dict, mode: str = "position", base_case: SlidingCase | None = None
) -> SlidingCase:
    """The case the slider ``values`` describe, on top of ``base_case`` (default: the
    chapter's).

    Parameters
    ----------
    values : dict
        Any of the keys of :data:`SLIDERS_1D` that ``mode`` uses; missing keys keep the base.
    mode : str
        ``"position"`` or ``"force"``.
    base_case : SlidingCase, optional

    Raises
    ------
    TypeError, ValueError
        ``values`` not a dict, an unknown key, or a value the model refuses (named).
    """
    mode = _check_mode(mode)
    if not isinstance(values, dict):
        raise TypeError(f"values must be a dict, got {type(values).__name__}")
    unknown = set(values) - set(_MODE_KEYS[mode])
    if unknown:
        raise ValueError(f"unknown {mode} values {sorted(unknown)}; known: {_MODE_KEYS[mode]}")
    case = _base(mode, base_case)
    gains = {k: v for k, v in values.items() if k != "Ts"}
    case = replace(case, gains=replace(case.gains, **gains))
    if "Ts" in values:
        case = replace(case, Ts=values["Ts"])
    return case


@dataclass(frozen=True)
class Explorer1DOutput:
    """One update: the values, the case and run (None for invalid values), the panel PNG, a
    line of numbers for the reader, and ``ok`` (valid values and a run that behaved)."""

    values: dict
    case: SlidingCase | None
    run: SlidingRun | None
    png: bytes
    message: str
    ok: bool


def _describe(run: SlidingRun) -> tuple[str, bool]:
    """The status line of a panel: the run's numbers beside the prediction they are tested
    against (:mod:`dualarm.sliding1d.predictions`), and whether the run agrees with it."""
    case, g = run.case, run.case.gains
    half = run.t >= 0.5 * run.t[-1]
    if case.task.mode == "position":
        layer = g.Delta if g.switching == "sat" else 0.0
        t_r = measured_reaching_time_1d(run, layer)
        bound = reaching_time_bound_1d(run.s[0], g.eta, layer=layer)
        e_max = np.abs(run.e[half]).max() * 1e3
        reach = f"{t_r:.3f} s" if math.isfinite(t_r) else "not reached"
        head = (
            f"λ = {g.lam:g} 1/s, η = {g.eta:g} m/s², Δ = {g.Delta:g} m/s,"
            f" h = {case.Ts * 1e3:g} ms: time to reach |s| ≤ {layer:g} m/s {reach}"
            f" (bound {bound:.3f} s); max |e| over the second half {e_max:.3g} mm"
        )
        tv = f"; total variation of u there {run.total_variation(0.5 * run.t[-1]):.3g} N"
        d_min = min_boundary_layer(case)
        if g.switching != "sat":
            return head + tv, True
        lb = layer_error_bound(run)
        if not lb.held:
            why = (
                f"Δ < Δ_min = {d_min:.3g} m/s: the sampled layer chatters"
                if layer_chatters(case)
                else "s leaves the layer"
            )
            return f"{head}; no bound applies ({why}){tv}", False
        b_max = float(lb.bound[half].max()) * 1e3
        ok = lb.excess(run, 0.5 * run.t[-1]) <= 0.0
        msg = (
            f"{head} {'≤' if ok else '>'} {b_max:.3g} mm, the bound with the transient"
            f" (Δ/λ = {lb.precision * 1e3:.3g} mm once it has died out); layer held"
            f" (Δ ≥ Δ_min = {d_min:.3g} m/s){tv}"
        )
        return msg, bool(ok)
    loop = force_loop_1d(case)
    lost = np.flatnonzero(~run.in_contact[1:])
    ef = np.abs(run.e_f[half]).max()
    contact = (
        f"; the mass lost contact with the wall at t = {run.t[lost[0] + 1]:.3f} s"
        if lost.size
        else "; in contact throughout"
    )
    predicted = "converges" if loop.contraction < 1.0 else "diverges"
    msg = (
        f"K_f = {g.K_f:g} 1/kg, Tₛ = {case.Ts * 1e3:g} ms: Γ = 1 − m̂K_f = {loop.Gamma:.3g};"
        f" the (e_f, ∫e_f) map has ρ = {loop.contraction:.3g} per sample ({predicted}:"
        f" the limit is K_f < {force_loop_gain_limit(case):.3g}, 2/m̂ = {loop.kf_limit:g}"
        f" lowered by the integral); simulated: max |f − f_d| over the second half"
        f" {ef:.3g} N{contact}"
    )
    return msg, bool(force_run_converges(run))


def explorer_update_1d(
    values: dict,
    mode: str = "position",
    base_case: SlidingCase | None = None,
    *,
    draw: bool = True,
    panel: RunPanel1D | None = None,
) -> Explorer1DOutput:
    """Simulate the case of the slider ``values`` and draw its panel; never raises for bad
    values (the message says what is wrong instead).

    Parameters
    ----------
    values : dict
        See :func:`case_from_values`.
    mode : str
        ``"position"`` (free motion from 5 cm behind x_d) or ``"force"`` (in contact, f_d = 10 N).
    base_case : SlidingCase, optional
    draw : bool
        Draw the panel (:func:`dualarm.views.sliding1d_plots.run_panel`) and keep its PNG.
    panel : RunPanel1D, optional
        The figure to redraw in place (of ``mode``), as an explorer keeps one; default: a new one.
    """
    if panel is not None and not isinstance(panel, RunPanel1D):
        raise TypeError(f"panel must be a RunPanel1D, got {type(panel).__name__}")
    if panel is not None and panel.mode != mode:
        raise ValueError(f"panel shows {panel.mode} runs, but mode is {mode!r}")
    try:
        case = case_from_values(values, mode, base_case)
    except (TypeError, ValueError) as exc:
        return Explorer1DOutput(dict(values), None, None, b"", f"invalid setting: {exc}", False)
    run = simulate_1d(case, T_FINAL_1D[mode])
    msg, ok = _describe(run)
    png = b""
    if draw:
        panel = panel if panel is not None else RunPanel1D(mode)
        panel.update(run)
        png = panel.png()
    return Explorer1DOutput(dict(values), case, run, png, msg, ok)


def _start_values(mode: str, case: SlidingCase) -> dict:
    start = {k: float(getattr(case.gains, k, case.Ts)) for k in _MODE_KEYS[mode]}
    start["Ts"] = case.Ts
    return start


def _slider(key: str, value: float, disabled: bool) -> w.FloatSlider:
    spec = SLIDERS_1D[key]
    return w.FloatSlider(
        value=min(max(value, spec.lo), spec.hi),
        min=spec.lo,
        max=spec.hi,
        step=spec.step,
        description=spec.label,
        readout_format=spec.fmt,
        continuous_update=False,
        disabled=disabled,
        style={"description_width": "8em"},
        layout=full_width(max_width="26em"),
    )


#: Alt text of a panel, by mode; the panel's status line follows it.
PANEL_ALT_1D = {
    "position": "Phase plane with the sliding line and the boundary layer, and the position "
    "error e(t) against plus and minus Delta/lambda",
    "force": "Contact force f(t) against the desired force f_d, and the switching function s_f(t)",
}


class LiveExplorer1D(w.VBox):
    """Released-only sliders, a status line and one picture replaced in place.

    Attributes
    ----------
    base_case : SlidingCase
        The case the sliders start at (the chapter's, by default).
    sliders : dict[str, ipywidgets.FloatSlider]
    status : ipywidgets.HTML
    image : ipywidgets.HTML
        The panel, an ``<img>`` with alt text.
    last : Explorer1DOutput or None
    disabled : bool
        The sliders were created disabled, under a note that says why.
    """

    def __init__(self, mode: str, base_case: SlidingCase | None, disabled: bool):
        self.mode = _check_mode(mode)
        self.base_case = _base(mode, base_case)
        self.disabled = bool(disabled)
        start = _start_values(mode, self.base_case)
        self.sliders = {k: _slider(k, v, self.disabled) for k, v in start.items()}
        self.status = w.HTML(layout=full_width())
        self.status.add_class("dualarm-status")
        self.image = w.HTML(layout=full_width(max_width="640px"))
        self.last: Explorer1DOutput | None = None
        self._panel = RunPanel1D(self.mode)  # one figure, redrawn at every release
        for s in self.sliders.values():
            s.observe(lambda _c: self.update(), names="value")
        rows = [
            slider_row(s, f"chapter's case: {start[k]:{SLIDERS_1D[k].fmt}}")
            for k, s in self.sliders.items()
        ]
        controls = w.VBox(rows, layout=full_width())
        # kernel-only: the static book greys the sliders out and makes them inert
        controls.add_class(LIVE_ONLY)
        children = [controls, self.status, self.image]
        if self.disabled:
            note = w.HTML(
                "<b>No kernel behind this page: these sliders are disabled.</b> Open the chapter"
                " in JupyterLab to move them; the precomputed panel below works here."
            )
            children.insert(0, note)
        super().__init__(children, layout=full_width())
        self.add_class("dualarm-sliding1d-live")
        self.update()

    def values(self) -> dict:
        """The current slider values."""
        return {k: float(s.value) for k, s in self.sliders.items()}

    def update(self) -> Explorer1DOutput:
        """Re-simulate with the slider values and redraw in place."""
        out = explorer_update_1d(self.values(), self.mode, self.base_case, panel=self._panel)
        self.last = out
        if out.png:
            alt = f"{PANEL_ALT_1D[self.mode]}. {out.message}"
            self.image.value = image_html(out.png, alt, "640px")
        self.status.value = status_html(out.message, out.ok)
        return out


def live_explorer_1d(
    mode: str = "position", base_case: SlidingCase | None = None, disabled: bool = False
) -> LiveExplorer1D:
    """Sliders for the gains of ``mode`` that re-simulate on release (ipywidgets).

    Parameters
    ----------
    mode : str
        ``"position"`` (lambda, eta, Delta, Ts) or ``"force"`` (K_f, eta, Delta, Ts).
    base_case : SlidingCase, optional
        Where the sliders start. Default: the chapter's case of that mode.
    disabled : bool
        Create the sliders disabled, under a note that no kernel serves them.
    """
    if not isinstance(disabled, bool):
        raise TypeError(f"disabled must be True or False, got {disabled!r}")
    return LiveExplorer1D(mode, base_case, disabled)


def _index(values: list[float], value: float) -> int:
    """The index of ``value`` in ``values`` (to a relative 1e-9), else 0."""
    hits = [i for i, v in enumerate(values) if math.isclose(v, value, rel_tol=1e-9)]
    return hits[0] if hits else 0


def _color(ok: bool) -> str:
    """The status colour: the theme's success or danger colour (see ``status_html``)."""
    if ok:
        return "var(--pst-color-success, var(--jp-success-color1, #006400))"
    return "var(--pst-color-danger, var(--jp-error-color1, #B22222))"


class StaticGrid1D:
    """Precomputed panels on a grid of slider values, switched in the browser without a kernel.

    Attributes
    ----------
    axes : dict[str, list[float]]
        Slider key -> its grid values, in slider order.
    outputs : list[Explorer1DOutput]
        One per grid point, the last axis varying fastest.
    html : str
        The self-contained HTML (also what the notebook shows).
    """

    def __init__(self, mode: str, axes: dict, base_case: SlidingCase | None, start: dict | None):
        mode = _check_mode(mode)
        if not isinstance(axes, dict) or not axes:
            raise TypeError(f"axes must be a non-empty dict of slider key -> values, got {axes!r}")
        self.axes = {}
        for key, grid in axes.items():
            if key not in _MODE_KEYS[mode]:
                raise ValueError(f"axes key {key!r} is not a {mode} slider: {_MODE_KEYS[mode]}")
            vals = [_validate.real(v, key) for v in grid]
            if not vals:
                raise ValueError(f"axes[{key!r}] must hold at least one value")
            self.axes[key] = vals
        case = _base(mode, base_case)
        self.chapter = {k: float(getattr(case.gains, k, case.Ts)) for k in self.axes}
        if "Ts" in self.chapter:
            self.chapter["Ts"] = case.Ts
        start = start or {}
        self.start = [
            self.axes[k].index(start[k]) if k in start else _index(self.axes[k], self.chapter[k])
            for k in self.axes
        ]
        panel = RunPanel1D(mode)  # one figure, redrawn for each grid point
        points = itertools.product(*self.axes.values())
        self.outputs = [
            explorer_update_1d(dict(zip(self.axes, p, strict=True)), mode, base_case, panel=panel)
            for p in points
        ]
        self.html = self._html(mode)

    def _html(self, mode: str) -> str:
        uid = "s1d-" + secrets.token_hex(4)
        shape = [len(v) for v in self.axes.values()]
        flat = int(np.ravel_multi_index(self.start, shape))
        rows = []
        for ax_i, (key, vals) in enumerate(self.axes.items()):
            spec = SLIDERS_1D[key]
            shown = json.dumps([format(v, spec.fmt) for v in vals])
            own = self.chapter[key]
            at = [i for i, v in enumerate(vals) if math.isclose(v, own, rel_tol=1e-9)]
            ticks = (
                f'<datalist id="{uid}-{key}"><option value="{at[0]}"></option></datalist>'
                if at
                else ""
            )
            mark = f"chapter's case: {own:{spec.fmt}}" + ("" if at else " (not on this grid)")
            rows.append(
                '<label style="display:flex;flex-wrap:wrap;align-items:center;gap:0 .5em;'
                'margin:2px 0;max-width:100%">'
                f'<span style="flex:0 0 6em">{html.escape(spec.label)}</span>'
                f'<input type="range" min="0" max="{len(vals) - 1}" step="1"'
                f" value=\"{self.start[ax_i]}\" data-values='{html.escape(shown)}'"
                f"{f' list={chr(34)}{uid}-{key}{chr(34)}' if at else ''}"
                f' aria-label="{html.escape(spec.label)}"'
                f' aria-valuetext="{format(vals[self.start[ax_i]], spec.fmt)}"'
                ' style="flex:1 1 8em;min-width:0;'
                f'max-width:16em;margin:0">'
                f"<output>{format(vals[self.start[ax_i]], spec.fmt)}</output>"
                f'<span class="dualarm-paper-mark" style="opacity:.8;font-size:90%">'
                f"{html.escape(mark, quote=False)}</span>{ticks}</label>"
            )
        kind = PANEL_ALT_1D[mode]
        panels = []
        for i, out in enumerate(self.outputs):
            panels.append(
                f'<div class="dualarm-panel" data-message="{html.escape(out.message)}"'
                f' data-color="{_color(out.ok)}"{"" if i == flat else " hidden"}>'
                f"{image_html(palette_png(out.png), f'{kind}. {out.message}', '640px')}</div>"
            )
        first = self.outputs[flat]
        script = (
            "(function(){var r=document.getElementById('" + uid + "');"
            "var ins=r.querySelectorAll('input[type=range]');"
            "var ps=r.querySelectorAll('.dualarm-panel');var st=r.querySelector('.dualarm-status');"
            "var shape=" + json.dumps(shape) + ";"
            "function show(){var k=0;for(var i=0;i<ins.length;i++){"
            "var v=parseInt(ins[i].value);k=k*shape[i]+v;"
            "var shown=JSON.parse(ins[i].dataset.values)[v];"
            "ins[i].nextElementSibling.textContent=shown;"
            "ins[i].setAttribute('aria-valuetext',shown);}"
            "for(var j=0;j<ps.length;j++){ps[j].hidden=(j!==k);}"
            "st.textContent=ps[k].dataset.message;st.style.color=ps[k].dataset.color;}"
            "for(var i=0;i<ins.length;i++){ins[i].addEventListener('input',show);}})();"
        )
        return (
            f'<div class="dualarm-sliding1d-grid" id="{uid}" data-mode="{mode}"'
            ' style="max-width:100%">'
            + "".join(rows)
            + f'<div class="dualarm-status" style="color:{_color(first.ok)};margin:4px 0">'
            f"{html.escape(first.message)}</div>"
            + "".join(panels)
            + f"<script>{script}</script></div>"
        )

    def _repr_html_(self) -> str:
        return self.html


def static_grid_1d(
    mode: str, axes: dict, base_case: SlidingCase | None = None, start: dict | None = None
) -> StaticGrid1D:
    """Runs precomputed on the grid ``axes`` (slider key -> values), switched by HTML sliders.

    Parameters
    ----------
    mode : str
        ``"position"`` or ``"force"``.
    axes : dict
        Slider key (of :data:`SLIDERS_1D`, used by ``mode``) -> the values of its grid.
    base_case : SlidingCase, optional
        The values not on a slider; default the chapter's case of that mode.
    start : dict, optional
        Key -> the grid value shown first (default: the chapter's case where the axis holds
        it, else the axis's first value). A mark beside each slider gives the chapter's value.

    Returns
    -------
    StaticGrid1D
        Shown as HTML in a notebook and in the static book; works without a kernel.
    """
    return StaticGrid1D(mode, axes, base_case, start)
